//! Hand-made files for what no corpus file shows: holes, PrTx, lights, cameras, BMP/TGA
//! textures with placement, bump maps, shader-box shaders, sheared and mirrored groups,
//! degenerate faces. Every GLB is also written for the Khronos validator.

use crate::common;

use cobweb_codec::*;
use cobweb_gltf::{to_glb, Image, NoTextures, TextureSet};
use common::*;

use cobweb_testkit::IDENTITY;

/// A chunk of version 0.08 (the layout of every type these fixtures use).
fn chunk(kind: ChunkType, id: u32, parent: u32, body: Body) -> Chunk {
    cobweb_testkit::chunk(&kind.0, 0, 8, id, parent, body)
}

fn prefix(name: &str, dupecount: i16, transform: Transform) -> NodePrefix {
    NodePrefix { name: Name { text: name.into(), dupecount }, axes: LocalAxes::default(), transform }
}

/// Polygons counter-clockwise seen from outside, stored reversed as trueSpace does.
fn polh(name: &str, transform: Transform, vertices: Vec<Vec3>, polys: &[(bool, u16, Vec<i32>)]) -> PolyMesh {
    let mut faces = Vec::new();
    let mut corners = Vec::new();
    for (hole, mat, vs) in polys {
        faces.push(FaceEntry { flags: if *hole { FaceEntry::HOLE } else { 0 }, material: *mat, first_corner: corners.len() as u32, corner_count: vs.len() as u16 });
        corners.extend(vs.iter().rev().map(|&v| Corner { vertex: v, uv: v }));
    }
    let uvs = vertices.iter().map(|p| [p[0] * 0.5 + 0.5, p[1] * 0.5 + 0.5]).collect();
    PolyMesh { node: prefix(name, 0, transform), vertices, uvs, faces, corners, draw_flags: Some(0), radiosity_quality: None }
}

fn material(number: u16, shader: Shader, facet: Facet) -> Material {
    Material::plain(number, shader, facet, [0.6, 0.4, 0.2])
}

fn cube(name: &str, transform: Transform, mats: [u16; 6]) -> PolyMesh {
    let v = (0..8).map(|i| [if i & 1 == 0 { -1.0 } else { 1.0 }, if i & 2 == 0 { -1.0 } else { 1.0 }, if i & 4 == 0 { -1.0 } else { 1.0 }]).collect();
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    polh(name, transform, v, &quads.iter().zip(mats).map(|(q, m)| (false, m, q.to_vec())).collect::<Vec<_>>())
}

fn image_bytes(format: image::ImageFormat, gradient: bool) -> Vec<u8> {
    let img = image::RgbImage::from_fn(8, 8, |x, y| if gradient { image::Rgb([(x * 30) as u8, (y * 30) as u8, 90]) } else { image::Rgb([200, 30, 30]) });
    let mut out = std::io::Cursor::new(Vec::new());
    image::DynamicImage::ImageRgb8(img).write_to(&mut out, format).expect("encode");
    out.into_inner()
}

fn shader_box(color: (&str, &str, Vec<ShaderParam>), reflectance: (&str, &str, Vec<ShaderParam>)) -> ShaderBox {
    let rec = |class: u8, (short, long, params): (&str, &str, Vec<ShaderParam>)| ShaderRecord {
        class,
        name: short.as_bytes().to_vec(),
        long_name: Some(long.as_bytes().to_vec()),
        params,
        flags: Some(3),
    };
    ShaderBox {
        records: vec![rec(0, color), rec(1, ("none", "none", vec![])), rec(2, reflectance), rec(3, ("none", "none", vec![]))],
    }
}

fn param(name: &str, value: ShaderValue) -> ShaderParam {
    ShaderParam { name: name.as_bytes().to_vec(), value }
}

