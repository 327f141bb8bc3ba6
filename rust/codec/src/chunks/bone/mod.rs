//! `Bone`, a skeleton bone: known as far as its node prefix; the rest is kept as it came, in
//! both flavours (`ascii`, `binary`).

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::{serde_text, Flavour, NodePrefix};

/// `Bone`: a skeleton bone. Only the node prefix is known; the rest is kept verbatim.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Bone {
    pub node: NodePrefix,
    #[serde(serialize_with = "serde_text::byte_count")]
    pub rest: Vec<u8>,
    pub rest_flavour: Flavour,
}
