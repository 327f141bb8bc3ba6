//! Pass 2 of the mesh builder: each face triangulated, and its corners turned into output
//! vertices, shared through a chain per source vertex wherever UV, normal and class agree.
//!
//! Big meshes are done in two halves on two threads and merged so that the result is exactly
//! what one pass in face order gives (same vertices in the same order, same indices): the CLI
//! runs this with threads and the viewer's WASM without, and their GLBs must be the same bytes.
//! That holds because a key (source vertex, UV, normal, class) makes at most one output vertex:
//! the second half's vertices, taken in their order, either exist in the first half (and map
//! to it) or are new there and are appended in the order one pass would have made them.
//!
//! A mesh without UVs or tracked classes, all of it smooth and without creases, has one output
//! vertex per source vertex: it is done without chains (`Part::by_source`), which spares their
//! 12 bytes per output vertex and a load per corner. Should some corner still need its normal
//! by value (a vertex whose faces' normals cancel out), that pass is dropped and redone with
//! chains.

use std::ops::Range;

use cobweb_codec::PolyMesh;

use super::{smooth, FaceGeo, Faces, Group, NormalMode, Shade, NONE, SIMPLE_NO, SIMPLE_QUAD_02, SIMPLE_QUAD_13, SIMPLE_TRI};
use crate::triangulate::{Diagonal, Outcome, Triangulator};

/// What pass 1 worked out, read by both halves.
pub(super) struct Shared<'m> {
    pub mesh: &'m PolyMesh,
    pub faces: &'m Faces<'m>,
    pub geo: &'m [FaceGeo],
    pub shades: &'m [Shade],
    pub shade_index: &'m [u16],
    /// Unit smooth normal per source vertex, valid where `uniform`.
    pub vertex_normal: &'m [[f32; 3]],
    pub uniform: &'m [bool],
    /// Some vertex is not uniform: its corners search `incident` (CSR by `start`).
    pub creases: bool,
    pub start: &'m [u32],
    pub incident: &'m [u32],
    pub has_uvs: bool,
    pub track: bool,
    /// Every corner is expected to be keyed by its source vertex alone (see the module's note).
    pub by_source: bool,
}

/// The output of some faces: vertex arrays, one index list per material, and counts.
#[derive(Default)]
pub(super) struct Part {
    /// Newest output vertex of each source vertex (`NONE` if none yet).
    head: Vec<u32>,
    /// Per output vertex: next in its source vertex's chain, UV index, and where its normal came
    /// from (the source vertex's uniform smooth normal, or `NONE` for flat and crease normals,
    /// which are compared by value), so smooth lookups never load the normal.
    chain: Vec<(u32, i32, u32)>,
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub uvs: Vec<[f32; 2]>,
    /// Source vertex of each output vertex: kept when tracked, and always by a second half
    /// (the merge looks its vertices up by it).
    pub source: Vec<u32>,
    keep_source: bool,
    /// Class of each output vertex, when tracked.
    pub class: Vec<u32>,
    /// Output vertices are keyed by source vertex alone: `head` is the map, `chain` stays empty.
    by_source: bool,
    /// A `by_source` pass met a corner that is not keyed so: its output is void.
    void: bool,
    /// In order of first use.
    pub groups: Vec<Group>,
    pub degenerate: usize,
    pub fallback: usize,
    pub bad_uvs: usize,
}

/// Faces below this many are done in one pass.
#[cfg_attr(not(feature = "parallel"), allow(dead_code))]
pub(super) const SPLIT_AT: usize = 1 << 15;

/// Pass 2 over every face; in two halves on two threads when `split` (same result).
pub(super) fn emit_all(s: &Shared, split: bool) -> Part {
    if s.by_source {
        let part = emit_in_halves(s, split, true);
        if !part.void {
            return part;
        }
    }
    emit_in_halves(s, split, false)
}

