//! The second read of a chunk whose strict read failed: field by field (see [`Fields`]), for
//! the types whose fields are labelled (Grou, Mat1, PrTx, ShBx, Axes, BitM, Unit, OLay, ObRQ). What could be read becomes the typed body; the chunk's
//! text is kept beside it by the caller, so it is still written back byte for byte.

use super::cursor::Cursor;
use super::fields::Fields;
use super::{blob, material, node, shbx, small};
use crate::error::Warning;
use crate::model::*;

pub struct Salvaged {
    pub body: Body,
    pub warnings: Vec<Warning>,
    pub normalised: Vec<String>,
}

/// `None` for a type without a tolerant reader, or when not one field could be read (then the
/// chunk is kept as text only, with the strict read's error).
pub fn read(h: &ChunkHeader, c: &mut Cursor) -> Option<Salvaged> {
    let v = (h.major, h.minor);
    match &h.kind.0 {
        b"Grou" if v == (0, 1) => {
            let (node, f) = node::read_node_tolerant(c);
            finish(Body::Group(Group { node }), f)
        }
        b"Mat1" if h.major == 0 && (5..=8).contains(&h.minor) => {
            let (m, f) = material::read_tolerant(c, false);
            finish(Body::Material(m), f)
        }
        b"PrTx" if h.major == 0 && (1..=8).contains(&h.minor) => {
            let (m, f) = material::read_tolerant(c, true);
            finish(Body::Material(m), f)
        }
        b"ShBx" if h.major == 0 && (2..=4).contains(&h.minor) => {
            let (b, f) = shbx::read_tolerant(c);
            finish(Body::ShaderBox(b), f)
        }
        b"Axes" if v == (0, 1) => {
            let (a, f) = small::read_axes_tolerant(c);
            finish(Body::Axes(a), f)
        }
        b"Unit" if v == (0, 1) => {
            let (u, f) = small::read_unit_tolerant(c);
            finish(Body::Unit(u), f)
        }
        b"OLay" if v == (0, 1) => {
            let (l, f) = small::read_layer_tolerant(c);
            finish(Body::Layer(l), f)
        }
        b"ObRQ" if v == (0, 1) => {
            let (r, f) = small::read_radiosity_tolerant(c);
            finish(Body::RadiosityQuality(r), f)
        }
        b"BitM" if v == (0, 1) => {
            let (t, f) = blob::read_thumbnail_tolerant(c);
            finish(Body::Thumbnail(t), f)
        }
        _ => None,
    }
}

fn finish(body: Body, mut f: Fields) -> Option<Salvaged> {
    if f.read == 0 {
        return None;
    }
    while !f.c.at_end() {
        f.skip_line("part of this chunk");
    }
    Some(Salvaged { body, warnings: f.warnings, normalised: f.normalised })
}
