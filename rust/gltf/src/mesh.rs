//! A PolH → indexed triangle lists, one per material: triangulated faces, normals from each
//! face's facet type, vertices shared where position, UV, normal (and baked-colour source)
//! agree. Winding is reversed and V flipped: trueSpace lists corners clockwise seen from
//! outside (every corpus mesh has a negative signed volume as listed) with V up from the
//! bottom, glTF wants counter-clockwise fronts and V down from the top.

use cobweb_codec::batches::in_batches;
use cobweb_codec::{FaceEntry, PolyMesh};

use crate::math::{self, Mat4};
use crate::triangulate::{convex_quad, newell, triangle_has_area, Diagonal, Outcome, Triangulator};

#[path = "mesh_by_source.rs"]
mod by_source;
#[path = "mesh_emit.rs"]
mod emit;
#[path = "mesh_normals.rs"]
mod normals;

/// Fuzzing builds only: meshes of `normals` faces or more sum their normals in halves, and of
/// `pass_two` or more make their triangles in halves (with the `parallel` feature and a second
/// thread), so that small fuzz inputs take the paths big meshes take (see
/// `cobweb_codec::threshold`); 0 keeps a step's usual size.
#[cfg(fuzzing)]
pub fn work_in_halves_from(normals: usize, pass_two: usize) {
    normals::HALVES_AT.lower(normals);
    emit::SPLIT_AT.lower(pass_two);
}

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
    /// Present when asked for.
    pub uvs: Option<Vec<[f32; 2]>>,
    /// Source vertex (index into `PolyMesh::vertices`) and class of every output vertex; empty
    /// when no material of the mesh is baked.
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

/// Every face with its holes. Most meshes (the benchmark sphere, most real ones) have no holes
/// and no face pointing outside the lists: then face `i` is entry `i` and no list is made, which
/// saves 12 bytes a face of fresh memory (in the WASM build a fresh page costs more than the
/// loop that fills it).
enum Faces<'m> {
    Entries(&'m [FaceEntry]),
    Grouped(Vec<FaceRef>),
}

impl Faces<'_> {
    fn len(&self) -> usize {
        match self {
            Faces::Entries(e) => e.len(),
            Faces::Grouped(g) => g.len(),
        }
    }

    #[inline]
    fn get(&self, i: usize) -> FaceRef {
        match self {
            Faces::Entries(e) => FaceRef { first: i as u32, count: 1, material: e[i].material },
            Faces::Grouped(g) => g[i],
        }
    }
}

/// Whether entry `e`'s corners and their vertices lie inside the mesh's lists.
#[inline]
fn in_range(mesh: &PolyMesh, e: &FaceEntry) -> bool {
    let (nc, nv) = (mesh.corners.len(), mesh.vertices.len());
    e.first_corner as usize + e.corner_count as usize <= nc
        && mesh.corners[(e.first_corner as usize).min(nc)..(e.first_corner as usize + e.corner_count as usize).min(nc)].iter().all(|c| (c.vertex as u32 as usize) < nv)
}

/// The mesh's faces with their holes; a face whose corners point outside the lists is dropped
/// whole (counted in `bad_corners`), as is a hole with no face before it (`orphan_holes`).
/// Also the material of every face when they all have the same one and no face list is needed.
fn faces_of<'m>(mesh: &'m PolyMesh, built: &mut Built) -> (Faces<'m>, Option<u16>) {
    // Whether the entries in `range` are all plain faces, and their one material if they share it.
    let check = |range: std::ops::Range<usize>| -> Option<Option<u16>> {
        let first = mesh.faces.get(range.start).map_or(0, |e| e.material);
        let mut same = true;
        let plain = cobweb_codec::batches::try_in_batches(range, |batch| {
            for e in &mesh.faces[batch] {
                if e.is_hole() || !in_range(mesh, e) {
                    return Err(());
                }
                same &= e.material == first;
            }
            Ok(())
        });
        plain.ok().map(|()| same.then_some(first))
    };
    let n = mesh.faces.len();
    let plain = match n >= normals::HALVES_AT.get() {
        true => match normals::both(|| check(0..n / 2), || check(n / 2..n)) {
            (Some(a), Some(b)) => Some(if a.is_some() && a == b { a } else { None }),
            _ => None,
        },
        false => check(0..n),
    };
    if let Some(material) = plain {
        if u32::try_from(n).is_ok() {
            return (Faces::Entries(&mesh.faces), material);
        }
    }
    let mut faces: Vec<FaceRef> = Vec::with_capacity(mesh.faces.len());
    let mut broken = false;
    in_batches(0..mesh.faces.len(), |batch| {
        for (i, e) in batch.clone().zip(&mesh.faces[batch]) {
            let in_range = in_range(mesh, e);
            if e.is_hole() {
                match faces.last_mut() {
                    Some(f) if f.first + f.count == i as u32 => {
                        f.count += 1;
                        broken |= !in_range;
                    }
                    _ => built.orphan_holes += 1,
                }
            } else {
                if broken {
                    faces.pop();
                    built.bad_corners += 1;
                }
                broken = !in_range;
                faces.push(FaceRef { first: i as u32, count: 1, material: e.material });
            }
        }
    });
    if broken {
        faces.pop();
        built.bad_corners += 1;
    }
    (Faces::Grouped(faces), None)
}

