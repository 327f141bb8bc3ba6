//! One odd line never costs a mesh, a channel, a light or any other interpreted chunk: the
//! two-material crate and the scene chunks of tests/common/ts5.rs, each edited the way hand
//! edits leave real files, and what must be recovered from each (every other field exactly).

use crate::common;

use cobweb_codec::*;
use common::ts5::{assemble, crlf, scene_chunks, scene_with};

fn chunk(d: &Decoded, id: u32) -> &Chunk {
    d.file.chunks.iter().find(|c| c.header.id == id).expect("chunk")
}

fn mesh(d: &Decoded) -> &PolyMesh {
    match &chunk(d, 2001).body {
        Body::PolH(m) => m,
        other => panic!("the crate is not a mesh: {other:?}\n{:?}", d.warnings),
    }
}

fn clean() -> Decoded {
    ascii::read(&assemble(&scene_chunks())).expect("reads")
}

/// The 1-based line of the first `needle` in `bytes`.
fn line_of(bytes: &[u8], needle: &str) -> u32 {
    let at = String::from_utf8_lossy(bytes).find(needle).expect("needle");
    1 + bytes[..at].iter().filter(|&&b| b == b'\n').count() as u32
}

fn warning<'d>(d: &'d Decoded, code: &str, says: &str) -> &'d Warning {
    d.warnings.iter().find(|w| w.code == code && w.message.contains(says)).unwrap_or_else(|| panic!("no {code} warning saying {says:?}: {:?}", d.warnings))
}

/// Written back byte for byte as ASCII; as binary, the fields read, with a normalised-chunk
/// warning for the chunk.
fn assert_kept(d: &Decoded, bytes: &[u8], id: u32) {
    assert!(ascii::write(&d.file).unwrap().bytes == bytes, "not written back byte for byte");
    let bin = binary::write(&d.file).expect("binary");
    assert!(bin.warnings.iter().any(|w| w.code == "normalised-chunk" && w.place.chunk.is_some_and(|c| c.1 == id)), "{:?}", bin.warnings);
    let back = binary::read(&bin.bytes).expect("reads");
    assert_eq!(chunk(&back, id).body, chunk(d, id).body, "binary holds the fields read");
}

fn materials(m: &PolyMesh) -> Vec<u16> {
    m.faces.iter().map(|f| f.material).collect()
}

#[test]
fn a_note_in_the_vertex_list_loses_no_vertex_and_names_its_line() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replace("1.000000 1.000000 -1.000000\n", "1.000000 1.000000 -1.000000\n; moved by hand\n"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d), mesh(&clean()));
    let w = warning(&d, "skipped-text", "moved by hand");
    assert_eq!(w.place.line, line_of(&bytes, "; moved"));
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn stale_counts_keep_every_vertex_uv_and_face_that_is_there() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replace("World Vertices 8", "World Vertices 12").replace("Texture Vertices 4", "Texture Vertices 3").replace("Faces 6", "Faces 7"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d), mesh(&clean()));
    for (says, label) in [("says 12, but 8", "World Vertices 12"), ("says 3, but 4", "Texture Vertices 3"), ("says 7, but 6", "Faces 7")] {
        assert_eq!(warning(&d, "salvaged-field", says).place.line, line_of(&bytes, label), "{says}");
    }
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_face_line_without_its_material_takes_the_first_and_the_other_faces_keep_theirs() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("Face verts 4 flags 0 mat 1", "Face verts 4 flags 0", 1));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(materials(mesh(&d)), [0, 0, 0, 1, 1, 0]);
    assert_eq!((mesh(&d).vertices.len(), mesh(&d).corners.len()), (8, 24));
    let w = warning(&d, "salvaged-field", "material index is missing");
    assert!(w.message.contains("assumed 0"), "{w}");
    assert_eq!(w.place.line, line_of(&bytes, "Face verts 4 flags 0\n"));
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn corners_with_blanks_inside_and_labels_in_other_case_read_as_written() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replace("<1,1>", "< 1 , 1 >").replace("Texture Vertices", "texture vertices").replace("Face verts 4 flags 0 mat 1", "FACE VERTS 4 FLAGS 0 MAT 1"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d), mesh(&clean()));
    warning(&d, "salvaged-field", "`texture vertices` read as `Texture Vertices`");
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_list_label_left_half_edited_still_starts_its_list() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replace("World Vertices 8", "World Verts 8"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d), mesh(&clean()));
    warning(&d, "salvaged-field", "`World Verts 8` taken for `World Vertices`");
}

