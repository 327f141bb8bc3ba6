//! Bad input: each case is refused with the right kind, the chunk and the byte offset, or kept
//! with a warning when it is only something we do not understand.

use crate::common;

use cobweb_codec::*;
use common::*;

fn header(flavour: u8, order: &[u8; 2]) -> Vec<u8> {
    let mut h = b"Caligari V00.01".to_vec();
    h.push(flavour);
    h.extend_from_slice(order);
    h.extend_from_slice(b"             \n");
    h
}

fn raw_chunk(kind: &[u8; 4], minor: u16, id: u32, size: u32, body: &[u8]) -> Vec<u8> {
    let mut c = kind.to_vec();
    c.extend_from_slice(&0u16.to_le_bytes());
    c.extend_from_slice(&minor.to_le_bytes());
    c.extend_from_slice(&id.to_le_bytes());
    c.extend_from_slice(&0u32.to_le_bytes());
    c.extend_from_slice(&size.to_le_bytes());
    c.extend_from_slice(body);
    c
}

const END: &[u8] = b"END \x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00";

#[test]
fn a_file_that_is_not_caligari_is_refused_as_such() {
    let e = read(b"PK\x03\x04 this is a zip file, not a trueSpace one").unwrap_err();
    assert_eq!(e.kind(), ErrorKind::NotCaligari);
    assert_eq!(e.place.offset, 0);
    assert_eq!(read(b"").unwrap_err().kind(), ErrorKind::NotCaligari);
}

#[test]
fn a_truncated_header_is_refused_as_truncated() {
    let e = read(b"Caligari V00.01BLH  ").unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Truncated);
    assert_eq!(e.place.offset, 20);
}

#[test]
fn big_endian_and_unknown_flavours_are_refused_as_unsupported() {
    let e = read(&header(b'B', b"HL")).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Unsupported);
    assert!(e.message.contains("big-endian"), "{}", e.message);
    let e = read(&header(b'X', b"LH")).unwrap_err();
    assert_eq!((e.kind(), e.place.offset), (ErrorKind::Unsupported, 15));
    let mut v2 = header(b'B', b"LH");
    v2[14] = b'2';
    assert_eq!(read(&v2).unwrap_err().kind(), ErrorKind::Unsupported);
}

#[test]
fn a_chunk_a_byte_longer_than_its_size_is_read_to_the_next_real_header() {
    // A byte more in the molecule's thumbnail, as a partial text-mode transfer that made one
    // LF CR LF leaves it.
    let bytes = corpus_file("assimp/molecule.cob");
    let at = 32 + 20 + 10;
    let mut damaged = bytes.clone();
    damaged.insert(at, b'\r');
    let d = read(&damaged).expect("opens");
    let stale = d.warnings.iter().find(|w| w.code == WarningCode::StaleSize).expect("a stale-size warning");
    assert!(stale.message.contains("1 byte later") && stale.message.contains("LF into CR LF"), "{}", stale.message);
    assert!(matches!(d.file.chunks[0].body, Body::Raw(_)));
    assert_eq!(d.file.chunks.len(), read(&bytes).unwrap().file.chunks.len());
    assert!(binary::write(&d.file).expect("writes").bytes == damaged);
}

