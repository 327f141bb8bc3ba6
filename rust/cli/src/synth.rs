//! `cobweb synth-sphere` (hidden): the benchmark's UV sphere, written by the project's writer.
// TODO: use cobweb_codec::synth::uv_sphere once it lands; this is a stand-in with the same
// shape (trueSpace 6 style: one PolH V0.08 with one Mat1 V0.08).

use cobweb_codec::model::*;

fn chunk(kind: ChunkType, major: u16, minor: u16, id: u32, parent: u32, body: Body) -> Chunk {
    Chunk { header: ChunkHeader { kind, major, minor, id, parent }, span: Span::default(), body }
}

/// A unit sphere of `segments` × `rings` quads (triangles at the poles), with UVs.
pub fn uv_sphere(segments: u32, rings: u32) -> File {
    let segments = segments.max(3) as usize;
    let rings = rings.max(2) as usize;
    let mut vertices = Vec::with_capacity(segments * (rings - 1) + 2);
    vertices.push([0.0, 0.0, 1.0]);
    for ring in 1..rings {
        let theta = std::f32::consts::PI * ring as f32 / rings as f32;
        for seg in 0..segments {
            let phi = 2.0 * std::f32::consts::PI * seg as f32 / segments as f32;
            vertices.push([theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()]);
        }
    }
    vertices.push([0.0, 0.0, -1.0]);
    let south = (vertices.len() - 1) as i32;
    let mut uvs = Vec::with_capacity((segments + 1) * (rings + 1));
    for ring in 0..=rings {
        for seg in 0..=segments {
            uvs.push([seg as f32 / segments as f32, 1.0 - ring as f32 / rings as f32]);
        }
    }
    let vertex = |ring: usize, seg: usize| -> i32 {
        match ring {
            0 => 0,
            r if r == rings => south,
            r => (1 + (r - 1) * segments + seg % segments) as i32,
        }
    };
    let uv = |ring: usize, seg: usize| (ring * (segments + 1) + seg) as i32;
    let mut faces = Vec::with_capacity(segments * rings);
    let mut corners = Vec::with_capacity(segments * rings * 4);
    for ring in 0..rings {
        for seg in 0..segments {
            let mut quad = vec![(ring, seg), (ring + 1, seg), (ring + 1, seg + 1), (ring, seg + 1)];
            if ring == 0 {
                quad.remove(3);
            } else if ring == rings - 1 {
                quad.remove(2);
            }
            let first_corner = corners.len() as u32;
            for (r, s) in &quad {
                corners.push(Corner { vertex: vertex(*r, *s), uv: uv(*r, *s) });
            }
            faces.push(FaceEntry { flags: 0, material: 0, first_corner, corner_count: quad.len() as u16 });
        }
    }
    let identity: Transform = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    let node = NodePrefix {
        name: Name { text: "Sphere".into(), dupecount: 0 },
        axes: LocalAxes { center: [0.0; 3], x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] },
        transform: identity,
    };
    let mesh = PolyMesh { node, vertices, uvs, faces, corners, draw_flags: Some(0), radiosity_quality: None };
    let material = Material {
        is_procedural_chunk: false,
        number: 0,
        shader: Shader::Phong,
        facet: Facet::Auto,
        auto_angle: 32,
        color: [0.8, 0.8, 0.8],
        alpha: 1.0,
        ka: 0.1,
        ks: 0.5,
        exp: 0.3,
        ior: 1.0,
        kd: None,
        environment: None,
        texture: None,
        procedural: None,
        bump: None,
    };
    let chunks = vec![
        chunk(ChunkType::POLH, 0, 8, 1, 0, Body::PolH(mesh)),
        chunk(ChunkType::MAT1, 0, 8, 2, 1, Body::Material(material)),
        chunk(ChunkType::END, 1, 0, 0, 0, Body::End),
    ];
    File { flavour: Flavour::Binary, chunks }
}
