//! Hand-built files for what no real file shows: holes, old PolH versions, every material
//! section, procedural textures, lights, cameras, bones, size -1 chunks. Each is written with
//! the project's writer and read back.

use crate::common;

use cobweb_codec::*;
use common::*;

#[test]
fn a_hole_entry_belongs_to_the_face_before_it_and_stores_no_material() {
    let mesh = square_with_hole(8);
    let f = file(vec![chunk(b"PolH", 0, 8, 1, 0, Body::PolH(mesh)), end()]);
    let back = round_trip(&f);
    let Body::PolH(m) = &back.file.chunks[0].body else { panic!("not a mesh") };
    assert!(!m.faces[0].is_hole() && m.faces[1].is_hole());
    assert_eq!(m.outline_of(1), Some(0));
    assert_eq!(m.outline_of(0), Some(0));
    assert_eq!(m.corners_of(&m.faces[1]).iter().map(|c| c.vertex).collect::<Vec<_>>(), [4, 5, 6, 7]);
    // On disk: face = flags, count, material, corners; hole = flags, count, corners.
    let bytes = write_binary(&f);
    let faces_at = 32 + 20 + (2 + 2 + 5) + 96 + 4 + 8 * 12 + 4 + 4 * 8 + 4;
    assert_eq!(&bytes[faces_at..faces_at + 5], &[0x10, 4, 0, 1, 0]);
    assert_eq!(&bytes[faces_at + 5 + 32..faces_at + 5 + 32 + 3], &[0x08, 4, 0]);
}

#[test]
fn a_hole_with_no_face_before_it_has_no_outline() {
    let mut mesh = square_with_hole(8);
    mesh.faces.swap(0, 1);
    assert_eq!(mesh.outline_of(0), None);
    assert_eq!(mesh.outline_of(1), Some(1));
}

#[test]
fn polh_versions_2_to_8_keep_their_own_tail_fields() {
    for minor in 2..=8 {
        let f = file(vec![chunk(b"PolH", 0, minor, 1, 0, Body::PolH(square_with_hole(minor))), end()]);
        let back = round_trip(&f);
        let Body::PolH(m) = &back.file.chunks[0].body else { panic!("V0.0{minor} not a mesh") };
        assert_eq!(m.draw_flags.is_some(), minor >= 5, "V0.0{minor}");
        assert_eq!(m.radiosity_quality.is_some(), minor == 6 || minor == 7, "V0.0{minor}");
    }
}

#[test]
fn the_writer_refuses_tail_fields_the_polh_version_does_not_store() {
    let f = file(vec![chunk(b"PolH", 0, 4, 1, 0, Body::PolH(square_with_hole(8))), end()]);
    assert_eq!(binary::write(&f).unwrap_err().kind(), ErrorKind::CannotWrite);
}

fn all_sections(mut m: Material) -> Material {
    m.environment = Some(EnvironmentMap { flags: 0x03, path: b"C:\\maps\\sky.bmp".to_vec() });
    m.texture = Some(TextureMap { flags: 0x03, path: b"D:\\Program Files\\ts\\wood 1.jpg".to_vec(), offset: [0.25, 0.5], repeat: [2.0, 3.0] });
    m.bump = Some(BumpMap { map: TextureMap { flags: 0x02, path: b"bump\xe9.bmp".to_vec(), offset: [0.0, 0.1], repeat: [1.0, 1.0] }, amplitude: 0.75 });
    m
}

#[test]
fn mat1_with_environment_texture_and_bump_sections_round_trips_in_every_version() {
    for minor in 5..=8 {
        let f = file(vec![
            chunk(b"PolH", 0, 8, 1, 0, Body::PolH(square_with_hole(8))),
            chunk(b"Mat1", 0, minor, 2, 1, Body::Material(all_sections(material(1)))),
            end(),
        ]);
        round_trip(&f);
    }
}

