use super::*;

fn regular(n: usize, r: f32, z: f32) -> Vec<[f32; 3]> {
    (0..n)
        .map(|i| {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            [r * a.cos(), r * a.sin(), z]
        })
        .collect()
}

fn centroid(points: &[[f32; 3]], t: [u32; 3]) -> [f32; 3] {
    let mut c = [0.0; 3];
    for &i in &t {
        for k in 0..3 {
            c[k] += points[i as usize][k] / 3.0;
        }
    }
    c
}

fn area(points: &[[f32; 3]], tris: &[[u32; 3]]) -> f64 {
    tris.iter()
        .map(|t| {
            let p = |i: u32| f64s(points[i as usize]);
            len2(cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0])))).sqrt() / 2.0
        })
        .sum()
}

fn all_face_along(points: &[[f32; 3]], tris: &[[u32; 3]], n: V3) -> bool {
    tris.iter().all(|t| {
        let p = |i: u32| f64s(points[i as usize]);
        dot(cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0]))), n) > 0.0
    })
}

#[test]
fn a_simple_ngon_gives_n_minus_2_triangles() {
    let mut t = Triangulator::new();
    for n in 3..12 {
        let pts = regular(n, 1.0, 0.5);
        let mut out = Vec::new();
        assert_eq!(t.face(&pts, &[n], &mut out), Outcome::Triangulated);
        assert_eq!(out.len(), n - 2, "{n}-gon");
        assert!(all_face_along(&pts, &out, [0.0, 0.0, 1.0]), "{n}-gon keeps the outline's winding");
    }
}

#[test]
fn a_hole_is_left_empty() {
    // A square with a square hole, in a tilted plane, to exercise the plane projection.
    let tilt = |x: f32, y: f32| [x, y * 0.8, y * 0.6];
    let outer = [tilt(-2.0, -2.0), tilt(2.0, -2.0), tilt(2.0, 2.0), tilt(-2.0, 2.0)];
    // trueSpace lists holes the other way round, but the even-odd test does not care.
    let hole = [tilt(-1.0, -1.0), tilt(-1.0, 1.0), tilt(1.0, 1.0), tilt(1.0, -1.0)];
    let pts: Vec<[f32; 3]> = outer.iter().chain(hole.iter()).copied().collect();
    let mut out = Vec::new();
    assert_eq!(Triangulator::new().face(&pts, &[4, 4], &mut out), Outcome::Triangulated);
    assert_eq!(out.len(), 8, "a square ring is 8 triangles");
    for t in &out {
        let c = centroid(&pts, *t);
        let (x, y) = (c[0], c[1] / 0.8);
        assert!(!(x.abs() < 1.0 && y.abs() < 1.0), "triangle {t:?} has its centroid inside the hole");
    }
    assert!((area(&pts, &out) - 12.0).abs() < 1e-4, "ring area 16 − 4");
}

#[test]
fn a_concave_polygon_is_triangulated_inside_its_outline() {
    // An arrow / chevron: a fan from corner 0 would cover the notch.
    let pts = vec![[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [4.0, 4.0, 0.0], [2.0, 1.0, 0.0], [0.0, 4.0, 0.0]];
    let mut out = Vec::new();
    assert_eq!(Triangulator::new().face(&pts, &[5], &mut out), Outcome::Triangulated);
    assert_eq!(out.len(), 3);
    let outline_area = 16.0 - 0.5 * 4.0 * 3.0;
    assert!((area(&pts, &out) - outline_area).abs() < 1e-5);
    for t in &out {
        let c = centroid(&pts, *t);
        let notch = c[1] > 1.0 && (c[0] - 2.0).abs() < (c[1] - 1.0) * 2.0 / 3.0;
        assert!(!notch, "triangle {t:?} lies in the notch");
    }
}

#[test]
fn collinear_and_repeated_points_are_handled() {
    let pts = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 0.0, 0.0], [2.0, 2.0, 0.0], [0.0, 2.0, 0.0]];
    let mut out = Vec::new();
    assert_eq!(Triangulator::new().face(&pts, &[6], &mut out), Outcome::Triangulated);
    assert!((area(&pts, &out) - 4.0).abs() < 1e-5);
    assert!(out.iter().all(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2]));
}

#[test]
fn degenerate_faces_give_nothing() {
    let mut t = Triangulator::new();
    let mut out = Vec::new();
    let line = [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]];
    assert_eq!(t.face(&line, &[3], &mut out), Outcome::Degenerate);
    let same = [[1.0, 2.0, 3.0]; 5];
    assert_eq!(t.face(&same, &[5], &mut out), Outcome::Degenerate);
    assert_eq!(t.face(&same[..2], &[2], &mut out), Outcome::Degenerate);
    assert!(out.is_empty());
}

#[test]
fn non_finite_points_never_panic() {
    let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [f32::NAN, 1.0, 0.0], [0.0, 1.0, 0.0], [0.5, f32::INFINITY, 0.0]];
    let mut out = Vec::new();
    let outcome = Triangulator::new().face(&pts, &[5], &mut out);
    assert_ne!(outcome, Outcome::Triangulated);
}

