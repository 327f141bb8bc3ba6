//! The CLI's read for a GLB or STL (`read_for_conversion_skipping_uvs`) against the viewer's
//! (`read_for_conversion`), with every ASCII UV list big enough to be passed over (the size
//! lowered to one byte, `cobweb_codec::read_lists_in_pieces_from`, fuzzing builds only): with
//! every list wanted, the same model, warnings or error; with the lists `uses_uvs` wants, the
//! same GLB wherever the full read had nothing to say (damage inside a list nobody uses is the
//! one thing the skipping read does not see); and nothing panics either way.
#![no_main]

#[cfg(fuzzing)]
use cobweb_codec::read_lists_in_pieces_from;
use cobweb_codec::{read_for_conversion, read_for_conversion_skipping_uvs, Body, Decoded, Error, File};
use cobweb_gltf::NoTextures;
use libfuzzer_sys::fuzz_target;

#[cfg(not(fuzzing))]
fn read_lists_in_pieces_from(_bytes: usize) {}

fn shown(d: &Result<Decoded, Error>) -> String {
    match d {
        Ok(d) => format!("{:?}\n{:?}", d.file, d.warnings),
        Err(e) => format!("{e:?}"),
    }
}

fn glb(f: &File) -> Result<Vec<u8>, String> {
    cobweb_gltf::to_glb(f, &NoTextures).map(|c| c.bytes).map_err(|e| e.to_string())
}

fn check(bytes: &[u8]) {
    read_lists_in_pieces_from(1);
    let full = read_for_conversion(bytes, &mut |_, _| {});
    let all = read_for_conversion_skipping_uvs(bytes, &mut |_, _| {}, &|_, _| true);
    let as_cli = read_for_conversion_skipping_uvs(bytes, &mut |_, _| {}, &cobweb_gltf::uses_uvs);
    let none = read_for_conversion_skipping_uvs(bytes, &mut |_, _| {}, &|_, _| false);
    read_lists_in_pieces_from(0);
    assert_eq!(shown(&all), shown(&full), "every list wanted");
    if let Ok(full) = &full {
        if full.warnings.is_empty() {
            let as_cli = as_cli.expect("the skipping read fails where the full read had nothing to say");
            assert_eq!(glb(&as_cli.file), glb(&full.file), "the GLB");
            let mut without = full.file.clone();
            for c in &mut without.chunks {
                if let Body::PolH(m) = &mut c.body {
                    m.uvs.clear();
                }
            }
            let mut none = none.expect("no list wanted").file;
            for c in &mut none.chunks {
                if let Body::PolH(m) = &mut c.body {
                    m.uvs.clear();
                }
            }
            assert_eq!(format!("{none:?}"), format!("{without:?}"), "no list wanted");
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = b"Caligari V00.01ALH             \n".to_vec();
    bytes.extend_from_slice(data);
    check(&bytes);
    check(data);
});