#[test]
fn a_vertex_line_that_does_not_read_keeps_its_place_so_that_every_face_keeps_its_vertices() {
    // `one` for a number (a hand edit, a damaged byte): the count says the line is a vertex, so
    // it stays vertex 5, its y taken from vertex 4; leaving it out would move vertices 6 and 7
    // into the places of 5 and 6, and every face naming them would be another face.
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("-1.000000 1.000000 1.000000", "-1.000000 one 1.000000", 1));
    let d = ascii::read(&bytes).unwrap();
    let (m, want) = (mesh(&d), mesh(&clean()).clone());
    let at = want.vertices.iter().position(|v| *v == [-1.0, 1.0, 1.0]).expect("the vertex edited");
    assert!(at > 0, "not the first vertex");
    assert_eq!(m.vertices.len(), want.vertices.len());
    assert_eq!(m.vertices[at], [-1.0, want.vertices[at - 1][1], 1.0], "the numbers that read where they stand, y from the vertex before");
    for (i, (got, was)) in m.vertices.iter().zip(&want.vertices).enumerate().filter(|(i, _)| *i != at) {
        assert_eq!(got, was, "vertex {i}");
    }
    assert_eq!((&m.uvs, &m.faces, &m.corners), (&want.uvs, &want.faces, &want.corners), "every face names what it named");
    let w = warning(&d, "salvaged-field", "kept in its place");
    assert!(w.message.contains("one") && w.message.contains(&format!("vertex {at}")), "{w}");
    assert_eq!(w.place.line, line_of(&bytes, "-1.000000 one"));
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_damaged_vertex_line_reads_its_numbers_as_a_whole_line_would_msvc_forms_included() {
    // MSVC's printf wrote an infinite coordinate as `1.#INF00`; a whole line with it reads (see
    // ascii_fixtures). On a line that does not read (`one`), that number must still be its own
    // value, not the neighbour's that a word which is no number gets.
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("-1.000000 1.000000 1.000000", "-1.000000 one 1.#INF00", 1));
    let d = ascii::read(&bytes).unwrap();
    let (m, want) = (mesh(&d), mesh(&clean()).clone());
    let at = want.vertices.iter().position(|v| *v == [-1.0, 1.0, 1.0]).unwrap();
    assert_eq!(m.vertices[at], [-1.0, want.vertices[at - 1][1], f32::INFINITY]);
    assert_eq!((&m.faces, &m.corners), (&want.faces, &want.corners));
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_vertex_line_a_damaged_copy_left_short_keeps_its_place_and_the_lines_after_it_read_as_they_are() {
    // One number lost from a line: it used to take the first number of the next line, and each
    // vertex after it the next one's, to the end of the list.
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("-1.000000 1.000000 1.000000\n", "-1.000000 1.000000\n", 1));
    let d = ascii::read(&bytes).unwrap();
    let (m, want) = (mesh(&d), mesh(&clean()).clone());
    let at = want.vertices.iter().position(|v| *v == [-1.0, 1.0, 1.0]).unwrap();
    assert_eq!(m.vertices.len(), want.vertices.len());
    assert_eq!(m.vertices[at], want.vertices[at - 1], "its numbers cannot be placed: the vertex before it");
    assert_eq!(m.vertices[at + 1..], want.vertices[at + 1..], "the vertices after it read as they are");
    assert_eq!((&m.faces, &m.corners), (&want.faces, &want.corners));
    warning(&d, "salvaged-field", "cannot be placed");
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_texture_vertex_line_that_does_not_read_keeps_its_place_too() {
    let clean = clean();
    let want = mesh(&clean);
    let second = format!("{} {}", want.uvs[1][0], want.uvs[1][1]);
    let text = String::from_utf8(assemble(&scene_chunks())).unwrap();
    let line = text.lines().skip_while(|l| !l.starts_with("Texture Vertices")).nth(2).unwrap().to_string();
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen(&format!("{line}\n"), "0.5 ?\n", 1));
    let d = ascii::read(&bytes).unwrap();
    let m = mesh(&d);
    assert_eq!(m.uvs.len(), want.uvs.len(), "{second} {line}: {:?}", d.warnings);
    assert_eq!(m.uvs[1], [0.5, want.uvs[0][1]]);
    assert_eq!((&m.uvs[2..], &m.corners), (&want.uvs[2..], &want.corners));
}

