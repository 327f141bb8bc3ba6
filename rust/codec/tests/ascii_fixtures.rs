//! Fixtures for what no real ASCII file shows, built as models in code and written by the
//! project's writers. Each test says what it pins.

use crate::common;

use cobweb_codec::*;
use common::{chunk, corpus_file, end, file, material, node, square_with_hole};

/// Model → ASCII → model must give the same chunks, and writing again the same bytes.
fn ascii_round_trip(f: &File) -> (Vec<u8>, Decoded) {
    let w = ascii::write(f).unwrap_or_else(|e| panic!("write: {e}"));
    assert!(w.warnings.is_empty(), "{:?}", w.warnings);
    let back = ascii::read(&w.bytes).unwrap_or_else(|e| panic!("read back: {e}\n{}", String::from_utf8_lossy(&w.bytes)));
    assert!(back.warnings.is_empty(), "{:?}\n{}", back.warnings, String::from_utf8_lossy(&w.bytes));
    assert_eq!(back.file.chunks, f.chunks, "\n{}", String::from_utf8_lossy(&w.bytes));
    assert_eq!(ascii::write(&back.file).unwrap().bytes, w.bytes);
    (w.bytes, back)
}

/// And through binary: model → binary → ASCII → binary gives the first binary again.
fn binary_ascii_binary(f: &File) {
    let b1 = binary::write(f).unwrap_or_else(|e| panic!("binary write: {e}")).bytes;
    let a = ascii::write(&binary::read(&b1).unwrap().file).unwrap().bytes;
    let b2 = binary::write(&ascii::read(&a).unwrap().file).unwrap().bytes;
    assert!(b1 == b2, "binary → ASCII → binary changed the bytes");
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn a_hole_is_written_as_a_hole_line_after_its_face_and_reads_back() {
    let f = file(vec![chunk(b"PolH", 0, 8, 10, 0, Body::PolH(square_with_hole(8))), end()]);
    let (bytes, back) = ascii_round_trip(&f);
    let t = text(&bytes);
    assert!(t.contains("Faces 2\nFace verts 4 flags 16 mat 1\n<0,0> <1,1> <2,2> <3,3> \nHole verts 4\n<4,0> <5,1> <6,2> <7,3> \nDrawFlags 64\n"), "{t}");
    let Body::PolH(m) = &back.file.chunks[0].body else { panic!() };
    assert!(m.faces[1].is_hole());
    assert_eq!(m.outline_of(1), Some(0));
    binary_ascii_binary(&f);
}

#[test]
fn polh_versions_2_to_7_keep_drawflags_and_radiosity_exactly_where_their_version_has_them() {
    for minor in 2..=8 {
        let f = file(vec![chunk(b"PolH", 0, minor, 10, 0, Body::PolH(square_with_hole(minor))), end()]);
        let (bytes, _) = ascii_round_trip(&f);
        let t = text(&bytes);
        assert_eq!(t.contains("DrawFlags"), minor >= 5, "V0.0{minor}");
        assert_eq!(t.contains("Radiosity Quality: 3"), minor == 6 || minor == 7, "V0.0{minor}");
        binary_ascii_binary(&f);
    }
}

#[test]
fn material_with_environment_texture_and_bump_sections_round_trips_with_length_prefixed_paths() {
    let mut m = material(1);
    m.environment = Some(EnvironmentMap { flags: 3, path: b"C:\\maps\\sky 2.bmp".to_vec() });
    m.texture = Some(TextureMap { flags: 2, path: b"48D:\\WINXPP Program Files\\tex.jpg".to_vec(), offset: [0.25, -0.5], repeat: [2.0, 3.0] });
    m.bump = Some(BumpMap { map: TextureMap { flags: 2, path: b"bump\nwith newline.bmp".to_vec(), offset: [0.0, 0.0], repeat: [1.0, 1.0] }, amplitude: 0.7 });
    let f = file(vec![chunk(b"PolH", 0, 8, 10, 0, Body::PolH(square_with_hole(8))), chunk(b"Mat1", 0, 8, 11, 10, Body::Material(m)), end()]);
    let (bytes, _) = ascii_round_trip(&f);
    let t = text(&bytes);
    assert!(t.contains("environment: 17C:\\maps\\sky 2.bmp\nflags 3\n"), "{t}");
    assert!(t.contains("texture: 3348D:\\WINXPP Program Files\\tex.jpg\noffset 0.25,-0.5 repeats 2,3 flags 2\n"), "{t}");
    assert!(t.contains("offset 0,0 repeats 1,1 amp 0.7 flags 2\n"), "{t}");
    binary_ascii_binary(&f);
}

#[test]
fn truespace_7_kd_is_written_after_ior_and_read_back() {
    let mut m = material(0);
    m.kd = Some(0.6);
    let f = file(vec![chunk(b"Mat1", 0, 8, 11, 0, Body::Material(m)), end()]);
    let (bytes, _) = ascii_round_trip(&f);
    assert!(text(&bytes).contains("alpha 1  ka 0.1  ks 0.5  exp 0.3  ior 1.5  kd 0.6\n"));
    binary_ascii_binary(&f);
}

fn procedural(p: Procedural) -> Material {
    let mut m = material(0);
    m.is_procedural_chunk = true;
    m.procedural = Some(p);
    m
}

#[test]
fn prtx_granite_marble_and_wood_use_the_documents_ascii_layout() {
    let granite = Granite {
        reserved: 0,
        colors: [[0.1, 0.2, 0.3, 1.0], [0.4, 0.5, 0.6, 1.0], [0.7, 0.8, 0.9, 1.0], [1.0, 1.0, 1.0, 0.5]],
        amounts: [0.25, 0.25, 0.25, 0.25],
        sharpness: 0.5,
        scale: [1.0, 2.0, 3.0],
        seed: 1234,
    };
    let marble = Marble { reserved: 7, stone: [0.9, 0.9, 0.85, 1.0], vein: [0.2, 0.2, 0.3, 1.0], sharpness: 0.6, scale: [1.5, 1.5, 1.5], turbulence: 5, grain: 1, seed: 7 };
    let wood = Wood {
        reserved: 0,
        spring: [0.8, 0.6, 0.4, 1.0],
        summer: [0.5, 0.3, 0.1, 1.0],
        ratio: 0.5,
        ring_density: 4.0,
        ring_width_variation: 0.3,
        ring_shape_variation: 0.2,
        center: [1.0, 1.0, 1.0],
        scale: [1.0, 1.0, 2.0],
        grain: 4,
        seed: 99,
    };
    let f = file(vec![
        chunk(b"PrTx", 0, 1, 1, 0, Body::Material(procedural(Procedural::Granite(granite)))),
        chunk(b"PrTx", 0, 1, 2, 0, Body::Material(procedural(Procedural::Marble(marble)))),
        chunk(b"PrTx", 0, 1, 3, 0, Body::Material(procedural(Procedural::Wood(wood)))),
        end(),
    ]);
    let (bytes, _) = ascii_round_trip(&f);
    let t = text(&bytes);
    assert!(t.contains("granite:\nrgba1 0.1,0.2,0.3,1 rgba2 0.4,0.5,0.6,1\nrgba3 0.7,0.8,0.9,1 rgba4 1,1,1,0.5\namount1 0.25 amount2 0.25 amount3 0.25 amount4 0.25\nsharpness 0.5 scale 1,2,3 seed 1234\n"), "{t}");
    assert!(t.contains("marble: reserved 7\nstonergba 0.9,0.9,0.85,1 veinrgba 0.2,0.2,0.3,1\nsharpness 0.6 scale 1.5,1.5,1.5\nturbulence 5 grain 1 seed 7\n"), "{t}");
    assert!(t.contains("wood:\nspringrgba 0.8,0.6,0.4,1 summerrgba 0.5,0.3,0.1,1\nldratio 0.5 rdensity 4 rwidthvar 0.3 rshapevar 0.2\ncenter 1,1,1 scale 1,1,2\ngrain 4 seed 99\n"), "{t}");
    binary_ascii_binary(&f);
}

fn light(kind: LightKind, shadows: i16, shadow_type: Option<i16>, resolution: Option<i16>, sharpness: Option<i16>) -> Light {
    Light {
        node: node("Light", 1),
        kind,
        shadows,
        shadow_type,
        shadow_resolution: resolution,
        shadow_sharpness: sharpness,
        color: [1.0, 0.9, 0.8],
        angle: 45.0,
        hotspot: 30.0,
        falloff: 2,
    }
}

#[test]
fn lights_and_cameras_round_trip_including_a_camera_body_that_came_from_binary() {
    let f = file(vec![
        chunk(b"Lght", 0, 4, 1, 0, Body::Light(light(LightKind::Spot, 1, Some(2), Some(256), Some(3)))),
        chunk(b"Lght", 0, 3, 2, 0, Body::Light(light(LightKind::Infinite, 0, None, None, None))),
        chunk(b"Lght", 0, 4, 3, 0, Body::Light(light(LightKind::Other(9), 1, Some(1), None, Some(1)))),
        chunk(b"Came", 0, 1, 4, 0, Body::Camera(Camera { node: node("Camera", 0), rest: vec![1, 2, 3, 0xff], rest_flavour: Flavour::Binary })),
        chunk(b"Came", 0, 1, 5, 0, Body::Camera(Camera { node: node("Camera", 1), rest: b"Focal 35\n".to_vec(), rest_flavour: Flavour::Ascii })),
        chunk(b"Bone", 0, 1, 6, 0, Body::Bone(Bone { node: node("Bone", 0), rest: vec![], rest_flavour: Flavour::Binary })),
        end(),
    ]);
    let (bytes, _) = ascii_round_trip(&f);
    let t = text(&bytes);
    assert!(t.contains("Light type spot\nShadows 1 shadow type 2 resolution 256 sharpness 3\nrgb 1,0.9,0.8\nangle 45 hotspot 30 falloff 2\n"), "{t}");
    assert!(t.contains("BinaryData:01 02 03 ff \n"), "{t}");
}

#[test]
fn lights_written_by_the_binary_writer_survive_a_trip_through_ascii() {
    let f = file(vec![chunk(b"Lght", 0, 4, 1, 0, Body::Light(light(LightKind::Spot, 1, Some(2), Some(256), Some(3)))), end()]);
    binary_ascii_binary(&f);
}

/// A hand-written `.scn`-style scene: two objects in a group, a light, and a chunk type nobody
/// knows (`Scne`), which must be kept verbatim and written back unchanged.
const SCENE: &str = "Caligari V00.01ALH             \n\
Grou V0.01 Id 1 Parent 0 Size 00000000\n\
Name Scene\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\
Scne V0.03 Id 2 Parent 0 Size 00000000\n\
Fog on 0.5 0.5 0.5\nBackground \"sky.bmp\"\n\
PolH V0.08 Id 3 Parent 1 Size 00000000\n\
Name Tri\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\
World Vertices 3\n0 0 0\n1 0 0\n0 1 0\nTexture Vertices 1\n0 0\nFaces 1\nFace verts 3 flags 0 mat 0\n<0,0> <1,0> <2,0> \nDrawFlags 0\n\
PolH V0.08 Id 4 Parent 1 Size 00000000\n\
Name Tri,1\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 5\n0 1 0 0\n0 0 1 0\n0 0 0 1\n\
World Vertices 3\n0 0 0\n1 0 0\n0 1 0\nTexture Vertices 1\n0 0\nFaces 1\nFace verts 3 flags 0 mat 0\n<0,0> <1,0> <2,0> \nDrawFlags 0\n\
Lght V0.04 Id 5 Parent 0 Size 00000000\n\
Name Sun\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 10\n0 0 0 1\n\
Light type infinite\nShadows 0\nrgb 1,1,1\nangle 0 hotspot 0 falloff 0\n\
END  V1.00 Id 0 Parent 0 Size        0";

#[test]
fn a_scene_with_an_unknown_chunk_keeps_it_verbatim_and_warns_about_sizes_not_data() {
    let d = ascii::read(SCENE.as_bytes()).unwrap();
    let kinds: Vec<String> = d.file.chunks.iter().map(|c| c.header.kind.display()).collect();
    assert_eq!(kinds, ["Grou", "Scne", "PolH", "PolH", "Lght", "END "]);
    let Body::Raw(r) = &d.file.chunks[1].body else { panic!("{:?}", d.file.chunks[1].body) };
    assert_eq!(r.flavour, Flavour::Ascii);
    assert_eq!(r.data, b"Fog on 0.5 0.5 0.5\nBackground \"sky.bmp\"\n");
    let unknown: Vec<_> = d.warnings.iter().filter(|w| w.code == "unknown-chunk").collect();
    assert_eq!(unknown.len(), 1);
    assert_eq!(unknown[0].place.chunk, Some((ChunkType(*b"Scne"), 2)));
    assert_eq!(unknown[0].place.line, 13);
    // All sizes were written as 0: each is stale, each chunk still read.
    assert_eq!(d.warnings.iter().filter(|w| w.code == "stale-size").count(), 5);
    let again = ascii::write(&d.file).unwrap();
    let back = ascii::read(&again.bytes).unwrap();
    assert_eq!(back.file.chunks, d.file.chunks);
    // The meshes' text (`0 0 0`, not trueSpace's `0.000000 0.000000 0.000000`) goes back as
    // written, with the size it was given; the other chunks get their true sizes.
    let kept: Vec<_> = d.file.chunks.iter().filter(|c| c.original.is_some()).map(|c| (c.header.kind, c.header.id)).collect();
    assert_eq!(kept, [(ChunkType::POLH, 3), (ChunkType::POLH, 4)]);
    let warned: Vec<_> = back.warnings.iter().map(|w| (w.code, w.place.chunk)).collect();
    assert_eq!(warned, [(WarningCode::UnknownChunk, Some((ChunkType(*b"Scne"), 2))), (WarningCode::StaleSize, Some(kept[0])), (WarningCode::StaleSize, Some(kept[1]))]);
    assert!(matches!(back.file.chunks[4].body, Body::Light(_)));
    // ASCII text cannot become binary: converting says which chunk it dropped.
    let b = binary::write(&d.file).unwrap();
    let dropped: Vec<_> = b.warnings.iter().filter(|w| w.code == "dropped-chunk").map(|w| w.place.chunk).collect();
    assert_eq!(dropped, [Some((ChunkType(*b"Scne"), 2))]);
}

#[test]
fn crlf_input_reads_to_the_same_model_as_lf_input() {
    let lf = ascii::read(SCENE.as_bytes()).unwrap();
    let crlf_text = SCENE.replace('\n', "\r\n");
    let crlf = ascii::read(crlf_text.as_bytes()).unwrap();
    assert!(crlf.warnings.iter().any(|w| w.code == "crlf"));
    // Raw text, and text kept beside a typed body, is kept as it was (with its CRs); every
    // typed body is identical.
    for (a, b) in lf.file.chunks.iter().zip(&crlf.file.chunks) {
        if !matches!(a.body, Body::Raw(_)) {
            assert_eq!((a.header, &a.body, a.original.is_some()), (b.header, &b.body, b.original.is_some()));
        }
    }
    assert_eq!(lf.file.chunks.len(), crlf.file.chunks.len());
}

#[test]
fn crlf_with_sizes_that_were_right_before_the_conversion_gives_no_stale_size_warnings() {
    let f = file(vec![chunk(b"PolH", 0, 8, 10, 0, Body::PolH(square_with_hole(8))), chunk(b"Unit", 0, 1, 11, 10, Body::Unit(Unit { units: 2 })), end()]);
    let lf = ascii::write(&f).unwrap().bytes;
    let crlf = text(&lf).replace('\n', "\r\n");
    let d = ascii::read(crlf.as_bytes()).unwrap();
    let codes: Vec<_> = d.warnings.iter().map(|w| w.code).collect();
    assert_eq!(codes, ["crlf"]);
    assert_eq!(d.file.chunks, f.chunks);
}

#[test]
fn raw_binary_chunks_are_dropped_from_ascii_output_with_a_warning_naming_them() {
    let f = file(vec![
        chunk(b"Zzzz", 0, 1, 42, 0, Body::Raw(Raw { flavour: Flavour::Binary, data: vec![1, 2, 3] })),
        chunk(b"Unit", 0, 1, 43, 0, Body::Unit(Unit { units: 1 })),
        end(),
    ]);
    let w = ascii::write(&f).unwrap();
    assert_eq!(w.warnings.len(), 1);
    assert_eq!(w.warnings[0].code, "dropped-chunk");
    assert_eq!(w.warnings[0].place.chunk, Some((ChunkType(*b"Zzzz"), 42)));
    assert!(w.warnings[0].message.contains("Zzzz") && w.warnings[0].message.contains("42"));
    let back = ascii::read(&w.bytes).unwrap();
    assert_eq!(back.file.chunks.len(), 2);
}

#[test]
fn a_known_type_with_an_unknown_version_is_read_as_the_nearest_known_one_with_a_warning() {
    let src = "Caligari V00.01ALH             \nUnit V0.02 Id 1 Parent 0 Size 00000009\nUnits 2\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = ascii::read(src.as_bytes()).unwrap();
    assert_eq!(d.file.chunks[0].body, Body::Unit(Unit { units: 2 }));
    assert_eq!(d.warnings[0].code, "unknown-version");
    assert!(d.warnings[0].message.contains("read as V0.01"), "{}", d.warnings[0].message);
    assert_eq!(ascii::write(&d.file).unwrap().bytes, src.as_bytes());
}

#[test]
fn a_known_type_with_an_unknown_version_that_does_not_read_as_the_nearest_is_kept_as_text() {
    let src = "Caligari V00.01ALH             \nUnit V0.02 Id 1 Parent 0 Size 00000019\nMetres per unit 2\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = ascii::read(src.as_bytes()).unwrap();
    assert_eq!(d.file.chunks[0].body, Body::Raw(Raw { flavour: Flavour::Ascii, data: b"Metres per unit 2\n".to_vec() }));
    assert_eq!(d.warnings[0].code, "unknown-version");
    assert_eq!(ascii::write(&d.file).unwrap().bytes, src.as_bytes());
}

fn shader_box(color: Vec3) -> ShaderBox {
    ShaderBox {
        records: vec![ShaderRecord {
            class: 0,
            name: b"plain".to_vec(),
            long_name: None,
            params: vec![ShaderParam { name: b"colour".to_vec(), value: ShaderValue::Color(color) }],
            flags: Some(3),
        }],
    }
}

#[test]
fn values_truespaces_ascii_would_lose_get_a_lossless_spelling_and_the_rest_its_usual_one() {
    let mut plate = square_with_hole(8);
    plate.node.name = Name { text: "Sphere,3".into(), dupecount: 0 };
    plate.vertices[0] = [-0.0, 1.5, 0.1];
    let mut literal = square_with_hole(8);
    literal.node.name = Name { text: "NoName".into(), dupecount: 0 };
    let mut empty = square_with_hole(8);
    empty.node.name = Name { text: String::new(), dupecount: 1 };
    let mut faceted = material(0);
    faceted.facet = Facet::Faceted;
    faceted.auto_angle = 30;
    let f = file(vec![
        chunk(b"PolH", 0, 8, 1, 0, Body::PolH(plate)),
        chunk(b"PolH", 0, 8, 2, 0, Body::PolH(literal)),
        chunk(b"PolH", 0, 8, 3, 0, Body::PolH(empty)),
        chunk(b"Mat1", 0, 8, 4, 3, Body::Material(faceted)),
        // 88/255 is what trueSpace reads for `88`: the usual integer form.
        chunk(b"ShBx", 0, 4, 5, 4, Body::ShaderBox(shader_box([88.0 / 255.0, 1.0, 0.0]))),
        // 0.8000001 is no k/255: floats with a decimal point, so they cannot pass for 0-255.
        chunk(b"ShBx", 0, 4, 6, 4, Body::ShaderBox(shader_box([f32::from_bits(0x3f4c_ccce), 1.0, 0.0]))),
        end(),
    ]);
    let (bytes, _) = ascii_round_trip(&f);
    let t = text(&bytes);
    assert!(t.contains("Name \"Sphere,3\",0\n"), "{t}");
    assert!(t.contains("Name \"NoName\",0\n"), "{t}");
    assert!(t.contains("Name NoName,1\n"), "{t}");
    assert!(t.contains("World Vertices 8\n-0.000000 1.500000 0.100000\n"), "{t}");
    assert!(t.contains("shader: phong  facet: faceted,30\n"), "{t}");
    assert!(t.contains("colour: color (88, 255, 0)\n"), "{t}");
    assert!(t.contains("colour: color (0.8000001, 1.0, 0.0)\n"), "{t}");
    binary_ascii_binary(&f);
}

#[test]
fn a_size_of_minus_one_means_unknown_and_is_no_stale_size() {
    let src = "Caligari V00.01ALH             \nUnit V0.01 Id 1 Parent 0 Size -1\nUnits 2\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = ascii::read(src.as_bytes()).unwrap();
    assert!(d.warnings.is_empty(), "{:?}", d.warnings);
    assert_eq!(d.file.chunks[0].span.declared_size, -1);
    assert_eq!(d.file.chunks[0].body, Body::Unit(Unit { units: 2 }));
}

#[test]
fn kept_text_that_would_read_as_a_chunk_header_is_refused_by_the_writer() {
    let data = b"Fog 1\nPolH V0.08 Id 1 Parent 0 Size 00000010\n".to_vec();
    let f = file(vec![chunk(b"Zzzz", 0, 1, 9, 0, Body::Raw(Raw { flavour: Flavour::Ascii, data })), end()]);
    let e = ascii::write(&f).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::CannotWrite);
    assert_eq!(e.place.chunk, Some((ChunkType(*b"Zzzz"), 9)));
}

