//! Hand-written glTF and OBJ inputs: a scene with a group and a light, and inputs that cannot
//! convert (a clear error naming the place, and nothing produced).

use cobweb_codec::Flavour;
use cobweb_interop::{to_cob, FileSet, ImportError, NoFiles, Source};

/// One triangle: 3 positions (36 bytes) then 3 u16 indices (6 bytes, padded to 8).
fn triangle_bin() -> Vec<u8> {
    let mut b = Vec::new();
    for p in [[0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        for x in p {
            b.extend_from_slice(&x.to_le_bytes());
        }
    }
    for i in [0u16, 1, 2, 0] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b
}

/// A .gltf naming `uri` for its buffer, with `count` positions.
fn gltf_json(uri: &str, count: u64) -> String {
    format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1}}]}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":{count},"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
{{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":6}}],
"buffers":[{{"byteLength":44,"uri":"{uri}"}}]}}"#
    )
}

fn fails(bytes: &[u8], source: Source, files: &dyn cobweb_interop::FileSource) -> ImportError {
    match to_cob(bytes, source, "out", files, Flavour::Binary) {
        Ok(done) => panic!("converted, with files {:?}", done.files.iter().map(|f| &f.name).collect::<Vec<_>>()),
        Err(e) => e,
    }
}

#[test]
fn a_well_formed_gltf_with_its_bin_beside_it_converts() {
    // The fixture the failures below spoil, shown to be good.
    let files = FileSet(vec![("tri.bin".into(), triangle_bin())]);
    let done = to_cob(gltf_json("tri.bin", 3).as_bytes(), Source::Gltf, "t", &files, Flavour::Binary).expect("converts");
    assert_eq!(done.counts.faces, 1);
}

#[test]
fn a_gltf_whose_buffer_file_is_missing_names_the_buffer_and_the_file() {
    let e = fails(gltf_json("tri.bin", 3).as_bytes(), Source::Gltf, &NoFiles);
    assert_eq!(e.place, "buffers[0] (tri.bin)");
    assert!(e.message.contains("tri.bin") && e.message.contains("not found"), "{e}");
}

#[test]
fn a_broken_data_uri_names_the_buffer() {
    let e = fails(gltf_json("data:application/octet-stream;base64,AAA*", 3).as_bytes(), Source::Gltf, &NoFiles);
    assert_eq!(e.place, "buffers[0]");
    assert!(e.message.contains("base64"), "{e}");
}

#[test]
fn a_count_of_two_to_the_31_is_refused_before_anything_is_read() {
    let files = FileSet(vec![("tri.bin".into(), triangle_bin())]);
    let e = fails(gltf_json("tri.bin", 1 << 31).as_bytes(), Source::Gltf, &files);
    assert_eq!(e.place, "accessors[0]");
    assert!(e.message.contains("2147483648 elements") && e.message.contains("bufferView 0 has 36"), "{e}");
}

#[test]
fn a_glb_that_is_not_json_names_gltf() {
    let e = fails(b"glTF\x02\x00\x00\x00\x10\x00\x00\x00garbage!", Source::Gltf, &NoFiles);
    assert_eq!(e.place, "glTF");
}

#[test]
fn an_obj_face_past_the_vertices_is_left_out_with_a_note_naming_its_line() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n";
    let done = to_cob(obj.as_bytes(), Source::Obj, "out", &NoFiles, Flavour::Binary).expect("converts");
    assert_eq!(done.counts.faces, 1);
    let note = done.warnings.iter().find(|w| w.starts_with("line 5:")).expect("a note on line 5");
    assert!(note.contains("vertex 9") && note.contains("the file defines 3") && note.contains("left out"), "{note}");
    // With no face left, why the first went is the error.
    let e = fails(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", Source::Obj, &NoFiles);
    assert_eq!(e.place, "line 4");
    assert!(e.message.contains("vertex 9"), "{e}");
}