#[test]
fn the_crlf_damaged_dwarf_opens_with_its_four_shortened_channels_read_as_they_were() {
    // A real file from the wild: a text-mode transfer turned CR LF into LF in four channels,
    // each body now a byte shorter than its size. Before, the read stopped at the first; then
    // the four were kept as they are. Now each reads as it was before the transfer: of its two
    // line feeds, only one with a CR put back before it gives plausible keys, and those are the
    // undamaged dwarf's.
    let bytes = corpus_file("assimp/history/dwarf.broken-pre-a50b94d.cob");
    let d = read(&bytes).expect("opens");
    let clean = read(&corpus_file("assimp/dwarf.cob")).expect("the dwarf");
    assert_eq!(d.file.chunks.len(), clean.file.chunks.len());
    let stale: Vec<_> = d.warnings.iter().filter(|w| w.code == WarningCode::StaleSize).collect();
    assert_eq!(stale.len(), 4, "{:?}", d.warnings);
    assert_eq!(stale[0].place.chunk, Some((ChunkType::CHAN, 245783648)));
    assert!(stale[0].message.contains("1 byte earlier, at byte 332389") && stale[0].message.contains("CR LF into LF"), "{}", stale[0].message);
    let restored: Vec<_> = d.warnings.iter().filter(|w| w.code == WarningCode::Crlf).collect();
    assert_eq!(restored.len(), 4, "{:?}", d.warnings);
    assert!(restored[0].message.contains("a CR put back before the line feed at byte 332363"), "{}", restored[0].message);
    // Every chunk, those four included, reads as the undamaged dwarf's.
    for (a, b) in d.file.chunks.iter().zip(&clean.file.chunks) {
        assert_eq!(a.header, b.header);
        assert!(a.body == b.body, "{:?}", a.header);
    }
    // Nothing of the file is lost: it writes back byte for byte, stale sizes and all.
    assert!(binary::write(&d.file).expect("writes").bytes == bytes);
}

#[test]
fn a_kilobyte_file_claiming_two_billion_vertices_fails_at_once() {
    let body = huge_polh_body();
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"PolH", 8, 7, body.len() as u32, &body));
    f.extend_from_slice(END);
    let e = read(&f).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::CountTooLarge);
    assert_eq!(e.place.chunk, Some((ChunkType::POLH, 7)));
    assert_eq!(e.place.offset, 32 + 20 + 108);
    assert!(e.message.contains("2147483648"), "{}", e.message);
}

#[test]
fn a_count_that_cannot_be_right_keeps_its_chunk_and_the_rest_of_the_file_opens() {
    // The dwarf with its first channel's key count hit by one flipped bit: 32,768 + 23 keys.
    let whole = read(&corpus_file("assimp/dwarf.cob")).unwrap();
    let (bytes, count_at) = cobweb_testkit::dwarf_with_impossible_count();
    let d = read(&bytes).unwrap();
    assert_eq!(d.file.chunks.len(), whole.file.chunks.len());
    let hit = whole.file.chunks.iter().position(|c| c.header.kind == ChunkType::CHAN).unwrap();
    for (i, (a, b)) in d.file.chunks.iter().zip(&whole.file.chunks).enumerate() {
        if i == hit {
            assert!(matches!(&a.body, Body::Raw(r) if r.data.len() as u64 == b.span.len - 20), "{:?}", a.header);
        } else {
            assert!(a.body == b.body, "{:?}", a.header);
        }
    }
    let w = d.warnings.iter().find(|w| w.code == "impossible-count").expect("said");
    assert_eq!((w.place.chunk.map(|c| c.0), w.place.offset), (Some(ChunkType::CHAN), count_at as u64 + 2), "{w}");
    assert!(w.message.contains("key count 32791") && w.message.contains("read on"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes, "the file goes back as it came");
}

#[test]
fn a_count_that_cannot_be_right_in_a_chunk_of_unknown_size_keeps_the_chunks_before_it() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 3, 2, &[2, 0]));
    f.extend(raw_chunk(b"PolH", 8, 7, u32::MAX, &huge_polh_body()));
    f.extend_from_slice(END);
    let d = read(&f).unwrap();
    assert_eq!(d.file.chunks[0].body, Body::Unit(Unit { units: 2 }));
    assert_eq!(d.file.chunks.len(), 1);
    let w = d.warnings.iter().find(|w| w.code == "impossible-count").expect("said");
    assert_eq!((w.place.chunk, w.place.offset), (Some((ChunkType::POLH, 7)), 32 + 22 + 20 + 108), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, f, "the rest is kept as bytes");
}

#[test]
fn a_first_chunk_whose_size_runs_past_the_end_is_an_error_as_nothing_can_be_shown() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 3, 5000, &[2, 0]));
    let e = read(&f).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadChunkHeader);
    assert_eq!((e.place.chunk, e.place.offset), (Some((ChunkType::UNIT, 3)), 32));
    assert!(e.message.contains("truncated"), "{}", e.message);
}

