//! Shared by the codec's integration tests: the file lists and fixtures of this suite; the
//! corpus locator and the builders all suites use are cobweb-testkit's.
#![allow(dead_code)]

pub mod edits;
pub mod ts5;

#[allow(unused_imports)]
pub use cobweb_testkit::{chunk, corpus, corpus_file, end, file, node, IDENTITY};

/// The binary files of the corpus (the damaged one under history/ excluded).
pub const BINARY_FILES: &[&str] =
    &["assimp/dwarf.cob", "assimp/molecule.cob", "assimp/spider_4_3.cob", "assimp/spider_6_6.cob"];

pub const ASCII_FILES: &[&str] = &[
    "assimp/dwarf_ascii.cob",
    "assimp/molecule_ascii.cob",
    "assimp/spider_4_3_ascii.cob",
    "assimp/spider_6_6_ascii.cob",
    "assimp/history/molecule_ascii.pre-5819.cob",
];

use cobweb_codec::*;

/// The dwarf (ASCII) with the 1,475 channels after its first four left out: its thumbnail, mesh,
/// textured materials and shaders, and channels of each key form, in a file that reads in
/// milliseconds (the whole dwarf holds 40,000 key lines).
pub fn dwarf_with_four_channels() -> Vec<u8> {
    let dwarf = corpus_file("assimp/dwarf_ascii.cob");
    let headers: Vec<usize> = (0..dwarf.len() - 5).filter(|&i| dwarf[i] == b'\n' && dwarf[i + 5..].starts_with(b" V0.")).map(|i| i + 1).collect();
    let chan: Vec<usize> = headers.iter().copied().filter(|&h| dwarf[h..].starts_with(b"Chan ")).collect();
    let after = headers.iter().copied().find(|&h| h > chan[4] && !dwarf[h..].starts_with(b"Chan ")).expect("a chunk after the channels");
    [&dwarf[..chan[4]], &dwarf[after..]].concat()
}

/// A square face with a square hole in it: entry 0 is the face, entry 1 the hole.
pub fn square_with_hole(minor: u16) -> PolyMesh {
    let (draw_flags, radiosity_quality) = match minor {
        5 | 8 => (Some(0x40), None),
        6 | 7 => (Some(0x40), Some(3)),
        _ => (None, None),
    };
    let vertices = vec![
        [-2.0, -2.0, 0.0], [2.0, -2.0, 0.0], [2.0, 2.0, 0.0], [-2.0, 2.0, 0.0],
        [-1.0, -1.0, 0.0], [-1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [1.0, -1.0, 0.0],
    ];
    let corners = (0..8).map(|i| Corner { vertex: i, uv: i % 4 }).collect();
    PolyMesh {
        node: node("Plate", 2),
        vertices,
        uvs: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        faces: vec![
            FaceEntry { flags: FaceEntry::BACKCULL, material: 1, first_corner: 0, corner_count: 4 },
            FaceEntry { flags: FaceEntry::HOLE, material: 0, first_corner: 4, corner_count: 4 },
        ],
        corners,
        draw_flags,
        radiosity_quality,
    }
}

pub fn material(number: u16) -> Material {
    Material {
        is_procedural_chunk: false,
        number,
        shader: Shader::Phong,
        facet: Facet::Auto,
        auto_angle: 40,
        color: [0.8, 0.6, 0.4],
        alpha: 1.0,
        ka: 0.1,
        ks: 0.5,
        exp: 0.3,
        ior: 1.5,
        kd: None,
        environment: None,
        texture: None,
        procedural: None,
        bump: None,
    }
}

pub fn write_binary(f: &File) -> Vec<u8> {
    let w = binary::write(f).unwrap_or_else(|e| panic!("write: {e}"));
    assert!(w.warnings.is_empty(), "{:?}", w.warnings);
    w.bytes
}

/// Writes, reads back, and checks the model survived and the bytes are stable.
pub fn round_trip(f: &File) -> Decoded {
    let bytes = write_binary(f);
    let back = binary::read(&bytes).unwrap_or_else(|e| panic!("read back: {e}"));
    assert!(back.warnings.is_empty(), "{:?}", back.warnings);
    assert_eq!(&back.file, f);
    assert_eq!(write_binary(&back.file), bytes);
    back
}

/// A 1000-byte PolH V0.08 body named `Huge` whose vertex count (right after the node prefix, at
/// byte 104) claims 2^31: what a reader must refuse before allocating.
pub fn huge_polh_body() -> Vec<u8> {
    let mut body = Vec::new();
    body.extend_from_slice(&0i16.to_le_bytes());
    body.extend_from_slice(&4u16.to_le_bytes());
    body.extend_from_slice(b"Huge");
    body.extend_from_slice(&[0u8; 96]);
    body.extend_from_slice(&(1u32 << 31).to_le_bytes());
    body.resize(1000, 0);
    body
}