#[test]
fn an_obj_written_on_western_windows_with_continued_lines_and_lines_tobj_refuses_converts_with_its_names() {
    // Latin-1 `Würfel` (tobj reads UTF-8 only: one such byte, even in a comment, lost the
    // file), a face continued over two lines (`\`), `vt u` (v defaults to 0) and a vertex
    // weight of 0: each refused the whole file before.
    let obj = b"# f\xfcr trueSpace\r\no W\xfcrfel\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0 0\r\nv 0 1 0\r\nvt 0.5\r\nf 1/1 2/1 \\\r\n 3/1 4/1\r\n";
    let done = to_cob(obj, Source::Obj, "w", &NoFiles, Flavour::Ascii).expect("converts");
    assert_eq!(done.counts.faces, 2, "the quad, as two triangles");
    let text = String::from_utf8_lossy(&done.files[0].bytes).into_owned();
    let latin1: Vec<u8> = done.files[0].bytes.windows(8).find(|w| w.starts_with(b"Name W")).expect("a Name line").to_vec();
    assert_eq!(&latin1[..], b"Name W\xfcr", "the name goes back as the byte it was; {}", &text[..200.min(text.len())]);
    assert!(done.warnings.iter().any(|w| w.contains("not UTF-8")), "{:?}", done.warnings);
    assert!(done.warnings.iter().any(|w| w.starts_with("line 5:") && w.contains("weight")), "{:?}", done.warnings);
}

#[test]
fn an_obj_corner_index_near_two_to_the_64_is_refused_naming_its_line_before_tobj_computes_with_it() {
    // tobj multiplies the index by 3 unchecked: an overflow panic with overflow checks, and
    // without them a product that wraps past its own bounds check (found by the `import` fuzz
    // target).
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//6148914691236517206\n";
    let e = fails(obj.as_bytes(), Source::Obj, &NoFiles);
    assert_eq!(e.place, "line 5");
    assert!(e.message.contains("normal 6148914691236517206") && e.message.contains("the file defines 1"), "{e}");
    // A relative index reaching back past the first vertex is refused too.
    let e = fails(b"v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", Source::Obj, &NoFiles);
    assert!(e.place == "line 3" && e.message.contains("only 2 are defined before this line"), "{e}");
}

#[test]
fn an_obj_face_naming_a_vertex_defined_after_it_converts_as_tobj_reads_it() {
    let done = to_cob(b"v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", Source::Obj, "late", &NoFiles, Flavour::Binary).expect("converts");
    assert_eq!(done.counts.faces, 1);
    // Defined only in the next object: tobj ended the first object before they existed and
    // refused the file, naming no line.
    let done = to_cob(b"o a\nf 1 2 3\no b\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", Source::Obj, "late", &NoFiles, Flavour::Binary).expect("converts");
    assert_eq!((done.counts.objects, done.counts.faces), (2, 2));
}

#[test]
fn an_obj_without_faces_is_an_error_not_an_empty_file() {
    let e = fails(b"v 0 0 0\n", Source::Obj, &NoFiles);
    assert!(e.message.contains("nothing to write"), "{e}");
}

#[test]
fn a_gltf_light_and_a_parent_node_become_lght_and_grou_in_a_scn() {
    // A group node holding a mesh node and a spot light, with a translation.
    let json = gltf_json("tri.bin", 3).replace(
        r#""nodes":[{"mesh":0}],"#,
        r#""nodes":[{"name":"rig","translation":[0,0,5],"children":[1,2]},{"name":"tri","mesh":0},{"name":"spot","extensions":{"KHR_lights_punctual":{"light":0}}}],
"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[{"type":"spot","color":[1,1,1],"spot":{"innerConeAngle":0.2,"outerConeAngle":0.5}}]}},"#,
    );
    let files = FileSet(vec![("tri.bin".into(), triangle_bin())]);
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let done = to_cob(json.as_bytes(), Source::Gltf, "rig", &files, flavour).expect("converts");
        assert_eq!(done.files[0].name, "rig.scn");
        let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
        let kinds: Vec<String> = file.chunks.iter().map(|c| c.header.kind.display()).collect();
        assert_eq!(kinds, ["Grou", "Unit", "PolH", "Mat1", "ShBx", "Lght", "END "], "{flavour:?}");
        let light = file.chunks.iter().find_map(|c| match &c.body {
            cobweb_codec::Body::Light(l) => Some(l.clone()),
            _ => None,
        }).expect("Lght");
        assert_eq!(light.kind, cobweb_codec::LightKind::Spot);
        assert!((light.angle - 1.0f32.to_degrees()).abs() < 1e-3, "full cone angle in degrees: {}", light.angle);
        // glTF's +Z is trueSpace's -Y: the group stands at (0, -5, 0).
        let grou = &file.chunks[0];
        let cobweb_codec::Body::Group(g) = &grou.body else { panic!("Grou first") };
        assert_eq!([g.node.transform[0][3], g.node.transform[1][3], g.node.transform[2][3]], [0.0, -5.0, 0.0]);
        // Children name the group as parent.
        assert!(file.chunks[2..6].iter().filter(|c| c.header.kind.display() != "ShBx" && c.header.kind.display() != "Mat1").all(|c| c.header.parent == grou.header.id));
    }
}

