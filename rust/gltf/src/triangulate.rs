//! Faces → triangles. Triangles and convex quads take a fast path (the benchmark sphere is
//! half a million quads); everything else — concave n-gons, faces with holes, collinear and
//! repeated points — goes through spade's constrained Delaunay triangulation in the face's own
//! plane (bulk-loaded past 256 corners), with the outline and hole edges as constraints. Which
//! triangles are inside is told by a flood from the convex hull that flips side at every
//! constraint, in time linear in the triangles; the even-odd test of each triangle against every
//! edge decides only small faces whose constraints are in doubt (self-crossing, shared edges).
//!
//! Comparisons are written `!(x > y)` on purpose: NaN must fail them.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::collections::{HashMap, HashSet};

use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};

use cobweb_codec::threshold::Threshold;

/// Faces of more corners than this are bulk-loaded into a triangulation of their own.
static BULK_ABOVE: Threshold = Threshold::new(256);

/// Fuzzing builds only: faces of more than `corners` corners are bulk-loaded (see
/// `cobweb_codec::threshold`), so that small fuzz inputs take the big faces' path; 0 restores
/// the usual 256.
#[cfg(fuzzing)]
pub fn bulk_load_above(corners: usize) {
    BULK_ABOVE.lower(corners);
}
/// Corners × triangles up to which a doubtful face is decided by the even-odd test (some 350
/// corners: past that, a file of such faces would cost thousands of steps per byte).
const EVEN_ODD_BUDGET: usize = 250_000;

/// How a face came out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    Triangulated,
    /// Zero area or fewer than three distinct points: nothing emitted.
    Degenerate,
    /// The CDT could not take the face (non-finite or self-crossing input); a fan was emitted.
    Fallback,
}

/// Reusable scratch space, so that triangulating a million faces allocates nothing per face.
pub struct Triangulator {
    cdt: ConstrainedDelaunayTriangulation<Point2<f64>>,
    flat: Vec<[f64; 2]>,
    corner_of_handle: Vec<u32>,
    handles: Vec<spade::handles::FixedVertexHandle>,
}

impl Default for Triangulator {
    fn default() -> Self {
        Self::new()
    }
}

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn len2(a: V3) -> f64 {
    dot(a, a)
}
fn f64s(p: [f32; 3]) -> V3 {
    [p[0] as f64, p[1] as f64, p[2] as f64]
}

