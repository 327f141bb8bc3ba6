//! Material specs → glTF materials, textures and images (deduplicated by file).

use std::collections::HashMap;

use gltf_json as json;
use json::validation::Checked::Valid;

use crate::warning::{Warning, WarningCode};
use cobweb_codec::Place;

use crate::material::{Spec, TextureRef};
use crate::resolve::base_name;
use crate::texture::{self, Coverage, Embedded};
use crate::TextureResolver;

/// sRGB display value → linear, as glTF factors and vertex colours are linear.
pub fn linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

pub fn linear3(c: [f32; 3]) -> [f32; 3] {
    c.map(linear)
}

/// What a texture is for.
#[derive(Clone, Copy, Debug)]
pub enum Role {
    Colour,
    /// A colour texture over the object's colour (sRGB), which shows where it is transparent.
    Overlay([f32; 3]),
    /// A bump map of this amplitude, made a normal map.
    Bump(f32),
}

#[derive(Clone, PartialEq, Eq, Hash)]
enum RoleKey {
    Colour,
    Overlay([u32; 3]),
    Bump,
}

impl Role {
    fn key(self) -> RoleKey {
        match self {
            Role::Colour => RoleKey::Colour,
            Role::Overlay(c) => RoleKey::Overlay(c.map(f32::to_bits)),
            Role::Bump(_) => RoleKey::Bump,
        }
    }
}

/// Images found so far and the textures over them.
pub struct Images {
    /// Embedded image bytes in glTF image order (placed in the buffer or as data URIs at the end).
    pub embedded: Vec<Embedded>,
    by_key: HashMap<(String, RoleKey), Option<json::Index<json::Texture>>>,
    /// What each colour texture's alpha does, by texture index.
    coverage: HashMap<u32, Coverage>,
    sampler: Option<json::Index<json::texture::Sampler>>,
    pub used_transform: bool,
    /// Base names of the textures the resolver did not have, in the order first named.
    pub missing: Vec<String>,
}

impl Images {
    pub fn new() -> Images {
        Images { embedded: Vec::new(), by_key: HashMap::new(), coverage: HashMap::new(), sampler: None, used_transform: false, missing: Vec::new() }
    }

    fn sampler(&mut self, root: &mut json::Root) -> json::Index<json::texture::Sampler> {
        *self.sampler.get_or_insert_with(|| {
            root.push(json::texture::Sampler {
                mag_filter: Some(Valid(json::texture::MagFilter::Linear)),
                min_filter: Some(Valid(json::texture::MinFilter::LinearMipmapLinear)),
                name: None,
                wrap_s: Valid(json::texture::WrappingMode::Repeat),
                wrap_t: Valid(json::texture::WrappingMode::Repeat),
                extensions: None,
                extras: None,
            })
        })
    }

