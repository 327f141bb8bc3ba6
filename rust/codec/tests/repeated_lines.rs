//! A labelled line pasted twice (`Name Sphere`, `x axis …`, `World Vertices 114`,
//! `ThumbNailHdrSize 40`, `rgb …`) is a hand edit's slip, not a reason to lose what follows it:
//! the first is read, the repeat passed over with a warning at its line (after a chunk's last
//! field, as text the chunk does not hold), and the chunk goes back
//! as the user had it. Before, the repeat stopped the search for every field after it, and the
//! mesh, material or thumbnail was lost.
//!
//! Fixtures: the ASCII corpus files (the dwarf with four of its 1,481 channels), each labelled
//! line repeated in turn.

use crate::common;

use cobweb_codec::{read, write, Flavour, WarningCode};
use common::corpus_file;

/// Lines that start with a label: a letter first, and neither a chunk header (a second header is
/// a second chunk) nor a face entry (a face of its own).
pub fn labelled_lines(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut lines = Vec::new();
    let mut start = 0;
    for (i, &b) in bytes.iter().enumerate() {
        if b != b'\n' {
            continue;
        }
        let line = &bytes[start..i];
        let header = line.len() > 6 && &line[4..6] == b" V" && line.windows(4).any(|w| w == b" Id ");
        if start > 0 && line.first().is_some_and(u8::is_ascii_alphabetic) && !header && !line.starts_with(b"Face verts") && !line.starts_with(b"Hole") {
            lines.push((start, i + 1));
        }
        start = i + 1;
    }
    lines
}

#[test]
fn a_labelled_line_pasted_twice_is_read_once_with_a_warning_and_loses_nothing() {
    for name in ["molecule_ascii.cob", "spider_4_3_ascii.cob", "spider_6_6_ascii.cob"] {
        let bytes = corpus_file(&format!("assimp/{name}"));
        let lines = labelled_lines(&bytes);
        assert!(lines.len() > 100, "{name}: {} labelled lines", lines.len());
        each_repeated(name, &bytes, lines);
    }
}

#[test]
fn a_labelled_line_of_the_dwarf_pasted_twice_loses_nothing_either() {
    // The textured material, its shaders, the mesh and its first animation channels: the dwarf
    // with the 1,475 channels after its first four left out (40,000 key lines of the forms the
    // four hold), so that each mutant reads in milliseconds.
    let bytes = common::dwarf_with_four_channels();
    let key = |line: &[u8]| line.starts_with(b"time");
    let mut keys = 0;
    let lines: Vec<(usize, usize)> = labelled_lines(&bytes)
        .into_iter()
        .filter(|&(s, e)| !key(&bytes[s..e]) || {
            keys += 1;
            keys <= 8
        })
        .collect();
    assert!(lines.len() > 60, "{} labelled lines", lines.len());
    each_repeated("dwarf_ascii.cob (4 channels)", &bytes, lines);
}

/// Reads `bytes` with each of `lines` pasted twice, and checks that nothing is lost.
fn each_repeated(name: &str, bytes: &[u8], lines: Vec<(usize, usize)>) {
    {
        let original = read(bytes).unwrap();
        for (start, end) in lines {
            let line = &bytes[start..end];
            let shown = String::from_utf8_lossy(line).trim_end().to_string();
            let mutant = [&bytes[..end], line, &bytes[end..]].concat();
            let d = read(&mutant).unwrap_or_else(|e| panic!("{name}: `{shown}` twice: {e}"));
            assert_eq!(d.file.chunks.len(), original.file.chunks.len(), "{name}: `{shown}` twice");
            for (got, want) in d.file.chunks.iter().zip(&original.file.chunks) {
                assert_eq!(got.body, want.body, "{name}: `{shown}` twice: chunk {} id {} reads otherwise", want.header.kind, want.header.id);
            }
            let line_no = 1 + bytes[..end].iter().filter(|&&b| b == b'\n').count() as u32;
            assert!(
                d.warnings.iter().any(|w| w.code == WarningCode::SkippedText && w.place.line == line_no),
                "{name}: `{shown}` twice: no warning at line {line_no}: {:?}",
                d.warnings.iter().filter(|w| w.code != WarningCode::StaleSize).collect::<Vec<_>>()
            );
            assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == mutant, "{name}: `{shown}` twice: not written back as it came");
        }
    }
}

#[test]
fn a_channel_of_a_hundred_thousand_pasted_keys_keeps_the_first_and_folds_the_warnings() {
    // Hostile: one key pasted 100,000 times past a count of 1. Dropping the repeats one at a
    // time from the list took five billion moves (74 s in this test; a file ten times as big,
    // two hours); they go in one pass (about a second here).
    let key = "time 0 acc 0 orientation 1  0 0 0\n";
    let text = format!(
        "Caligari V00.01ALH             \nChan V0.12 Id 5 Parent 0 Size 00000000\nName Spin\ntype Rotate\nflags 0 frames 1\n{}END  V1.00 Id 0 Parent 0 Size        0",
        key.repeat(100_001)
    );
    let d = read(text.as_bytes()).unwrap();
    let cobweb_codec::Body::Channel(ch) = &d.file.chunks[0].body else { panic!("{:?}", d.file.chunks[0].body) };
    assert_eq!(ch.keys.len(), 1, "the first key is kept, its repeats dropped");
    let repeats = d.warnings.iter().filter(|w| w.code == WarningCode::SkippedText).count();
    assert!((1..=11).contains(&repeats), "the repeats' warnings fold: {repeats}");
    assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == text.as_bytes(), "written back as it came");
}

#[test]
fn a_repeat_before_a_missing_field_is_told_once() {
    // The molecule's first mesh with `Name Sphere` twice and its `center` line gone: the search
    // for the centre passes over the repeat and finds nothing, the one for the x axis passes
    // over it again and finds it. One warning for the repeat, one for the centre.
    let bytes = corpus_file("assimp/molecule_ascii.cob");
    let text = String::from_utf8(bytes).unwrap();
    let name = text.find("\nName Sphere\n").unwrap() + 1;
    let center_end = name + text[name..].find("\ncenter ").unwrap() + 1;
    let center_end = center_end + text[center_end..].find('\n').unwrap() + 1;
    let edited = format!("{}Name Sphere\nName Sphere\n{}", &text[..name], &text[center_end..]);
    let d = read(edited.as_bytes()).unwrap();
    let repeats: Vec<_> = d.warnings.iter().filter(|w| w.message.contains("repeats")).collect();
    assert_eq!(repeats.len(), 1, "{repeats:?}");
    assert!(d.warnings.iter().any(|w| w.message.contains("no `center`")), "{:?}", d.warnings);
}
