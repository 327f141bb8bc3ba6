//! Affine 4×4 matrices (row-major, acting on column vectors, as trueSpace stores them) and their
//! split into glTF's translation / rotation / scale.
//!
//! Computed in f64: the local matrix of a child is inverse(parent world) × child world, and the
//! float noise of f32 there would turn pure rotations into ones the validator rejects.

pub type Mat4 = [[f64; 4]; 4];

pub const IDENTITY: Mat4 = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// trueSpace is Z-up, glTF Y-up: (x, y, z) → (x, z, −y), a proper rotation (keeps handedness).
pub const Z_UP_TO_Y_UP: Mat4 = [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

/// A file's transform as an affine matrix; the fourth row is forced to `[0,0,0,1]` because
/// trueSpace ignores it (the document says so) and so must we.
pub fn from_transform(t: &[[f32; 4]; 4]) -> Mat4 {
    let mut m = IDENTITY;
    for r in 0..3 {
        for c in 0..4 {
            let v = t[r][c] as f64;
            m[r][c] = if v.is_finite() { v } else { IDENTITY[r][c] };
        }
    }
    m
}

pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            m[r][c] = (0..4).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    m
}

pub fn scale(s: f64) -> Mat4 {
    let mut m = IDENTITY;
    for (i, row) in m.iter_mut().enumerate().take(3) {
        row[i] = s;
    }
    m
}

