//! A file written by hand or by a program of its own may end in `END` alone (`END`, `END X`,
//! `END V1.00` without the rest of the header) where trueSpace writes
//! `END  V1.00 Id 0 Parent 0 Size        0`. As the file's last line it is its END: the chunk
//! before it keeps its own text, the user is told, and the line goes back as it was.
//!
//! Fixtures: trueSpace's molecule (ASCII) with its END line replaced by hand-written forms.

use cobweb_codec::{read, write, Body, ChunkType, Decoded, Flavour, WarningCode};

fn molecule() -> Vec<u8> {
    let dir = std::env::var("COBWEB_CORPUS").unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus").into());
    std::fs::read(format!("{dir}/assimp/molecule_ascii.cob")).expect("corpus file molecule_ascii.cob")
}

/// The molecule with its END line replaced by `end` (which holds the line breaks it wants).
fn with_end_line(end: &[u8]) -> (Vec<u8>, usize) {
    let mut bytes = molecule();
    let at = bytes.windows(9).rposition(|w| w == b"\nEND  V1." ).expect("the molecule ends in an END line") + 1;
    bytes.truncate(at);
    bytes.extend_from_slice(end);
    (bytes, at)
}

/// Where two byte strings first differ, with a few bytes of each (a whole file is no message).
fn same_bytes(got: &[u8], want: &[u8], what: &str) {
    if let Some(i) = (0..got.len().max(want.len())).find(|&i| got.get(i) != want.get(i)) {
        let around = |b: &[u8]| String::from_utf8_lossy(&b[i.saturating_sub(20).min(b.len())..(i + 20).min(b.len())]).into_owned();
        panic!("{what}: byte {i} differs ({} against {} bytes): {:?} against {:?}", got.len(), want.len(), around(got), around(want));
    }
}

fn codes(d: &Decoded) -> Vec<&str> {
    d.warnings.iter().map(|w| w.code.as_str()).collect()
}

#[test]
fn a_last_line_of_end_alone_ends_the_file_goes_back_as_it_was_and_becomes_binarys_end() {
    let original = read(&molecule()).unwrap();
    let binary_of_original = write(&original.file, Flavour::Binary).unwrap().bytes;
    let n = original.file.chunks.len();
    for end in [&b"END"[..], b"END\n", b"END X\n", b"END V1.00\n\n", b"END \t\n"] {
        let (bytes, at) = with_end_line(end);
        let shown = String::from_utf8_lossy(end).into_owned();
        let d = read(&bytes).unwrap_or_else(|e| panic!("{shown:?}: {e}"));
        let chunks = &d.file.chunks;
        assert_eq!(chunks.len(), n, "{shown:?}: the same chunks as the file trueSpace wrote");
        assert_eq!(chunks[..n - 1], original.file.chunks[..n - 1], "{shown:?}: the chunk before END keeps its own text, and no more");
        assert_eq!((chunks[n - 1].header.kind, &chunks[n - 1].body), (ChunkType::END, &Body::End), "{shown:?}");
        assert_eq!(chunks[n - 1].span.offset, at as u64, "{shown:?}: END is where the line is");

        let mut expected = codes(&original);
        expected.push("loose-end");
        assert_eq!(codes(&d), expected, "{shown:?}: told of the END line, and of nothing missing or skipped");
        let told = d.warnings.iter().find(|w| w.code == WarningCode::LooseEnd).unwrap();
        let line = 1 + bytes[..at].iter().filter(|&&c| c == b'\n').count() as u32;
        assert_eq!((told.place.line, told.place.offset), (line, at as u64), "{shown:?}: the warning names the line");
        assert!(told.message.contains(&format!("`{}`", shown.trim_end_matches('\n').replace('\t', "\\t"))), "{shown:?}: it quotes the line: {}", told.message);

        same_bytes(&write(&d.file, Flavour::Ascii).unwrap().bytes, &bytes, &format!("{shown:?}: written back as it came"));
        let binary = write(&d.file, Flavour::Binary).unwrap();
        // What follows the line (line breaks) is kept after binary's END, as after trueSpace's.
        let tail = &end[end.iter().position(|&c| c == b'\n').unwrap_or(end.len())..];
        same_bytes(&binary.bytes, &[&binary_of_original[..], tail].concat(), &format!("{shown:?}: binary holds trueSpace's END chunk"));
        assert!(
            binary.warnings.iter().any(|w| w.code == WarningCode::NormalisedChunk && w.place.chunk == Some((ChunkType::END, 0))),
            "{shown:?}: the binary copy says the line became an END chunk: {:?}",
            binary.warnings
        );
        let back = read(&binary.bytes).unwrap();
        assert_eq!(back.file.chunks.len(), n, "{shown:?}: the binary copy reads back whole");
    }
}

#[test]
fn an_end_line_with_more_of_the_file_after_it_stays_text_of_its_chunk() {
    // `END X` and then trueSpace's own END: the loose line is not the file's last, so it is
    // neither an END nor a chunk; the shader chunk before it passes over it, and keeps it.
    let (bytes, _) = with_end_line(b"END X\nEND  V1.00 Id 0 Parent 0 Size        0");
    let d = read(&bytes).unwrap();
    assert!(!codes(&d).contains(&"loose-end"), "{:?}", d.warnings);
    assert!(codes(&d).contains(&"skipped-text"), "{:?}", d.warnings);
    assert_eq!(d.file.chunks.len(), read(&molecule()).unwrap().file.chunks.len());
    assert_eq!(d.file.extras.end_line, None);
    same_bytes(&write(&d.file, Flavour::Ascii).unwrap().bytes, &bytes, "written back as it came");
}

#[test]
fn a_word_that_only_starts_with_end_is_no_end() {
    // `ENDS`, `END_X`: not the word END, so the file still ends without one.
    for end in [&b"ENDS\n"[..], b"END_X"] {
        let (bytes, _) = with_end_line(end);
        let d = read(&bytes).unwrap();
        assert!(codes(&d).contains(&"missing-end") && !codes(&d).contains(&"loose-end"), "{:?}: {:?}", String::from_utf8_lossy(end), d.warnings);
        // The line is kept, as text of the chunk before (whose Size, the file's last, is
        // written as that chunk now runs).
        assert!(write(&d.file, Flavour::Ascii).unwrap().bytes.ends_with(end), "{:?} is written back", String::from_utf8_lossy(end));
    }
}
