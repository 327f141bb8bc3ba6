//! Parent resolution and the thumbnail decoder, on real files and fixtures.

use crate::common;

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

/// What a writer that gives every chunk id 0, or a hand edit that changed an object's id, leaves:
/// materials and shader boxes that belong to nothing. They are taken as the last mesh's (the box
/// as the last material's) before them, as trueSpace orders them, and `validate` still says so.
#[test]
fn a_material_at_the_top_level_or_with_a_lost_parent_is_taken_as_the_mesh_before_its() {
    let mesh = |id| chunk(b"PolH", 0, 8, id, 0, Body::PolH(cobweb_testkit::mesh_of(8, node("M", 0), vec![[0.0; 3]; 3], vec![], vec![(0, 0, vec![(0, 0), (1, 0), (2, 0)])], 0, 0)));
    let mat = |id, parent| chunk(b"Mat1", 0, 6, id, parent, Body::Material(Material::plain(0, Shader::Phong, Facet::Auto, [0.2, 0.4, 0.6])));
    let shbx = |id, parent| chunk(b"ShBx", 0, 4, id, parent, Body::ShaderBox(ShaderBox { records: vec![] }));
    let f = file(vec![mesh(0), mat(0, 0), shbx(0, 0), mesh(7), mat(8, 99), mat(9, 7), end()]);
    let (parents, warnings) = tree::parents(&f);
    assert_eq!(parents, [None, Some(0), Some(1), None, Some(3), Some(3), None]);
    let said: Vec<_> = warnings.iter().map(|w| (w.code.as_str(), w.place.chunk.unwrap().1, w.message.as_str())).collect();
    assert_eq!(said.len(), 3, "{said:?}");
    assert!(said[0].2.contains("a material at the top level belongs to nothing; it is taken as the mesh's before it, PolH id 0"), "{said:?}");
    assert!(said[1].2.contains("a shader box at the top level"), "{said:?}");
    assert!(said[2].2.contains("its parent id 99 matches no earlier chunk") && said[2].2.contains("PolH id 7"), "{said:?}");
    let problems: Vec<String> = validate::check(&f).iter().map(|p| p.to_string()).collect();
    assert!(problems.iter().any(|p| p.contains("chunk Mat1 id 0") && p.contains("top level")), "{problems:?}");
    assert!(problems.iter().any(|p| p.contains("chunk Mat1 id 8") && p.contains("parent id 99")), "{problems:?}");
    assert!(!problems.iter().any(|p| p.contains("chunk Mat1 id 9")), "{problems:?}");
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
fn a_thumbnail_is_shown_as_far_as_its_bytes_go_and_what_was_assumed_is_said() {
    let note = |t: &Thumbnail| thumbnail::decode_noting(t).map(|(rgb, note)| (rgb.pixels, note.unwrap_or_default()));
    // Running on past its rows (1 MB of 7s for a 1 x 2 image): the rows, the rest left out.
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 8, zipped: zlib(&vec![7u8; 1 << 20]) };
    let (pixels, said) = note(&t).expect("shown");
    assert_eq!(pixels, [7; 6]);
    assert!(said.contains("runs on"), "{said}");
    // A declared size that disagrees with pixels that are all there: read, and said.
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 12, zipped: zlib(&[1, 2, 3, 0, 4, 5, 6, 0]) };
    let (pixels, said) = note(&t).expect("shown");
    assert_eq!(pixels, [6, 5, 4, 3, 2, 1]);
    assert!(said.contains("declares 12"), "{said}");
    // Rows packed without BMP's padding (3 bytes, not 4).
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 6, zipped: zlib(&[1, 2, 3, 4, 5, 6]) };
    let (pixels, said) = note(&t).expect("shown");
    assert_eq!(pixels, [6, 5, 4, 3, 2, 1]);
    assert!(said.contains("not padded"), "{said}");
    // Cut short after the bottom row: the top row is black.
    let zipped = zlib(&[1, 2, 3, 0, 4, 5, 6, 0]);
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 8, zipped: zlib(&[1, 2, 3, 0]) };
    let (pixels, said) = note(&t).expect("shown");
    assert_eq!(pixels, [0, 0, 0, 3, 2, 1]);
    assert!(said.contains("1 of its 2 rows"), "{said}");
    // A zlib stream damaged half way: what inflated before the damage.
    let mut cut = zipped.clone();
    cut.truncate(cut.len() - 6);
    let t = Thumbnail { header: bmp_header(1, 2), raw_size: 8, zipped: cut };
    let (pixels, said) = note(&t).expect("shown");
    assert_eq!(pixels, [0, 0, 0, 3, 2, 1]);
    assert!(said.contains("zlib data is damaged") && said.contains("1 of its 2 rows"), "{said}");
    // 32-bit rows (BGRX).
    let mut h32 = bmp_header(1, 1);
    h32[14] = 32;
    let t = Thumbnail { header: h32, raw_size: 4, zipped: zlib(&[10, 20, 30, 0]) };
    assert_eq!(note(&t).expect("shown"), (vec![30, 20, 10], String::new()));
    // Nothing to show: no whole row, or more pixels than the compressed bytes can hold.
    let t = Thumbnail { header: bmp_header(2, 2), raw_size: 16, zipped: zlib(&[1, 2]) };
    assert_eq!(thumbnail::decode(&t).unwrap_err().kind(), ErrorKind::BadBody);
    let t = Thumbnail { header: bmp_header(4000, 4000), raw_size: 48_000_000, zipped: zlib(&[0; 16]) };
    assert!(thumbnail::decode(&t).unwrap_err().message.contains("more than its"));
    let t = Thumbnail { header: bmp_header(100_000, 100_000), raw_size: 8, zipped: vec![] };
    assert!(thumbnail::decode(&t).is_err());
}

#[test]
fn a_damaged_thumbnail_is_said_when_the_file_opens_and_an_intact_one_is_not() {
    let bytes = std::fs::read(common::corpus().join("assimp").join("dwarf.cob")).expect("dwarf.cob");
    let d = read(&bytes).expect("reads");
    assert!(!d.warnings.iter().any(|w| w.code == "bad-thumbnail"), "{:?}", d.warnings);
    let mut file = d.file;
    for c in &mut file.chunks {
        if let Body::Thumbnail(t) = &mut c.body {
            t.zipped.truncate(t.zipped.len() / 2);
        }
    }
    let damaged = write(&file, Flavour::Binary).expect("writes").bytes;
    let d = read(&damaged).expect("still reads");
    let w = d.warnings.iter().find(|w| w.code == "bad-thumbnail").expect("a bad-thumbnail warning");
    assert_eq!(w.place.chunk.map(|c| c.0), Some(ChunkType::BITM));
    assert!(w.message.contains("rows"), "{w}");
}