    /// The texture for a path in a role, or None with a warning when the resolver has no such
    /// file or it is not an image we can read.
    pub fn texture(&mut self, root: &mut json::Root, resolver: &dyn TextureResolver, path: &[u8], role: Role, place: Place, warnings: &mut Vec<Warning>) -> Option<json::Index<json::Texture>> {
        let plain = (base_name(path), RoleKey::Colour);
        let key = (plain.0.clone(), role.key());
        if let Some(found) = self.by_key.get(&key) {
            return *found;
        }
        // An overlay of an image without alpha is the plain texture.
        if let (Role::Overlay(_), Some(&found)) = (role, self.by_key.get(&plain)) {
            if found.is_none_or(|i| !matches!(self.coverage(i), Coverage::Cutout | Coverage::Blended)) {
                return found;
            }
        }
        let bump = match role {
            Role::Bump(amplitude) => Some(amplitude),
            _ => None,
        };
        let shown = String::from_utf8_lossy(path).into_owned();
        let made = match resolver.find(path) {
            None => {
                if !self.missing.contains(&key.0) {
                    self.missing.push(key.0.clone());
                }
                warnings.push(Warning {
                    code: WarningCode::MissingTexture,
                    place,
                    message: format!("texture \"{shown}\" was not found (looked for \"{}\"); the material keeps its colour, the mesh its UVs", key.0),
                });
                None
            }
            Some(image) => {
                if let Some(note) = resolver.choice(path) {
                    warnings.push(Warning { code: WarningCode::TextureChoice, place, message: note });
                }
                let converted = match role {
                    Role::Bump(amp) => texture::normal_map(&image.name, &image.bytes, amp),
                    Role::Colour => texture::embed(&image.name, &image.bytes),
                    Role::Overlay(under) => texture::embed_over(&image.name, &image.bytes, under),
                };
                match converted {
                    Err(e) => {
                        warnings.push(Warning { code: WarningCode::BadTexture, place, message: format!("texture \"{shown}\" could not be used: {e}") });
                        None
                    }
                    Ok(embedded) => {
                        let source = json::Index::new(self.embedded.len() as u32);
                        let name = if bump.is_some() { format!("{} (normal map)", image.name) } else { image.name.clone() };
                        root.images.push(json::Image {
                            buffer_view: None,
                            mime_type: Some(json::image::MimeType(embedded.mime.to_string())),
                            name: Some(name),
                            uri: None,
                            extensions: None,
                            extras: None,
                        });
                        if embedded.alpha == Coverage::AllClear {
                            warnings.push(Warning {
                                code: WarningCode::TextureAlphaIgnored,
                                place,
                                message: format!("texture \"{shown}\" has an alpha channel that is clear everywhere, which would hide the surface; taken as opaque"),
                            });
                        }
                        let alpha = embedded.alpha;
                        self.embedded.push(embedded);
                        let sampler = self.sampler(root);
                        let index = root.push(json::Texture { name: None, sampler: Some(sampler), source, extensions: None, extras: None });
                        self.coverage.insert(index.value() as u32, alpha);
                        Some(index)
                    }
                }
            }
        };
        // An overlay that needed no compositing is the image as it is, and one not found or not
        // readable is so plainly too (said once): either serves plain use too.
        if matches!(role, Role::Overlay(_)) && made.is_none_or(|i| !matches!(self.coverage(i), Coverage::Cutout | Coverage::Blended | Coverage::Composited)) && !self.by_key.contains_key(&plain) {
            self.by_key.insert(plain, made);
        }
        self.by_key.insert(key, made);
        made
    }

    /// What the alpha of the texture `index` (made by [`Images::texture`]) does.
    pub fn coverage(&self, index: json::Index<json::Texture>) -> Coverage {
        self.coverage.get(&(index.value() as u32)).copied().unwrap_or(Coverage::Opaque)
    }

    fn info(&mut self, index: json::Index<json::Texture>, placement: &TextureRef) -> json::texture::Info {
        json::texture::Info { index, tex_coord: 0, extensions: self.transform(placement), extras: None }
    }

    /// KHR_texture_transform for trueSpace's offset/repeat, in glTF's flipped V:
    /// t = uv·repeat + offset in trueSpace's V-up space becomes scale = repeat,
    /// offset = (u offset, 1 − v repeat − v offset) on the emitted V-down coordinates.
    fn transform(&mut self, t: &TextureRef) -> Option<json::extensions::texture::Info> {
        let fix = |v: f32, d: f32| if v.is_finite() { v } else { d };
        let repeat = [fix(t.repeat[0], 1.0), fix(t.repeat[1], 1.0)];
        let offset = [fix(t.offset[0], 0.0), fix(t.offset[1], 0.0)];
        if repeat == [1.0, 1.0] && offset == [0.0, 0.0] {
            return None;
        }
        self.used_transform = true;
        Some(json::extensions::texture::Info {
            texture_transform: Some(json::extensions::texture::TextureTransform {
                offset: json::extensions::texture::TextureTransformOffset([offset[0], 1.0 - repeat[1] - offset[1]]),
                rotation: json::extensions::texture::TextureTransformRotation(0.0),
                scale: json::extensions::texture::TextureTransformScale(repeat),
                // Written out: gltf-json would otherwise serialise `null`, which is invalid.
                tex_coord: Some(0),
                extras: None,
            }),
            others: Default::default(),
        })
    }
}

/// Which extensions a document ends up using.
#[derive(Default)]
pub struct Used {
    pub unlit: bool,
    pub ior: bool,
    pub specular: bool,
}

