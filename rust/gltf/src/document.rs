//! The scene → one glTF document plus its binary buffer.

use std::collections::BTreeMap;

use gltf_json as json;
use json::validation::Checked::Valid;

use crate::warning::{Warning, WarningCode};
use cobweb_codec::{Body, File, LightKind, Material, PolyMesh, ShaderBox};

use crate::buffer::Buffers;
use crate::gltf_material::{self, linear3, Images, Used};
use crate::material::{self, Spec};
use crate::math::{self, Mat4};
use crate::mesh::{self, FaceShading};
use crate::scene::{self, chunk_place, NodeKind, Scene};
use crate::{Options, Stats, TextureResolver};

pub struct Document {
    pub root: json::Root,
    pub bin: Buffers,
    pub images: Vec<crate::texture::Embedded>,
    pub warnings: Vec<Warning>,
    pub stats: Stats,
}

fn extras(chunk: usize, id: u32) -> json::extras::Extras {
    serde_json::value::RawValue::from_string(format!("{{\"cobweb\":{{\"chunk\":{chunk},\"id\":{id}}}}}")).ok()
}

/// The material's chunk (absent for the grey stand-in) and the texture paths it names, found or
/// not, so a viewer can list each material with its textures and name the missing ones.
fn material_extras(chunk: Option<usize>, spec: &Spec) -> json::extras::Extras {
    let mut tag = serde_json::Map::new();
    if let Some(chunk) = chunk {
        tag.insert("chunk".into(), chunk.into());
    }
    if let Some(t) = &spec.texture {
        tag.insert("texture".into(), String::from_utf8_lossy(&t.path).into_owned().into());
    }
    if let Some((t, _)) = &spec.bump {
        tag.insert("bump".into(), String::from_utf8_lossy(&t.path).into_owned().into());
    }
    serde_json::value::RawValue::from_string(serde_json::json!({ "cobweb": tag }).to_string()).ok()
}

fn node(name: String, chunk: usize, id: u32) -> json::Node {
    json::Node {
        camera: None,
        children: None,
        extensions: None,
        extras: extras(chunk, id),
        matrix: None,
        mesh: None,
        name: Some(name),
        rotation: None,
        scale: None,
        translation: None,
        skin: None,
        weights: None,
    }
}

fn f32s<const N: usize>(v: [f64; N]) -> [f32; N] {
    v.map(|x| x as f32)
}

struct Builder<'a> {
    file: &'a File,
    scene: Scene,
    resolver: &'a dyn TextureResolver,
    options: &'a Options,
    root: json::Root,
    buffers: Buffers,
    images: Images,
    used: Used,
    lights: Vec<json::extensions::scene::khr_lights_punctual::Light>,
    warnings: Vec<Warning>,
    stats: Stats,
    /// glTF node index of each scene node.
    gltf_node: Vec<u32>,
    /// The world matrix each glTF node really gets (its TRS composed up the tree).
    effective: Vec<Mat4>,
    /// Morph animations made: (mesh node, key times, channel name), and the PolH chunks.
    morphs: Vec<crate::animation::MorphAnimation>,
}

pub fn build(file: &File, resolver: &dyn TextureResolver, options: &Options) -> Document {
    let mut warnings = Vec::new();
    let scene = scene::build(file, &mut warnings);
    let mut b = Builder {
        file,
        scene,
        resolver,
        options,
        root: json::Root::default(),
        buffers: Buffers::new(),
        images: Images::new(),
        used: Used::default(),
        lights: Vec::new(),
        warnings,
        stats: Stats::default(),
        gltf_node: Vec::new(),
        effective: Vec::new(),
        morphs: Vec::new(),
    };
    b.root.asset = json::Asset { copyright: None, extensions: None, extras: None, generator: Some("cobweb".into()), min_version: None, version: "2.0".into() };
    b.nodes();
    if b.options.animations {
        crate::animation::add(&mut b.root, &mut b.buffers, b.file, &b.scene, &b.gltf_node, &b.effective, &b.morphs, &mut b.warnings);
    }
    b.finish()
}

