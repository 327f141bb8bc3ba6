//! `Mat1` V0.05–V0.08 and `PrTx`: `mat#`, shader and facet, colour and coefficients (`kd` for
//! trueSpace 7), then the optional `environment:`, `texture:` / `granite:` / `marble:` / `wood:`
//! and `bump:` sections. Paths are length-prefixed (`texture: 9dwarf.jpg`), so any bytes survive.

use crate::WarningCode;
use crate::ascii::cursor::{show, Cursor};
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::error::{Error, ErrorKind};
use crate::model::*;

/// Every label a material's text holds: a search for a misplaced field stops at any of them.
const LABELS: &[&[u8]] = &[
    b"mat#", b"shader:", b"facet:", b"rgb", b"alpha", b"ka", b"ks", b"exp", b"ior", b"kd", b"environment:", b"texture:",
    b"bump:", b"granite:", b"marble:", b"wood:", b"flags", b"offset", b"repeats", b"amp", b"reserved", b"rgba1", b"rgba2",
    b"rgba3", b"rgba4", b"amount1", b"amount2", b"amount3", b"amount4", b"sharpness", b"scale", b"seed", b"stonergba",
    b"veinrgba", b"turbulence", b"grain", b"springrgba", b"summerrgba", b"ldratio", b"rdensity", b"rwidthvar",
    b"rshapevar", b"center",
];

pub fn read(c: &mut Cursor, is_procedural_chunk: bool) -> Result<Material, Error> {
    read_fields(&mut Fields::new(c, Mode::Strict, LABELS), is_procedural_chunk)
}

/// Field by field, whatever is irregular: see [`Fields`]. The defaults are those of
/// [`Material::plain`].
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>, is_procedural_chunk: bool) -> (Material, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let m = read_fields(&mut f, is_procedural_chunk).expect("a tolerant read does not fail");
    (m, f)
}

