//! Per-vertex tangents (TANGENT, xyz + handedness w) for normal-mapped meshes, from each
//! triangle's UV gradient, Gram–Schmidt-orthogonalised against the vertex normal. glTF lets
//! viewers make their own, but the validator (rightly) warns that those are not portable.

pub fn tangents(positions: &[[f32; 3]], normals: &[[f32; 3]], uvs: &[[f32; 2]], indices: &[&[u32]]) -> Vec<[f32; 4]> {
    let n = positions.len();
    let mut tan = vec![[0.0f32; 3]; n];
    let mut bit = vec![[0.0f32; 3]; n];
    for list in indices {
        for t in list.chunks_exact(3) {
            let [a, b, c] = [t[0] as usize, t[1] as usize, t[2] as usize];
            if a >= n || b >= n || c >= n {
                continue;
            }
            let e1 = sub(positions[b], positions[a]);
            let e2 = sub(positions[c], positions[a]);
            let (du1, dv1) = (uvs[b][0] - uvs[a][0], uvs[b][1] - uvs[a][1]);
            let (du2, dv2) = (uvs[c][0] - uvs[a][0], uvs[c][1] - uvs[a][1]);
            let det = du1 * dv2 - du2 * dv1;
            if !det.is_finite() || det.abs() < 1e-20 {
                continue;
            }
            let r = 1.0 / det;
            let t3 = [(e1[0] * dv2 - e2[0] * dv1) * r, (e1[1] * dv2 - e2[1] * dv1) * r, (e1[2] * dv2 - e2[2] * dv1) * r];
            let b3 = [(e2[0] * du1 - e1[0] * du2) * r, (e2[1] * du1 - e1[1] * du2) * r, (e2[2] * du1 - e1[2] * du2) * r];
            for v in [a, b, c] {
                tan[v] = add(tan[v], t3);
                bit[v] = add(bit[v], b3);
            }
        }
    }
    (0..n)
        .map(|v| {
            let nrm = normals[v];
            let t = tan[v];
            // Gram–Schmidt: t − n (n·t), or any perpendicular when the UVs say nothing.
            let d = dot(nrm, t);
            let ortho = normalize([t[0] - nrm[0] * d, t[1] - nrm[1] * d, t[2] - nrm[2] * d]).unwrap_or_else(|| perpendicular(nrm));
            let w = if dot(cross(nrm, ortho), bit[v]) < 0.0 { -1.0 } else { 1.0 };
            [ortho[0], ortho[1], ortho[2], w]
        })
        .collect()
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn normalize(v: [f32; 3]) -> Option<[f32; 3]> {
    let l = dot(v, v).sqrt();
    (l.is_finite() && l > 1e-12).then(|| [v[0] / l, v[1] / l, v[2] / l])
}
fn perpendicular(n: [f32; 3]) -> [f32; 3] {
    let helper = if n[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
    normalize(cross(helper, n)).unwrap_or([1.0, 0.0, 0.0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quad_mapped_straight_gets_u_as_tangent() {
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
        let n = [[0.0, 0.0, 1.0]; 4];
        // glTF V points down the image: V decreases as y grows.
        let uv = [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
        let t = tangents(&p, &n, &uv, &[&[0, 1, 2, 0, 2, 3]]);
        for v in t {
            assert!((v[0] - 1.0).abs() < 1e-6 && v[1].abs() < 1e-6 && v[2].abs() < 1e-6, "{v:?}");
            assert!(v[3] == 1.0 || v[3] == -1.0);
        }
    }
}