#[test]
fn an_obj_whose_faces_mix_corners_with_and_without_uvs_and_normals_converts_without_them_and_says_so() {
    // The first face gives `v/vt/vn` at each corner, the second only `v`: tobj then lists UVs
    // and normals for some vertices only, and they no longer line up (this panicked, found by
    // the `import` fuzz target).
    let obj = "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1 3 4\n";
    let done = to_cob(obj.as_bytes(), Source::Obj, "q", &NoFiles, Flavour::Binary).expect("converts");
    assert_eq!(done.counts.faces, 2);
    for what in ["texture coordinates", "normals"] {
        assert!(done.warnings.iter().any(|w| w.contains("quad") && w.contains(&format!("its {what} are dropped"))), "{what}: {:?}", done.warnings);
    }
    let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
    let mesh = file.chunks.iter().find_map(|c| match &c.body {
        cobweb_codec::Body::PolH(m) => Some(m.clone()),
        _ => None,
    }).expect("PolH");
    assert_eq!(mesh.vertices.len(), 4);
}

#[test]
fn an_mtl_colour_of_one_or_two_numbers_colours_the_faces_and_a_two_number_one_is_said() {
    // `Kd 0.5` is grey by the MTL document; `Kd 0.08 0.2` is not in it. tobj's own MTL reader
    // panicked on both (found by the `import` fuzz target); the materials are read here.
    let obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl grey\nf 1 2 3\nusemtl odd\nf 2 4 3\n";
    let mtl = "newmtl grey\nKd 0.5\nnewmtl odd\nKd 0.08 0.2\nd 0.5\n";
    let files = FileSet(vec![("m.mtl".into(), mtl.into())]);
    let done = to_cob(obj.as_bytes(), Source::Obj, "m", &files, Flavour::Binary).expect("converts");
    assert!(done.warnings.iter().any(|w| w.starts_with("m.mtl line 4: `Kd 0.08 0.2` gives two of three")), "{:?}", done.warnings);
    let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
    let colours: Vec<[f32; 3]> = file.chunks.iter().filter_map(|c| match &c.body {
        cobweb_codec::Body::Material(m) => Some(m.color),
        _ => None,
    }).collect();
    assert_eq!(colours.len(), 2, "{colours:?}");
    assert!(colours.contains(&[0.5; 3]) && colours.contains(&[0.08, 0.2, 0.2]), "{colours:?}");
}

#[test]
fn a_glb_whose_header_gives_a_length_shorter_than_the_header_is_refused_at_byte_8() {
    // The gltf crate subtracts the header's 12 bytes from this length unchecked: with overflow
    // checks (the test build, the fuzzer's) that panicked; found by the `import` fuzz target.
    let mut glb = b"glTF\x02\x00\x00\x00\x05\x00\x00\x00".to_vec();
    glb.extend_from_slice(b"\x08\x00\x00\x00JSON{}      ");
    let e = fails(&glb, Source::Gltf, &NoFiles);
    assert_eq!(e.place, "GLB header, byte 8");
    assert!(e.message.contains("given as 5 bytes"), "{e}");
}

