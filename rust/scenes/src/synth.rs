//! A generated UV sphere in the style of a trueSpace 6 object (PolH V0.08, Unit, Mat1 V0.08,
//! END): the benchmark's input, big enough to measure (700 x 700 gives about 28 MB binary).

use cobweb_codec::model::*;

use crate::chunk;

const POLH_ID: u32 = 1;

const IDENTITY: Transform = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// A unit sphere around the origin, Z up: `segments` around, `rings` from pole to pole
/// (`segments * rings` faces: quads, and a fan of triangles at each pole). Faces wind
/// clockwise seen from outside, as every real trueSpace file in the corpus does.
pub fn uv_sphere(segments: u32, rings: u32) -> File {
    let segments = segments.max(3);
    let rings = rings.max(2);
    let (s_n, r_n) = (segments as usize, rings as usize);
    let mut vertices = Vec::with_capacity(2 + (r_n - 1) * s_n);
    vertices.push([0.0, 0.0, 1.0]);
    for k in 1..rings {
        let theta = std::f64::consts::PI * f64::from(k) / f64::from(rings);
        let (r, z) = (theta.sin(), theta.cos());
        for s in 0..segments {
            let phi = std::f64::consts::TAU * f64::from(s) / f64::from(segments);
            vertices.push([(r * phi.cos()) as f32, (r * phi.sin()) as f32, z as f32]);
        }
    }
    vertices.push([0.0, 0.0, -1.0]);
    let bottom = (vertices.len() - 1) as i32;
    let mut uvs = Vec::with_capacity((s_n + 1) * (r_n + 1));
    for k in 0..=rings {
        for s in 0..=segments {
            uvs.push([s as f32 / segments as f32, 1.0 - k as f32 / rings as f32]);
        }
    }
    let vert = |k: u32, s: u32| -> i32 {
        match k {
            0 => 0,
            k if k == rings => bottom,
            k => (1 + (k - 1) * segments + s % segments) as i32,
        }
    };
    let uv = |k: u32, s: u32| (k * (segments + 1) + s) as i32;
    let c = |k: u32, s: u32| Corner { vertex: vert(k, s), uv: uv(k, s) };
    let mut faces = Vec::with_capacity(s_n * r_n);
    let mut corners = Vec::with_capacity(s_n * r_n * 4);
    let mut face = |corners: &mut Vec<Corner>, cs: &[Corner]| {
        faces.push(FaceEntry { flags: 0, material: 0, first_corner: corners.len() as u32, corner_count: cs.len() as u16 });
        corners.extend_from_slice(cs);
    };
    for k in 0..rings {
        for s in 0..segments {
            if k == 0 {
                face(&mut corners, &[c(0, s), c(1, s + 1), c(1, s)]);
            } else if k == rings - 1 {
                face(&mut corners, &[c(k, s), c(k, s + 1), c(rings, s)]);
            } else {
                face(&mut corners, &[c(k, s), c(k, s + 1), c(k + 1, s + 1), c(k + 1, s)]);
            }
        }
    }
    let mesh = PolyMesh {
        node: NodePrefix {
            name: Name { text: "Sphere".into(), dupecount: 0 },
            axes: LocalAxes { center: [0.0; 3], x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] },
            transform: IDENTITY,
        },
        vertices,
        uvs,
        faces,
        corners,
        draw_flags: Some(0),
        radiosity_quality: None,
    };
    let material = Material { ks: 0.5, exp: 0.3, ..Material::plain(0, Shader::Phong, Facet::Auto, [0.8, 0.8, 0.8]) };
    File {
        flavour: Flavour::Binary,
        extras: Default::default(),
        chunks: vec![
            chunk(ChunkType::POLH, 0, 8, POLH_ID, 0, Body::PolH(mesh)),
            chunk(ChunkType::UNIT, 0, 1, POLH_ID + 1, POLH_ID, Body::Unit(Unit { units: 2 })),
            chunk(ChunkType::MAT1, 0, 8, POLH_ID + 2, POLH_ID, Body::Material(material)),
            chunk(ChunkType::END, 1, 0, 0, 0, Body::End),
        ],
    }
}
