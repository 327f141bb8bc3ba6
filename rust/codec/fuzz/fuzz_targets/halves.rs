//! A big mesh's paths, on small meshes: with the sizes from which meshes are worked in halves
//! lowered to two faces (`cobweb_gltf::work_in_halves_from`), any bytes read as a conversion
//! reads give no panic, and pass 2 in halves on two threads (as the CLI makes big meshes) gives
//! the GLB, warnings and counts that pass 2 in one go gives (as the WASM build makes them).
#![no_main]

use cobweb_gltf::NoTextures;
#[cfg(fuzzing)]
use cobweb_gltf::work_in_halves_from;
use libfuzzer_sys::fuzz_target;

/// Without `cfg(fuzzing)` (`cargo check` on stable) the sizes cannot be lowered.
#[cfg(not(fuzzing))]
fn work_in_halves_from(_normals: usize, _pass_two: usize) {}

fuzz_target!(|data: &[u8]| {
    let Ok(decoded) = cobweb_codec::read_for_conversion(data, &mut |_, _| {}) else { return };
    let convert = |normals: usize, pass_two: usize| {
        work_in_halves_from(normals, pass_two);
        let made = cobweb_gltf::to_glb(&decoded.file, &NoTextures);
        made.map(|c| (c.bytes, format!("{:?}", c.warnings), c.stats)).map_err(|e| e.to_string())
    };
    let in_one_go = convert(2, usize::MAX);
    let in_halves = convert(2, 2);
    work_in_halves_from(0, 0);
    match (&in_one_go, &in_halves) {
        (Ok(a), Ok(b)) => {
            assert_eq!(a.1, b.1, "the warnings");
            assert_eq!(a.2, b.2, "the counts");
            assert!(a.0 == b.0, "pass 2 in halves wrote another GLB ({} against {} bytes)", b.0.len(), a.0.len());
        }
        (a, b) => assert_eq!(a.as_ref().err(), b.as_ref().err(), "one conversion failed, the other did not"),
    }
});
