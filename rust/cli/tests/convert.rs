//! `cobweb convert INPUT OUTPUT`: every output format, and back again.

use crate::common;

use common::*;

fn out(dir: &tempfile::TempDir, name: &str) -> String {
    dir.path().join(name).display().to_string()
}

#[test]
fn glb_output_is_a_valid_container_with_the_meshes() {
    let dir = tempfile::tempdir().unwrap();
    for file in BINARY_FILES.iter().chain(ASCII_FILES.iter()) {
        let target = out(&dir, "x.glb");
        let run = cobweb(&["convert", &corpus_file(file), &target]);
        assert_eq!(run.code, 0, "{file}: {}", run.stderr);
        let json = glb_json(&std::fs::read(&target).unwrap());
        assert_eq!(json["asset"]["version"], "2.0", "{file}");
        assert!(!json["meshes"].as_array().expect("meshes").is_empty(), "{file}");
    }
}

#[test]
fn textures_beside_the_input_are_embedded() {
    // dwarf.cob names dwarf.jpg and axe.jpg, which sit in textures/ beside it.
    let dir = tempfile::tempdir().unwrap();
    let target = out(&dir, "dwarf.glb");
    let run = cobweb(&["convert", &corpus_file("dwarf.cob"), &target]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json = glb_json(&std::fs::read(&target).unwrap());
    let images = json["images"].as_array().expect("the dwarf has images");
    assert!(!images.is_empty());
}

#[test]
fn gltf_output_is_json_with_the_buffer_embedded() {
    let dir = tempfile::tempdir().unwrap();
    let target = out(&dir, "molecule.gltf");
    let run = cobweb(&["convert", &corpus_file("molecule.cob"), &target]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&target).unwrap()).unwrap();
    assert_eq!(json["asset"]["version"], "2.0");
    let uri = json["buffers"][0]["uri"].as_str().expect("an embedded buffer");
    assert!(uri.starts_with("data:"), "{}", &uri[..uri.len().min(40)]);
    assert_eq!(json["meshes"].as_array().unwrap().len(), 4);
}

#[test]
fn binary_to_ascii_and_back_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    for file in BINARY_FILES {
        let ascii = out(&dir, "a.cob");
        let back = out(&dir, "b.cob");
        let run = cobweb(&["convert", "--flavour", "ascii", &corpus_file(file), &ascii]);
        assert_eq!(run.code, 0, "{file}: {}", run.stderr);
        let text = std::fs::read(&ascii).unwrap();
        assert_eq!(&text[..16], b"Caligari V00.01A", "{file}");
        let run = cobweb(&["convert", "--flavour", "binary", &ascii, &back]);
        assert_eq!(run.code, 0, "{file}: {}", run.stderr);
        assert!(std::fs::read(&back).unwrap() == std::fs::read(corpus_file(file)).unwrap(), "{file} round trip");
    }
}

#[test]
fn ascii_to_binary_keeps_every_chunk() {
    let dir = tempfile::tempdir().unwrap();
    for file in ASCII_FILES {
        let binary = out(&dir, "b.scn");
        let run = cobweb(&["convert", "--flavour", "binary", &corpus_file(file), &binary]);
        assert_eq!(run.code, 0, "{file}: {}", run.stderr);
        assert_eq!(&std::fs::read(&binary).unwrap()[..16], b"Caligari V00.01B");
        let count = |path: &str| {
            let run = cobweb(&["info", "--json", path]);
            assert_eq!(run.code, 0, "{path}: {}", run.stderr);
            let doc: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
            doc["chunks"].as_array().unwrap().len()
        };
        assert_eq!(count(&binary), count(&corpus_file(file)), "{file}");
    }
}