#[test]
fn a_primitive_whose_position_names_an_accessor_the_file_lacks_is_refused_naming_it() {
    // The gltf crate's validation looked accessor 5 up unchecked (a panic); found by the
    // `import` fuzz target.
    let json = gltf_json("tri.bin", 3).replace(r#""POSITION":0"#, r#""POSITION":5"#);
    let files = FileSet(vec![("tri.bin".into(), triangle_bin())]);
    let e = fails(json.as_bytes(), Source::Gltf, &files);
    assert_eq!(e.place, "meshes[0].primitives[0].attributes.POSITION");
    assert!(e.message.contains("accessor 5") && e.message.contains("has 2"), "{e}");
}

#[test]
fn an_image_with_neither_uri_nor_buffer_view_or_a_view_without_mime_type_is_read_without_a_panic() {
    // glTF requires a uri or a bufferView, and a mimeType beside a bufferView; the gltf crate's
    // `Image::source` unwrapped both (found by the `import` fuzz target). The first is a warning
    // (the material keeps its colour); the second is read, its format told from its bytes.
    let textured = |images: &str| {
        gltf_json("tri.bin", 3)
            .replace(r#""indices":1}"#, r#""indices":1,"material":0}"#)
            .replace(r#""accessors":"#, &format!(r#""materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}}],"textures":[{{"source":0}}],"images":[{images}],"accessors":"#))
    };
    let files = FileSet(vec![("tri.bin".into(), triangle_bin())]);
    let done = to_cob(textured("{}").as_bytes(), Source::Gltf, "t", &files, Flavour::Binary).expect("converts");
    assert!(done.warnings.iter().any(|w| w.starts_with("images[0]: has neither a uri nor a bufferView")), "{:?}", done.warnings);
    // bufferView 1 holds the six index bytes: not an image, so a warning, not a panic.
    let done = to_cob(textured(r#"{"bufferView":1}"#).as_bytes(), Source::Gltf, "t", &files, Flavour::Binary).expect("converts");
    assert!(done.warnings.iter().any(|w| w.starts_with("images[0]: ")), "{:?}", done.warnings);
}

/// A scene of nodes with these children, none with a mesh.
fn nodes_gltf(children: &[&[usize]], roots: &[usize]) -> String {
    let nodes: Vec<String> = children.iter().map(|c| format!(r#"{{"children":{c:?}}}"#)).collect();
    format!(r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":{roots:?}}}],"nodes":[{}]}}"#, nodes.join(","))
}

#[test]
fn nodes_that_share_a_child_or_make_a_cycle_are_refused_before_the_walk() {
    // 60 nodes each listing the next one twice: 1.5 KB that walked 2^60 paths (it timed out).
    let mut chain: Vec<Vec<usize>> = (0..60).map(|i| vec![i + 1, i + 1]).collect();
    chain.push(vec![]);
    let chain: Vec<&[usize]> = chain.iter().map(Vec::as_slice).collect();
    let e = fails(nodes_gltf(&chain, &[0]).as_bytes(), Source::Gltf, &NoFiles);
    assert_eq!(e.place, "nodes[1]");
    assert!(e.message.contains("child of nodes[0] and again of nodes[0]"), "{e}");
    // A cycle through the scene's root.
    let e = fails(nodes_gltf(&[&[1], &[0]], &[0]).as_bytes(), Source::Gltf, &NoFiles);
    assert_eq!(e.place, "nodes[0]");
    assert!(e.message.contains("root of the scene and a child of nodes[1]"), "{e}");
    // A root listed twice.
    let e = fails(nodes_gltf(&[&[]], &[0, 0]).as_bytes(), Source::Gltf, &NoFiles);
    assert!(e.message.contains("listed twice"), "{e}");
}

#[test]
fn nodes_that_would_copy_a_mesh_past_ten_million_triangles_are_refused_before_it_is_decoded() {
    // trueSpace has no instancing: 11 nodes on one mesh of a million triangles would be 11
    // million written (2,000 nodes on a 20,000-triangle mesh: 584 KB in, 1.4 GB out).
    let triangles = 1_000_000usize;
    let mut bin = vec![0u8; 36];
    bin[12..16].copy_from_slice(&1f32.to_le_bytes());
    bin[28..32].copy_from_slice(&1f32.to_le_bytes());
    bin.resize(36 + triangles * 12, 0);
    let nodes = vec![r#"{"mesh":0}"#; 11].join(",");
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0,1,2,3,4,5,6,7,8,9,10]}}],"nodes":[{nodes}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1}}]}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
{{"bufferView":1,"componentType":5125,"count":{},"type":"SCALAR"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":{}}}],
"buffers":[{{"byteLength":{},"uri":"big.bin"}}]}}"#,
        triangles * 3,
        triangles * 12,
        bin.len()
    );
    let files = FileSet(vec![("big.bin".into(), bin)]);
    let e = fails(json.as_bytes(), Source::Gltf, &files);
    assert_eq!(e.place, "scenes[0]");
    assert!(e.message.contains("11000000 triangles in all, more than the 10000000 an import writes for meshes of 1000000"), "{e}");
}

/// The round trip's world positions and UVs (glTF → .cob → our own GLB, whose nodes turn
/// trueSpace's Z up to glTF's Y up), each sorted.
fn positions_and_uvs(imported: &cobweb_interop::Imported) -> (Vec<[f32; 3]>, Vec<[f32; 2]>) {
    let file = cobweb_codec::read(&imported.files[0].bytes).expect("reads back").file;
    // Beside its texture, or the export leaves the UVs out.
    let dir = crate::common::temp_dir();
    crate::common::write_all(dir.path(), &imported.files);
    let glb = cobweb_gltf::to_glb(&file, &cobweb_gltf::DirectoryResolver::new(dir.path())).expect("GLB").bytes;
    let g = gltf::Gltf::from_slice(&glb).expect("our GLB is valid");
    let blob = g.blob.clone().unwrap_or_default();
    let round = |x: f32| (x * 1e4).round() / 1e4 + 0.0;
    let (mut positions, mut uvs) = (Vec::new(), Vec::new());
    fn walk<'a>(n: gltf::Node<'a>, parent: [[f32; 4]; 4], out: &mut Vec<([[f32; 4]; 4], gltf::Mesh<'a>)>) {
        let m = n.transform().matrix();
        let world: [[f32; 4]; 4] = std::array::from_fn(|c| std::array::from_fn(|r| (0..4).map(|k| parent[k][r] * m[c][k]).sum()));
        if let Some(mesh) = n.mesh() {
            out.push((world, mesh));
        }
        n.children().for_each(|c| walk(c, world, out));
    }
    let mut meshes = Vec::new();
    let identity = std::array::from_fn(|c| std::array::from_fn(|r| if c == r { 1.0 } else { 0.0 }));
    g.document.default_scene().expect("a scene").nodes().for_each(|n| walk(n, identity, &mut meshes));
    for (w, mesh) in meshes {
        for p in mesh.primitives() {
            let r = p.reader(|_| Some(&blob[..]));
            positions.extend(r.read_positions().expect("POSITION").map(|v| std::array::from_fn(|i| round(w[0][i] * v[0] + w[1][i] * v[1] + w[2][i] * v[2] + w[3][i]))));
            uvs.extend(r.read_tex_coords(0).map(|t| t.into_f32().map(|v| v.map(round)).collect::<Vec<_>>()).unwrap_or_default());
        }
    }
    positions.sort_by(|a: &[f32; 3], b| a.partial_cmp(b).unwrap());
    uvs.sort_by(|a: &[f32; 2], b| a.partial_cmp(b).unwrap());
    (positions, uvs)
}

#[test]
fn quantized_positions_a_sparse_accessor_and_a_texture_transform_on_the_second_uv_set_are_read() {
    // What gltfpack writes by default (KHR_mesh_quantization: u16 positions, i8 normals, u8 UVs),
    // a sparse substitution, and a base colour texture on TEXCOORD_1 moved by
    // KHR_texture_transform (scale ½, offset (½, 0)). Each was refused, read as the wrong bytes
    // or ignored before.
    let mut bin = Vec::new();
    for p in [[0u16, 0, 0, 0], [65535, 0, 0, 0], [0, 65535, 0, 0]] {
        p.iter().for_each(|c| bin.extend_from_slice(&c.to_le_bytes())); // 0..24, stride 8
    }
    bin.extend_from_slice(&[0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0]); // 24..36 normals, stride 4
    bin.extend_from_slice(&[0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0]); // 36..48 TEXCOORD_1, stride 4
    bin.extend_from_slice(&[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]); // 48..72 TEXCOORD_0
    bin.extend_from_slice(&1u16.to_le_bytes()); // 72..74 sparse index: vertex 1
    bin.extend_from_slice(&[0, 0]);
    [0u16, 0, 65535].iter().for_each(|c| bin.extend_from_slice(&c.to_le_bytes())); // 76..82 its value
    bin.extend_from_slice(&[0, 0]);
    [0u16, 1, 2].iter().for_each(|c| bin.extend_from_slice(&c.to_le_bytes())); // 84..90 indices
    let uri = format!("data:application/octet-stream;base64,{}", base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &bin));
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"extensionsUsed":["KHR_mesh_quantization","KHR_texture_transform"],"extensionsRequired":["KHR_mesh_quantization"],
"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"TEXCOORD_1":2,"TEXCOORD_0":3}},"indices":4,"material":0}}]}}],
"materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0,"texCoord":1,"extensions":{{"KHR_texture_transform":{{"offset":[0.5,0],"scale":[0.5,0.5]}}}}}}}}}}],
"textures":[{{"source":0}}],"images":[{{"uri":"t.png"}}],
"accessors":[
 {{"bufferView":0,"componentType":5123,"normalized":true,"count":3,"type":"VEC3","min":[0,0,0],"max":[65535,65535,0],
   "sparse":{{"count":1,"indices":{{"bufferView":5,"componentType":5123}},"values":{{"bufferView":6}}}}}},
 {{"bufferView":1,"componentType":5120,"normalized":true,"count":3,"type":"VEC3"}},
 {{"bufferView":2,"componentType":5121,"normalized":true,"count":3,"type":"VEC2"}},
 {{"bufferView":3,"componentType":5126,"count":3,"type":"VEC2"}},
 {{"bufferView":4,"componentType":5123,"count":3,"type":"SCALAR"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":24,"byteStride":8}},{{"buffer":0,"byteOffset":24,"byteLength":12,"byteStride":4}},
 {{"buffer":0,"byteOffset":36,"byteLength":12,"byteStride":4}},{{"buffer":0,"byteOffset":48,"byteLength":24}},{{"buffer":0,"byteOffset":84,"byteLength":6}},
 {{"buffer":0,"byteOffset":72,"byteLength":2}},{{"buffer":0,"byteOffset":76,"byteLength":6}}],
"buffers":[{{"byteLength":{},"uri":"{uri}"}}]}}"#,
        bin.len()
    );
    let mut png = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_pixel(2, 2, image::Rgba([0, 255, 0, 255])).write_to(&mut png, image::ImageFormat::Png).expect("PNG");
    let files = FileSet(vec![("t.png".into(), png.into_inner())]);
    let done = to_cob(json.as_bytes(), Source::Gltf, "q", &files, Flavour::Binary).expect("converts");
    let (positions, uvs) = positions_and_uvs(&done);
    // u16 65535 is 1.0; the sparse value moved vertex 1 from (1, 0, 0) to (0, 0, 1).
    assert_eq!(positions, [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]);
    // TEXCOORD_1's (0,0) (1,0) (0,1) halved and moved right by ½ (TEXCOORD_0 is all zeros).
    assert_eq!(uvs, [[0.5, 0.0], [0.5, 0.5], [1.0, 0.0]]);
}


