//! Errors carry their cause as data, grouped as image-png groups its errors (format, limits,
//! cannot-write), with the facts each has, while the stable codes and sentences stay as they were.

use crate::common;

use cobweb_codec::*;
use common::*;

const END: &[u8] = b"END \x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00";

fn binary_file(kind: &[u8; 4], minor: u16, body: &[u8]) -> Vec<u8> {
    let mut f = b"Caligari V00.01BLH             \n".to_vec();
    f.extend_from_slice(kind);
    f.extend_from_slice(&0u16.to_le_bytes());
    f.extend_from_slice(&minor.to_le_bytes());
    f.extend_from_slice(&7u32.to_le_bytes());
    f.extend_from_slice(&0u32.to_le_bytes());
    f.extend_from_slice(&(body.len() as u32).to_le_bytes());
    f.extend_from_slice(body);
    f.extend_from_slice(END);
    f
}

#[test]
fn a_count_the_chunk_cannot_hold_is_a_limits_error_with_the_count_and_the_room() {
    let body = huge_polh_body();
    let e = read(&binary_file(b"PolH", 8, &body)).unwrap_err();
    let Cause::Limits(limits) = &e.cause else { panic!("{:?}", e.cause) };
    assert_eq!(limits.count, 1 << 31);
    assert_eq!(limits.item_bytes, 12, "a vertex is three f32");
    assert_eq!(limits.available, Some(1000 - 108), "what is left after the count");
    assert!(e.message.contains(&limits.what), "{e}");
    assert_eq!((e.code(), e.cause.name()), ("count-too-large", "limits"));
}

#[test]
fn a_header_we_do_not_support_says_what_it_holds() {
    let e = read(b"Caligari V00.01XLH             \n").unwrap_err();
    assert_eq!(e.cause, Cause::Format(FormatError::Unsupported { found: Some("X".into()) }));
    assert_eq!(e.code(), "unsupported");
    let e = read(b"Caligari V00.01BHL             \n").unwrap_err();
    assert_eq!(e.cause, Cause::Format(FormatError::Unsupported { found: Some("HL".into()) }));
    let e = ascii::read(b"Caligari V00.01AXY             \n").unwrap_err();
    assert_eq!(e.cause, Cause::Format(FormatError::Unsupported { found: Some("XY".into()) }), "the ASCII reader's own check says the same");
}

#[test]
fn a_file_cut_inside_its_header_says_how_many_bytes_the_header_needs() {
    let e = read(b"Caligari V00.01BLH  ").unwrap_err();
    let expected = FormatError::Truncated { what: Some("the header".into()), needed: Some(32), available: Some(20) };
    assert_eq!(e.cause, Cause::Format(expected));
    assert_eq!(e.code(), "truncated");
    assert_eq!(e.to_string(), "at byte 20: the file ends after 20 bytes, inside the 32-byte Caligari header");
}

#[test]
fn a_string_longer_than_its_field_is_a_cannot_write_error_with_the_limit() {
    let long = "n".repeat(70_000);
    let f = file(vec![chunk(b"Grou", 0, 1, 1, 0, Body::Group(Group { node: node(&long, 0) })), end()]);
    let e = write(&f, Flavour::Binary).unwrap_err();
    let Cause::CannotWrite(WriteError::TooLarge { value, max, .. }) = &e.cause else { panic!("{:?}", e.cause) };
    assert_eq!((*value, *max), (70_000, 65_535));
    assert_eq!((e.code(), e.cause.name()), ("cannot-write", "cannot-write"));
    assert_eq!(e.place.chunk, Some((ChunkType::GROU, 1)));
}

#[test]
fn every_kind_keeps_its_stable_code() {
    let codes: Vec<_> = [
        ErrorKind::NotCaligari,
        ErrorKind::Unsupported,
        ErrorKind::Truncated,
        ErrorKind::BadChunkHeader,
        ErrorKind::BadBody,
        ErrorKind::CountTooLarge,
        ErrorKind::CannotWrite,
    ]
    .into_iter()
    .map(|k| (Cause::from(k).kind().code(), Cause::from(k).name()))
    .collect();
    assert_eq!(
        codes,
        [
            ("not-caligari", "format"),
            ("unsupported", "format"),
            ("truncated", "format"),
            ("bad-chunk-header", "format"),
            ("bad-body", "format"),
            ("count-too-large", "limits"),
            ("cannot-write", "cannot-write"),
        ]
    );
}