fn emit_in_halves(s: &Shared, split: bool, by_source: bool) -> Part {
    let n = s.faces.len();
    if !split || n < 2 {
        return emit(s, 0..n, n, s.track, by_source);
    }
    let mid = n / 2;
    #[cfg(feature = "parallel")]
    let (mut a, b) = rayon::join(|| emit(s, 0..mid, n, s.track, by_source), || emit(s, mid..n, n - mid, true, by_source));
    #[cfg(not(feature = "parallel"))]
    let (mut a, b) = (emit(s, 0..mid, n, s.track, by_source), emit(s, mid..n, n - mid, true, by_source));
    if a.void || b.void {
        a.void = true;
        return a;
    }
    merge(s, &mut a, b);
    a
}

/// True when splitting pays: a big mesh and a second thread to run the other half.
pub(super) fn worth_splitting(faces: usize) -> bool {
    #[cfg(feature = "parallel")]
    {
        faces >= SPLIT_AT && rayon::current_num_threads() > 1
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = faces;
        false
    }
}

/// Pass 2 over the faces in `range`, with room for what `reserve_faces` faces make (the first
/// half reserves for both, since the merge appends the second's output to it).
fn emit(s: &Shared, range: Range<usize>, reserve_faces: usize, keep_source: bool, by_source: bool) -> Part {
    let mesh = s.mesh;
    let nv = mesh.vertices.len();
    // Room for this part's share of the output vertices: without chains there is at most one
    // per source vertex; with them, room for some splits (UV seams, creases) besides.
    let share = match by_source {
        true => ((reserve_faces as f64 / s.faces.len().max(1) as f64 * nv as f64) as usize + 16).min(nv),
        false => (reserve_faces as f64 / s.faces.len().max(1) as f64 * (nv + nv / 8) as f64) as usize + 16,
    };
    let mut p = Part { keep_source, by_source, ..Part::default() };
    // Positions first: in one thread (the WASM build) they then fit the block that the second
    // half's normal sums left free, which has just their size.
    p.positions.reserve(share);
    p.head = vec![NONE; nv];
    if !by_source {
        p.chain.reserve(share);
    }
    p.normals.reserve(share);
    if keep_source {
        p.source.reserve(share);
    }
    if s.track {
        p.class.reserve(share);
    }
    if s.has_uvs {
        p.uvs.reserve(share);
    }
    let mut tri = Triangulator::new();
    let mut points: Vec<[f32; 3]> = Vec::new();
    let mut slots: Vec<u32> = Vec::new();
    let mut rings: Vec<usize> = Vec::new();
    let mut local: Vec<[u32; 3]> = Vec::new();
    let mut out_of_slot: Vec<u32> = Vec::new();
    let mut last_group: Option<(u16, usize)> = None;
    cobweb_codec::batches::in_batches(range, |batch| {
        for fi in batch {
            if p.void {
                return;
            }
            let f = s.faces.get(fi);
            let shade = s.shades[s.shade_index[fi] as usize];
            // The face's unit normal, worked out at its first corner that needs it.
            let mut unit = None;
            let code = s.geo[fi].simple;
            if code != SIMPLE_NO {
                // A triangle or quad split in pass 1: its corners in fixed slots, no lists.
                let triangles: &[[u32; 3]] = match code {
                    SIMPLE_TRI => &TRIANGLE,
                    SIMPLE_QUAD_02 => &QUAD_AC,
                    SIMPLE_QUAD_13 => &QUAD_BD,
                    _ => {
                        p.degenerate += 1;
                        continue;
                    }
                };
                let e = &mesh.faces[f.first as usize];
                let mut out = [0u32; 4];
                for (k, o) in out.iter_mut().enumerate().take(e.corner_count as usize) {
                    *o = corner_vertex(&mut p, s, fi, shade, &mut unit, e.first_corner as usize + k);
                }
                let indices = group_indices(&mut p.groups, &mut last_group, f.material, reserve_faces);
                for t in triangles {
                    indices.extend_from_slice(&[out[t[0] as usize], out[t[2] as usize], out[t[1] as usize]]);
                }
                continue;
            }
            slots.clear();
            local.clear();
            points.clear();
            rings.clear();
            for e in &mesh.faces[f.first as usize..(f.first + f.count) as usize] {
                rings.push(e.corner_count as usize);
                for c in e.first_corner as usize..e.first_corner as usize + e.corner_count as usize {
                    points.push(mesh.vertices[mesh.corners[c].vertex as usize]);
                    slots.push(c as u32);
                }
            }
            match tri.face(&points, &rings, &mut local) {
                Outcome::Degenerate => p.degenerate += 1,
                Outcome::Fallback => p.fallback += 1,
                Outcome::Triangulated => {}
            }
            if local.is_empty() {
                continue;
            }
            out_of_slot.clear();
            for &c in &slots {
                out_of_slot.push(corner_vertex(&mut p, s, fi, shade, &mut unit, c as usize));
            }
            let indices = group_indices(&mut p.groups, &mut last_group, f.material, reserve_faces);
            for t in &local {
                indices.extend_from_slice(&[out_of_slot[t[0] as usize], out_of_slot[t[2] as usize], out_of_slot[t[1] as usize]]);
            }
        }
    });
    p
}

