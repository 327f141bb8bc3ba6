//! `ShBx` V0.02–V0.04, trueSpace's shader box: four records, each
//! `Shader class:`, `Shader name: "long name" (short name)`, `Number of parameters:`, one line per
//! parameter (`name: type value`) and, from V0.03, `Flags:`.
//!
//! trueSpace prints colours as 0–255 integers; a binary colour that is not exactly k/255 is
//! written as floats with a decimal point (`color (0.8000001, 1.0, 1.0)`), which tells the two apart.

use crate::WarningCode;
use crate::ascii::cursor::{show, Cursor};
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::{push_f32, push_f32_g, Out};
use crate::ascii::text::{parse_quoted, push_quoted};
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

const LABELS: &[&[u8]] = &[b"Shader class:", b"Shader name:", b"Number of parameters:", b"Flags:"];

pub fn read(c: &mut Cursor) -> Result<ShaderBox, Error> {
    read_fields(&mut Fields::new(c, Mode::Strict, LABELS))
}

/// Record by record and line by line, whatever is irregular: an unquoted string, a stale
/// parameter count, a line that is no parameter (see [`Fields`]).
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (ShaderBox, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let b = read_fields(&mut f).expect("a tolerant read does not fail");
    (b, f)
}

fn read_fields(f: &mut Fields) -> Result<ShaderBox, Error> {
    let mut records = Vec::new();
    loop {
        if !f.eat(b"Shader class:") {
            if f.tolerant() && !f.c.at_end() {
                f.skip_line("part of a shader record");
                continue;
            }
            break;
        }
        f.c.skip_blanks();
        let at = f.c.pos;
        let written = f.c.rest_of_line();
        let word = if f.tolerant() { written.trim_ascii_end() } else { written };
        let class = match CLASSES.iter().position(|w| w.as_bytes() == word) {
            Some(i) => i as u8,
            None if f.tolerant() && CLASSES.iter().any(|w| w.as_bytes().eq_ignore_ascii_case(word)) => {
                let i = CLASSES.iter().position(|w| w.as_bytes().eq_ignore_ascii_case(word)).unwrap_or(0);
                f.warn(WarningCode::SalvagedField, at, format!("shader class `{}` read as `{}`", show(word), CLASSES[i]));
                i as u8
            }
            None => match std::str::from_utf8(word).ok().and_then(|s| s.parse::<u8>().ok()) {
                Some(n) => n,
                None if f.tolerant() => {
                    let n = records.len().min(255) as u8;
                    f.warn(WarningCode::SalvagedField, at, format!("unknown shader class `{}`; assumed {} (its place in the box)", show(word), class_name(n)));
                    n
                }
                None => return Err(c_err(f.c, at, format!("unknown shader class `{}`", show(word)))),
            },
        };
        if written.len() != word.len() {
            f.quiet(at, "blanks after the shader class dropped");
        }
        let tolerant = f.tolerant();
        let none = (b"none".to_vec(), b"none".to_vec(), None);
        let (long, name, loose) = f.field(b"Shader name:", "the shader name", none, |c| {
            c.skip_blanks();
            let at = c.pos;
            let line = c.rest_of_line();
            match parse_names(line) {
                Some((long, short)) => Ok((long, short, None)),
                None => match parse_names(&squeeze_blanks(line)).or_else(|| parse_names_loose(line)).filter(|_| tolerant) {
                    Some((long, short)) => Ok((long, short, Some(at))),
                    None => Err(c_err(c, at, "expected `\"long name\" (short name)`".into())),
                },
            }
        })?;
        if let Some(at) = loose {
            f.warn(WarningCode::SalvagedField, at, format!("the shader name is not written `\"long name\" (short name)`; read it as \"{}\" ({})", show(&long), show(&name)));
        }
        let long_name = if long == default_long_name(&name) { None } else { Some(long) };
        let n = f.field(b"Number of parameters:", "the parameter count", 0, |c| c.count("shader parameter", 8))?;
        let params = if f.tolerant() { params_tolerant(f, n) } else { params_strict(f.c, n)? };
        let flags = f.optional(b"Flags:", "the shader flags", |c| c.u16("shader flags"))?;
        records.push(ShaderRecord { class, name, long_name, params, flags });
    }
    Ok(ShaderBox { records })
}

fn class_name(n: u8) -> String {
    CLASSES.get(usize::from(n)).map_or_else(|| n.to_string(), |w| (*w).to_string())
}

fn params_strict(c: &mut Cursor, n: usize) -> Result<Vec<ShaderParam>, Error> {
    let mut params = Vec::with_capacity(n);
    for _ in 0..n {
        c.skip_ws();
        let at = c.pos;
        let line = c.rest_of_line();
        params.push(parse_param(line).map_err(|(off, msg)| c_err(c, at + off, msg))?);
    }
    Ok(params)
}

