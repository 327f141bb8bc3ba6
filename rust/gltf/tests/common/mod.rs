//! Shared by the integration tests: the corpus, GLB parsing, and the folder the tests write
//! their GLBs to (for the Khronos validator, run by hand: see scripts in the report).
#![allow(dead_code)]

use std::path::PathBuf;

#[allow(unused_imports)]
pub use cobweb_testkit::{corpus, read_assimp as read, TRUESPACE};

/// Where GLBs made by the tests are written: $COBWEB_GLB_OUT, or target/gltf-test-output.
pub fn out_dir() -> PathBuf {
    let dir = std::env::var_os("COBWEB_GLB_OUT")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/gltf-test-output")));
    std::fs::create_dir_all(&dir).expect("output dir");
    dir
}

pub fn save(name: &str, bytes: &[u8]) {
    std::fs::write(out_dir().join(name), bytes).expect("write GLB");
}

/// The JSON chunk of a GLB, parsed.
pub fn json_of(glb: &[u8]) -> serde_json::Value {
    let g = gltf::binary::Glb::from_slice(glb).expect("a GLB");
    serde_json::from_slice(&g.json).expect("JSON chunk")
}

pub fn column_major_to_rows(m: &[f64; 16]) -> [[f64; 4]; 4] {
    let mut r = [[0.0; 4]; 4];
    for c in 0..4 {
        for row in 0..4 {
            r[row][c] = m[c * 4 + row];
        }
    }
    r
}