#[test]
fn a_self_crossing_outline_never_panics() {
    let pts = [[0.0, 0.0, 0.0], [2.0, 2.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [1.0, 3.0, 0.0]];
    let mut out = Vec::new();
    Triangulator::new().face(&pts, &[5], &mut out);
    assert!(out.iter().flatten().all(|&i| (i as usize) < pts.len()));
}

#[test]
fn convex_quads_split_along_the_delaunay_diagonal() {
    // A kite: long diagonal 0–2; the Delaunay split uses the short one (1–3).
    let pts = [[0.0, 0.0, 0.0], [1.0, -0.3, 0.0], [2.0, 0.0, 0.0], [1.0, 0.3, 0.0]];
    let mut out = Vec::new();
    assert_eq!(Triangulator::new().face(&pts, &[4], &mut out), Outcome::Triangulated);
    assert_eq!(out, vec![[1, 2, 3], [1, 3, 0]]);
    assert!(all_face_along(&pts, &out, [0.0, 0.0, 1.0]));
}

/// Shoelace area of a ring in the z = const plane.
fn ring_area(ring: &[[f32; 3]]) -> f64 {
    let n = ring.len();
    (0..n).map(|i| ring[i][0] as f64 * ring[(i + 1) % n][1] as f64 - ring[(i + 1) % n][0] as f64 * ring[i][1] as f64).sum::<f64>().abs() / 2.0
}

/// A star-shaped ring of `n` corners around `centre`, radii in `r` (counter-clockwise).
fn star(rng: &mut u64, centre: [f32; 2], n: usize, r: (f32, f32)) -> Vec<[f32; 3]> {
    (0..n)
        .map(|i| {
            *rng ^= *rng << 13;
            *rng ^= *rng >> 7;
            *rng ^= *rng << 17;
            let t = (*rng >> 40) as f32 / (1u64 << 24) as f32;
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            let radius = r.0 + (r.1 - r.0) * t;
            [centre[0] + radius * a.cos(), centre[1] + radius * a.sin(), 0.0]
        })
        .collect()
}

#[test]
fn a_60000_gon_gives_n_minus_2_triangles_covering_it() {
    // Bulk-loaded and told inside from outside by the flood: the even-odd test of every
    // triangle against every edge took 8 s here, and its centroids misjudged slivers (60,104).
    let pts = regular(60_000, 1.0, 0.0);
    let mut out = Vec::new();
    assert_eq!(Triangulator::new().face(&pts, &[pts.len()], &mut out), Outcome::Triangulated);
    assert_eq!(out.len(), 59_998);
    assert!(all_face_along(&pts, &out, [0.0, 0.0, 1.0]));
    assert!((area(&pts, &out) - ring_area(&pts)).abs() < 1e-6 * ring_area(&pts));
}

#[test]
fn ten_thousand_holes_in_one_face_are_all_left_empty() {
    // A 100 × 100 square with a 0.5 × 0.5 hole in every unit cell (listed the other way round,
    // as trueSpace lists holes): 6 × holes + 2 triangles, the area 10,000 − 2,500.
    let mut pts = vec![[0.0, 0.0, 0.0], [100.0, 0.0, 0.0], [100.0, 100.0, 0.0], [0.0, 100.0, 0.0]];
    let mut rings = vec![4];
    for a in 0..100 {
        for b in 0..100 {
            let (x, y) = (a as f32, b as f32);
            pts.extend([[x + 0.25, y + 0.25, 0.0], [x + 0.25, y + 0.75, 0.0], [x + 0.75, y + 0.75, 0.0], [x + 0.75, y + 0.25, 0.0]]);
            rings.push(4);
        }
    }
    let mut out = Vec::new();
    assert_eq!(Triangulator::new().face(&pts, &rings, &mut out), Outcome::Triangulated);
    assert_eq!(out.len(), 60_002);
    assert!((area(&pts, &out) - 7500.0).abs() < 1e-3, "{}", area(&pts, &out));
}

#[test]
fn random_star_faces_with_star_holes_keep_exactly_the_area_between_them() {
    // Outlines of 5 to 600 corners (past the bulk load's 256), with up to 9 holes of 3 to 40
    // corners that cannot touch each other or the outline: the triangles must cover the
    // outline less the holes, whichever way inside is told.
    let mut rng = 0x2545_f491_4f6c_dd1d_u64;
    let mut t = Triangulator::new();
    for case in 0..300 {
        let n = 5 + (case * 37) % 596;
        let mut pts = star(&mut rng, [0.0, 0.0], n, (4.0, 5.0));
        let mut rings = vec![n];
        let mut expected = ring_area(&pts);
        for h in 0..(case % 10) {
            let centre = [(h % 3) as f32 * 1.6 - 1.6, (h / 3) as f32 * 1.6 - 1.6];
            let m = 3 + (case + h) % 38;
            let mut hole = star(&mut rng, centre, m, (0.3, 0.7));
            if (case + h) % 2 == 0 {
                hole.reverse();
            }
            expected -= ring_area(&hole);
            pts.extend(hole);
            rings.push(m);
        }
        let mut out = Vec::new();
        assert_eq!(t.face(&pts, &rings, &mut out), Outcome::Triangulated, "case {case}");
        let got = area(&pts, &out);
        assert!((got - expected).abs() < 1e-4 * expected, "case {case}: {n} corners, {} holes: area {got}, expected {expected}", rings.len() - 1);
        assert!(all_face_along(&pts, &out, [0.0, 0.0, 1.0]), "case {case}");
    }
}
