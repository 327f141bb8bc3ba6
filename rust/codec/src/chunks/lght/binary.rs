//! `Lght` in binary: the node prefix, the light type's code, the shadow switch, the shadow fields
//! this version stores for those settings, then colour, cone angle, hotspot and falloff.

use super::{code, from_code};
use crate::binary::cursor::Cursor;
use crate::binary::node::{read_prefix, write_prefix};
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

/// Which optional shadow fields a light of this version and these settings stores.
fn shadow_fields(minor: u16, shadows: i16, shadow_type: i16) -> (bool, bool) {
    crate::registry::fields::light_shadow_fields(minor, shadows, shadow_type)
}

pub fn read(cur: &mut Cursor, minor: u16) -> Result<Light, Error> {
    let node = read_prefix(cur)?;
    let kind = from_code(cur.i16("light type")?);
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

pub fn write(out: &mut Out, light: &Light, minor: u16) -> Result<(), Error> {
    write_prefix(out, &light.node)?;
    out.i16(code(light.kind));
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
