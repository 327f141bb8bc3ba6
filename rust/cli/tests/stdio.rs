//! `-` as input and output.

use crate::common;

use common::*;

#[test]
fn stdin_to_stdout_as_glb() {
    let bytes = std::fs::read(corpus_file("dwarf.cob")).unwrap();
    let run = cobweb_with_stdin(&["convert", "--to", "glb", "-", "-"], Some(&bytes));
    assert_eq!(run.code, 0, "{}", run.stderr);
    glb_json(&run.stdout);
}

#[test]
fn file_to_stdout_as_ascii() {
    let run = cobweb(&["convert", "--to", "ascii", &corpus_file("molecule.cob"), "-"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(&run.stdout[..16], b"Caligari V00.01A");
}

#[test]
fn stdin_to_a_file_follows_its_extension() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("spider.gltf");
    let bytes = std::fs::read(corpus_file("spider_6_6_ascii.cob")).unwrap();
    let run = cobweb_with_stdin(&["convert", "-", target.to_str().unwrap()], Some(&bytes));
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&target).unwrap()).unwrap();
    assert_eq!(json["asset"]["version"], "2.0");
}

#[test]
fn info_and_validate_read_stdin() {
    let bytes = std::fs::read(corpus_file("molecule.cob")).unwrap();
    let run = cobweb_with_stdin(&["info", "--json", "-"], Some(&bytes));
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(doc["file"], "<stdin>");
    assert_eq!(doc["chunks"].as_array().unwrap().len(), 41);
    let run = cobweb_with_stdin(&["validate", "-"], Some(&bytes));
    assert_eq!(run.code, 0, "{}", run.stderr);
}

#[test]
fn a_bad_stdin_names_stdin() {
    let run = cobweb_with_stdin(&["convert", "--to", "glb", "-", "-"], Some(b"not a trueSpace file at all, sorry"));
    assert_eq!(run.code, 1);
    assert!(run.stderr.starts_with("error: <stdin>: "), "{}", run.stderr);
    assert!(run.stdout.is_empty());
}
