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

/// The dwarf with one bit of its first animation channel's key count flipped (the count's top
/// bit, as a bad sector or a bit rot leaves it): the count cannot fit in the chunk, the channel
/// is kept as it is with an `impossible-count` warning, and everything else opens. The place of
/// the count.
pub fn dwarf_with_impossible_count() -> (Vec<u8>, usize) {
    let mut bytes = std::fs::read(assimp().join("dwarf.cob")).expect("the dwarf");
    let chan = cobweb_codec::read(&bytes).expect("the dwarf reads").file.chunks.iter().find(|c| c.header.kind == cobweb_codec::ChunkType(*b"Chan")).expect("a channel").span.offset as usize;
    // After the 20-byte chunk header: the name and the type (each u16 length + bytes), a
    // vertex index for a vertex channel, the u16 flags, then the u16 key count.
    let u16_at = |b: &[u8], at: usize| u16::from_le_bytes([b[at], b[at + 1]]) as usize;
    let name_len = u16_at(&bytes, chan + 20);
    let type_at = chan + 22 + name_len;
    let type_len = u16_at(&bytes, type_at);
    let vertex = if &bytes[type_at + 2..type_at + 2 + type_len] == b"Vertex" { 4 } else { 0 };
    let count_at = type_at + 2 + type_len + vertex + 2;
    bytes[count_at + 1] ^= 0x80;
    (bytes, count_at)
}
