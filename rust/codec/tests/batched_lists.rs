//! The readers' long lists (vertices, UVs, faces) are read in batches (`cobweb_codec::batches`,
//! so that a WASM engine moves the loop to optimised code): a list over several batches must
//! read as one loop would, and damage deep inside it must be reported at its own place, with
//! the face's own number, not at a batch's start.

use crate::common;

use cobweb_codec::batches::BATCH;
use cobweb_codec::*;
use common::*;

const W: usize = 131;
const H: usize = 101;
/// The face damaged below: in the third batch, not at a batch's edge.
const BROKEN: usize = 2 * BATCH + 10;

/// A grid of W × H quads, every face with its own UV indices; face `BROKEN` has material 7,
/// the others 0, so that its bytes can be found in the binary file.
fn grid() -> File {
    assert!(W * H > 3 * BATCH && (W * H) % BATCH != 0);
    let vertices = (0..=H).flat_map(|y| (0..=W).map(move |x| [x as f32 * 0.5, y as f32 * 0.25, 1.0])).collect::<Vec<_>>();
    let uvs = vertices.iter().map(|v| [v[0] / 100.0, v[1] / 50.0]).collect();
    let at = |x: usize, y: usize| (y * (W + 1) + x) as i32;
    let entries = (0..H)
        .flat_map(|y| (0..W).map(move |x| (x, y)))
        .enumerate()
        .map(|(k, (x, y))| (0u8, if k == BROKEN { 7 } else { 0 }, [at(x, y), at(x, y + 1), at(x + 1, y + 1), at(x + 1, y)].map(|v| (v, v)).to_vec()))
        .collect();
    let mesh = cobweb_testkit::mesh_of(8, node("Grid", 0), vertices, uvs, entries, 0, 0);
    file(vec![chunk(b"PolH", 0, 8, 1, 0, Body::PolH(mesh)), end()])
}

fn mesh(d: &Decoded) -> &PolyMesh {
    match &d.file.chunks[0].body {
        Body::PolH(m) => m,
        other => panic!("not a mesh: {other:?} {:?}", d.warnings),
    }
}

#[test]
fn lists_over_several_batches_read_whole_in_both_flavours() {
    let model = grid();
    let Body::PolH(want) = &model.chunks[0].body else { unreachable!() };
    for flavour in [Flavour::Ascii, Flavour::Binary] {
        let bytes = write(&model, flavour).unwrap().bytes;
        let d = read(&bytes).unwrap();
        assert!(d.warnings.is_empty(), "{flavour:?}: {:?}", d.warnings);
        let got = mesh(&d);
        assert_eq!((got.vertices.len(), got.uvs.len(), got.faces.len()), (want.vertices.len(), want.uvs.len(), W * H));
        assert!(got.vertices == want.vertices && got.uvs == want.uvs, "{flavour:?}: points");
        assert!(got.faces == want.faces && got.corners == want.corners, "{flavour:?}: faces");
    }
}

#[test]
fn a_binary_face_broken_deep_in_the_list_is_reported_at_its_offset_with_its_number() {
    let mut bytes = write(&grid(), Flavour::Binary).unwrap().bytes;
    // Face BROKEN's head: no flags, 4 corners, material 7; then its first corner.
    let head = [0u8, 4, 0, 7, 0];
    let found: Vec<usize> = bytes.windows(5).enumerate().filter(|(_, w)| *w == head).map(|(i, _)| i).collect();
    assert_eq!(found.len(), 1, "the broken face's bytes are unique");
    let face = found[0];
    // A corner count the chunk cannot hold.
    bytes[face + 1..face + 3].copy_from_slice(&u16::MAX.to_le_bytes());
    let d = read(&bytes).unwrap();
    let w = d.warnings.iter().find(|w| w.message.contains(&format!("face {BROKEN} of {}", W * H))).unwrap_or_else(|| panic!("{:?}", d.warnings));
    assert_eq!(w.place.offset, face as u64 + 5, "{w}");
    assert_eq!(w.place.chunk, Some((ChunkType::POLH, 1)));
}

#[test]
fn an_ascii_face_broken_deep_in_the_list_is_reported_at_its_line() {
    let text = String::from_utf8(write(&grid(), Flavour::Ascii).unwrap().bytes).unwrap();
    let faces = text.find("Faces").unwrap();
    let entry = faces + text[faces..].match_indices("Face verts").nth(BROKEN).unwrap().0;
    let corner = entry + text[entry..].find('<').unwrap();
    let broken = format!("{}?{}", &text[..corner], &text[corner + 1..]);
    let line = text[..corner].matches('\n').count() as u32 + 1;
    let d = read(broken.as_bytes()).unwrap();
    let w = d.warnings.iter().find(|w| w.place.line == line).unwrap_or_else(|| panic!("no warning at line {line}: {:?}", d.warnings));
    assert_eq!(w.place.chunk, Some((ChunkType::POLH, 1)), "{w}");
}