/// A scene with a bit of everything glTF can show.
fn everything() -> File {
    let mut chunks = Vec::new();
    // A group with a shear (not a TRS) and a mirrored group inside it.
    let mut shear = IDENTITY;
    shear[0][1] = 0.5;
    shear[0][3] = 4.0;
    chunks.push(chunk(ChunkType::GROU, 10, 0, Body::Group(Group { node: prefix("Sheared", 0, shear) })));
    chunks.push(chunk(ChunkType::UNIT, 11, 10, Body::Unit(Unit { units: 1 })));
    // Textured (BMP through Mat1 t:, with placement; TGA bump) and transparent flat faces.
    let mut m0 = material(0, Shader::Phong, Facet::Faceted);
    m0.texture = Some(TextureMap { flags: 2, path: b"D:\\tS\\Textures\\Bricks.BMP".to_vec(), offset: [0.25, 0.5], repeat: [2.0, 3.0] });
    m0.bump = Some(BumpMap { map: TextureMap { flags: 2, path: b"C:\\maps\\bumps.tga".to_vec(), offset: [0.0, 0.0], repeat: [1.0, 1.0] }, amplitude: 0.5 });
    m0.ior = 1.33;
    let mut m1 = material(1, Shader::Flat, Facet::Smooth);
    m1.alpha = 0.5;
    let mut in_shear = shear;
    in_shear[1][3] = 1.0;
    chunks.push(chunk(ChunkType::POLH, 20, 10, Body::PolH(cube("Box", in_shear, [0, 0, 1, 1, 0, 1]))));
    chunks.push(chunk(ChunkType::MAT1, 21, 20, Body::Material(m0)));
    chunks.push(chunk(ChunkType::MAT1, 22, 20, Body::Material(m1)));
    // A mirrored child (negative determinant), two materials from shader boxes: a constant
    // (unlit) one and a texture-map one naming a PNG, plus faces naming a missing material.
    let mut mirror = shear;
    mirror[2][2] = -1.0;
    mirror[2][3] = 2.0;
    chunks.push(chunk(ChunkType::POLH, 30, 10, Body::PolH(cube("Box", mirror, [0, 0, 1, 1, 7, 7]))));
    chunks.push(chunk(ChunkType::MAT1, 31, 30, Body::Material(material(0, Shader::Metal, Facet::Auto))));
    chunks.push(chunk(
        ChunkType::SHBX,
        32,
        31,
        Body::ShaderBox(shader_box(("plain", "plain color", vec![param("colour", ShaderValue::Color([0.1, 0.8, 0.3]))]), ("constant", "constant", vec![]))),
    ));
    chunks.push(chunk(ChunkType::MAT1, 33, 30, Body::Material(material(1, Shader::Phong, Facet::Auto))));
    chunks.push(chunk(
        ChunkType::SHBX,
        34,
        33,
        Body::ShaderBox(shader_box(
            (
                "caligari texture",
                "texture map",
                vec![param("file name", ShaderValue::String(b"face.png".to_vec())), param("S repeat", ShaderValue::Float(1.0)), param("T repeat", ShaderValue::Float(1.0))],
            ),
            (
                "caligari phong",
                "caligari phong",
                vec![param("specular factor", ShaderValue::Float(0.3)), param("exponent", ShaderValue::Float(20.0)), param("specular colour", ShaderValue::Color([1.0, 0.9, 0.8]))],
            ),
        )),
    ));
    // A marble PrTx on an octagon prism with a hole through it.
    let mut oct = Vec::new();
    for ring in [1.0f32, 0.4] {
        for z in [1.0f32, -1.0] {
            for k in 0..8 {
                let a = k as f32 / 8.0 * std::f32::consts::TAU;
                oct.push([ring * a.cos(), ring * a.sin(), z]);
            }
        }
    }
    let ring = |base: i32, rev: bool| {
        let mut v: Vec<i32> = (0..8).map(|k| base + k).collect();
        if rev {
            v.reverse();
        }
        v
    };
    let mut polys = vec![(false, 0, ring(0, false)), (true, 0, ring(16, true)), (false, 0, ring(8, true)), (true, 0, ring(24, false))];
    for k in 0..8 {
        let n = (k + 1) % 8;
        polys.push((false, 0, vec![8 + k, 8 + n, n, k]));
        polys.push((false, 0, vec![16 + k, 16 + n, 24 + n, 24 + k]));
    }
    let mut t = IDENTITY;
    t[0][3] = -4.0;
    chunks.push(chunk(ChunkType::POLH, 40, 0, Body::PolH(polh("Marble", t, oct, &polys))));
    let mut marble = material(0, Shader::Phong, Facet::Auto);
    marble.is_procedural_chunk = true;
    marble.procedural = Some(Procedural::Marble(Marble { reserved: 0, stone: [0.9, 0.9, 0.85, 1.0], vein: [0.2, 0.2, 0.3, 1.0], sharpness: 0.5, scale: [1.0; 3], turbulence: 4, grain: 1, seed: 3 }));
    chunks.push(chunk(ChunkType::PRTX, 41, 40, Body::Material(marble)));
    // Lights of the three kinds and a camera.
    for (i, kind) in [LightKind::Infinite, LightKind::Local, LightKind::Spot].into_iter().enumerate() {
        let mut t = IDENTITY;
        t[2][3] = 5.0 + i as f32;
        chunks.push(chunk(
            ChunkType::LGHT,
            50 + i as u32,
            0,
            Body::Light(Light { node: prefix("Light", i as i16, t), kind, shadows: 0, shadow_type: None, shadow_resolution: None, shadow_sharpness: None, color: [1.0, 0.9, 0.8], angle: 40.0, hotspot: 20.0, falloff: 0 }),
        ));
    }
    chunks.push(chunk(ChunkType::CAME, 60, 0, Body::Camera(Camera { node: prefix("Camera", 0, IDENTITY), rest: vec![], rest_flavour: Flavour::Binary })));
    chunks.push(Chunk { header: ChunkHeader { kind: ChunkType::END, major: 1, minor: 0, id: 0, parent: 0 }, span: Span::default(), body: Body::End, original: None });
    File { flavour: Flavour::Binary, chunks, extras: Default::default() }
}

