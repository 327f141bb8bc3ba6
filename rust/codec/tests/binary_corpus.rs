//! Every real binary file: read it, write it back, get the same bytes; and the chunk lists.

use crate::common;

use cobweb_codec::{binary, Body, ChunkType, Flavour};
use common::{corpus_file, BINARY_FILES};

#[test]
fn every_binary_corpus_file_writes_back_byte_identical() {
    for name in BINARY_FILES {
        let bytes = corpus_file(name);
        let decoded = binary::read(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        let written = binary::write(&decoded.file).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(written.warnings.is_empty(), "{name}: {:?}", written.warnings);
        assert_eq!(written.bytes.len(), bytes.len(), "{name}: length");
        assert!(written.bytes == bytes, "{name}: bytes differ");
    }
}

#[test]
fn every_chunk_of_the_binary_corpus_is_decoded_with_its_type() {
    for name in BINARY_FILES {
        let decoded = binary::read(&corpus_file(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(decoded.warnings.is_empty(), "{name}: {:?}", decoded.warnings);
        for c in &decoded.file.chunks {
            assert!(!matches!(c.body, Body::Raw(_)), "{name}: {} at {} kept raw", c.header.kind, c.span.offset);
        }
        assert_eq!(decoded.file.flavour, Flavour::Binary);
        assert_eq!(decoded.file.chunks.last().map(|c| c.header.kind), Some(ChunkType::END));
    }
}

fn counts(name: &str) -> Vec<(String, usize)> {
    let decoded = cobweb_codec::read(&corpus_file(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut map = std::collections::BTreeMap::new();
    for c in &decoded.file.chunks {
        *map.entry(c.header.kind.display()).or_insert(0) += 1;
    }
    map.into_iter().collect()
}

fn list(pairs: &[(&str, usize)]) -> Vec<(String, usize)> {
    pairs.iter().map(|(k, n)| (k.to_string(), *n)).collect()
}

#[test]
fn binary_corpus_files_have_the_known_chunk_counts() {
    assert_eq!(
        counts("assimp/dwarf.cob"),
        list(&[("BitM", 1), ("Chan", 1481), ("END ", 1), ("Grou", 1), ("Mat1", 2), ("OLay", 6), ("ObRQ", 1), ("PolH", 1), ("ShBx", 2), ("Unit", 2)])
    );
    assert_eq!(
        counts("assimp/molecule.cob"),
        list(&[("BitM", 1), ("END ", 1), ("Grou", 1), ("Mat1", 4), ("OLay", 16), ("ObRQ", 4), ("PhAn", 1), ("PolH", 4), ("ShBx", 4), ("Unit", 5)])
    );
    assert_eq!(
        counts("assimp/spider_4_3.cob"),
        list(&[("BitM", 1), ("END ", 1), ("Mat1", 4), ("OLay", 6), ("ObRQ", 1), ("PolH", 1), ("RSOb", 1), ("ShBx", 4), ("Unit", 1)])
    );
    assert_eq!(
        counts("assimp/spider_6_6.cob"),
        list(&[("BitM", 1), ("END ", 1), ("Mat1", 4), ("OLay", 6), ("ObRQ", 1), ("PolH", 1), ("ShBx", 4), ("Unit", 1)])
    );
}

#[test]
fn molecule_ascii_and_binary_list_the_same_chunk_types_in_the_same_order() {
    let types = |name: &str| -> Vec<String> {
        let decoded = cobweb_codec::read(&corpus_file(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        decoded.file.chunks.iter().map(|c| c.header.kind.display()).collect()
    };
    assert_eq!(types("assimp/molecule.cob"), types("assimp/molecule_ascii.cob"));
}

#[test]
fn truespace_7_materials_keep_kd_and_truespace_6_ones_do_not() {
    let kd = |name: &str| -> Vec<Option<f32>> {
        let decoded = binary::read(&corpus_file(name)).unwrap();
        decoded.file.chunks.iter().filter_map(|c| match &c.body { Body::Material(m) => Some(m.kd), _ => None }).collect()
    };
    assert!(kd("assimp/spider_4_3.cob").iter().all(|k| k.is_some()));
    assert!(kd("assimp/dwarf.cob").iter().all(|k| k.is_none()));
    let decoded = binary::read(&corpus_file("assimp/dwarf.cob")).unwrap();
    let paths: Vec<String> = decoded
        .file
        .chunks
        .iter()
        .filter_map(|c| match &c.body { Body::Material(m) => m.texture.as_ref().map(|t| String::from_utf8_lossy(&t.path).into_owned()), _ => None })
        .collect();
    assert_eq!(paths, ["dwarf.jpg", "axe.jpg"]);
}

#[test]
fn a_binary_file_whose_lf_bytes_a_text_mode_transfer_made_cr_lf_reads_as_it_was_with_a_warning() {
    // FTP's ASCII mode on a binary file: every 0x0A byte became 0x0D 0x0A. Before, the read
    // stopped at byte 32 with an error naming the damage.
    for name in BINARY_FILES {
        let bytes = corpus_file(name);
        let mut damaged = Vec::new();
        for &b in &bytes {
            if b == b'\n' {
                damaged.push(b'\r');
            }
            damaged.push(b);
        }
        let read = cobweb_codec::read(&damaged).unwrap_or_else(|e| panic!("{name}: {e}"));
        let clean = cobweb_codec::read(&bytes).expect("the file itself");
        assert_eq!(read.file, clean.file, "{name}");
        assert_eq!(read.repaired.as_deref(), Some(&bytes[..]), "{name}: the repaired bytes are the file's own");
        assert_eq!(read.warnings[0].code, cobweb_codec::WarningCode::Crlf, "{name}: {:?}", read.warnings);
        assert_eq!(read.warnings.len(), clean.warnings.len() + 1, "{name}: {:?}", read.warnings);
        assert!(clean.repaired.is_none());
    }
}