#[test]
fn mat1_v0_08_comes_in_both_sizes_with_and_without_kd() {
    for sections in [false, true] {
        let mut with_kd = material(0);
        with_kd.kd = Some(0.6);
        let without = material(1);
        let (with_kd, without) = if sections { (all_sections(with_kd), all_sections(without)) } else { (with_kd, without) };
        let f = file(vec![
            chunk(b"Mat1", 0, 8, 2, 0, Body::Material(with_kd)),
            chunk(b"Mat1", 0, 8, 3, 0, Body::Material(without)),
            end(),
        ]);
        let back = round_trip(&f);
        let sizes: Vec<i64> = back.file.chunks.iter().map(|c| c.span.declared_size).collect();
        if !sections {
            assert_eq!(sizes, [41, 37, 0]);
        }
    }
}

#[test]
fn the_writer_refuses_kd_before_version_8() {
    let mut m = material(0);
    m.kd = Some(0.5);
    let f = file(vec![chunk(b"Mat1", 0, 6, 2, 0, Body::Material(m)), end()]);
    assert_eq!(binary::write(&f).unwrap_err().kind(), ErrorKind::CannotWrite);
}

fn procedural(p: Procedural) -> Material {
    let mut m = material(0);
    m.is_procedural_chunk = true;
    m.procedural = Some(p);
    m.environment = Some(EnvironmentMap { flags: 2, path: b"env.bmp".to_vec() });
    m.bump = Some(BumpMap { map: TextureMap { flags: 2, path: b"b.bmp".to_vec(), offset: [0.0; 2], repeat: [1.0; 2] }, amplitude: 1.0 });
    m
}

#[test]
fn prtx_granite_marble_and_wood_round_trip() {
    let granite = Procedural::Granite(Granite {
        reserved: 0,
        colors: [[0.1, 0.2, 0.3, 1.0], [0.4, 0.5, 0.6, 1.0], [0.7, 0.8, 0.9, 0.5], [1.0, 1.0, 1.0, 0.0]],
        amounts: [0.25, 0.25, 0.3, 0.2],
        sharpness: 0.5,
        scale: [1.0, 2.0, 3.0],
        seed: 1234,
    });
    let marble = Procedural::Marble(Marble {
        reserved: 0,
        stone: [0.9, 0.9, 0.85, 1.0],
        vein: [0.2, 0.1, 0.3, 1.0],
        sharpness: 0.7,
        scale: [1.5, 1.5, 1.5],
        turbulence: 5,
        grain: 2,
        seed: 77,
    });
    let wood = Procedural::Wood(Wood {
        reserved: 0,
        spring: [0.8, 0.6, 0.3, 1.0],
        summer: [0.5, 0.3, 0.1, 1.0],
        ratio: 0.4,
        ring_density: 3.0,
        ring_width_variation: 0.2,
        ring_shape_variation: 0.3,
        center: [1.0, 1.0, 1.0],
        scale: [2.0, 2.0, 2.0],
        grain: 4,
        seed: 31000,
    });
    for (tag, p) in [(b"g:", granite), (b"m:", marble), (b"w:", wood)] {
        let f = file(vec![chunk(b"PrTx", 0, 1, 2, 0, Body::Material(procedural(p))), end()]);
        let bytes = write_binary(&f);
        assert!(bytes.windows(2).any(|w| w == tag), "{tag:?} written");
        round_trip(&f);
    }
}