const TRIANGLE: [[u32; 3]; 1] = [[0, 1, 2]];
const QUAD_AC: [[u32; 3]; 2] = Diagonal::AC.triangles();
const QUAD_BD: [[u32; 3]; 2] = Diagonal::BD.triangles();

/// The output vertex of corner slot `c` of face `fi`: found, or made.
#[inline(always)]
fn corner_vertex(p: &mut Part, s: &Shared, fi: usize, shade: Shade, unit: &mut Option<[f32; 3]>, c: usize) -> u32 {
    let mesh = s.mesh;
    let corner = mesh.corners[c];
    let v = corner.vertex as usize;
    let uv_key = if s.has_uvs { corner.uv } else { 0 };
    // A uniform smooth corner is found by its source vertex alone (its normal is that
    // vertex's, loaded only for a new output vertex); flat and crease ones by value.
    let (normal_id, by_value) = match shade.mode {
        NormalMode::Smooth | NormalMode::Auto(_) if s.uniform[v] => (v as u32, None),
        NormalMode::Smooth | NormalMode::Auto(_) if s.creases => (
            NONE,
            Some(smooth(&s.incident[s.start[v] as usize..s.start[v + 1] as usize], s.geo, s.shades, s.shade_index, *unit.get_or_insert_with(|| s.geo[fi].unit()), shade.min_cos)),
        ),
        // Flat normals compare by value: coplanar faceted faces still share corners.
        _ => (NONE, Some(*unit.get_or_insert_with(|| s.geo[fi].unit()))),
    };
    if p.by_source && normal_id == NONE {
        p.void = true;
        return 0;
    }
    match p.find(v, uv_key, normal_id, by_value.unwrap_or_default(), shade.class, s.track) {
        Some(o) => o,
        None => {
            let uv = s.has_uvs.then(|| match mesh.uvs.get(corner.uv as u32 as usize) {
                Some(uv) if uv[0].is_finite() && uv[1].is_finite() => [uv[0], 1.0 - uv[1]],
                _ => {
                    p.bad_uvs += 1;
                    [0.0, 1.0]
                }
            });
            p.push(v as u32, uv_key, normal_id, mesh.vertices[v], by_value.unwrap_or(s.vertex_normal[v]), shade.class, uv, s.track)
        }
    }
}

/// The index list of `material`'s group, made (in order of first use) if there is none yet.
#[inline]
fn group_indices<'g>(groups: &'g mut Vec<Group>, last: &mut Option<(u16, usize)>, material: u16, reserve_faces: usize) -> &'g mut Vec<u32> {
    let g = match *last {
        Some((m, g)) if m == material => g,
        _ => {
            let g = match groups.iter().position(|g| g.material == material) {
                Some(g) => g,
                None => {
                    let reserve = if groups.is_empty() { reserve_faces * 6 } else { 0 };
                    groups.push(Group { material, indices: Vec::with_capacity(reserve) });
                    groups.len() - 1
                }
            };
            *last = Some((material, g));
            g
        }
    };
    &mut groups[g].indices
}

