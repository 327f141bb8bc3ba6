//! An imported scene → a trueSpace model in the style trueSpace 6 writes (the corpus's dwarf
//! and spider 6.6): `Grou` V0.01 / `PolH` V0.08 with a `Unit` (metres) under each top-level
//! object, `Mat1` V0.08 (the short trueSpace 6 form, without kd) with a `ShBx` V0.04 under each,
//! `Lght` V0.04 for lights, `END ` last. Every chunk gets its own id.
//!
//! Space: glTF is Y up with counter-clockwise fronts and V down; trueSpace is Z up, lists corners
//! clockwise seen from outside, V up. Each object's trueSpace frame is its glTF frame turned Z up,
//! so `Transform = C · world · C⁻¹` and vertices are `C · v` (C: Y up → Z up), which is exactly
//! what the glTF export undoes.

use std::collections::HashMap;

use cobweb_codec::*;
use cobweb_gltf::{Warning, WarningCode};
use cobweb_gltf::math::{self, Mat4};

use crate::import::{ColumnMajor, ImageIn, LightType, MaterialIn, NodeIn, PartIn, SceneIn};

/// What the built file holds, for checks against what a reader finds.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BuiltCounts {
    /// PolH chunks.
    pub objects: usize,
    /// One per (PolH, material used): what assimp makes a mesh of.
    pub parts: usize,
    /// Faces (triangles) written.
    pub faces: usize,
    pub lights: usize,
}

pub struct Built {
    pub file: File,
    pub warnings: Vec<Warning>,
    pub counts: BuiltCounts,
}

/// Y up → Z up: (x, y, z) → (x, −z, y).
const Y_UP_TO_Z_UP: Mat4 = [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

struct Builder<'a> {
    scene: &'a SceneIn,
    chunks: Vec<Chunk>,
    next_id: u32,
    warnings: Vec<Warning>,
    counts: BuiltCounts,
    /// Names already said to change (a group and its mesh share one).
    renamed: std::collections::HashSet<String>,
}

pub fn build(scene: &SceneIn) -> Built {
    let mut b = Builder { scene, chunks: Vec::new(), next_id: 1, warnings: Vec::new(), counts: BuiltCounts::default(), renamed: Default::default() };
    for root in &scene.roots {
        b.node(root, 0, true);
    }
    b.chunk(ChunkType::END, 1, 0, 0, Body::End);
    // END is id 0, as trueSpace writes it.
    if let Some(last) = b.chunks.last_mut() {
        last.header.id = 0;
    }
    Built { file: File { flavour: Flavour::Binary, chunks: b.chunks, extras: FileExtras::default() }, warnings: b.warnings, counts: b.counts }
}

fn from_column_major(m: &ColumnMajor) -> Mat4 {
    let mut r = [[0.0f64; 4]; 4];
    for (c, column) in m.iter().enumerate() {
        for (row, v) in column.iter().enumerate() {
            r[row][c] = *v as f64;
        }
    }
    r
}

fn to_zup(p: [f32; 3]) -> [f32; 3] {
    [p[0], -p[2], p[1]]
}

fn prefix(name: &str, world: &ColumnMajor) -> NodePrefix {
    let m = from_column_major(world);
    let inv = math::inverse(&Y_UP_TO_Z_UP).unwrap_or(math::IDENTITY);
    let t = math::mul(&math::mul(&Y_UP_TO_Z_UP, &m), &inv);
    let mut transform: Transform = [[0.0; 4]; 4];
    for r in 0..4 {
        for c in 0..4 {
            transform[r][c] = t[r][c] as f32;
        }
    }
    transform[3] = [0.0, 0.0, 0.0, 1.0];
    let axis = |c: usize| {
        let v = [t[0][c], t[1][c], t[2][c]];
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if l > 1e-30 {
            [(v[0] / l) as f32, (v[1] / l) as f32, (v[2] / l) as f32]
        } else {
            let mut unit = [0.0; 3];
            unit[c] = 1.0;
            unit
        }
    };
    NodePrefix {
        name: Name { text: latin1(name), dupecount: 0 },
        axes: LocalAxes { center: [t[0][3] as f32, t[1][3] as f32, t[2][3] as f32], x: axis(0), y: axis(1), z: axis(2) },
        transform,
    }
}

/// Names are stored one byte per char (Latin-1); others become `?` rather than failing the write.
fn latin1(s: &str) -> String {
    s.chars().map(|c| if (c as u32) < 256 { c } else { '?' }).collect()
}

/// A texture file name as trueSpace stores it: one byte a character, Latin-1 (as it wrote
/// paths in Western Windows' code page, and as Windows maps them back to the file's name).
/// [`storable_image_names`] has made every name fit.
fn stored_path(name: &str) -> Vec<u8> {
    name.chars().map(|c| u8::try_from(u32::from(c)).unwrap_or(b'?')).collect()
}

