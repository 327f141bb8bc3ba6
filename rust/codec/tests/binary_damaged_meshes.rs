//! Binary meshes that damage broke, the real spider with its bytes hit: a face list with a
//! damaged byte, lost bytes or a smaller count keeps every face that reads; counts zeroed and
//! bytes lost or added before the faces leave the lists found by their content. Each copy is
//! written back byte for byte.

use crate::common;

use cobweb_codec::*;
use common::*;

/// The spider's bytes, and where its mesh's face `k` starts (the flags byte).
fn spider_face_at(k: usize) -> (Vec<u8>, PolyMesh, usize) {
    let bytes = corpus_file("assimp/spider_6_6.cob");
    let d = read(&bytes).unwrap();
    let c = d.file.chunks.iter().find(|c| c.header.kind == ChunkType::POLH).expect("the mesh");
    let Body::PolH(m) = &c.body else { panic!("typed") };
    let body = c.span.offset as usize + 20;
    let name = u16::from_le_bytes([bytes[body + 2], bytes[body + 3]]) as usize;
    let mut at = body + 4 + name + 96 + 4 + 12 * m.vertices.len() + 4 + 8 * m.uvs.len() + 4;
    for f in &m.faces[..k] {
        at += if f.is_hole() { 3 } else { 5 } + 8 * f.corner_count as usize;
    }
    (bytes, m.clone(), at)
}

fn mesh_of(d: &Decoded) -> &PolyMesh {
    d.file.chunks.iter().find_map(|c| if let Body::PolH(m) = &c.body { Some(m) } else { None }).unwrap_or_else(|| panic!("no typed mesh: {:?}", d.warnings))
}

