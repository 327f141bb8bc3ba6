//! `Mat1` V0.05–V0.08 and `PrTx`: `mat#`, shader and facet, colour and coefficients (`kd` for
//! trueSpace 7), then the optional `environment:`, `texture:` / `granite:` / `marble:` / `wood:`
//! and `bump:` sections. Paths are length-prefixed (`texture: 9dwarf.jpg`), so any bytes survive.

use super::cursor::Cursor;
use super::out::Out;
use crate::error::{Error, ErrorKind};
use crate::model::*;

pub fn read(c: &mut Cursor, is_procedural_chunk: bool) -> Result<Material, Error> {
    c.expect(b"mat#")?;
    let number = c.u16("the material number")?;
    c.expect(b"shader:")?;
    let shader = shader_from(c)?;
    c.expect(b"facet:")?;
    let (facet, auto_angle) = facet_from(c)?;
    c.expect(b"rgb")?;
    let color = c.f32_list::<3>()?;
    c.expect(b"alpha")?;
    let alpha = c.f32()?;
    c.expect(b"ka")?;
    let ka = c.f32()?;
    c.expect(b"ks")?;
    let ks = c.f32()?;
    c.expect(b"exp")?;
    let exp = c.f32()?;
    c.expect(b"ior")?;
    let ior = c.f32()?;
    let kd = if c.eat(b"kd") { Some(c.f32()?) } else { None };
    let mut m = Material {
        is_procedural_chunk,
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
        kd,
        environment: None,
        texture: None,
        procedural: None,
        bump: None,
    };
    loop {
        if c.eat(b"environment:") {
            let path = path(c)?;
            c.expect(b"flags")?;
            m.environment = Some(EnvironmentMap { flags: c.u8("environment flags")?, path });
        } else if c.eat(b"texture:") {
            let path = path(c)?;
            let (offset, repeat) = offset_repeats(c)?;
            c.expect(b"flags")?;
            m.texture = Some(TextureMap { flags: c.u8("texture flags")?, path, offset, repeat });
        } else if c.eat(b"bump:") {
            let path = path(c)?;
            let (offset, repeat) = offset_repeats(c)?;
            c.expect(b"amp")?;
            let amplitude = c.f32()?;
            c.expect(b"flags")?;
            m.bump = Some(BumpMap { map: TextureMap { flags: c.u8("bump flags")?, path, offset, repeat }, amplitude });
        } else if c.eat(b"granite:") {
            let reserved = reserved(c)?;
            let mut colors = [[0.0; 4]; 4];
            for (i, col) in colors.iter_mut().enumerate() {
                c.expect(format!("rgba{}", i + 1).as_bytes())?;
                *col = c.f32_list::<4>()?;
            }
            let mut amounts = [0.0; 4];
            for (i, a) in amounts.iter_mut().enumerate() {
                c.expect(format!("amount{}", i + 1).as_bytes())?;
                *a = c.f32()?;
            }
            c.expect(b"sharpness")?;
            let sharpness = c.f32()?;
            c.expect(b"scale")?;
            let scale = c.f32_list::<3>()?;
            c.expect(b"seed")?;
            let seed = c.i16("the seed")?;
            m.procedural = Some(Procedural::Granite(Granite { reserved, colors, amounts, sharpness, scale, seed }));
        } else if c.eat(b"marble:") {
            let reserved = reserved(c)?;
            c.expect(b"stonergba")?;
            let stone = c.f32_list::<4>()?;
            c.expect(b"veinrgba")?;
            let vein = c.f32_list::<4>()?;
            c.expect(b"sharpness")?;
            let sharpness = c.f32()?;
            c.expect(b"scale")?;
            let scale = c.f32_list::<3>()?;
            c.expect(b"turbulence")?;
            let turbulence = c.i16("the turbulence")?;
            c.expect(b"grain")?;
            let grain = c.i16("the grain")?;
            c.expect(b"seed")?;
            let seed = c.i16("the seed")?;
            m.procedural = Some(Procedural::Marble(Marble { reserved, stone, vein, sharpness, scale, turbulence, grain, seed }));
        } else if c.eat(b"wood:") {
            let reserved = reserved(c)?;
            c.expect(b"springrgba")?;
            let spring = c.f32_list::<4>()?;
            c.expect(b"summerrgba")?;
            let summer = c.f32_list::<4>()?;
            c.expect(b"ldratio")?;
            let ratio = c.f32()?;
            c.expect(b"rdensity")?;
            let ring_density = c.f32()?;
            c.expect(b"rwidthvar")?;
            let ring_width_variation = c.f32()?;
            c.expect(b"rshapevar")?;
            let ring_shape_variation = c.f32()?;
            c.expect(b"center")?;
            let center = c.f32_list::<3>()?;
            c.expect(b"scale")?;
            let scale = c.f32_list::<3>()?;
            c.expect(b"grain")?;
            let grain = c.i16("the grain")?;
            c.expect(b"seed")?;
            let seed = c.i16("the seed")?;
            m.procedural = Some(Procedural::Wood(Wood {
                reserved,
                spring,
                summer,
                ratio,
                ring_density,
                ring_width_variation,
                ring_shape_variation,
                center,
                scale,
                grain,
                seed,
            }));
        } else {
            break;
        }
    }
    Ok(m)
}

