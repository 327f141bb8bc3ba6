//! `Chan` V0.11/V0.12, an animation channel: its model, and both flavours' readers and writers
//! (`ascii`, `binary`). What both flavours share is said once here: the channel types with
//! their key layouts.

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::{serde_text, Vec3};

/// One key of an animation channel.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq)]
pub struct Key {
    pub time: f32,
    pub acc: f32,
    /// Move channels: tension, continuity, bias.
    pub tcb: Option<Vec3>,
    /// Rotate: quaternion `w x y z`; Move and Vertex: position in `[0..3]`, `[3]` unused (0).
    pub value: [f32; 4],
}

#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChannelKind {
    Rotate,
    Move,
    Vertex,
}

/// `Chan` V0.11/V0.12: an animation channel of its parent object.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Channel {
    #[serde(serialize_with = "serde_text::lossy")]
    pub name: Vec<u8>,
    /// As stored (`Rotate`, `Move`, `Vertex`); `kind` is its meaning when known.
    #[serde(serialize_with = "serde_text::lossy")]
    pub type_name: Vec<u8>,
    pub kind: Option<ChannelKind>,
    pub vertex: Option<i32>,
    pub flags: u16,
    pub keys: Vec<Key>,
}

/// The channel types as both flavours store their names; a type not listed has no known key
/// layout (such a channel is kept raw).
pub(crate) const KINDS: [(&[u8], ChannelKind); 3] = [(b"Rotate", ChannelKind::Rotate), (b"Move", ChannelKind::Move), (b"Vertex", ChannelKind::Vertex)];

/// The type a stored name means.
pub(crate) fn kind_of(type_name: &[u8]) -> Option<ChannelKind> {
    KINDS.iter().find(|(w, _)| *w == type_name).map(|&(_, k)| k)
}
