//! A trueSpace file → one binary STL solid: every object's triangles in trueSpace's world
//! space (Z up, as slicers expect), the numbers as stored, which slicers read as millimetres.

use cobweb_codec::{Error, File, Place};

use crate::triangles::{self, Space};
use crate::{Counts, Exported, OutFile};

/// `stem` names the .stl (`dwarf` → `dwarf.stl`).
pub fn to_stl(file: &File, stem: &str) -> Result<Exported, Error> {
    let mut warnings = Vec::new();
    let objects = triangles::objects(file, Space::ZUpAsStored, false, &mut warnings);
    let triangles: usize = objects.iter().flat_map(|o| &o.parts).map(|p| p.indices.len() / 3).sum();
    if triangles == 0 {
        return Err(Error::cannot_write(Place::default(), "the file has no mesh with a face to write"));
    }
    let count = u32::try_from(triangles).map_err(|_| Error::too_large(Place::default(), "triangle count", triangles as u64, u32::MAX.into(), format!("{triangles} triangles are more than binary STL can count (2^32 - 1)")))?;
    let mut bytes = Vec::with_capacity(84 + triangles * 50);
    let mut header = [b' '; 80];
    let text = b"cobweb STL from a trueSpace file; units as stored (millimetres)";
    header[..text.len()].copy_from_slice(text);
    bytes.extend_from_slice(&header);
    bytes.extend_from_slice(&count.to_le_bytes());
    for object in &objects {
        for part in &object.parts {
            for tri in part.indices.chunks_exact(3) {
                let [a, b, c] = [0, 1, 2].map(|k| object.positions[tri[k] as usize]);
                for x in facet_normal(a, b, c).iter().chain(&a).chain(&b).chain(&c) {
                    bytes.extend_from_slice(&x.to_le_bytes());
                }
                bytes.extend_from_slice(&[0, 0]);
            }
        }
    }
    let counts = Counts { objects: objects.len(), parts: 1, vertices: triangles * 3, triangles };
    Ok(Exported { files: vec![OutFile { name: format!("{stem}.stl"), bytes }], warnings, counts })
}

/// The right-hand normal of a counter-clockwise triangle (zero for a sliver: readers recompute).
fn facet_normal(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> [f32; 3] {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if l.is_finite() && l > 0.0 {
        [n[0] / l, n[1] / l, n[2] / l]
    } else {
        [0.0; 3]
    }
}
