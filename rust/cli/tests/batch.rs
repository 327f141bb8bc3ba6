//! Batch conversion: folders recursed, names kept, failures listed, the rest converted.

use crate::common;

use std::path::Path;

use common::*;

fn copy(from: &str, to: &Path) {
    std::fs::create_dir_all(to.parent().unwrap()).unwrap();
    std::fs::copy(corpus_file(from), to).unwrap();
}

#[test]
fn a_folder_with_one_bad_file_converts_the_rest_and_exits_1() {
    let work = tempfile::tempdir().unwrap();
    let input = work.path().join("in");
    copy("dwarf.cob", &input.join("a/dwarf.cob"));
    copy("molecule_ascii.cob", &input.join("b/Molecule.COB"));
    copy("spider_6_6.cob", &input.join("spider.scn"));
    std::fs::write(input.join("b/broken.cob"), cobweb_testkit::unreadable_dwarf()).unwrap();
    std::fs::write(input.join("notes.txt"), "not a model").unwrap();
    let out_dir = work.path().join("out");

    let run = cobweb(&["convert", "--to", "glb", "--out-dir", out_dir.to_str().unwrap(), input.to_str().unwrap()]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    for done in ["a/dwarf.glb", "b/Molecule.glb", "spider.glb"] {
        let bytes = std::fs::read(out_dir.join(done)).unwrap_or_else(|_| panic!("{done} written; {}", run.stderr));
        glb_json(&bytes);
    }
    assert!(!out_dir.join("b/broken.glb").exists());
    assert!(!out_dir.join("notes.glb").exists(), "only .cob/.scn files are picked up in folders");
    let broken = input.join("b/broken.cob").display().to_string();
    assert!(run.stderr.contains(&format!("error: {broken}: chunk ")), "{}", run.stderr);
    assert!(run.stderr.contains("1 failed"), "{}", run.stderr);
    assert!(run.stderr.lines().any(|l| l.trim() == broken), "the summary lists the failure: {}", run.stderr);
}

#[test]
fn files_and_folders_mix_and_flavours_keep_their_extension() {
    let work = tempfile::tempdir().unwrap();
    let folder = work.path().join("models");
    copy("spider_4_3_ascii.cob", &folder.join("deep/er/spider.cob"));
    let out_dir = work.path().join("out");
    let run = cobweb(&[
        "convert",
        "--to",
        "binary",
        "--out-dir",
        out_dir.to_str().unwrap(),
        folder.to_str().unwrap(),
        &corpus_file("dwarf_ascii.cob"),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for name in ["deep/er/spider.cob", "dwarf_ascii.cob"] {
        let bytes = std::fs::read(out_dir.join(name)).unwrap();
        assert_eq!(&bytes[..16], b"Caligari V00.01B", "{name}");
    }
}

#[test]
fn two_inputs_of_one_output_name_both_convert_the_second_numbered_and_said() {
    // Two folders' `dwarf.cob` (the corpus dwarf and a molecule under that name) and a third
    // input `DWARF.cob`, one file with the first on Windows and macOS: written as dwarf.gltf,
    // dwarf~2.gltf and DWARF~3.gltf, each rename said, nothing failed.
    let work = tempfile::tempdir().unwrap();
    let out_dir = work.path().join("out");
    copy("molecule.cob", &work.path().join("x/dwarf.cob"));
    copy("molecule.cob", &work.path().join("y/DWARF.cob"));
    let run = cobweb(&[
        "convert",
        "--to",
        "gltf",
        "--out-dir",
        out_dir.to_str().unwrap(),
        &corpus_file("dwarf.cob"),
        work.path().join("x/dwarf.cob").to_str().unwrap(),
        work.path().join("y/DWARF.cob").to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stderr.contains("converted 3 of 3 files"), "{}", run.stderr);
    let renamed: Vec<&str> = run.stderr.lines().filter(|l| l.contains("written as")).collect();
    assert_eq!(renamed.len(), 2, "{}", run.stderr);
    for (output, input) in [("dwarf~2.gltf", "x/dwarf.cob"), ("DWARF~3.gltf", "y/DWARF.cob")] {
        assert!(renamed.iter().any(|l| l.contains(output) && l.contains(input)), "{output}: {renamed:?}");
    }
    let meshes = |name: &str| {
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(out_dir.join(name)).unwrap()).unwrap();
        json["meshes"].as_array().map_or(0, Vec::len)
    };
    let dwarf = meshes("dwarf.gltf");
    assert_eq!(meshes("dwarf~2.gltf"), meshes("DWARF~3.gltf"), "both molecules");
    assert_ne!(dwarf, meshes("dwarf~2.gltf"), "the first is the dwarf, not written over");
}

#[test]
fn a_file_given_twice_is_converted_once() {
    // The molecule by itself and again inside its folder, which is also given: one output.
    let work = tempfile::tempdir().unwrap();
    let out_dir = work.path().join("out");
    let file = work.path().join("in/molecule.cob");
    copy("molecule.cob", &file);
    let dir = work.path().join("in");
    let run = cobweb(&["convert", "--to", "glb", "--out-dir", out_dir.to_str().unwrap(), file.to_str().unwrap(), dir.to_str().unwrap(), file.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stderr.contains("converted 1 of 1 files"), "{}", run.stderr);
    let outputs: Vec<_> = std::fs::read_dir(&out_dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(outputs, ["molecule.glb"]);
}

#[test]
fn no_output_is_written_over_another_input_of_the_batch() {
    // Binary files into the folder of the first input: its own output would be itself (refused,
    // as before), and the second input's, `dir/x.cob`, is the first input: written as
    // `dir/x~2.cob` instead, said, and the first input left as it was.
    let work = tempfile::tempdir().unwrap();
    let dir = work.path().join("dir");
    let first = dir.join("x.cob");
    let second = work.path().join("other/x.cob");
    copy("molecule.cob", &first);
    copy("spider_6_6.cob", &second);
    let before = std::fs::read(&first).unwrap();
    let run = cobweb(&["convert", "--to", "binary", "--out-dir", dir.to_str().unwrap(), first.to_str().unwrap(), second.to_str().unwrap()]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains("is the input itself"), "{}", run.stderr);
    assert!(run.stderr.contains("x~2.cob") && run.stderr.contains("is an input of this batch"), "{}", run.stderr);
    assert_eq!(std::fs::read(&first).unwrap(), before, "the first input is untouched");
    assert_eq!(std::fs::read(dir.join("x~2.cob")).unwrap(), std::fs::read(&second).unwrap(), "the spider, binary as it was");
}

#[test]
fn a_batch_run_again_into_a_folder_inside_its_input_does_not_take_its_outputs_for_inputs() {
    // `--out-dir in/out in/` twice: the second run searches in/ but not in/out/, so it converts
    // the molecule once more into in/out/molecule.cob, the same bytes, and nothing else.
    let work = tempfile::tempdir().unwrap();
    let input = work.path().join("in");
    let out_dir = input.join("out");
    copy("molecule.cob", &input.join("molecule.cob"));
    for _ in 0..2 {
        let run = cobweb(&["convert", "--to", "binary", "--out-dir", out_dir.to_str().unwrap(), input.to_str().unwrap()]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        assert!(run.stderr.contains("converted 1 of 1 files"), "{}", run.stderr);
    }
    let outputs: Vec<_> = std::fs::read_dir(&out_dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(outputs, ["molecule.cob"]);
}

#[test]
fn an_input_refused_before_converting_counts_in_the_summary() {
    // A missing input and a readable one: "converted 1 of 2", not "1 of 1; 1 failed".
    let work = tempfile::tempdir().unwrap();
    let out_dir = work.path().join("out");
    let missing = work.path().join("gone.cob");
    let run = cobweb(&["convert", "--to", "glb", "--out-dir", out_dir.to_str().unwrap(), &corpus_file("molecule.cob"), missing.to_str().unwrap()]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains("converted 1 of 2 files"), "{}", run.stderr);
}

#[test]
fn quiet_batch_prints_nothing_when_all_is_well() {
    let work = tempfile::tempdir().unwrap();
    let out_dir = work.path().join("out");
    let run = cobweb(&["--quiet", "convert", "--to", "glb", "--out-dir", out_dir.to_str().unwrap(), &corpus_file("molecule.cob")]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(run.stderr, "");
    assert!(out_dir.join("molecule.glb").is_file());
}
