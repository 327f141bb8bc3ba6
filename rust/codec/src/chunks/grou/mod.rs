//! `Grou` V0.01, a group: only the node prefix, in both flavours (`ascii`, `binary`).

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::NodePrefix;

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Group {
    pub node: NodePrefix,
}