/// What a download that stopped leaves: the chunks before the cut are read, the bytes after the
/// last whole chunk are kept and go back as they came.
#[test]
fn a_file_ending_inside_a_chunk_header_keeps_the_chunks_before_it_and_the_rest_as_bytes() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 3, 2, &[2, 0]));
    f.extend_from_slice(&END[..9]);
    let d = read(&f).unwrap();
    assert_eq!(d.file.chunks.len(), 1);
    assert_eq!(d.file.chunks[0].body, Body::Unit(Unit { units: 2 }));
    let w = d.warnings.iter().find(|w| w.code == "truncated").expect("said");
    assert_eq!(w.place.offset, 32 + 22, "{w}");
    assert!(w.message.contains("the 9 bytes from here on are kept"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, f, "written back as it came");
    // ASCII cannot hold the 9 bytes: said at open time and when writing, and the rest is written.
    assert!(d.warnings.iter().any(|w| w.code == "flavour-bound" && w.message.contains("the 9 bytes after the last chunk")), "{:?}", d.warnings);
    let a = ascii::write(&d.file).unwrap();
    assert!(a.warnings.iter().any(|w| w.code == "dropped-chunk" && w.message.contains("9 bytes")), "{:?}", a.warnings);
    assert_eq!(ascii::read(&a.bytes).unwrap().file.chunks[0].body, Body::Unit(Unit { units: 2 }));
}

/// A two-quad mesh of five vertices and two UVs, after a Unit.
fn unit_and_mesh() -> (Vec<u8>, usize) {
    let mesh = cobweb_testkit::mesh_of(
        8,
        node("Cut", 0),
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [2.0, 0.0, 0.0]],
        vec![[0.0, 0.0], [1.0, 1.0]],
        vec![(0, 0, vec![(0, 0), (1, 1), (2, 1), (3, 0)]), (0, 0, vec![(1, 0), (4, 1), (2, 1)])],
        0,
        0,
    );
    let f = file(vec![chunk(b"Unit", 0, 1, 1, 0, Body::Unit(Unit { units: 2 })), chunk(b"PolH", 0, 8, 2, 0, Body::PolH(mesh)), end()]);
    let bytes = binary::write(&f).unwrap().bytes;
    let mesh_at = 32 + 22;
    (bytes, mesh_at)
}