fn read_fields(f: &mut Fields, is_procedural_chunk: bool) -> Result<Material, Error> {
    let d = Material::plain(0, Shader::Phong, Facet::Auto, [0.8, 0.8, 0.8]);
    let number = f.field(b"mat#", "the material number", d.number, |c| c.u16("the material number"))?;
    let shader = f.field(b"shader:", "the shader", d.shader, shader_from)?;
    let (facet, auto_angle) = f.field(b"facet:", "the facet", (d.facet, d.auto_angle), facet_from)?;
    f.c.skip_ws();
    let at = f.c.pos;
    let mut color = f.list::<3>(b"rgb", "the colour", d.color)?;
    // `rgb 255,128,0`: whole numbers past 1, typed without a point, are a hand edit in the 0–255
    // scale the shader box's colours use (trueSpace's own are 0–1). The tolerant read scales them
    // and says so. Our writer puts a point in an over-bright whole colour so that it reads back.
    let typed = &f.c.file()[at..f.c.pos];
    if looks_0_to_255(&color) && !typed.iter().any(|b| matches!(b, b'.' | b'e' | b'E')) {
        if !f.tolerant() {
            return Err(f.c.err(ErrorKind::BadBody, "a colour in 0–255"));
        }
        let scaled = color.map(|c| c / 255.0);
        f.warn(WarningCode::SalvagedField, at, format!("the colour (`rgb`) {color:?} is in 0–255, not trueSpace's 0–1; read as {scaled:?}"));
        color = scaled;
    }
    let alpha = f.field(b"alpha", "the alpha", d.alpha, |c| c.f32())?;
    let ka = f.field(b"ka", "the ambient factor", d.ka, |c| c.f32())?;
    let ks = f.field(b"ks", "the specular factor", d.ks, |c| c.f32())?;
    let exp = f.field(b"exp", "the highlight size", d.exp, |c| c.f32())?;
    let ior = f.field(b"ior", "the index of refraction", d.ior, |c| c.f32())?;
    let kd = f.optional(b"kd", "the diffuse factor", |c| c.f32())?;
    let mut m = Material { is_procedural_chunk, number, shader, facet, auto_angle, color, alpha, ka, ks, exp, ior, kd, ..d };
    loop {
        if f.eat(b"environment:") {
            let path = path(f, "the environment map's path")?;
            let flags = f.field(b"flags", "the environment map's flags", 0, |c| c.u8("environment flags"))?;
            m.environment = Some(EnvironmentMap { flags, path });
        } else if f.eat(b"texture:") {
            let path = path(f, "the texture's path")?;
            let (offset, repeat) = offset_repeats(f, "texture")?;
            let flags = f.field(b"flags", "the texture's flags", 2, |c| c.u8("texture flags"))?;
            m.texture = Some(TextureMap { flags, path, offset, repeat });
        } else if f.eat(b"bump:") {
            let path = path(f, "the bump map's path")?;
            let (offset, repeat) = offset_repeats(f, "bump map")?;
            let amplitude = f.field(b"amp", "the bump amplitude", 1.0, |c| c.f32())?;
            let flags = f.field(b"flags", "the bump map's flags", 2, |c| c.u8("bump flags"))?;
            m.bump = Some(BumpMap { map: TextureMap { flags, path, offset, repeat }, amplitude });
        } else if f.eat(b"granite:") {
            let reserved = reserved(f)?;
            let mut colors = [[0.0; 4]; 4];
            for (i, col) in colors.iter_mut().enumerate() {
                *col = f.list::<4>(format!("rgba{}", i + 1).as_bytes(), "a granite colour", [0.5, 0.5, 0.5, 1.0])?;
            }
            let mut amounts = [0.0; 4];
            for (i, a) in amounts.iter_mut().enumerate() {
                *a = f.field(format!("amount{}", i + 1).as_bytes(), "a granite amount", 0.25, |c| c.f32())?;
            }
            let sharpness = f.field(b"sharpness", "the sharpness", 0.5, |c| c.f32())?;
            let scale = f.list::<3>(b"scale", "the scale", [1.0; 3])?;
            let seed = f.field(b"seed", "the seed", 0, |c| c.i16("the seed"))?;
            m.procedural = Some(Procedural::Granite(Granite { reserved, colors, amounts, sharpness, scale, seed }));
        } else if f.eat(b"marble:") {
            let reserved = reserved(f)?;
            let stone = f.list::<4>(b"stonergba", "the stone colour", [0.9, 0.9, 0.9, 1.0])?;
            let vein = f.list::<4>(b"veinrgba", "the vein colour", [0.3, 0.3, 0.3, 1.0])?;
            let sharpness = f.field(b"sharpness", "the sharpness", 0.5, |c| c.f32())?;
            let scale = f.list::<3>(b"scale", "the scale", [1.0; 3])?;
            let turbulence = f.field(b"turbulence", "the turbulence", 0, |c| c.i16("the turbulence"))?;
            let grain = f.field(b"grain", "the grain", 0, |c| c.i16("the grain"))?;
            let seed = f.field(b"seed", "the seed", 0, |c| c.i16("the seed"))?;
            m.procedural = Some(Procedural::Marble(Marble { reserved, stone, vein, sharpness, scale, turbulence, grain, seed }));
        } else if f.eat(b"wood:") {
            let reserved = reserved(f)?;
            let spring = f.list::<4>(b"springrgba", "the spring-wood colour", [0.8, 0.6, 0.4, 1.0])?;
            let summer = f.list::<4>(b"summerrgba", "the summer-wood colour", [0.5, 0.3, 0.2, 1.0])?;
            let ratio = f.field(b"ldratio", "the light/dark ratio", 0.5, |c| c.f32())?;
            let ring_density = f.field(b"rdensity", "the ring density", 1.0, |c| c.f32())?;
            let ring_width_variation = f.field(b"rwidthvar", "the ring width variation", 0.0, |c| c.f32())?;
            let ring_shape_variation = f.field(b"rshapevar", "the ring shape variation", 0.0, |c| c.f32())?;
            let center = f.list::<3>(b"center", "the centre", [0.0; 3])?;
            let scale = f.list::<3>(b"scale", "the scale", [1.0; 3])?;
            let grain = f.field(b"grain", "the grain", 0, |c| c.i16("the grain"))?;
            let seed = f.field(b"seed", "the seed", 0, |c| c.i16("the seed"))?;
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
        } else if f.tolerant() && !f.c.at_end() {
            f.skip_line("a material field");
        } else {
            break;
        }
    }
    Ok(m)
}

/// trueSpace does not write the reserved byte; we do, but only when it is not 0.
fn reserved(f: &mut Fields) -> Result<u8, Error> {
    Ok(f.optional(b"reserved", "the reserved byte", |c| c.u8("the reserved byte"))?.unwrap_or(0))
}

fn offset_repeats(f: &mut Fields, map: &str) -> Result<(Vec2, Vec2), Error> {
    let offset = f.list::<2>(b"offset", &format!("the {map}'s offset"), [0.0; 2])?;
    let repeat = f.list::<2>(b"repeats", &format!("the {map}'s repeats"), [1.0; 2])?;
    Ok((offset, repeat))
}

