//! Pass 1's per-face geometry ([`FaceGeo`]) and the smooth normals per source vertex: each
//! face's geometry is worked out where its area normal, if smoothed, is summed onto its
//! corners' vertices (one walk over the faces' corners and points, not two), then the sums
//! normalised; and which vertices are *uniform*, where every smoothed face around lies within
//! half its crease angle of that mean (then any two lie within the crease angle of each other,
//! so every corner there gets the mean and only the others, creases, need the per-corner search
//! of pass 2).
//!
//! Big meshes sum their faces in two fixed halves that are added afterwards, on two threads
//! when there are two, in turn when not: the halves are fixed by the face count alone, so the
//! sums, and so the GLB, are the same bits whether the CLI or the viewer's WASM builds them.

use std::mem::MaybeUninit;
use std::ops::Range;

use cobweb_codec::batches::in_batches;
use cobweb_codec::threshold::Threshold;
use cobweb_codec::PolyMesh;

use super::{face_geo, for_corners, normalized, FaceGeo, Faces, NormalMode, Shade};
use crate::triangulate::Triangulator;

/// From this many faces on, the sums (and the check for plain faces before them) are made in
/// two halves. The halves are added, which rounds otherwise than one sum in face order: every
/// build takes the same path.
pub(super) static HALVES_AT: Threshold = Threshold::new(1 << 15);

pub(super) struct VertexNormals {
    /// Unit smooth normal per source vertex (zero where no smoothed face touches it).
    pub normal: Vec<[f32; 3]>,
    pub uniform: Vec<bool>,
    /// Some touched vertex is not uniform.
    pub creases: bool,
}

pub(super) fn both<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    #[cfg(feature = "parallel")]
    {
        rayon::join(a, b)
    }
    #[cfg(not(feature = "parallel"))]
    {
        (a(), b())
    }
}

pub(super) fn geometry_and_normals(mesh: &PolyMesh, faces: &Faces, shades: &[Shade], shade_index: &[u16]) -> (Vec<FaceGeo>, VertexNormals) {
    let nv = mesh.vertices.len();
    let smoothed = |fi: usize| shades[shade_index[fi] as usize].mode != NormalMode::Faceted;
    let n = faces.len();
    let halves = (n >= HALVES_AT.get()).then_some(n / 2);

    // Each face's geometry into its slot (`slots` starts at face `range.start`), and the area
    // normals of the smoothed ones summed in face order.
    let sum = |range: Range<usize>, slots: &mut [MaybeUninit<FaceGeo>]| {
        let mut acc = vec![[0.0f32; 3]; nv];
        let (mut tri, mut local, mut points) = (Triangulator::new(), Vec::with_capacity(2), Vec::new());
        let start = range.start;
        in_batches(range, |batch| {
            for fi in batch {
                let f = faces.get(fi);
                let g = face_geo(mesh, &f, &mut tri, &mut local, &mut points);
                slots[fi - start].write(g);
                if smoothed(fi) {
                    let a = g.normal;
                    for_corners(mesh, &f, |c| {
                        let s = &mut acc[mesh.corners[c].vertex as usize];
                        *s = [s[0] + a[0], s[1] + a[1], s[2] + a[2]];
                    });
                }
            }
        });
        acc
    };
    let mut geo: Vec<FaceGeo> = Vec::with_capacity(n);
    let slots = &mut geo.spare_capacity_mut()[..n];
    let (mut normal, second) = match halves {
        Some(mid) => {
            let (s1, s2) = slots.split_at_mut(mid);
            let (first, second) = both(|| sum(0..mid, s1), || sum(mid..n, s2));
            (first, Some(second))
        }
        None => (sum(0..n, slots), None),
    };
    // SAFETY: the ranges summed cover the faces 0..n, and each face's slot was written there.
    unsafe { geo.set_len(n) };
    // The halves added and the sums made unit vectors in one pass, itself in two halves (of
    // the vertices: each vertex's result depends on that vertex alone).
    let mut uniform = vec![false; nv];
    let unit = |normal: &mut [[f32; 3]], second: Option<&[[f32; 3]]>, uniform: &mut [bool]| {
        in_batches(0..normal.len(), |batch| {
            for v in batch {
                let mut s = normal[v];
                if let Some(y) = second {
                    s = [s[0] + y[v][0], s[1] + y[v][1], s[2] + y[v][2]];
                }
                match normalized(s) {
                    Some(u) => (normal[v], uniform[v]) = (u, true),
                    None => normal[v] = s,
                }
            }
        });
    };
    match halves {
        Some(_) => {
            let mid = nv / 2;
            let (n1, n2) = normal.split_at_mut(mid);
            let (u1, u2) = uniform.split_at_mut(mid);
            let (s1, s2) = second.as_deref().map_or((None, None), |s| (Some(&s[..mid]), Some(&s[mid..])));
            both(|| unit(n1, s1, u1), || unit(n2, s2, u2));
        }
        None => unit(&mut normal, second.as_deref(), &mut uniform),
    }
    drop(second);

    // Vertices some smoothed face around leans away from beyond half its crease angle.
    let creased = |range: Range<usize>| {
        let mut marks = vec![false; nv];
        in_batches(range, |batch| {
            for fi in batch {
                if smoothed(fi) && geo[fi].normal != [0.0; 3] {
                    let (u, need) = (geo[fi].unit(), shades[shade_index[fi] as usize].half_cos);
                    for_corners(mesh, &faces.get(fi), |c| {
                        let v = mesh.corners[c].vertex as usize;
                        let m = normal[v];
                        if u[0] * m[0] + u[1] * m[1] + u[2] * m[2] < need {
                            marks[v] = true;
                        }
                    });
                }
            }
        });
        marks
    };
    let (a, b) = match halves {
        Some(mid) => {
            let (a, b) = both(|| creased(0..mid), || creased(mid..n));
            (a, Some(b))
        }
        None => (creased(0..n), None),
    };
    let mut creases = false;
    in_batches(0..nv, |batch| {
        for v in batch {
            if uniform[v] && (a[v] || b.as_ref().is_some_and(|b| b[v])) {
                uniform[v] = false;
                creases = true;
            }
        }
    });
    (geo, VertexNormals { normal, uniform, creases })
}
