//! `RSOb` V0.01, trueSpace 7's object stream, kept as its bytes in both flavours.

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::serde_text;

/// `RSOb` V0.01: trueSpace 7's opaque object stream.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Stream {
    pub version: u32,
    #[serde(serialize_with = "serde_text::byte_count")]
    pub data: Vec<u8>,
}
