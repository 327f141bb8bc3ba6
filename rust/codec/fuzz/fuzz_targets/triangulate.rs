//! Faces of any shape through the triangulator, both ways it builds a triangulation: point by
//! point, and bulk-loaded (lowered here to faces past 3 corners, as faces past 256 take it).
//! The first byte picks the input:
//! - odd: the rest as points (three f32s each) and one or more rings; the triangles must name
//!   corners of the face and be at most 2 per corner, whatever the points (NaN, repeats,
//!   self-crossing outlines, rings sharing edges);
//! - even: a star-shaped outline around the origin (a radius of 1 to 2 per byte, the angles
//!   evenly spaced) and, if the byte says so, a star-shaped hole of radius 0.15 to 0.45 inside
//!   it: simple rings (the outline, at least a triangle of radius 1, holds the circle of radius
//!   0.5, and the hole reaches 0.45 at most), so either way the triangles must cover exactly the
//!   area between them.
#![no_main]

#[cfg(fuzzing)]
use cobweb_gltf::triangulate::bulk_load_above;
use cobweb_gltf::triangulate::{Outcome, Triangulator};
use libfuzzer_sys::fuzz_target;

/// Without `cfg(fuzzing)` (`cargo check` on stable) the size cannot be lowered.
#[cfg(not(fuzzing))]
fn bulk_load_above(_corners: usize) {}

fn area(points: &[[f32; 3]], tris: &[[u32; 3]]) -> f64 {
    tris.iter()
        .map(|t| {
            let p = |i: u32| points[i as usize].map(f64::from);
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])).abs() / 2.0
        })
        .sum()
}

fn shoelace(ring: &[[f32; 3]]) -> f64 {
    let n = ring.len();
    (0..n).map(|i| f64::from(ring[i][0]) * f64::from(ring[(i + 1) % n][1]) - f64::from(ring[(i + 1) % n][0]) * f64::from(ring[i][1])).sum::<f64>().abs() / 2.0
}

fn star(bytes: &[u8], r0: f32, span: f32) -> Vec<[f32; 3]> {
    let n = bytes.len();
    bytes
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            let a = i as f32 / n as f32 * std::f32::consts::TAU;
            let r = r0 + span * f32::from(b) / 255.0;
            [r * a.cos(), r * a.sin(), 0.0]
        })
        .collect()
}

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else { return };
    let (points, rings, expected) = if mode % 2 == 1 {
        let points: Vec<[f32; 3]> = rest.chunks_exact(12).map(|c| [0, 4, 8].map(|k| f32::from_le_bytes([c[k], c[k + 1], c[k + 2], c[k + 3]]))).collect();
        // The mode's other bits cut the points into rings of at least 3.
        let mut rings = Vec::new();
        let mut left = points.len();
        let mut bits = mode >> 1;
        while left > 0 {
            let take = if bits & 1 == 1 && left >= 6 { 3 + (bits as usize >> 1) % (left - 3) } else { left };
            rings.push(take.min(left));
            left -= take.min(left);
            bits = bits.rotate_right(3);
        }
        (points, rings, None)
    } else {
        let hole_at = if mode & 2 == 2 { rest.len() / 2 } else { rest.len() };
        let (outline, hole) = rest.split_at(hole_at);
        if outline.len() < 3 || (!hole.is_empty() && hole.len() < 3) {
            return;
        }
        let mut points = star(outline, 1.0, 1.0);
        let mut rings = vec![points.len()];
        let mut expected = shoelace(&points);
        if !hole.is_empty() {
            let mut h = star(hole, 0.15, 0.3);
            h.reverse();
            expected -= shoelace(&h);
            rings.push(h.len());
            points.extend(h);
        }
        (points, rings, Some(expected))
    };
    if points.len() < 3 {
        return;
    }
    for bulk_above in [0, 3] {
        bulk_load_above(bulk_above);
        let mut out = Vec::new();
        let outcome = Triangulator::new().face(&points, &rings, &mut out);
        assert!(out.iter().flatten().all(|&i| (i as usize) < points.len()), "a triangle names a corner the face does not have");
        assert!(out.len() <= 2 * points.len(), "{} triangles of {} corners", out.len(), points.len());
        if let Some(expected) = expected {
            assert_eq!(outcome, Outcome::Triangulated, "a simple face (bulk past {bulk_above})");
            let got = area(&points, &out);
            assert!((got - expected).abs() <= 1e-4 * expected, "area {got}, expected {expected} (bulk past {bulk_above})");
        }
    }
    bulk_load_above(0);
});