#[test]
fn a_mesh_the_files_end_cuts_into_shows_its_vertices_and_the_faces_before_the_cut() {
    let (whole, mesh_at) = unit_and_mesh();
    // Cut 10 bytes into the second face (a triangle: 5 bytes of head, 24 of corners), then at
    // every byte of the mesh: never an error, never more than what the bytes hold.
    let faces_end = whole.len() - 20 - 4;
    let cut = &whole[..faces_end - 14];
    let d = read(cut).unwrap();
    let Body::PolH(m) = &d.file.chunks[1].body else { panic!("{:?}", d.file.chunks[1].body) };
    assert_eq!((m.vertices.len(), m.uvs.len(), m.faces.len()), (5, 2, 1));
    assert_eq!(m.faces[0].corner_count, 4);
    let w = d.warnings.iter().find(|w| w.code == "truncated").expect("said");
    assert_eq!((w.place.chunk, w.place.offset), (Some((ChunkType::POLH, 2)), mesh_at as u64), "{w}");
    assert!(w.message.contains("all 5 vertices and 2 UVs, 1 of 2 faces"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, cut, "the cut bytes go back as they came");
    // An ASCII copy holds the mesh as read, which reads back whole, and says so.
    assert!(d.warnings.iter().any(|w| w.code == "flavour-bound" && w.place.chunk == Some((ChunkType::POLH, 2))), "{:?}", d.warnings);
    let a = ascii::write(&d.file).unwrap();
    assert!(a.warnings.iter().any(|w| w.code == "normalised-chunk" && w.message.contains("1 of 2 faces")), "{:?}", a.warnings);
    let back = ascii::read(&a.bytes).unwrap();
    assert_eq!(&back.file.chunks[1].body, &d.file.chunks[1].body);
    for len in mesh_at + 1..whole.len() {
        let d = read(&whole[..len]).unwrap_or_else(|e| panic!("cut at {len}: {e}"));
        assert_eq!(binary::write(&d.file).unwrap().bytes, &whole[..len], "cut at {len}");
        if let Some(Body::PolH(m)) = d.file.chunks.get(1).map(|c| &c.body) {
            assert!(m.vertices.len() <= 5 && m.faces.len() <= 2, "cut at {len}");
        }
    }
}

#[test]
fn a_damaged_chunk_header_mid_file_is_kept_as_it_is_and_reading_goes_on() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 3, 2, &[2, 0]));
    f.extend(raw_chunk(b"\x00\x01Mt", 8, 4, 6, b"abcdef"));
    f.extend(raw_chunk(b"Unit", 1, 5, 2, &[3, 0]));
    f.extend_from_slice(END);
    let d = read(&f).unwrap();
    let bodies: Vec<_> = d.file.chunks.iter().map(|c| &c.body).collect();
    assert_eq!(bodies[0], &Body::Unit(Unit { units: 2 }));
    assert_eq!(bodies[1], &Body::Raw(Raw { flavour: Flavour::Binary, data: b"abcdef".to_vec() }));
    assert_eq!(bodies[2], &Body::Unit(Unit { units: 3 }));
    assert_eq!(bodies[3], &Body::End);
    let w = d.warnings.iter().find(|w| w.code == "damaged-header").expect("said");
    assert_eq!(w.place.offset, 32 + 22, "{w}");
    assert!(w.message.contains("reading goes on from there"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

#[test]
fn a_damaged_size_field_is_read_to_the_next_chunk_header_and_written_back_as_it_came() {
    let (whole, mesh_at) = unit_and_mesh();
    let mut f = whole.clone();
    f[mesh_at + 16..mesh_at + 20].copy_from_slice(&9_999_999u32.to_le_bytes());
    let d = read(&f).unwrap();
    assert_eq!(d.file.chunks[1].body, read(&whole).unwrap().file.chunks[1].body, "the mesh is read whole");
    let w = d.warnings.iter().find(|w| w.code == "damaged-header").expect("said");
    assert!(w.message.contains("9999999") && w.message.contains("read to there"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

#[test]
fn garbage_chunk_type_bytes_are_a_bad_chunk_header() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"\x01\x02\x03\x04", 1, 3, 0, &[]));
    let e = read(&f).unwrap_err();
    assert_eq!((e.kind(), e.place.offset), (ErrorKind::BadChunkHeader, 32));
}

#[test]
fn an_unknown_chunk_is_kept_raw_with_a_warning_and_written_back() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Scen", 3, 9, 5, b"hello"));
    f.extend_from_slice(END);
    let d = read(&f).unwrap();
    // Bytes we do not understand cannot become ASCII: said at open time.
    assert_eq!(d.warnings.iter().map(|w| w.code).collect::<Vec<_>>(), ["unknown-chunk", "flavour-bound"]);
    assert_eq!(d.file.chunks[0].body, Body::Raw(Raw { flavour: Flavour::Binary, data: b"hello".to_vec() }));
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

#[test]
fn a_known_type_in_an_unknown_version_is_kept_raw_with_a_warning() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"PolH", 9, 9, 3, b"abc"));
    f.extend_from_slice(END);
    let d = read(&f).unwrap();
    assert_eq!(d.warnings[0].code, "unknown-version");
    assert_eq!(d.warnings[0].place.chunk, Some((ChunkType::POLH, 9)));
    assert!(matches!(d.file.chunks[0].body, Body::Raw(_)));
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