/// The corner slots of a face and its holes, without iterator adaptors in the hot loops.
fn for_corners(mesh: &PolyMesh, f: &FaceRef, mut each: impl FnMut(usize)) {
    for e in &mesh.faces[f.first as usize..(f.first + f.count) as usize] {
        for c in e.first_corner as usize..e.first_corner as usize + e.corner_count as usize {
            each(c);
        }
    }
}

/// Faces triangulated in the first pass: 0 = not (the general path), else how.
const SIMPLE_NO: u8 = 0;
const SIMPLE_EMPTY: u8 = 1;
const SIMPLE_TRI: u8 = 2;
const SIMPLE_QUAD_02: u8 = 3;
const SIMPLE_QUAD_13: u8 = 4;

/// Per material: normal mode, class, and the crease cosine, looked up once per run of faces.
#[derive(Clone, Copy)]
struct Shade {
    mode: NormalMode,
    class: u32,
    min_cos: f32,
    /// Cosine of half the crease angle (see `uniform` in `build`).
    half_cos: f32,
}

fn shade_of(s: FaceShading) -> Shade {
    let (min_cos, half_cos) = match s.mode {
        NormalMode::Auto(deg) => {
            let rad = (deg.clamp(0.0, 180.0) as f64).to_radians();
            (rad.cos() as f32 - 1e-6, (rad / 2.0).cos() as f32 + 1e-6)
        }
        _ => (-2.0, -2.0),
    };
    Shade { mode: s.mode, class: s.class, min_cos, half_cos }
}

/// `shading(material)` tells each face's facet type; `with_uvs` asks for TEXCOORD_0 (only
/// worth writing, and splitting vertices for, when a material is textured); `residual` (when
/// the node's matrix had a shear glTF cannot hold) is applied to positions and normals.
/// `keep_sources` fills `Built::source` even without baked colours (morph targets need it).
impl Built {
    /// What the build skipped or assumed, one warning per kind, for the mesh named `name`.
    pub fn warnings(&self, name: &str, place: cobweb_codec::Place) -> Vec<crate::Warning> {
        use crate::WarningCode;
        [
            (self.degenerate, WarningCode::DegenerateFace, "degenerate faces (zero area or fewer than 3 distinct points) skipped"),
            (self.fallback, WarningCode::TriangulationFallback, "faces the triangulator could not take were fanned instead"),
            (self.bad_corners, WarningCode::BadFace, "faces naming vertices outside the vertex list skipped"),
            (self.bad_uvs, WarningCode::BadUv, "corners naming UVs outside the UV list given UV (0, 0)"),
            (self.orphan_holes, WarningCode::OrphanHole, "holes with no face before them ignored"),
        ]
        .into_iter()
        .filter(|(n, _, _)| *n > 0)
        .map(|(n, code, what)| crate::Warning::new(code, place, format!("{name}: {n} {what}")))
        .collect()
    }
}

pub fn build(mesh: &PolyMesh, shading: &dyn Fn(u16) -> FaceShading, with_uvs: bool, keep_sources: bool, residual: Option<&Mat4>) -> Built {
    build_split(mesh, shading, with_uvs, keep_sources, residual, None)
}

/// [`build`], with pass 2 done in two halves (`Some(true)`), in one (`Some(false)`), or as
/// the mesh's size and the threads at hand say (`None`). The result is the same either way.
pub(crate) fn build_split(mesh: &PolyMesh, shading: &dyn Fn(u16) -> FaceShading, with_uvs: bool, keep_sources: bool, residual: Option<&Mat4>, split: Option<bool>) -> Built {
    build_with(mesh, shading, with_uvs, keep_sources, residual, split, true)
}