/// Parameter lines up to the record's `Flags:` or the next record, whatever the count says.
fn params_tolerant(f: &mut Fields, n: usize) -> Vec<ShaderParam> {
    let mut params = Vec::with_capacity(n);
    // Parameters that are the one before them again: where, and their line.
    let mut repeats = Vec::new();
    let count_at = f.c.pos;
    loop {
        f.c.skip_ws();
        if f.c.remaining() == 0 || at_record_label(f) {
            break;
        }
        let at = f.c.pos;
        let line = f.c.rest_of_line();
        match parse_param(line) {
            Ok(p) => {
                if params.last() == Some(&p) {
                    repeats.push((params.len(), at, line));
                }
                f.read += 1;
                if line.last().is_some_and(|&b| b == b' ' || b == b'\t') {
                    f.quiet(at, "blanks after a shader parameter dropped");
                }
                params.push(p);
            }
            Err(_) if wrapped_param(f, line).is_some() => {
                let (p, _) = wrapped_param(f, line).expect("just read");
                let _ = f.c.rest_of_line();
                f.read += 1;
                f.warn(WarningCode::SalvagedField, at, format!("shader parameter `{}` runs over two lines; read as one", show(&p.name)));
                params.push(p);
            }
            Err((off, msg)) => match parse_param_loose(line) {
                Some((p, assumed)) => {
                    f.read += 1;
                    f.warn(WarningCode::SalvagedField, at, format!("shader parameter `{}`: {assumed}", show(&p.name)));
                    params.push(p);
                }
                None => f.warn(WarningCode::SkippedText, at + off, format!("`{}` is not a shader parameter ({msg}); skipped", show(&line[..line.len().min(60)]))),
            },
        }
    }
    // More lines than the count, and some repeat the one before them: lines pasted twice, the
    // first of each kept.
    f.drop_repeats(&mut params, repeats, n, "shader parameter");
    if params.len() != n {
        f.warn(WarningCode::SalvagedField, count_at, format!("`Number of parameters: {n}`, but {} parameter lines follow; all of them were read", params.len()));
    }
    params
}

/// Whether the next line is the record's `Flags:` or the next record's `Shader class:`, in any
/// case or spacing; a `flags: float 1` line (a type after the name) is a parameter.
fn at_record_label(f: &mut Fields) -> bool {
    if f.at(b"Shader class:") {
        return true;
    }
    if !f.at(b"Flags:") {
        return false;
    }
    let rest = f.c.bytes();
    let line = &rest[..rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len())];
    split_param_name(&squeeze_blanks(line)).is_none()
}

/// A parameter an editor wrapped: this line and the next read as one. The cursor is left at
/// the next line (the caller moves past it).
fn wrapped_param(f: &mut Fields, line: &[u8]) -> Option<(ShaderParam, String)> {
    // Only a line cut after the name (`ambient factor:`) or the type (`ambient factor: float`).
    let t = line.trim_ascii_end();
    if !(t.ends_with(b":") || split_param_name(t).is_some_and(|(_, after)| TYPES.contains(&after))) {
        return None;
    }
    f.c.skip_ws();
    if at_record_label(f) {
        return None;
    }
    let save = f.c.pos;
    let next = f.c.rest_of_line();
    f.c.pos = save;
    let mut joined = line.trim_ascii_end().to_vec();
    joined.push(b' ');
    joined.extend_from_slice(next.trim_ascii_start());
    match parse_param(&joined) {
        Ok(p) => Some((p, String::new())),
        Err(_) => parse_param_loose(&joined).filter(|(p, _)| !matches!(p.value, ShaderValue::String(_))),
    }
}

/// A parameter line as hand edits leave it: a string without its quotes (`file name: string
/// assets/tech01.bmp`) or with only one, or blanks after the value.
fn parse_param_loose(line: &[u8]) -> Option<(ShaderParam, String)> {
    let trimmed = line.trim_ascii_end();
    if let Ok(p) = parse_param(trimmed) {
        return Some((p, "blanks after the value dropped".into()));
    }
    // Blanks or tabs an editor added between the words (`file  name:\tstring "a.bmp"`).
    let squeezed = squeeze_blanks(trimmed);
    let trimmed = &squeezed[..];
    if let Ok(p) = parse_param(trimmed) {
        return Some((p, "blanks or tabs between its words read as one blank".into()));
    }
    if let Some(read) = other_type_word(trimmed) {
        return Some(read);
    }
    let (name, after) = split_param_name(trimmed)?;
    let text = after.strip_prefix(b"string")?;
    let text = text.trim_ascii();
    // 'single quotes', as other languages write strings: a path in them is the path inside.
    if let Some(inner) = text.strip_prefix(b"'").and_then(|t| t.strip_suffix(b"'")) {
        let assumed = format!("the string is in single quotes; read as \"{}\"", show(inner));
        return Some((ShaderParam { name, value: ShaderValue::String(inner.to_vec()) }, assumed));
    }
    let text = text.strip_prefix(b"\"").unwrap_or(text);
    let text = text.strip_suffix(b"\"").unwrap_or(text);
    let assumed = format!("the string has no quotes around it; took the rest of the line, \"{}\"", show(text));
    Some((ShaderParam { name, value: ShaderValue::String(text.to_vec()) }, assumed))
}

