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
