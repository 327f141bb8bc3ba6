//! Smooth normals per source vertex: each smoothed face's area normal summed onto its corners'
//! vertices, then normalised; and which vertices are *uniform*, where every smoothed face
//! around lies within half its crease angle of that mean (then any two lie within the crease
//! angle of each other, so every corner there gets the mean and only the others, creases,
//! need the per-corner search of pass 2).
//!
//! Big meshes sum their faces in two fixed halves that are added afterwards, on two threads
//! when there are two, in turn when not: the halves are fixed by the face count alone, so the
//! sums, and so the GLB, are the same bits whether the CLI or the viewer's WASM builds them.

use std::ops::Range;

use cobweb_codec::batches::in_batches;
use cobweb_codec::PolyMesh;

use super::{for_corners, normalized, FaceGeo, Faces, NormalMode, Shade};

/// From this many faces on, the sums are made in two halves.
pub(super) const HALVES_AT: usize = 1 << 15;

pub(super) struct VertexNormals {
    /// Unit smooth normal per source vertex (zero where no smoothed face touches it).
    pub normal: Vec<[f32; 3]>,
    pub uniform: Vec<bool>,
    /// Some touched vertex is not uniform.
    pub creases: bool,
}

fn both<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    #[cfg(feature = "parallel")]
    {
        rayon::join(a, b)
    }
    #[cfg(not(feature = "parallel"))]
    {
        (a(), b())
    }
}

pub(super) fn vertex_normals(mesh: &PolyMesh, faces: &Faces, geo: &[FaceGeo], shades: &[Shade], shade_index: &[u16]) -> VertexNormals {
    let nv = mesh.vertices.len();
    let smoothed = |fi: usize| shades[shade_index[fi] as usize].mode != NormalMode::Faceted;
    let n = faces.len();
    let halves = (n >= HALVES_AT).then_some(n / 2);

    // Area normals summed in face order.
    let sum = |range: Range<usize>| {
        let mut acc = vec![[0.0f32; 3]; nv];
        in_batches(range, |batch| {
            for fi in batch {
                if smoothed(fi) {
                    let a = geo[fi].normal;
                    for_corners(mesh, &faces.get(fi), |c| {
                        let s = &mut acc[mesh.corners[c].vertex as usize];
                        *s = [s[0] + a[0], s[1] + a[1], s[2] + a[2]];
                    });
                }
            }
        });
        acc
    };
    let mut normal = match halves {
        Some(mid) => {
            let (mut first, second) = both(|| sum(0..mid), || sum(mid..n));
            for (x, y) in first.iter_mut().zip(&second) {
                *x = [x[0] + y[0], x[1] + y[1], x[2] + y[2]];
            }
            first
        }
        None => sum(0..n),
    };
    let mut uniform = vec![false; nv];
    in_batches(0..nv, |batch| {
        for (s, u) in normal[batch.clone()].iter_mut().zip(uniform[batch].iter_mut()) {
            if let Some(unit) = normalized(*s) {
                *s = unit;
                *u = true;
            }
        }
    });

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
    let mut creases = false;
    let mut apply = |marks: &[bool]| {
        for (u, &m) in uniform.iter_mut().zip(marks) {
            if m && *u {
                *u = false;
                creases = true;
            }
        }
    };
    match halves {
        Some(mid) => {
            let (a, b) = both(|| creased(0..mid), || creased(mid..n));
            apply(&a);
            apply(&b);
        }
        None => apply(&creased(0..n)),
    }
    VertexNormals { normal, uniform, creases }
}
