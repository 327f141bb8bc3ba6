//! `ObRQ` V0.01, an object's radiosity settings: its model and its fields, described once for
//! both flavours.

pub(crate) mod ascii;
pub(crate) mod binary;

use super::I16Field;

/// `ObRQ` V0.01: object radiosity settings (8 bytes in binary).
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq)]
pub struct RadiosityQuality {
    pub quality: i16,
    pub max_area: i16,
    pub min_area: i16,
    pub mesh_accuracy: i16,
}

/// `ObRQ`'s fields in binary order, as both flavours store them.
pub(crate) const FIELDS: [I16Field; 4] = [
    I16Field { label: "Object Radiosity Quality:", what: "Object Radiosity Quality", binary: "radiosity quality", default: 0 },
    I16Field { label: "Object Radiosity Max Area:", what: "Object Radiosity Max Area", binary: "max area", default: 0 },
    I16Field { label: "Object Radiosity Min Area:", what: "Object Radiosity Min Area", binary: "min area", default: 0 },
    I16Field { label: "Object Radiosity Mesh Accuracy:", what: "Object Radiosity Mesh Accuracy", binary: "mesh accuracy", default: 0 },
];

impl RadiosityQuality {
    pub(crate) fn from_fields([quality, max_area, min_area, mesh_accuracy]: [i16; 4]) -> RadiosityQuality {
        RadiosityQuality { quality, max_area, min_area, mesh_accuracy }
    }

    pub(crate) fn fields(&self) -> [i16; 4] {
        [self.quality, self.max_area, self.min_area, self.mesh_accuracy]
    }
}