fn images() -> TextureSet {
    TextureSet::new(vec![
        Image { name: "bricks.bmp".into(), bytes: image_bytes(image::ImageFormat::Bmp, true) },
        Image { name: "BUMPS.TGA".into(), bytes: image_bytes(image::ImageFormat::Tga, true) },
        Image { name: "face.png".into(), bytes: image_bytes(image::ImageFormat::Png, false) },
    ])
}

#[test]
fn a_scene_with_everything_converts_with_extensions() {
    let out = to_glb(&everything(), &images()).expect("converts");
    save("fixture-everything.glb", &out.bytes);
    let doc = json_of(&out.bytes);
    let used: Vec<&str> = doc["extensionsUsed"].as_array().expect("extensions").iter().map(|v| v.as_str().expect("name")).collect();
    for ext in ["KHR_lights_punctual", "KHR_materials_unlit", "KHR_materials_ior", "KHR_materials_specular", "KHR_texture_transform"] {
        assert!(used.contains(&ext), "{ext} missing from {used:?}");
    }
    assert_eq!(doc["extensions"]["KHR_lights_punctual"]["lights"].as_array().expect("lights").len(), 3);
    assert_eq!(doc["cameras"].as_array().expect("cameras").len(), 1);
    // BMP and TGA (bump → normal map) became PNG; the PNG stayed as it was.
    let images = doc["images"].as_array().expect("images");
    assert_eq!(images.len(), 3);
    assert!(images.iter().all(|i| i["mimeType"] == "image/png"));
    let textured = doc["materials"].as_array().expect("materials").iter().find(|m| m["normalTexture"].is_object()).expect("bumped material");
    let tt = &textured["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"];
    assert_eq!(tt["scale"], serde_json::json!([2.0, 3.0]));
    assert_eq!(tt["offset"], serde_json::json!([0.25, -2.5]), "V offset re-expressed for flipped V");
    // Names made unique: the two "Box" objects.
    let names: Vec<&str> = doc["nodes"].as_array().expect("nodes").iter().filter_map(|n| n["name"].as_str()).collect();
    assert!(names.contains(&"Box") && names.contains(&"Box.2"), "{names:?}");
    assert!(out.warnings.iter().any(|w| w.code == "missing-material"), "faces naming material 7");
}

