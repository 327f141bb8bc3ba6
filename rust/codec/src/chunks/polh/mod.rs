//! `PolH` V0.02–V0.08, the polygon mesh: both flavours' readers and writers (`ascii`, with its
//! parallel list reader and its salvage, and `binary`).

pub(crate) mod ascii;
mod ascii_par;
pub(crate) mod ascii_salvage;
pub(crate) mod binary;
