//! Every (type, version) in the registry goes through both writers and both readers: a body of
//! that type, shaped for that version, writes and reads back equal in each flavour (each kind's
//! `chunks/<kind>/` ascii and binary modules), and binary → ASCII → binary gives the same bytes. A version the registry lists but a reader or writer does
//! not handle fails here.

use crate::common;
use cobweb_codec::registry::{fields, KINDS};
use cobweb_codec::*;
use common::*;

/// One typed body of each kind: from the corpus where trueSpace wrote one, else built here.
fn examples() -> Vec<(ChunkType, Body)> {
    let mut pool: Vec<(ChunkType, Body)> = Vec::new();
    for name in BINARY_FILES {
        for c in read(&corpus_file(name)).expect("corpus file").file.chunks {
            if !matches!(c.body, Body::Raw(_)) && pool.iter().all(|(k, _)| *k != c.header.kind) {
                pool.push((c.header.kind, c.body));
            }
        }
    }
    let light = Light {
        node: node("Lamp", 0),
        kind: LightKind::Spot,
        shadows: 1,
        shadow_type: Some(2),
        shadow_resolution: None,
        shadow_sharpness: None,
        color: [1.0, 0.9, 0.8],
        angle: 30.0,
        hotspot: 20.0,
        falloff: 1,
    };
    let mut procedural = material(2);
    procedural.is_procedural_chunk = true;
    procedural.procedural = Some(Procedural::Granite(Granite {
        reserved: 0,
        colors: [[0.1, 0.2, 0.3, 1.0], [0.4, 0.5, 0.6, 1.0], [0.7, 0.8, 0.9, 1.0], [1.0, 1.0, 1.0, 1.0]],
        amounts: [0.25, 0.25, 0.25, 0.25],
        sharpness: 0.5,
        scale: [1.0, 2.0, 3.0],
        seed: 7,
    }));
    let built = [
        (ChunkType::GROU, Body::Group(Group { node: node("Group", 0) })),
        (ChunkType::POLH, Body::PolH(square_with_hole(8))),
        (ChunkType::MAT1, Body::Material(material(1))),
        (ChunkType::PRTX, Body::Material(procedural)),
        (ChunkType::AXES, Body::Axes(node("Axes", 0).axes)),
        (ChunkType::LGHT, Body::Light(light)),
        (ChunkType::CAME, Body::Camera(Camera { node: node("Camera", 0), rest: vec![1, 2, 3, 4], rest_flavour: Flavour::Binary })),
        (ChunkType::BONE, Body::Bone(Bone { node: node("Bone", 0), rest: vec![9, 8], rest_flavour: Flavour::Binary })),
        (ChunkType::END, Body::End),
    ];
    for (kind, body) in built {
        if pool.iter().all(|(k, _)| *k != kind) {
            pool.push((kind, body));
        }
    }
    pool
}

/// The body with exactly the version-dependent fields `minor` stores.
fn shaped(body: &Body, minor: u16) -> Body {
    let mut b = body.clone();
    match &mut b {
        Body::PolH(m) => {
            m.draw_flags = fields::polh_draw_flags(minor).then_some(m.draw_flags.unwrap_or(0x40));
            m.radiosity_quality = fields::polh_radiosity(minor).then_some(m.radiosity_quality.unwrap_or(3));
        }
        Body::Material(m) => m.kd = if fields::material_may_have_kd(minor) { m.kd.or(Some(0.6)) } else { None },
        Body::ShaderBox(s) => {
            for r in &mut s.records {
                r.flags = fields::shader_box_flags(minor).then_some(r.flags.unwrap_or(0));
            }
        }
        Body::Light(l) => {
            let (res, sharp) = fields::light_shadow_fields(minor, l.shadows, l.shadow_type.unwrap_or(0));
            l.shadow_resolution = res.then_some(256);
            l.shadow_sharpness = sharp.then_some(3);
        }
        _ => {}
    }
    b
}