#[test]
fn a_corner_whose_uv_index_does_not_read_keeps_its_vertex_so_the_face_keeps_its_shape() {
    // `<1,1>` made `<1,?>`: the face keeps all its corners, that one with the UV of the corner
    // before it; dropping the corner would make a quad a triangle.
    let clean = clean();
    let want = mesh(&clean);
    let k = want.corners.iter().position(|c| *c == Corner { vertex: 1, uv: 1 }).expect("a corner <1,1>");
    let face = want.faces.iter().find(|f| (f.first_corner as usize..f.first_corner as usize + f.corner_count as usize).contains(&k)).unwrap();
    assert!(k > face.first_corner as usize, "not a face's first corner");
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("<1,1>", "<1,?>", 1));
    let d = ascii::read(&bytes).unwrap();
    let m = mesh(&d);
    assert_eq!(m.faces, want.faces);
    assert_eq!(m.corners.len(), want.corners.len());
    assert_eq!(m.corners[k], Corner { vertex: 1, uv: want.corners[k - 1].uv });
    assert_eq!((&m.corners[..k], &m.corners[k + 1..]), (&want.corners[..k], &want.corners[k + 1..]));
    warning(&d, "salvaged-field", "vertex 1 read, its UV index not");
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn vertex_lines_with_commas_between_their_numbers_read_as_vertices() {
    // `1.000000,1.000000,-1.000000`, as another writer or a hand edit leaves a line: the same
    // vertex, said; the other lines as they are.
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("1.000000 1.000000 -1.000000\n", "1.000000,1.000000,-1.000000\n", 1).replacen("-1.000000 1.000000 1.000000\n", "-1.000000; 1.000000; 1.000000\n", 1));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d), mesh(&clean()));
    assert_eq!(d.warnings.iter().filter(|w| w.message.contains("separated by `,` or `;`")).count(), 2, "{:?}", d.warnings);
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_note_in_the_vertex_list_beside_a_stale_count_is_still_skipped() {
    // A note where the count leaves no place for it is no vertex, whatever it holds.
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replace("1.000000 1.000000 -1.000000\n", "1.000000 1.000000 -1.000000\n0 0 moved\n").replace("World Vertices 8", "World Vertices 7"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d).vertices, mesh(&clean()).vertices);
    warning(&d, "skipped-text", "0 0 moved");
}

