//! Parent links. Ids are not unique (`OLay` reuses its object's id; `BitM`, `RSOb` and `END`
//! use 0), so a parent id names the nearest EARLIER chunk with that id that can own children.

use std::collections::HashMap;

use crate::model::{Body, ChunkType, File};
use crate::{Place, Warning, WarningCode};

pub use crate::registry::can_own_children;

/// For each chunk, the index of its parent chunk (`None` for parent 0 = the root, and for a
/// parent id that matches no earlier chunk at all, which also gives an `orphan-parent` warning).
/// A material belongs to an object and a shader box to a material, so one at the top level or
/// with such a parent id is taken as the last mesh's (the box as the last material's) before it,
/// as trueSpace writes them, and the warning says so.
pub fn parents(file: &File) -> (Vec<Option<usize>>, Vec<Warning>) {
    let mut owners: HashMap<u32, usize> = HashMap::new();
    let mut others: HashMap<u32, usize> = HashMap::new();
    let mut out = Vec::with_capacity(file.chunks.len());
    let mut warnings = Vec::new();
    let (mut last_mesh, mut last_material): (Option<usize>, Option<usize>) = (None, None);
    for (i, chunk) in file.chunks.iter().enumerate() {
        let h = &chunk.header;
        let place = Place { chunk: Some((h.kind, h.id)), offset: chunk.span.offset, line: chunk.span.line, column: if chunk.span.line > 0 { 1 } else { 0 } };
        let found = match h.parent {
            0 => None,
            // A chunk of a type that normally owns nothing (trueSpace 5 hangs a `Unit` under an
            // `Axes`) is the parent when no owner has the id.
            p => owners.get(&p).or_else(|| others.get(&p)).copied(),
        };
        let adopter = match &chunk.body {
            Body::Material(_) => last_mesh.map(|m| (m, "material", "mesh")),
            Body::ShaderBox(_) => last_material.map(|m| (m, "shader box", "material")),
            _ => None,
        };
        let parent = match (found, h.parent, adopter) {
            (Some(p), _, _) => Some(p),
            (None, 0, None) => None,
            (None, 0, Some((owner, what, whose))) => {
                let o = &file.chunks[owner].header;
                let message = format!("a {what} at the top level belongs to nothing; it is taken as the {whose}'s before it, {} id {}", o.kind.display().trim_end(), o.id);
                warnings.push(Warning { code: WarningCode::OrphanParent, place, message });
                Some(owner)
            }
            (None, p, adopter) => {
                let taken = match adopter {
                    Some((owner, what, whose)) => {
                        let o = &file.chunks[owner].header;
                        format!("as a {what}, it is taken as the {whose}'s before it, {} id {}", o.kind.display().trim_end(), o.id)
                    }
                    None => "it is shown at the top level".into(),
                };
                warnings.push(Warning { code: WarningCode::OrphanParent, place, message: format!("its parent id {p} matches no earlier chunk that can own it; {taken}") });
                adopter.map(|(owner, _, _)| owner)
            }
        };
        out.push(parent);
        match &chunk.body {
            Body::PolH(_) => last_mesh = Some(i),
            Body::Material(_) => last_material = Some(i),
            _ => {}
        }
        if h.id != 0 && can_own_children(h.kind) {
            owners.insert(h.id, i);
        } else if h.id != 0 && h.kind != ChunkType::END {
            others.insert(h.id, i);
        }
    }
    (out, warnings)
}
