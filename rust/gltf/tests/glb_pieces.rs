//! The GLB the CLI writes in pieces (`to_glb_parts` + `Glb::write_to`) is, byte for byte, the
//! one `to_glb` lays out in one vector, for the corpus and for meshes big enough that their
//! arrays are kept as their own pieces (u16 and u32 indices both).

use crate::common;

use cobweb_gltf::{to_glb, to_glb_parts, DirectoryResolver, Options};
use common::*;

fn pieces_and_whole(file: &cobweb_codec::File, textures: &DirectoryResolver) -> (Vec<u8>, Vec<u8>) {
    let whole = to_glb(file, textures).expect("to_glb").bytes;
    let parts = to_glb_parts(file, textures, &Options::default()).expect("to_glb_parts");
    let mut written = Vec::new();
    parts.glb.write_to(&mut written).expect("write");
    assert_eq!(parts.glb.len(), written.len());
    (written, whole)
}

#[test]
fn glb_written_in_pieces_is_the_same_bytes_as_the_whole_for_every_corpus_file() {
    let textures = DirectoryResolver::new(corpus().join("assimp").join("textures"));
    let mut checked = 0;
    for entry in std::fs::read_dir(corpus().join("assimp")).expect("corpus") {
        let path = entry.expect("entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("cob") {
            continue;
        }
        let bytes = std::fs::read(&path).expect("read");
        let Ok(decoded) = cobweb_codec::read(&bytes) else { continue };
        let (written, whole) = pieces_and_whole(&decoded.file, &textures);
        assert!(written == whole, "{}: pieces differ from the whole GLB", path.display());
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} corpus files converted");
}

#[test]
fn glb_written_in_pieces_is_the_same_bytes_for_meshes_with_u16_and_u32_indices() {
    let textures = DirectoryResolver::new(corpus().join("assimp").join("textures"));
    // 100 × 100: 10,000 vertices (u16 indices), arrays well over the size kept as pieces;
    // 300 × 300: 90,000 vertices (u32 indices).
    for (segments, rings) in [(100, 100), (300, 300)] {
        let file = cobweb_scenes::synth::uv_sphere(segments, rings);
        let (written, whole) = pieces_and_whole(&file, &textures);
        assert!(written == whole, "{segments}×{rings} sphere: pieces differ from the whole GLB");
        let json_len = u32::from_le_bytes(whole[12..16].try_into().expect("4 bytes")) as usize;
        let json: serde_json::Value = serde_json::from_slice(&whole[20..20 + json_len]).expect("JSON");
        let indices = &json["accessors"][json["meshes"][0]["primitives"][0]["indices"].as_u64().expect("indices") as usize];
        let wanted = if segments == 100 { 5123 } else { 5125 };
        assert_eq!(indices["componentType"], wanted, "{segments}×{rings} sphere index type");
    }
}
