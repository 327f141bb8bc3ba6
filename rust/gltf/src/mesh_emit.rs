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
//! vertex per source vertex and is done without chains (mesh_by_source.rs); this pass takes it
//! when some corner there still needs its normal by value.

use std::mem::MaybeUninit;
use std::ops::Range;

use cobweb_codec::threshold::Threshold;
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
    /// The material of every face, when they share one and are plain (`Faces::Entries`).
    pub one_material: Option<u16>,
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
    /// A second half: its positions and UVs are not kept, since the merge works them out again
    /// from `source` and `chain` for the vertices it appends. That spares a second set of fresh
    /// pages the size of half the output.
    lean: bool,
    keep_source: bool,
    /// Class of each output vertex, when tracked.
    pub class: Vec<u32>,
    /// In order of first use.
    pub groups: Vec<Group>,
    pub degenerate: usize,
    pub fallback: usize,
    pub bad_uvs: usize,
}

/// Faces below this many are done in one pass; its halves give exactly the mesh one pass gives.
#[cfg_attr(not(feature = "parallel"), allow(dead_code))]
pub(super) static SPLIT_AT: Threshold = Threshold::new(1 << 15);

/// Pass 2 over every face; in two halves on two threads when `split` (same result).
pub(super) fn emit_all(s: &Shared, split: bool) -> Part {
    let n = s.faces.len();
    if !split || n < 2 {
        let mut buffer = Buffer::new(s, n);
        let (room, _) = buffer.rooms();
        let (mut a, in_a) = emit(s, 0..n, n, false, room);
        join_indices(buffer, in_a, Some(0), &mut a.groups, Vec::new(), None);
        return a;
    }
    let mid = n / 2;
    let mut buffer = Buffer::new(s, mid);
    let (rooms_a, rooms_b) = buffer.rooms();
    #[cfg(feature = "parallel")]
    let ((mut a, in_a), (mut b, in_b)) = rayon::join(|| emit(s, 0..mid, n, false, rooms_a), || emit(s, mid..n, n - mid, true, rooms_b));
    #[cfg(not(feature = "parallel"))]
    let ((mut a, in_a), (mut b, in_b)) = (emit(s, 0..mid, n, false, rooms_a), emit(s, mid..n, n - mid, true, rooms_b));
    let map = merge_vertices(s, &mut a, &b);
    let b_groups = std::mem::take(&mut b.groups);
    join_indices(buffer, in_a, in_b, &mut a.groups, b_groups, Some(&map));
    a.degenerate += b.degenerate;
    a.fallback += b.fallback;
    a.bad_uvs += b.bad_uvs;
    a
}

/// One index buffer for both halves of a mesh of one material and plain faces: each half
/// writes into a stretch of it sized for the most its faces can make (3 per triangle of a
/// face's `k − 2`), so that the second half's indices are remapped, or moved, where they lie
/// instead of being copied from a list of their own (fresh memory the size of half the index
/// list). A half whose faces make more moves to a list of its own. A mesh done in one pass is a
/// first half with an empty second: it writes without a list's checks for growth.
pub(super) struct Buffer {
    /// The material, the buffer, and where the second half's stretch starts.
    shared: Option<(u16, Vec<u32>, usize)>,
}

impl Buffer {
    /// For the faces before `mid` and from `mid` on.
    pub(super) fn new(s: &Shared, mid: usize) -> Buffer {
        let shared = match (s.one_material, s.faces) {
            (Some(material), Faces::Entries(entries)) => {
                let room = |faces: &[cobweb_codec::FaceEntry]| faces.iter().map(|e| 3 * (e.corner_count.max(2) as usize - 2)).sum::<usize>();
                let (room_a, room_b) = super::normals::both(|| room(&entries[..mid]), || room(&entries[mid..]));
                let mut buffer: Vec<u32> = Vec::new();
                buffer.try_reserve_exact(room_a + room_b).ok().map(|()| (material, buffer, room_a))
            }
            _ => None,
        };
        Buffer { shared }
    }

