//! The wasm face, run inside headless Chromium by wasm-bindgen-test (`npm test` does this with
//! chromedriver): what the viewer's worker calls must work in a real browser's WebAssembly.
#![cfg(target_arch = "wasm32")]

use cobweb_wasm::Document;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

// A real trueSpace file, compiled in so the browser needs no file access.
const MOLECULE: &[u8] = include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus/assimp/molecule.cob"));

#[wasm_bindgen_test]
fn molecule_opens_and_lists_its_chunks_in_the_browser() {
    let doc = Document::open("molecule.cob", MOLECULE.to_vec()).unwrap();
    let info: serde_json::Value = serde_json::from_str(&doc.info_json()).unwrap();
    let chunks = info["chunks"].as_array().unwrap();
    assert_eq!(chunks.iter().filter(|c| c["type"] == "PolH").count(), 4);
    assert_eq!(chunks.last().unwrap()["type"], "END ");
}

#[wasm_bindgen_test]
fn molecule_round_trips_byte_identical_in_the_browser() {
    let mut doc = Document::open("molecule.cob", MOLECULE.to_vec()).unwrap();
    assert_eq!(doc.export("binary").unwrap(), MOLECULE);
}

#[wasm_bindgen_test]
fn sample_converts_to_a_glb_in_the_browser() {
    let mut doc = Document::sample().unwrap();
    let glb = doc.glb().unwrap();
    assert_eq!(&glb[0..4], b"glTF");
    let stats: serde_json::Value = serde_json::from_str(&doc.stats_json()).unwrap();
    assert!(stats["triangles"].as_u64().unwrap() > 0);
}

#[wasm_bindgen_test]
fn damaged_input_is_an_error_not_a_trap() {
    let mut bad = MOLECULE.to_vec();
    bad.truncate(5000);
    assert!(Document::open("cut.cob", bad).is_err());
}
