//! `Lght`: both flavours' readers and writers.

pub(crate) mod ascii;