#[test]
fn lights_with_and_without_shadow_fields_round_trip() {
    let light = |shadows, shadow_type, res, sharp| Light {
        node: node("Lamp", 0),
        kind: LightKind::Spot,
        shadows,
        shadow_type,
        shadow_resolution: res,
        shadow_sharpness: sharp,
        color: [1.0, 0.9, 0.8],
        angle: 45.0,
        hotspot: 30.0,
        falloff: 2,
    };
    let f = file(vec![
        chunk(b"Lght", 0, 3, 1, 0, Body::Light(light(0, None, None, None))),
        chunk(b"Lght", 0, 3, 2, 0, Body::Light(light(1, Some(1), None, None))),
        chunk(b"Lght", 0, 3, 3, 0, Body::Light(light(1, Some(2), Some(512), None))),
        chunk(b"Lght", 0, 5, 4, 0, Body::Light(light(1, Some(4), Some(256), Some(3)))),
        chunk(b"Lght", 0, 5, 5, 0, Body::Light(light(1, Some(1), None, Some(3)))),
        end(),
    ]);
    round_trip(&f);
}

#[test]
fn cameras_and_bones_keep_the_bytes_after_their_node_prefix() {
    let f = file(vec![
        chunk(b"Came", 0, 1, 1, 0, Body::Camera(Camera { node: node("Cam", 0), rest: vec![1, 2, 3, 4, 5], rest_flavour: Flavour::Binary })),
        chunk(b"Bone", 0, 2, 2, 0, Body::Bone(Bone { node: node("Arm", 1), rest: vec![], rest_flavour: Flavour::Binary })),
        end(),
    ]);
    round_trip(&f);
}

fn size_unknown(mut c: Chunk) -> Chunk {
    c.span.declared_size = -1;
    c
}

#[test]
fn chunks_of_size_minus_one_are_delimited_by_their_layout() {
    let mut kd_mat = all_sections(material(1));
    kd_mat.kd = Some(0.6);
    let corpus = binary::read(&corpus_file("assimp/molecule.cob")).unwrap().file;
    let shbx = corpus.chunks.iter().find(|c| c.header.kind == ChunkType::SHBX).unwrap().clone();
    let bitm = corpus.chunks.iter().find(|c| c.header.kind == ChunkType::BITM).unwrap().clone();
    let f = file(vec![
        size_unknown(bitm),
        size_unknown(chunk(b"PolH", 0, 8, 1, 0, Body::PolH(square_with_hole(8)))),
        size_unknown(chunk(b"Mat1", 0, 8, 2, 1, Body::Material(kd_mat))),
        size_unknown(chunk(b"Mat1", 0, 8, 3, 1, Body::Material(material(2)))),
        size_unknown(chunk(b"Mat1", 0, 8, 4, 1, Body::Material(all_sections(material(3))))),
        size_unknown(shbx),
        size_unknown(chunk(b"Unit", 0, 1, 5, 1, Body::Unit(Unit { units: 2 }))),
        size_unknown(end()),
    ]);
    let bytes = write_binary(&f);
    let back = binary::read(&bytes).unwrap_or_else(|e| panic!("{e}"));
    assert!(back.warnings.is_empty(), "{:?}", back.warnings);
    assert_eq!(back.file, f);
    assert!(back.file.chunks.iter().all(|c| c.span.declared_size == -1));
    assert_eq!(write_binary(&back.file), bytes);
}

#[test]
fn a_camera_written_from_a_size_minus_one_read_gets_its_real_size() {
    let c = size_unknown(chunk(b"Came", 0, 1, 1, 0, Body::Camera(Camera { node: node("Cam", 0), rest: vec![9; 7], rest_flavour: Flavour::Binary })));
    let back = round_trip(&file(vec![c, end()]));
    assert_eq!(back.file.chunks[0].span.declared_size, (2 + 2 + 3 + 96 + 7) as i64);
}

#[test]
fn names_are_kept_byte_for_byte_in_any_code_page() {
    let mut g = node("", 0);
    g.name.text = "Caf\u{e9} \u{fc}ber".into();
    let f = file(vec![chunk(b"Grou", 0, 1, 1, 0, Body::Group(Group { node: g })), end()]);
    let bytes = write_binary(&f);
    assert!(bytes.windows(9).any(|w| w == b"Caf\xe9 \xfcber"));
    round_trip(&f);
    let mut g = node("", 0);
    g.name.text = "\u{263a}".into();
    let f = file(vec![chunk(b"Grou", 0, 1, 1, 0, Body::Group(Group { node: g })), end()]);
    assert_eq!(binary::write(&f).unwrap_err().kind(), ErrorKind::CannotWrite);
}

