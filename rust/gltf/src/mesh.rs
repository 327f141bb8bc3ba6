//! A PolH → indexed triangle lists, one per material: triangulated faces, normals from each
//! face's facet type, vertices shared where position, UV, normal (and baked-colour source)
//! agree. Winding is reversed and V flipped: trueSpace lists corners clockwise seen from
//! outside (every corpus mesh has a negative signed volume as listed) with V up from the
//! bottom, glTF wants counter-clockwise fronts and V down from the top.

use cobweb_codec::PolyMesh;

use crate::math::{self, Mat4};
use crate::triangulate::{newell, Outcome, Triangulator};

/// How normals are made for the faces of one material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalMode {
    Faceted,
    Smooth,
    /// Smooth with neighbours whose face normal is within this angle (degrees); crease beyond.
    Auto(f32),
}

/// What the mesh builder needs to know about a face's material.
#[derive(Clone, Copy, Debug)]
pub struct FaceShading {
    pub mode: NormalMode,
    /// Vertices of faces with different classes are never shared (a procedural material's
    /// baked colours must not bleed into its neighbours). 0 = plain.
    pub class: u32,
}

/// One material's triangles.
#[derive(Clone, Debug)]
pub struct Group {
    pub material: u16,
    pub indices: Vec<u32>,
}

#[derive(Clone, Debug, Default)]
pub struct Built {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// Present when the mesh has UVs (or `want_uvs`).
    pub uvs: Option<Vec<[f32; 2]>>,
    /// Source vertex (index into `PolyMesh::vertices`) and class of every output vertex.
    pub source: Vec<u32>,
    pub class: Vec<u32>,
    pub groups: Vec<Group>,
    pub degenerate: usize,
    pub fallback: usize,
    pub bad_corners: usize,
    pub bad_uvs: usize,
    pub orphan_holes: usize,
}

const NONE: u32 = u32::MAX;

/// One face with its holes: entries `first..first + count` of `PolyMesh::faces`.
#[derive(Clone, Copy)]
struct FaceRef {
    first: u32,
    count: u32,
    material: u16,
}

fn corners_of<'a>(mesh: &'a PolyMesh, f: &FaceRef) -> impl Iterator<Item = usize> + 'a {
    let entries = &mesh.faces[f.first as usize..(f.first + f.count) as usize];
    entries.iter().flat_map(|e| e.first_corner as usize..e.first_corner as usize + e.corner_count as usize)
}

