//! `Lght` V0.01–V0.08, a light: its model, the light types as both flavours name them, and both
//! flavours' readers and writers (`ascii`, `binary`). Which shadow fields a version stores is in
//! [`registry::fields`](crate::registry::fields).

pub(crate) mod ascii;
pub(crate) mod binary;

use crate::model::{NodePrefix, Vec3};

#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    Infinite,
    Local,
    Spot,
    Other(i16),
}

/// `Lght`: a light (layout from another public reader; no real sample known).
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Light {
    pub node: NodePrefix,
    pub kind: LightKind,
    pub shadows: i16,
    pub shadow_type: Option<i16>,
    pub shadow_resolution: Option<i16>,
    pub shadow_sharpness: Option<i16>,
    pub color: Vec3,
    pub angle: f32,
    pub hotspot: f32,
    pub falloff: i16,
}

/// The light types: ASCII's word and binary's code for each. Any other code is kept as
/// [`LightKind::Other`], which ASCII writes as the number.
pub(crate) const KINDS: [(LightKind, &str, i16); 3] = [(LightKind::Infinite, "infinite", 1), (LightKind::Local, "local", 2), (LightKind::Spot, "spot", 4)];

/// The word ASCII writes for a light type, if it has one.
pub(crate) fn word(kind: LightKind) -> Option<&'static str> {
    KINDS.iter().find(|(k, _, _)| *k == kind).map(|&(_, w, _)| w)
}

/// Binary's code for a light type.
pub(crate) fn code(kind: LightKind) -> i16 {
    match kind {
        LightKind::Other(c) => c,
        known => KINDS.iter().find(|(k, _, _)| *k == known).map_or(0, |&(_, _, c)| c),
    }
}

/// The light type a binary code means.
pub(crate) fn from_code(code: i16) -> LightKind {
    KINDS.iter().find(|(_, _, c)| *c == code).map_or(LightKind::Other(code), |&(k, _, _)| k)
}
