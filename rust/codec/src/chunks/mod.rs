//! One module per chunk kind, holding its model and both flavours' readers and writers, and what
//! the flavours share of its layout said once. Kinds not yet moved here live in `model`,
//! `ascii` and `binary`.

pub mod axes;
pub mod bitm;
pub mod chan;
pub mod lght;
pub mod material;
pub mod phan;
pub mod polh;
pub mod shbx;
