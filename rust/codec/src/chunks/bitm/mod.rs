//! `BitM`, the thumbnail: both flavours' readers and writers, and its pixels (`image`).

pub(crate) mod ascii;
pub(crate) mod binary;
pub mod image;