/// Renames the images whose names trueSpace cannot store (`кора.png`) to `texture1.png`...,
/// unique among the others whatever their case, since a file named `???.png` would be no name
/// at all; the warnings say which.
pub fn storable_image_names(images: &mut [ImageIn]) -> Vec<String> {
    let mut warnings = Vec::new();
    let mut taken: std::collections::HashSet<String> = images.iter().map(|i| i.name.to_lowercase()).collect();
    let mut next = 1;
    for image in images.iter_mut().filter(|i| latin1(&i.name) != i.name) {
        let ext = image.name.rsplit_once('.').map(|(_, e)| e).filter(|e| latin1(e) == *e).unwrap_or("bmp").to_string();
        let name = loop {
            let candidate = format!("texture{next}.{ext}");
            next += 1;
            if taken.insert(candidate.to_lowercase()) {
                break candidate;
            }
        };
        warnings.push(format!("the texture name `{}` has characters trueSpace cannot store (one byte each, Latin-1); the image is written as {name}", image.name));
        image.name = name;
    }
    warnings
}

/// The warning for a name [`latin1`] changes (`Куб`, `キューブ`: common in models of today).
fn name_changed(name: &str) -> Option<Warning> {
    let stored = latin1(name);
    (stored != name).then(|| Warning {
        code: WarningCode::NameChanged,
        place: Place::default(),
        message: format!("the name `{name}` has characters trueSpace cannot store (one byte each, Latin-1); it is written as `{stored}`"),
    })
}