/// Newell's normal of a ring: its length is twice the ring's area, its direction follows the
/// ring's winding by the right-hand rule.
pub fn newell(points: &[[f32; 3]]) -> V3 {
    let mut n = [0.0; 3];
    let Some(&last) = points.last() else { return n };
    let mut prev = f64s(last);
    for p in points {
        let (a, b) = (prev, f64s(*p));
        prev = b;
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    n
}

/// Area below which a face counts as flat: relative to its size, at f32 precision.
fn is_negligible(area2: f64, extent2: f64) -> bool {
    !(area2.is_finite() && area2 > extent2 * 1e-12 && area2 > 0.0)
}

impl Triangulator {
    pub fn new() -> Triangulator {
        Triangulator { cdt: ConstrainedDelaunayTriangulation::new(), flat: Vec::new(), corner_of_handle: Vec::new(), handles: Vec::new() }
    }

    /// Triangulates one face. `points` holds the outline's corners followed by each hole's;
    /// `rings` their lengths (outline first). Triangles are pushed as indices into `points`,
    /// counter-clockwise around the outline's right-hand-rule normal.
    pub fn face(&mut self, points: &[[f32; 3]], rings: &[usize], out: &mut Vec<[u32; 3]>) -> Outcome {
        let outline = rings.first().copied().unwrap_or(0).min(points.len());
        if outline < 3 {
            return Outcome::Degenerate;
        }
        if rings.len() == 1 && outline == 3 {
            if !triangle_has_area(&[points[0], points[1], points[2]]) {
                return Outcome::Degenerate;
            }
            out.push([0, 1, 2]);
            return Outcome::Triangulated;
        }
        if rings.len() == 1 && outline == 4 {
            if let Some(diagonal) = convex_quad(&[points[0], points[1], points[2], points[3]]) {
                out.extend_from_slice(&diagonal.triangles());
                return Outcome::Triangulated;
            }
        }
        self.general(points, rings, outline, out)
    }

    /// Any face, through the constrained Delaunay triangulation (a fan where that fails).
    pub(crate) fn general(&mut self, points: &[[f32; 3]], rings: &[usize], outline: usize, out: &mut Vec<[u32; 3]>) -> Outcome {
        let normal = newell(&points[..outline]);
        let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
        for p in &points[..outline] {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k] as f64);
                hi[k] = hi[k].max(p[k] as f64);
            }
        }
        let extent = len2(sub(hi, lo));
        if is_negligible(len2(normal), extent * extent) {
            return Outcome::Degenerate;
        }
        let n = {
            let l = len2(normal).sqrt();
            [normal[0] / l, normal[1] / l, normal[2] / l]
        };
        // A basis (u, v) of the face's plane with u × v = n, so 2-D counter-clockwise is
        // counter-clockwise around n.
        let helper = if n[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
        let u = {
            let c = cross(helper, n);
            let l = len2(c).sqrt();
            [c[0] / l, c[1] / l, c[2] / l]
        };
        let v = cross(n, u);
        let size = extent.sqrt().max(f64::MIN_POSITIVE);
        self.flat.clear();
        for p in points {
            let d = sub(f64s(*p), lo);
            self.flat.push([dot(d, u) / size, dot(d, v) / size]);
        }
        let before = out.len();
        if self.cdt_into(rings, out).is_none() || out.len() == before {
            out.truncate(before);
            return self.fan(points, outline, out);
        }
        Outcome::Triangulated
    }

    fn cdt_into(&mut self, rings: &[usize], out: &mut Vec<[u32; 3]>) -> Option<()> {
        // Whether the constraints may not tell inside from outside alone: an edge that could
        // not be added (it crosses another), or one shared by two rings.
        let doubtful = if self.flat.len() > BULK_ABOVE.get() { self.bulk_load(rings)? } else { self.insert_one_by_one(rings)? };
        let parity = self.parity_by_flood(doubtful);
        for face in self.cdt.inner_faces() {
            let inside = match &parity {
                Some(p) => p[face.fix().index()] == 1,
                None => {
                    let [a, b, c] = face.positions();
                    inside_even_odd(&self.flat, rings, [(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0])
                }
            };
            if inside {
                let vs = face.vertices();
                out.push([
                    self.corner_of_handle[vs[0].fix().index()],
                    self.corner_of_handle[vs[1].fix().index()],
                    self.corner_of_handle[vs[2].fix().index()],
                ]);
            }
        }
        Some(())
    }

    /// The points one at a time into the reused triangulation, then the ring edges.
    fn insert_one_by_one(&mut self, rings: &[usize]) -> Option<bool> {
        self.cdt.clear();
        self.corner_of_handle.clear();
        self.handles.clear();
        for (i, p) in self.flat.iter().enumerate() {
            let h = self.cdt.insert(Point2::new(p[0], p[1])).ok()?;
            // Repeated points come back as the handle already there; the first corner keeps it.
            if h.index() == self.corner_of_handle.len() {
                self.corner_of_handle.push(i as u32);
            }
            self.handles.push(h);
        }
        let mut doubtful = false;
        let mut start = 0;
        for &len in rings {
            let end = (start + len).min(self.handles.len());
            for i in start..end {
                let a = self.handles[i];
                let b = self.handles[if i + 1 == end { start } else { i + 1 }];
                if a == b {
                    continue;
                }
                if self.cdt.exists_constraint(a, b) {
                    doubtful = true;
                } else if self.cdt.try_add_constraint(a, b).is_empty() {
                    // Self-crossing outlines would make add_constraint panic; try_ refuses.
                    doubtful = true;
                }
            }
            start = end;
        }
        Some(doubtful)
    }

    /// Big faces: spade's bulk load, which sorts the points first. One at a time, a 60,000-gon
    /// whose corners zigzag took seconds of edge flips.
    fn bulk_load(&mut self, rings: &[usize]) -> Option<bool> {
        self.corner_of_handle.clear();
        self.handles.clear();
        // spade drops repeated points itself, shifting the indices after them; dropping them
        // here keeps each corner's vertex known.
        let mut first_of: HashMap<[u64; 2], usize> = HashMap::with_capacity(self.flat.len());
        let mut unique = Vec::with_capacity(self.flat.len());
        for (i, p) in self.flat.iter().enumerate() {
            let k = *first_of.entry([p[0].to_bits(), p[1].to_bits()]).or_insert_with(|| {
                unique.push(Point2::new(p[0], p[1]));
                self.corner_of_handle.push(i as u32);
                unique.len() - 1
            });
            self.handles.push(spade::handles::FixedVertexHandle::from_index(k));
        }
        let mut doubtful = false;
        let mut seen = HashSet::with_capacity(self.flat.len());
        let mut edges = Vec::with_capacity(self.flat.len());
        let mut start = 0;
        for &len in rings {
            let end = (start + len).min(self.handles.len());
            for i in start..end {
                let (a, b) = (self.handles[i].index(), self.handles[if i + 1 == end { start } else { i + 1 }].index());
                if a == b {
                    continue;
                }
                if seen.insert((a.min(b), a.max(b))) {
                    edges.push([a, b]);
                } else {
                    doubtful = true;
                }
            }
            start = end;
        }
        self.cdt = ConstrainedDelaunayTriangulation::try_bulk_load_cdt(unique, edges, |_| doubtful = true).ok()?;
        Some(doubtful)
    }

    /// Inside or outside for every face at once (1 inside, by face index): the region outside
    /// every ring touches the convex hull, and each constraint edge crossed flips the side.
    /// The even-odd test of each triangle against every edge gives the same for well-made
    /// faces, but costs triangles × edges: 8 s for one 60,000-gon. `None` when the flood met a
    /// face both ways, or `doubtful` said it may: then the test decides, if the face is small
    /// enough for it, else the flood's answer stands.
    fn parity_by_flood(&self, doubtful: bool) -> Option<Vec<u8>> {
        const UNSEEN: u8 = u8::MAX;
        let mut parity = vec![UNSEEN; self.cdt.num_all_faces()];
        let mut stack = Vec::new();
        let mut consistent = true;
        let mut reach = |parity: &mut Vec<u8>, stack: &mut Vec<_>, face: spade::handles::FixedFaceHandle<spade::handles::InnerTag>, side: u8| {
            let seen = &mut parity[face.index()];
            if *seen == UNSEEN {
                *seen = side;
                stack.push(face);
            } else if *seen != side {
                consistent = false;
            }
        };
        for face in self.cdt.inner_faces() {
            for edge in face.adjacent_edges() {
                if edge.rev().face().is_outer() {
                    reach(&mut parity, &mut stack, face.fix(), u8::from(edge.is_constraint_edge()));
                }
            }
        }
        while let Some(f) = stack.pop() {
            let side = parity[f.index()];
            for edge in self.cdt.face(f).adjacent_edges() {
                if let Some(next) = edge.rev().face().as_inner() {
                    reach(&mut parity, &mut stack, next.fix(), side ^ u8::from(edge.is_constraint_edge()));
                }
            }
        }
        let small = self.flat.len().saturating_mul(self.cdt.num_inner_faces()) <= EVEN_ODD_BUDGET;
        if (doubtful || !consistent) && small {
            return None;
        }
        Some(parity)
    }

    fn fan(&mut self, points: &[[f32; 3]], outline: usize, out: &mut Vec<[u32; 3]>) -> Outcome {
        let a = f64s(points[0]);
        for i in 1..outline - 1 {
            let (b, c) = (f64s(points[i]), f64s(points[i + 1]));
            if len2(cross(sub(b, a), sub(c, a))) > 0.0 {
                out.push([0, i as u32, i as u32 + 1]);
            }
        }
        Outcome::Fallback
    }
}