#[test]
fn msvc_forms_of_nan_and_infinity_read_as_those_values_and_go_back_as_written() {
    // trueSpace is an MSVC program: a degenerate object's NaNs and infinities come out of its
    // printf as `-1.#IND00`, `1.#QNAN0`, `1.#INF00`. Read as text they lost the vertex (and so
    // every face after it named the wrong one) or the whole centre.
    let f = file(vec![chunk(b"PolH", 0, 8, 10, 0, Body::PolH(square_with_hole(8))), end()]);
    let written = text(&ascii::write(&f).unwrap().bytes);
    let first_vertex = written.lines().skip_while(|l| !l.starts_with("World Vertices")).nth(1).expect("a vertex line").to_string();
    let center = written.lines().find(|l| l.starts_with("center")).expect("a center line").to_string();
    let edited = written.replacen(&first_vertex, "1.#QNAN0 -1.#IND00 1.#INF00", 1).replacen(&center, "center 0 -1.#INF 0", 1);
    let read = ascii::read(edited.as_bytes()).expect("reads");
    // Only the Size the edit made stale is said.
    assert!(read.warnings.iter().all(|w| w.code == WarningCode::StaleSize), "{:?}", read.warnings);
    let Body::PolH(m) = &read.file.chunks[0].body else { panic!() };
    assert_eq!(m.vertices[0].map(f32::to_bits), [0x7fc0_0000, 0xffc0_0000, f32::INFINITY.to_bits()]);
    assert_eq!(m.node.axes.center[1], f32::NEG_INFINITY);
    let Body::PolH(want) = &f.chunks[0].body else { panic!() };
    assert_eq!(m.vertices.len(), want.vertices.len());
    // Back as written, and the bits through binary.
    assert_eq!(text(&ascii::write(&read.file).unwrap().bytes), edited);
    let through = binary::read(&binary::write(&read.file).unwrap().bytes).unwrap().file;
    let Body::PolH(b) = &through.chunks[0].body else { panic!() };
    assert_eq!(b.vertices[0].map(f32::to_bits), m.vertices[0].map(f32::to_bits));
}

