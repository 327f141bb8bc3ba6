//! Shared by the integration tests: where the real files are.
#![allow(dead_code)]

use std::path::PathBuf;

/// `<repo>/../shared/corpus`, or `$COBWEB_CORPUS`. A missing corpus fails the test.
pub fn corpus() -> PathBuf {
    let dir = std::env::var_os("COBWEB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus")));
    assert!(dir.is_dir(), "the corpus is missing: expected it at {} (set COBWEB_CORPUS)", dir.display());
    dir
}

pub fn corpus_file(name: &str) -> Vec<u8> {
    let path = corpus().join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// The binary files of the corpus (the damaged one under history/ excluded).
pub const BINARY_FILES: &[&str] =
    &["assimp/dwarf.cob", "assimp/molecule.cob", "assimp/spider_4_3.cob", "assimp/spider_6_6.cob"];

pub const ASCII_FILES: &[&str] = &[
    "assimp/dwarf_ascii.cob",
    "assimp/molecule_ascii.cob",
    "assimp/spider_4_3_ascii.cob",
    "assimp/spider_6_6_ascii.cob",
    "assimp/history/molecule_ascii.pre-5819.cob",
];
