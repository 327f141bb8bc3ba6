//! `ShBx` V0.02–V0.04: trueSpace's shader box, four shader records (colour, transparency,
//! reflectance, displacement), each a class byte, a short name and typed parameters.

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

/// The records a shader box holds in every file seen; a box of unknown size is read up to this.
pub const RECORDS: usize = 4;

fn has_flags(minor: u16) -> bool {
    crate::registry::fields::shader_box_flags(minor)
}

/// A sized box that does not read whole (a parameter type we do not know, a later version's
/// fields) keeps the records before the place and the parameters of its record read so far: a
/// texture map's file name is not lost to what follows it. The caller keeps the rest.
pub fn read(cur: &mut Cursor, minor: u16, sized: bool) -> Result<ShaderBox, Error> {
    let mut records = Vec::new();
    while if sized { !cur.at_end() } else { records.len() < RECORDS } {
        let mut read_so_far = None;
        match read_record(cur, minor, &mut read_so_far) {
            Ok(r) => records.push(r),
            Err(e) => {
                let Some((r, at)) = read_so_far.filter(|_| sized) else { return Err(e) };
                records.extend((!r.params.is_empty()).then_some(r));
                if records.is_empty() {
                    return Err(e);
                }
                cur.set_pos(at);
                cur.forgiven = Some("a record that does not read is kept as far as it reads");
                break;
            }
        }
    }
    Ok(ShaderBox { records })
}

/// One record; on an error, `read_so_far` holds the record up to its last whole parameter and
/// where that parameter ends (when its class and name were read).
fn read_record(cur: &mut Cursor, minor: u16, read_so_far: &mut Option<(ShaderRecord, usize)>) -> Result<ShaderRecord, Error> {
    let class = cur.u8("shader class")?;
    let name = cur.str("shader name")?.to_vec();
    let mut r = ShaderRecord { class, name, long_name: None, params: Vec::new(), flags: None };
    let mut done = cur.pos();
    let read = (|| {
        let count = cur.u32("parameter count")?;
        // A parameter is at least a name length, a type code and a 2-byte value.
        let count = cur.check_count(count.into(), 8, "shader parameter")?;
        r.params.reserve(count);
        for _ in 0..count {
            let name = cur.str("parameter name")?.to_vec();
            let type_code = cur.u32("parameter type")?;
            let value = match type_code {
                3 => ShaderValue::Float(cur.f32("float parameter")?),
                6 => ShaderValue::Bool(cur.i32("bool parameter")?),
                7 => ShaderValue::Color(cur.vec3("colour parameter")?),
                10 => ShaderValue::String(cur.str("string parameter")?.to_vec()),
                other => return Err(cur.bad(format!("shader parameter type {other} has no known layout"))),
            };
            r.params.push(ShaderParam { name, value });
            done = cur.pos();
        }
        r.flags = if has_flags(minor) { Some(cur.u16("shader flags")?) } else { None };
        Ok(())
    })();
    match read {
        Ok(()) => Ok(r),
        Err(e) => {
            *read_so_far = Some((r, done));
            Err(e)
        }
    }
}

pub fn write(out: &mut Out, shbx: &ShaderBox, minor: u16) -> Result<(), Error> {
    for r in &shbx.records {
        if has_flags(minor) != r.flags.is_some() {
            return Err(out.error(format!(
                "ShBx V0.{minor:02} {} flags per record, but a record {}",
                if has_flags(minor) { "stores" } else { "has no" },
                if r.flags.is_some() { "has them" } else { "has none" }
            )));
        }
        out.u8(r.class);
        out.str(&r.name, "shader name")?;
        out.count(r.params.len(), "parameter count")?;
        for p in &r.params {
            out.str(&p.name, "parameter name")?;
            match &p.value {
                ShaderValue::Float(f) => {
                    out.u32(3);
                    out.f32(*f);
                }
                ShaderValue::Bool(b) => {
                    out.u32(6);
                    out.i32(*b);
                }
                ShaderValue::Color(c) => {
                    out.u32(7);
                    out.vec3(*c);
                }
                ShaderValue::String(s) => {
                    out.u32(10);
                    out.str(s, "string parameter")?;
                }
                ShaderValue::Other { type_code, data } => {
                    out.u32(*type_code);
                    out.bytes(data);
                }
            }
        }
        if let Some(f) = r.flags {
            out.u16(f);
        }
    }
    Ok(())
}

/// Whether a box can be written with size -1 and still be read back the same.
pub fn unsized_ok(shbx: &ShaderBox) -> bool {
    shbx.records.len() == RECORDS
        && shbx.records.iter().all(|r| r.params.iter().all(|p| !matches!(p.value, ShaderValue::Other { .. })))
}
