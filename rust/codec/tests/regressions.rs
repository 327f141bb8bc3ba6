//! Inputs that once crashed the reader (found by fuzzing the public entry point), each kept as
//! a test: they must give an error or a file, never a panic or an overflow.

use cobweb_codec::*;

#[test]
fn a_fourteen_byte_file_that_starts_like_caligari_is_refused_with_its_version() {
    // Panicked in release: the version was sliced as bytes 9..15 of a 14-byte file.
    let e = read(b"Caligari V0.1x").unwrap_err();
    assert_eq!(e.kind, ErrorKind::Unsupported);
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
