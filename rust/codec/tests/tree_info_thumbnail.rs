//! Parent resolution, the `info` summary and the thumbnail decoder, on real files and fixtures.

mod common;

use cobweb_codec::*;
use common::*;

#[test]
fn a_parent_id_names_the_nearest_earlier_chunk_that_can_own_children() {
    // OLay 10 repeats the group's id: a later child of 10 still belongs to the group, and a
    // second group reusing id 10 takes over from there.
    let unit = |id, parent| chunk(b"Unit", 0, 1, id, parent, Body::Unit(Unit { units: 1 }));
    let layer = Body::Layer(Layer { layer_index: 0, show_notebook: 0, object_mode_off: 0 });
    let f = file(vec![
        chunk(b"Grou", 0, 1, 10, 0, Body::Group(Group { node: node("A", 0) })),
        chunk(b"OLay", 0, 1, 10, 0, layer.clone()),
        unit(11, 10),
        chunk(b"Grou", 0, 1, 10, 0, Body::Group(Group { node: node("B", 0) })),
        unit(12, 10),
        unit(13, 99),
        end(),
    ]);
    let (parents, warnings) = tree::parents(&f);
    assert_eq!(parents, [None, None, Some(0), None, Some(3), None, None]);
    assert_eq!(warnings.len(), 1);
    assert_eq!(warnings[0].code, "orphan-parent");
    assert_eq!(warnings[0].place.chunk, Some((ChunkType::UNIT, 13)));
}

#[test]
fn every_parent_in_the_binary_corpus_resolves_to_an_earlier_owner() {
    for name in BINARY_FILES {
        let d = read(&corpus_file(name)).unwrap();
        let (parents, warnings) = tree::parents(&d.file);
        assert!(warnings.is_empty(), "{name}: {warnings:?}");
        for (i, c) in d.file.chunks.iter().enumerate() {
            assert_eq!(parents[i].is_some(), c.header.parent != 0, "{name}: chunk {i}");
            if let Some(p) = parents[i] {
                assert!(p < i && d.file.chunks[p].header.id == c.header.parent);
            }
        }
        // Every material hangs under a mesh, every shader box under a material.
        for (i, c) in d.file.chunks.iter().enumerate() {
            let parent_kind = parents[i].map(|p| d.file.chunks[p].header.kind);
            match c.header.kind {
                ChunkType::MAT1 => assert_eq!(parent_kind, Some(ChunkType::POLH), "{name}"),
                ChunkType::SHBX => assert_eq!(parent_kind, Some(ChunkType::MAT1), "{name}"),
                _ => {}
            }
        }
    }
}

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
    let orphan = Decoded { file: file(vec![chunk(b"Unit", 0, 1, 2, 77, Body::Unit(Unit { units: 1 })), end()]), warnings: vec![] };
    let info = info::info("x.cob", &orphan);
    assert_eq!(info.warnings.len(), 1);
    assert_eq!(info.warnings[0].code, "orphan-parent");
    assert_eq!(info.warnings[0].kind.as_deref(), Some("Unit"));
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
fn the_corpus_thumbnails_decode_to_94_by_94_rgb() {
    for name in BINARY_FILES {
        let d = read(&corpus_file(name)).unwrap();
        let t = d.file.chunks.iter().find_map(|c| match &c.body { Body::Thumbnail(t) => Some(t), _ => None }).unwrap();
        let rgb = thumbnail::decode(t).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((rgb.width, rgb.height, rgb.pixels.len()), (94, 94, 94 * 94 * 3), "{name}");
        assert!(rgb.pixels.iter().any(|&p| p != rgb.pixels[0]), "{name}: a flat image");
    }
}

fn bmp_header(w: i32, h: i32) -> Vec<u8> {
    let mut b = vec![0u8; 40];
    b[0] = 40;
    b[4..8].copy_from_slice(&w.to_le_bytes());
    b[8..12].copy_from_slice(&h.to_le_bytes());
    b[12] = 1;
    b[14] = 24;
    b
}

fn zlib(data: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut e = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    e.write_all(data).unwrap();
    e.finish().unwrap()
}

#[test]
fn a_thumbnail_is_flipped_to_top_row_first_and_bgr_becomes_rgb() {
    // 1 x 2, bottom-up: the first stored row (padded to 4 bytes) is the bottom one.
    let raw = [1, 2, 3, 0, 4, 5, 6, 0];
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 8, zipped: zlib(&raw) };
    let rgb = thumbnail::decode(&t).unwrap();
    assert_eq!(rgb.pixels, [6, 5, 4, 3, 2, 1]);
}

#[test]
fn a_thumbnail_that_inflates_beyond_its_declared_size_is_refused() {
    let big = vec![7u8; 1 << 20];
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 8, zipped: zlib(&big) };
    assert_eq!(thumbnail::decode(&t).unwrap_err().kind, ErrorKind::BadBody);
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 12, zipped: zlib(&[0; 12]) };
    assert!(thumbnail::decode(&t).unwrap_err().message.contains("declares"));
    let t = Thumbnail { header: bmp_header(100_000, 100_000), raw_size: 8, zipped: vec![] };
    assert!(thumbnail::decode(&t).is_err());
}