/// `48D:\WINXPP Program Files\...`: a byte count, then exactly that many bytes. Without a count,
/// the rest of the line. Tolerant, as real files have them: blanks after the counted bytes
/// (trueSpace 5 writes one), and a count a hand edit made stale (the rest of the line is taken).
fn path(f: &mut Fields, what: &str) -> Result<Vec<u8>, Error> {
    let tolerant = f.tolerant();
    let c = &mut *f.c;
    c.skip_blanks();
    if let Some((p, used)) = split_path(c.bytes(), false) {
        c.pos += used;
        f.read += 1;
        return Ok(p.to_vec());
    }
    let at = c.pos;
    let counted = c.bytes().first().is_some_and(u8::is_ascii_digit);
    if !counted {
        let line = c.rest_of_line();
        // `texture: "wood.bmp"`, quoted as a shader box's file name is: the path inside.
        if let Some(inner) = line.trim_ascii_end().strip_prefix(b"\"").and_then(|t| t.strip_suffix(b"\"")) {
            if !tolerant {
                c.pos = at;
                return Err(c.err(ErrorKind::BadBody, "a path in quotes"));
            }
            f.read += 1;
            f.warn(WarningCode::SalvagedField, at, format!("{what} is in quotes, without its length; read as \"{}\"", show(inner)));
            return Ok(inner.to_vec());
        }
        f.read += 1;
        return Ok(line.to_vec());
    }
    if !tolerant {
        return Err(c.err(ErrorKind::BadBody, "the path's length does not match the text that follows it"));
    }
    if let Some((p, used)) = split_path(c.bytes(), true) {
        c.pos += used;
        f.read += 1;
        f.quiet(at, &format!("blanks after {what} dropped"));
        return Ok(p.to_vec());
    }
    let line = c.rest_of_line();
    let digits = line.iter().take_while(|b| b.is_ascii_digit()).count().min(9);
    let p = line[digits..].trim_ascii_end().to_vec();
    f.read += 1;
    let count = String::from_utf8_lossy(&line[..digits]).into_owned();
    f.warn(
        WarningCode::StalePathCount,
        at,
        format!("{what} says it is {count} bytes long, but {} follow it on the line (edited by hand?); took the rest of the line, \"{}\"", p.len(), show(&p)),
    );
    Ok(p)
}

/// A path may itself start with digits (`3348D:...` is 33 bytes of `48D:...`): the count is the
/// shortest digit prefix after whose bytes the line ends (after blanks, when `blanks`).
fn split_path(s: &[u8], blanks: bool) -> Option<(&[u8], usize)> {
    let digits = s.iter().take_while(|b| b.is_ascii_digit()).count().min(9);
    for k in 1..=digits {
        let n: usize = std::str::from_utf8(&s[..k]).ok()?.parse().ok()?;
        let Some(end) = k.checked_add(n).filter(|&e| e <= s.len()) else { break };
        let mut after = &s[end..];
        let mut used = end;
        if blanks {
            let b = after.iter().take_while(|&&b| b == b' ' || b == b'\t').count();
            after = &after[b..];
            used += b;
        }
        if after.is_empty() || after.starts_with(b"\n") || after.starts_with(b"\r\n") {
            return Some((&s[k..end], used));
        }
    }
    None
}

fn write_path(o: &mut Out, label: &str, p: &[u8]) -> Result<(), String> {
    let mut t = (p.len()).to_string().into_bytes();
    t.extend_from_slice(p);
    t.push(b'\n');
    if split_path(&t, false).map(|(q, _)| q) != Some(p) {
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
    // Any case (`Phong`, `METAL`: hand edits): the text itself is kept for the write-back.
    Ok(match &t.to_ascii_lowercase()[..] {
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
    let lower = token(c).to_ascii_lowercase();
    let t = &lower[..];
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

/// Whole numbers past 1: what a colour typed in 0–255 holds.
fn looks_0_to_255(color: &[f32; 3]) -> bool {
    color.iter().any(|&c| c > 1.0) && color.iter().all(|&c| c.fract() == 0.0 && (0.0..=255.0).contains(&c))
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
    if looks_0_to_255(&m.color) {
        o.s("rgb ");
        for (i, &v) in m.color.iter().enumerate() {
            o.s(if i > 0 { "," } else { "" }).f(v).s(".0");
        }
        o.nl();
    } else {
        o.s("rgb ").fs(&m.color, ",").nl();
    }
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
    path(&mut Fields::new(c, Mode::Tolerant, LABELS), "a fuzzed path")
}
