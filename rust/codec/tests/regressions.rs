//! Inputs that once crashed the reader (found by fuzzing the public entry point), each kept as
//! a test: they must give an error or a file, never a panic or an overflow.

use cobweb_codec::*;

#[test]
fn a_fourteen_byte_file_that_starts_like_caligari_is_refused_with_its_version() {
    // Panicked in release: the version was sliced as bytes 9..15 of a 14-byte file.
    let e = read(b"Caligari V0.1x").unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Unsupported);
    assert!(e.message.contains("V0.1x"), "{}", e.message);
    for n in 0..15 {
        let _ = read(&b"Caligari V0.1xB"[..n]);
        let _ = flavour_of(&b"Caligari Vxxxxx"[..n]);
    }
}

#[test]
fn a_nineteen_digit_ascii_integer_is_an_error_not_an_overflow() {
    // 19 nines overflowed the i64 before the length check (a panic with overflow checks).
    let src = b"Caligari V00.01ALH             \nUnit V0.01 Id 1 Parent 0 Size 00000027\nUnits 9999999999999999999\nEND  V1.00 Id 0 Parent 0 Size        0";
    let d = read(src).unwrap();
    assert!(matches!(d.file.chunks[0].body, Body::Raw(_)));
    let w = d.warnings.iter().find(|w| w.code == WarningCode::UndecodedChunk).expect("the chunk is kept, with a warning");
    assert!(w.message.contains("too long"), "{}", w.message);
    assert_eq!(w.place.line, 3);
    ascii::fields_fuzz(b"9999999999999999999 -9999999999999999999 99999999999999999999999");
}

#[test]
fn a_size_that_jumps_over_a_chunk_header_does_not_swallow_that_chunk_into_kept_text() {
    // Found by fuzzing the public entry point: an unknown chunk's Size landed exactly on a later
    // header, so its kept text held the chunk between, and writing the file back refused it.
    let src = "Caligari V00.01ALH             \nZzzz V0.01 Id 1 Parent 0 Size 00000054\nhello\nUnit V0.01 Id 2 Parent 0 Size 00000009\nUnits 2\nEND  V1.00 Id 0 Parent 0 Size        0";
    assert_eq!(&src[src.find("hello").unwrap() - 1..src.find("END ").unwrap()].len(), &54, "the size covers both chunks");
    let d = read(src.as_bytes()).unwrap();
    let kinds: Vec<_> = d.file.chunks.iter().map(|c| c.header.kind).collect();
    assert_eq!(kinds, [ChunkType(*b"Zzzz"), ChunkType::UNIT, ChunkType::END]);
    assert_eq!(d.file.chunks[0].body, Body::Raw(Raw { flavour: Flavour::Ascii, data: b"hello\n".to_vec() }));
    assert!(matches!(d.file.chunks[1].body, Body::Unit(Unit { units: 2 })));
    assert!(d.warnings.iter().any(|w| w.code == WarningCode::StaleSize && w.place.chunk == Some((ChunkType(*b"Zzzz"), 1))));
    let again = write(&d.file, Flavour::Ascii).expect("it writes back");
    assert_eq!(read(&again.bytes).unwrap().file.chunks, d.file.chunks);
}

#[test]
fn bytes_after_end_in_a_binary_file_cross_to_ascii_on_a_line_of_their_own() {
    // Found by the cross_flavour target: binary bytes after END were glued to the ASCII END
    // line, which then no longer read as a header (the copy read back without an END).
    let mut bin = b"Caligari V00.01BLH             \n".to_vec();
    bin.extend_from_slice(b"END \x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00");
    bin.extend_from_slice(b"junk\x00\x01");
    let d = read(&bin).unwrap();
    assert!(d.warnings.iter().any(|w| w.code == WarningCode::FlavourBound && w.message.contains("after the END")), "{:?}", d.warnings);
    let first = write(&d.file, Flavour::Ascii).unwrap().bytes;
    assert!(first.ends_with(b"Size        0\njunk\x00\x01"), "{:?}", String::from_utf8_lossy(&first));
    let back = read(&first).unwrap();
    assert_eq!(back.file.chunks.last().unwrap().header.kind, ChunkType::END);
    assert_eq!(write(&back.file, Flavour::Ascii).unwrap().bytes, first, "a fixed point");
    // Blank or line-break-led trailing bytes need no move and no warning.
    let mut clean = bin[..52].to_vec();
    clean.extend_from_slice(b"\n\n");
    assert!(read(&clean).unwrap().warnings.iter().all(|w| w.code != WarningCode::FlavourBound));
}

#[test]
fn a_form_feed_in_an_irregular_thumbnail_is_passed_over_not_looped_on() {
    // Found by fuzzing (a timeout): salvaging a field stepped over blanks but not a form feed,
    // and never moved again.
    let body = "ThumbNailHdrSize 40\nThumbHeader:00\nColorBufSize \x15@\x0cB\nColorBufZipSize 1\nZippedThumbnail:00\n";
    let src = format!("Caligari V00.01ALH             \nBitM V0.01 Id 0 Parent 0 Size {:08}\n{body}END  V1.00 Id 0 Parent 0 Size        0", body.len() + 1);
    let d = read(src.as_bytes()).unwrap();
    assert_eq!(d.file.chunks.len(), 2);
    assert!(d.warnings.iter().any(|w| w.place.chunk == Some((ChunkType::BITM, 0))), "{:?}", d.warnings);
    assert_eq!(write(&d.file, Flavour::Ascii).unwrap().bytes, src.as_bytes(), "its text is kept");
}

#[test]
fn a_binary_end_of_an_unknown_version_still_ends_the_ascii_copy() {
    // Found by the cross_flavour target: the END chunk, kept raw for its unknown version, was left
    // out of the ASCII copy, so the bytes after it joined the chunk before.
    let mut bin = b"Caligari V00.01BLH             \n".to_vec();
    bin.extend_from_slice(b"Unit\x00\x00\x01\x00\x02\x00\x00\x00\x00\x00\x00\x00\x02\x00\x00\x00\x02\x00");
    bin.extend_from_slice(b"END \x09\x00\x09\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00");
    bin.extend_from_slice(b"tail");
    let d = read(&bin).unwrap();
    assert!(matches!(d.file.chunks[1].body, Body::Raw(_)));
    let first = write(&d.file, Flavour::Ascii).unwrap().bytes;
    let back = read(&first).unwrap();
    assert_eq!(back.file.chunks.len(), 2, "{}", String::from_utf8_lossy(&first));
    assert!(matches!(back.file.chunks[0].body, Body::Unit(Unit { units: 2 })));
    assert_eq!(back.file.chunks[1].header.kind, ChunkType::END);
    assert_eq!(write(&back.file, Flavour::Ascii).unwrap().bytes, first, "a fixed point");
}
