//! `ShBx` V0.02–V0.04, trueSpace's shader box: four records, each
//! `Shader class:`, `Shader name: "long name" (short name)`, `Number of parameters:`, one line per
//! parameter (`name: type value`) and, from V0.03, `Flags:`.
//!
//! trueSpace prints colours as 0–255 integers; a binary colour that is not exactly k/255 is
//! written as floats with a decimal point (`color (0.8000001, 1.0, 1.0)`), which tells the two apart.

use super::cursor::Cursor;
use super::out::{push_f32, push_f32_g, Out};
use super::text::{parse_quoted, push_quoted};
use crate::error::{Error, ErrorKind};
use crate::model::{ShaderBox, ShaderParam, ShaderRecord, ShaderValue};

const CLASSES: [&str; 4] = ["color", "transparency", "reflectance", "displacement"];

/// The long names trueSpace shows for the short names binary files store. A record read from
/// ASCII whose long name is the usual one keeps `long_name: None`, as one read from binary does.
pub fn default_long_name(short: &[u8]) -> &[u8] {
    match short {
        b"plain" => b"plain color",
        b"caligari texture" => b"texture map",
        other => other,
    }
}

pub fn read(c: &mut Cursor) -> Result<ShaderBox, Error> {
    let mut records = Vec::new();
    while c.eat(b"Shader class:") {
        c.skip_blanks();
        let at = c.pos;
        let word = c.rest_of_line();
        let class = match CLASSES.iter().position(|w| w.as_bytes() == word) {
            Some(i) => i as u8,
            None => match std::str::from_utf8(word).ok().and_then(|s| s.parse::<u8>().ok()) {
                Some(n) => n,
                None => return Err(c_err(c, at, format!("unknown shader class `{}`", super::cursor::show(word)))),
            },
        };
        c.expect(b"Shader name:")?;
        c.skip_blanks();
        let at = c.pos;
        let line = c.rest_of_line();
        let (long, name) = parse_names(line).ok_or_else(|| c_err(c, at, "expected `\"long name\" (short name)`".into()))?;
        let long_name = if long == default_long_name(&name) { None } else { Some(long) };
        c.expect(b"Number of parameters:")?;
        let n = c.count("shader parameter", 8)?;
        let mut params = Vec::with_capacity(n);
        for _ in 0..n {
            c.skip_ws();
            let at = c.pos;
            let line = c.rest_of_line();
            params.push(parse_param(line).map_err(|(off, msg)| c_err(c, at + off, msg))?);
        }
        let flags = if c.eat(b"Flags:") { Some(c.u16("shader flags")?) } else { None };
        records.push(ShaderRecord { class, name, long_name, params, flags });
    }
    Ok(ShaderBox { records })
}

fn c_err(c: &Cursor, at: usize, msg: String) -> Error {
    Error::new(ErrorKind::BadBody, c.place_at(at), msg)
}

