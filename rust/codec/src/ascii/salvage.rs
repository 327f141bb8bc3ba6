//! The second read of a chunk whose strict read failed: field by field (see [`Fields`]) and
//! line by line, for every type the strict reader interprets (Grou, PolH, Mat1, PrTx, Unit,
//! OLay, ObRQ, Axes, ShBx, BitM, Chan, PhAn, RSOb, Lght, Came, Bone). What could be read becomes
//! the typed body; the chunk's text is kept beside it by the caller, so it is still written
//! back byte for byte.

use super::cursor::Cursor;
use super::fields::Fields;
use crate::chunks::{axes, bitm, bone, came, chan, grou, lght, material, obrq, olay, phan, polh, rsob, shbx, unit};
use crate::registry;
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
    // Only versions whose layout we have or assume: the others never reach the strict reader.
    let minor = if registry::knows(h.kind, h.major, h.minor) { h.minor } else { registry::assumed_minor(h.kind, h.major, h.minor)? };
    let v = (h.major, minor);
    match &h.kind.0 {
        b"PolH" => {
            let (m, f) = polh::ascii_salvage::read_tolerant(c, minor);
            finish(Body::PolH(m), f)
        }
        b"Chan" => {
            let (ch, f) = chan::ascii::read_tolerant(c)?;
            finish(Body::Channel(ch), f)
        }
        b"PhAn" => {
            let (p, f) = phan::ascii::read_tolerant(c);
            finish(Body::Physics(p), f)
        }
        b"RSOb" => {
            let (s, f) = rsob::ascii::read_tolerant(c);
            finish(Body::Stream(s), f)
        }
        b"Lght" => {
            let (l, f) = lght::ascii::read_tolerant(c, minor);
            finish(Body::Light(l), f)
        }
        b"Came" => {
            let (cam, f) = came::ascii::read_tolerant(c);
            finish(Body::Camera(cam), f)
        }
        b"Bone" => {
            let (b, f) = bone::ascii::read_tolerant(c);
            finish(Body::Bone(b), f)
        }
        b"Grou" if v == (0, 1) => {
            let (g, f) = grou::ascii::read_tolerant(c);
            finish(Body::Group(g), f)
        }
        b"Mat1" if h.major == 0 && (5..=8).contains(&minor) => {
            let (m, f) = material::ascii::read_tolerant(c, false);
            finish(Body::Material(m), f)
        }
        b"PrTx" if h.major == 0 && (1..=8).contains(&minor) => {
            let (m, f) = material::ascii::read_tolerant(c, true);
            finish(Body::Material(m), f)
        }
        b"ShBx" if h.major == 0 && (2..=4).contains(&minor) => {
            let (b, f) = shbx::ascii::read_tolerant(c);
            finish(Body::ShaderBox(b), f)
        }
        b"Axes" if v == (0, 1) => {
            let (a, f) = axes::ascii::read_tolerant(c);
            finish(Body::Axes(a), f)
        }
        b"Unit" if v == (0, 1) => {
            let (u, f) = unit::ascii::read_tolerant(c);
            finish(Body::Unit(u), f)
        }
        b"OLay" if v == (0, 1) => {
            let (l, f) = olay::ascii::read_tolerant(c);
            finish(Body::Layer(l), f)
        }
        b"ObRQ" if v == (0, 1) => {
            let (r, f) = obrq::ascii::read_tolerant(c);
            finish(Body::RadiosityQuality(r), f)
        }
        b"BitM" if v == (0, 1) => {
            let (t, f) = bitm::ascii::read_tolerant(c);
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
