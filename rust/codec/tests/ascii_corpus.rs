//! The ASCII reader and writer on every ASCII file of the real corpus.

use cobweb_codec::{read, write, Body, Chunk, ChunkType, Flavour, LineBreaks};
use std::path::PathBuf;

fn corpus() -> PathBuf {
    match std::env::var_os("COBWEB_CORPUS") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus")),
    }
}

fn load(rel: &str) -> Vec<u8> {
    let p = corpus().join(rel);
    std::fs::read(&p).unwrap_or_else(|e| panic!("corpus file {} is missing ({e}); set COBWEB_CORPUS", p.display()))
}

const ASCII_FILES: [&str; 5] = [
    "assimp/dwarf_ascii.cob",
    "assimp/molecule_ascii.cob",
    "assimp/spider_4_3_ascii.cob",
    "assimp/spider_6_6_ascii.cob",
    "assimp/history/molecule_ascii.pre-5819.cob",
];

#[test]
fn every_ascii_corpus_file_decodes_every_chunk_to_a_typed_body() {
    for f in ASCII_FILES {
        let d = read(&load(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert_eq!(d.file.flavour, Flavour::Ascii);
        for c in &d.file.chunks {
            assert!(!matches!(c.body, Body::Raw(_)), "{f}: chunk {} id {} stayed raw: {:?}", c.header.kind, c.header.id, d.warnings);
        }
        let bad: Vec<_> = d.warnings.iter().filter(|w| w.code != "stale-size").collect();
        assert!(bad.is_empty(), "{f}: unexpected warnings {bad:?}");
        assert!(matches!(d.file.chunks.last().map(|c| &c.body), Some(Body::End)), "{f}: last chunk is not END");
    }
}

#[test]
fn hand_edited_molecule_gets_stale_size_warnings_for_exactly_its_three_edited_materials() {
    let d = read(&load("assimp/molecule_ascii.cob")).unwrap();
    let stale: Vec<u32> = d.warnings.iter().filter(|w| w.code == "stale-size").map(|w| w.place.chunk.unwrap().1).collect();
    assert_eq!(stale, vec![497131204, 497168220, 497153380]);
    assert!(d.warnings.iter().all(|w| w.place.line > 0));
    let pristine = read(&load("assimp/history/molecule_ascii.pre-5819.cob")).unwrap();
    assert!(pristine.warnings.is_empty(), "{:?}", pristine.warnings);
}

#[test]
fn ascii_file_to_model_to_ascii_to_model_is_equal() {
    for f in ASCII_FILES {
        let read_first = read(&load(f)).unwrap();
        let first = read_first.file;
        let text = write(&first, Flavour::Ascii).unwrap();
        assert!(text.warnings.is_empty(), "{f}: {:?}", text.warnings);
        let second = read(&text.bytes).unwrap_or_else(|e| panic!("{f}: rewritten file does not read: {e}"));
        // What the file had (the hand-edited molecule's stale sizes) it has again, nothing more.
        let codes = |w: &[cobweb_codec::Warning]| w.iter().map(|w| (w.code, w.place.chunk)).collect::<Vec<_>>();
        assert_eq!(codes(&second.warnings), codes(&read_first.warnings), "{f}: rewritten file warns {:?}", second.warnings);
        assert_eq!(first, second.file, "{f}");
        // Our own output is a fixed point: writing it again gives the same bytes.
        assert_eq!(write(&second.file, Flavour::Ascii).unwrap().bytes, text.bytes, "{f}");
    }
}

#[test]
fn written_ascii_looks_like_truespace_output() {
    let d = read(&load("assimp/spider_6_6_ascii.cob")).unwrap();
    let out = write(&d.file, Flavour::Ascii).unwrap().bytes;
    let text = String::from_utf8_lossy(&out);
    assert!(text.starts_with("Caligari V00.01ALH             \nBitM V0.01 Id 0 Parent 0 Size 00011380\nThumbNailHdrSize 40\n"));
    assert!(text.contains("\nMat1 V0.08 Id 211570668 Parent 211536116 Size 00000102\nmat# 1\nshader: phong  facet: auto40\nrgb 0.8,0.8,0.8\nalpha 1  ka 0.25  ks 0.4  exp 0.1  ior 1  kd 0.6\n"));
    assert!(text.contains("colour: color (204, 204, 204)\nFlags: 3\n"));
    assert!(text.ends_with("\nEND  V1.00 Id 0 Parent 0 Size        0"));
}

#[test]
fn dwarf_channels_keep_their_kinds_and_key_counts() {
    let d = read(&load("assimp/dwarf_ascii.cob")).unwrap();
    let chans: Vec<_> = d.file.chunks.iter().filter_map(|c| if let Body::Channel(ch) = &c.body { Some(ch) } else { None }).collect();
    assert_eq!(chans.len(), 1481);
    let vertex = chans.iter().filter(|c| c.vertex.is_some()).count();
    assert_eq!(vertex, 1479);
    assert_eq!(chans[0].keys.len(), 23);
    assert_eq!(chans[0].keys[0].value, [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn every_ascii_corpus_file_converted_to_crlf_reads_to_the_same_model() {
    for f in ASCII_FILES {
        let lf = read(&load(f)).unwrap().file;
        let crlf: Vec<u8> = load(f).iter().flat_map(|&b| if b == b'\n' { vec![b'\r', b'\n'] } else { vec![b] }).collect();
        let d = read(&crlf).unwrap_or_else(|e| panic!("{f} as CRLF: {e}"));
        assert!(d.warnings.iter().any(|w| w.code == "crlf"), "{f}");
        // Text kept as written (the hand-edited molecule's materials) keeps its CRs too.
        assert_eq!(d.file.chunks.len(), lf.chunks.len(), "{f}");
        for (a, b) in d.file.chunks.iter().zip(&lf.chunks) {
            assert_eq!((a.header, &a.body, a.original.is_some()), (b.header, &b.body, b.original.is_some()), "{f}");
        }
        assert_eq!(d.file.extras.after_end, lf.extras.after_end, "{f}");
        // The line breaks are kept, so that the copy is written back as CRLF, byte for byte.
        assert_eq!(d.file.extras.line_breaks, LineBreaks::Crlf { sizes_count_cr: false }, "{f}");
        assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == crlf, "{f}: the CRLF copy is not written back byte for byte");
    }
}

#[test]
fn every_ascii_corpus_file_with_cr_line_breaks_reads_to_the_same_model_and_goes_back_byte_for_byte() {
    // Classic Mac OS's text conversion: every line break a lone `\r` (refused at the header
    // before). The file reads as its LF self, says so, and keeps its breaks for the way back.
    for f in ASCII_FILES {
        let lf_bytes = load(f);
        let lf = read(&lf_bytes).unwrap().file;
        let cr: Vec<u8> = lf_bytes.iter().map(|&b| if b == b'\n' { b'\r' } else { b }).collect();
        let d = read(&cr).unwrap_or_else(|e| panic!("{f} with CR line breaks: {e}"));
        assert!(d.warnings.iter().any(|w| w.code == "cr-line-breaks"), "{f}");
        assert_eq!(d.repaired.as_deref(), Some(&lf_bytes[..]), "{f}: read from its LF form");
        assert_eq!(d.file.chunks.len(), lf.chunks.len(), "{f}");
        for (a, b) in d.file.chunks.iter().zip(&lf.chunks) {
            assert_eq!((a.header, &a.body, a.original.is_some()), (b.header, &b.body, b.original.is_some()), "{f}");
        }
        assert_eq!(d.file.extras.line_breaks, LineBreaks::Cr, "{f}");
        assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == cr, "{f}: the CR copy is not written back byte for byte");
        assert!(write(&d.file, Flavour::Binary).unwrap().bytes == write(&lf, Flavour::Binary).unwrap().bytes, "{f}: its binary form is the LF file's");
    }
    // A file with both (a CR inside a line of an LF file) is not one of these.
    let mut mixed = load("assimp/spider_4_3_ascii.cob");
    mixed[31] = b'\r';
    assert!(read(&mixed).is_err() || read(&mixed).unwrap().file.extras.line_breaks != LineBreaks::Cr);
}

#[test]
fn truespaces_own_ascii_files_are_rewritten_byte_for_byte() {
    // Numbers go out as trueSpace prints them (%g, %f for vertices) wherever that is exact.
    for f in ["assimp/dwarf_ascii.cob", "assimp/spider_4_3_ascii.cob", "assimp/spider_6_6_ascii.cob", "assimp/history/molecule_ascii.pre-5819.cob"] {
        let original = load(f);
        let out = write(&read(&original).unwrap().file, Flavour::Ascii).unwrap().bytes;
        assert!(out == original, "{f}: rewritten file differs");
    }
    // The hand-edited molecule too: where a person typed `rgb 1.0,1.0,1.0` (and left the size
    // stale), the material's text is kept as written; a conversion says what it normalises.
    let original = load("assimp/molecule_ascii.cob");
    let d = read(&original).unwrap();
    assert!(write(&d.file, Flavour::Ascii).unwrap().bytes == original, "the hand-edited molecule is not written back byte for byte");
    let kept: Vec<&Chunk> = d.file.chunks.iter().filter(|c| c.original.is_some()).collect();
    assert_eq!(kept.len(), 3);
    assert!(kept.iter().all(|c| c.header.kind == ChunkType::MAT1 && matches!(&c.body, Body::Material(m) if m.color == [1.0; 3])));
    let bin = write(&d.file, Flavour::Binary).unwrap();
    assert_eq!(bin.warnings.iter().filter(|w| w.code == "normalised-chunk").count(), 3, "{:?}", bin.warnings);
}