/// Even-odd point-in-polygon over all rings at once: inside the outline and outside every hole.
fn inside_even_odd(flat: &[[f64; 2]], rings: &[usize], p: [f64; 2]) -> bool {
    let mut inside = false;
    let mut start = 0;
    for &len in rings {
        let end = (start + len).min(flat.len());
        for i in start..end {
            let a = flat[i];
            let b = flat[if i + 1 == end { start } else { i + 1 }];
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if p[0] < x {
                    inside = !inside;
                }
            }
        }
        start = end;
    }
    inside
}

/// The diagonal a strictly convex quad is split along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Diagonal {
    /// Corners 0–2: triangles (0, 1, 2) and (0, 2, 3).
    AC,
    /// Corners 1–3: triangles (1, 2, 3) and (1, 3, 0).
    BD,
}

impl Diagonal {
    pub(crate) const fn triangles(self) -> [[u32; 3]; 2] {
        match self {
            Diagonal::AC => [[0, 1, 2], [0, 2, 3]],
            Diagonal::BD => [[1, 2, 3], [1, 3, 0]],
        }
    }
}

/// The larger of two numbers by one comparison: `f32::max` and `f64::max` are calls to libm in
/// WASM (its own `max` instruction treats NaN differently), made here once per face. Where this
/// is used a NaN fails the test that follows whichever number is returned.
#[inline]
fn larger<T: PartialOrd>(a: T, b: T) -> T {
    if a > b { a } else { b }
}

