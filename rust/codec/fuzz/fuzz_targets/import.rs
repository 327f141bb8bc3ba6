//! The other way in, as the CLI's `convert model.glb model.cob` and the viewer's import take it:
//! any bytes as an OBJ or a glTF/GLB, with one more file (its .mtl, .bin or texture, whatever
//! name the model asks for) → a trueSpace file in either flavour. Nothing panics; what the
//! importer writes, the codec reads back, and converts to GLB.
//!
//! Input layout: byte 0 picks the source (bit 0: glTF or OBJ), the flavour (bit 1) and a folder
//! whose first names are taken (bit 2); bytes
//! 1–2 are the length of the other file, little-endian, taken from the end; the model is what
//! lies between.
#![no_main]

use cobweb_codec::Flavour;
use cobweb_interop::{to_cob_beside, FileSource, Source};
use libfuzzer_sys::fuzz_target;

/// Gives `bytes` for any name the model refers to.
struct Any<'a>(&'a [u8]);

impl FileSource for Any<'_> {
    fn find(&self, _name: &str) -> Option<Vec<u8>> {
        Some(self.0.to_vec())
    }
}

fuzz_target!(|data: &[u8]| {
    let [pick, a, b, rest @ ..] = data else { return };
    let side = usize::from(u16::from_le_bytes([*a, *b])).min(rest.len());
    let (model, other) = rest.split_at(rest.len() - side);
    let source = if pick & 1 == 0 { Source::Gltf } else { Source::Obj };
    let flavour = if pick & 2 == 0 { Flavour::Binary } else { Flavour::Ascii };
    // Bit 2: into a folder where every first name is taken by other bytes (each texture then
    // goes under a numbered name, which the trueSpace file names).
    let taken = |name: &str, _: &[u8]| pick & 4 != 0 && !name.contains('~');
    let Ok(done) = to_cob_beside(model, source, "fuzz", &Any(other), flavour, &taken) else { return };
    for (i, image) in done.files.iter().enumerate().skip(1) {
        assert!(!taken(&image.name, &image.bytes), "{} is written where it was taken", image.name);
        assert!(!done.files[..i].iter().any(|f| f.name.eq_ignore_ascii_case(&image.name)), "{} twice", image.name);
    }
    let written = &done.files[0].bytes;
    let back = cobweb_codec::read(written).expect("what the importer writes, the codec reads back");
    assert_eq!(back.file.flavour, flavour, "the flavour asked for");
    cobweb_gltf::to_glb(&back.file, &cobweb_gltf::NoTextures).expect("an imported model converts to GLB");
});