#[test]
fn a_specular_glossiness_material_gives_its_diffuse_colour_and_texture() {
    // KHR_materials_pbrSpecularGlossiness (Sketchfab's exports of 2018–2020): the colour and the
    // texture are in the extension, the metallic-roughness fallback is plain white. Before, the
    // material came out white and untextured.
    let bin = triangle_bin();
    let uri = format!("data:application/octet-stream;base64,{}", base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &bin));
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"extensionsUsed":["KHR_materials_pbrSpecularGlossiness"],"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"TEXCOORD_0":2}},"indices":1,"material":0}}]}}],
"materials":[{{"name":"gloss","extensions":{{"KHR_materials_pbrSpecularGlossiness":{{"diffuseFactor":[0.2,0.4,0.6,1],"diffuseTexture":{{"index":0}},"glossinessFactor":0.75}}}}}}],
"textures":[{{"source":0}}],"images":[{{"uri":"leaf.png"}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
{{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}},{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC2"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":6}}],
"buffers":[{{"byteLength":44,"uri":"{uri}"}}]}}"#
    );
    let mut png = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_pixel(2, 2, image::Rgba([0, 255, 0, 255])).write_to(&mut png, image::ImageFormat::Png).expect("PNG");
    let files = FileSet(vec![("leaf.png".into(), png.into_inner())]);
    let done = to_cob(json.as_bytes(), Source::Gltf, "g", &files, Flavour::Binary).expect("converts");
    let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
    let m = file.chunks.iter().find_map(|c| match &c.body {
        cobweb_codec::Body::Material(m) => Some(m.clone()),
        _ => None,
    }).expect("a Mat1");
    let want = [0.2f32, 0.4, 0.6].map(cobweb_interop::gltf_in::srgb);
    assert!(m.color.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-3), "{:?} against {want:?}", m.color);
    assert_eq!(m.texture.as_ref().map(|t| t.path.as_slice()), Some(&b"leaf.bmp"[..]));
}

