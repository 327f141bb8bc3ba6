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

use cobweb_codec::batches::try_in_batches;

use super::emit::{join_indices, put, Buffer, Room, Shared, QUAD_AC, QUAD_BD, TRIANGLE};
use super::{Group, NONE, SIMPLE_NO, SIMPLE_QUAD_02, SIMPLE_QUAD_13, SIMPLE_TRI};
use crate::triangulate::{Outcome, Triangulator};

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
    let mesh = s.mesh;
    let mut h = Half { groups: Vec::new(), used: vec![false; mesh.vertices.len()], degenerate: 0, fallback: 0 };
    let mut room = Room::new(room);
    let mut last_group: Option<(u16, usize)> = None;
    let mut tri = Triangulator::new();
    let (mut points, mut slots, mut rings, mut local, mut out_of_slot): (Vec<[f32; 3]>, Vec<u32>, Vec<usize>, Vec<[u32; 3]>, Vec<u32>) = Default::default();
    // The source vertex of corner slot `c`, marked used; `None` if it has no smooth normal.
    let vertex = |c: usize, used: &mut [bool]| -> Option<u32> {
        let v = mesh.corners[c].vertex as usize;
        used[v] = true;
        s.uniform[v].then_some(v as u32)
    };
    let whole: Result<(), ()> = try_in_batches(range, |batch| {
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
                        h.degenerate += 1;
                        continue;
                    }
                };
                let e = &mesh.faces[f.first as usize];
                let mut out = [0u32; 4];
                for (k, o) in out.iter_mut().enumerate().take(e.corner_count as usize) {
                    *o = vertex(e.first_corner as usize + k, &mut h.used).ok_or(())?;
                }
                for t in triangles {
                    put(&mut h.groups, &mut last_group, &mut room, f.material, reserve_faces, [out[t[0] as usize], out[t[1] as usize], out[t[2] as usize]]);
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
                Outcome::Degenerate => h.degenerate += 1,
                Outcome::Fallback => h.fallback += 1,
                Outcome::Triangulated => {}
            }
            if local.is_empty() {
                continue;
            }
            // Every corner of a face that makes triangles has its output vertex, as in the
            // chained pass, whether or not a triangle uses it.
            out_of_slot.clear();
            for &c in &slots {
                out_of_slot.push(vertex(c as usize, &mut h.used).ok_or(())?);
            }
            for t in &local {
                put(&mut h.groups, &mut last_group, &mut room, f.material, reserve_faces, [out_of_slot[t[0] as usize], out_of_slot[t[1] as usize], out_of_slot[t[2] as usize]]);
            }
        }
        Ok(())
    });
    whole.ok()?;
    Some((h, Room::written(room)))
}
