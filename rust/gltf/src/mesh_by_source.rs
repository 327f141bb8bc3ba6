//! Pass 2 for a mesh whose output vertices are its source vertices: without UVs or tracked
//! classes, every face smooth and no vertex creased, each corner's output vertex is keyed by
//! its source vertex alone. The faces are triangulated straight into source vertex numbers,
//! and the positions and normals are the source's own lists, in their order, less the
//! vertices no triangle uses (the rest renumbered). No chains, no lookup per corner, and no
//! merge of halves beyond joining their index lists.
//!
//! A corner whose vertex has no smooth normal (faces whose normals cancel there, as on a
//! double-sided sheet) needs its face's normal by value: then this pass gives up and the
//! chained one (mesh_emit.rs) builds the mesh.

use std::mem::MaybeUninit;
use std::ops::Range;

use super::emit::{join_indices, triangulate_faces, Buffer, Corners, Room, Shared, Tally};
use super::{Group, NONE};

pub(super) struct BySource {
    /// In order of first use.
    pub groups: Vec<Group>,
    /// The output vertex of each source vertex (`NONE` for one no triangle uses), when some
    /// are unused; the indices in `groups` are renumbered already.
    pub renumber: Option<Vec<u32>>,
    pub degenerate: usize,
    pub fallback: usize,
}

/// What one stretch of faces made.
struct Half {
    groups: Vec<Group>,
    /// Which source vertices its triangles use.
    used: Vec<bool>,
    degenerate: usize,
    fallback: usize,
}

/// The mesh's triangles over its source vertices, in two halves when `split` (same result);
/// `None` when some corner needs its normal by value.
pub(super) fn emit(s: &Shared, split: bool) -> Option<BySource> {
    let n = s.faces.len();
    let (mut a, b) = if split && n >= 2 {
        let mid = n / 2;
        let mut buffer = Buffer::new(s, mid);
        let (room_a, room_b) = buffer.rooms();
        let (a, b) = super::normals::both(|| walk(s, 0..mid, n, room_a), || walk(s, mid..n, n - mid, room_b));
        let ((mut a, in_a), (mut b, in_b)) = (a?, b?);
        let b_groups = std::mem::take(&mut b.groups);
        join_indices(buffer, in_a, in_b, &mut a.groups, b_groups, None);
        (a, Some(b))
    } else {
        let mut buffer = Buffer::new(s, n);
        let (room, _) = buffer.rooms();
        let (mut a, in_a) = walk(s, 0..n, n, room)?;
        join_indices(buffer, in_a, Some(0), &mut a.groups, Vec::new(), None);
        (a, None)
    };
    if let Some(b) = &b {
        for (x, y) in a.used.iter_mut().zip(&b.used) {
            *x |= *y;
        }
        a.degenerate += b.degenerate;
        a.fallback += b.fallback;
    }
    let renumber = match a.used.iter().all(|&u| u) {
        true => None,
        false => {
            let mut next = 0u32;
            let map: Vec<u32> = a
                .used
                .iter()
                .map(|&u| match u {
                    true => {
                        next += 1;
                        next - 1
                    }
                    false => NONE,
                })
                .collect();
            for g in &mut a.groups {
                renumber_in_place(&mut g.indices, &map);
            }
            Some(map)
        }
    };
    Some(BySource { groups: a.groups, renumber, degenerate: a.degenerate, fallback: a.fallback })
}

fn renumber_in_place(indices: &mut [u32], map: &[u32]) {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        indices.par_chunks_mut(1 << 16).for_each(|chunk| chunk.iter_mut().for_each(|i| *i = map[*i as usize]));
    }
    #[cfg(not(feature = "parallel"))]
    indices.iter_mut().for_each(|i| *i = map[*i as usize]);
}

/// The faces in `range` triangulated over source vertex numbers, into `room` while it lasts
/// (see `Buffer`); `None` at the first corner whose vertex has no smooth normal.
fn walk(s: &Shared, range: Range<usize>, reserve_faces: usize, room: Option<&mut [MaybeUninit<u32>]>) -> Option<(Half, Option<usize>)> {
    let mut used = vec![false; s.mesh.vertices.len()];
    let (mut groups, mut room, mut tally) = (Vec::new(), Room::new(room), Tally::default());
    let whole = triangulate_faces(s, range, reserve_faces, &mut Direct { s, used: &mut used }, &mut groups, &mut room, &mut tally);
    whole.then(|| (Half { groups, used, degenerate: tally.degenerate, fallback: tally.fallback }, Room::written(room)))
}

/// This pass's corners: their source vertex, marked used.
struct Direct<'a, 'm> {
    s: &'a Shared<'m>,
    used: &'a mut [bool],
}

impl Corners for Direct<'_, '_> {
    /// `None` if the vertex has no smooth normal.
    #[inline(always)]
    fn vertex(&mut self, _: usize, c: usize) -> Option<u32> {
        let v = self.s.mesh.corners[c].vertex as usize;
        self.used[v] = true;
        self.s.uniform[v].then_some(v as u32)
    }
}
