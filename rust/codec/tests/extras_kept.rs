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
