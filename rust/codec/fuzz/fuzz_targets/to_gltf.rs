//! What a user reaches in the viewer and the CLI: bytes → read (as a conversion reads) → GLB,
//! .gltf and the thumbnail PNG, without textures and with every texture the file names found
//! (as when a folder is dropped with its textures). Nothing panics, whatever the bytes.
#![no_main]

use cobweb_gltf::{Image, NoTextures, TextureResolver};
use libfuzzer_sys::fuzz_target;

/// A 2×2 RGB PNG, found for every texture path: the converter's texture, bump and
/// environment paths run on a real image.
const PNG: &[u8] = &[
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x02,
    0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd, 0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x13, 0x49, 0x44, 0x41,
    0x54, 0x78, 0x9c, 0x63, 0x60, 0x60, 0x30, 0x4a, 0x11, 0x39, 0xc1, 0xc0, 0x90, 0x02, 0xa2, 0x00, 0x11, 0xe8, 0x03, 0x49,
    0x7c, 0x6f, 0xbe, 0x46, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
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