/// An 8×8 RGBA image in `format`: red inside a disc, outside it the alpha `outside` and
/// (`gradient`) alpha rising across the image instead.
fn alpha_image(format: image::ImageFormat, outside: u8, gradient: bool) -> Vec<u8> {
    let img = image::RgbaImage::from_fn(8, 8, |x, y| {
        let inside = (x as f32 - 3.5).powi(2) + (y as f32 - 3.5).powi(2) < 9.0;
        let a = if gradient { (x * 32 + 16) as u8 } else if inside { 255 } else { outside };
        image::Rgba([220, 20, 20, a])
    });
    let mut out = std::io::Cursor::new(Vec::new());
    image::DynamicImage::ImageRgba8(img).write_to(&mut out, format).expect("encode");
    out.into_inner()
}

#[test]
fn a_textures_alpha_cuts_out_or_blends_the_surface_and_an_overlay_shows_the_colour_through() {
    // One cube per case, each with a Mat1 `t:` texture (flags 2 = TXTR_USE; 3 adds OVERLAY).
    // The label twice: as an overlay (composited) and, after it, plainly (cut out as it is).
    let cases: [(&str, &str, u8, &str); 10] = [
        ("leaf", "leaf.tga", 2, "MASK"),
        ("glass", "glass.png", 2, "BLEND"),
        ("zeroed", "zeroed.tga", 2, "OPAQUE"),
        ("label", "label.tga", 3, "OPAQUE"),
        ("bricks", "bricks.bmp", 2, "OPAQUE"),
        ("photo", "photo.jpg", 2, "OPAQUE"),
        ("sticker", "label.tga", 2, "MASK"),
        // GIF, which 3DS models brought into trueSpace named (trueSpace 3 could not show it).
        ("flag", "flag.gif", 2, "MASK"),
        // One image missing, as an overlay and then plainly: said once.
        ("lost", "gone.tga", 3, "OPAQUE"),
        ("lost again", "gone.tga", 2, "OPAQUE"),
    ];
    let mut chunks = Vec::new();
    for (k, (object, name, flags, _)) in cases.iter().enumerate() {
        let id = 100 + 10 * k as u32;
        let mut t = IDENTITY;
        t[0][3] = 3.0 * k as f32;
        chunks.push(chunk(ChunkType::POLH, id, 0, Body::PolH(cube(object, t, [0; 6]))));
        let mut m = material(0, Shader::Phong, Facet::Faceted);
        m.texture = Some(TextureMap { flags: *flags, path: format!("C:\\maps\\{name}").into_bytes(), offset: [0.0, 0.0], repeat: [1.0, 1.0] });
        chunks.push(chunk(ChunkType::MAT1, id + 1, id, Body::Material(m)));
    }
    chunks.push(Chunk { header: ChunkHeader { kind: ChunkType::END, major: 1, minor: 0, id: 0, parent: 0 }, span: Span::default(), body: Body::End, original: None });
    let file = File { flavour: Flavour::Binary, chunks, extras: Default::default() };
    use image::ImageFormat::{Bmp, Jpeg, Png, Tga};
    // A 32-bit TGA whose writer left every alpha byte 0.
    let mut zeroed = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_pixel(8, 8, image::Rgba([90, 90, 200, 0])).write_to(&mut zeroed, Tga).expect("TGA");
    let zeroed = zeroed.into_inner();
    let images = TextureSet::new(vec![
        Image { name: "leaf.tga".into(), bytes: alpha_image(Tga, 0, false) },
        Image { name: "glass.png".into(), bytes: alpha_image(Png, 0, true) },
        Image { name: "zeroed.tga".into(), bytes: zeroed },
        Image { name: "label.tga".into(), bytes: alpha_image(Tga, 0, false) },
        Image { name: "bricks.bmp".into(), bytes: image_bytes(Bmp, true) },
        Image { name: "photo.jpg".into(), bytes: image_bytes(Jpeg, true) },
        Image { name: "flag.gif".into(), bytes: alpha_image(image::ImageFormat::Gif, 0, false) },
    ]);
    let out = to_glb(&file, &images).expect("converts");
    save("fixture-texture-alpha.glb", &out.bytes);
    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    let blob = gltf.blob.as_deref().expect("BIN");
    for (name, _, _, mode) in &cases {
        let node = gltf.nodes().find(|n| n.name() == Some(name)).unwrap_or_else(|| panic!("{name}"));
        let mesh = node.mesh().or_else(|| node.children().find_map(|c| c.mesh())).expect("mesh");
        let material = mesh.primitives().next().expect("primitive").material();
        assert_eq!(format!("{:?}", material.alpha_mode()).to_uppercase(), *mode, "{name}");
        assert_eq!(material.alpha_cutoff(), (*mode == "MASK").then_some(0.5), "{name}");
        // The overlay's clear pixels are the material's colour (0.6, 0.4, 0.2), its disc red.
        if *name == "label" {
            let texture = material.pbr_metallic_roughness().base_color_texture().expect("texture").texture();
            let gltf::image::Source::View { view, .. } = texture.source().source() else { panic!("embedded") };
            let png = &blob[view.offset()..view.offset() + view.length()];
            let img = image::load_from_memory(png).expect("PNG");
            assert!(!img.color().has_alpha(), "{name}: composited to an opaque image");
            let img = img.to_rgb8();
            assert_eq!(img.get_pixel(0, 0).0, [153, 102, 51], "{name} corner");
            assert_eq!(img.get_pixel(4, 4).0, [220, 20, 20], "{name} disc");
        }
        if *name == "sticker" {
            let texture = material.pbr_metallic_roughness().base_color_texture().expect("texture").texture();
            let gltf::image::Source::View { view, .. } = texture.source().source() else { panic!("embedded") };
            let img = image::load_from_memory(&blob[view.offset()..view.offset() + view.length()]).expect("PNG");
            assert_eq!(img.to_rgba8().get_pixel(0, 0)[3], 0, "{name}: the image as it is, not the overlay's composite");
        }
    }
    let missing: Vec<&str> = out.warnings.iter().filter(|w| w.code == "missing-texture").map(|w| w.message.as_str()).collect();
    assert_eq!(missing.len(), 1, "{missing:?}");
    let ignored: Vec<&str> = out.warnings.iter().filter(|w| w.code == "texture-alpha-ignored").map(|w| w.message.as_str()).collect();
    assert_eq!(ignored.len(), 1, "{ignored:?}");
    assert!(ignored[0].contains("zeroed.tga"));
}

