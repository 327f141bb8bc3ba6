//! `ShBx` V0.02–V0.04, the shader box: both flavours' readers and writers.

pub(crate) mod ascii;
pub(crate) mod binary;