/// `"plain color" (plain)`, or our escaped form `"a\"b" ("c")` when the plain one is ambiguous.
fn parse_names(line: &[u8]) -> Option<(Vec<u8>, Vec<u8>)> {
    if let Some((long, rest)) = parse_quoted(line) {
        if let Some(rest) = rest.strip_prefix(b" (") {
            if let Some((short, rest)) = parse_quoted(rest) {
                if rest == b")" {
                    return Some((long, short));
                }
            }
        }
    }
    let inner = line.strip_prefix(b"\"")?.strip_suffix(b")")?;
    let k = find(inner, b"\" (")?;
    Some((inner[..k].to_vec(), inner[k + 3..].to_vec()))
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

const TYPES: [&[u8]; 4] = [b"float", b"bool", b"color", b"string"];

/// `file name: string "dwarf.jpg"` → name, value. Errors carry the byte offset within the line.
fn parse_param(line: &[u8]) -> Result<ShaderParam, (usize, String)> {
    let (name, after) = split_param_name(line).ok_or((0, "expected a shader parameter such as `exponent: float 3`".to_string()))?;
    let off = line.len() - after.len();
    let (ty, rest) = match after.iter().position(|&b| b == b' ') {
        Some(i) => (&after[..i], &after[i + 1..]),
        None => (after, &after[after.len()..]),
    };
    let bad = |what: &str| (off, format!("expected {what} after `{}`", super::cursor::show(ty)));
    let value = match ty {
        b"float" => ShaderValue::Float(one_f32(rest).ok_or_else(|| bad("a number"))?),
        b"bool" => ShaderValue::Bool(std::str::from_utf8(rest.trim_ascii()).ok().and_then(|s| s.parse().ok()).ok_or_else(|| bad("an integer"))?),
        b"color" => ShaderValue::Color(parse_color(rest).ok_or_else(|| bad("a colour `(r, g, b)`"))?),
        b"string" => ShaderValue::String(parse_string(rest).ok_or_else(|| bad("a quoted string"))?),
        t if t.starts_with(b"type") => {
            let type_code = std::str::from_utf8(&t[4..]).ok().and_then(|s| s.parse().ok()).ok_or_else(|| bad("a type number"))?;
            let hex = rest.strip_prefix(b"hex:").ok_or_else(|| bad("`hex:` and the value's bytes"))?;
            ShaderValue::Other { type_code, data: parse_hex(hex).ok_or_else(|| bad("hex bytes"))? }
        }
        _ => return Err((off, format!("unknown shader parameter type `{}`", super::cursor::show(ty)))),
    };
    Ok(ShaderParam { name, value })
}

fn is_type_word(s: &[u8]) -> bool {
    let w = s.split(|&b| b == b' ').next().unwrap_or(b"");
    TYPES.contains(&w) || (w.len() > 4 && w.starts_with(b"type") && w[4..].iter().all(u8::is_ascii_digit))
}

fn split_param_name(line: &[u8]) -> Option<(Vec<u8>, &[u8])> {
    if let Some((name, rest)) = parse_quoted(line) {
        if let Some(after) = rest.strip_prefix(b": ") {
            if is_type_word(after) {
                return Some((name, after));
            }
        }
    }
    let mut from = 0;
    while let Some(k) = find(&line[from..], b": ") {
        let k = from + k;
        if is_type_word(&line[k + 2..]) {
            return Some((line[..k].to_vec(), &line[k + 2..]));
        }
        from = k + 1;
    }
    None
}

fn one_f32(s: &[u8]) -> Option<f32> {
    let s = s.trim_ascii();
    let (v, n) = fast_float2::parse_partial::<f32, _>(s).ok()?;
    if v.is_nan() {
        if let Some(h) = s[n..].strip_prefix(b":") {
            return u32::from_str_radix(std::str::from_utf8(h).ok()?, 16).ok().map(f32::from_bits);
        }
    }
    (n == s.len()).then_some(v)
}

fn parse_color(s: &[u8]) -> Option<[f32; 3]> {
    let inner = s.trim_ascii().strip_prefix(b"(")?.strip_suffix(b")")?;
    let parts: Vec<&[u8]> = inner.split(|&b| b == b',').map(|p| p.trim_ascii()).collect();
    if parts.len() != 3 {
        return None;
    }
    let ints = parts.iter().all(|p| !p.is_empty() && p.iter().all(u8::is_ascii_digit));
    let mut out = [0.0; 3];
    for (o, p) in out.iter_mut().zip(&parts) {
        *o = if ints {
            let k: u32 = std::str::from_utf8(p).ok()?.parse().ok()?;
            k as f32 / 255.0
        } else {
            one_f32(p)?
        };
    }
    Some(out)
}

fn parse_string(s: &[u8]) -> Option<Vec<u8>> {
    if let Some(h) = s.strip_prefix(b"hex:") {
        return parse_hex(h);
    }
    let inner = s.strip_prefix(b"\"")?;
    let end = inner.iter().rposition(|&b| b == b'"')?;
    Some(inner[..end].to_vec())
}

fn parse_hex(s: &[u8]) -> Option<Vec<u8>> {
    let digits: Vec<u8> = s.iter().copied().filter(|b| !b.is_ascii_whitespace()).collect();
    if !digits.len().is_multiple_of(2) {
        return None;
    }
    digits.chunks(2).map(|p| u8::from_str_radix(std::str::from_utf8(p).ok()?, 16).ok()).collect()
}

pub fn write(o: &mut Out, b: &ShaderBox) {
    for r in &b.records {
        o.s("Shader class: ");
        match CLASSES.get(usize::from(r.class)) {
            Some(w) => o.s(w),
            None => o.i(i64::from(r.class)),
        };
        o.nl();
        let long = r.long_name.as_deref().unwrap_or_else(|| default_long_name(&r.name));
        o.s("Shader name: ");
        let mut plain = b"\"".to_vec();
        plain.extend_from_slice(long);
        plain.extend_from_slice(b"\" (");
        plain.extend_from_slice(&r.name);
        plain.push(b')');
        if !plain.iter().any(|&b| b == b'\n' || b == b'\r') && parse_names(&plain).as_ref() == Some(&(long.to_vec(), r.name.clone())) {
            o.b(&plain);
        } else {
            push_quoted(&mut o.buf, long);
            o.s(" (");
            push_quoted(&mut o.buf, &r.name);
            o.s(")");
        }
        o.nl();
        o.s("Number of parameters: ").i(r.params.len() as i64).nl();
        for p in &r.params {
            write_param(o, p);
        }
        if let Some(f) = r.flags {
            o.s("Flags: ").i(i64::from(f)).nl();
        }
    }
}

fn write_param(o: &mut Out, p: &ShaderParam) {
    let mut line = Vec::new();
    line.extend_from_slice(&p.name);
    line.extend_from_slice(b": ");
    match &p.value {
        ShaderValue::Float(v) => {
            line.extend_from_slice(b"float ");
            push_f32_g(&mut line, *v);
        }
        ShaderValue::Bool(v) => line.extend_from_slice(format!("bool {v}").as_bytes()),
        ShaderValue::Color(c) => {
            line.extend_from_slice(b"color (");
            let ints: Option<Vec<u32>> = c.iter().map(|&v| exact_byte(v)).collect();
            for (i, v) in c.iter().enumerate() {
                if i > 0 {
                    line.extend_from_slice(b", ");
                }
                match &ints {
                    Some(k) => line.extend_from_slice(k[i].to_string().as_bytes()),
                    None => push_f32(&mut line, *v, true),
                }
            }
            line.push(b')');
        }
        ShaderValue::String(s) => {
            if s.iter().any(|&b| b == b'\n' || b == b'\r') {
                line.extend_from_slice(b"string hex:");
                line.extend_from_slice(&hex(s));
            } else {
                line.extend_from_slice(b"string \"");
                line.extend_from_slice(s);
                line.push(b'"');
            }
        }
        ShaderValue::Other { type_code, data } => {
            line.extend_from_slice(format!("type{type_code} hex:").as_bytes());
            line.extend_from_slice(&hex(data));
        }
    }
    let ok = !p.name.iter().any(|&b| b == b'\n' || b == b'\r')
        && !p.name.starts_with(b" ")
        && !p.name.starts_with(b"\t")
        && parse_param(&line).ok().as_ref() == Some(p);
    if !ok {
        let mut q = Vec::new();
        push_quoted(&mut q, &p.name);
        q.extend_from_slice(&line[p.name.len()..]);
        line = q;
    }
    o.b(&line).nl();
}

/// The 0–255 integer trueSpace would print, if it reads back to exactly `v`.
fn exact_byte(v: f32) -> Option<u32> {
    let k = (v * 255.0).round();
    if !(0.0..=255.0).contains(&k) {
        return None;
    }
    let k = k as u32;
    ((k as f32 / 255.0).to_bits() == v.to_bits()).then_some(k)
}

fn hex(b: &[u8]) -> Vec<u8> {
    let mut o = Out::default();
    o.hex(b);
    o.buf.pop();
    o.buf
}
