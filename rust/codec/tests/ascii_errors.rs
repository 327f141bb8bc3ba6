//! Bad ASCII input: clear errors that name the chunk, line and column; warnings, not failures,
//! for what can be kept; never a panic or an allocation the input does not justify.

use crate::common;

use cobweb_codec::*;
use common::corpus_file;

const HEAD: &str = "Caligari V00.01ALH             \n";

fn doc(body: &str) -> Vec<u8> {
    format!("{HEAD}{body}").into_bytes()
}

#[test]
fn text_that_is_not_a_chunk_header_is_an_error_naming_its_line_and_column() {
    let bytes = doc("Unit V0.01 Id 1 Parent 0 Size 00000009\nUnits 2\nEND  V1.00 Id 0 Parent 0 Size        0")
        .into_iter()
        .collect::<Vec<u8>>();
    assert!(ascii::read(&bytes).is_ok());
    // Text before the first chunk is kept when a chunk header follows it (ascii_salvage.rs);
    // with none after it, the file holds no chunk.
    let e = ascii::read(&doc("hello world\nUnits 2\n")).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadChunkHeader);
    assert_eq!((e.place.line, e.place.column), (2, 1));
    assert!(e.to_string().contains("line 2 column 1"), "{e}");
    assert!(e.message.contains("hello world"), "{e}");
}

#[test]
fn headers_that_are_not_ascii_truespace_are_refused_clearly() {
    assert_eq!(ascii::read(b"PK\x03\x04 not a cob").unwrap_err().kind(), ErrorKind::NotCaligari);
    assert_eq!(ascii::read(b"Caligari V00.01AHL             \n").unwrap_err().kind(), ErrorKind::Unsupported);
    assert_eq!(ascii::read(b"Caligari V00.01A").unwrap_err().kind(), ErrorKind::Truncated);
}

/// A count no text could hold is not believed (nothing is allocated for it): the mesh keeps
/// the vertices that are there, and the warning names the count, chunk, line and column.
#[test]
fn a_vertex_count_the_text_cannot_hold_keeps_the_vertices_there_naming_chunk_line_and_column() {
    let text = "PolH V0.08 Id 7 Parent 0 Size 00000000\nName Big\ncenter 0 0 0\nx axis 1 0 0\ny axis 0 1 0\nz axis 0 0 1\n\
Transform\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\nWorld Vertices 2147483648\n0 0 0\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = ascii::read(&doc(text)).unwrap();
    let w = d.warnings.iter().find(|w| w.code == WarningCode::SalvagedField && w.message.contains("2147483648")).expect("a salvaged-field warning");
    assert_eq!(w.place.chunk, Some((ChunkType::POLH, 7)));
    assert_eq!((w.place.line, w.place.column), (13, 16));
    let Body::PolH(m) = &d.file.chunks[0].body else { panic!("{:?}", d.warnings) };
    assert_eq!(m.vertices, [[0.0; 3]]);
    // Nothing is lost: the text is kept and written back as it was.
    let again = ascii::write(&d.file).unwrap().bytes;
    assert!(again == doc(text));
    assert_eq!(ascii::read(&again).unwrap().file.chunks, d.file.chunks);
}

#[test]
fn a_bad_number_is_reported_at_its_token() {
    let text = "Unit V0.01 Id 3 Parent 0 Size 00000009\nUnits two\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = ascii::read(&doc(text)).unwrap();
    let w = &d.warnings.iter().find(|w| w.code == WarningCode::UndecodedChunk).unwrap();
    assert_eq!(w.place.chunk, Some((ChunkType::UNIT, 3)));
    assert_eq!((w.place.line, w.place.column), (3, 7));
    assert!(w.message.contains("expected an integer, found `two`"), "{}", w.message);
    assert!(w.to_string().starts_with("chunk Unit id 3 at line 3 column 7: "), "{w}");
}

#[test]
fn a_file_without_end_is_read_with_a_warning() {
    let d = ascii::read(&doc("Unit V0.01 Id 1 Parent 0 Size 00000009\nUnits 2\n")).unwrap();
    assert_eq!(d.file.chunks.len(), 1);
    assert!(d.warnings.iter().any(|w| w.code == WarningCode::MissingEnd));
}

#[test]
fn every_truncation_of_a_real_ascii_file_is_handled_without_panic() {
    let bytes = corpus_file("assimp/molecule_ascii.cob");
    let mut accepted = 0;
    for cut in (0..bytes.len()).step_by(173) {
        if let Ok(d) = ascii::read(&bytes[..cut]) {
            accepted += 1;
            let w = ascii::write(&d.file).unwrap();
            let back = ascii::read(&w.bytes).unwrap();
            assert_eq!(back.file.chunks, d.file.chunks, "cut at {cut}");
        }
    }
    assert!(accepted > 300);
}


#[test]
fn a_size_field_a_damaged_byte_made_no_number_still_heads_its_chunk() {
    // The spider as trueSpace wrote it, a byte of its first chunk's Size hit (`M0…`, as a
    // flipped bit leaves it) and one of the next chunk's Size made `x`: each line still heads its chunk
    // (the body is found by content), the file reads as it did, and it goes back with the
    // sizes it should have had, which is the file as trueSpace wrote it.
    let name = "assimp/spider_4_3_ascii.cob";
    let good = cobweb_testkit::corpus_file(name);
    let text = String::from_utf8(good.clone()).expect("ascii");
    let first = text.find(" Size ").expect("a header") + 6;
    let second = first + text[first..].find(" Size ").expect("a second header") + 6;
    let mut bad = good.clone();
    bad[first] = b'M';
    bad[second + 4] = b'x';
    let (a, b) = (read(&good).expect("the spider"), read(&bad).expect("the damaged spider"));
    let bodies = |d: &Decoded| d.file.chunks.iter().map(|c| (c.header, c.body.clone())).collect::<Vec<_>>();
    assert!(bodies(&a) == bodies(&b), "the same chunks");
    let said: Vec<_> = b.warnings.iter().filter(|w| w.code == "stale-size" && w.message.contains("which is no number")).collect();
    assert_eq!(said.len(), 2, "{:?}", b.warnings);
    assert!(said[0].message.contains("`M0") && said[0].place.line == 2, "{}", said[0]);
    assert!(said[1].message.contains("x") && said[1].place.line > 2, "{}", said[1]);
    assert!(ascii::write(&a.file).unwrap().bytes == good, "the spider writes back as it came");
    assert!(ascii::write(&b.file).unwrap().bytes == good, "the damaged one goes back repaired");
    // A header line is still only one: two words after `Size`, or a longer one, make it text.
    let unit = |size: &str| read(format!("Caligari V00.01ALH             \nUnit V0.01 Id 1 Parent 0 Size {size}\nUnits 2\nEND  V1.00 Id 0 Parent 0 Size        0").as_bytes());
    assert!(unit("00000009").is_ok() && unit("0000O009").is_ok());
    for size in ["00000009 4", "0000000000000009"] {
        let d = unit(size).expect("the text before END is kept");
        assert!(d.file.chunks.iter().all(|c| c.header.kind != ChunkType(*b"Unit")), "{size}: no Unit chunk");
        assert!(!d.file.extras.before_chunks.is_empty(), "{size}");
    }
}
