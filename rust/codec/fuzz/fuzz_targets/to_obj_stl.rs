//! The other formats out, as the CLI's `convert x.cob x.obj` / `x.stl` and the viewer's
//! downloads make them: bytes → read (as a conversion reads) → OBJ + MTL (without textures,
//! and with every texture found) and STL. Nothing panics; an OBJ with triangles reads back
//! with the project's own OBJ importer (or holds only triangles that welding makes degenerate).
#![no_main]

use cobweb_interop::{to_cob, FileSet, Source};
use libfuzzer_sys::fuzz_target;

#[path = "shared/found.rs"]
mod found;
use found::Found;

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = cobweb_codec::read_for_conversion(data, &mut |_, _| {}) else { return };
    // Without textures, and with every texture found a cut-out (the map_d mask, an overlay's
    // composite, and on the way back the texture given its mask's alpha).
    // With textures, into a folder where every first name is taken by other bytes: each image
    // goes under a numbered name, and the .mtl must name those.
    let never = |_: &str, _: &[u8]| false;
    let first_names_taken = |name: &str, _: &[u8]| !name.contains('~');
    let runs: [(&dyn cobweb_gltf::TextureResolver, &dyn Fn(&str, &[u8]) -> bool, bool); 2] = [(&cobweb_gltf::NoTextures, &never, false), (&Found, &first_names_taken, true)];
    for (textures, taken, found) in runs {
        let Ok(obj) = cobweb_interop::obj_out::to_obj_beside(&decoded.file, "fuzz", textures, taken) else { continue };
        if found {
            let mtl = String::from_utf8_lossy(&obj.files[1].bytes);
            for map in mtl.lines().filter(|l| l.starts_with("map_")) {
                let name = map.rsplit(' ').next().unwrap_or_default();
                assert!(obj.files[2..].iter().any(|f| f.name == name), "{map}: the image is beside the .obj");
                assert!(name.contains('~'), "{map}: not a taken name");
            }
        }
        if obj.counts.triangles > 0 {
            // The .mtl (and any texture) beside it, as a user would keep them.
            let beside = FileSet(obj.files[1..].iter().map(|f| (f.name.clone(), f.bytes.clone())).collect());
            // Unless every triangle is degenerate once identical positions are welded (a
            // transform that flattens the mesh onto a line): then there is nothing to import.
            if let Err(e) = to_cob(&obj.files[0].bytes, Source::Obj, "back", &beside, cobweb_codec::Flavour::Binary) {
                assert_eq!(e.place, "model", "an OBJ we wrote imports back: {e}");
            }
        }
    }
    if let Ok(stl) = cobweb_interop::stl_out::to_stl(&decoded.file, "fuzz") {
        let bytes = &stl.files[0].bytes;
        // Binary STL: an 80-byte header, a count, 50 bytes per triangle.
        let count = u32::from_le_bytes(bytes[80..84].try_into().expect("a count")) as usize;
        assert_eq!(bytes.len(), 84 + 50 * count, "the STL's length matches its count");
        assert_eq!(count, stl.counts.triangles);
    }
});
