//! The viewer's read (`read_for_conversion`, the layout check left for later) gives what `read`
//! gives once `check_layout` has run, and the same GLB before it: for any text behind an ASCII
//! header, and any bytes at all.
#![no_main]

use cobweb_gltf::NoTextures;
use libfuzzer_sys::fuzz_target;

fn check(bytes: &[u8]) {
    let full = cobweb_codec::read(bytes);
    let lazy = cobweb_codec::read_for_conversion(bytes, &mut |_, _| {});
    match (full, lazy) {
        (Ok(full), Ok(mut lazy)) => {
            assert_eq!(format!("{:?}", lazy.warnings), format!("{:?}", full.warnings));
            let glb = |f: &cobweb_codec::File| cobweb_gltf::to_glb(f, &NoTextures).map(|c| c.bytes).map_err(|e| e.to_string());
            assert_eq!(glb(&lazy.file), glb(&full.file), "the layout check changes no GLB");
            let n = lazy.file.chunks.len();
            cobweb_codec::check_layout(&mut lazy.file, bytes, 0..n);
            assert_eq!(format!("{:?}", lazy.file), format!("{:?}", full.file));
        }
        (Err(a), Err(b)) => assert_eq!(format!("{a:?}"), format!("{b:?}")),
        (a, b) => panic!("read: {:?}, read_for_conversion: {:?}", a.err(), b.err()),
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = b"Caligari V00.01ALH             \n".to_vec();
    bytes.extend_from_slice(data);
    check(&bytes);
    check(data);
});
