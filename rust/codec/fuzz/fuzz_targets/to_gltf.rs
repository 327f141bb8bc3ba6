//! What a user reaches in the viewer and the CLI: bytes → read (as a conversion reads) → GLB,
//! .gltf and the thumbnail PNG, without textures and with every texture the file names found
//! (as when a folder is dropped with its textures). Nothing panics, whatever the bytes.
#![no_main]

use cobweb_gltf::NoTextures;
use libfuzzer_sys::fuzz_target;

#[path = "shared/found.rs"]
mod found;
use found::Found;

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = cobweb_codec::read_for_conversion(data, &mut |_, _| {}) else { return };
    let _ = cobweb_gltf::to_glb(&decoded.file, &NoTextures);
    let _ = cobweb_gltf::to_glb(&decoded.file, &Found);
    let _ = cobweb_gltf::to_gltf(&decoded.file, &NoTextures);
    let _ = cobweb_gltf::thumbnail_png(&decoded.file);
});
