//! `Mat1` V0.05–V0.08 and `PrTx` V0.01–V0.08, the material (`PrTx` only differs by carrying a
//! procedural texture): its model with its map and procedural sections, and both flavours'
//! readers and writers (`ascii`, `binary`).

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::{serde_text, Vec2, Vec3};

#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shader {
    Flat,
    Phong,
    Metal,
    /// Any other byte, kept for writing back.
    Other(u8),
}

#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Facet {
    Faceted,
    /// Smooth across edges whose angle is below the autofacet angle (degrees).
    Auto,
    Smooth,
    Other(u8),
}

/// `e:` environment map.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct EnvironmentMap {
    pub flags: u8,
    #[serde(serialize_with = "serde_text::lossy")]
    pub path: Vec<u8>,
}

/// `t:` texture map (and the image part of `b:`).
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct TextureMap {
    pub flags: u8,
    /// Path bytes as stored (often a Windows path in the writer's code page).
    #[serde(serialize_with = "serde_text::lossy")]
    pub path: Vec<u8>,
    pub offset: Vec2,
    pub repeat: Vec2,
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct BumpMap {
    pub map: TextureMap,
    pub amplitude: f32,
}

pub type Rgba = [f32; 4];

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Granite {
    pub reserved: u8,
    pub colors: [Rgba; 4],
    pub amounts: [f32; 4],
    pub sharpness: f32,
    pub scale: Vec3,
    pub seed: i16,
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Marble {
    pub reserved: u8,
    pub stone: Rgba,
    pub vein: Rgba,
    pub sharpness: f32,
    pub scale: Vec3,
    pub turbulence: i16,
    pub grain: i16,
    pub seed: i16,
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Wood {
    pub reserved: u8,
    pub spring: Rgba,
    pub summer: Rgba,
    pub ratio: f32,
    pub ring_density: f32,
    pub ring_width_variation: f32,
    pub ring_shape_variation: f32,
    pub center: Vec3,
    pub scale: Vec3,
    pub grain: i16,
    pub seed: i16,
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub enum Procedural {
    Granite(Granite),
    Marble(Marble),
    Wood(Wood),
}

/// `Mat1` (V0.05–V0.08) or `PrTx`: a material of the parent PolH, selected by `number`.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Material {
    /// True for a `PrTx` chunk.
    pub is_procedural_chunk: bool,
    pub number: u16,
    pub shader: Shader,
    pub facet: Facet,
    pub auto_angle: u8,
    pub color: Vec3,
    pub alpha: f32,
    pub ka: f32,
    pub ks: f32,
    pub exp: f32,
    pub ior: f32,
    /// trueSpace 7's extra diffuse factor (the longer of the two V0.08 layouts).
    pub kd: Option<f32>,
    pub environment: Option<EnvironmentMap>,
    pub texture: Option<TextureMap>,
    pub procedural: Option<Procedural>,
    pub bump: Option<BumpMap>,
}

impl Material {
    /// A `Mat1` with no maps: opaque, autofacet 30°, trueSpace-like ka/ks/exp, ior 1. For models
    /// the project makes itself (the sample scene, the benchmark sphere).
    pub fn plain(number: u16, shader: Shader, facet: Facet, color: Vec3) -> Material {
        Material {
            is_procedural_chunk: false,
            number,
            shader,
            facet,
            auto_angle: 30,
            color,
            alpha: 1.0,
            ka: 0.1,
            ks: 0.4,
            exp: 0.2,
            ior: 1.0,
            kd: None,
            environment: None,
            texture: None,
            procedural: None,
            bump: None,
        }
    }
}
