//! Every chunk type the ASCII reader interprets survives the edits real files carry: one chunk
//! of each, in trueSpace 5 style (tests/common/ts5.rs), mutated one way at a time (extra blanks,
//! a stray line, CRLF, a wrapped line, a stale count, a label in other case, a missing quote).
//! Each mutated chunk must still be interpreted, with every field the clean chunk has (except
//! where the mutation itself destroys a value, said per case), be written back byte for byte as
//! ASCII, and convert to binary with a warning saying what was normalised.

use crate::common;

use cobweb_codec::*;
use common::edits::MUTATIONS;
use common::ts5::{assemble, crlf, scene_chunks};

fn read(bytes: &[u8]) -> Decoded {
    ascii::read(bytes).expect("the file opens")
}

/// What must hold of a file with chunk `k` mutated: interpreted, fields as clean (unless
/// `lossy`), written back as it was, converted with a warning.
fn check(what: &str, bytes: &[u8], k: usize, clean: &Chunk, lossy: bool) -> Result<(), String> {
    let d = read(bytes);
    let c = &d.file.chunks[k];
    if matches!(c.body, Body::Raw(_)) {
        return Err(format!("{what}: kept as text only: {:?}", d.warnings));
    }
    // The text past a camera's or bone's prefix is kept as written: the edit is in it.
    let same = match (&c.body, &clean.body) {
        (Body::Camera(a), Body::Camera(b)) => a.node == b.node,
        (Body::Bone(a), Body::Bone(b)) => a.node == b.node,
        (a, b) => a == b,
    };
    if !lossy && !same {
        return Err(format!("{what}: fields differ\n  clean {:?}\n  read  {:?}\n  {:?}", clean.body, c.body, d.warnings));
    }
    let again = ascii::write(&d.file).map_err(|e| format!("{what}: {e}"))?;
    if again.bytes != bytes {
        return Err(format!("{what}: not written back byte for byte"));
    }
    let bin = binary::write(&d.file).map_err(|e| format!("{what}: binary: {e}"))?;
    let ascii_only = matches!(&c.body, Body::Camera(Camera { rest_flavour: Flavour::Ascii, .. }) | Body::Bone(Bone { rest_flavour: Flavour::Ascii, .. }));
    if c.original.is_some() && !ascii_only && !bin.warnings.iter().any(|w| w.code == "normalised-chunk" && w.place.chunk == Some((c.header.kind, c.header.id))) {
        return Err(format!("{what}: no normalised-chunk warning: {:?}", bin.warnings));
    }
    Ok(())
}

#[test]
fn every_interpreted_type_keeps_its_fields_through_every_edit() {
    let chunks = scene_chunks();
    let clean = read(&assemble(&chunks));
    assert!(clean.warnings.is_empty(), "{:?}", clean.warnings);
    let mut failures = Vec::new();
    for (k, (header, body)) in chunks.iter().enumerate() {
        for (name, mutate) in MUTATIONS {
            let Some(edited) = mutate(body) else { continue };
            let mut mutated = chunks.clone();
            mutated[k].1 = edited;
            let what = format!("{header} with {name}");
            // A quote taken away changes the quoted text it ended.
            let lossy = *name == "a missing quote";
            if let Err(e) = check(&what, &assemble(&mutated), k, &clean.file.chunks[k], lossy) {
                failures.push(e);
            }
        }
        let what = format!("{header} in a CRLF copy");
        if let Err(e) = check(&what, &crlf(&assemble(&chunks)), k, &clean.file.chunks[k], false) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