/// `shading(material)` tells each face's facet type; `residual` (when the node's matrix had a
/// shear glTF cannot hold) is applied to positions and normals.
pub fn build(mesh: &PolyMesh, shading: &dyn Fn(u16) -> FaceShading, want_uvs: bool, residual: Option<&Mat4>) -> Built {
    let mut built = Built::default();
    let nv = mesh.vertices.len();
    // Faces with their holes; a face whose corners point outside the lists is dropped whole.
    let mut faces: Vec<FaceRef> = Vec::with_capacity(mesh.faces.len());
    for (i, e) in mesh.faces.iter().enumerate() {
        let in_range = (e.first_corner as usize + e.corner_count as usize) <= mesh.corners.len();
        if e.is_hole() {
            match faces.last_mut() {
                Some(f) if f.first + f.count == i as u32 => f.count += 1,
                _ => built.orphan_holes += 1,
            }
        } else {
            faces.push(FaceRef { first: i as u32, count: 1, material: e.material });
        }
        if !in_range {
            // Marks the face for dropping below.
            if let Some(f) = faces.last_mut() {
                f.count = 0;
            }
        }
    }
    let valid = |f: &FaceRef| f.count > 0 && corners_of(mesh, f).all(|c| (mesh.corners[c].vertex as u32 as usize) < nv);

    // Pass 1: triangulate (triangles as corner-slot indices) and face normals.
    let mut tris: Vec<[u32; 3]> = Vec::with_capacity(mesh.faces.len() * 2);
    let mut face_first_tri: Vec<u32> = Vec::with_capacity(faces.len() + 1);
    let mut face_normal: Vec<[f32; 3]> = Vec::with_capacity(faces.len());
    let mut face_ok: Vec<bool> = Vec::with_capacity(faces.len());
    let mut tri = Triangulator::new();
    let mut points: Vec<[f32; 3]> = Vec::new();
    let mut slots: Vec<u32> = Vec::new();
    let mut rings: Vec<usize> = Vec::new();
    let mut local: Vec<[u32; 3]> = Vec::new();
    for f in &faces {
        face_first_tri.push(tris.len() as u32);
        if !valid(f) {
            built.bad_corners += 1;
            face_normal.push([0.0; 3]);
            face_ok.push(false);
            continue;
        }
        points.clear();
        slots.clear();
        rings.clear();
        for e in &mesh.faces[f.first as usize..(f.first + f.count) as usize] {
            rings.push(e.corner_count as usize);
            for c in e.first_corner as usize..e.first_corner as usize + e.corner_count as usize {
                points.push(mesh.vertices[mesh.corners[c].vertex as usize]);
                slots.push(c as u32);
            }
        }
        local.clear();
        let outcome = tri.face(&points, &rings, &mut local);
        match outcome {
            Outcome::Degenerate => built.degenerate += 1,
            Outcome::Fallback => built.fallback += 1,
            Outcome::Triangulated => {}
        }
        // Listed clockwise seen from outside, so the right-hand-rule normal points inwards.
        let n = newell(&points[..rings[0]]);
        face_normal.push([-n[0] as f32, -n[1] as f32, -n[2] as f32]);
        face_ok.push(outcome != Outcome::Degenerate && !local.is_empty());
        tris.extend(local.iter().map(|t| [slots[t[0] as usize], slots[t[1] as usize], slots[t[2] as usize]]));
    }
    face_first_tri.push(tris.len() as u32);

    // Vertex → incident faces, as one flat list (no allocation per vertex).
    let mut start = vec![0u32; nv + 1];
    for (fi, f) in faces.iter().enumerate() {
        if face_ok[fi] {
            for c in corners_of(mesh, f) {
                start[mesh.corners[c].vertex as usize + 1] += 1;
            }
        }
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut incident = vec![0u32; start[nv] as usize];
    for (fi, f) in faces.iter().enumerate() {
        if face_ok[fi] {
            for c in corners_of(mesh, f) {
                let v = mesh.corners[c].vertex as usize;
                incident[fill[v] as usize] = fi as u32;
                fill[v] += 1;
            }
        }
    }
    drop(fill);
    let unit: Vec<[f32; 3]> = face_normal.iter().map(|n| normalized(*n).unwrap_or([0.0, 0.0, 1.0])).collect();
    let modes: Vec<FaceShading> = faces.iter().map(|f| shading(f.material)).collect();
    let min_cos: Vec<f32> = modes
        .iter()
        .map(|m| match m.mode {
            NormalMode::Auto(deg) => (deg.clamp(0.0, 180.0) as f64).to_radians().cos() as f32 - 1e-6,
            _ => -2.0,
        })
        .collect();

    // Pass 2: output vertices, shared through a chain per source vertex.
    let inverse = residual.and_then(math::inverse);
    let has_uvs = want_uvs || !mesh.uvs.is_empty();
    let mut head = vec![NONE; nv];
    let mut next: Vec<u32> = Vec::with_capacity(nv + nv / 4);
    let mut key_uv: Vec<i32> = Vec::with_capacity(nv + nv / 4);
    let mut corner_out = vec![NONE; mesh.corners.len()];
    let mut uvs_out: Vec<[f32; 2]> = Vec::new();
    let mut group_of: Vec<(u16, usize)> = Vec::new();
    for (fi, f) in faces.iter().enumerate() {
        if !face_ok[fi] {
            continue;
        }
        let shade = modes[fi];
        for c in corners_of(mesh, f) {
            let corner = mesh.corners[c];
            let v = corner.vertex as usize;
            let normal = match shade.mode {
                NormalMode::Faceted => unit[fi],
                NormalMode::Smooth | NormalMode::Auto(_) => {
                    smooth(&incident[start[v] as usize..start[v + 1] as usize], &face_normal, &unit, &modes, unit[fi], min_cos[fi])
                }
            };
            let mut o = head[v];
            while o != NONE {
                let i = o as usize;
                if key_uv[i] == corner.uv && built.normals[i] == normal && built.class[i] == shade.class {
                    break;
                }
                o = next[i];
            }
            if o == NONE {
                o = built.positions.len() as u32;
                next.push(head[v]);
                head[v] = o;
                key_uv.push(corner.uv);
                built.positions.push(mesh.vertices[v]);
                built.normals.push(normal);
                built.source.push(v as u32);
                built.class.push(shade.class);
                if has_uvs {
                    let uv = match mesh.uvs.get(corner.uv as u32 as usize) {
                        Some(uv) if uv[0].is_finite() && uv[1].is_finite() => *uv,
                        _ => {
                            built.bad_uvs += 1;
                            [0.0, 0.0]
                        }
                    };
                    uvs_out.push([uv[0], 1.0 - uv[1]]);
                }
            }
            corner_out[c] = o;
        }
        let g = match group_of.iter().find(|(m, _)| *m == f.material) {
            Some(&(_, g)) => g,
            None => {
                group_of.push((f.material, built.groups.len()));
                built.groups.push(Group { material: f.material, indices: Vec::new() });
                built.groups.len() - 1
            }
        };
        let indices = &mut built.groups[g].indices;
        for t in &tris[face_first_tri[fi] as usize..face_first_tri[fi + 1] as usize] {
            indices.extend_from_slice(&[corner_out[t[0] as usize], corner_out[t[2] as usize], corner_out[t[1] as usize]]);
        }
    }
    built.groups.sort_by_key(|g| g.material);
    if has_uvs {
        built.uvs = Some(uvs_out);
    }
    if let (Some(m), Some(inv)) = (residual, inverse) {
        for p in &mut built.positions {
            *p = math::apply_point(m, *p);
        }
        for n in &mut built.normals {
            *n = math::apply_normal(&inv, *n);
        }
    }
    built
}

fn normalized(n: [f32; 3]) -> Option<[f32; 3]> {
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (l.is_finite() && l > 0.0).then(|| [n[0] / l, n[1] / l, n[2] / l])
}

/// Area-weighted mean of the incident faces' normals that are not faceted and lie within the
/// crease angle (cosine `min_cos`) of this face's own normal.
fn smooth(incident: &[u32], area: &[[f32; 3]], unit: &[[f32; 3]], modes: &[FaceShading], own: [f32; 3], min_cos: f32) -> [f32; 3] {
    let mut sum = [0.0f32; 3];
    for &g in incident {
        let g = g as usize;
        if modes[g].mode == NormalMode::Faceted {
            continue;
        }
        let u = unit[g];
        if u[0] * own[0] + u[1] * own[1] + u[2] * own[2] >= min_cos {
            let a = area[g];
            sum = [sum[0] + a[0], sum[1] + a[1], sum[2] + a[2]];
        }
    }
    normalized(sum).unwrap_or(own)
}

#[cfg(test)]
#[path = "mesh_tests.rs"]
mod tests;