/// What a later trueSpace, or a writer's padding, leaves: bytes after every field the version
/// has (here 8 after a Mat1 V0.06's last). The fields are read, so that the material is not lost,
/// and the chunk goes back as it came.
#[test]
fn a_body_longer_than_its_layout_is_read_and_its_bytes_kept() {
    let m = Material::plain(3, Shader::Phong, Facet::Auto, [0.2, 0.4, 0.6]);
    let f = file(vec![chunk(b"Mat1", 0, 6, 4, 0, Body::Material(m.clone())), end()]);
    let mut bytes = binary::write(&f).unwrap().bytes;
    let at = bytes.len() - END.len();
    bytes.splice(at..at, [1, 2, 3, 4, 5, 6, 7, 8]);
    let size = u32::from_le_bytes(bytes[48..52].try_into().unwrap()) + 8;
    bytes[48..52].copy_from_slice(&size.to_le_bytes());
    let d = read(&bytes).unwrap();
    assert_eq!(d.file.chunks[0].body, Body::Material(m.clone()));
    let w = d.warnings.iter().find(|w| w.code == "extra-bytes").expect("said");
    assert_eq!((w.place.chunk, w.place.offset), (Some((ChunkType(*b"Mat1"), 4)), at as u64), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes);
    // An ASCII copy holds the fields, and says what it leaves out.
    let a = ascii::write(&d.file).unwrap();
    assert!(a.warnings.iter().any(|w| w.code == "normalised-chunk" && w.message.contains("without the 8 bytes")), "{:?}", a.warnings);
    assert_eq!(ascii::read(&a.bytes).unwrap().file.chunks[0].body, Body::Material(m));
    // A Unit with a byte to spare, the same way.
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 4, 3, &[2, 0, 9]));
    f.extend_from_slice(END);
    let d = read(&f).unwrap();
    assert_eq!(d.file.chunks[0].body, Body::Unit(Unit { units: 2 }));
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

/// A shader box with a parameter type we have no layout for (a later trueSpace's) after the
/// texture map's file name: the name is read, so the texture is not lost, and the box goes back
/// as it came.
#[test]
fn a_shader_box_parameter_of_an_unknown_type_keeps_what_comes_before_it() {
    let record = |class: u8, name: &[u8], params: Vec<ShaderParam>| ShaderRecord { class, name: name.to_vec(), long_name: None, params, flags: Some(3) };
    let file_name = ShaderParam { name: b"file name".to_vec(), value: ShaderValue::String(b"wood.bmp".to_vec()) };
    let unknown = ShaderParam { name: b"blur".to_vec(), value: ShaderValue::Other { type_code: 12, data: vec![0, 0, 128, 63, 1] } };
    let boxed = ShaderBox {
        records: vec![record(0, b"caligari texture", vec![file_name.clone(), unknown]), record(1, b"none", vec![]), record(2, b"matte", vec![]), record(3, b"none", vec![])],
    };
    let f = file(vec![chunk(b"ShBx", 0, 4, 9, 0, Body::ShaderBox(boxed)), end()]);
    let bytes = binary::write(&f).unwrap().bytes;
    let d = read(&bytes).unwrap();
    let Body::ShaderBox(read_box) = &d.file.chunks[0].body else { panic!("{:?}", d.file.chunks[0].body) };
    assert_eq!(read_box.records.len(), 1);
    assert_eq!(read_box.records[0].name, b"caligari texture");
    assert_eq!(read_box.records[0].params, [file_name]);
    let w = d.warnings.iter().find(|w| w.code == "extra-bytes").expect("said");
    assert_eq!(w.place.chunk, Some((ChunkType(*b"ShBx"), 9)), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes);
}

/// Found by fuzzing: a box whose last record ends before its flags uses every byte, yet the
/// record read in part writes back shorter; the bytes are kept all the same.
#[test]
fn a_shader_box_cut_before_its_last_flags_goes_back_as_it_came() {
    let param = ShaderParam { name: b"file name".to_vec(), value: ShaderValue::String(b"wood.bmp".to_vec()) };
    let record = ShaderRecord { class: 0, name: b"caligari texture".to_vec(), long_name: None, params: vec![param.clone()], flags: Some(3) };
    let f = file(vec![chunk(b"ShBx", 0, 4, 9, 0, Body::ShaderBox(ShaderBox { records: vec![record] })), end()]);
    let mut bytes = binary::write(&f).unwrap().bytes;
    let flags_at = bytes.len() - END.len() - 2;
    bytes.drain(flags_at..flags_at + 2);
    let size = u32::from_le_bytes(bytes[48..52].try_into().unwrap()) - 2;
    bytes[48..52].copy_from_slice(&size.to_le_bytes());
    let d = read(&bytes).unwrap();
    let Body::ShaderBox(b) = &d.file.chunks[0].body else { panic!("{:?}", d.file.chunks[0].body) };
    assert_eq!((b.records[0].params.clone(), b.records[0].flags), (vec![param], None));
    assert!(d.warnings.iter().any(|w| w.code == "extra-bytes" && w.message.contains("a record that does not read is kept as far as it reads")), "{:?}", d.warnings);
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes);
}

