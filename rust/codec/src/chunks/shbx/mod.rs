//! `ShBx` V0.02–V0.04, the shader box trueSpace 4+ hangs under a material: its model and both
//! flavours' readers and writers.

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::{serde_text, Vec3};

/// A parameter value inside a shader box.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub enum ShaderValue {
    /// Type 3.
    Float(f32),
    /// Type 6, stored as i32.
    Bool(i32),
    /// Type 7: components 0..1.
    Color(Vec3),
    /// Type 10.
    String(#[serde(serialize_with = "serde_text::lossy")] Vec<u8>),
    /// Any other type code with the bytes we could not interpret (binary only).
    Other {
        type_code: u32,
        #[serde(serialize_with = "serde_text::byte_count")]
        data: Vec<u8>,
    },
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct ShaderParam {
    #[serde(serialize_with = "serde_text::lossy")]
    pub name: Vec<u8>,
    pub value: ShaderValue,
}

/// One of the four shader records of a `ShBx` (colour, transparency, reflectance, displacement).
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct ShaderRecord {
    pub class: u8,
    /// The short name (binary); e.g. `caligari texture`.
    #[serde(serialize_with = "serde_text::lossy")]
    pub name: Vec<u8>,
    /// The long name ASCII writes before it (`"texture map"`), when known.
    #[serde(serialize_with = "serde_text::lossy_opt")]
    pub long_name: Option<Vec<u8>>,
    pub params: Vec<ShaderParam>,
    /// V0.03 and later.
    pub flags: Option<u16>,
}

/// `ShBx` V0.02–V0.04: trueSpace's shader box, child of a Mat1.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct ShaderBox {
    pub records: Vec<ShaderRecord>,
}
