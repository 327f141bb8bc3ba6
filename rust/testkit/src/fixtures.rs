//! Builders of small models: a chunk, END, a file, a node prefix.

use cobweb_codec::*;

pub const IDENTITY: Transform = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

pub fn chunk(kind: &[u8; 4], major: u16, minor: u16, id: u32, parent: u32, body: Body) -> Chunk {
    Chunk { header: ChunkHeader { kind: ChunkType(*kind), major, minor, id, parent }, span: Span::default(), body, original: None }
}

pub fn end() -> Chunk {
    chunk(b"END ", 1, 0, 0, 0, Body::End)
}

/// A binary-flavoured file of these chunks.
pub fn file(chunks: Vec<Chunk>) -> File {
    File { flavour: Flavour::Binary, chunks, extras: Default::default() }
}

/// A named node off the origin, scaled by 2, so that a test sees the transform was carried.
pub fn node(name: &str, dupecount: i16) -> NodePrefix {
    NodePrefix {
        name: Name { text: name.into(), dupecount },
        axes: LocalAxes { center: [0.5, 0.0, 0.0], x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] },
        transform: [[2.0, 0.0, 0.0, 1.0], [0.0, 2.0, 0.0, 2.0], [0.0, 0.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0]],
    }
}
