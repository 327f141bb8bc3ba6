//! Shared by the integration tests: where the real files are.
#![allow(dead_code)]

use std::path::PathBuf;

pub mod edits;
pub mod ts5;

/// `<repo>/../shared/corpus`, or `$COBWEB_CORPUS`. A missing corpus fails the test.
pub fn corpus() -> PathBuf {
    let dir = std::env::var_os("COBWEB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus")));
    assert!(dir.is_dir(), "the corpus is missing: expected it at {} (set COBWEB_CORPUS)", dir.display());
    dir
}

pub fn corpus_file(name: &str) -> Vec<u8> {
    let path = corpus().join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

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

pub fn chunk(kind: &[u8; 4], major: u16, minor: u16, id: u32, parent: u32, body: Body) -> Chunk {
    Chunk { header: ChunkHeader { kind: ChunkType(*kind), major, minor, id, parent }, span: Span::default(), body, original: None }
}

pub fn end() -> Chunk {
    chunk(b"END ", 1, 0, 0, 0, Body::End)
}

pub fn file(chunks: Vec<Chunk>) -> File {
    File { flavour: Flavour::Binary, chunks, extras: Default::default() }
}

pub const IDENTITY: Transform = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

pub fn node(name: &str, dupecount: i16) -> NodePrefix {
    NodePrefix {
        name: Name { text: name.into(), dupecount },
        axes: LocalAxes { center: [0.5, 0.0, 0.0], x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] },
        transform: [[2.0, 0.0, 0.0, 1.0], [0.0, 2.0, 0.0, 2.0], [0.0, 0.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0]],
    }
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