#[test]
fn every_registry_version_writes_and_reads_back_in_both_flavours() {
    let pool = examples();
    let mut checked = 0;
    for kind in KINDS {
        let (_, example) = pool.iter().find(|(k, _)| *k == kind.code).unwrap_or_else(|| panic!("no example body for {}", kind.code));
        // Camera and bone take any minor version; a few stand for all.
        let last = if kind.minors.1 == u16::MAX { kind.minors.0 + 3 } else { kind.minors.1 };
        for minor in kind.minors.0..=last {
            let body = shaped(example, minor);
            let mut chunks = Vec::new();
            if kind.code != ChunkType::END {
                chunks.push(chunk(&kind.code.0, kind.major, minor, 7, 0, body));
            }
            chunks.push(end());
            let f = file(chunks);
            let what = format!("{} V{}.{:02}", kind.code, kind.major, minor);
            let bin = binary::write(&f).unwrap_or_else(|e| panic!("{what}: binary write: {e}")).bytes;
            let from_bin = binary::read(&bin).unwrap_or_else(|e| panic!("{what}: binary read: {e}"));
            assert!(from_bin.warnings.is_empty(), "{what}: {:?}", from_bin.warnings);
            assert_eq!(from_bin.file.chunks, f.chunks, "{what}: binary");
            let text = ascii::write(&f).unwrap_or_else(|e| panic!("{what}: ASCII write: {e}")).bytes;
            let from_text = ascii::read(&text).unwrap_or_else(|e| panic!("{what}: ASCII read: {e}"));
            assert!(from_text.warnings.is_empty(), "{what}: {:?}", from_text.warnings);
            assert_eq!(from_text.file.chunks, f.chunks, "{what}: ASCII");
            assert_eq!(binary::write(&from_text.file).unwrap().bytes, bin, "{what}: binary → ASCII → binary");
            checked += 1;
        }
    }
    assert!(checked >= 45, "only {checked} versions checked");
}

/// A file of `body` under `kind` V`major`.`layout`, its header then made to say V`major`.`minor`.
fn under_other_version(code: ChunkType, major: u16, layout: u16, minor: u16, body: Body, flavour: Flavour) -> Vec<u8> {
    let f = file(vec![chunk(&code.0, major, layout, 7, 0, body), end()]);
    match flavour {
        Flavour::Binary => {
            let mut bytes = binary::write(&f).unwrap().bytes;
            // The file header's 32 bytes, then type (4) and major (2): the minor.
            bytes[38..40].copy_from_slice(&minor.to_le_bytes());
            bytes
        }
        Flavour::Ascii => {
            let text = String::from_utf8(ascii::write(&f).unwrap().bytes).unwrap();
            let (from, to) = (format!(" V{major}.{layout:02} Id 7 "), format!(" V{major}.{minor:02} Id 7 "));
            assert_eq!(from.len(), to.len(), "the size field stays right");
            text.replacen(&from, &to, 1).into_bytes()
        }
    }
}