#[test]
fn a_masked_materials_png_keeps_its_alpha_as_a_tga_and_comes_back_out_masked() {
    // A glTF leaf (alphaMode MASK, a PNG clear around a disc) and an opaque material over the
    // same kind of PNG: the first image goes to trueSpace as a 32-bit TGA (it shows a texture's
    // alpha as transparency), the second as a 24-bit BMP as before; the .cob's own GLB is MASK.
    let bin = triangle_bin();
    let uri = format!("data:application/octet-stream;base64,{}", base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &bin));
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0,1]}}],"nodes":[{{"mesh":0,"name":"leaf"}},{{"mesh":1,"name":"card"}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"TEXCOORD_0":2}},"indices":1,"material":0}}]}},{{"primitives":[{{"attributes":{{"POSITION":0,"TEXCOORD_0":2}},"indices":1,"material":1}}]}}],
"materials":[{{"name":"leaf","alphaMode":"MASK","pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}},{{"name":"card","pbrMetallicRoughness":{{"baseColorTexture":{{"index":1}}}}}}],
"textures":[{{"source":0}},{{"source":1}}],"images":[{{"uri":"leaf.png"}},{{"uri":"card.png"}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
{{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}},{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC2"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":6}}],
"buffers":[{{"byteLength":44,"uri":"{uri}"}}]}}"#
    );
    let disc = || {
        let img = image::RgbaImage::from_fn(8, 8, |x, y| image::Rgba([30, 160, 40, if (x as f32 - 3.5).powi(2) + (y as f32 - 3.5).powi(2) < 9.0 { 255 } else { 0 }]));
        let mut png = std::io::Cursor::new(Vec::new());
        img.write_to(&mut png, image::ImageFormat::Png).expect("PNG");
        png.into_inner()
    };
    let files = FileSet(vec![("leaf.png".into(), disc()), ("card.png".into(), disc())]);
    let done = to_cob(json.as_bytes(), Source::Gltf, "g", &files, Flavour::Binary).expect("converts");
    let names: Vec<&str> = done.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["g.cob", "leaf.tga", "card.bmp"]);
    let tga = image::load_from_memory_with_format(&done.files[1].bytes, image::ImageFormat::Tga).expect("a TGA");
    assert_eq!(tga.color(), image::ColorType::Rgba8);
    assert_eq!(tga.to_rgba8().get_pixel(0, 0)[3], 0, "clear outside the disc");
    let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
    let images = cobweb_gltf::TextureSet::new(done.files[1..].iter().map(|f| cobweb_gltf::Image { name: f.name.clone(), bytes: f.bytes.clone() }).collect());
    let glb = cobweb_gltf::to_glb(&file, &images).expect("GLB");
    let doc = gltf::Gltf::from_slice(&glb.bytes).expect("parses");
    let mode_of = |name: &str| {
        let node = doc.nodes().find(|n| n.name() == Some(name)).unwrap_or_else(|| panic!("{name}"));
        let mesh = node.mesh().or_else(|| node.children().find_map(|c| c.mesh())).expect("mesh");
        mesh.primitives().next().expect("primitive").material().alpha_mode()
    };
    assert_eq!(mode_of("leaf"), gltf::material::AlphaMode::Mask);
    assert_eq!(mode_of("card"), gltf::material::AlphaMode::Opaque);
}