fn det3(m: &Mat4) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Inverse of an affine matrix, or `None` when it is singular (a zero scale).
pub fn inverse(m: &Mat4) -> Option<Mat4> {
    let d = det3(m);
    if !d.is_finite() || d.abs() < 1e-30 {
        return None;
    }
    let mut inv = IDENTITY;
    inv[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / d;
    inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / d;
    inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / d;
    inv[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / d;
    inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / d;
    inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / d;
    inv[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / d;
    inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / d;
    inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / d;
    #[allow(clippy::needless_range_loop)]
    for r in 0..3 {
        inv[r][3] = -(0..3).map(|k| inv[r][k] * m[k][3]).sum::<f64>();
    }
    Some(inv)
}

/// Translation, rotation (unit quaternion x y z w) and scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trs {
    pub translation: [f64; 3],
    pub rotation: [f64; 4],
    pub scale: [f64; 3],
}

impl Trs {
    pub fn is_identity(&self) -> bool {
        let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
        self.translation.iter().all(|&t| close(t, 0.0))
            && close(self.rotation[3].abs(), 1.0)
            && self.scale.iter().all(|&s| close(s, 1.0))
    }

    pub fn matrix(&self) -> Mat4 {
        let [x, y, z, w] = self.rotation;
        let r = [
            [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
            [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
            [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
        ];
        let mut m = IDENTITY;
        for row in 0..3 {
            for col in 0..3 {
                m[row][col] = r[row][col] * self.scale[col];
            }
            m[row][3] = self.translation[row];
        }
        m
    }
}

/// The nearest translation × rotation × scale to `m`. Exact for matrices without shear; for
/// sheared ones the caller bakes the rest (inverse(trs) × m) into the vertices. A mirror goes
/// into a negative x scale so the rotation stays proper.
pub fn decompose(m: &Mat4) -> Trs {
    let translation = [m[0][3], m[1][3], m[2][3]];
    let mut cols = [[0.0f64; 3]; 3];
    for (c, col) in cols.iter_mut().enumerate() {
        *col = [m[0][c], m[1][c], m[2][c]];
    }
    let len = |v: &[f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let mut scale = [len(&cols[0]), len(&cols[1]), len(&cols[2])];
    if scale.iter().any(|s| !(s.is_finite() && *s > 1e-30)) {
        return Trs { translation, rotation: [0.0, 0.0, 0.0, 1.0], scale: [1.0; 3] };
    }
    if det3(m) < 0.0 {
        scale[0] = -scale[0];
    }
    // Gram–Schmidt on the scaled-out axes gives the rotation even when the axes are not quite
    // orthogonal (the part it drops is the shear the caller bakes).
    let mut x = [cols[0][0] / scale[0], cols[0][1] / scale[0], cols[0][2] / scale[0]];
    let nx = len(&x);
    x = [x[0] / nx, x[1] / nx, x[2] / nx];
    let y0 = [cols[1][0] / scale[1], cols[1][1] / scale[1], cols[1][2] / scale[1]];
    let d = x[0] * y0[0] + x[1] * y0[1] + x[2] * y0[2];
    let mut y = [y0[0] - d * x[0], y0[1] - d * x[1], y0[2] - d * x[2]];
    let ny = len(&y);
    if ny < 1e-12 {
        return Trs { translation, rotation: [0.0, 0.0, 0.0, 1.0], scale: [1.0; 3] };
    }
    y = [y[0] / ny, y[1] / ny, y[2] / ny];
    let z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
    let r = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]];
    Trs { translation, rotation: quaternion(&r), scale }
}

/// Unit quaternion (x y z w) of a proper rotation matrix (Shepperd's method).
pub fn quaternion(r: &[[f64; 3]; 3]) -> [f64; 4] {
    let trace = r[0][0] + r[1][1] + r[2][2];
    let q = if trace > 0.0 {
        let s = (trace + 1.0).sqrt() * 2.0;
        [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, 0.25 * s]
    } else if r[0][0] > r[1][1] && r[0][0] > r[2][2] {
        let s = (1.0 + r[0][0] - r[1][1] - r[2][2]).sqrt() * 2.0;
        [0.25 * s, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s, (r[2][1] - r[1][2]) / s]
    } else if r[1][1] > r[2][2] {
        let s = (1.0 + r[1][1] - r[0][0] - r[2][2]).sqrt() * 2.0;
        [(r[0][1] + r[1][0]) / s, 0.25 * s, (r[1][2] + r[2][1]) / s, (r[0][2] - r[2][0]) / s]
    } else {
        let s = (1.0 + r[2][2] - r[0][0] - r[1][1]).sqrt() * 2.0;
        [(r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, 0.25 * s, (r[1][0] - r[0][1]) / s]
    };
    normalize_quat(q)
}

pub fn normalize_quat(q: [f64; 4]) -> [f64; 4] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if n.is_finite() && n > 1e-30 {
        // A fixed sign (w ≥ 0) keeps the output deterministic and animations continuous.
        let s = if q[3] < 0.0 { -1.0 / n } else { 1.0 / n };
        [q[0] * s, q[1] * s, q[2] * s, q[3] * s]
    } else {
        [0.0, 0.0, 0.0, 1.0]
    }
}

/// Largest absolute difference between two matrices' first three rows.
pub fn max_diff(a: &Mat4, b: &Mat4) -> f64 {
    let mut d = 0.0f64;
    for r in 0..3 {
        for c in 0..4 {
            d = d.max((a[r][c] - b[r][c]).abs());
        }
    }
    d
}

pub fn apply_point(m: &Mat4, p: [f32; 3]) -> [f32; 3] {
    let p = [p[0] as f64, p[1] as f64, p[2] as f64];
    let mut o = [0.0f32; 3];
    for (r, out) in o.iter_mut().enumerate() {
        *out = (m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3]) as f32;
    }
    o
}

/// Transforms a normal by the inverse transpose of `m`'s linear part, renormalised.
pub fn apply_normal(inv: &Mat4, n: [f32; 3]) -> [f32; 3] {
    let n = [n[0] as f64, n[1] as f64, n[2] as f64];
    let mut o = [0.0f64; 3];
    for (r, out) in o.iter_mut().enumerate() {
        *out = inv[0][r] * n[0] + inv[1][r] * n[1] + inv[2][r] * n[2];
    }
    let l = (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]).sqrt();
    if l > 1e-30 {
        [(o[0] / l) as f32, (o[1] / l) as f32, (o[2] / l) as f32]
    } else {
        [0.0, 0.0, 1.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decompose_then_compose_gives_back_a_rotated_scaled_matrix() {
        let trs = Trs { translation: [1.0, 2.0, 3.0], rotation: normalize_quat([0.1, 0.7, -0.2, 0.6]), scale: [2.0, 0.5, 3.0] };
        let back = decompose(&trs.matrix());
        assert!(max_diff(&back.matrix(), &trs.matrix()) < 1e-9);
    }

    #[test]
    fn mirror_goes_into_a_negative_scale() {
        let mut m = IDENTITY;
        m[1][1] = -2.0;
        let trs = decompose(&m);
        assert!(trs.scale[0] < 0.0);
        assert!(max_diff(&trs.matrix(), &m) < 1e-9);
    }

    #[test]
    fn inverse_times_matrix_is_identity() {
        let m = mul(&Z_UP_TO_Y_UP, &Trs { translation: [4.0, 5.0, 6.0], rotation: normalize_quat([0.3, 0.1, 0.2, 0.9]), scale: [1.5, 1.5, 0.2] }.matrix());
        let inv = inverse(&m).expect("invertible");
        assert!(max_diff(&mul(&inv, &m), &IDENTITY) < 1e-12);
    }
}
