//! `Unit` V0.01: its model and its one field, described once for both flavours.

pub(crate) mod ascii;
pub(crate) mod binary;

use super::I16Field;

/// `Unit` V0.01: the unit the file's coordinates are in.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    pub units: i16,
}

/// `Unit`'s fields in binary order, as both flavours store them.
pub(crate) const FIELDS: [I16Field; 1] = [
    I16Field { label: "Units", what: "the unit", binary: "units", default: 2 },
];

impl Unit {
    pub(crate) fn from_fields([units]: [i16; 1]) -> Unit {
        Unit { units }
    }

    pub(crate) fn fields(&self) -> [i16; 1] {
        [self.units]
    }
}
