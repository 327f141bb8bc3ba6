//! Many odd lines of one kind in one chunk give ten warnings and one that counts the rest. The
//! fixture is a real trueSpace 4 file (spider_4_3_ascii.cob) with junk lines typed into its vertex
//! list, as a damaged hand edit leaves them.
use cobweb_codec::{Flavour, WarningCode};

/// The spider with `lines` junk lines after the first vertex of its mesh.
fn spider_with_junk(lines: usize) -> Vec<u8> {
    let text = std::fs::read(cobweb_testkit::assimp().join("spider_4_3_ascii.cob")).expect("corpus file");
    let list = text.windows(14).position(|w| w == b"World Vertices").expect("a vertex list");
    let first = list + text[list..].iter().position(|&b| b == b'\n').unwrap() + 1;
    let after = first + text[first..].iter().position(|&b| b == b'\n').unwrap() + 1;
    let junk: Vec<u8> = (0..lines).flat_map(|n| format!("junk line {n} here\n").into_bytes()).collect();
    [&text[..after], &junk[..], &text[after..]].concat()
}

fn skipped(decoded: &cobweb_codec::Decoded) -> Vec<&cobweb_codec::Warning> {
    decoded.warnings.iter().filter(|w| w.code == WarningCode::SkippedText).collect()
}

#[test]
fn three_hundred_skipped_lines_give_ten_warnings_and_one_that_counts_the_rest() {
    let bytes = spider_with_junk(300);
    let decoded = cobweb_codec::read(&bytes).expect("the damaged spider still opens");
    let skipped = skipped(&decoded);
    assert_eq!(skipped.len(), 11, "{skipped:#?}");
    assert!(skipped[0].message.contains("junk line 0 here"), "{}", skipped[0]);
    let summary = skipped[10];
    assert!(summary.message.contains("and 290 more warnings like the one before"), "{summary}");
    assert!(summary.message.ends_with("the last at line 314"), "{summary}");
    assert_eq!(summary.place.line, skipped[9].place.line + 1, "the summary stands where the first folded warning was");
    // Folding the warnings folds nothing else: the file still writes back as it came.
    let written = cobweb_codec::write(&decoded.file, Flavour::Ascii).expect("writes");
    assert!(written.bytes == bytes, "the damaged file is written back byte for byte");
}

#[test]
fn ten_skipped_lines_are_each_said() {
    let decoded = cobweb_codec::read(&spider_with_junk(10)).expect("opens");
    let skipped = skipped(&decoded);
    assert_eq!(skipped.len(), 10);
    assert!(skipped.iter().all(|w| w.message.contains("is not a vertex")), "{skipped:#?}");
}