/// Whether a triangle has an area that is not negligible beside its size (see `is_negligible`).
pub(crate) fn triangle_has_area(points: &[[f32; 3]; 3]) -> bool {
    let [a, b, c] = [f64s(points[0]), f64s(points[1]), f64s(points[2])];
    let extent = larger(larger(len2(sub(b, a)), len2(sub(c, b))), len2(sub(a, c)));
    !is_negligible(len2(cross(sub(b, a), sub(c, a))), extent * extent)
}

/// How a strictly convex quad is split: along the Delaunay diagonal (the one whose opposite
/// angles sum to at most π); `None` when the quad is not strictly convex. In f32: this runs
/// once per quad of the benchmark sphere.
pub(crate) fn convex_quad(p: &[[f32; 3]; 4]) -> Option<Diagonal> {
    let s = |a: [f32; 3], b: [f32; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let x = |a: [f32; 3], b: [f32; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let d = |a: [f32; 3], b: [f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // Twice the area, along the normal: the diagonals' cross product.
    let (d02, d13) = (s(p[2], p[0]), s(p[3], p[1]));
    let n = x(d02, d13);
    let nn = d(n, n);
    let extent = larger(d(d02, d02), d(d13, d13));
    if !(nn.is_finite() && nn > extent * extent * 1e-10) {
        return None;
    }
    let e = [s(p[1], p[0]), s(p[2], p[1]), s(p[3], p[2]), s(p[0], p[3])];
    // turn[i]: the turn at corner i + 1, positive when convex; it is also sin × |n| there.
    let mut turn = [0.0f32; 4];
    for i in 0..4 {
        turn[i] = d(x(e[i], e[(i + 1) % 4]), n);
        if !(turn[i] > nn * 1e-6) {
            return None;
        }
    }
    // At b (= corner 1) and d (= corner 3): sin ∝ turn, cos = −(incoming · outgoing).
    let (sb, cb) = (turn[0], -d(e[0], e[1]));
    let (sd, cd) = (turn[2], -d(e[2], e[3]));
    // sin(angle b + angle d) ≥ 0 ⇔ the sum is ≤ π ⇔ diagonal a–c is Delaunay.
    Some(if sb * cd + cb * sd >= 0.0 { Diagonal::AC } else { Diagonal::BD })
}

#[cfg(test)]
#[path = "triangulate_tests.rs"]
mod tests;
