//! `Mat1` V0.05–V0.08 and `PrTx`: the material record, then optional sections each opened by a
//! two-byte tag (`e:` environment, `t:` texture or `g:`/`m:`/`w:` procedural, `b:` bump).
//!
//! V0.08 exists in two sizes (trueSpace 7 appends `kd` after `ior`) with nothing in the header to
//! tell them apart, so the reader takes the reading that explains the whole body.

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;


const TAGS: [&[u8; 2]; 6] = [b"e:", b"t:", b"g:", b"m:", b"w:", b"b:"];

fn shader(b: u8) -> Shader {
    match b {
        b'f' => Shader::Flat,
        b'p' => Shader::Phong,
        b'm' => Shader::Metal,
        o => Shader::Other(o),
    }
}

pub fn shader_byte(s: Shader) -> u8 {
    match s {
        Shader::Flat => b'f',
        Shader::Phong => b'p',
        Shader::Metal => b'm',
        Shader::Other(o) => o,
    }
}

fn facet(b: u8) -> Facet {
    match b {
        b'f' => Facet::Faceted,
        b'a' => Facet::Auto,
        b's' => Facet::Smooth,
        o => Facet::Other(o),
    }
}

pub fn facet_byte(f: Facet) -> u8 {
    match f {
        Facet::Faceted => b'f',
        Facet::Auto => b'a',
        Facet::Smooth => b's',
        Facet::Other(o) => o,
    }
}

fn is_tag(cur: &Cursor) -> bool {
    cur.peek(2).is_some_and(|t| TAGS.iter().any(|tag| t == &tag[..]))
}

/// `sized`: the cursor ends at the body's end. Otherwise (size -1) the body ends where the
/// sections stop and a chunk header begins. A sized body that does not read whole (a section
/// tag we do not know, a later version's fields, a writer's padding) is read again forgivingly:
/// the record and the sections before the first that does not read; the caller keeps the rest.
pub fn read(cur: &mut Cursor, procedural_chunk: bool, minor: u16, sized: bool) -> Result<Material, Error> {
    let start = cur.pos();
    match read_as(cur, procedural_chunk, minor, sized, false) {
        Err(_) if sized => {
            cur.set_pos(start);
            cur.forgiven = Some("its sections are kept as far as they read");
            read_as(cur, procedural_chunk, minor, sized, true)
        }
        read => read,
    }
}

fn read_as(cur: &mut Cursor, procedural_chunk: bool, minor: u16, sized: bool, forgiving: bool) -> Result<Material, Error> {
    let number = cur.u16("material number")?;
    let shader = shader(cur.u8("shader type")?);
    let facet = facet(cur.u8("facet type")?);
    let auto_angle = cur.u8("autofacet angle")?;
    let color = cur.vec3("colour")?;
    let [alpha, ka, ks, exp, ior] = cur.f32s::<5>("shader attributes")?;
    let mut m = Material {
        is_procedural_chunk: procedural_chunk,
        number,
        shader,
        facet,
        auto_angle,
        color,
        alpha,
        ka,
        ks,
        exp,
        ior,
        kd: None,
        environment: None,
        texture: None,
        procedural: None,
        bump: None,
    };
    let may_have_kd = crate::registry::fields::material_may_have_kd(minor);
    if forgiving {
        // kd when the 4 bytes after the record are no section's tag and read as a factor.
        let kd = cur.peek(4).filter(|_| may_have_kd && !is_tag(cur)).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]));
        if let Some(kd) = kd.filter(|k| (0.0..=1.0).contains(k)) {
            m.kd = Some(kd);
            cur.set_pos(cur.pos() + 4);
        }
        read_sections(cur, &mut m, sized, true)?;
        return Ok(m);
    }
    if !may_have_kd {
        read_sections(cur, &mut m, sized, false)?;
        return Ok(m);
    }
    let after_base = cur.pos();
    if sized {
        // Without kd first: its bytes would have to form a whole section to be mistaken for one.
        if read_sections(cur, &mut m, true, false).is_ok() {
            return Ok(m);
        }
        cur.set_pos(after_base);
        m.environment = None;
        m.texture = None;
        m.procedural = None;
        m.bump = None;
    } else if is_tag(cur) || crate::binary::plausible_header(cur.file(), cur.pos()) {
        read_sections(cur, &mut m, false, false)?;
        return Ok(m);
    }
    m.kd = Some(cur.f32("kd")?);
    read_sections(cur, &mut m, sized, false)?;
    Ok(m)
}

/// The sections; `forgiving`, up to the first that does not read (the cursor left before it).
fn read_sections(cur: &mut Cursor, m: &mut Material, sized: bool, forgiving: bool) -> Result<(), Error> {
    // Sections come in this order, each at most once: e, then t/g/m/w, then b.
    let mut stage = 0;
    loop {
        let before = cur.pos();
        match next_section(cur, m, sized, &mut stage) {
            Ok(true) => {}
            Ok(false) => return Ok(()),
            Err(_) if forgiving => {
                cur.set_pos(before);
                return Ok(());
            }
            Err(e) => return Err(e),
        }
    }
}