/// trueSpace does not write the reserved byte; we do, but only when it is not 0.
fn reserved(c: &mut Cursor) -> Result<u8, Error> {
    if c.eat(b"reserved") {
        c.u8("the reserved byte")
    } else {
        Ok(0)
    }
}

fn offset_repeats(c: &mut Cursor) -> Result<(Vec2, Vec2), Error> {
    c.expect(b"offset")?;
    let offset = c.f32_list::<2>()?;
    c.expect(b"repeats")?;
    Ok((offset, c.f32_list::<2>()?))
}

/// `48D:\WINXPP Program Files\...`: a byte count, then exactly that many bytes. Without a count,
/// the rest of the line.
fn path(c: &mut Cursor) -> Result<Vec<u8>, Error> {
    c.skip_blanks();
    match split_path(c.bytes()) {
        Some((p, used)) => {
            c.pos += used;
            Ok(p.to_vec())
        }
        None if c.bytes().first().is_some_and(u8::is_ascii_digit) => {
            Err(c.err(ErrorKind::BadBody, "the path's length does not match the text that follows it"))
        }
        None => Ok(c.rest_of_line().to_vec()),
    }
}

/// A path may itself start with digits (`3348D:...` is 33 bytes of `48D:...`): the count is the
/// shortest digit prefix after whose bytes the line ends.
fn split_path(s: &[u8]) -> Option<(&[u8], usize)> {
    let digits = s.iter().take_while(|b| b.is_ascii_digit()).count().min(9);
    for k in 1..=digits {
        let n: usize = std::str::from_utf8(&s[..k]).ok()?.parse().ok()?;
        let Some(end) = k.checked_add(n).filter(|&e| e <= s.len()) else { break };
        let after = &s[end..];
        if after.is_empty() || after.starts_with(b"\n") || after.starts_with(b"\r\n") {
            return Some((&s[k..end], end));
        }
    }
    None
}

fn write_path(o: &mut Out, label: &str, p: &[u8]) -> Result<(), String> {
    let mut t = (p.len()).to_string().into_bytes();
    t.extend_from_slice(p);
    t.push(b'\n');
    if split_path(&t).map(|(q, _)| q) != Some(p) {
        return Err(format!("the path {:?} cannot be written so that it reads back the same", String::from_utf8_lossy(p)));
    }
    o.s(label).b(&t[..t.len() - 1]).nl();
    Ok(())
}

fn token<'a>(c: &mut Cursor<'a>) -> &'a [u8] {
    c.skip_ws();
    let s = c.bytes();
    let n = s.iter().take_while(|b| !b.is_ascii_whitespace()).count();
    c.pos += n;
    &s[..n]
}

fn hex_byte(t: &[u8]) -> Option<u8> {
    let h = std::str::from_utf8(t.strip_prefix(b"0x")?).ok()?;
    u8::from_str_radix(h, 16).ok()
}

fn shader_from(c: &mut Cursor) -> Result<Shader, Error> {
    let at = c.pos;
    let t = token(c);
    Ok(match t {
        b"flat" => Shader::Flat,
        b"phong" => Shader::Phong,
        b"metal" => Shader::Metal,
        _ => match hex_byte(t) {
            Some(b'f') => Shader::Flat,
            Some(b'p') => Shader::Phong,
            Some(b'm') => Shader::Metal,
            Some(b) => Shader::Other(b),
            None => {
                c.pos = at;
                return Err(c.expected("a shader (`flat`, `phong` or `metal`)"));
            }
        },
    })
}

/// `faceted`, `smooth`, `auto40`; ours when trueSpace's would lose the stored angle:
/// `faceted,30`, `smooth,30`, `0x78,30` (an unknown facet byte).
fn facet_from(c: &mut Cursor) -> Result<(Facet, u8), Error> {
    let at = c.pos;
    let t = token(c);
    let (word, angle) = match t.iter().position(|&b| b == b',') {
        Some(i) => (&t[..i], Some(&t[i + 1..])),
        None => (t, None),
    };
    let angle = match angle {
        None => Some(0),
        Some(a) => std::str::from_utf8(a).ok().and_then(|s| s.parse::<u8>().ok()),
    };
    let parsed = match (word, angle) {
        (b"faceted", Some(a)) => Some((Facet::Faceted, a)),
        (b"smooth", Some(a)) => Some((Facet::Smooth, a)),
        (w, Some(0)) if w.starts_with(b"auto") => std::str::from_utf8(&w[4..]).ok().and_then(|s| s.parse::<u8>().ok()).map(|a| (Facet::Auto, a)),
        (w, Some(a)) => hex_byte(w).map(|b| (facet_byte(b), a)),
        _ => None,
    };
    parsed.ok_or_else(|| {
        c.pos = at;
        c.skip_ws();
        c.expected("a facet (`faceted`, `smooth` or `auto` and an angle)")
    })
}

