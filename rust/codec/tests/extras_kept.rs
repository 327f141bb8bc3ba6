//! Bytes outside the chunks (after `END `, odd binary header padding) are not trueSpace's, but
//! they are the user's: every reader keeps them and every writer puts them back.

use cobweb_codec::{read, write, Flavour, WarningCode};

fn corpus(name: &str) -> Vec<u8> {
    let dir = std::env::var("COBWEB_CORPUS").unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus").into());
    std::fs::read(format!("{dir}/assimp/{name}")).unwrap_or_else(|e| panic!("corpus file {name}: {e}"))
}

#[test]
fn bytes_after_a_binary_end_chunk_are_written_back_in_both_flavours() {
    let mut bytes = corpus("molecule.cob");
    bytes.extend_from_slice(b"\r\n\x00appended by an archiver");
    let decoded = read(&bytes).unwrap();
    assert!(decoded.warnings.iter().any(|w| w.code == WarningCode::TrailingData), "the user is told");
    assert_eq!(write(&decoded.file, Flavour::Binary).unwrap().bytes, bytes);
    let ascii = write(&decoded.file, Flavour::Ascii).unwrap().bytes;
    let again = read(&ascii).unwrap();
    assert_eq!(write(&again.file, Flavour::Binary).unwrap().bytes, bytes, "binary → ASCII → binary keeps them");
}

#[test]
fn odd_binary_header_padding_is_written_back() {
    let mut bytes = corpus("spider_6_6.cob");
    bytes[20..24].copy_from_slice(b"TS7!");
    let decoded = read(&bytes).unwrap();
    assert!(decoded.warnings.iter().any(|w| w.code == "odd-header"));
    assert_eq!(write(&decoded.file, Flavour::Binary).unwrap().bytes, bytes);
}

#[test]
fn a_final_newline_after_an_ascii_end_chunk_is_kept() {
    let mut bytes = corpus("spider_4_3_ascii.cob");
    bytes.extend_from_slice(b"\n");
    let decoded = read(&bytes).unwrap();
    assert_eq!(decoded.file.extras.after_end, b"\n");
    let again = write(&decoded.file, Flavour::Ascii).unwrap().bytes;
    assert_eq!(again.last(), Some(&b'\n'));
    assert_eq!(read(&again).unwrap().file, decoded.file);
}

#[test]
fn files_as_truespace_writes_them_have_no_extras() {
    for name in ["dwarf.cob", "molecule_ascii.cob", "spider_4_3.cob"] {
        let decoded = read(&corpus(name)).unwrap();
        assert_eq!(decoded.file.extras, Default::default(), "{name}");
    }
}

/// A hand-edited ASCII file that the editor saved as UTF-8 with a byte order mark (Notepad's
/// "UTF-8"), or as UTF-16 in either byte order (Notepad's "Unicode"), with a name typed in
/// another script: it reads as the plain file does, says how it was saved, and goes back as it
/// came; its binary copy is trueSpace's own.
#[test]
fn an_ascii_file_an_editor_saved_as_utf_8_with_a_mark_or_as_utf_16_reads_and_goes_back_as_it_came() {
    let plain = corpus("molecule_ascii.cob");
    let text = String::from_utf8(plain.clone()).expect("the molecule is ASCII");
    let expected = read(&plain).unwrap();
    let mut bom = b"\xef\xbb\xbf".to_vec();
    bom.extend_from_slice(&plain);
    let utf16 = |text: &str, big: bool| {
        let mut b = if big { vec![0xfe, 0xff] } else { vec![0xff, 0xfe] };
        for u in text.encode_utf16() {
            b.extend_from_slice(&if big { u.to_be_bytes() } else { u.to_le_bytes() });
        }
        b
    };
    for (what, bytes) in [("UTF-8 with a mark", bom), ("UTF-16 LE", utf16(&text, false)), ("UTF-16 BE", utf16(&text, true))] {
        assert_eq!(cobweb_codec::flavour_of(&bytes).unwrap(), Flavour::Ascii, "{what}");
        let d = read(&bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(d.warnings[0].code, WarningCode::TextEncoding, "{what}");
        assert_eq!(d.file.chunks, expected.file.chunks, "{what}");
        assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == bytes, "{what}: written back as it came");
        assert!(write(&d.file, Flavour::Binary).unwrap().bytes == write(&expected.file, Flavour::Binary).unwrap().bytes, "{what}");
    }
    // A name past Latin-1: the text is held as UTF-8, and goes back as the same UTF-16.
    let cyrillic = utf16(&text.replace("Name Nitrogen", "Name Азот"), false);
    let d = read(&cyrillic).unwrap();
    assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == cyrillic);
    // Half a character at the end, or half a surrogate pair, is an error with its place.
    let e = read(&cyrillic[..cyrillic.len() - 1]).unwrap_err();
    assert_eq!(e.place.offset, cyrillic.len() as u64 - 2);
    let mut broken = utf16(&text, false);
    broken[100..102].copy_from_slice(&0xd800u16.to_le_bytes());
    assert_eq!(read(&broken).unwrap_err().place.offset, 100);
}
