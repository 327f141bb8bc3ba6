//! What a user reaches in the viewer and the CLI: bytes → read (as a conversion reads) → GLB,
//! .gltf and the thumbnail PNG, without textures and with every texture the file names found
//! (as when a folder is dropped with its textures). Nothing panics, whatever the bytes.
#![no_main]

use cobweb_gltf::{Image, NoTextures, TextureResolver};
use libfuzzer_sys::fuzz_target;

/// A 2×2 RGBA PNG, two pixels opaque and two clear, found for every texture path: the
/// converter's texture, bump and environment paths run on a real image, and a cut-out's alpha
/// (MASK) and an overlay's compositing over the colour run too.
const PNG: &[u8] = &[
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00,
    0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x06, 0x00, 0x00, 0x00, 0x72, 0xb6, 0x0d, 0x24, 0x00, 0x00, 0x00, 0x15, 0x49,
    0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x38, 0x21, 0x27, 0xf7, 0x9f, 0x8b, 0x8b, 0x8b, 0x81, 0x01, 0x44, 0x80, 0x38,
    0x00, 0x25, 0xdd, 0x04, 0x43, 0xa7, 0x63, 0x2a, 0xfa, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42,
    0x60, 0x82,
];

struct Found;

impl TextureResolver for Found {
    fn find(&self, _path: &[u8]) -> Option<Image> {
        Some(Image { name: "found.png".into(), bytes: PNG.to_vec() })
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = cobweb_codec::read_for_conversion(data, &mut |_, _| {}) else { return };
    let _ = cobweb_gltf::to_glb(&decoded.file, &NoTextures);
    let _ = cobweb_gltf::to_glb(&decoded.file, &Found);
    let _ = cobweb_gltf::to_gltf(&decoded.file, &NoTextures);
    let _ = cobweb_gltf::thumbnail_png(&decoded.file);
});