/// [`build_split`]; `by_source: false` keeps pass 2 on its chains even where a mesh could do
/// without (for tests, which compare the two).
fn build_with(mesh: &PolyMesh, shading: &dyn Fn(u16) -> FaceShading, with_uvs: bool, keep_sources: bool, residual: Option<&Mat4>, split: Option<bool>, by_source: bool) -> Built {
    let mut built = Built::default();
    let nv = mesh.vertices.len();
    let (faces, one_material) = faces_of(mesh, &mut built);

    // Pass 1: shading, then face normals (pointing outwards: listed clockwise seen from
    // outside, so the right-hand-rule normal points in) with the vertex normals.
    // One small table of shades and a u16 per face, instead of a 16-byte shade per face;
    // `shading` is asked in the order faces first use a material.
    let mut table: Vec<(u16, Shade)> = Vec::new();
    let shade_index: Vec<u16> = match one_material {
        Some(m) if faces.len() > 0 => {
            table.push((m, shade_of(shading(m))));
            vec![0; faces.len()]
        }
        _ => {
            let mut shade_index = Vec::with_capacity(faces.len());
            let mut last: Option<(u16, u16)> = None;
            in_batches(0..faces.len(), |batch| {
                for f in batch.map(|i| faces.get(i)) {
                    let index = match last {
                        Some((m, i)) if m == f.material => i,
                        _ => {
                            let i = match table.iter().position(|(m, _)| *m == f.material) {
                                Some(i) => i,
                                None => {
                                    table.push((f.material, shade_of(shading(f.material))));
                                    table.len() - 1
                                }
                            };
                            let i = u16::try_from(i).unwrap_or(u16::MAX);
                            last = Some((f.material, i));
                            i
                        }
                    };
                    shade_index.push(index);
                }
            });
            shade_index
        }
    };
    let shades: Vec<Shade> = table.iter().map(|(_, s)| *s).collect();
    // Baked colours need each output vertex's source and class; plain meshes skip them.
    let track = keep_sources || shades.iter().any(|s| s.class != 0);
    let (geo, normals::VertexNormals { normal: vertex_normal, uniform, creases }) = normals::geometry_and_normals(mesh, &faces, &shades, &shade_index);
    // Vertex → incident faces, as one flat list (no allocation per vertex), for creases only.
    let (start, incident) = if creases { incidence(mesh, &faces, nv) } else { (Vec::new(), Vec::new()) };

    // Pass 2: triangulate each face, and make (or find) its corners' output vertices.
    let shared = emit::Shared {
        mesh,
        faces: &faces,
        geo: &geo,
        shades: &shades,
        shade_index: &shade_index,
        vertex_normal: &vertex_normal,
        uniform: &uniform,
        creases,
        start: &start,
        incident: &incident,
        has_uvs: with_uvs,
        track,
        by_source: by_source && !with_uvs && !track && !creases && shades.iter().all(|s| s.mode != NormalMode::Faceted),
        one_material,
    };
    let split = split.unwrap_or_else(|| emit::worth_splitting(faces.len()));
    match shared.by_source.then(|| by_source::emit(&shared, split)).flatten() {
        Some(made) => {
            built.groups = made.groups;
            built.degenerate += made.degenerate;
            built.fallback += made.fallback;
            let mut normals = vertex_normal;
            // Pass 1's per-face list is done with: freed first, the positions' copy can take its
            // block instead of fresh pages.
            drop(geo);
            match made.renumber {
                None => built.positions = mesh.vertices.clone(),
                Some(map) => {
                    built.positions = mesh.vertices.iter().zip(&map).filter(|(_, &o)| o != NONE).map(|(p, _)| *p).collect();
                    let mut kept = 0;
                    for (v, &o) in map.iter().enumerate() {
                        if o != NONE {
                            normals[kept] = normals[v];
                            kept += 1;
                        }
                    }
                    normals.truncate(kept);
                }
            }
            built.normals = normals;
        }
        None => {
            let part = emit::emit_all(&shared, split);
            built.positions = part.positions;
            built.normals = part.normals;
            if track {
                built.source = part.source;
                built.class = part.class;
            }
            if with_uvs {
                built.uvs = Some(part.uvs);
            }
            built.groups = part.groups;
            built.degenerate += part.degenerate;
            built.fallback += part.fallback;
            built.bad_uvs += part.bad_uvs;
        }
    }
    built.groups.sort_by_key(|g| g.material);
    if let Some(m) = residual {
        if let Some(inv) = math::inverse(m) {
            for p in &mut built.positions {
                *p = math::apply_point(m, *p);
            }
            for n in &mut built.normals {
                *n = math::apply_normal(&inv, *n);
            }
        }
    }
    built
}