#[test]
fn a_version_next_to_the_known_ones_is_read_as_the_nearest_and_written_back_as_it_came() {
    // A later trueSpace (or an earlier one) writing a version we have no layout for: the chunk
    // is read with the nearest layout we have, said in an `unknown-version` warning, written back
    // in its own flavour as it came, and in the other flavour under the version of the layout
    // it was read with (so that a reader knowing the real version does not misread our fields).
    let pool = examples();
    let mut checked = 0;
    for kind in KINDS.iter().filter(|k| k.code != ChunkType::END && k.minors.1 != u16::MAX) {
        let (_, example) = pool.iter().find(|(k, _)| *k == kind.code).unwrap();
        let mut around = vec![(kind.minors.1 + 1, kind.minors.1)];
        if kind.minors.0 > 0 {
            around.push((kind.minors.0 - 1, kind.minors.0));
        }
        for (minor, layout) in around {
            let body = shaped(example, layout);
            for flavour in [Flavour::Binary, Flavour::Ascii] {
                let what = format!("{} V{}.{minor:02} as V{}.{layout:02}, {flavour:?}", kind.code, kind.major, kind.major);
                let bytes = under_other_version(kind.code, kind.major, layout, minor, body.clone(), flavour);
                let d = read(&bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_eq!(d.file.chunks[0].body, body, "{what}: the fields read");
                assert_eq!(d.file.chunks[0].header.minor, minor, "{what}: its own version kept");
                // Bytes kept are binary's: an ASCII copy holds the fields, under another version.
                let expected: &[WarningCode] = match flavour {
                    Flavour::Binary => &[WarningCode::UnknownVersion, WarningCode::FlavourBound],
                    Flavour::Ascii => &[WarningCode::UnknownVersion],
                };
                assert_eq!(d.warnings.iter().map(|w| w.code).collect::<Vec<_>>(), expected, "{what}: {:?}", d.warnings);
                assert!(d.warnings[0].message.contains(&format!("V{}.{layout:02}", kind.major)), "{what}: {}", d.warnings[0].message);
                assert_eq!(write(&d.file, flavour).unwrap().bytes, bytes, "{what}: written back as it came");
                let other = write(&d.file, crossing::other(flavour)).unwrap_or_else(|e| panic!("{what}: the other flavour: {e}"));
                let back = read(&other.bytes).unwrap();
                assert_eq!(back.file.chunks[0].header.minor, layout, "{what}: the other flavour names the layout's version");
                assert_eq!(back.file.chunks[0].body, body, "{what}: the other flavour");
                assert!(back.warnings.is_empty(), "{what}: {:?}", back.warnings);
                checked += 1;
            }
        }
    }
    assert!(checked >= 40, "only {checked} cases");
}

#[test]
fn an_earlier_version_with_bytes_after_the_nearest_layout_is_kept_as_it_is() {
    // An earlier version has fewer fields than the layout after it, not more: bytes left over
    // mean the layout is not its own.
    let m = Material::plain(3, Shader::Phong, Facet::Auto, [0.2, 0.4, 0.6]);
    let mut bytes = under_other_version(ChunkType::MAT1, 0, 5, 4, Body::Material(m), Flavour::Binary);
    let at = bytes.len() - 20;
    bytes.splice(at..at, [1, 2, 3, 4]);
    let size = u32::from_le_bytes(bytes[48..52].try_into().unwrap()) + 4;
    bytes[48..52].copy_from_slice(&size.to_le_bytes());
    let d = read(&bytes).unwrap();
    assert!(matches!(d.file.chunks[0].body, Body::Raw(_)), "{:?}", d.file.chunks[0].body);
    assert_eq!(d.warnings[0].code, WarningCode::UnknownVersion);
    assert!(d.warnings[0].message.contains("does not read as V0.05"), "{}", d.warnings[0].message);
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes);
}

#[test]
fn a_later_version_with_bytes_after_its_fields_keeps_the_fields_and_the_bytes() {
    // A mesh of a later version: the last layout we know reads its vertices and faces, and the
    // bytes after them (what that version added) stay in the chunk.
    let mesh = shaped(&Body::PolH(square_with_hole(8)), 8);
    let mut bytes = under_other_version(ChunkType::POLH, 0, 8, 9, mesh.clone(), Flavour::Binary);
    let at = bytes.len() - 20;
    bytes.splice(at..at, [9, 9, 9, 9, 9, 9]);
    let size = u32::from_le_bytes(bytes[48..52].try_into().unwrap()) + 6;
    bytes[48..52].copy_from_slice(&size.to_le_bytes());
    let d = read(&bytes).unwrap();
    assert_eq!(d.file.chunks[0].body, mesh);
    assert_eq!(d.warnings.iter().map(|w| w.code).collect::<Vec<_>>(), [WarningCode::UnknownVersion, WarningCode::FlavourBound]);
    assert!(d.warnings[0].message.contains("6 bytes after its fields"), "{}", d.warnings[0].message);
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes, "the bytes go back as they came");
}
