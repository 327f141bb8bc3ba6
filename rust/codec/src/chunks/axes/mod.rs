//! `Axes` V0.01, an object's local axes: the same record as the node prefix holds
//! ([`LocalAxes`](crate::model::LocalAxes)), in both flavours (`ascii`, `binary`).

pub(crate) mod ascii;
pub(crate) mod binary;
