//! Bodies that start with the node prefix (name, local axes, transform): `Grou`, `Lght`, `Came`,
//! `Bone`. (`PolH` has its own module.)

use super::cursor::Cursor;
use super::out::Out;
use crate::model::*;
use crate::Error;

pub fn read_prefix(cur: &mut Cursor) -> Result<NodePrefix, Error> {
    let name = cur.name()?;
    let axes = cur.axes()?;
    let transform = cur.transform()?;
    Ok(NodePrefix { name, axes, transform })
}

pub fn write_prefix(out: &mut Out, node: &NodePrefix) -> Result<(), Error> {
    out.name(&node.name)?;
    out.axes(&node.axes);
    out.transform(&node.transform);
    Ok(())
}

pub fn read_group(cur: &mut Cursor) -> Result<Group, Error> {
    Ok(Group { node: read_prefix(cur)? })
}

/// `Came` and `Bone`: the prefix, then bytes we keep without interpreting. Only possible when
/// the body's size is known.
pub fn read_rest(cur: &mut Cursor) -> Result<(NodePrefix, Vec<u8>), Error> {
    let node = read_prefix(cur)?;
    let rest = cur.take(cur.remaining(), "rest of the body")?.to_vec();
    Ok((node, rest))
}

fn light_kind(code: i16) -> LightKind {
    match code {
        1 => LightKind::Infinite,
        2 => LightKind::Local,
        4 => LightKind::Spot,
        other => LightKind::Other(other),
    }
}

pub fn light_code(kind: LightKind) -> i16 {
    match kind {
        LightKind::Infinite => 1,
        LightKind::Local => 2,
        LightKind::Spot => 4,
        LightKind::Other(c) => c,
    }
}

/// Which optional shadow fields a light of this version and these settings stores.
fn shadow_fields(minor: u16, shadows: i16, shadow_type: i16) -> (bool, bool) {
    crate::registry::fields::light_shadow_fields(minor, shadows, shadow_type)
}

pub fn read_light(cur: &mut Cursor, minor: u16) -> Result<Light, Error> {
    let node = read_prefix(cur)?;
    let kind = light_kind(cur.i16("light type")?);
    let shadows = cur.i16("shadows")?;
    let mut shadow_type = None;
    let mut shadow_resolution = None;
    let mut shadow_sharpness = None;
    if shadows != 0 {
        let t = cur.i16("shadow type")?;
        shadow_type = Some(t);
        let (res, sharp) = shadow_fields(minor, shadows, t);
        if res {
            shadow_resolution = Some(cur.i16("shadow resolution")?);
        }
        if sharp {
            shadow_sharpness = Some(cur.i16("shadow sharpness")?);
        }
    }
    let color = cur.vec3("light colour")?;
    let angle = cur.f32("cone angle")?;
    let hotspot = cur.f32("hotspot")?;
    let falloff = cur.i16("falloff")?;
    Ok(Light { node, kind, shadows, shadow_type, shadow_resolution, shadow_sharpness, color, angle, hotspot, falloff })
}

pub fn write_light(out: &mut Out, light: &Light, minor: u16) -> Result<(), Error> {
    write_prefix(out, &light.node)?;
    out.i16(light_code(light.kind));
    out.i16(light.shadows);
    let consistent = match light.shadow_type {
        None => light.shadows == 0 && light.shadow_resolution.is_none() && light.shadow_sharpness.is_none(),
        Some(t) => {
            let (res, sharp) = shadow_fields(minor, light.shadows, t);
            light.shadows != 0 && res == light.shadow_resolution.is_some() && sharp == light.shadow_sharpness.is_some()
        }
    };
    if !consistent {
        return Err(out.error(format!(
            "the light's shadow fields do not match what Lght V0.{minor:02} with shadows {} stores",
            light.shadows
        )));
    }
    if let Some(t) = light.shadow_type {
        out.i16(t);
    }
    if let Some(r) = light.shadow_resolution {
        out.i16(r);
    }
    if let Some(s) = light.shadow_sharpness {
        out.i16(s);
    }
    out.vec3(light.color);
    out.f32(light.angle);
    out.f32(light.hotspot);
    out.i16(light.falloff);
    Ok(())
}
