//! `OLay` V0.01, the object's layer: its model and its fields, described once for both flavours.

pub(crate) mod ascii;
pub(crate) mod binary;

use super::I16Field;

/// `OLay` V0.01.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layer {
    pub layer_index: i16,
    pub show_notebook: i16,
    pub object_mode_off: i16,
}

/// `OLay`'s fields in binary order, as both flavours store them.
pub(crate) const FIELDS: [I16Field; 3] = [
    I16Field { label: "Layer Index", what: "the layer index", binary: "layer index", default: 0 },
    I16Field { label: "Show Notebook", what: "Show Notebook", binary: "show notebook", default: 0 },
    I16Field { label: "Object Mode Off", what: "Object Mode Off", binary: "object mode off", default: 0 },
];

impl Layer {
    pub(crate) fn from_fields([layer_index, show_notebook, object_mode_off]: [i16; 3]) -> Layer {
        Layer { layer_index, show_notebook, object_mode_off }
    }

    pub(crate) fn fields(&self) -> [i16; 3] {
        [self.layer_index, self.show_notebook, self.object_mode_off]
    }
}
