//! The ASCII/binary toggle's property: whatever either reader accepts, both writers write, or
//! the reader says at open time (a `flavour-bound` warning naming the chunk; cobweb-info's tests
//! check that `info` marks the file) that
//! the other flavour cannot hold it. The drift cases that broke it are pinned here.

use crate::common;
use cobweb_codec::*;

const HEAD: &str = "Caligari V00.01ALH             \n";
const PREFIX: &str = "Name Lamp\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 10\n0 0 0 1\n";

/// A light as trueSpace would write it (sizes right), so that writing it back is byte-identical.
fn light_file(version: &str, shadows: &str) -> String {
    let body = format!("{PREFIX}Light type spot\n{shadows}\nrgb 1,1,1\nangle 30 hotspot 20 falloff 1\n");
    format!("{HEAD}Lght {version} Id 5 Parent 0 Size {:08}\n{body}END  V1.00 Id 0 Parent 0 Size        0", body.len() + 1)
}

#[test]
fn an_ascii_light_of_a_version_binary_does_not_know_goes_to_binary_as_the_version_it_was_read_as() {
    // The ASCII reader used to accept any Lght V0.x as a typed light, which the binary writer
    // then refused: the toggle failed on a file that opened fine. A version past the known ones
    // is now read as the last known (V0.08), and binary holds it as that.
    let src = light_file("V0.09", "Shadows 0");
    let d = read(src.as_bytes()).unwrap();
    assert!(matches!(d.file.chunks[0].body, Body::Light(_)), "{:?}", d.file.chunks[0].body);
    assert!(d.warnings.iter().any(|w| w.code == WarningCode::UnknownVersion));
    assert!(d.warnings.iter().all(|w| w.code != WarningCode::FlavourBound), "{:?}", d.warnings);
    assert_eq!(write(&d.file, Flavour::Ascii).unwrap().bytes, src.as_bytes(), "its own flavour is unchanged");
    let bin = write(&d.file, Flavour::Binary).unwrap();
    let back = read(&bin.bytes).unwrap();
    assert_eq!((back.file.chunks[0].header.minor, &back.file.chunks[0].body), (8, &d.file.chunks[0].body));
}

#[test]
fn an_ascii_light_of_an_unknown_version_that_does_not_read_is_kept_as_text_and_marked() {
    let src = format!("{HEAD}Lght V0.09 Id 5 Parent 0 Size 00000016\nsomething else\nEND  V1.00 Id 0 Parent 0 Size        0");
    let d = read(src.as_bytes()).unwrap();
    assert!(matches!(d.file.chunks[0].body, Body::Raw(_)), "{:?}", d.file.chunks[0].body);
    let bound: Vec<_> = d.warnings.iter().filter(|w| w.code == WarningCode::FlavourBound).collect();
    assert_eq!(bound.len(), 1, "{:?}", d.warnings);
    assert_eq!(bound[0].place.chunk, Some((ChunkType::LGHT, 5)));
    assert_eq!(bound[0].place.line, 2);
    assert_eq!(write(&d.file, Flavour::Ascii).unwrap().bytes, src.as_bytes(), "its own flavour is unchanged");
}

#[test]
fn an_ascii_light_with_a_shadow_field_its_version_lacks_is_marked_before_export() {
    // Sharpness exists from V0.04 on; a V0.03 light with one cannot be binary.
    let src = light_file("V0.03", "Shadows 1 shadow type 1 sharpness 3");
    let d = read(src.as_bytes()).unwrap();
    assert!(matches!(d.file.chunks[0].body, Body::Light(_)));
    let bound: Vec<_> = d.warnings.iter().filter(|w| w.code == WarningCode::FlavourBound).collect();
    assert_eq!(bound.len(), 1, "{:?}", d.warnings);
    assert!(bound[0].message.contains("shadow"), "{}", bound[0].message);
    let e = write(&d.file, Flavour::Binary).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::CannotWrite);
    assert_eq!(write(&d.file, Flavour::Ascii).unwrap().bytes, src.as_bytes());
}

#[test]
fn an_ascii_mesh_with_draw_flags_its_version_lacks_is_marked_before_export() {
    let src = format!(
        "{HEAD}PolH V0.04 Id 1 Parent 0 Size 00000000\nName Tri\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\
World Vertices 3\n0 0 0\n1 0 0\n0 1 0\nTexture Vertices 1\n0 0\nFaces 1\nFace verts 3 flags 0 mat 0\n<0,0> <1,0> <2,0> \nDrawFlags 0\nEND  V1.00 Id 0 Parent 0 Size        0"
    );
    let d = read(src.as_bytes()).unwrap();
    assert!(d.warnings.iter().any(|w| w.code == WarningCode::FlavourBound && w.message.contains("draw flags")), "{:?}", d.warnings);
    assert!(write(&d.file, Flavour::Binary).is_err());
}

#[test]
fn files_of_the_corpus_cross_flavours_without_being_marked() {
    for name in common::BINARY_FILES.iter().chain(common::ASCII_FILES) {
        let d = read(&common::corpus_file(name)).unwrap();
        let bound: Vec<_> = d.warnings.iter().filter(|w| w.code == WarningCode::FlavourBound).collect();
        assert!(bound.is_empty(), "{name}: {bound:?}");
        let other = crossing::other(d.file.flavour);
        let first = write(&d.file, other).unwrap_or_else(|e| panic!("{name}: {e}"));
        let again = read(&first.bytes).unwrap();
        assert_eq!(write(&again.file, other).unwrap().bytes, first.bytes, "{name}: write → read → write is a fixed point");
    }
}

#[test]
fn the_same_fact_has_the_same_warning_code_in_both_flavours() {
    let model = common::file(vec![common::chunk(b"Unit", 0, 1, 1, 0, Body::Unit(Unit { units: 2 })), common::end()]);
    let bin = binary::write(&model).unwrap().bytes;
    let text = ascii::write(&model).unwrap().bytes;
    let codes = |bytes: &[u8]| read(bytes).unwrap().warnings.iter().map(|w| w.code).collect::<Vec<_>>();

    // No END: the file was cut off.
    assert_eq!(codes(&bin[..bin.len() - 20]), [WarningCode::MissingEnd]);
    let cut = String::from_utf8(text.clone()).unwrap().replace("END  V1.00 Id 0 Parent 0 Size        0", "");
    assert_eq!(codes(cut.as_bytes()), [WarningCode::MissingEnd]);

    // Bytes after END.
    let mut b = bin.clone();
    b.extend_from_slice(b"junk");
    // (and ASCII could not put them on the END line: said too)
    assert_eq!(codes(&b), [WarningCode::TrailingData, WarningCode::FlavourBound]);
    let mut t = text.clone();
    t.extend_from_slice(b"\njunk");
    assert_eq!(codes(&t), [WarningCode::TrailingData]);

    // A body that does not match its layout.
    let mut b = bin.clone();
    let body = 32 + 20;
    b.splice(body..body + 2, [1]);
    b[32 + 16] = 1;
    let codes_b = codes(&b);
    let t = String::from_utf8(text).unwrap().replace("Units 2", "Units two");
    let codes_t = codes(t.as_bytes());
    assert!(codes_b.contains(&WarningCode::UndecodedChunk), "{codes_b:?}");
    assert!(codes_t.contains(&WarningCode::UndecodedChunk), "{codes_t:?}");
}