impl Builder<'_> {
    fn chunk(&mut self, kind: ChunkType, major: u16, minor: u16, parent: u32, body: Body) -> u32 {
        let id = self.next_id;
        self.next_id += 1;
        self.chunks.push(Chunk::new(ChunkHeader { kind, major, minor, id, parent }, Span::default(), body));
        id
    }

    fn say_renamed(&mut self, name: &str) {
        if let Some(w) = name_changed(name).filter(|_| self.renamed.insert(name.to_string())) {
            self.warnings.push(w);
        }
    }

    fn unit(&mut self, owner: u32) {
        self.chunk(ChunkType::UNIT, 0, 1, owner, Body::Unit(Unit { units: 2 }));
    }

    fn node(&mut self, node: &NodeIn, parent: u32, top: bool) {
        let things = usize::from(node.mesh.is_some()) + usize::from(node.light.is_some()) + node.children.len();
        if things == 0 {
            return;
        }
        // A node holding more than its mesh (children, a light) becomes a group around them.
        let (owner, top) = if things > 1 || (node.mesh.is_none() && node.light.is_none()) {
            self.say_renamed(&node.name);
            let id = self.chunk(ChunkType::GROU, 0, 1, parent, Body::Group(Group { node: prefix(&node.name, &node.world) }));
            if top {
                self.unit(id);
            }
            (id, false)
        } else {
            (parent, top)
        };
        if let Some(mesh) = &node.mesh {
            self.mesh(&node.name, &node.world, &mesh.parts, owner, top);
        }
        if let Some(light) = &node.light {
            let kind = match light.kind {
                LightType::Directional => LightKind::Infinite,
                LightType::Point => LightKind::Local,
                LightType::Spot => LightKind::Spot,
            };
            self.say_renamed(&node.name);
            let body = Light { node: prefix(&node.name, &node.world), kind, shadows: 0, shadow_type: None, shadow_resolution: None, shadow_sharpness: None, color: light.color, angle: light.angle, hotspot: light.hotspot, falloff: 0 };
            let id = self.chunk(ChunkType::LGHT, 0, 4, owner, Body::Light(body));
            if top {
                self.unit(id);
            }
            self.counts.lights += 1;
        }
        for child in &node.children {
            self.node(child, owner, false);
        }
    }

    fn mesh(&mut self, name: &str, world: &ColumnMajor, parts: &[PartIn], parent: u32, top: bool) {
        let mut vertices: Vec<Vec3> = Vec::new();
        let mut vertex_of: HashMap<[u32; 3], i32> = HashMap::new();
        let mut uvs: Vec<Vec2> = Vec::new();
        let mut uv_of: HashMap<[u32; 2], i32> = HashMap::new();
        let mut faces = Vec::new();
        let mut corners = Vec::new();
        // mat# in first-use order, and the largest corner-normal-to-face angle seen per mat#.
        let mut numbers: Vec<Option<usize>> = Vec::new();
        let mut bend: Vec<Option<f32>> = Vec::new();
        let mut degenerate = 0usize;
        for part in parts {
            let number = match numbers.iter().position(|m| *m == part.material) {
                Some(n) => n,
                None => {
                    numbers.push(part.material);
                    bend.push(part.normals.as_ref().map(|_| 0.0));
                    numbers.len() - 1
                }
            };
            if part.normals.is_none() {
                bend[number] = None;
            }
            let mut welded = Vec::with_capacity(part.positions.len());
            for p in &part.positions {
                let z = to_zup(*p);
                let key = z.map(f32::to_bits);
                let next = vertices.len() as i32;
                welded.push(*vertex_of.entry(key).or_insert_with(|| {
                    vertices.push(z);
                    next
                }));
            }
            let mut uv_index = Vec::with_capacity(part.positions.len());
            if let Some(list) = &part.uvs {
                for t in list {
                    let flipped = [t[0], 1.0 - t[1]];
                    let next = uvs.len() as i32;
                    uv_index.push(*uv_of.entry(flipped.map(f32::to_bits)).or_insert_with(|| {
                        uvs.push(flipped);
                        next
                    }));
                }
            }
            for tri in &part.triangles {
                let [a, b, c] = tri.map(|i| i as usize);
                if welded[a] == welded[b] || welded[b] == welded[c] || welded[a] == welded[c] {
                    degenerate += 1;
                    continue;
                }
                if let (Some(normals), Some(angle)) = (&part.normals, bend[number].as_mut()) {
                    let n = face_normal(part.positions[a], part.positions[b], part.positions[c]);
                    if let Some(n) = n {
                        for k in [a, b, c] {
                            let v = normals[k];
                            let d = (v[0] * n[0] + v[1] * n[1] + v[2] * n[2]) / (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-30);
                            *angle = angle.max(d.clamp(-1.0, 1.0).acos().to_degrees());
                        }
                    }
                }
                // Clockwise seen from outside, as trueSpace lists corners.
                let first = corners.len() as u32;
                for k in [c, b, a] {
                    let uv = if part.uvs.is_some() { uv_index[k] } else { 0 };
                    corners.push(Corner { vertex: welded[k], uv });
                }
                faces.push(FaceEntry { flags: 0, material: number as u16, first_corner: first, corner_count: 3 });
            }
        }
        if degenerate > 0 {
            self.warnings.push(Warning { code: WarningCode::DegenerateFace, place: Place::default(), message: format!("{name}: {degenerate} triangles with repeated corners left out") });
        }
        if faces.is_empty() {
            self.warnings.push(Warning { code: WarningCode::EmptyMesh, place: Place::default(), message: format!("{name}: no triangle to write; the mesh is left out") });
            return;
        }
        // Readers drop or reject a PolH without UVs (assimp): untextured corners share one.
        if uvs.is_empty() {
            uvs.push([0.0, 0.0]);
        }
        self.say_renamed(name);
        let mesh = PolyMesh { node: prefix(name, world), vertices, uvs, faces, corners, draw_flags: Some(0), radiosity_quality: None };
        let face_count = mesh.faces.len();
        let used: Vec<bool> = (0..numbers.len()).map(|n| mesh.faces.iter().any(|f| f.material as usize == n)).collect();
        let id = self.chunk(ChunkType::POLH, 0, 8, parent, Body::PolH(mesh));
        if top {
            self.unit(id);
        }
        for (number, source) in numbers.iter().enumerate() {
            let fallback = MaterialIn { name: "default".into(), color: [0.8, 0.8, 0.8], alpha: 1.0, metallic: 0.0, roughness: 0.6, texture: None, placement: Default::default() };
            let m = source.and_then(|i| self.scene.materials.get(i)).unwrap_or(&fallback);
            let texture = m.texture.and_then(|i| self.scene.images.get(i)).map(|img| img.name.clone());
            let (material, shader_box) = material(number as u16, m, texture.as_deref(), bend[number]);
            let mat = self.chunk(ChunkType::MAT1, 0, 8, id, Body::Material(material));
            self.chunk(ChunkType::SHBX, 0, 4, mat, Body::ShaderBox(shader_box));
        }
        self.counts.objects += 1;
        self.counts.parts += used.iter().filter(|u| **u).count();
        self.counts.faces += face_count;
    }
}

/// assimp's ASCII reader (and tools built on it) cannot read a Mat1 colour written as an
/// integer (`rgb 1,0,0`), which is how a component of exactly 0 or 1 prints. Such components
/// move by 1e-4 (a fortieth of an 8-bit step), which prints with a decimal point.
pub fn integer_free_colours(file: &mut File) {
    for c in &mut file.chunks {
        if let Body::Material(m) = &mut c.body {
            for v in &mut m.color {
                if *v <= 0.0 {
                    *v = 0.0001;
                } else if *v >= 1.0 {
                    *v = 0.9999;
                }
            }
        }
    }
}