#[test]
fn a_real_mesh_of_a_later_version_with_a_line_we_do_not_know_keeps_its_geometry_and_its_text() {
    // The spider's PolH V0.06 made V0.09, with a line after its radiosity quality that no
    // version we know has (what a later trueSpace might add): read field by field as V0.08,
    // warned, the line kept. Every vertex and face comes through; the text goes back as it was.
    let clean = ascii::read(&corpus_file("assimp/spider_4_3_ascii.cob")).unwrap();
    let text = String::from_utf8(corpus_file("assimp/spider_4_3_ascii.cob")).unwrap();
    let text = text.replacen("PolH V0.06 Id 211536116", "PolH V0.09 Id 211536116", 1).replacen("Radiosity Quality: 0\n", "Radiosity Quality: 0\nSmoothing groups 0\n", 1);
    let d = ascii::read(text.as_bytes()).unwrap();
    let (Body::PolH(got), Body::PolH(want)) = (&d.file.chunks[0].body, &clean.file.chunks[0].body) else { panic!("{:?}", d.warnings) };
    assert_eq!((&got.vertices, &got.uvs, &got.faces, &got.corners), (&want.vertices, &want.uvs, &want.faces, &want.corners));
    assert_eq!(d.warnings.iter().filter(|w| w.code == WarningCode::UnknownVersion).count(), 1, "{:?}", d.warnings);
    assert!(d.warnings.iter().any(|w| w.message.contains("Smoothing groups")), "the line is named: {:?}", d.warnings);
    assert_eq!(ascii::write(&d.file).unwrap().bytes, text.as_bytes());
    let bin = binary::read(&binary::write(&d.file).unwrap().bytes).unwrap();
    assert_eq!(bin.file.chunks[0].header.minor, 8, "binary names the layout it holds");
}
