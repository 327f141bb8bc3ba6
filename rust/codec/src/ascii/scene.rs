//! Scene chunks no real ASCII sample shows: `Lght`, `Came` and `Bone`. The node prefix is written
//! as for any object; the light fields follow the binary layout from another public reader, one
//! labelled line each. Camera and bone bodies past the prefix are kept as they came: ASCII text
//! verbatim, binary bytes as one `BinaryData:` hex line (so binary → ASCII → binary loses nothing).

use super::cursor::Cursor;
use super::node::{read_node, write_node};
use super::out::Out;
use crate::error::Error;
use crate::model::{Bone, Camera, Flavour, Light, LightKind, NodePrefix};

pub fn read_light(c: &mut Cursor) -> Result<Light, Error> {
    let node = read_node(c)?;
    c.expect(b"Light type")?;
    let at = c.pos;
    let kind = if c.eat(b"infinite") {
        LightKind::Infinite
    } else if c.eat(b"local") {
        LightKind::Local
    } else if c.eat(b"spot") {
        LightKind::Spot
    } else {
        c.pos = at;
        LightKind::Other(c.i16("the light type")?)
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

pub fn write_light(o: &mut Out, l: &Light) -> Result<(), String> {
    write_node(o, &l.node)?;
    o.s("Light type ");
    match l.kind {
        LightKind::Infinite => o.s("infinite"),
        LightKind::Local => o.s("local"),
        LightKind::Spot => o.s("spot"),
        LightKind::Other(n) => o.i(i64::from(n)),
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

/// The node prefix, then whatever follows it, kept.
fn read_prefixed(c: &mut Cursor) -> Result<(NodePrefix, Vec<u8>, Flavour), Error> {
    let node = read_node(c)?;
    // The rest of the Transform's last line belongs to the prefix.
    let _ = c.rest_of_line();
    if c.looking_at(b"BinaryData:") {
        let save = c.pos;
        c.expect(b"BinaryData:")?;
        let data = c.hex_line()?;
        if c.at_end() {
            return Ok((node, data, Flavour::Binary));
        }
        c.pos = save;
    }
    let rest = c.bytes().to_vec();
    c.pos = c.end;
    Ok((node, rest, Flavour::Ascii))
}

fn write_prefixed(o: &mut Out, node: &NodePrefix, rest: &[u8], flavour: Flavour) -> Result<(), String> {
    write_node(o, node)?;
    match flavour {
        Flavour::Binary => {
            o.s("BinaryData:").hex(rest).nl();
        }
        Flavour::Ascii => super::verbatim(o, rest)?,
    }
    Ok(())
}

pub fn read_camera(c: &mut Cursor) -> Result<Camera, Error> {
    let (node, rest, rest_flavour) = read_prefixed(c)?;
    Ok(Camera { node, rest, rest_flavour })
}

pub fn write_camera(o: &mut Out, cam: &Camera) -> Result<(), String> {
    write_prefixed(o, &cam.node, &cam.rest, cam.rest_flavour)
}

pub fn read_bone(c: &mut Cursor) -> Result<Bone, Error> {
    let (node, rest, rest_flavour) = read_prefixed(c)?;
    Ok(Bone { node, rest, rest_flavour })
}

pub fn write_bone(o: &mut Out, b: &Bone) -> Result<(), String> {
    write_prefixed(o, &b.node, &b.rest, b.rest_flavour)
}