impl Part {
    /// The output vertex with this key, if this part has made it. `normal` is compared only
    /// when `normal_id` is `NONE` (flat and crease normals; a smooth one is known by its id).
    #[inline]
    fn find(&self, v: usize, uv: i32, normal_id: u32, normal: [f32; 3], class: u32, track: bool) -> Option<u32> {
        let mut o = self.head[v];
        if self.by_source {
            return (o != NONE).then_some(o);
        }
        while o != NONE {
            let i = o as usize;
            let (next, u, id) = self.chain[i];
            if u == uv && id == normal_id && (id != NONE || self.normals[i] == normal) && (!track || self.class[i] == class) {
                return Some(o);
            }
            o = next;
        }
        None
    }

    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn push(&mut self, v: u32, uv_key: i32, normal_id: u32, position: [f32; 3], normal: [f32; 3], class: u32, uv: Option<[f32; 2]>, track: bool) -> u32 {
        let o = self.positions.len() as u32;
        if !self.by_source {
            self.chain.push((self.head[v as usize], uv_key, normal_id));
        }
        self.head[v as usize] = o;
        self.positions.push(position);
        self.normals.push(normal);
        if self.keep_source {
            self.source.push(v);
        }
        if track {
            self.class.push(class);
        }
        if let Some(uv) = uv {
            self.uvs.push(uv);
        }
        o
    }
}

/// Appends `b` (the faces after `a`'s) to `a` as if one pass had made both.
///
/// `b`'s vertices have distinct keys, so each can only be one of `a`'s own: they are looked up
/// independently (on threads, natively), and `a`'s chains are not extended by those appended
/// (nothing looks them up afterwards).
fn merge(s: &Shared, a: &mut Part, b: Part) {
    let existing = |j: usize| {
        let v = b.source[j] as usize;
        let (uv_key, normal_id) = if b.by_source { (0, v as u32) } else { (b.chain[j].1, b.chain[j].2) };
        let class = if s.track { b.class[j] } else { 0 };
        a.find(v, uv_key, normal_id, b.normals[j], class, s.track).unwrap_or(NONE)
    };
    let mut map: Vec<u32> = Vec::with_capacity(b.positions.len());
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..b.positions.len()).into_par_iter().with_min_len(1 << 14).map(existing).collect_into_vec(&mut map);
    }
    #[cfg(not(feature = "parallel"))]
    map.extend((0..b.positions.len()).map(existing));
    let mut next = a.positions.len() as u32;
    for (j, o) in map.iter_mut().enumerate() {
        if *o == NONE {
            *o = next;
            next += 1;
            a.positions.push(b.positions[j]);
            a.normals.push(b.normals[j]);
            if a.keep_source {
                a.source.push(b.source[j]);
            }
            if s.track {
                a.class.push(b.class[j]);
            }
            if s.has_uvs {
                a.uvs.push(b.uvs[j]);
            }
        }
    }
    for g in b.groups {
        let target = match a.groups.iter().position(|h| h.material == g.material) {
            Some(i) => i,
            None => {
                a.groups.push(Group { material: g.material, indices: Vec::with_capacity(g.indices.len()) });
                a.groups.len() - 1
            }
        };
        let indices = &mut a.groups[target].indices;
        indices.reserve(g.indices.len());
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            indices.par_extend(g.indices.par_iter().with_min_len(1 << 16).map(|&i| map[i as usize]));
        }
        #[cfg(not(feature = "parallel"))]
        indices.extend(g.indices.iter().map(|&i| map[i as usize]));
    }
    a.degenerate += b.degenerate;
    a.fallback += b.fallback;
    a.bad_uvs += b.bad_uvs;
}
