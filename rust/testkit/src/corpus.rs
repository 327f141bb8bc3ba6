//! The corpus: `<repo>/../shared/corpus`, or `$COBWEB_CORPUS`.

use std::path::PathBuf;

/// The corpus folder. Panics (failing the test) when it is missing.
pub fn corpus() -> PathBuf {
    let dir = std::env::var_os("COBWEB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus")));
    assert!(dir.join("assimp").join("dwarf.cob").is_file(), "the corpus is missing at {} (set COBWEB_CORPUS)", dir.display());
    dir
}

/// `corpus/assimp`, where the trueSpace files assimp's test suite ships are.
pub fn assimp() -> PathBuf {
    corpus().join("assimp")
}

/// The bytes of a corpus file, named from the corpus folder (`assimp/dwarf.cob`).
pub fn corpus_file(name: &str) -> Vec<u8> {
    let path = corpus().join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// A file of `corpus/assimp` (`dwarf.cob`), read by the codec; panics naming it when it cannot.
pub fn read_assimp(name: &str) -> cobweb_codec::File {
    let bytes = corpus_file(&format!("assimp/{name}"));
    cobweb_codec::read(&bytes).unwrap_or_else(|e| panic!("{name}: {e}")).file
}

/// The binary files trueSpace wrote, under `assimp/` (the damaged one under history/ excluded).
pub const BINARY: [&str; 4] = ["dwarf.cob", "molecule.cob", "spider_4_3.cob", "spider_6_6.cob"];

/// The ASCII files, under `assimp/`: the binary files' twins and an older molecule.
pub const ASCII: [&str; 5] = [
    "dwarf_ascii.cob",
    "molecule_ascii.cob",
    "spider_4_3_ascii.cob",
    "spider_6_6_ascii.cob",
    "history/molecule_ascii.pre-5819.cob",
];

/// The files trueSpace wrote, under `assimp/`, each binary one beside its ASCII twin.
pub const TRUESPACE: [&str; 8] = [
    "dwarf.cob",
    "dwarf_ascii.cob",
    "molecule.cob",
    "molecule_ascii.cob",
    "spider_4_3.cob",
    "spider_4_3_ascii.cob",
    "spider_6_6.cob",
    "spider_6_6_ascii.cob",
];

/// The damaged copy of the dwarf kept under `assimp/history/` (a text-mode transfer made CR LF
/// into LF in four channels). It opens: those chunks are read to the next real header.
pub const BROKEN: &str = "history/dwarf.broken-pre-a50b94d.cob";

/// The dwarf cut at byte 500,000, inside a channel whose size runs past the end, as a download
/// that stopped leaves it: the 708 chunks before the cut open, with a `truncated` warning.
pub fn truncated_dwarf() -> Vec<u8> {
    let mut bytes = std::fs::read(assimp().join("dwarf.cob")).expect("the dwarf");
    bytes.truncate(500_000);
    bytes
}

/// A binary file the reader refuses: the dwarf cut at byte 600, inside its first chunk (the
/// thumbnail), so that nothing before the cut can be shown.
pub fn unreadable_dwarf() -> Vec<u8> {
    let mut bytes = std::fs::read(assimp().join("dwarf.cob")).expect("the dwarf");
    bytes.truncate(600);
    bytes
}

/// The dwarf with one bit of its mesh's vertex count flipped (the count's top bit, as a bad
/// sector or a bit rot leaves it): the count cannot fit in the chunk, the mesh is kept as it
/// is with an `impossible-count` warning, and everything else opens. The place of the count.
pub fn dwarf_with_impossible_count() -> (Vec<u8>, usize) {
    let mut bytes = std::fs::read(assimp().join("dwarf.cob")).expect("the dwarf");
    let mesh = cobweb_codec::read(&bytes).expect("the dwarf reads").file.chunks.iter().find(|c| c.header.kind == cobweb_codec::ChunkType::POLH).expect("a mesh").span.offset as usize;
    // After the 20-byte chunk header: the name (i16 dupecount, u16 length, the bytes), then the
    // local axes and the transform (24 f32s), then the vertex count.
    let name_len = u16::from_le_bytes([bytes[mesh + 22], bytes[mesh + 23]]) as usize;
    let count_at = mesh + 20 + 4 + name_len + 96;
    bytes[count_at + 3] ^= 0x80;
    (bytes, count_at)
}