#[test]
fn a_caligari_output_keeps_the_input_flavour_unless_told() {
    let dir = tempfile::tempdir().unwrap();
    let target = out(&dir, "same.cob");
    let run = cobweb(&["convert", &corpus_file("spider_6_6_ascii.cob"), &target]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(&std::fs::read(&target).unwrap()[..16], b"Caligari V00.01A");
    let run = cobweb(&["convert", "--to", "binary", &corpus_file("spider_6_6_ascii.cob"), &target]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(&std::fs::read(&target).unwrap()[..16], b"Caligari V00.01B");
}

#[test]
fn an_unreadable_dwarf_is_rejected_with_the_offset_of_the_chunk_that_runs_past_the_end() {
    let dir = tempfile::tempdir().unwrap();
    let input = out(&dir, "cut.cob");
    std::fs::write(&input, cobweb_testkit::unreadable_dwarf()).unwrap();
    let target = out(&dir, "cut.glb");
    let run = cobweb(&["convert", &input, &target]);
    assert_eq!(run.code, 1);
    let line = run.stderr.lines().find(|l| l.starts_with("error: ")).expect("an error line");
    assert!(line.starts_with(&format!("error: {input}: chunk BitM id 0 at byte 32: ")) && line.contains("truncated"), "{line}");
    assert!(!std::path::Path::new(&target).exists(), "nothing is written for a bad input");
}

#[test]
fn a_truncated_dwarf_converts_what_comes_before_the_cut_and_names_the_chunk_and_offset() {
    let dir = tempfile::tempdir().unwrap();
    let input = out(&dir, "cut.cob");
    std::fs::write(&input, cobweb_testkit::truncated_dwarf()).unwrap();
    let target = out(&dir, "cut.glb");
    let run = cobweb(&["convert", &input, &target]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let line = run.stderr.lines().find(|l| l.contains("truncated")).expect("a warning line");
    assert!(line.starts_with(&format!("warning: {input}: chunk Chan id 246229832 at byte 499643: ")), "{line}");
    assert!(line.contains("the 708 chunks before it are read"), "{line}");
    let json = glb_json(&std::fs::read(&target).expect("the GLB"));
    assert!(!json["meshes"].as_array().unwrap().is_empty(), "the dwarf's meshes, which come before the cut");
    // Written back as binary, the cut file is the same bytes.
    let back = out(&dir, "back.cob");
    assert_eq!(cobweb(&["convert", "--quiet", &input, &back]).code, 0);
    assert!(std::fs::read(&back).unwrap() == cobweb_testkit::truncated_dwarf());
}

#[test]
fn the_crlf_damaged_dwarf_converts_with_warnings_naming_the_damage() {
    // Refused before: a text-mode transfer made CR LF into LF in four of its channels.
    let dir = tempfile::tempdir().unwrap();
    let target = out(&dir, "broken.glb");
    let run = cobweb(&["convert", &corpus_file(BROKEN), &target]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stderr.contains("at byte 331799") && run.stderr.contains("CR LF into LF"), "{}", run.stderr);
    glb_json(&std::fs::read(&target).expect("the GLB"));
}

#[test]
fn an_output_that_is_the_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let copy = out(&dir, "m.cob");
    std::fs::copy(corpus_file("molecule.cob"), &copy).unwrap();
    let run = cobweb(&["convert", &copy, &copy]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(std::fs::read(&copy).unwrap() == std::fs::read(corpus_file("molecule.cob")).unwrap());
}

#[test]
fn a_missing_input_is_an_error_naming_it() {
    let run = cobweb(&["convert", "/nonexistent/x.cob", "/tmp/never.glb"]);
    assert_eq!(run.code, 1);
    assert!(run.stderr.starts_with("error: /nonexistent/x.cob: cannot read"), "{}", run.stderr);
}

#[test]
fn an_output_already_there_is_replaced_whole_whether_it_was_longer_or_shorter() {
    // The CLI writes over an existing output in place and then cuts it to length (quicker on
    // ext4 than emptying it first): no byte of the old file may trail the new one, and a short
    // old file grows to the whole new one.
    let dir = tempfile::tempdir().unwrap();
    let fresh = out(&dir, "fresh.glb");
    let run = cobweb(&["convert", &corpus_file("dwarf.cob"), &fresh]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let expected = std::fs::read(&fresh).unwrap();
    for old_len in [expected.len() * 3 + 7, expected.len() / 2, 0] {
        let target = out(&dir, "again.glb");
        std::fs::write(&target, vec![0xAB; old_len]).unwrap();
        let run = cobweb(&["convert", &corpus_file("dwarf.cob"), &target]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(std::fs::read(&target).unwrap() == expected, "over an old file of {old_len} bytes the output differs from a fresh one");
    }
    // The same for a trueSpace output, whose bytes come whole rather than as GLB pieces.
    let cob = out(&dir, "back.cob");
    std::fs::write(&cob, vec![b'x'; 5 << 20]).unwrap();
    let run = cobweb(&["convert", "--flavour", "ascii", &corpus_file("molecule.cob"), &cob]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let fresh_cob = out(&dir, "fresh.cob");
    assert_eq!(cobweb(&["convert", "--flavour", "ascii", &corpus_file("molecule.cob"), &fresh_cob]).code, 0);
    assert!(std::fs::read(&cob).unwrap() == std::fs::read(&fresh_cob).unwrap(), "the ASCII output kept old bytes");
}

#[test]
fn an_output_that_is_a_device_is_written_without_cutting_it() {
    // /dev/null has no length to cut: the conversion must still succeed.
    let run = cobweb(&["convert", &corpus_file("molecule.cob"), "/dev/null", "--to", "glb"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
}

/// The benchmark's UV sphere at 160×160 (2.4 MB of ASCII: big enough for the reader to pass
/// over its UV list when they are not wanted), as it is and given the dwarf's first material
/// (with its shader boxes, which name dwarf.jpg) as its own.
fn spheres() -> Vec<(&'static str, cobweb_codec::File)> {
    use cobweb_codec::{Body, ChunkType};
    let plain = cobweb_scenes::synth::uv_sphere(160, 160);
    let sphere_id = plain.chunks.iter().find(|c| c.header.kind == ChunkType::POLH).expect("a mesh").header.id;
    let dwarf = cobweb_testkit::corpus::read_assimp("dwarf_ascii.cob");
    let mat = dwarf.chunks.iter().find(|c| matches!(c.body, Body::Material(_))).expect("a material").clone();
    let boxes = dwarf.chunks.iter().filter(|c| c.header.parent == mat.header.id && matches!(c.body, Body::ShaderBox(_))).cloned();
    let mut textured = plain.clone();
    let mut mat = mat.clone();
    assert_ne!(mat.header.id, sphere_id);
    mat.header.parent = sphere_id;
    let end = textured.chunks.len() - 1;
    textured.chunks.splice(end..end, std::iter::once(mat).chain(boxes));
    vec![("untextured", plain), ("textured", textured)]
}

#[test]
fn a_big_ascii_mesh_converts_to_the_glb_and_stl_of_the_full_read_textured_or_not() {
    // The CLI leaves unread the UVs its output does not use; what it writes must be what the
    // library makes from the file read whole.
    let dir = tempfile::tempdir().unwrap();
    for (name, file) in spheres() {
        let bytes = cobweb_codec::write(&file, cobweb_codec::Flavour::Ascii).expect("write").bytes;
        let input = out(&dir, "sphere.cob");
        std::fs::write(&input, &bytes).unwrap();
        let whole = cobweb_codec::read(&bytes).expect("read").file;

        let glb = out(&dir, "sphere.glb");
        let run = cobweb(&["convert", &input, &glb]);
        assert_eq!(run.code, 0, "{name}: {}", run.stderr);
        let written = std::fs::read(&glb).unwrap();
        let resolver = cobweb_gltf::DirectoryResolver::new(dir.path());
        assert!(written == cobweb_gltf::to_glb(&whole, &resolver).expect("to_glb").bytes, "{name}: the GLB differs from the full read's");
        let has_uvs = glb_json(&written)["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"].is_number();
        assert_eq!(has_uvs, name == "textured", "{name}");

        let stl = out(&dir, "sphere.stl");
        let run = cobweb(&["convert", &input, &stl]);
        assert_eq!(run.code, 0, "{name}: {}", run.stderr);
        let expected = cobweb_interop::stl_out::to_stl(&whole, "sphere").expect("to_stl").files.remove(0).bytes;
        assert!(std::fs::read(&stl).unwrap() == expected, "{name}: the STL differs from the full read's");
    }
}

#[test]
fn one_input_with_to_is_converted_beside_itself() {
    // `convert --to glb x.cob` writes x.glb next to it, `--to obj` x.obj with its x.mtl, and
    // `--to binary` of a binary file would be the file itself: refused, the input untouched.
    let dir = tempfile::tempdir().unwrap();
    let input = out(&dir, "x.cob");
    std::fs::copy(corpus_file("molecule.cob"), &input).unwrap();
    let before = std::fs::read(&input).unwrap();
    for (to, made) in [("glb", "x.glb"), ("obj", "x.mtl"), ("ascii", "")] {
        let run = cobweb(&["convert", "--to", to, &input]);
        if made.is_empty() {
            assert_eq!(run.code, 1, "{to}: {}", run.stderr);
            assert!(run.stderr.contains("is the input itself"), "{}", run.stderr);
        } else {
            assert_eq!(run.code, 0, "{to}: {}", run.stderr);
            assert!(dir.path().join(made).is_file(), "{to}: no {made}");
        }
    }
    assert_eq!(&std::fs::read(dir.path().join("x.glb")).unwrap()[..4], b"glTF");
    assert_eq!(std::fs::read(&input).unwrap(), before);
}