impl<'a> Builder<'a> {
    fn nodes(&mut self) {
        let count = self.scene.nodes.len();
        let mut effective: Vec<Mat4> = Vec::with_capacity(count);
        for n in 0..count {
            let sn = self.scene.nodes[n].clone();
            let chunk = &self.file.chunks[sn.chunk];
            let parent_world = sn.parent.map(|p| effective[p]).unwrap_or(math::IDENTITY);
            let local = match math::inverse(&parent_world) {
                Some(inv) => math::mul(&inv, &sn.world),
                None => {
                    self.warnings.push(Warning {
                        code: WarningCode::SingularParent,
                        place: chunk_place(self.file, sn.chunk),
                        message: "the parent's matrix has a zero scale; this object is placed as if it had none".into(),
                    });
                    sn.world
                }
            };
            let trs = math::decompose(&local);
            let world = math::mul(&parent_world, &trs.matrix());
            effective.push(world);
            // What TRS cannot hold (shear) is baked into the mesh's vertices.
            let residual = math::inverse(&world).map(|inv| math::mul(&inv, &sn.world)).filter(|r| math::max_diff(r, &math::IDENTITY) > 1e-6);
            let mut gn = node(sn.name.clone(), sn.chunk, chunk.header.id);
            if !trs.is_identity() {
                gn.translation = Some(f32s(trs.translation));
                gn.rotation = Some(json::scene::UnitQuaternion(f32s(trs.rotation)));
                gn.scale = Some(f32s(trs.scale));
            }
            let mut children = Vec::new();
            match (&chunk.body, sn.kind) {
                (Body::PolH(m), NodeKind::Mesh) => {
                    if let Some((mesh, morph)) = self.mesh(sn.chunk, &sn.name, m, residual.as_ref()) {
                        let mut mn = node(format!("{} mesh", sn.name), sn.chunk, chunk.header.id);
                        mn.mesh = Some(mesh);
                        let index = self.root.push(mn);
                        if let Some((times, name)) = morph {
                            self.morphs.push(crate::animation::MorphAnimation { node: index.value() as u32, times, name, chunk: sn.chunk });
                        }
                        children.push(index);
                    }
                }
                (Body::Light(l), _) => {
                    let light = self.light(l, &sn.name);
                    gn.extensions = Some(json::extensions::scene::Node {
                        khr_lights_punctual: Some(json::extensions::scene::khr_lights_punctual::KhrLightsPunctual { light }),
                        others: Default::default(),
                    });
                }
                (Body::Camera(_), _) => {
                    gn.camera = Some(self.root.push(json::Camera {
                        name: Some(sn.name.clone()),
                        orthographic: None,
                        perspective: Some(json::camera::Perspective { aspect_ratio: None, yfov: 45f32.to_radians(), zfar: None, znear: 0.01, extensions: None, extras: None }),
                        type_: Valid(json::camera::Type::Perspective),
                        extensions: None,
                        extras: None,
                    }));
                }
                _ => {}
            }
            if !children.is_empty() {
                gn.children = Some(children);
            }
            let index = self.root.push(gn);
            self.gltf_node.push(index.value() as u32);
            if let Some(p) = sn.parent {
                let parent = &mut self.root.nodes[self.gltf_node[p] as usize];
                parent.children.get_or_insert_with(Vec::new).push(index);
            }
        }
        self.effective = effective;
        let roots: Vec<json::Index<json::Node>> = self.scene.roots.iter().map(|&r| json::Index::new(self.gltf_node[r])).collect();
        if !roots.is_empty() {
            let s = self.root.push(json::Scene { extensions: None, extras: None, name: None, nodes: roots });
            self.root.scene = Some(s);
        }
    }

    fn light(&mut self, l: &cobweb_codec::Light, name: &str) -> json::Index<json::extensions::scene::khr_lights_punctual::Light> {
        use json::extensions::scene::khr_lights_punctual as punctual;
        let (type_, spot) = match l.kind {
            LightKind::Infinite => (punctual::Type::Directional, None),
            LightKind::Spot => {
                let rad = |deg: f32| if deg.is_finite() { (deg.abs() / 2.0).to_radians() } else { 0.5 };
                let outer = rad(l.angle).clamp(0.01, std::f32::consts::FRAC_PI_2);
                let inner = rad(l.hotspot).clamp(0.0, outer * 0.999);
                (punctual::Type::Spot, Some(punctual::Spot { inner_cone_angle: inner, outer_cone_angle: outer }))
            }
            _ => (punctual::Type::Point, None),
        };
        self.lights.push(punctual::Light {
            color: linear3(l.color.map(|c| if c.is_finite() { c.clamp(0.0, 1.0) } else { 1.0 })),
            extensions: None,
            extras: None,
            intensity: 1.0,
            name: Some(name.to_string()),
            range: None,
            spot,
            type_: Valid(type_),
        });
        json::Index::new(self.lights.len() as u32 - 1)
    }

