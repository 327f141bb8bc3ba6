//! Mat1 / PrTx (and the ShBx shader box under them) → what a metallic-roughness glTF material
//! needs. trueSpace's shaders are Phong-era; the mapping aims at "looks like trueSpace", not at
//! physical truth:
//! - flat: matte, no highlight (specular 0, roughness 1); phong: a plastic highlight (dielectric,
//!   specular strength from ks, roughness from the highlight size); metal: metallic, so the
//!   highlight takes the base colour's tint.
//! - a ShBx "constant" colour/reflectance shader is unlit (KHR_materials_unlit).
//! - alpha < 1 (Mat1 opacity, or the ShBx transmission factor) → BLEND.
//! - ior only when it says something (> 1 and not glTF's default 1.5): trueSpace writes ior 1 on
//!   opaque materials, and ior 1 would turn every highlight off.

use cobweb_codec::{Facet, Material, Procedural, Shader, ShaderBox, ShaderRecord, ShaderValue};

use crate::mesh::NormalMode;

/// A texture a material names, with its placement.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureRef {
    pub path: Vec<u8>,
    pub offset: [f32; 2],
    pub repeat: [f32; 2],
    /// Mat1's TXTR_OVERLAY: the object's colour shows where the texture is transparent
    /// (else the object is transparent there).
    pub overlay: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    pub base_color: [f32; 3],
    pub alpha: f32,
    pub metallic: f32,
    pub roughness: f32,
    pub unlit: bool,
    /// KHR_materials_specular: strength and colour.
    pub specular: Option<(f32, [f32; 3])>,
    pub ior: Option<f32>,
    pub texture: Option<TextureRef>,
    pub bump: Option<(TextureRef, f32)>,
    pub procedural: Option<Procedural>,
    pub normals: NormalMode,
}

impl Spec {
    /// Whether a mesh using this material needs its UVs: it names a texture or bump map, found
    /// or not (archives often lost the image, and a user who finds it again needs the mapping).
    pub fn wants_uvs(&self) -> bool {
        self.texture.is_some() || self.bump.is_some()
    }
}

fn clamp01(x: f32) -> f32 {
    if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

fn names_match(record: &ShaderRecord, words: &[&str]) -> bool {
    let lower = |b: &[u8]| String::from_utf8_lossy(b).to_ascii_lowercase();
    let short = lower(&record.name);
    let long = record.long_name.as_deref().map(lower).unwrap_or_default();
    words.iter().any(|w| short.contains(w) || long.contains(w))
}

fn param<'a>(record: &'a ShaderRecord, name: &str) -> Option<&'a ShaderValue> {
    record.params.iter().find(|p| p.name.eq_ignore_ascii_case(name.as_bytes())).map(|p| &p.value)
}

fn float(record: &ShaderRecord, name: &str) -> Option<f32> {
    match param(record, name)? {
        ShaderValue::Float(f) if f.is_finite() => Some(*f),
        _ => None,
    }
}

fn color(record: &ShaderRecord, name: &str) -> Option<[f32; 3]> {
    match param(record, name)? {
        ShaderValue::Color(c) => Some([clamp01(c[0]), clamp01(c[1]), clamp01(c[2])]),
        _ => None,
    }
}

/// Shininess-style exponent (Phong) → glTF roughness: GGX alpha² ≈ 2 / (n + 2).
fn roughness_from_exponent(n: f32) -> f32 {
    let n = if n.is_finite() { n.max(0.0) } else { 0.0 };
    clamp01((2.0 / (n + 2.0)).sqrt().sqrt())
}

/// Mat1's "highlight size" (0 sharp .. 1 broad) → roughness.
fn roughness_from_size(exp: f32) -> f32 {
    0.3 + 0.7 * clamp01(exp)
}

