//! Parent links. Ids are not unique (`OLay` reuses its object's id; `BitM`, `RSOb` and `END`
//! use 0), so a parent id names the nearest EARLIER chunk with that id that can own children.

use std::collections::HashMap;

use crate::model::{ChunkType, File};
use crate::{Place, Warning, WarningCode};

pub use crate::registry::can_own_children;

/// For each chunk, the index of its parent chunk (`None` for parent 0 = the root, and for a
/// parent id that matches no earlier chunk at all, which also gives an `orphan-parent` warning).
pub fn parents(file: &File) -> (Vec<Option<usize>>, Vec<Warning>) {
    let mut owners: HashMap<u32, usize> = HashMap::new();
    let mut others: HashMap<u32, usize> = HashMap::new();
    let mut out = Vec::with_capacity(file.chunks.len());
    let mut warnings = Vec::new();
    for (i, chunk) in file.chunks.iter().enumerate() {
        let h = &chunk.header;
        let parent = match h.parent {
            0 => None,
            // A chunk of a type that normally owns nothing (trueSpace 5 hangs a `Unit` under an
            // `Axes`) is the parent when no owner has the id.
            p => match owners.get(&p).or_else(|| others.get(&p)) {
                Some(&owner) => Some(owner),
                None => {
                    warnings.push(Warning {
                        code: WarningCode::OrphanParent,
                        place: Place {
                            chunk: Some((h.kind, h.id)),
                            offset: chunk.span.offset,
                            line: chunk.span.line,
                            column: if chunk.span.line > 0 { 1 } else { 0 },
                        },
                        message: format!("its parent id {p} matches no earlier chunk that can own it; it is shown at the top level"),
                    });
                    None
                }
            },
        };
        out.push(parent);
        if h.id != 0 && can_own_children(h.kind) {
            owners.insert(h.id, i);
        } else if h.id != 0 && h.kind != ChunkType::END {
            others.insert(h.id, i);
        }
    }
    (out, warnings)
}