/// Builds one glTF material. `baked` means the colour comes from COLOR_0 (a procedural).
#[allow(clippy::too_many_arguments)]
pub fn push(
    root: &mut json::Root,
    images: &mut Images,
    used: &mut Used,
    resolver: &dyn TextureResolver,
    name: String,
    spec: &Spec,
    baked: bool,
    place: Place,
    warnings: &mut Vec<Warning>,
) -> json::Index<json::Material> {
    let color_texture = spec.texture.as_ref().and_then(|t| {
        let role = if t.overlay { Role::Overlay(spec.base_color) } else { Role::Colour };
        images.texture(root, resolver, &t.path, role, place, warnings).map(|i| (i, t.clone()))
    });
    let normal_texture = spec.bump.as_ref().and_then(|(t, amp)| images.texture(root, resolver, &t.path, Role::Bump(*amp), place, warnings).map(|i| (i, t.clone())));
    // A texture map replaces the colour in trueSpace, as baked colours do.
    let base = if color_texture.is_some() || baked { [1.0, 1.0, 1.0] } else { linear3(spec.base_color) };
    let mut ext = json::extensions::material::Material::default();
    if spec.unlit {
        ext.unlit = Some(json::extensions::material::Unlit {});
        used.unlit = true;
    }
    if let Some(ior) = spec.ior.filter(|_| !spec.unlit) {
        ext.ior = Some(json::extensions::material::Ior { ior: json::extensions::material::IndexOfRefraction(ior), extras: None });
        used.ior = true;
    }
    if let Some((strength, tint)) = spec.specular.filter(|_| !spec.unlit) {
        ext.specular = Some(json::extensions::material::Specular {
            specular_factor: json::extensions::material::SpecularFactor(strength),
            specular_texture: None,
            specular_color_factor: json::extensions::material::SpecularColorFactor(linear3(tint)),
            specular_color_texture: None,
            extras: None,
        });
        used.specular = true;
    }
    let any_ext = ext.unlit.is_some() || ext.ior.is_some() || ext.specular.is_some();
    // A texture's alpha is the surface's transparency where it is not an overlay (trueSpace
    // then shows the object's colour through it, which glTF cannot: its colour shows as is).
    let coverage = match &color_texture {
        Some((i, t)) if !t.overlay => images.coverage(*i),
        _ => Coverage::Opaque,
    };
    let mode = if spec.alpha < 1.0 || coverage == Coverage::Blended {
        json::material::AlphaMode::Blend
    } else if coverage == Coverage::Cutout {
        json::material::AlphaMode::Mask
    } else {
        json::material::AlphaMode::Opaque
    };
    root.push(json::Material {
        alpha_cutoff: (mode == json::material::AlphaMode::Mask).then_some(json::material::AlphaCutoff(0.5)),
        alpha_mode: Valid(mode),
        double_sided: false,
        name: Some(name),
        pbr_metallic_roughness: json::material::PbrMetallicRoughness {
            base_color_factor: json::material::PbrBaseColorFactor([base[0], base[1], base[2], spec.alpha]),
            base_color_texture: color_texture.map(|(i, t)| images.info(i, &t)),
            metallic_factor: json::material::StrengthFactor(spec.metallic),
            roughness_factor: json::material::StrengthFactor(spec.roughness),
            metallic_roughness_texture: None,
            extensions: None,
            extras: None,
        },
        normal_texture: normal_texture.map(|(i, t)| json::material::NormalTexture {
            index: i,
            scale: 1.0,
            tex_coord: 0,
            extensions: images.transform(&t).map(|e| json::extensions::material::NormalTexture { others: transform_as_map(e) }),
            extras: None,
        }),
        occlusion_texture: None,
        emissive_texture: None,
        emissive_factor: json::material::EmissiveFactor([0.0; 3]),
        extensions: any_ext.then_some(ext),
        extras: None,
    })
}

/// gltf-json has no typed texture transform on normal textures; it goes in as raw JSON.
fn transform_as_map(e: json::extensions::texture::Info) -> serde_json::Map<String, serde_json::Value> {
    let mut map = serde_json::Map::new();
    if let Some(t) = e.texture_transform {
        if let Ok(v) = serde_json::to_value(&t) {
            map.insert("KHR_texture_transform".to_string(), v);
        }
    }
    map
}
