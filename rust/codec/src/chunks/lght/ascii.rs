//! `Lght` in ASCII (no real sample known): the node prefix as for any object, then the light
//! fields of the binary layout from another public reader, one labelled line each.

use super::{code, word, KINDS};
use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::node::{node_fields, read_node, write_node};
use crate::ascii::out::Out;
use crate::error::{Error, WarningCode};
use crate::model::{Light, LightKind};
use crate::registry::fields::light_shadow_fields;

pub fn read(c: &mut Cursor) -> Result<Light, Error> {
    let node = read_node(c)?;
    c.expect(b"Light type")?;
    let at = c.pos;
    let kind = match KINDS.iter().find(|(_, word, _)| c.eat(word.as_bytes())) {
        Some(&(kind, _, _)) => kind,
        None => {
            c.pos = at;
            LightKind::Other(c.i16("the light type")?)
        }
    };
    c.expect(b"Shadows")?;
    let shadows = c.i16("the shadow switch")?;
    let shadow_type = if c.eat(b"shadow type") { Some(c.i16("the shadow type")?) } else { None };
    let shadow_resolution = if c.eat(b"resolution") { Some(c.i16("the shadow resolution")?) } else { None };
    let shadow_sharpness = if c.eat(b"sharpness") { Some(c.i16("the shadow sharpness")?) } else { None };
    c.expect(b"rgb")?;
    let color = c.f32_list::<3>()?;
    c.expect(b"angle")?;
    let angle = c.f32()?;
    c.expect(b"hotspot")?;
    let hotspot = c.f32()?;
    c.expect(b"falloff")?;
    let falloff = c.i16("the falloff")?;
    Ok(Light { node, kind, shadows, shadow_type, shadow_resolution, shadow_sharpness, color, angle, hotspot, falloff })
}

pub fn write(o: &mut Out, l: &Light) -> Result<(), String> {
    write_node(o, &l.node)?;
    o.s("Light type ");
    match word(l.kind) {
        Some(w) => o.s(w),
        None => o.i(i64::from(code(l.kind))),
    };
    o.nl().s("Shadows ").i(i64::from(l.shadows));
    if let Some(t) = l.shadow_type {
        o.s(" shadow type ").i(i64::from(t));
    }
    if let Some(r) = l.shadow_resolution {
        o.s(" resolution ").i(i64::from(r));
    }
    if let Some(s) = l.shadow_sharpness {
        o.s(" sharpness ").i(i64::from(s));
    }
    o.nl().s("rgb ").fs(&l.color, ",").nl();
    o.s("angle ").f(l.angle).s(" hotspot ").f(l.hotspot).s(" falloff ").i(i64::from(l.falloff)).nl();
    Ok(())
}

const LIGHT_LABELS: &[&[u8]] = &[
    b"Name", b"center", b"x axis", b"y axis", b"z axis", b"Transform", b"Light type", b"Shadows", b"shadow type", b"resolution", b"sharpness", b"rgb",
    b"angle", b"hotspot", b"falloff",
];

/// Field by field (see [`Fields`]). The shadow fields are then made what this version stores
/// for the shadows read (as the binary layout has them), each change a warning.
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>, minor: u16) -> (Light, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LIGHT_LABELS);
    let tolerant = "a tolerant read does not fail";
    let node = node_fields(&mut f);
    let kind = f.field(b"Light type", "the light type", LightKind::Local, |c| {
        for &(kind, word, _) in &KINDS {
            let word = word.as_bytes();
            c.skip_blanks();
            if c.bytes().get(..word.len()).is_some_and(|w| w.eq_ignore_ascii_case(word)) {
                c.pos += word.len();
                return Ok(kind);
            }
        }
        Ok(LightKind::Other(c.i16("the light type")?))
    });
    let kind = kind.expect(tolerant);
    let shadows = f.field(b"Shadows", "the shadow switch", 0, |c| c.i16("the shadow switch")).expect(tolerant);
    let at = f.c.pos;
    let shadow_type = f.optional(b"shadow type", "the shadow type", |c| c.i16("the shadow type")).expect(tolerant);
    let resolution = f.optional(b"resolution", "the shadow resolution", |c| c.i16("the shadow resolution")).expect(tolerant);
    let sharpness = f.optional(b"sharpness", "the shadow sharpness", |c| c.i16("the shadow sharpness")).expect(tolerant);
    let (shadow_type, shadow_resolution, shadow_sharpness) = shadow_fields(&mut f, at, minor, shadows, [shadow_type, resolution, sharpness]);
    let color = f.list::<3>(b"rgb", "the colour", [1.0; 3]).expect(tolerant);
    let angle = f.field(b"angle", "the cone angle", 0.0, |c| c.f32()).expect(tolerant);
    let hotspot = f.field(b"hotspot", "the hotspot", 0.0, |c| c.f32()).expect(tolerant);
    let falloff = f.field(b"falloff", "the falloff", 0, |c| c.i16("the falloff")).expect(tolerant);
    (Light { node, kind, shadows, shadow_type, shadow_resolution, shadow_sharpness, color, angle, hotspot, falloff }, f)
}

type Shadow = (Option<i16>, Option<i16>, Option<i16>);

fn shadow_fields(f: &mut Fields, at: usize, minor: u16, shadows: i16, read: [Option<i16>; 3]) -> Shadow {
    let names = ["shadow type", "resolution", "sharpness"];
    let kept = if shadows == 0 {
        [false; 3]
    } else {
        let (res, sharp) = light_shadow_fields(minor, shadows, read[0].unwrap_or(0));
        [true, res, sharp]
    };
    let mut out = [None; 3];
    for k in 0..3 {
        out[k] = match (kept[k], read[k]) {
            (true, Some(v)) => Some(v),
            (true, None) => {
                f.warn(WarningCode::SalvagedField, at, format!("Lght V0.{minor:02} with shadows {shadows} stores a {}, and none was read; assumed 0", names[k]));
                Some(0)
            }
            (false, Some(_)) => {
                f.warn(WarningCode::SalvagedField, at, format!("Lght V0.{minor:02} with shadows {shadows} stores no {}; it stays in the text, a conversion leaves it out", names[k]));
                None
            }
            (false, None) => None,
        };
    }
    (out[0], out[1], out[2])
}