#[test]
fn a_transform_holding_nan_is_said_and_its_node_placed_as_the_identity_would() {
    // `-1.#IND00` in a degenerate object's matrix, as trueSpace (MSVC's printf) writes it.
    let mut t = IDENTITY;
    t[0][1] = f32::NAN;
    t[2][3] = f32::INFINITY;
    let file = File {
        flavour: Flavour::Binary,
        chunks: vec![
            chunk(ChunkType::POLH, 1, 0, Body::PolH(cube("Broken", t, [0; 6]))),
            chunk(ChunkType::MAT1, 2, 1, Body::Material(material(0, Shader::Phong, Facet::Faceted))),
            Chunk { header: ChunkHeader { kind: ChunkType::END, major: 1, minor: 0, id: 0, parent: 0 }, span: Span::default(), body: Body::End, original: None },
        ],
        extras: Default::default(),
    };
    let out = to_glb(&file, &NoTextures).expect("converts");
    save("fixture-nan-transform.glb", &out.bytes);
    let said: Vec<&str> = out.warnings.iter().filter(|w| w.code == "bad-transform").map(|w| w.message.as_str()).collect();
    assert_eq!(said.len(), 1, "{:?}", out.warnings);
    assert!(said[0].contains("Broken"), "{}", said[0]);
    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    for node in gltf.nodes() {
        assert!(node.transform().matrix().iter().flatten().all(|v| v.is_finite()), "{:?}", node.name());
    }
    let clean = to_glb(&File { chunks: file.chunks.iter().cloned().map(|mut c| {
        if let Body::PolH(m) = &mut c.body { m.node.transform = IDENTITY; }
        c
    }).collect(), ..file.clone() }, &NoTextures).expect("converts");
    assert!(!clean.warnings.iter().any(|w| w.code == "bad-transform"));
}