    /// The two halves' stretches, if there is a shared buffer.
    pub(super) fn rooms(&mut self) -> (Option<&mut [MaybeUninit<u32>]>, Option<&mut [MaybeUninit<u32>]>) {
        match &mut self.shared {
            Some((_, buffer, room_a)) => {
                let (x, y) = buffer.spare_capacity_mut().split_at_mut(*room_a);
                (Some(x), Some(y))
            }
            None => (None, None),
        }
    }
}

/// A stretch of the shared index buffer, and how much of it is written.
pub(super) struct Room<'b> {
    slots: &'b mut [MaybeUninit<u32>],
    len: usize,
}

impl<'b> Room<'b> {
    pub(super) fn new(slots: Option<&'b mut [MaybeUninit<u32>]>) -> Option<Room<'b>> {
        slots.map(|slots| Room { slots, len: 0 })
    }

    /// How many indices a half wrote into its room; `None` if it left it (or had none).
    pub(super) fn written(room: Option<Room>) -> Option<usize> {
        room.map(|r| r.len)
    }
}

/// A triangle's indices (given as listed: glTF's winding is the reverse) into the room, or into
/// the list of the face's material when there is no room (left).
#[inline(always)]
pub(super) fn put(groups: &mut Vec<Group>, last_group: &mut Option<(u16, usize)>, room: &mut Option<Room>, material: u16, reserve_faces: usize, t: [u32; 3]) {
    if let Some(r) = room {
        if let Some(slots) = r.slots.get_mut(r.len..r.len + 3) {
            slots[0].write(t[0]);
            slots[1].write(t[2]);
            slots[2].write(t[1]);
            r.len += 3;
            return;
        }
        leave_room(groups, last_group, room, material);
    }
    group_indices(groups, last_group, material, reserve_faces).extend_from_slice(&[t[0], t[2], t[1]]);
}

/// A half's faces made more than their corners promised (a triangulator's extra triangles):
/// what it wrote into its room moves to a list of its own, as when there is no room.
#[cold]
#[inline(never)]
fn leave_room(groups: &mut Vec<Group>, last_group: &mut Option<(u16, usize)>, room: &mut Option<Room>, material: u16) {
    if let Some(r) = room.take() {
        // SAFETY: the room's first `len` slots were written by `put`.
        let written: Vec<u32> = r.slots[..r.len].iter().map(|x| unsafe { x.assume_init() }).collect();
        groups.push(Group { material, indices: written });
        *last_group = Some((material, groups.len() - 1));
    }
}

/// The halves' index lists made one, in `a`: `in_a` and `in_b` are how many indices each half
/// wrote into its stretch of `buffer` (`None` for a half that moved to lists of its own, or
/// when there is no shared buffer); the second half's indices go through `map` when given.
pub(super) fn join_indices(buffer: Buffer, in_a: Option<usize>, in_b: Option<usize>, a: &mut Vec<Group>, mut b: Vec<Group>, map: Option<&[u32]>) {
    if let Some((material, mut buffer, room_a)) = buffer.shared {
        // A half that kept to its room has no list yet: the first's is the buffer itself, the
        // second's is remapped where it lies and moved down to follow the first's.
        match (in_a, in_b) {
            (Some(la), Some(lb)) => {
                // SAFETY: the first half wrote slots 0..la, the second room_a..room_a + lb,
                // and la ≤ room_a; `remap_down` writes slots la..la + lb of what it read there.
                unsafe { buffer.set_len(la) };
                remap_down(&mut buffer.spare_capacity_mut()[..room_a - la + lb], room_a - la, lb, map);
                unsafe { buffer.set_len(la + lb) };
                if la + lb > 0 {
                    a.push(Group { material, indices: buffer });
                }
            }
            (Some(la), None) => {
                // SAFETY: the first half wrote slots 0..la.
                unsafe { buffer.set_len(la) };
                if la > 0 {
                    a.push(Group { material, indices: buffer });
                }
            }
            (None, Some(lb)) => {
                // SAFETY: the second half wrote slots room_a..room_a + lb.
                let written: Vec<u32> = buffer.spare_capacity_mut()[room_a..room_a + lb].iter().map(|x| unsafe { x.assume_init() }).collect();
                if lb > 0 {
                    // The second half wrote nothing else: its room held its first triangles.
                    b.insert(0, Group { material, indices: written });
                }
            }
            (None, None) => {}
        }
    }
    for g in b {
        let target = match a.iter().position(|h| h.material == g.material) {
            Some(i) => i,
            None => {
                a.push(Group { material: g.material, indices: Vec::with_capacity(g.indices.len()) });
                a.len() - 1
            }
        };
        let indices = &mut a[target].indices;
        indices.reserve(g.indices.len());
        match map {
            Some(map) => {
                #[cfg(feature = "parallel")]
                {
                    use rayon::prelude::*;
                    indices.par_extend(g.indices.par_iter().with_min_len(1 << 16).map(|&i| map[i as usize]));
                }
                #[cfg(not(feature = "parallel"))]
                indices.extend(g.indices.iter().map(|&i| map[i as usize]));
            }
            None => indices.extend_from_slice(&g.indices),
        }
    }
}

/// True when splitting pays: a big mesh and a second thread to run the other half.
pub(super) fn worth_splitting(faces: usize) -> bool {
    #[cfg(feature = "parallel")]
    {
        faces >= SPLIT_AT.get() && rayon::current_num_threads() > 1
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = faces;
        false
    }
}

/// Pass 2 over the faces in `range`, with room for what `reserve_faces` faces make (the first
/// half reserves for both, since the merge appends the second's output to it); `lean` for a
/// second half (see `Part::lean`).
fn emit(s: &Shared, range: Range<usize>, reserve_faces: usize, lean: bool, room: Option<&mut [MaybeUninit<u32>]>) -> (Part, Option<usize>) {
    let mesh = s.mesh;
    let nv = mesh.vertices.len();
    // Room for this part's share of the output vertices, and for some splits (UV seams,
    // creases) besides.
    let share = (reserve_faces as f64 / s.faces.len().max(1) as f64 * (nv + nv / 8) as f64) as usize + 16;
    let keep_source = s.track || lean;
    let mut p = Part { keep_source, lean, ..Part::default() };
    if !lean {
        p.positions.reserve(share);
    }
    p.head = vec![NONE; nv];
    p.chain.reserve(share);
    p.normals.reserve(share);
    if keep_source {
        p.source.reserve(share);
    }
    if s.track {
        p.class.reserve(share);
    }
    if s.has_uvs && !lean {
        p.uvs.reserve(share);
    }
    let mut groups = std::mem::take(&mut p.groups);
    let mut room = Room::new(room);
    let mut tally = Tally::default();
    let mut corners = Chained { p: &mut p, s, face: usize::MAX, unit: None };
    triangulate_faces(s, range, reserve_faces, &mut corners, &mut groups, &mut room, &mut tally);
    p.groups = groups;
    p.degenerate += tally.degenerate;
    p.fallback += tally.fallback;
    (p, Room::written(room))
}

/// What a walk over the faces (`triangulate_faces`) asks each corner's output vertex of.
pub(super) trait Corners {
    /// The output vertex of corner slot `c` of face `fi` (asked in the face's order, every
    /// corner of a face that makes triangles); `None` ends the walk.
    fn vertex(&mut self, fi: usize, c: usize) -> Option<u32>;
}

/// Faces a walk skipped as degenerate, and faces it fanned.
#[derive(Default)]
pub(super) struct Tally {
    pub degenerate: usize,
    pub fallback: usize,
}

/// Each face in `range` triangulated — triangles and quads as pass 1 split them, the rest by
/// the triangulator — with its corners' output vertices from `corners` and its triangles
/// written by `put`. False when `corners` ended the walk.
pub(super) fn triangulate_faces(s: &Shared, range: Range<usize>, reserve_faces: usize, corners: &mut impl Corners, groups: &mut Vec<Group>, room: &mut Option<Room>, tally: &mut Tally) -> bool {
    let mesh = s.mesh;
    let mut tri = Triangulator::new();
    let (mut points, mut slots, mut rings, mut local, mut out_of_slot): (Vec<[f32; 3]>, Vec<u32>, Vec<usize>, Vec<[u32; 3]>, Vec<u32>) = Default::default();
    let mut last_group: Option<(u16, usize)> = None;
    let whole: Result<(), ()> = cobweb_codec::batches::try_in_batches(range, |batch| {
        for fi in batch {
            let f = s.faces.get(fi);
            let code = s.geo[fi].simple;
            if code != SIMPLE_NO {
                // A triangle or quad split in pass 1: its corners in fixed slots, no lists.
                let triangles: &[[u32; 3]] = match code {
                    SIMPLE_TRI => &TRIANGLE,
                    SIMPLE_QUAD_02 => &QUAD_AC,
                    SIMPLE_QUAD_13 => &QUAD_BD,
                    _ => {
                        tally.degenerate += 1;
                        continue;
                    }
                };
                let e = &mesh.faces[f.first as usize];
                let mut out = [0u32; 4];
                for (k, o) in out.iter_mut().enumerate().take(e.corner_count as usize) {
                    *o = corners.vertex(fi, e.first_corner as usize + k).ok_or(())?;
                }
                for t in triangles {
                    put(groups, &mut last_group, room, f.material, reserve_faces, [out[t[0] as usize], out[t[1] as usize], out[t[2] as usize]]);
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
                Outcome::Degenerate => tally.degenerate += 1,
                Outcome::Fallback => tally.fallback += 1,
                Outcome::Triangulated => {}
            }
            if local.is_empty() {
                continue;
            }
            // Every corner of a face that makes triangles has its output vertex, whether or
            // not a triangle uses it.
            out_of_slot.clear();
            for &c in &slots {
                out_of_slot.push(corners.vertex(fi, c as usize).ok_or(())?);
            }
            for t in &local {
                put(groups, &mut last_group, room, f.material, reserve_faces, [out_of_slot[t[0] as usize], out_of_slot[t[1] as usize], out_of_slot[t[2] as usize]]);
            }
        }
        Ok(())
    });
    whole.is_ok()
}

/// The chained pass's corners: found or made in `p`.
struct Chained<'a, 'm> {
    p: &'a mut Part,
    s: &'a Shared<'m>,
    /// The face the corners are of, and its unit normal once a corner needed it.
    face: usize,
    unit: Option<[f32; 3]>,
}

impl Corners for Chained<'_, '_> {
    #[inline(always)]
    fn vertex(&mut self, fi: usize, c: usize) -> Option<u32> {
        if fi != self.face {
            (self.face, self.unit) = (fi, None);
        }
        let shade = self.s.shades[self.s.shade_index[fi] as usize];
        Some(corner_vertex(self.p, self.s, fi, shade, &mut self.unit, c))
    }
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
    match p.find(v, uv_key, normal_id, by_value.unwrap_or_default(), shade.class, s.track) {
        Some(o) => o,
        None => {
            let uv = s.has_uvs.then(|| {
                uv_at(mesh, uv_key).unwrap_or_else(|| {
                    p.bad_uvs += 1;
                    [0.0, 1.0]
                })
            });
            p.push(v as u32, uv_key, normal_id, mesh.vertices[v], by_value.unwrap_or(s.vertex_normal[v]), shade.class, uv, s.track)
        }
    }
}

/// The second half's `len` indices, read at `slots[gap..]`, written at `slots[..len]` through
/// `map` (its output vertices to the merged ones) if given. Front to back, each slot is read
/// before anything is written over it, since `gap` ≥ 0.
fn remap_down(slots: &mut [MaybeUninit<u32>], gap: usize, len: usize, map: Option<&[u32]>) {
    let Some(map) = map else {
        if gap > 0 {
            slots.copy_within(gap..gap + len, 0);
        }
        return;
    };
    let at = |x: &MaybeUninit<u32>| {
        // SAFETY: the caller's slots gap..gap + len are written, and each is read before it
        // is written over.
        map[unsafe { x.assume_init() } as usize]
    };
    if gap == 0 {
        let written = &mut slots[..len];
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            written.par_chunks_mut(1 << 16).for_each(|chunk| chunk.iter_mut().for_each(|x| _ = x.write(at(x))));
        }
        #[cfg(not(feature = "parallel"))]
        written.iter_mut().for_each(|x| _ = x.write(at(x)));
    } else {
        for k in 0..len {
            let i = at(&slots[gap + k]);
            slots[k].write(i);
        }
    }
}

/// The output UV of UV `key` (V flipped), or `None` when there is no such UV or it is not finite.
#[inline]
fn uv_at(mesh: &PolyMesh, key: i32) -> Option<[f32; 2]> {
    match mesh.uvs.get(key as u32 as usize) {
        Some(uv) if uv[0].is_finite() && uv[1].is_finite() => Some([uv[0], 1.0 - uv[1]]),
        _ => None,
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
        if self.lean {
            let o = self.source.len() as u32;
            self.chain.push((self.head[v as usize], uv_key, normal_id));
            self.normals.push(normal);
            self.head[v as usize] = o;
            self.source.push(v);
            if track {
                self.class.push(class);
            }
            return o;
        }
        let o = self.positions.len() as u32;
        self.chain.push((self.head[v as usize], uv_key, normal_id));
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

/// Appends `b`'s vertices (of the faces after `a`'s) to `a`'s as if one pass had made both;
/// returns the map from `b`'s output vertices to the merged ones.
///
/// `b`'s vertices have distinct keys, so each can only be one of `a`'s own: they are looked up
/// independently (on threads, natively), and `a`'s chains are not extended by those appended
/// (nothing looks them up afterwards).
fn merge_vertices(s: &Shared, a: &mut Part, b: &Part) -> Vec<u32> {
    let existing = |j: usize| {
        let v = b.source[j] as usize;
        let (_, uv_key, normal_id) = b.chain[j];
        let class = if s.track { b.class[j] } else { 0 };
        a.find(v, uv_key, normal_id, b.normals[j], class, s.track).unwrap_or(NONE)
    };
    // `b` is lean: what it did not keep is worked out again as `push` was given it.
    debug_assert!(b.lean && b.positions.is_empty());
    let count = b.source.len();
    let mut map: Vec<u32> = Vec::with_capacity(count);
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (0..count).into_par_iter().with_min_len(1 << 14).map(existing).collect_into_vec(&mut map);
    }
    #[cfg(not(feature = "parallel"))]
    map.extend((0..count).map(existing));
    let mut next = a.positions.len() as u32;
    let mesh = s.mesh;
    for (j, o) in map.iter_mut().enumerate() {
        if *o == NONE {
            *o = next;
            next += 1;
            let v = b.source[j] as usize;
            a.positions.push(mesh.vertices[v]);
            a.normals.push(b.normals[j]);
            if a.keep_source {
                a.source.push(b.source[j]);
            }
            if s.track {
                a.class.push(b.class[j]);
            }
            if s.has_uvs {
                a.uvs.push(uv_at(mesh, b.chain[j].1).unwrap_or([0.0, 1.0]));
            }
        }
    }
    map
}