/// A parameter whose type is written in another case or spelling (`Float`, `String`, `colour`,
/// `boolean`), or a bool given as a word (`true`, `off`): read as trueSpace's own form.
fn other_type_word(line: &[u8]) -> Option<(ShaderParam, String)> {
    let mut from = 0;
    while let Some(k) = find(&line[from..], b": ") {
        let k = from + k;
        let after = &line[k + 2..];
        let word = after.split(|&b| b == b' ').next().unwrap_or(b"");
        let lower = word.to_ascii_lowercase();
        let canon: &[u8] = match &lower[..] {
            b"colour" => b"color",
            b"boolean" => b"bool",
            w => w,
        };
        if TYPES.contains(&canon) {
            let rest = &after[word.len()..];
            let name = line[..k].to_vec();
            if canon == b"bool" {
                let value = match &rest.trim_ascii().to_ascii_lowercase()[..] {
                    b"true" | b"yes" | b"on" => Some(1),
                    b"false" | b"no" | b"off" => Some(0),
                    _ => None,
                };
                if let Some(v) = value {
                    return Some((ShaderParam { name, value: ShaderValue::Bool(v) }, format!("`{}` read as `bool {v}`", show(after.trim_ascii()))));
                }
            }
            if word != canon {
                let mut rebuilt = line[..k + 2].to_vec();
                rebuilt.extend_from_slice(canon);
                rebuilt.extend_from_slice(rest);
                let said = format!("the type `{}` read as `{}`", show(word), show(canon));
                if let Ok(p) = parse_param(&rebuilt) {
                    return Some((p, said));
                }
                // Its value may be irregular too (`String 'a.bmp'`); the rebuilt line has
                // trueSpace's type word, so this goes one level deep.
                if let Some((p, more)) = parse_param_loose(&rebuilt) {
                    return Some((p, format!("{said}; {more}")));
                }
            }
        }
        from = k + 1;
    }
    None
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

/// `texture map (caligari texture)`, `"texture map"`, `texture map`: what is in the parentheses
/// is the short name, the rest (quotes dropped) the long one; either stands for both.
fn parse_names_loose(line: &[u8]) -> Option<(Vec<u8>, Vec<u8>)> {
    let line = line.trim_ascii();
    let unquote = |t: &[u8]| -> Vec<u8> {
        let t = t.trim_ascii();
        let t = t.strip_prefix(b"\"").unwrap_or(t);
        t.strip_suffix(b"\"").unwrap_or(t).to_vec()
    };
    if line.is_empty() {
        return None;
    }
    match (line.iter().rposition(|&b| b == b'('), line.last()) {
        (Some(open), Some(b')')) => {
            let short = unquote(&line[open + 1..line.len() - 1]);
            let long = unquote(&line[..open]);
            Some((if long.is_empty() { default_long_name(&short).to_vec() } else { long }, short))
        }
        _ => {
            let long = unquote(line);
            let short = match long.as_slice() {
                b"plain color" => b"plain".to_vec(),
                b"texture map" => b"caligari texture".to_vec(),
                _ => long.clone(),
            };
            Some((long, short))
        }
    }
}

/// The line with each run of blanks or tabs outside double quotes made one blank, and none at
/// its ends.
fn squeeze_blanks(line: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(line.len());
    let mut quoted = false;
    for &b in line.trim_ascii() {
        let blank = b == b' ' || b == b'\t';
        if blank && !quoted {
            if out.last() != Some(&b' ') {
                out.push(b' ');
            }
            continue;
        }
        quoted ^= b == b'"';
        out.push(b);
    }
    out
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
    let bad = |what: &str| (off, format!("expected {what} after `{}`", show(ty)));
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
        _ => return Err((off, format!("unknown shader parameter type `{}`", show(ty)))),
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
    if s.get(n) == Some(&b'#') {
        return crate::ascii::decimal::msvc_special(s).filter(|&(_, m)| m == s.len()).map(|(v, _)| v);
    }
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