#[test]
fn the_marble_is_baked_into_vertex_colours() {
    let out = to_glb(&everything(), &NoTextures).expect("converts");
    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    let blob = gltf.blob.as_deref().expect("BIN");
    let mesh = gltf.meshes().find(|m| m.name() == Some("Marble")).expect("marble mesh");
    let p = mesh.primitives().next().expect("primitive");
    let colors: Vec<[f32; 3]> = p.reader(|_| Some(blob)).read_colors(0).expect("COLOR_0").into_rgb_f32().collect();
    let light = colors.iter().filter(|c| c[0] > 0.5).count();
    let dark = colors.iter().filter(|c| c[0] < 0.3).count();
    assert!(light > 0 && dark > 0, "stone and veins: {light} light, {dark} dark of {}", colors.len());
}

#[test]
fn holes_stay_open_in_the_glb() {
    let out = to_glb(&everything(), &NoTextures).expect("converts");
    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    let blob = gltf.blob.as_deref().expect("BIN");
    let mesh = gltf.meshes().find(|m| m.name() == Some("Marble")).expect("marble mesh");
    let p = mesh.primitives().next().expect("primitive");
    let r = p.reader(|_| Some(blob));
    let pos: Vec<[f32; 3]> = r.read_positions().expect("positions").collect();
    let idx: Vec<u32> = r.read_indices().expect("indices").into_u32().collect();
    // 2 octagon rings of 16 triangles each + 16 side quads × 2.
    assert_eq!(idx.len() / 3, 2 * 16 + 32);
    for t in idx.chunks(3) {
        let c: Vec<f32> = (0..3).map(|k| t.iter().map(|&i| pos[i as usize][k]).sum::<f32>() / 3.0).collect();
        let r = (c[0] * c[0] + c[1] * c[1]).sqrt();
        let on_cap = (c[2].abs() - 1.0).abs() < 1e-4;
        assert!(!(on_cap && r < 0.36), "cap triangle with centroid {c:?} inside the hole");
    }
}

#[test]
fn the_sample_scene_converts() {
    let out = to_glb(&cobweb_scenes::sample::scene(), &NoTextures).expect("converts");
    save("fixture-sample.glb", &out.bytes);
    assert_eq!(out.stats.meshes, 3);
    assert!(out.warnings.is_empty(), "{:?}", out.warnings);
}

#[test]
fn an_ngon_gives_n_minus_2_triangles_and_degenerate_faces_warn() {
    let octagon: Vec<Vec3> = (0..8).map(|k| {
        let a = k as f32 / 8.0 * std::f32::consts::TAU;
        [a.cos(), a.sin(), 0.0]
    }).collect();
    let mut v = octagon.clone();
    v.push([2.0, 0.0, 0.0]);
    v.push([3.0, 0.0, 0.0]);
    let m = polh("Flat", IDENTITY, v, &[(false, 0, (0..8).collect()), (false, 0, vec![0, 8, 9])]);
    let file = File {
        flavour: Flavour::Binary,
        extras: Default::default(),
        chunks: vec![chunk(ChunkType::POLH, 1, 0, Body::PolH(m)), chunk(ChunkType::MAT1, 2, 1, Body::Material(material(0, Shader::Phong, Facet::Faceted)))],
    };
    let out = to_glb(&file, &NoTextures).expect("converts");
    save("fixture-ngon.glb", &out.bytes);
    assert_eq!(out.stats.triangles, 6);
    let w = out.warnings.iter().find(|w| w.code == "degenerate-face").expect("a degenerate-face warning");
    assert_eq!(w.place.chunk, Some((ChunkType::POLH, 1)));
    assert!(w.message.contains("1 degenerate"), "{}", w.message);
}

/// A node of the default scene with its world matrix (column-major, as gltf gives it), mesh and
/// depth (0 for the scene's own nodes).
struct Placed {
    name: String,
    world: [[f32; 4]; 4],
    mesh: Option<usize>,
    depth: usize,
}

