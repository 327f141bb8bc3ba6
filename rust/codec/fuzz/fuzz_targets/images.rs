//! Texture files as users drop them beside a model: any bytes, under each name a texture can
//! have, → what glTF embeds (PNG/JPEG checked, others re-encoded as PNG), the normal map made
//! from a bump map, an overlay composited over a colour, and what trueSpace is given on import (JPEG/BMP/TGA kept, others as BMP);
//! for an OBJ, the map_d mask or overlay composite written beside it, and on import a texture
//! given an alpha map (the input cut in two: the texture and the mask).
//! Nothing panics, and no image larger than its bytes can describe is allocated (the fuzzer's
//! malloc limit).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    for name in ["t.png", "t.jpg", "t.bmp", "t.tga", "t"] {
        let _ = cobweb_gltf::texture::embed(name, data);
        let _ = cobweb_interop::image_out::for_truespace(name, data.to_vec(), false);
        let _ = cobweb_interop::image_out::for_truespace(name, data.to_vec(), true);
    }
    let _ = cobweb_gltf::texture::normal_map("t.tga", data, 1.0);
    let _ = cobweb_gltf::texture::embed_over("t.tga", data, [0.5, f32::NAN, 2.0]);
    let _ = cobweb_interop::image_out::for_obj("t.tga", data.to_vec(), None);
    let _ = cobweb_interop::image_out::for_obj("t.png", data.to_vec(), Some([0.5, f32::NAN, 2.0]));
    // The image as its own mask (the same size: the merge runs), and cut in two.
    let _ = cobweb_interop::image_out::with_mask("t.tga", data.to_vec(), "m.png", data);
    let (texture, mask) = data.split_at(data.len() / 2);
    let _ = cobweb_interop::image_out::with_mask("t.jpg", texture.to_vec(), "m.tga", mask);
});
