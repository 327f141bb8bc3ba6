//! Inputs that cannot convert: a clear error naming the place, and nothing produced.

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
fn an_obj_face_past_the_vertices_names_its_line() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n";
    let e = fails(obj.as_bytes(), Source::Obj, &NoFiles);
    assert_eq!(e.place, "line 5");
    assert!(e.message.contains("vertex 9") && e.message.contains("only 3"), "{e}");
}

#[test]
fn an_obj_without_faces_is_an_error_not_an_empty_file() {
    let e = fails(b"v 0 0 0\n", Source::Obj, &NoFiles);
    assert!(e.message.contains("nothing to write"), "{e}");
}