/// A writer that put V0.08 in the header and wrote V0.04's layout (no draw flags): the mesh
/// is read, its draw flags taken as 0, and its bytes kept.
#[test]
fn a_mesh_without_its_versions_draw_flags_is_read_with_them_as_0() {
    let (whole, mesh_at) = unit_and_mesh();
    let mut bytes = whole.clone();
    let flags_at = bytes.len() - END.len() - 4;
    bytes.drain(flags_at..flags_at + 4);
    let size = u32::from_le_bytes(bytes[mesh_at + 16..mesh_at + 20].try_into().unwrap()) - 4;
    bytes[mesh_at + 16..mesh_at + 20].copy_from_slice(&size.to_le_bytes());
    let d = read(&bytes).unwrap();
    assert_eq!(d.file.chunks[1].body, read(&whole).unwrap().file.chunks[1].body);
    let w = d.warnings.iter().find(|w| w.code == "extra-bytes").expect("said");
    assert!(w.message.contains("without the draw flags"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, bytes);
}

#[test]
fn an_unknown_chunk_with_size_minus_one_cannot_be_skipped_and_is_an_error() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Scen", 1, 5, u32::MAX, b"whatever"));
    f.extend_from_slice(END);
    let e = read(&f).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadChunkHeader);
    assert_eq!(e.place.chunk, Some((ChunkType(*b"Scen"), 5)));
}

#[test]
fn an_unknown_chunk_with_size_minus_one_after_others_keeps_them_and_its_bytes() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 4, 2, &[2, 0]));
    f.extend(raw_chunk(b"Scen", 1, 5, u32::MAX, b"whatever"));
    f.extend_from_slice(END);
    let d = read(&f).unwrap();
    assert_eq!(d.file.chunks.len(), 1);
    let w = d.warnings.iter().find(|w| w.code == "damaged-header").expect("said");
    assert_eq!((w.place.chunk, w.place.offset), (Some((ChunkType(*b"Scen"), 5)), 32 + 22), "{w}");
    assert!(w.message.contains("its end cannot be found"), "{w}");
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

#[test]
fn a_file_without_end_reads_with_a_warning() {
    let mut f = header(b'B', b"LH");
    f.extend(raw_chunk(b"Unit", 1, 4, 2, &[2, 0]));
    let d = read(&f).unwrap();
    assert_eq!(d.warnings[0].code, "missing-end");
    assert_eq!(binary::write(&d.file).unwrap().bytes, f);
}

#[test]
fn the_ascii_only_raw_chunks_are_dropped_from_binary_output_with_a_warning() {
    let f = file(vec![
        chunk(b"Scen", 0, 1, 12, 0, Body::Raw(Raw { flavour: Flavour::Ascii, data: b"Scene stuff\n".to_vec() })),
        end(),
    ]);
    let w = binary::write(&f).unwrap();
    assert_eq!(w.warnings.len(), 1);
    assert_eq!(w.warnings[0].code, "dropped-chunk");
    assert_eq!(w.warnings[0].place.chunk, Some((ChunkType(*b"Scen"), 12)));
    assert!(w.warnings[0].message.contains("Scen") && w.warnings[0].message.contains("12"));
    assert_eq!(binary::read(&w.bytes).unwrap().file.chunks.len(), 1);
}

