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

/// A PolH in the layout of version `minor` from face entries `(flags, material, corners as
/// (vertex, uv))`: a hole keeps material 0, and the fields that version lacks stay `None`. The
/// property suites build their meshes through it.
pub fn mesh_of(minor: u16, node: NodePrefix, vertices: Vec<Vec3>, uvs: Vec<Vec2>, entries: Vec<(u8, u16, Vec<(i32, i32)>)>, draw_flags: u32, radiosity_quality: i16) -> PolyMesh {
    let mut faces = Vec::new();
    let mut corners = Vec::new();
    for (flags, material, cs) in entries {
        let hole = flags & FaceEntry::HOLE != 0;
        faces.push(FaceEntry { flags, material: if hole { 0 } else { material }, first_corner: corners.len() as u32, corner_count: cs.len() as u16 });
        corners.extend(cs.into_iter().map(|(vertex, uv)| Corner { vertex, uv }));
    }
    PolyMesh {
        node,
        vertices,
        uvs,
        faces,
        corners,
        draw_flags: (minor >= 5).then_some(draw_flags),
        radiosity_quality: (minor == 6 || minor == 7).then_some(radiosity_quality),
    }
}