fn placed(gltf: &gltf::Gltf) -> Vec<Placed> {
    fn mul(a: [[f32; 4]; 4], b: [[f32; 4]; 4]) -> [[f32; 4]; 4] {
        // Columns: r[c][row] = sum over k of a[k][row] * b[c][k].
        let mut r = [[0.0; 4]; 4];
        for c in 0..4 {
            for row in 0..4 {
                r[c][row] = (0..4).map(|k| a[k][row] * b[c][k]).sum();
            }
        }
        r
    }
    // A stack, not recursion: the deep-tree test walks hundreds of levels.
    let mut out = Vec::new();
    let mut stack: Vec<(gltf::Node, [[f32; 4]; 4], usize)> = gltf.default_scene().expect("scene").nodes().map(|n| (n, IDENTITY_COLUMNS, 0)).collect();
    while let Some((n, parent, depth)) = stack.pop() {
        let world = mul(parent, n.transform().matrix());
        stack.extend(n.children().map(|c| (c, world, depth + 1)));
        out.push(Placed { name: n.name().unwrap_or("").to_string(), world, mesh: n.mesh().map(|m| m.index()), depth });
    }
    out
}

const IDENTITY_COLUMNS: [[f32; 4]; 4] = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

#[test]
fn sheared_groups_keep_world_positions() {
    // The sheared group's child: its world matrix cannot be a TRS chain; the residual goes
    // into the vertices, so the world position of every vertex is still the file's.
    let out = to_glb(&everything(), &NoTextures).expect("converts");
    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    let blob = gltf.blob.as_deref().expect("BIN");
    let all = placed(&gltf);
    let Placed { world, mesh, .. } = all.iter().find(|p| p.name == "Box mesh" && p.mesh.is_some()).expect("Box mesh node");
    let mesh = gltf.meshes().nth(mesh.expect("mesh")).expect("mesh");
    let pos: Vec<[f32; 3]> = mesh.primitives().next().expect("p").reader(|_| Some(blob)).read_positions().expect("pos").collect();
    // File: world = shear × local (cm → m: × 0.01), then Z-up → Y-up.
    let p = pos.iter().find(|p| p.iter().all(|c| c.is_finite())).expect("a vertex");
    let w = [0, 1, 2].map(|row| (0..3).map(|k| world[k][row] * p[k]).sum::<f32>() + world[3][row]);
    // Which file vertex is this? Invert the known residual-free relation by trying all 8.
    let found = (0..8).any(|i| {
        let l = [if i & 1 == 0 { -1.0f32 } else { 1.0 }, if i & 2 == 0 { -1.0 } else { 1.0 }, if i & 4 == 0 { -1.0 } else { 1.0 }];
        let ts = [l[0] + 0.5 * l[1] + 4.0, l[1] + 1.0, l[2]];
        let gl = [ts[0] * 0.01, ts[2] * 0.01, -ts[1] * 0.01];
        (0..3).all(|k| (gl[k] - w[k]).abs() < 1e-5)
    });
    assert!(found, "vertex {p:?} lands at {w:?}, not at any of the file's world corners");
}

#[test]
fn objects_nested_deeper_than_64_levels_hang_at_level_64_where_they_were_in_the_world() {
    // 200 cubes, each the child of the one before and 1 unit further along x and 2 along y (a
    // chain no trueSpace scene has: three.js's loader overflowed its stack on 5,000 such levels).
    let chunks = (0..200u32)
        .map(|i| {
            let mut at = IDENTITY;
            at[0][3] = i as f32;
            at[1][3] = 2.0 * i as f32;
            chunk(ChunkType::POLH, i + 1, i, Body::PolH(cube(&format!("C{i}"), at, [0; 6])))
        })
        .collect();
    let file = File { flavour: Flavour::Binary, extras: Default::default(), chunks };
    let out = to_glb(&file, &NoTextures).expect("converts");
    save("fixture-deep.glb", &out.bytes);
    let w = out.warnings.iter().find(|w| w.code == "deep-nesting").expect("a deep-nesting warning");
    assert_eq!(w.place.chunk, Some((ChunkType::POLH, 65)), "the first object moved: the 65th");
    assert!(w.message.starts_with("136 objects nested more than 64 levels deep"), "{}", w.message);

    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    let objects: Vec<Placed> = placed(&gltf).into_iter().filter(|p| p.mesh.is_none()).collect();
    assert_eq!(objects.len(), 200);
    assert_eq!(objects.iter().map(|p| p.depth).max(), Some(63), "64 levels of objects (each mesh node one more)");
    for p in &objects {
        let i: f32 = p.name[1..].parse().expect("C<i>");
        // Z-up to Y-up: the file's (x, y, 0) is glTF's (x, 0, -y).
        let at = [p.world[3][0], p.world[3][1], p.world[3][2]];
        assert!((at[0] - i).abs() < 1e-3 && at[1].abs() < 1e-3 && (at[2] + 2.0 * i).abs() < 1e-3, "{} is at {at:?}", p.name);
    }
}