/// Reads one section into `m`, which changes only when the whole section reads; false when
/// there is none left.
fn next_section(cur: &mut Cursor, m: &mut Material, sized: bool, stage: &mut u8) -> Result<bool, Error> {
    {
        if cur.at_end() || (!sized && !is_tag(cur)) {
            return Ok(false);
        }
        let tag = cur.array::<2>("section tag")?;
        let this_stage = match &tag {
            b"e:" => 1,
            b"t:" | b"g:" | b"m:" | b"w:" => 2,
            b"b:" => 3,
            _ => return Err(cur.bad(format!("unknown material section tag {:?}", String::from_utf8_lossy(&tag)))),
        };
        if this_stage <= *stage {
            return Err(cur.bad(format!("material section {:?} out of order", String::from_utf8_lossy(&tag))));
        }
        *stage = this_stage;
        match &tag {
            b"e:" => {
                let flags = cur.u8("environment flags")?;
                let path = cur.str("environment path")?.to_vec();
                m.environment = Some(EnvironmentMap { flags, path });
            }
            b"t:" => m.texture = Some(read_map(cur, "texture")?),
            b"b:" => {
                let map = read_map(cur, "bump")?;
                let amplitude = cur.f32("bump amplitude")?;
                m.bump = Some(BumpMap { map, amplitude });
            }
            b"g:" => {
                let reserved = cur.u8("reserved")?;
                let f: [f32; 24] = cur.f32s("granite")?;
                let rgba = |i: usize| [f[i], f[i + 1], f[i + 2], f[i + 3]];
                m.procedural = Some(Procedural::Granite(Granite {
                    reserved,
                    colors: [rgba(0), rgba(4), rgba(8), rgba(12)],
                    amounts: [f[16], f[17], f[18], f[19]],
                    sharpness: f[20],
                    scale: [f[21], f[22], f[23]],
                    seed: cur.i16("seed")?,
                }));
            }
            b"m:" => {
                let reserved = cur.u8("reserved")?;
                let f: [f32; 12] = cur.f32s("marble")?;
                m.procedural = Some(Procedural::Marble(Marble {
                    reserved,
                    stone: [f[0], f[1], f[2], f[3]],
                    vein: [f[4], f[5], f[6], f[7]],
                    sharpness: f[8],
                    scale: [f[9], f[10], f[11]],
                    turbulence: cur.i16("turbulence")?,
                    grain: cur.i16("grain")?,
                    seed: cur.i16("seed")?,
                }));
            }
            _ => {
                let reserved = cur.u8("reserved")?;
                let f: [f32; 18] = cur.f32s("wood")?;
                m.procedural = Some(Procedural::Wood(Wood {
                    reserved,
                    spring: [f[0], f[1], f[2], f[3]],
                    summer: [f[4], f[5], f[6], f[7]],
                    ratio: f[8],
                    ring_density: f[9],
                    ring_width_variation: f[10],
                    ring_shape_variation: f[11],
                    center: [f[12], f[13], f[14]],
                    scale: [f[15], f[16], f[17]],
                    grain: cur.i16("grain")?,
                    seed: cur.i16("seed")?,
                }));
            }
        }
    }
    Ok(true)
}

fn read_map(cur: &mut Cursor, what: &str) -> Result<TextureMap, Error> {
    let flags = cur.u8(what)?;
    let path = cur.str(what)?.to_vec();
    let [u, v, ur, vr] = cur.f32s::<4>(what)?;
    Ok(TextureMap { flags, path, offset: [u, v], repeat: [ur, vr] })
}

fn write_map(out: &mut Out, tag: &[u8; 2], map: &TextureMap) -> Result<(), Error> {
    out.bytes(tag);
    out.u8(map.flags);
    out.str(&map.path, "texture path")?;
    out.vec2(map.offset);
    out.vec2(map.repeat);
    Ok(())
}

pub fn write(out: &mut Out, m: &Material, minor: u16) -> Result<(), Error> {
    if m.kd.is_some() && !crate::registry::fields::material_may_have_kd(minor) {
        return Err(out.error(format!("Mat1 V0.{minor:02} has no kd field; only V0.08 stores one")));
    }
    if m.texture.is_some() && m.procedural.is_some() {
        return Err(out.error("a material holds either a texture map or a procedural texture, not both"));
    }
    out.u16(m.number);
    out.u8(shader_byte(m.shader));
    out.u8(facet_byte(m.facet));
    out.u8(m.auto_angle);
    out.vec3(m.color);
    out.f32s(&[m.alpha, m.ka, m.ks, m.exp, m.ior]);
    if let Some(kd) = m.kd {
        out.f32(kd);
    }
    if let Some(e) = &m.environment {
        out.bytes(b"e:");
        out.u8(e.flags);
        out.str(&e.path, "environment path")?;
    }
    if let Some(t) = &m.texture {
        write_map(out, b"t:", t)?;
    }
    match &m.procedural {
        None => {}
        Some(Procedural::Granite(g)) => {
            out.bytes(b"g:");
            out.u8(g.reserved);
            for c in &g.colors {
                out.f32s(c);
            }
            out.f32s(&g.amounts);
            out.f32(g.sharpness);
            out.vec3(g.scale);
            out.i16(g.seed);
        }
        Some(Procedural::Marble(mb)) => {
            out.bytes(b"m:");
            out.u8(mb.reserved);
            out.f32s(&mb.stone);
            out.f32s(&mb.vein);
            out.f32(mb.sharpness);
            out.vec3(mb.scale);
            out.i16(mb.turbulence);
            out.i16(mb.grain);
            out.i16(mb.seed);
        }
        Some(Procedural::Wood(w)) => {
            out.bytes(b"w:");
            out.u8(w.reserved);
            out.f32s(&w.spring);
            out.f32s(&w.summer);
            out.f32s(&[w.ratio, w.ring_density, w.ring_width_variation, w.ring_shape_variation]);
            out.vec3(w.center);
            out.vec3(w.scale);
            out.i16(w.grain);
            out.i16(w.seed);
        }
    }
    if let Some(b) = &m.bump {
        write_map(out, b"b:", &b.map)?;
        out.f32(b.amplitude);
    }
    Ok(())
}
