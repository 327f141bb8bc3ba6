//! A trueSpace file → world-space triangle meshes, one per PolH, with their materials: the
//! glTF converter's own scene (world matrices), triangulation and normals, so OBJ and STL show
//! exactly the surface the GLB does.

use cobweb_codec::{Body, File, Material, ShaderBox};
use cobweb_gltf::{Warning, WarningCode};
use cobweb_gltf::material::{self, Spec};
use cobweb_gltf::math::{self, Mat4};
use cobweb_gltf::mesh::{self, FaceShading};
use cobweb_gltf::scene::{self, chunk_place, NodeKind};

/// The coordinate system the triangles are given in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Space {
    /// glTF's: Y up, metres (the `Unit` chunk applied). What OBJ readers expect.
    YUpMetres,
    /// trueSpace's world: Z up, numbers as stored (no unit conversion). What STL wants.
    ZUpAsStored,
}

/// The faces of one object that use one material.
#[derive(Clone, Debug)]
pub struct Part {
    /// The faces' `mat#`.
    pub number: u16,
    /// The owned Mat1/PrTx with that number (`None`: faces name a material the object lacks).
    pub material: Option<Look>,
    /// Triangles, counter-clockwise seen from outside, into [`ObjectMesh::positions`].
    pub indices: Vec<u32>,
}

#[derive(Clone, Debug)]
pub struct Look {
    pub source: Material,
    pub spec: Spec,
}

#[derive(Clone, Debug)]
pub struct ObjectMesh {
    /// Unique within the file (the glTF converter's naming).
    pub name: String,
    pub chunk: usize,
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// trueSpace's convention (V up from the bottom, as OBJ has it too).
    pub uvs: Option<Vec<[f32; 2]>>,
    pub parts: Vec<Part>,
}

/// Every PolH of the file with at least one triangle, in file order.
pub fn objects(file: &File, space: Space, with_uvs: bool, warnings: &mut Vec<Warning>) -> Vec<ObjectMesh> {
    let scene = scene::build(file, warnings);
    let mut out = Vec::new();
    for node in &scene.nodes {
        let Body::PolH(polh) = &file.chunks[node.chunk].body else { continue };
        if node.kind != NodeKind::Mesh {
            continue;
        }
        let place = chunk_place(file, node.chunk);
        let looks = materials_of(file, &scene, node.chunk, warnings);
        let fallback = material::fallback();
        let shading = |n: u16| match looks.iter().find(|(k, _)| *k == n) {
            Some((_, l)) => FaceShading { mode: l.spec.normals, class: 0 },
            None => FaceShading { mode: fallback.normals, class: 0 },
        };
        let uvs = with_uvs && !polh.uvs.is_empty();
        let built = mesh::build(polh, &shading, uvs, false, None);
        warnings.extend(built.warnings(&node.name, place));
        let world: Mat4 = match space {
            Space::YUpMetres => node.world,
            Space::ZUpAsStored => match math::inverse(&node.conversion) {
                Some(inv) => math::mul(&inv, &node.world),
                None => node.world,
            },
        };
        // A mirroring matrix turns the outside in: the triangles are flipped back.
        let mirrored = determinant3(&world) < 0.0;
        let inverse = math::inverse(&world).unwrap_or(math::IDENTITY);
        let positions = built.positions.iter().map(|p| math::apply_point(&world, *p)).collect();
        let normals = built.normals.iter().map(|n| math::apply_normal(&inverse, *n)).collect();
        let parts: Vec<Part> = built
            .groups
            .into_iter()
            .filter(|g| !g.indices.is_empty())
            .map(|mut g| {
                if mirrored {
                    for t in g.indices.chunks_exact_mut(3) {
                        t.swap(1, 2);
                    }
                }
                let material = looks.iter().find(|(k, _)| *k == g.material).map(|(_, l)| l.clone());
                if material.is_none() {
                    warnings.push(Warning {
                        code: WarningCode::MissingMaterial,
                        place,
                        message: format!("{}: faces use material {} which the object does not have; written grey", node.name, g.material),
                    });
                }
                Part { number: g.material, material, indices: g.indices }
            })
            .collect();
        if parts.is_empty() {
            continue;
        }
        // The mesh builder gives glTF's V (down from the top); OBJ counts up from the bottom.
        let uvs = built.uvs.map(|uvs| uvs.into_iter().map(|[u, v]| [u, 1.0 - v]).collect());
        out.push(ObjectMesh { name: node.name.clone(), chunk: node.chunk, positions, normals, uvs, parts });
    }
    out
}

fn determinant3(m: &Mat4) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The materials a PolH owns, by number; the first of two with one number wins, as in glTF.
fn materials_of(file: &File, scene: &scene::Scene, chunk: usize, warnings: &mut Vec<Warning>) -> Vec<(u16, Look)> {
    let mut out: Vec<(u16, Look)> = Vec::new();
    let owned = scene.children_of(file, chunk, |b| match b {
        Body::Material(m) => Some(m),
        _ => None,
    });
    for (k, m) in owned {
        if out.iter().any(|(n, _)| *n == m.number) {
            warnings.push(Warning {
                code: WarningCode::DuplicateMaterial,
                place: chunk_place(file, k),
                message: format!("a second material numbered {} for the same object is ignored", m.number),
            });
            continue;
        }
        let shader_box: Option<&ShaderBox> = scene
            .children_of(file, k, |b| match b {
                Body::ShaderBox(s) => Some(s),
                _ => None,
            })
            .first()
            .map(|(_, s)| *s);
        out.push((m.number, Look { source: m.clone(), spec: material::spec(m, shader_box) }));
    }
    out
}