/// A writer that gives every chunk id 0: the cube's materials sit at the top level, after it.
/// They colour it, as trueSpace's order says they are its, with a warning.
#[test]
fn materials_at_the_top_level_colour_the_mesh_before_them() {
    let red = Material::plain(0, Shader::Phong, Facet::Faceted, [1.0, 0.0, 0.0]);
    let blue = Material::plain(1, Shader::Phong, Facet::Faceted, [0.0, 0.0, 1.0]);
    let f = cobweb_testkit::file(vec![
        chunk(ChunkType::POLH, 0, 0, Body::PolH(cube("Zero", IDENTITY, [0, 0, 0, 1, 1, 1]))),
        chunk(ChunkType(*b"Mat1"), 0, 0, Body::Material(red)),
        chunk(ChunkType(*b"Mat1"), 0, 0, Body::Material(blue)),
        cobweb_testkit::end(),
    ]);
    let out = to_glb(&f, &NoTextures).expect("converts");
    save("top-level-materials.glb", &out.bytes);
    let doc = json_of(&out.bytes);
    let colours: Vec<Vec<f64>> = doc["materials"].as_array().unwrap().iter().map(|m| serde_json::from_value(m["pbrMetallicRoughness"]["baseColorFactor"].clone()).unwrap()).collect();
    assert_eq!(colours.len(), 2, "{doc}");
    assert!(colours.iter().any(|c| c[0] > 0.9 && c[2] < 0.1) && colours.iter().any(|c| c[2] > 0.9 && c[0] < 0.1), "{colours:?}");
    assert!(!out.warnings.iter().any(|w| w.message.contains("shown grey")), "{:?}", out.warnings);
    assert!(out.warnings.iter().any(|w| w.message.contains("at the top level belongs to nothing")), "{:?}", out.warnings);
}

/// A C writer's whole fixed buffer as the name (`Box`, a NUL, MSVC's debug fill): the node is
/// called `Box`.
#[test]
fn a_name_ends_at_its_nul_in_the_glb() {
    let mut mesh = cube("Box\u{0}\u{cd}\u{cd}\u{cd}", IDENTITY, [0; 6]);
    mesh.node.name.dupecount = 0;
    let f = cobweb_testkit::file(vec![chunk(ChunkType::POLH, 5, 0, Body::PolH(mesh)), cobweb_testkit::end()]);
    let doc = json_of(&to_glb(&f, &NoTextures).expect("converts").bytes);
    let names: Vec<&str> = doc["nodes"].as_array().unwrap().iter().filter_map(|n| n["name"].as_str()).collect();
    assert!(names.contains(&"Box"), "{names:?}");
}

/// A name whose bytes are UTF-8 (an editor's UTF-8 save, or UTF-16 text past Latin-1) is named
/// in the GLB as its characters, not one per byte.
#[test]
fn a_name_stored_as_utf_8_is_named_by_its_characters() {
    let stored: String = "Азот".bytes().map(char::from).collect();
    let f = cobweb_testkit::file(vec![chunk(ChunkType::POLH, 5, 0, Body::PolH(cube(&stored, IDENTITY, [0; 6]))), cobweb_testkit::end()]);
    let doc = json_of(&to_glb(&f, &NoTextures).expect("converts").bytes);
    let names: Vec<&str> = doc["nodes"].as_array().unwrap().iter().filter_map(|n| n["name"].as_str()).collect();
    assert!(names.contains(&"Азот"), "{names:?}");
    // Latin-1 stays Latin-1.
    let f = cobweb_testkit::file(vec![chunk(ChunkType::POLH, 5, 0, Body::PolH(cube("Würfel", IDENTITY, [0; 6]))), cobweb_testkit::end()]);
    let doc = json_of(&to_glb(&f, &NoTextures).expect("converts").bytes);
    assert!(doc["nodes"].as_array().unwrap().iter().any(|n| n["name"] == "Würfel"), "{doc}");
}