#[test]
fn a_name_truespace_cannot_store_is_written_with_question_marks_and_said_once() {
    // One byte a character: `Куб` (Cyrillic) cannot be stored; `Würfel` (Latin-1) can.
    let obj = "o Куб\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no Würfel\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n";
    let done = to_cob(obj.as_bytes(), Source::Obj, "names", &NoFiles, Flavour::Binary).expect("converts");
    let said: Vec<&String> = done.warnings.iter().filter(|w| w.contains("cannot store")).collect();
    assert_eq!(said.len(), 1, "{:?}", done.warnings);
    assert!(said[0].contains("`Куб`") && said[0].contains("`???`"), "{}", said[0]);
    let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
    let names: Vec<String> = file.chunks.iter().filter_map(|c| match &c.body {
        cobweb_codec::Body::PolH(m) => Some(m.node.name.text.clone()),
        _ => None,
    }).collect();
    assert_eq!(names, ["???", "Würfel"]);
}

#[test]
fn two_gltf_images_of_one_name_go_beside_the_cob_as_two_files_the_second_numbered() {
    // Two embedded PNGs (data URIs) both named `skin.png`, one red and one blue, on two
    // materials: written as one `skin.bmp` they would overwrite each other beside the .cob. The
    // second is `skin~2.bmp`, numbered as every other file written beside another is.
    let bin = triangle_bin();
    let data = |rgb: [u8; 3]| {
        let mut png = std::io::Cursor::new(Vec::new());
        image::RgbaImage::from_pixel(2, 2, image::Rgba([rgb[0], rgb[1], rgb[2], 255])).write_to(&mut png, image::ImageFormat::Png).expect("PNG");
        format!("data:image/png;base64,{}", base64::Engine::encode(&base64::engine::general_purpose::STANDARD, png.into_inner()))
    };
    let uri = format!("data:application/octet-stream;base64,{}", base64::Engine::encode(&base64::engine::general_purpose::STANDARD, &bin));
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0,1]}}],"nodes":[{{"mesh":0,"name":"red"}},{{"mesh":1,"name":"blue"}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"TEXCOORD_0":2}},"indices":1,"material":0}}]}},{{"primitives":[{{"attributes":{{"POSITION":0,"TEXCOORD_0":2}},"indices":1,"material":1}}]}}],
"materials":[{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":0}}}}}},{{"pbrMetallicRoughness":{{"baseColorTexture":{{"index":1}}}}}}],
"textures":[{{"source":0}},{{"source":1}}],"images":[{{"name":"skin.png","uri":"{}"}},{{"name":"skin.png","uri":"{}"}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}},
{{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}},{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC2"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":6}}],
"buffers":[{{"byteLength":44,"uri":"{uri}"}}]}}"#,
        data([255, 0, 0]),
        data([0, 0, 255])
    );
    let done = to_cob(json.as_bytes(), Source::Gltf, "g", &NoFiles, Flavour::Binary).expect("converts");
    let names: Vec<&str> = done.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["g.cob", "skin.bmp", "skin~2.bmp"]);
    let red = |i: usize| image::load_from_memory(&done.files[i].bytes).expect("a BMP").to_rgb8().get_pixel(0, 0).0;
    assert_eq!([red(1), red(2)], [[255, 0, 0], [0, 0, 255]]);
    let file = cobweb_codec::read(&done.files[0].bytes).expect("reads back").file;
    let mut textures: Vec<Vec<u8>> = file.chunks.iter().filter_map(|c| match &c.body {
        cobweb_codec::Body::Material(m) => m.texture.as_ref().map(|t| t.path.clone()),
        _ => None,
    }).collect();
    textures.sort();
    assert_eq!(textures, [b"skin.bmp".to_vec(), b"skin~2.bmp".to_vec()]);
}

