//! One module per interpreted chunk kind, each holding its model (`mod.rs`), and both flavours'
//! readers and writers (`ascii.rs`, `binary.rs`), with what the flavours share of its layout said
//! once. What every kind uses (cursors, headers, the node prefix, number and text readers, the
//! salvage framework, the writers' plumbing) stays in `ascii` and `binary`; which versions each
//! kind has is in `registry`.

pub mod axes;
pub mod bitm;
pub mod bone;
pub mod came;
pub mod chan;
pub mod grou;
pub mod lght;
pub mod material;
pub mod obrq;
pub mod olay;
pub mod phan;
pub mod polh;
pub mod rsob;
pub mod shbx;
pub mod unit;

/// One i16 field of a small fixed-layout chunk (`Unit`, `OLay`, `ObRQ`), said once for both
/// flavours: its ASCII label, what messages call it in each flavour, and the value a salvaged
/// chunk takes when the field cannot be read.
pub(crate) struct I16Field {
    pub label: &'static str,
    pub what: &'static str,
    pub binary: &'static str,
    pub default: i16,
}

/// The labels of `Unit`, `OLay` and `ObRQ` together. They share one list, so that in a
/// hand-edited file a search for a misplaced field of one stops at a line of the others.
pub(crate) static I16_LABELS: std::sync::LazyLock<Vec<&'static [u8]>> =
    std::sync::LazyLock::new(|| unit::FIELDS.iter().chain(&olay::FIELDS).chain(&obrq::FIELDS).map(|f| f.label.as_bytes()).collect());