    /// The materials a PolH owns, by number (the first of two with the same number wins).
    fn materials_of(&mut self, chunk: usize) -> BTreeMap<u16, (usize, Spec)> {
        let mut out = BTreeMap::new();
        let owned = self.scene.children_of(self.file, chunk, |b| match b {
            Body::Material(m) => Some(m),
            _ => None,
        });
        for (k, m) in owned {
            let shader_box: Option<&ShaderBox> = self.scene.children_of(self.file, k, |b| match b {
                Body::ShaderBox(s) => Some(s),
                _ => None,
            })
            .first()
            .map(|(_, s)| *s);
            let m: &Material = m;
            if out.contains_key(&m.number) {
                self.warnings.push(Warning {
                    code: WarningCode::DuplicateMaterial,
                    place: chunk_place(self.file, k),
                    message: format!("a second material numbered {} for the same object is ignored", m.number),
                });
                continue;
            }
            let mut spec = material::spec(m, shader_box);
            if !self.options.bake_procedural {
                spec.procedural = None;
            }
            out.insert(m.number, (k, spec));
        }
        out
    }

    /// The mesh, and when it has morph targets their key times and animation name.
    fn mesh(&mut self, chunk: usize, name: &str, m: &PolyMesh, residual: Option<&Mat4>) -> Option<(json::Index<json::Mesh>, Option<(Vec<f32>, Vec<u8>)>)> {
        let place = chunk_place(self.file, chunk);
        let mut mats = self.materials_of(chunk);
        let fallback = material::fallback();
        let shading = |n: u16| match mats.get(&n) {
            Some((_, s)) => FaceShading { mode: s.normals, class: if s.procedural.is_some() { n as u32 + 1 } else { 0 } },
            None => FaceShading { mode: fallback.normals, class: 0 },
        };
        // UVs when a material of this object names a texture. An object with no texture at all
        // goes without (trueSpace keeps UVs on every object; unused, they would only split
        // vertices); `uses_uvs` answers the same before the conversion.
        // The textures themselves are found when the materials the faces use are made.
        let with_uvs = mats.values().any(|(_, s)| s.wants_uvs());
        let vertex_channels: Vec<&cobweb_codec::Channel> = self
            .scene
            .children_of(self.file, chunk, |b| match b {
                Body::Channel(c) if c.kind == Some(cobweb_codec::ChannelKind::Vertex) => Some(c),
                _ => None,
            })
            .into_iter()
            .map(|(_, c)| c)
            .collect();
        let animate = self.options.animations && !vertex_channels.is_empty();
        let mut built = mesh::build(m, &shading, with_uvs, animate, residual);
        self.warnings.extend(built.warnings(&name.to_string(), place));
        let triangles: usize = built.groups.iter().map(|g| g.indices.len() / 3).sum();
        if triangles == 0 {
            return None;
        }
        let vcount = built.positions.len();
        // Everything that reads the vertex arrays first: then they move into the buffer.
        let colors: Option<Vec<[f32; 3]>> = built.class.iter().any(|&c| c > 0).then(|| {
            built
                .class
                .iter()
                .zip(&built.source)
                .map(|(&class, &src)| match mats.get(&((class.max(1) - 1) as u16)).and_then(|(_, s)| s.procedural.as_ref()) {
                    Some(p) if class > 0 => linear3(crate::procedural::color_at(p, m.vertices[src as usize])),
                    _ => [1.0; 3],
                })
                .collect()
        });
        // Tangents when a found bump map made a normal texture (and there are normals to go with).
        let bumped = self.options.normals && built.uvs.is_some() && mats.values().any(|(_, s)| s.bump.is_some());
        let tangents = match (&built.uvs, bumped) {
            (Some(uvs), true) => {
                let lists: Vec<&[u32]> = built.groups.iter().map(|g| g.indices.as_slice()).collect();
                Some(crate::tangent::tangents(&built.positions, &built.normals, uvs, &lists))
            }
            _ => None,
        };
        let morph = if animate { crate::morph::build(&vertex_channels, &built.source, &m.vertices, residual) } else { None };
        let position = self.buffers.vec3(&mut self.root, std::mem::take(&mut built.positions), true);
        let normal = self.options.normals.then(|| self.buffers.vec3(&mut self.root, std::mem::take(&mut built.normals), false));
        let uv = built.uvs.take().map(|uvs| self.buffers.vec2(&mut self.root, uvs));
        let color = colors.map(|c| self.buffers.vec3(&mut self.root, c, false));
        let tangent = tangents.map(|t| self.buffers.vec4(&mut self.root, t));
        let targets: Option<Vec<json::mesh::MorphTarget>> = morph.as_ref().map(|mo| {
            mo.targets
                .iter()
                .map(|t| json::mesh::MorphTarget { positions: Some(self.buffers.vec3(&mut self.root, t.clone(), true)), normals: None, tangents: None })
                .collect()
        });
        let mut primitives = Vec::new();
        for g in std::mem::take(&mut built.groups) {
            if g.indices.is_empty() {
                continue;
            }
            let (mat_chunk, spec) = match mats.remove(&g.material) {
                Some(found) => found,
                None => {
                    self.warnings.push(Warning {
                        code: WarningCode::MissingMaterial,
                        place,
                        message: format!("{name}: faces use material {} which the object does not have; shown grey", g.material),
                    });
                    (chunk, material::fallback())
                }
            };
            let mat_place = chunk_place(self.file, mat_chunk);
            let baked = spec.procedural.is_some();
            let material = gltf_material::push(&mut self.root, &mut self.images, &mut self.used, self.resolver, format!("{name} material {}", g.material), &spec, baked, mat_place, &mut self.warnings);
            let own = (mat_chunk != chunk).then_some(mat_chunk);
            self.root.materials[material.value()].extras = material_extras(own, &spec);
            self.stats.materials += 1;
            let indices = self.buffers.indices(&mut self.root, g.indices, vcount);
            let mut attributes = BTreeMap::new();
            attributes.insert(Valid(json::mesh::Semantic::Positions), position);
            if let Some(n) = normal {
                attributes.insert(Valid(json::mesh::Semantic::Normals), n);
            }
            if let Some(t) = uv {
                attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), t);
            }
            if let Some(c) = color {
                attributes.insert(Valid(json::mesh::Semantic::Colors(0)), c);
            }
            if let Some(t) = tangent {
                attributes.insert(Valid(json::mesh::Semantic::Tangents), t);
            }
            primitives.push(json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: None,
                indices: Some(indices),
                material: Some(material),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: targets.clone(),
            });
        }
        self.stats.meshes += 1;
        self.stats.vertices += vcount;
        self.stats.triangles += triangles;
        let weights = morph.as_ref().map(|mo| vec![0.0; mo.times.len()]);
        let mesh = self.root.push(json::Mesh { extensions: None, extras: None, name: Some(name.to_string()), primitives, weights });
        Some((mesh, morph.map(|mo| (mo.times, mo.name))))
    }

    fn finish(mut self) -> Document {
        let mut used = Vec::new();
        if !self.lights.is_empty() {
            self.root.extensions = Some(json::extensions::root::Root {
                khr_lights_punctual: Some(json::extensions::root::KhrLightsPunctual { lights: std::mem::take(&mut self.lights) }),
                others: Default::default(),
            });
            used.push("KHR_lights_punctual");
        }
        if self.used.unlit {
            used.push("KHR_materials_unlit");
        }
        if self.used.ior {
            used.push("KHR_materials_ior");
        }
        if self.used.specular {
            used.push("KHR_materials_specular");
        }
        if self.images.used_transform {
            used.push("KHR_texture_transform");
        }
        self.root.extensions_used = used.into_iter().map(String::from).collect();
        self.stats.nodes = self.root.nodes.len();
        self.stats.textures = self.root.textures.len();
        self.stats.missing_textures = std::mem::take(&mut self.images.missing);
        Document { root: self.root, bin: self.buffers, images: self.images.embedded, warnings: self.warnings, stats: self.stats }
    }
}
