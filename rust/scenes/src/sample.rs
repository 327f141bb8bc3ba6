//! The built-in sample scene the viewer opens with: made here, from the model types, so that it
//! exercises what the corpus lacks (a face with a hole, a procedural marble, a group hierarchy).

use cobweb_codec::model::*;

use crate::chunk;

/// A small scene: a group holding a phong cube, a marble sphere and a metal plate with a hole.
pub fn scene() -> File {
    let mut chunks = Vec::new();
    let group_id = 100;
    chunks.push(chunk(ChunkType::GROU, 0, 1, group_id, 0, Body::Group(Group { node: node("cobweb sample", 0, [0.0; 3]) })));
    chunks.push(chunk(ChunkType::UNIT, 0, 1, group_id + 1, group_id, Body::Unit(Unit { units: 2 })));

    let cube = cube_mesh(node("Cube", 0, [-2.6, 0.0, 1.0]));
    push_object(&mut chunks, 200, group_id, cube, material(0, Shader::Phong, Facet::Faceted, [0.85, 0.18, 0.12]));

    let sphere = sphere_mesh(node("Sphere", 0, [0.0, 0.0, 1.0]), 32, 16);
    let mut marble = material(0, Shader::Phong, Facet::Smooth, [0.9, 0.9, 0.88]);
    marble.is_procedural_chunk = true;
    marble.procedural = Some(Procedural::Marble(Marble {
        reserved: 0,
        stone: [0.93, 0.91, 0.86, 1.0],
        vein: [0.25, 0.22, 0.3, 1.0],
        sharpness: 0.6,
        scale: [1.5, 1.5, 1.5],
        turbulence: 5,
        grain: 1,
        seed: 7,
    }));
    push_object(&mut chunks, 300, group_id, sphere, marble);

    let plate = plate_with_hole(node("Plate", 0, [2.6, 0.0, 1.0]));
    let mut gold = material(0, Shader::Metal, Facet::Faceted, [0.95, 0.72, 0.25]);
    gold.ks = 0.8;
    gold.exp = 0.3;
    push_object(&mut chunks, 400, group_id, plate, gold);

    chunks.push(chunk(ChunkType::END, 1, 0, 0, 0, Body::End));
    File { flavour: Flavour::Binary, chunks, extras: FileExtras::default() }
}

fn push_object(chunks: &mut Vec<Chunk>, id: u32, parent: u32, mesh: PolyMesh, mat: Material) {
    let kind = if mat.is_procedural_chunk { ChunkType::PRTX } else { ChunkType::MAT1 };
    let (major, minor) = if mat.is_procedural_chunk { (0, 1) } else { (0, 8) };
    chunks.push(chunk(ChunkType::POLH, 0, 8, id, parent, Body::PolH(mesh)));
    chunks.push(chunk(kind, major, minor, id + 1, id, Body::Material(mat)));
}

fn node(name: &str, dupecount: i16, at: Vec3) -> NodePrefix {
    let mut transform: Transform = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    for (row, v) in transform.iter_mut().zip(at) {
        row[3] = v;
    }
    NodePrefix {
        name: Name { text: name.to_string(), dupecount },
        axes: LocalAxes { center: at, x: [1.0, 0.0, 0.0], y: [0.0, 1.0, 0.0], z: [0.0, 0.0, 1.0] },
        transform,
    }
}

fn material(number: u16, shader: Shader, facet: Facet, color: Vec3) -> Material {
    Material::plain(number, shader, facet, color)
}

/// Builds a mesh from polygons given counter-clockwise seen from outside (UV index = vertex
/// index). trueSpace lists corners the other way round (the corpus spheres do), so they are
/// reversed here.
fn mesh(node: NodePrefix, vertices: Vec<Vec3>, uvs: Vec<Vec2>, polygons: &[(bool, Vec<i32>)]) -> PolyMesh {
    let mut faces = Vec::new();
    let mut corners = Vec::new();
    for (hole, verts) in polygons {
        faces.push(FaceEntry {
            flags: if *hole { FaceEntry::HOLE } else { 0 },
            material: 0,
            first_corner: corners.len() as u32,
            corner_count: verts.len() as u16,
        });
        corners.extend(verts.iter().rev().map(|&v| Corner { vertex: v, uv: v }));
    }
    PolyMesh { node, vertices, uvs, faces, corners, draw_flags: Some(0), radiosity_quality: None }
}

fn cube_mesh(node: NodePrefix) -> PolyMesh {
    let v: Vec<Vec3> = (0..8).map(|i| [if i & 1 == 0 { -0.9 } else { 0.9 }, if i & 2 == 0 { -0.9 } else { 0.9 }, if i & 4 == 0 { -0.9 } else { 0.9 }]).collect();
    let uv: Vec<Vec2> = (0..8).map(|i| [(i & 1) as f32, ((i >> 1) & 1) as f32]).collect();
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    let polys: Vec<(bool, Vec<i32>)> = quads.iter().map(|q| (false, q.to_vec())).collect();
    mesh(node, v, uv, &polys)
}

fn sphere_mesh(node: NodePrefix, segments: i32, rings: i32) -> PolyMesh {
    let mut v = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
    let mut uv = vec![[0.5, 1.0], [0.5, 0.0]];
    for r in 1..rings {
        let theta = std::f32::consts::PI * r as f32 / rings as f32;
        for s in 0..segments {
            let phi = std::f32::consts::TAU * s as f32 / segments as f32;
            v.push([theta.sin() * phi.cos(), theta.sin() * phi.sin(), theta.cos()]);
            uv.push([s as f32 / segments as f32, 1.0 - r as f32 / rings as f32]);
        }
    }
    let at = |r: i32, s: i32| 2 + (r - 1) * segments + s.rem_euclid(segments);
    let mut polys = Vec::new();
    for s in 0..segments {
        polys.push((false, vec![0, at(1, s), at(1, s + 1)]));
        polys.push((false, vec![1, at(rings - 1, s + 1), at(rings - 1, s)]));
        for r in 1..rings - 1 {
            polys.push((false, vec![at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)]));
        }
    }
    mesh(node, v, uv, &polys)
}

/// A square plate with a square hole: top and bottom faces each carry a `Hole` entry, and four
/// inner walls plus four outer walls close it, as trueSpace keeps flat solids two-sided.
fn plate_with_hole(node: NodePrefix) -> PolyMesh {
    let (o, i, t) = (1.0, 0.45, 0.12);
    let square = |s: f32, z: f32| [[-s, -s, z], [s, -s, z], [s, s, z], [-s, s, z]];
    let mut v = Vec::new();
    v.extend(square(o, t));
    v.extend(square(i, t));
    v.extend(square(o, -t));
    v.extend(square(i, -t));
    let uv: Vec<Vec2> = v.iter().map(|p| [(p[0] + o) / (2.0 * o), (p[1] + o) / (2.0 * o)]).collect();
    let mut polys = vec![
        (false, vec![0, 1, 2, 3]),
        (true, vec![7, 6, 5, 4]),
        (false, vec![11, 10, 9, 8]),
        (true, vec![12, 13, 14, 15]),
    ];
    for k in 0..4 {
        let n = (k + 1) % 4;
        polys.push((false, vec![8 + k, 8 + n, n, k]));
        polys.push((false, vec![4 + k, 4 + n, 12 + n, 12 + k]));
    }
    mesh(node, v, uv, &polys)
}
