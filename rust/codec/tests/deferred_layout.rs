//! `read_for_conversion` (the read of a file converted to glTF, OBJ or STL) leaves out only the
//! ASCII layout check, and `check_layout` made afterwards gives exactly what `read` gives, so a
//! viewer can open fast and still write the file back byte for byte.

use cobweb_codec::{check_layout, read, read_for_conversion, write, Decoded, Flavour};
use cobweb_testkit::corpus::corpus_file;

const ASCII_FILES: [&str; 4] = ["assimp/dwarf_ascii.cob", "assimp/molecule_ascii.cob", "assimp/spider_4_3_ascii.cob", "assimp/spider_6_6_ascii.cob"];

fn for_conversion(bytes: &[u8]) -> Decoded {
    read_for_conversion(bytes, &mut |_, _| {}).expect("read for conversion")
}

/// The corpus file with a blank added at the end of the first line of every chunk's body but
/// the thumbnail's: each chunk still reads exactly, but is no longer laid out as the writer lays
/// it out, so `read` keeps its text (and a lazy check that skipped a chunk would show). Each
/// header's `Size` grows by the blank, so that the sizes stay true and the file goes back as it is.
fn hand_laid(name: &str) -> Vec<u8> {
    let bytes = corpus_file(name);
    let mut out = Vec::with_capacity(bytes.len() + 4096);
    let mut lines = bytes.split_inclusive(|&c| c == b'\n');
    out.extend_from_slice(lines.next().expect("file header"));
    while let Some(line) = lines.next() {
        let header = line.len() > 12 && line[4] == b' ' && line[5] == b'V' && line.windows(6).any(|w| w == b" Size ");
        if !header || line.starts_with(b"BitM") || line.starts_with(b"END ") {
            out.extend_from_slice(line);
            continue;
        }
        let text = std::str::from_utf8(line).expect("an ASCII header");
        let at = text.rfind(" Size ").expect("Size") + 6;
        let digits = text[at..].trim_end();
        let size: i64 = digits.trim().parse().expect("a size");
        out.extend_from_slice(format!("{}{:0width$}{}", &text[..at], size + 1, &text[at + digits.len()..], width = digits.len()).as_bytes());
        if let Some(first) = lines.next() {
            let (text, nl) = first.split_at(first.len() - usize::from(first.ends_with(b"\n")));
            out.extend_from_slice(text);
            out.push(b' ');
            out.extend_from_slice(nl);
        }
    }
    out
}

fn crlf(bytes: &[u8]) -> Vec<u8> {
    bytes.iter().flat_map(|&c| if c == b'\n' { vec![b'\r', b'\n'] } else { vec![c] }).collect()
}

fn cases() -> Vec<(String, Vec<u8>)> {
    let mut cases = Vec::new();
    for name in ASCII_FILES {
        cases.push((name.to_string(), corpus_file(name)));
        cases.push((format!("{name}, hand-laid"), hand_laid(name)));
        cases.push((format!("{name}, CRLF"), crlf(&corpus_file(name))));
        cases.push((format!("{name}, hand-laid, CRLF"), crlf(&hand_laid(name))));
    }
    cases
}

#[test]
fn checking_the_layout_afterwards_gives_what_read_gives() {
    let mut kept = 0;
    for (name, bytes) in cases() {
        let full = read(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut lazy = for_conversion(&bytes);
        assert_eq!(format!("{:?}", lazy.warnings), format!("{:?}", full.warnings), "{name}: the same warnings");
        let n = lazy.file.chunks.len();
        check_layout(&mut lazy.file, &bytes, 0..n);
        assert_eq!(format!("{:?}", lazy.file), format!("{:?}", full.file), "{name}: the same model once checked");
        assert_eq!(write(&lazy.file, Flavour::Ascii).expect("write").bytes, write(&full.file, Flavour::Ascii).expect("write").bytes, "{name}");
        kept += full.file.chunks.iter().filter(|c| c.original.is_some()).count();
    }
    assert!(kept > 20, "the hand-laid files keep the text of many chunks ({kept})");
}

#[test]
fn a_conversion_read_has_every_field_and_only_lacks_the_kept_layouts() {
    for (name, bytes) in cases() {
        let full = read(&bytes).expect("read");
        let lazy = for_conversion(&bytes);
        assert_eq!(lazy.file.chunks.len(), full.file.chunks.len(), "{name}");
        for (a, b) in lazy.file.chunks.iter().zip(&full.file.chunks) {
            assert_eq!((a.header, a.span), (b.header, b.span), "{name}");
            assert_eq!(format!("{:?}", a.body), format!("{:?}", b.body), "{name}: chunk {:?} {}", b.header.kind, b.header.id);
            // What a conversion read keeps is what salvage kept, never a layout check's text.
            if let Some(o) = &a.original {
                assert_eq!(Some(o), b.original.as_ref(), "{name}");
            }
        }
    }
}

#[test]
fn checking_one_chunk_leaves_the_others_unchecked_and_twice_changes_nothing() {
    let bytes = hand_laid("assimp/dwarf_ascii.cob");
    let full = read(&bytes).expect("read");
    let k = full.file.chunks.iter().position(|c| c.original.is_some()).expect("a chunk keeps its text");
    let unchecked = for_conversion(&bytes);
    let mut lazy = for_conversion(&bytes);
    check_layout(&mut lazy.file, &bytes, k..k + 1);
    assert!(unchecked.file.chunks[k].original.is_none());
    let mut others = 0;
    for (i, ((a, b), u)) in lazy.file.chunks.iter().zip(&full.file.chunks).zip(&unchecked.file.chunks).enumerate() {
        if i == k {
            assert_eq!(a.original, b.original, "the chunk asked for is checked");
        } else {
            assert_eq!(a.original, u.original, "chunk {i} was not asked for");
            others += usize::from(b.original.is_some() && u.original.is_none());
        }
    }
    assert!(others > 0, "other chunks had a layout to keep");
    let n = lazy.file.chunks.len();
    check_layout(&mut lazy.file, &bytes, 0..n);
    let once = format!("{:?}", lazy.file);
    check_layout(&mut lazy.file, &bytes, 0..n + 5);
    assert_eq!(format!("{:?}", lazy.file), once, "a second check (and a range past the end) changes nothing");
    assert_eq!(write(&lazy.file, Flavour::Ascii).expect("write").bytes, bytes, "written back as it was");
}

#[test]
fn a_binary_file_reads_the_same_either_way() {
    let bytes = corpus_file("assimp/dwarf.cob");
    let full = read(&bytes).expect("read");
    let mut lazy = for_conversion(&bytes);
    assert_eq!(format!("{:?}", lazy.file), format!("{:?}", full.file));
    let n = lazy.file.chunks.len();
    check_layout(&mut lazy.file, &bytes, 0..n);
    assert_eq!(format!("{:?}", lazy.file), format!("{:?}", full.file));
}

