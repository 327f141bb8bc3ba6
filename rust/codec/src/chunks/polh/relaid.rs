//! A binary mesh whose counts or lists before its faces damage broke (a vertex or UV count
//! zeroed, a run of bytes lost or added inside the vertex list), its lists found by what they
//! hold rather than by their counts, the way a careful person would lay them out again:
//!
//! - the face list is the first place from which exactly as many plausible faces as the u32
//!   before it says read to where the chunk's tail begins;
//! - the UV list is the one before it whose count leads exactly there (or, that count damaged
//!   too, the one the vertex count leads to);
//! - the vertices are what lies between the node and the UV count: in place when the vertex
//!   count fills it exactly, or when a damaged count is the only fault; with bytes lost or added
//!   among them, read from the front up to the damage and from the back after it, the damage
//!   put where the mesh's edges are shortest (a vertex read out of step is far from its
//!   neighbours).
//!
//! The work is bounded by the chunk's length, so that no input can make the search slow.

use super::binary::{tail, FaceList, Plausible};
use crate::binary::cursor::{f32_at, Cursor};
use crate::binary::node::read_prefix;
use crate::model::*;

/// How far the bytes between the node and the UVs may be from the vertex count's: at most a
/// few disk sectors lost or added.
const MOST_SHIFT: usize = 4096;

/// The mesh with its lists found by content, and what was read; `None` when no layout of lists
/// that reads is found.
pub fn read_relaid(cur: &mut Cursor, minor: u16) -> Option<(PolyMesh, String)> {
    let node = read_prefix(cur).ok()?;
    let p = cur.pos();
    let file = cur.file();
    let end = p + cur.remaining();
    let (has_flags, has_radiosity) = tail(minor);
    let faces_end = end.checked_sub(4 * usize::from(has_flags) + 2 * usize::from(has_radiosity))?;
    if faces_end < p + 12 {
        return None;
    }
    let data = &file[..faces_end];
    let u32_at = |at: usize| u32::from_le_bytes([file[at], file[at + 1], file[at + 2], file[at + 3]]) as usize;
    let declared_vertices = u32_at(p);

    // The face list: the first count followed by exactly that many faces, ending at the tail.
    let room = faces_end - p;
    let probe = FaceList::new(Plausible::new(room / 12 + 1, room / 8 + 1));
    let mut budget = 4 * room + (1 << 20);
    let (f, nf) = (p + 8..=faces_end - 4).find_map(|f| {
        let nf = u32_at(f);
        (nf > 0 && nf.saturating_mul(3) <= faces_end - f - 4 && probe.reads_exactly(data, f + 4, nf, &mut budget)).then_some((f, nf))
    })?;
    let mut list = FaceList::new(Plausible::new(room / 12 + 1, room / 8 + 1));
    let mut q = f + 4;
    while q < faces_end {
        q += list.push(data, q)?;
    }
    let FaceList { faces, corners, .. } = list;
    let max_vertex = corners.iter().map(|c| c.vertex).max().unwrap_or(-1);
    let max_uv = corners.iter().map(|c| c.uv).max().unwrap_or(-1);
    let need_vertices = usize::try_from(max_vertex + 1).ok()?;
    let need_uvs = usize::try_from(max_uv + 1).ok()?;

    // The UV count: one that leads exactly to the face count and holds every UV the faces
    // name; the nearest to where the vertex count puts it.
    // (Counts are damaged here: every product is checked, for 32-bit targets too.)
    let declared_bytes = declared_vertices.checked_mul(12);
    let expected_u = declared_bytes.and_then(|n| (p + 4).checked_add(n));
    let leads = |u: usize| u32_at(u).checked_mul(8).is_some_and(|n| n == f - u - 4) && u32_at(u) >= need_uvs;
    let found_u = (p + 4..=f - 4).filter(|&u| leads(u)).min_by_key(|&u| expected_u.map_or(usize::MAX, |e| e.abs_diff(u)));
    let (u, nuv, uv_count_damaged) = match found_u {
        Some(u) => (u, u32_at(u), false),
        // The UV count damaged too: the UVs are what lies between the vertex count's end and the
        // faces, when that is a whole number of them.
        None => {
            let u = expected_u.filter(|&u| u + 4 <= f && (f - u - 4).is_multiple_of(8) && (f - u - 4) / 8 >= need_uvs)?;
            (u, (f - u - 4) / 8, true)
        }
    };
    let uvs: Vec<Vec2> = file[u + 4..f].chunks_exact(8).map(|c| [f32_at(c, 0), f32_at(c, 4)]).collect();

    // The vertices, between the vertex count and the UV count.
    let span = u - p - 4;
    let in_place = |n: usize| -> Vec<Vec3> { file[p + 4..p + 4 + 12 * n].chunks_exact(12).map(|c| [f32_at(c, 0), f32_at(c, 4), f32_at(c, 8)]).collect() };
    let (vertices, how) = if declared_bytes == Some(span) {
        (in_place(declared_vertices), format!("all {declared_vertices} vertices"))
    } else if let Some(bytes) = declared_bytes.filter(|&b| declared_vertices >= need_vertices && b.abs_diff(span) <= MOST_SHIFT) {
        let (vertices, split) = around_damage(file, p + 4, u, declared_vertices, &faces, &corners);
        let (n, more) = (span.abs_diff(bytes), if span < bytes { "lost" } else { "added" });
        (vertices, format!("{declared_vertices} vertices, {n} byte{} {more} among them, read in step up to vertex {split} and from the end after it", if n == 1 { "" } else { "s" }))
    } else if span.is_multiple_of(12) && span / 12 >= need_vertices {
        (in_place(span / 12), format!("{} vertices (its vertex count, {declared_vertices}, cannot be right)", span / 12))
    } else {
        return None;
    };
    let uv_said = if uv_count_damaged { format!("{nuv} UVs (their count cannot be right)") } else { format!("{nuv} UVs") };
    let t = &file[faces_end..end];
    let draw_flags = has_flags.then(|| u32::from_le_bytes([t[0], t[1], t[2], t[3]]));
    let radiosity_quality = has_radiosity.then(|| {
        let at = 4 * usize::from(has_flags);
        i16::from_le_bytes([t[at], t[at + 1]])
    });
    let read = format!("its lists found by their content: {how}, {uv_said}, all {nf} faces from byte {}", f + 4);
    Some((PolyMesh { node, vertices, uvs, faces, corners, draw_flags, radiosity_quality }, read))
}

