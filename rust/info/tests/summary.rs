//! The `info` summary and one chunk's details, on real files and fixtures.

use cobweb_codec::*;
use cobweb_info as info;
use cobweb_testkit::{chunk, corpus_file, end, file};

#[test]
fn info_lists_every_chunk_in_file_order_with_names_and_versions() {
    let d = read(&corpus_file("assimp/molecule.cob")).unwrap();
    let info = info::info("molecule.cob", &d);
    let json: serde_json::Value = serde_json::to_value(&info).unwrap();
    assert_eq!(json["file"], "molecule.cob");
    assert_eq!(json["flavour"], "binary");
    assert_eq!(json["version"], "V00.01");
    let chunks = json["chunks"].as_array().unwrap();
    assert_eq!(chunks.len(), d.file.chunks.len());
    assert_eq!(chunks.last().unwrap()["type"], "END ");
    assert_eq!(chunks[0], serde_json::json!({"type": "BitM", "version": "0.01", "id": 0, "parent": 0, "parent_index": null, "offset": 32, "size": 5116}));
    assert_eq!(chunks[1]["name"], "Nitrogen");
    assert_eq!(chunks[2]["type"], "Unit");
    assert_eq!(chunks[2]["parent_index"], 1, "the group's Unit is owned by the group");
    let names: Vec<&str> = chunks.iter().filter(|c| c["type"] == "PolH").map(|c| c["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["Sphere", "Sphere,1", "Sphere,3", "Sphere,2"]);
    assert_eq!(json["warnings"], serde_json::json!([]));
}

#[test]
fn info_names_channels_and_reports_orphans_as_warnings() {
    let d = read(&corpus_file("assimp/dwarf.cob")).unwrap();
    let info = info::info("dwarf.cob", &d);
    assert_eq!(info.chunks.iter().filter(|c| c.name.as_deref() == Some("AnimationSet0")).count(), 1481);
    let orphan = Decoded { file: file(vec![chunk(b"Unit", 0, 1, 2, 77, Body::Unit(Unit { units: 1 })), end()]), warnings: vec![], repaired: None };
    let info = info::info("x.cob", &orphan);
    assert_eq!(info.warnings.len(), 1);
    assert_eq!(info.warnings[0].code, "orphan-parent");
    assert_eq!(info.warnings[0].kind.as_deref(), Some("Unit"));
}

#[test]
fn the_chunk_tree_names_objects_as_they_read_as_the_glb_does() {
    // A group named as a C writer leaves a fixed buffer (`Body`, a NUL, leftovers) and one an
    // editor saved as UTF-8 (`Café`'s é as two bytes): the tree shows `Body` and `Café`, as
    // the GLB's nodes are named; the model keeps every byte.
    let group = |text: &str, dupecount: i16| {
        let mut node = cobweb_testkit::node("x", 0);
        node.name = Name { text: text.to_string(), dupecount };
        Body::Group(Group { node })
    };
    let f = file(vec![chunk(b"Grou", 0, 1, 1, 0, group("Body\0\u{e0}\u{1}junk", 0)), chunk(b"Grou", 0, 1, 2, 0, group("Caf\u{c3}\u{a9}", 2)), end()]);
    let d = Decoded { file: f, warnings: vec![], repaired: None };
    let names: Vec<Option<String>> = info::info("x.cob", &d).chunks.iter().map(|c| c.name.clone()).collect();
    assert_eq!(names, [Some("Body".to_string()), Some("Café,2".to_string()), None]);
    let Body::Group(g) = &d.file.chunks[0].body else { unreachable!() };
    assert_eq!(g.node.name.text.len(), "Body\0\u{e0}\u{1}junk".len(), "the model keeps the leftovers");
}

#[test]
fn chunk_details_show_decoded_fields_and_say_when_a_body_is_raw() {
    let d = read(&corpus_file("assimp/dwarf.cob")).unwrap();
    let mat = d.file.chunks.iter().find(|c| c.header.kind == ChunkType::MAT1).unwrap();
    let v = info::chunk_details(mat);
    assert_eq!(v["type"], "Mat1");
    assert_eq!(v["fields"]["texture"]["path"], "dwarf.jpg");
    assert_eq!(v["fields"]["shader"], "Phong");
    let shbx = d.file.chunks.iter().find(|c| c.header.kind == ChunkType::SHBX).unwrap();
    let v = info::chunk_details(shbx);
    assert_eq!(v["fields"]["records"][0]["name"], "caligari texture");
    assert_eq!(v["fields"]["records"][0]["params"][0]["value"]["String"], "dwarf.jpg");
    let mesh = d.file.chunks.iter().find(|c| c.header.kind == ChunkType::POLH).unwrap();
    let v = info::chunk_details(mesh);
    assert_eq!((v["fields"]["vertices"].as_u64(), v["fields"]["faces"].as_u64()), (Some(1485), Some(1896)));
    let raw = chunk(b"Scen", 0, 1, 5, 0, Body::Raw(Raw { flavour: Flavour::Binary, data: vec![1, 2, 3] }));
    let v = info::chunk_details(&raw);
    assert_eq!(v["fields"]["raw"], true);
    assert!(v["fields"]["note"].as_str().unwrap().contains("uninterpreted"));
}

#[test]
fn info_says_why_the_other_flavour_cannot_hold_a_file() {
    // An ASCII light of V0.03 with a sharpness field, which that version lacks: binary cannot
    // hold it, and the reader's flavour-bound warning becomes the file's mark.
    let body = "Name Lamp\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 0\n0 1 0 0\n0 0 1 10\n0 0 0 1\n\
                Light type spot\nShadows 1 shadow type 1 sharpness 3\nrgb 1,1,1\nangle 30 hotspot 20 falloff 1\n";
    let src = format!(
        "Caligari V00.01ALH             \nLght V0.03 Id 5 Parent 0 Size {:08}\n{body}END  V1.00 Id 0 Parent 0 Size        0",
        body.len() + 1
    );
    let d = read(src.as_bytes()).unwrap();
    let reason = info::info("lamp.scn", &d).flavour_bound.expect("info marks the file");
    assert!(reason.contains("Lght V0.03 id 5"), "{reason}");
    let plain = read(&corpus_file("assimp/molecule_ascii.cob")).unwrap();
    assert_eq!(info::info("molecule_ascii.cob", &plain).flavour_bound, None, "a file trueSpace wrote crosses");
}