#[test]
fn the_synthetic_sphere_has_the_benchmark_shape() {
    let f = cobweb_scenes::synth::uv_sphere(16, 8);
    let back = round_trip(&f);
    let Body::PolH(m) = &back.file.chunks[0].body else { panic!() };
    assert_eq!(m.faces.len(), 16 * 8);
    assert_eq!(m.vertices.len(), 16 * 7 + 2);
    assert_eq!(m.faces.iter().filter(|f| f.corner_count == 3).count(), 32);
    assert!(m.corners.iter().all(|c| (c.vertex as usize) < m.vertices.len() && (c.uv as usize) < m.uvs.len()));
    let kinds: Vec<_> = back.file.chunks.iter().map(|c| c.header.kind.display()).collect();
    assert_eq!(kinds, ["PolH", "Unit", "Mat1", "END "]);
}

#[test]
fn a_scene_with_lights_cameras_and_unknown_scene_chunks_round_trips_and_keeps_its_tree() {
    // What a .scn holds beyond an object: scene-level chunks we do not know (kept raw), lights
    // and a camera, and a group owning a mesh with its material.
    let light = Light {
        node: node("Light", 1),
        kind: LightKind::Local,
        shadows: 1,
        shadow_type: Some(2),
        shadow_resolution: Some(1024),
        shadow_sharpness: Some(5),
        color: [1.0, 1.0, 0.9],
        angle: 0.0,
        hotspot: 0.0,
        falloff: 1,
    };
    let f = file(vec![
        chunk(b"ScnE", 0, 3, 1, 0, Body::Raw(Raw { flavour: Flavour::Binary, data: vec![0, 1, 2, 3, 4, 5, 6, 7] })),
        chunk(b"Came", 0, 2, 2, 0, Body::Camera(Camera { node: node("Camera", 0), rest: vec![0x80; 24], rest_flavour: Flavour::Binary })),
        chunk(b"Lght", 0, 5, 3, 0, Body::Light(light)),
        chunk(b"Grou", 0, 1, 4, 0, Body::Group(Group { node: node("Scene objects", 0) })),
        chunk(b"PolH", 0, 8, 5, 4, Body::PolH(square_with_hole(8))),
        chunk(b"Mat1", 0, 8, 6, 5, Body::Material(material(1))),
        chunk(b"Envi", 1, 0, 7, 3, Body::Raw(Raw { flavour: Flavour::Binary, data: b"fog".to_vec() })),
        end(),
    ]);
    let bytes = write_binary(&f);
    let back = binary::read(&bytes).unwrap();
    assert_eq!(back.file, f);
    assert_eq!(back.warnings.iter().map(|w| w.code).collect::<Vec<_>>(), ["unknown-chunk", "unknown-chunk"]);
    let (parents, orphans) = tree::parents(&back.file);
    assert!(orphans.is_empty());
    assert_eq!(parents, [None, None, None, None, Some(3), Some(4), Some(2), None]);
}

#[test]
fn a_fourth_transform_row_binary_cannot_store_is_reported_when_written() {
    let mut n = node("Skewed", 0);
    n.transform[3] = [0.0, 0.0, 0.5, 1.0];
    let f = file(vec![chunk(b"Grou", 0, 1, 1, 0, Body::Group(Group { node: n })), end()]);
    let w = binary::write(&f).unwrap();
    assert_eq!(w.warnings.iter().map(|w| w.code).collect::<Vec<_>>(), ["transform-row-dropped"]);
    let Body::Group(g) = &binary::read(&w.bytes).unwrap().file.chunks[0].body else { panic!() };
    assert_eq!(g.node.transform[3], [0.0, 0.0, 0.0, 1.0]);
}