#[test]
fn a_note_inside_the_transform_keeps_all_sixteen_numbers() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replacen("0 1 0 0\n", "0 1 0 0\nrotated in tS5, do not touch\n", 1));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d).node.transform, [[1.0, 0.0, 0.0, 5.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    assert_eq!(mesh(&d), mesh(&clean()));
    warning(&d, "skipped-text", "do not touch");
}

#[test]
fn a_mesh_without_draw_flags_gets_what_its_version_stores_and_converts() {
    let bytes = scene_with("PolH V0.06 Id 2001", |b| b.replace("DrawFlags 0\n", "Draw flags: none\n"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(mesh(&d), mesh(&clean()));
    warning(&d, "salvaged-field", "DrawFlags");
    assert_kept(&d, &bytes, 2001);
}

#[test]
fn a_channel_with_a_stale_frame_count_and_a_note_keeps_every_key() {
    let bytes = scene_with("Chan V0.11 Id 2005", |b| b.replace("frames 2", "frames 5").replace("time 30", "; eased by hand\ntime 30"));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(chunk(&d, 2005).body, chunk(&clean(), 2005).body);
    warning(&d, "salvaged-field", "`frames` says 5, but 2 key(s)");
    warning(&d, "skipped-text", "eased by hand");
    assert_kept(&d, &bytes, 2005);
}

#[test]
fn a_channel_type_in_other_case_or_unknown_is_told_by_its_keys() {
    for (from, to) in [("type Rotate", "type rotate"), ("type Rotate", "type Spin")] {
        let bytes = scene_with("Chan V0.11 Id 2004", |b| b.replace(from, to).replace("flags 0", "flags 0 "));
        let d = ascii::read(&bytes).unwrap();
        let Body::Channel(ch) = &chunk(&d, 2004).body else { panic!("{to}: {:?}", d.warnings) };
        let clean = clean();
        let Body::Channel(want) = &chunk(&clean, 2004).body else { panic!() };
        assert_eq!((ch.kind, ch.type_name.as_slice(), &ch.keys), (Some(ChannelKind::Rotate), &b"Rotate"[..], &want.keys), "{to}");
        assert_kept(&d, &bytes, 2004);
    }
}

#[test]
fn a_light_missing_a_shadow_field_its_version_stores_still_converts() {
    let bytes = scene_with("Lght V0.04 Id 2009", |b| b.replace(" resolution 256", "").replace("rgb 1,0.9,0.8", "RGB 1,0.9,0.8"));
    let d = ascii::read(&bytes).unwrap();
    let Body::Light(l) = &chunk(&d, 2009).body else { panic!("{:?}", d.warnings) };
    assert_eq!((l.kind, l.shadow_type, l.shadow_resolution, l.shadow_sharpness), (LightKind::Spot, Some(2), Some(0), Some(3)));
    assert_eq!((l.color, l.angle, l.hotspot, l.falloff), ([1.0, 0.9, 0.8], 45.0, 30.0, 2));
    warning(&d, "salvaged-field", "stores a resolution");
    assert_kept(&d, &bytes, 2009);
}

#[test]
fn physics_with_an_unreadable_value_keeps_every_other_value() {
    let bytes = scene_with("PhAn", |b| b.replace("Weight 2.5", "Weight heavy"));
    let d = ascii::read(&bytes).unwrap();
    let clean = clean();
    let (Body::Physics(p), Body::Physics(want)) = (&chunk(&d, 2007).body, &chunk(&clean, 2007).body) else { panic!("{:?}", d.warnings) };
    for ((label, a), (_, b)) in p.fields.iter().zip(&want.fields) {
        if *label == "Weight" {
            assert_eq!(*a, PhysicsValue::F32(0.0));
        } else {
            assert_eq!(a, b, "{label}");
        }
    }
    warning(&d, "salvaged-field", "Weight");
    assert_kept(&d, &bytes, 2007);
}

#[test]
fn a_stream_wrapped_by_an_editor_with_a_stale_size_keeps_its_bytes() {
    let bytes = scene_with("RSOb", |b| b.replace("de ad be ef", "de a\nd be ef 01").replace("RosettaObjStreamSize:04", "RosettaObjStreamSize:04 "));
    let d = ascii::read(&bytes).unwrap();
    assert_eq!(chunk(&d, 2008).body, Body::Stream(Stream { version: 1, data: vec![0xde, 0xad, 0xbe, 0xef, 0x01] }));
    warning(&d, "salvaged-field", "says 4 bytes, but RosettaObjStream holds 5");
    assert_kept(&d, &bytes, 2008);
}

#[test]
fn a_camera_and_a_bone_with_notes_in_their_prefix_keep_name_axes_and_transform() {
    for id in [2010, 2011] {
        let header = if id == 2010 { "Came" } else { "Bone" };
        let bytes = scene_with(header, |b| b.replacen("x axis", "; set in tS5\nx axis", 1).replacen("0 0 1 ", "0 0 1  ", 1));
        let d = ascii::read(&bytes).unwrap();
        let node = |d: &Decoded| match &chunk(d, id).body {
            Body::Camera(c) => c.node.clone(),
            Body::Bone(b) => b.node.clone(),
            other => panic!("{header}: {other:?} {:?}", d.warnings),
        };
        assert_eq!(node(&d), node(&clean()), "{header}");
        warning(&d, "skipped-text", "set in tS5");
        assert!(ascii::write(&d.file).unwrap().bytes == bytes, "{header}");
    }
}

/// A text conversion's copy of a file whose chunks are salvaged goes back CRLF throughout,
/// byte for byte; a file whose typed chunks were changed still gets CRLF everywhere.
#[test]
fn a_crlf_file_with_salvaged_chunks_is_written_back_as_crlf_byte_for_byte() {
    let lf = scene_with("PolH V0.06 Id 2001", |b| b.replace("Faces 6", "Faces 7").replace("<1,1>", "< 1,1 >"));
    let bytes = crlf(&lf);
    let d = ascii::read(&bytes).unwrap();
    assert!(d.file.chunks.iter().filter(|c| c.original.is_some()).count() >= 3, "the crate, the trueSpace 5 material and axes keep their text");
    assert_eq!(mesh(&d), mesh(&clean()));
    let out = ascii::write(&d.file).unwrap().bytes;
    assert!(out == bytes, "not written back byte for byte");
    // Changed fields are written in the file's own line breaks too.
    let mut file = d.file.clone();
    for c in &mut file.chunks {
        c.original = None;
    }
    let out = ascii::write(&file).unwrap().bytes;
    let lone_lf = out.iter().enumerate().filter(|&(i, &b)| b == b'\n' && (i == 0 || out[i - 1] != b'\r')).count();
    assert_eq!(lone_lf, 0, "mixed line endings");
    // Binary holds the same fields whichever line breaks the text had.
    let from_lf = binary::write(&ascii::read(&lf).unwrap().file).unwrap().bytes;
    assert!(binary::write(&d.file).unwrap().bytes == from_lf);
}