#[test]
fn an_index_accessor_of_no_elements_gives_no_face_and_the_empty_model_is_refused_without_a_panic() {
    // glTF asks every accessor for one element at least; the gltf crate's reader computed the
    // last element's end as `count - 1` strides unchecked, which underflowed (a panic with
    // overflow checks, the test build's and the fuzzer's; found by the `import` fuzz target).
    // The indices are read by our own accessor reader now: none, so no face, so nothing to write.
    let json = gltf_json("tri.bin", 3).replace(r#""componentType":5123,"count":3"#, r#""componentType":5123,"count":0"#);
    let files = FileSet(vec![("tri.bin".into(), triangle_bin())]);
    let e = fails(json.as_bytes(), Source::Gltf, &files);
    assert_eq!(e.place, "model");
    assert!(e.message.contains("no mesh with a triangle"), "{e}");
}

#[test]
fn index_accessors_of_every_width_read_by_our_reader_give_their_triangle() {
    // U8, U16 and U32 index accessors of one triangle (0 1 2), read by our accessor reader:
    // a width misread gives indices past the three vertices, which is an error.
    for (component, width) in [(5121u32, 1usize), (5123, 2), (5125, 4)] {
        let mut bin = triangle_bin()[..36].to_vec();
        for i in [0u32, 1, 2] {
            bin.extend_from_slice(&i.to_le_bytes()[..width]);
        }
        let json = gltf_json("tri.bin", 3)
            .replace(r#""componentType":5123,"count":3"#, &format!(r#""componentType":{component},"count":3"#))
            .replace(r#""byteOffset":36,"byteLength":6"#, &format!(r#""byteOffset":36,"byteLength":{}"#, 3 * width))
            .replace(r#""byteLength":44"#, &format!(r#""byteLength":{}"#, bin.len()));
        let files = FileSet(vec![("tri.bin".into(), bin)]);
        let done = to_cob(json.as_bytes(), Source::Gltf, "t", &files, Flavour::Binary).unwrap_or_else(|e| panic!("{component}: {e}"));
        assert_eq!(done.counts.faces, 1, "{component}");
    }
}