#[test]
fn a_face_list_a_damaged_byte_broke_keeps_every_face_that_reads() {
    // Face 500 of the spider's 1,368 with its corner count's high byte hit (4 corners read as
    // 260), and with 20 of its bytes zeroed: the faces before it and after the damage are read,
    // the damaged stretch passed over, and the file goes back byte for byte.
    for (what, damage) in [("a corner count", 0usize), ("20 zeroed bytes", 1)] {
        let (mut bytes, whole, at) = spider_face_at(500);
        match damage {
            0 => bytes[at + 2] = 1,
            _ => bytes[at..at + 20].fill(0),
        }
        let d = read(&bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
        let m = mesh_of(&d);
        assert_eq!(m.vertices, whole.vertices, "{what}");
        assert!(m.faces.len() >= whole.faces.len() - 2 && m.faces.len() < whole.faces.len(), "{what}: {} faces", m.faces.len());
        assert_eq!(&m.faces[..500], &whole.faces[..500], "{what}: the faces before the damage");
        let corners = |m: &PolyMesh, f: &[FaceEntry]| f.iter().map(|f| m.corners_of(f).to_vec()).collect::<Vec<_>>();
        let tail = |m: &PolyMesh| corners(m, &m.faces[m.faces.len() - 800..]);
        assert_eq!(tail(m), tail(&whole), "{what}: the faces after it");
        assert_eq!((m.draw_flags, m.radiosity_quality), (whole.draw_flags, whole.radiosity_quality), "{what}");
        let w = d.warnings.iter().find(|w| w.code == "damaged-faces").unwrap_or_else(|| panic!("{what}: {:?}", d.warnings));
        assert!(w.message.contains("passed over") && w.message.contains(&format!("at byte {at}")), "{what}: {w}");
        assert!(binary::write(&d.file).unwrap().bytes == bytes, "{what}: the file goes back as it came");
    }
}

#[test]
fn a_face_list_that_lost_bytes_keeps_the_faces_on_both_sides() {
    // 33 bytes gone from inside face 500: everything after moves up, so the mesh's size runs
    // into the chunk after it. The faces before and after the loss still read.
    let (whole_bytes, whole, at) = spider_face_at(500);
    let mut bytes = whole_bytes[..at + 7].to_vec();
    bytes.extend_from_slice(&whole_bytes[at + 40..]);
    let d = read(&bytes).unwrap();
    let m = mesh_of(&d);
    assert_eq!(m.vertices, whole.vertices);
    assert!(m.faces.len() >= whole.faces.len() - 3, "{} faces", m.faces.len());
    assert!(d.warnings.iter().any(|w| w.code == "damaged-faces" || w.code == "damaged-header"), "{:?}", d.warnings);
    assert!(binary::write(&d.file).unwrap().bytes == bytes, "the file goes back as it came");
}

#[test]
fn a_mesh_whose_face_list_reads_nowhere_past_the_damage_keeps_the_faces_before_it() {
    // Every byte from face 500 on made 0xff: no face reads there; the 500 before it are kept.
    let (mut bytes, whole, at) = spider_face_at(500);
    let mesh_end = read(&bytes).unwrap().file.chunks.iter().find(|c| c.header.kind == ChunkType::POLH).map(|c| (c.span.offset + c.span.len) as usize).unwrap();
    bytes[at..mesh_end - 4].fill(0xff);
    let d = read(&bytes).unwrap();
    let m = mesh_of(&d);
    assert_eq!(&m.faces[..], &whole.faces[..500]);
    let w = d.warnings.iter().find(|w| w.code == "damaged-faces").expect("said");
    assert!(w.message.contains("500 of 1368 faces") && w.message.contains("nothing reads"), "{w}");
    assert!(binary::write(&d.file).unwrap().bytes == bytes);
}

#[test]
fn a_face_count_damage_made_smaller_keeps_every_face_that_follows() {
    // The spider's face count zeroed (a sector read as zeros would), or made 5: the faces after
    // it read plausibly to the tail, so they are all taken.
    for count in [0u32, 5] {
        let (mut bytes, whole, at) = spider_face_at(0);
        bytes[at - 4..at].copy_from_slice(&count.to_le_bytes());
        let d = read(&bytes).unwrap();
        let m = mesh_of(&d);
        assert_eq!((&m.faces, &m.corners), (&whole.faces, &whole.corners), "count {count}");
        let w = d.warnings.iter().find(|w| w.code == "damaged-faces").unwrap_or_else(|| panic!("{:?}", d.warnings));
        assert!(w.message.contains(&format!("its face count says {count}, but more faces follow")), "{w}");
        assert!(binary::write(&d.file).unwrap().bytes == bytes, "back as it came");
    }
    // A mesh whose faces all read to its tail is left as it is: nothing said.
    let (bytes, _, _) = spider_face_at(0);
    assert!(!read(&bytes).unwrap().warnings.iter().any(|w| w.code == "damaged-faces"));
}

/// The spider's mesh with its counts' places: the vertex count, the UV count, the face count.
fn spider_counts() -> (Vec<u8>, PolyMesh, [usize; 3], usize) {
    let (bytes, whole, first_face) = spider_face_at(0);
    let face_count = first_face - 4;
    let uv_count = face_count - 4 - 8 * whole.uvs.len();
    let vertex_count = uv_count - 4 - 12 * whole.vertices.len();
    let mesh = read(&bytes).unwrap().file.chunks.iter().find(|c| c.header.kind == ChunkType::POLH).unwrap().span.offset as usize;
    (bytes, whole, [vertex_count, uv_count, face_count], mesh)
}

#[test]
fn counts_damage_zeroed_before_the_faces_leave_the_lists_found_by_their_content() {
    // A vertex count or a UV count zeroed (a sector read as zeros, here only the count), or a
    // sector zeroed across the vertex count and the first vertices: the face list is found
    // where exactly its count of faces reads to the tail, the UVs where their count leads to it,
    // and the vertices fill the rest, so every face keeps what it names.
    let (clean, whole, [vc, uc, _], _) = spider_counts();
    for (what, zero) in [("the vertex count", vc..vc + 4), ("the UV count", uc..uc + 4), ("a run across the vertex count", vc - 40..vc + 400)] {
        let mut bytes = clean.clone();
        bytes[zero.clone()].fill(0);
        let d = read(&bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
        let m = mesh_of(&d);
        assert_eq!((&m.faces, &m.corners), (&whole.faces, &whole.corners), "{what}: every face");
        assert_eq!(m.uvs, whole.uvs, "{what}: every UV");
        assert_eq!(m.vertices.len(), whole.vertices.len(), "{what}");
        for (i, (got, was)) in m.vertices.iter().zip(&whole.vertices).enumerate() {
            let (from, to) = (vc + 4 + 12 * i, vc + 16 + 12 * i);
            if zero.end <= from || zero.start >= to {
                assert_eq!(got, was, "{what}: vertex {i}, outside the zeroed run");
            }
        }
        let w = d.warnings.iter().find(|w| w.code == "damaged-faces").unwrap_or_else(|| panic!("{what}: {:?}", d.warnings));
        assert!(w.message.contains("found by their content") && w.message.contains("cannot be right"), "{what}: {w}");
        assert!(binary::write(&d.file).unwrap().bytes == bytes, "{what}: back as it came");
    }
}

#[test]
fn bytes_lost_or_added_among_the_vertices_are_stepped_over_where_the_edges_say() {
    // 4 or 16 bytes lost, or 8 added, 1,000 bytes into the vertex list (a bad copy): the
    // vertices before the damage read in step from the front, those after it from the back,
    // the split put where the mesh's edges are shortest. At most the vertices the damage
    // touched differ; every face and UV is kept.
    let (clean, whole, [vc, _, _], mesh) = spider_counts();
    let at = vc + 4 + 1000;
    for (what, lost, added) in [("4 bytes lost", 4usize, 0usize), ("16 bytes lost", 16, 0), ("8 bytes added", 0, 8), ("20 bytes added", 0, 20)] {
        let mut bytes = clean.clone();
        bytes.splice(at..at + lost, std::iter::repeat_n(0x41, added));
        // The chunk's size is the copy's, as a tool that rewrote the chunk would leave it.
        let size = u32::from_le_bytes(bytes[mesh + 16..mesh + 20].try_into().unwrap()) as usize + added - lost;
        bytes[mesh + 16..mesh + 20].copy_from_slice(&(size as u32).to_le_bytes());
        let d = read(&bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
        let m = mesh_of(&d);
        assert!(m.faces == whole.faces, "{what}: {} faces of {}", m.faces.len(), whole.faces.len());
        let differ = m.corners.iter().zip(&whole.corners).position(|(a, b)| a != b);
        assert!(m.corners.len() == whole.corners.len() && differ.is_none(), "{what}: corner {differ:?} differs");
        assert!(m.uvs == whole.uvs, "{what}: UVs");
        assert_eq!(m.vertices.len(), whole.vertices.len(), "{what}");
        let damaged = 1000 / 12;
        let touched = (lost + added).div_ceil(12) + 1;
        assert_eq!(m.vertices[..damaged], whole.vertices[..damaged], "{what}: before the damage");
        assert_eq!(m.vertices[damaged + touched..], whole.vertices[damaged + touched..], "{what}: after it");
        let w = d.warnings.iter().find(|w| w.code == "damaged-faces").unwrap_or_else(|| panic!("{what}: {:?}", d.warnings));
        assert!(w.message.contains(if lost > 0 { "lost among them" } else { "added among them" }), "{what}: {w}");
        assert!(binary::write(&d.file).unwrap().bytes == bytes, "{what}: back as it came");
    }
}

#[test]
fn a_mesh_whose_lists_cannot_be_found_again_is_kept_as_it_is() {
    // The vertex count zeroed and the face count too: no face list reads to the tail with its
    // count, so there is nothing to lay the lists out by.
    let (clean, _, [vc, _, fc], _) = spider_counts();
    let mut bytes = clean.clone();
    bytes[vc..vc + 4].fill(0);
    bytes[fc..fc + 4].fill(0xff);
    let d = read(&bytes).unwrap();
    assert!(d.file.chunks.iter().any(|c| c.header.kind == ChunkType::POLH && matches!(c.body, Body::Raw(_))), "{:?}", d.warnings);
    assert!(binary::write(&d.file).unwrap().bytes == bytes);
}