fn face_normal(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> Option<[f32; 3]> {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (l.is_finite() && l > 0.0).then(|| [n[0] / l, n[1] / l, n[2] / l])
}

/// The facet type the normals show: none given → faceted (glTF's rule: flat normals); all
/// corner normals on their face normal → faceted; else autofacet at twice the largest bend
/// (a smoothed normal lies halfway between the faces it joins), smooth beyond 179°.
pub fn facet_of(bend: Option<f32>) -> (Facet, u8) {
    match bend {
        None => (Facet::Faceted, 30),
        Some(b) if b < 1.0 => (Facet::Faceted, 30),
        Some(b) if b * 2.0 >= 179.0 => (Facet::Smooth, 180),
        Some(b) => (Facet::Auto, (b * 2.0).ceil().clamp(1.0, 179.0) as u8),
    }
}

/// glTF metallic-roughness → Mat1 + ShBx. trueSpace has no roughness: the highlight size
/// (`exp`) and the ShBx Phong exponent are the inverse of the glTF export's mapping
/// (roughness = 0.3 + 0.7 · exp; roughness⁴ = 2 / (n + 2)), ks = 0.5 · (1 − roughness) (a rough
/// surface has a weak highlight), ka 0.1 (trueSpace's default), metallic ≥ 0.5 → metal shader.
fn material(number: u16, m: &MaterialIn, texture: Option<&str>, bend: Option<f32>) -> (Material, ShaderBox) {
    let (facet, angle) = facet_of(bend);
    let roughness = clamp01(m.roughness);
    let shader = if m.metallic >= 0.5 { Shader::Metal } else { Shader::Phong };
    let ks = 0.5 * (1.0 - roughness);
    let mut material = Material::plain(number, shader, facet, m.color.map(clamp01));
    material.auto_angle = angle;
    material.alpha = clamp01(m.alpha);
    material.ks = ks;
    material.exp = clamp01((roughness - 0.3) / 0.7);
    if let Some(t) = texture {
        material.texture = Some(TextureMap { flags: 0x02, path: stored_path(t), offset: m.placement.offset, repeat: m.placement.repeat });
    }
    let exponent = (2.0 / roughness.clamp(0.05, 1.0).powi(4) - 2.0).clamp(0.0, 1000.0);
    let float = |name: &str, v: f32| ShaderParam { name: name.as_bytes().to_vec(), value: ShaderValue::Float(v) };
    let record = |class: u8, name: &str, params: Vec<ShaderParam>| ShaderRecord { class, name: name.as_bytes().to_vec(), long_name: None, params, flags: Some(3) };
    let color = match texture {
        Some(t) => record(
            0,
            "caligari texture",
            vec![
                ShaderParam { name: b"file name".to_vec(), value: ShaderValue::String(stored_path(t)) },
                float("S repeat", m.placement.repeat[0]),
                float("T repeat", m.placement.repeat[1]),
                float("S offset", m.placement.offset[0]),
                float("T offset", m.placement.offset[1]),
                ShaderParam { name: b"animate".to_vec(), value: ShaderValue::Bool(0) },
                ShaderParam { name: b"filter".to_vec(), value: ShaderValue::Bool(0) },
            ],
        ),
        None => record(0, "plain", vec![ShaderParam { name: b"colour".to_vec(), value: ShaderValue::Color(material.color) }]),
    };
    let reflectance = record(
        2,
        "caligari phong",
        vec![
            float("ambient factor", material.ka),
            float("diffuse factor", 0.6),
            float("specular factor", ks),
            float("exponent", exponent),
            ShaderParam { name: b"specular colour".to_vec(), value: ShaderValue::Color([1.0; 3]) },
            float("transmission factor", 1.0 - material.alpha),
            float("mirror factor", 0.0),
            float("refraction", 1.0),
        ],
    );
    let records = vec![color, record(1, "none", Vec::new()), reflectance, record(3, "none", Vec::new())];
    (material, ShaderBox { records })
}

fn clamp01(x: f32) -> f32 {
    if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_facet_type_follows_how_far_normals_bend_from_their_faces() {
        assert_eq!(facet_of(None), (Facet::Faceted, 30));
        assert_eq!(facet_of(Some(0.2)), (Facet::Faceted, 30));
        assert_eq!(facet_of(Some(22.5)), (Facet::Auto, 45));
        assert_eq!(facet_of(Some(95.0)), (Facet::Smooth, 180));
    }

    #[test]
    fn a_transform_turns_gltf_y_up_into_truespace_z_up() {
        // A glTF node at (1, 2, 3), rotated 90° about glTF's Y (up).
        let world: ColumnMajor = [[0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0, 1.0]];
        let p = prefix("n", &world);
        assert_eq!(p.axes.center, [1.0, -3.0, 2.0]);
        // glTF's up axis (Y) is trueSpace's Z: the node's local Z axis stays world Z.
        assert_eq!(p.axes.z, [0.0, 0.0, 1.0]);
        assert_eq!(p.transform[3], [0.0, 0.0, 0.0, 1.0]);
    }
}