/// What pass 1 learns of a face from its points alone.
#[derive(Clone, Copy)]
struct FaceGeo {
    /// Area normal (outwards). Its unit vector is worked out where it is needed rather than
    /// kept: 16 bytes a face instead of 28, a sixth less memory touched on the benchmark sphere,
    /// whose smooth faces never need it.
    normal: [f32; 3],
    /// How a plain triangle or quad was triangulated (`SIMPLE_*`).
    simple: u8,
}

impl FaceGeo {
    /// The unit normal; a face without area points up (glTF needs some unit vector).
    #[inline]
    fn unit(&self) -> [f32; 3] {
        normalized(self.normal).unwrap_or([0.0, 0.0, 1.0])
    }
}

fn face_geo(mesh: &PolyMesh, f: &FaceRef, tri: &mut Triangulator, simple_local: &mut Vec<[u32; 3]>, points: &mut Vec<[f32; 3]>) -> FaceGeo {
    let e = &mesh.faces[f.first as usize];
    let ring = &mesh.corners[e.first_corner as usize..e.first_corner as usize + e.corner_count as usize];
    let p = |i: usize| mesh.vertices[ring[i].vertex as usize];
    // Triangles and quads without holes are split here, while their points are loaded, and
    // remembered as one byte (`SIMPLE_*`); only a quad that is not strictly convex goes to the
    // triangulator's general path.
    let simple = match (f.count, ring.len()) {
        (1, 3) if triangle_has_area(&[p(0), p(1), p(2)]) => SIMPLE_TRI,
        (1, 3) => SIMPLE_EMPTY,
        (1, 4) => {
            let pts = [p(0), p(1), p(2), p(3)];
            match convex_quad(&pts) {
                Some(Diagonal::AC) => SIMPLE_QUAD_02,
                Some(Diagonal::BD) => SIMPLE_QUAD_13,
                None => {
                    simple_local.clear();
                    match tri.general(&pts, &[4], 4, simple_local) {
                        Outcome::Degenerate => SIMPLE_EMPTY,
                        _ if simple_local.as_slice() == Diagonal::AC.triangles() => SIMPLE_QUAD_02,
                        _ if simple_local.as_slice() == Diagonal::BD.triangles() => SIMPLE_QUAD_13,
                        _ => SIMPLE_NO,
                    }
                }
            }
        }
        _ => SIMPLE_NO,
    };
    // Newell's normal; for triangles and quads it is the cross product of the diagonals
    // (exactly, planar or not), which is cheaper. Negated: see above. (Not taken from
    // `convex_quad`'s product of the same diagonals: negating that differs in zeros' signs.)
    let normal = match ring.len() {
        3 => cross(sub(p(2), p(0)), sub(p(1), p(0))),
        4 => cross(sub(p(3), p(1)), sub(p(2), p(0))),
        _ => {
            points.clear();
            points.extend(ring.iter().map(|c| mesh.vertices[c.vertex as usize]));
            let n = newell(points);
            [-n[0] as f32, -n[1] as f32, -n[2] as f32]
        }
    };
    FaceGeo { normal, simple }
}

fn incidence(mesh: &PolyMesh, faces: &Faces, nv: usize) -> (Vec<u32>, Vec<u32>) {
    let mut start = vec![0u32; nv + 1];
    for fi in 0..faces.len() {
        for_corners(mesh, &faces.get(fi), |c| start[mesh.corners[c].vertex as usize + 1] += 1);
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut incident = vec![0u32; start[nv] as usize];
    for fi in 0..faces.len() {
        for_corners(mesh, &faces.get(fi), |c| {
            let v = mesh.corners[c].vertex as usize;
            incident[fill[v] as usize] = fi as u32;
            fill[v] += 1;
        });
    }
    (start, incident)
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn normalized(n: [f32; 3]) -> Option<[f32; 3]> {
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (l.is_finite() && l > 0.0).then(|| [n[0] / l, n[1] / l, n[2] / l])
}

/// Area-weighted mean of the incident faces' normals that are not faceted and lie within the
/// crease angle (cosine `min_cos`) of this face's own normal.
fn smooth(incident: &[u32], geo: &[FaceGeo], shades: &[Shade], index: &[u16], own: [f32; 3], min_cos: f32) -> [f32; 3] {
    let mut sum = [0.0f32; 3];
    for &g in incident {
        let g = g as usize;
        if shades[index[g] as usize].mode == NormalMode::Faceted {
            continue;
        }
        let u = geo[g].unit();
        if u[0] * own[0] + u[1] * own[1] + u[2] * own[2] >= min_cos {
            let a = geo[g].normal;
            sum = [sum[0] + a[0], sum[1] + a[1], sum[2] + a[2]];
        }
    }
    normalized(sum).unwrap_or(own)
}

#[cfg(test)]
#[path = "mesh_tests.rs"]
mod tests;