/// `n` vertices from the bytes `start..end`, which are not `12 n` long: vertex `i` read in
/// step from the front for `i` below the split and from the back (ending at `end`) from it on,
/// with the split where the faces' edges are shortest in all. Returns the vertices and the split.
fn around_damage(file: &[u8], start: usize, end: usize, n: usize, faces: &[FaceEntry], corners: &[Corner]) -> (Vec<Vec3>, usize) {
    let at = |pos: Option<usize>| -> Option<Vec3> { pos.filter(|&q| q >= start && q + 12 <= end).map(|q| [f32_at(file, q), f32_at(file, q + 4), f32_at(file, q + 8)]) };
    let front: Vec<Option<Vec3>> = (0..n).map(|i| at(Some(start + 12 * i))).collect();
    let back: Vec<Option<Vec3>> = (0..n).map(|i| at(end.checked_sub(12 * (n - i)))).collect();
    // The edges, as each vertex's neighbours (compressed rows: `first[v]..first[v + 1]`).
    let mut degree = vec![0u32; n + 1];
    let mut edges = Vec::with_capacity(corners.len());
    for face in faces {
        let ring = &corners[face.first_corner as usize..][..usize::from(face.corner_count)];
        for (k, a) in ring.iter().enumerate() {
            let b = ring[(k + 1) % ring.len()];
            let (a, b) = (a.vertex as usize, b.vertex as usize);
            if a != b && a < n && b < n {
                edges.push((a, b));
                degree[a] += 1;
                degree[b] += 1;
            }
        }
    }
    let mut first = vec![0usize; n + 1];
    for v in 0..n {
        first[v + 1] = first[v] + degree[v] as usize;
    }
    let mut fill = first.clone();
    let mut neighbours = vec![0usize; first[n]];
    for &(a, b) in &edges {
        neighbours[fill[a]] = b;
        fill[a] += 1;
        neighbours[fill[b]] = a;
        fill[b] += 1;
    }
    // A vertex that cannot be read in that step, or reads as nothing like a coordinate, makes
    // a broken edge; the split with the fewest broken edges, then the shortest, is taken. (The
    // two are summed apart: lengths added to and taken from a huge stand-in would drown.)
    let length = |a: Option<Vec3>, b: Option<Vec3>| -> (i64, f64) {
        match (a, b) {
            (Some(a), Some(b)) => {
                let d = (0..3).map(|k| f64::from(a[k]) - f64::from(b[k])).map(|d| d * d).sum::<f64>().sqrt();
                if d.is_finite() && d < 1e9 { (0, d) } else { (1, 0.0) }
            }
            _ => (1, 0.0),
        }
    };
    let add = |x: (i64, f64), y: (i64, f64)| (x.0 + y.0, x.1 + y.1);
    // Split 0: every vertex from the back. Moving the split past vertex s changes only the
    // edges at s.
    let pos = |v: usize, split: usize| if v < split { front[v] } else { back[v] };
    let mut cost = edges.iter().map(|&(a, b)| length(back[a], back[b])).fold((0, 0.0), add);
    let (mut best, mut best_cost) = (0, cost);
    for s in 0..n {
        let others = &neighbours[first[s]..first[s + 1]];
        let before = others.iter().map(|&b| length(back[s], pos(b, s))).fold((0, 0.0), add);
        let after = others.iter().map(|&b| length(front[s], pos(b, s + 1))).fold((0, 0.0), add);
        cost = (cost.0 + after.0 - before.0, cost.1 + after.1 - before.1);
        if cost.0 < best_cost.0 || (cost.0 == best_cost.0 && cost.1 < best_cost.1) {
            (best, best_cost) = (s + 1, cost);
        }
    }
    let vertices = (0..n).map(|v| pos(v, best).unwrap_or([0.0; 3])).collect();
    (vertices, best)
}
