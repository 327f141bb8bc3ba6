//! Chunk header lines that an editor or another program wrote otherwise than trueSpace, and text
//! before the first chunk. Before, a header with two blanks, a tab or another case was no header:
//! its chunk was lost into the one before it (the first chunk's made the whole file unreadable),
//! and so was every chunk of a file with a line typed above its first header.
//!
//! Fixtures: the ASCII corpus files, each header line edited in turn; the molecule with a note
//! above its first chunk, and without its first chunk's header line.

use crate::common;

use cobweb_codec::{read, write, ChunkType, Decoded, Flavour, WarningCode};
use common::corpus_file;

/// Where each chunk header line starts and ends (past its newline).
fn header_lines(d: &Decoded, bytes: &[u8]) -> Vec<(usize, usize)> {
    d.file
        .chunks
        .iter()
        .map(|c| c.span.offset as usize)
        .map(|s| (s, bytes[s..].iter().position(|&b| b == b'\n').map_or(bytes.len(), |i| s + i + 1)))
        .collect()
}

fn edits(line: &[u8]) -> Vec<(&'static str, Vec<u8>)> {
    let spaced = |with: &[u8]| line.iter().flat_map(|&c| if c == b' ' { with.to_vec() } else { vec![c] }).collect::<Vec<u8>>();
    let (text, nl) = line.split_at(line.len() - usize::from(line.ends_with(b"\n")));
    vec![
        ("two blanks", spaced(b"  ")),
        ("tabs", spaced(b"\t")),
        ("blanks before", [&b"  "[..], line].concat()),
        ("lower case", line.to_ascii_lowercase()),
        ("upper case", line.to_ascii_uppercase()),
        ("blanks after", [text, b" \t ", nl].concat()),
    ]
}

#[test]
fn a_chunk_header_with_other_blanks_tabs_or_case_heads_its_chunk_and_goes_back_as_truespace_wrote_it() {
    for name in ["molecule_ascii.cob", "spider_4_3_ascii.cob", "spider_6_6_ascii.cob"] {
        let bytes = corpus_file(&format!("assimp/{name}"));
        let original = read(&bytes).unwrap();
        let headers = header_lines(&original, &bytes);
        assert!(headers.len() > 10, "{name}");
        for (k, &(start, end)) in headers.iter().enumerate() {
            // Blanks after END are the file's tail, kept as they came (extras_kept.rs).
            for (how, edited) in edits(&bytes[start..end]).into_iter().filter(|(how, _)| k + 1 < headers.len() || *how != "blanks after") {
                let shown = format!("{name}: header {k} ({how})");
                let mutant = [&bytes[..start], &edited[..], &bytes[end..]].concat();
                let d = read(&mutant).unwrap_or_else(|e| panic!("{shown}: {e}"));
                assert_eq!(d.file.chunks.len(), original.file.chunks.len(), "{shown}");
                for (got, want) in d.file.chunks.iter().zip(&original.file.chunks) {
                    assert_eq!((got.header, &got.body), (want.header, &want.body), "{shown}: chunk {} id {} reads otherwise", want.header.kind, want.header.id);
                }
                let line = original.file.chunks[k].span.line;
                // Trailing blanks were always read (and lose nothing); the others are said.
                if how != "blanks after" {
                    assert!(
                        d.warnings.iter().any(|w| w.code == WarningCode::SalvagedField && w.place.line == line && w.message.contains("chunk header")),
                        "{shown}: no warning at line {line}: {:?}",
                        d.warnings
                    );
                }
                assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == bytes, "{shown}: not written back in trueSpace's form");
            }
        }
    }
}

#[test]
fn a_note_above_the_first_chunk_is_kept_and_every_chunk_after_it_read() {
    let bytes = corpus_file("assimp/molecule_ascii.cob");
    let original = read(&bytes).unwrap();
    let first = original.file.chunks[0].span.offset as usize;
    let note = b"; exported by hand, 1998\n\n";
    let noted = [&bytes[..first], &note[..], &bytes[first..]].concat();
    let d = read(&noted).expect("the molecule with a note");
    assert_eq!(d.file.extras.before_chunks, note);
    assert_eq!(d.file.chunks.len(), original.file.chunks.len());
    for (got, want) in d.file.chunks.iter().zip(&original.file.chunks) {
        assert_eq!((got.header, &got.body), (want.header, &want.body));
    }
    let told = d.warnings.iter().find(|w| w.code == WarningCode::SkippedText).expect("a warning for the note");
    assert_eq!((told.place.line, told.place.offset), (2, first as u64), "{told}");
    assert!(told.message.contains("; exported by hand, 1998"), "{told}");
    assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == noted, "written back as it came");
    // Binary has no place for text: the copy is trueSpace's molecule, and says what it left out.
    let binary = write(&d.file, Flavour::Binary).unwrap();
    assert!(binary.bytes == write(&original.file, Flavour::Binary).unwrap().bytes);
    assert!(binary.warnings.iter().any(|w| w.code == WarningCode::DroppedChunk && w.message.contains("before the first chunk")), "{:?}", binary.warnings);
    assert!(d.warnings.iter().any(|w| w.code == WarningCode::FlavourBound && w.place.line == 2), "said at open time: {:?}", d.warnings);
}

#[test]
fn a_first_chunk_whose_header_line_was_lost_is_kept_as_text_and_the_rest_of_the_file_reads() {
    let bytes = corpus_file("assimp/molecule_ascii.cob");
    let original = read(&bytes).unwrap();
    assert_eq!(original.file.chunks[0].header.kind, ChunkType(*b"BitM"));
    let (start, end) = header_lines(&original, &bytes)[0];
    let cut = [&bytes[..start], &bytes[end..]].concat();
    let d = read(&cut).expect("the molecule without its thumbnail's header line");
    assert_eq!(d.file.chunks.len(), original.file.chunks.len() - 1);
    for (got, want) in d.file.chunks.iter().zip(&original.file.chunks[1..]) {
        assert_eq!((got.header, &got.body), (want.header, &want.body), "every chunk after the thumbnail reads as before");
        assert_eq!((got.span.offset, got.span.line), (want.span.offset - (end - start) as u64, want.span.line - 1), "{} id {}", want.header.kind, want.header.id);
    }
    assert_eq!(d.file.extras.before_chunks, bytes[end..original.file.chunks[1].span.offset as usize]);
    assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == cut, "written back as it came");
}
