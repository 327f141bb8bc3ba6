//! The records shared by Grou, PolH, Lght, Came and Bone: `Name`, local axes and `Transform`; and
//! for Came and Bone, known only as far as that prefix, what follows it kept as it came: ASCII
//! text verbatim, binary bytes as one `BinaryData:` hex line (so binary → ASCII → binary loses
//! nothing).

use super::cursor::Cursor;
use super::fields::{Fields, Mode};
use super::out::Out;
use super::text::{bytes_from_text, parse_quoted, push_quoted, text_from_bytes};
use crate::error::Error;
use crate::model::{Flavour, LocalAxes, Name, NodePrefix};

pub fn read_node(c: &mut Cursor) -> Result<NodePrefix, Error> {
    c.expect(b"Name")?;
    let name = parse_name(c.rest_of_line());
    let axes = read_axes(c)?;
    c.expect(b"Transform")?;
    let mut transform = [[0.0; 4]; 4];
    for row in transform.iter_mut() {
        for v in row.iter_mut() {
            *v = c.f32()?;
        }
    }
    Ok(NodePrefix { name, axes, transform })
}

pub const NODE_LABELS: &[&[u8]] = &[b"Name", b"center", b"x axis", b"y axis", b"z axis", b"Transform"];

/// The prefix, tolerantly, within a chunk whose labels `f` knows (they include [`NODE_LABELS`]).
pub fn node_fields(f: &mut Fields) -> NodePrefix {
    let tolerant = "a tolerant read does not fail";
    let name = f.field(b"Name", "the name", Name::default(), |c| Ok(parse_name(c.rest_of_line()))).expect(tolerant);
    let vec = |f: &mut Fields, label: &'static [u8], what: &str, d: [f32; 3]| f.field(label, what, d, |c| c.vec3()).expect(tolerant);
    let center = vec(f, b"center", "the centre", [0.0; 3]);
    let x = vec(f, b"x axis", "the x axis", [1.0, 0.0, 0.0]);
    let y = vec(f, b"y axis", "the y axis", [0.0, 1.0, 0.0]);
    let z = vec(f, b"z axis", "the z axis", [0.0, 0.0, 1.0]);
    let mut transform = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    if f.field(b"Transform", "the transform", false, |_| Ok(true)).expect(tolerant) {
        let mut flat: Vec<f32> = transform.iter().flatten().copied().collect();
        f.numbers("the transform", &mut flat, |k| format!("the transform's row {} column {}", k / 4 + 1, k % 4 + 1)).expect(tolerant);
        for (k, v) in flat.into_iter().enumerate() {
            transform[k / 4][k % 4] = v;
        }
    }
    NodePrefix { name, axes: LocalAxes { center, x, y, z }, transform }
}

pub fn write_node(o: &mut Out, n: &NodePrefix) -> Result<(), String> {
    o.s("Name ");
    write_name(&mut o.buf, &n.name)?;
    o.nl();
    write_axes(o, &n.axes);
    o.s("Transform").nl();
    for row in &n.transform {
        o.fs(row, " ").nl();
    }
    Ok(())
}

/// The node prefix, then whatever follows it, kept.
pub fn read_prefixed(c: &mut Cursor) -> Result<(NodePrefix, Vec<u8>, Flavour), Error> {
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

pub fn write_prefixed(o: &mut Out, node: &NodePrefix, rest: &[u8], flavour: Flavour) -> Result<(), String> {
    write_node(o, node)?;
    match flavour {
        Flavour::Binary => {
            o.s("BinaryData:").hex(rest).nl();
        }
        Flavour::Ascii => super::verbatim(o, rest)?,
    }
    Ok(())
}

/// The node prefix field by field; whatever follows it is kept as it is (see [`read_prefixed`]).
pub fn read_prefixed_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (NodePrefix, Vec<u8>, Flavour, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, NODE_LABELS);
    let node = node_fields(&mut f);
    let _ = f.c.rest_of_line();
    if f.c.looking_at(b"BinaryData:") {
        let save = f.c.pos;
        f.c.eat(b"BinaryData:");
        if let Ok((data, _)) = f.c.hex_dump() {
            if f.c.at_end() {
                return (node, data, Flavour::Binary, f);
            }
        }
        f.c.pos = save;
    }
    let rest = f.c.bytes().to_vec();
    f.c.pos = f.c.end;
    (node, rest, Flavour::Ascii, f)
}

pub fn read_axes(c: &mut Cursor) -> Result<LocalAxes, Error> {
    c.expect(b"center")?;
    let center = c.vec3()?;
    c.expect(b"x axis")?;
    let x = c.vec3()?;
    c.expect(b"y axis")?;
    let y = c.vec3()?;
    c.expect(b"z axis")?;
    let z = c.vec3()?;
    Ok(LocalAxes { center, x, y, z })
}

pub fn write_axes(o: &mut Out, a: &LocalAxes) {
    o.s("center ").fs(&a.center, " ").nl();
    o.s("x axis ").fs(&a.x, " ").nl();
    o.s("y axis ").fs(&a.y, " ").nl();
    o.s("z axis ").fs(&a.z, " ").nl();
}

/// `Sphere,1` → ("Sphere", 1); `NoName` → (""); our quoted form `"a,1",0` when plain is ambiguous.
pub fn parse_name(line: &[u8]) -> Name {
    if let Some((text, rest)) = parse_quoted(line) {
        let dupe = if rest.is_empty() { Some(0) } else { rest.strip_prefix(b",").and_then(parse_i16) };
        if let Some(dupecount) = dupe {
            return Name { text: text_from_bytes(&text), dupecount };
        }
    }
    let (text, dupecount) = match line.iter().rposition(|&c| c == b',') {
        Some(i) => match parse_i16(&line[i + 1..]) {
            Some(d) => (&line[..i], d),
            None => (line, 0),
        },
        None => (line, 0),
    };
    let text = if text == b"NoName" { String::new() } else { text_from_bytes(text) };
    Name { text, dupecount }
}

fn parse_i16(s: &[u8]) -> Option<i16> {
    let digits = s.strip_prefix(b"-").unwrap_or(s);
    if digits.is_empty() || digits.len() > 5 || !digits.iter().all(u8::is_ascii_digit) {
        return None;
    }
    std::str::from_utf8(s).ok()?.parse().ok()
}

pub fn write_name(buf: &mut Vec<u8>, name: &Name) -> Result<(), String> {
    let text = bytes_from_text(&name.text).ok_or_else(|| {
        format!("name {:?} has a character that a trueSpace name (one byte per character) cannot hold", name.text)
    })?;
    let mut plain = if text.is_empty() { b"NoName".to_vec() } else { text.clone() };
    if name.dupecount != 0 {
        plain.extend_from_slice(format!(",{}", name.dupecount).as_bytes());
    }
    if !plain.contains(&b'\n') && parse_name(strip_cr(&plain)) == *name && plain.last() != Some(&b'\r') && !plain.starts_with(b" ") && !plain.starts_with(b"\t") {
        buf.extend_from_slice(&plain);
    } else {
        push_quoted(buf, &text);
        buf.extend_from_slice(format!(",{}", name.dupecount).as_bytes());
    }
    Ok(())
}

fn strip_cr(s: &[u8]) -> &[u8] {
    s.strip_suffix(b"\r").unwrap_or(s)
}