pub fn spec(m: &Material, shader_box: Option<&ShaderBox>) -> Spec {
    let mut s = Spec {
        base_color: [clamp01(m.color[0]), clamp01(m.color[1]), clamp01(m.color[2])],
        alpha: if m.alpha.is_finite() { clamp01(m.alpha) } else { 1.0 },
        metallic: 0.0,
        roughness: roughness_from_size(m.exp),
        unlit: false,
        specular: None,
        ior: (m.ior.is_finite() && m.ior > 1.0 && (m.ior - 1.5).abs() > 1e-3).then_some(m.ior.min(10.0)),
        texture: m.texture.as_ref().filter(|t| !t.path.is_empty()).map(|t| TextureRef { path: t.path.clone(), offset: t.offset, repeat: t.repeat, overlay: t.flags & 0x01 != 0 }),
        bump: m.bump.as_ref().filter(|b| !b.map.path.is_empty()).map(|b| {
            (TextureRef { path: b.map.path.clone(), offset: b.map.offset, repeat: b.map.repeat, overlay: false }, b.amplitude)
        }),
        procedural: m.procedural.clone(),
        normals: match m.facet {
            Facet::Faceted => NormalMode::Faceted,
            Facet::Smooth => NormalMode::Smooth,
            Facet::Auto => NormalMode::Auto(m.auto_angle as f32),
            Facet::Other(_) => NormalMode::Auto(m.auto_angle as f32),
        },
    };
    let ks = clamp01(m.ks);
    match m.shader {
        Shader::Flat => {
            s.roughness = 1.0;
            s.specular = Some((0.0, [1.0; 3]));
        }
        Shader::Metal => s.metallic = 1.0,
        Shader::Phong | Shader::Other(_) => s.specular = Some((clamp01(ks * 2.0), [1.0; 3])),
    }
    if let Some(sb) = shader_box {
        apply_shader_box(&mut s, sb);
    }
    if s.metallic > 0.0 {
        s.specular = None;
    }
    s
}

fn apply_shader_box(s: &mut Spec, sb: &ShaderBox) {
    for r in &sb.records {
        match r.class {
            0 => {
                if names_match(r, &["texture"]) {
                    if let Some(ShaderValue::String(path)) = param(r, "file name") {
                        if !path.is_empty() {
                            // The shader box has no overlay switch; Mat1's, when it has one.
                            let overlay = s.texture.as_ref().is_some_and(|t| t.overlay);
                            s.texture = Some(TextureRef {
                                path: path.clone(),
                                offset: [float(r, "S offset").unwrap_or(0.0), float(r, "T offset").unwrap_or(0.0)],
                                repeat: [float(r, "S repeat").unwrap_or(1.0), float(r, "T repeat").unwrap_or(1.0)],
                                overlay,
                            });
                        }
                    }
                } else if let Some(c) = color(r, "colour").or_else(|| color(r, "color")) {
                    s.base_color = c;
                }
                if names_match(r, &["constant"]) {
                    s.unlit = true;
                }
            }
            1 => {
                if let Some(o) = float(r, "opacity") {
                    s.alpha = s.alpha.min(clamp01(o));
                } else if let Some(t) = float(r, "transparency").or_else(|| float(r, "amount")) {
                    s.alpha = s.alpha.min(1.0 - clamp01(t));
                }
            }
            2 => {
                if names_match(r, &["constant"]) {
                    s.unlit = true;
                } else if names_match(r, &["matte", "flat"]) {
                    s.metallic = 0.0;
                    s.roughness = 1.0;
                    s.specular = Some((0.0, [1.0; 3]));
                } else if names_match(r, &["metal", "mirror", "chrome"]) {
                    s.metallic = 1.0;
                    if let Some(n) = float(r, "exponent").or_else(|| float(r, "roughness")) {
                        s.roughness = roughness_from_exponent(n);
                    }
                } else {
                    let strength = float(r, "specular factor").map(clamp01);
                    let tint = color(r, "specular colour").or_else(|| color(r, "specular color")).unwrap_or([1.0; 3]);
                    if let Some(k) = strength {
                        s.specular = Some((clamp01(k * 2.0), tint));
                    }
                    if let Some(n) = float(r, "exponent") {
                        s.roughness = roughness_from_exponent(n);
                    }
                }
                if let Some(t) = float(r, "transmission factor") {
                    if t > 0.0 {
                        s.alpha = s.alpha.min(1.0 - clamp01(t));
                    }
                }
                if let Some(ior) = float(r, "refraction") {
                    s.ior = (ior > 1.0 && (ior - 1.5).abs() > 1e-3).then_some(ior.min(10.0));
                }
            }
            _ => {}
        }
    }
}

/// A material for faces whose `mat#` names no Mat1: a neutral grey like trueSpace's default.
pub fn fallback() -> Spec {
    Spec {
        base_color: [0.8, 0.8, 0.8],
        alpha: 1.0,
        metallic: 0.0,
        roughness: 0.6,
        unlit: false,
        specular: None,
        ior: None,
        texture: None,
        bump: None,
        procedural: None,
        normals: NormalMode::Auto(30.0),
    }
}