#[test]
fn the_writer_refuses_a_body_under_the_wrong_chunk_type() {
    let f = file(vec![chunk(b"PolH", 0, 8, 1, 0, Body::Unit(Unit { units: 1 })), end()]);
    let e = binary::write(&f).unwrap_err();
    assert_eq!((e.kind(), e.place.chunk), (ErrorKind::CannotWrite, Some((ChunkType::POLH, 1))));
}

#[test]
fn the_top_level_read_refuses_what_the_header_does_not_announce() {
    assert_eq!(flavour_of(&header(b'A', b"LH")).unwrap(), Flavour::Ascii);
    assert_eq!(flavour_of(&header(b'B', b"LH")).unwrap(), Flavour::Binary);
    let e = binary::read(&header(b'A', b"LH")).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Unsupported);
}

#[test]
fn bytes_lost_or_added_inside_a_chunk_leave_the_chunks_after_it_readable() {
    // 40 bytes added to, or taken from, the middle of the spider's trueSpace 7 stream (RSOb,
    // 125 KB before its mesh). Lost: the stream's size runs 40 bytes into the mesh, whose header
    // is found 40 bytes earlier; the stream is kept as it is. Added: the stream still reads to
    // its size, so the 40 bytes after it are taken for a damaged chunk, kept as they are, and
    // reading goes on at the mesh. Every other chunk reads as ever, and the file goes back as
    // it came.
    let good = corpus_file("assimp/spider_4_3.cob");
    let whole = read(&good).unwrap();
    let rsob = whole.file.chunks.iter().find(|c| c.header.kind == ChunkType(*b"RSOb")).expect("a stream");
    let mid = (rsob.span.offset + rsob.span.len / 2) as usize;
    let mut added = good[..mid].to_vec();
    added.extend_from_slice(&[0x5a; 40]);
    added.extend_from_slice(&good[mid..]);
    let mut lost = good[..mid].to_vec();
    lost.extend_from_slice(&good[mid + 40..]);
    let others = |d: &Decoded| d.file.chunks.iter().filter(|c| c.header.kind != ChunkType(*b"RSOb") && registry::lookup(c.header.kind).is_some()).map(|c| c.body.clone()).collect::<Vec<_>>();
    for (what, bytes, code, said) in [("added", added, "damaged-header", "reading goes on from there"), ("lost", lost, "stale-size", "40 bytes earlier")] {
        let d = read(&bytes).unwrap();
        assert!(others(&d) == others(&whole), "{what}: {:?}", d.warnings);
        let w = d.warnings.iter().find(|w| w.code == code).unwrap_or_else(|| panic!("{what}: {:?}", d.warnings));
        assert!(w.message.contains(said), "{what}: {w}");
        assert!(binary::write(&d.file).unwrap().bytes == bytes, "{what}: the file goes back as it came");
    }
}

#[test]
fn a_few_bytes_added_after_a_chunk_stay_with_it_and_the_next_chunk_reads() {
    // 9 to 19 bytes after a Unit's body (fewer than a header's 20, so no chunk can be made of
    // them; more than the few a text-mode transfer shifts a chunk by, which keep it as it is):
    // the Unit keeps them, the mesh after them reads, and the file goes back as it came.
    let (whole, mesh_at) = unit_and_mesh();
    for junk in [&[0xee_u8; 9][..], &[0u8; 19][..], &[0x80, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11][..]] {
        let mut f = whole[..mesh_at].to_vec();
        f.extend_from_slice(junk);
        f.extend_from_slice(&whole[mesh_at..]);
        let d = read(&f).unwrap();
        let clean = read(&whole).unwrap();
        let bodies = |d: &Decoded| d.file.chunks.iter().map(|c| c.body.clone()).collect::<Vec<_>>();
        assert_eq!(bodies(&d), bodies(&clean), "{junk:?}");
        let w = d.warnings.iter().find(|w| w.code == "stale-size").unwrap_or_else(|| panic!("{:?}", d.warnings));
        assert!(w.message.contains(&format!("{} byte", junk.len())) && w.message.contains("kept with it"), "{w}");
        assert!(binary::write(&d.file).unwrap().bytes == f, "{junk:?}: back as it came");
    }
}