fn facet_byte(b: u8) -> Facet {
    match b {
        b'f' => Facet::Faceted,
        b'a' => Facet::Auto,
        b's' => Facet::Smooth,
        b => Facet::Other(b),
    }
}

pub fn write(o: &mut Out, m: &Material) -> Result<(), String> {
    o.s("mat# ").i(i64::from(m.number)).nl();
    o.s("shader: ");
    match m.shader {
        Shader::Flat => o.s("flat"),
        Shader::Phong => o.s("phong"),
        Shader::Metal => o.s("metal"),
        Shader::Other(b) => o.s(&format!("0x{b:02x}")),
    };
    o.s("  facet: ");
    let a = m.auto_angle;
    match m.facet {
        Facet::Auto => o.s(&format!("auto{a}")),
        Facet::Faceted if a == 0 => o.s("faceted"),
        Facet::Faceted => o.s(&format!("faceted,{a}")),
        Facet::Smooth if a == 0 => o.s("smooth"),
        Facet::Smooth => o.s(&format!("smooth,{a}")),
        Facet::Other(b) => o.s(&format!("0x{b:02x},{a}")),
    };
    o.nl();
    o.s("rgb ").fs(&m.color, ",").nl();
    o.s("alpha ").f(m.alpha).s("  ka ").f(m.ka).s("  ks ").f(m.ks).s("  exp ").f(m.exp).s("  ior ").f(m.ior);
    if let Some(kd) = m.kd {
        o.s("  kd ").f(kd);
    }
    o.nl();
    if let Some(e) = &m.environment {
        write_path(o, "environment: ", &e.path)?;
        o.s("flags ").i(i64::from(e.flags)).nl();
    }
    if let Some(t) = &m.texture {
        write_path(o, "texture: ", &t.path)?;
        o.s("offset ").fs(&t.offset, ",").s(" repeats ").fs(&t.repeat, ",").s(" flags ").i(i64::from(t.flags)).nl();
    }
    match &m.procedural {
        Some(Procedural::Granite(g)) => {
            o.s("granite:");
            write_reserved(o, g.reserved);
            o.s("rgba1 ").fs(&g.colors[0], ",").s(" rgba2 ").fs(&g.colors[1], ",").nl();
            o.s("rgba3 ").fs(&g.colors[2], ",").s(" rgba4 ").fs(&g.colors[3], ",").nl();
            o.s("amount1 ").f(g.amounts[0]).s(" amount2 ").f(g.amounts[1]).s(" amount3 ").f(g.amounts[2]).s(" amount4 ").f(g.amounts[3]).nl();
            o.s("sharpness ").f(g.sharpness).s(" scale ").fs(&g.scale, ",").s(" seed ").i(i64::from(g.seed)).nl();
        }
        Some(Procedural::Marble(mb)) => {
            o.s("marble:");
            write_reserved(o, mb.reserved);
            o.s("stonergba ").fs(&mb.stone, ",").s(" veinrgba ").fs(&mb.vein, ",").nl();
            o.s("sharpness ").f(mb.sharpness).s(" scale ").fs(&mb.scale, ",").nl();
            o.s("turbulence ").i(i64::from(mb.turbulence)).s(" grain ").i(i64::from(mb.grain)).s(" seed ").i(i64::from(mb.seed)).nl();
        }
        Some(Procedural::Wood(w)) => {
            o.s("wood:");
            write_reserved(o, w.reserved);
            o.s("springrgba ").fs(&w.spring, ",").s(" summerrgba ").fs(&w.summer, ",").nl();
            o.s("ldratio ").f(w.ratio).s(" rdensity ").f(w.ring_density).s(" rwidthvar ").f(w.ring_width_variation);
            o.s(" rshapevar ").f(w.ring_shape_variation).nl();
            o.s("center ").fs(&w.center, ",").s(" scale ").fs(&w.scale, ",").nl();
            o.s("grain ").i(i64::from(w.grain)).s(" seed ").i(i64::from(w.seed)).nl();
        }
        None => {}
    }
    if let Some(b) = &m.bump {
        write_path(o, "bump: ", &b.map.path)?;
        o.s("offset ").fs(&b.map.offset, ",").s(" repeats ").fs(&b.map.repeat, ",");
        o.s(" amp ").f(b.amplitude).s(" flags ").i(i64::from(b.map.flags)).nl();
    }
    Ok(())
}

fn write_reserved(o: &mut Out, r: u8) {
    if r != 0 {
        o.s(" reserved ").i(i64::from(r));
    }
    o.nl();
}

#[doc(hidden)]
pub fn path_fuzz(c: &mut Cursor) -> Result<Vec<u8>, Error> {
    path(c)
}
