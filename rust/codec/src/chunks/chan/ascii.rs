//! `Chan` in ASCII: `Name`, `type` (Rotate, Move, Vertex), `vertex N`
//! for vertex channels, `flags F frames N`, then one line per key:
//! `time 0 acc 0 orientation 1  0 0 0` (w x y z), `time 0 acc 0 t 0 c 0 b 0 position x y z`, or
//! `time 0 acc 0 position x y z`.

use super::{kind_of, KINDS};
use crate::ascii::cursor::{show, Cursor};
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::ascii::text::{read_field, write_field};
use crate::error::{Error, ErrorKind, WarningCode};
use crate::model::{Channel, ChannelKind, Key};

pub fn read(c: &mut Cursor) -> Result<Channel, Error> {
    c.expect(b"Name")?;
    let name = read_field(c.rest_of_line());
    c.expect(b"type")?;
    c.skip_blanks();
    let at = c.pos;
    let type_name = read_field(c.rest_of_line());
    let Some(kind) = kind_of(&type_name) else {
        return Err(Error::new(ErrorKind::BadBody, c.place_at(at), format!("unknown channel type `{}`: its key layout is not known", show(&type_name))));
    };
    let vertex = if kind == ChannelKind::Vertex {
        c.expect(b"vertex")?;
        Some(c.i32("the vertex index")?)
    } else {
        None
    };
    c.expect(b"flags")?;
    let flags = c.u16("channel flags")?;
    c.expect(b"frames")?;
    let at = c.pos;
    let frames = c.u16("the frame count")?;
    // Shortest key line: `time 0 acc 0 position 0 0 0\n`.
    let n = c.check_count(u64::from(frames), 28, "key", at)?;
    let mut keys = Vec::with_capacity(n);
    for _ in 0..n {
        c.expect(b"time")?;
        let time = c.f32()?;
        c.expect(b"acc")?;
        let acc = c.f32()?;
        let (tcb, value) = match kind {
            ChannelKind::Rotate => {
                c.expect(b"orientation")?;
                (None, [c.f32()?, c.f32()?, c.f32()?, c.f32()?])
            }
            ChannelKind::Move => {
                c.expect(b"t")?;
                let t = c.f32()?;
                c.expect(b"c")?;
                let cc = c.f32()?;
                c.expect(b"b")?;
                let b = c.f32()?;
                c.expect(b"position")?;
                (Some([t, cc, b]), [c.f32()?, c.f32()?, c.f32()?, 0.0])
            }
            ChannelKind::Vertex => {
                c.expect(b"position")?;
                (None, [c.f32()?, c.f32()?, c.f32()?, 0.0])
            }
        };
        keys.push(Key { time, acc, tcb, value });
    }
    Ok(Channel { name, type_name, kind: Some(kind), vertex, flags, keys })
}

pub fn write(o: &mut Out, ch: &Channel) -> Result<(), String> {
    let kind = ch.kind.ok_or("a channel of unknown type cannot be written: its key layout is not known")?;
    if ch.keys.len() > usize::from(u16::MAX) {
        return Err(format!("a channel holds at most 65535 keys, this one has {}", ch.keys.len()));
    }
    o.s("Name ");
    write_field(&mut o.buf, &ch.name);
    o.nl().s("type ");
    write_field(&mut o.buf, &ch.type_name);
    o.nl();
    if kind == ChannelKind::Vertex {
        o.s("vertex ").i(i64::from(ch.vertex.unwrap_or(0))).nl();
    }
    o.s("flags ").i(i64::from(ch.flags)).s(" frames ").i(ch.keys.len() as i64).nl();
    for k in &ch.keys {
        o.s("time ").f(k.time).s(" acc ").f(k.acc);
        match kind {
            ChannelKind::Rotate => {
                o.s(" orientation ").f(k.value[0]).s("  ").fs(&k.value[1..], " ");
            }
            ChannelKind::Move => {
                let tcb = k.tcb.unwrap_or_default();
                o.s(" t ").f(tcb[0]).s(" c ").f(tcb[1]).s(" b ").f(tcb[2]).s(" position ").fs(&k.value[..3], " ");
            }
            ChannelKind::Vertex => {
                o.s(" position ").fs(&k.value[..3], " ");
            }
        }
        o.nl();
    }
    Ok(())
}

const LABELS: &[&[u8]] = &[b"Name", b"type", b"vertex", b"flags", b"frames", b"time", b"acc", b"orientation", b"t", b"c", b"b", b"position"];

/// Field by field and key by key (see [`Fields`]): a stray line is skipped, a value that does
/// not read takes a default, `frames` may be stale (the keys read are kept). A type in another
/// case is read as that type; an unknown type is told by its keys' labels. `None` when neither
/// tells the key layout (the chunk is kept as text).
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> Option<(Channel, Fields<'c, 'a>)> {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let tolerant = "a tolerant read does not fail";
    let name = f.field(b"Name", "the name", Vec::new(), |c| Ok(read_field(c.rest_of_line()))).expect(tolerant);
    let at = f.c.pos;
    let written = f.field(b"type", "the channel type", Vec::new(), |c| Ok(read_field(c.rest_of_line()))).expect(tolerant);
    // The model holds the type's own name (the text keeps the one written), so that both
    // flavours write the channel.
    let (type_name, kind) = match KINDS.iter().find(|(w, _)| w.eq_ignore_ascii_case(&written)) {
        Some(&(w, k)) => {
            if written != w {
                f.warn(WarningCode::SalvagedField, at, format!("channel type `{}` read as `{}`", show(&written), show(w)));
            }
            (w.to_vec(), k)
        }
        None => {
            let k = kind_from_keys(f.c.bytes())?;
            let w = KINDS.iter().find(|(_, x)| *x == k).map_or(&b""[..], |(w, _)| w);
            f.warn(WarningCode::SalvagedField, at, format!("unknown channel type `{}`; its keys are those of a {k:?} channel, so read as `{}`", show(&written), show(w)));
            (w.to_vec(), k)
        }
    };
    let vertex = (kind == ChannelKind::Vertex).then(|| f.field(b"vertex", "the vertex index", 0, |c| c.i32("the vertex index")).expect(tolerant));
    let flags = f.field(b"flags", "the channel flags", 0, |c| c.u16("channel flags")).expect(tolerant);
    let frames_at = f.c.pos;
    let frames = f.field(b"frames", "the key count", 0, |c| c.u16("the frame count")).expect(tolerant);
    let mut keys = Vec::new();
    let mut repeats = Vec::new();
    while !f.c.at_end() {
        f.c.skip_ws();
        let line_at = f.c.pos;
        if !f.eat(b"time") {
            f.skip_line("a key");
            continue;
        }
        let number = |f: &mut Fields, label: &'static [u8], what: &str| f.field(label, what, 0.0, |c| c.f32()).expect(tolerant);
        let time = f.value(b"time", "a key's time", 0.0, |c| c.f32()).expect(tolerant);
        let acc = number(&mut f, b"acc", "a key's acceleration");
        let (tcb, value) = match kind {
            ChannelKind::Rotate => (None, f.field(b"orientation", "a key's orientation", [1.0, 0.0, 0.0, 0.0], |c| Ok([c.f32()?, c.f32()?, c.f32()?, c.f32()?])).expect(tolerant)),
            ChannelKind::Move | ChannelKind::Vertex => {
                let tcb = (kind == ChannelKind::Move).then(|| [number(&mut f, b"t", "a key's tension"), number(&mut f, b"c", "a key's continuity"), number(&mut f, b"b", "a key's bias")]);
                let p = f.field(b"position", "a key's position", [0.0; 3], |c| c.vec3()).expect(tolerant);
                (tcb, [p[0], p[1], p[2], 0.0])
            }
        };
        let key = Key { time, acc, tcb, value };
        if keys.last() == Some(&key) {
            let line = &f.c.file()[line_at..f.c.pos];
            repeats.push((keys.len(), line_at, line));
        }
        keys.push(key);
    }
    // More keys than `frames`, some the key before them again: lines pasted twice.
    f.drop_repeats(&mut keys, repeats, usize::from(frames), "key");
    if usize::from(frames) != keys.len() {
        f.warn(WarningCode::SalvagedField, frames_at, format!("`frames` says {frames}, but {} key(s) were read; the keys read are kept", keys.len()));
    }
    Some((Channel { name, type_name, kind: Some(kind), vertex, flags, keys }, f))
}

/// The layout the first key line shows: `orientation` (rotate), `t .. c .. b` (move), or a
/// `vertex` line before the keys and `position` alone (vertex).
fn kind_from_keys(text: &[u8]) -> Option<ChannelKind> {
    let key = text.split(|&b| b == b'\n').find(|l| l.trim_ascii_start().starts_with(b"time"))?;
    let words: Vec<&[u8]> = key.split(|b| b.is_ascii_whitespace()).filter(|w| !w.is_empty()).collect();
    let has = |w: &[u8]| words.iter().any(|x| x.eq_ignore_ascii_case(w));
    let vertex_line = text.split(|&b| b == b'\n').any(|l| l.trim_ascii_start().starts_with(b"vertex"));
    if has(b"orientation") {
        Some(ChannelKind::Rotate)
    } else if has(b"t") && has(b"position") {
        Some(ChannelKind::Move)
    } else if has(b"position") && vertex_line {
        Some(ChannelKind::Vertex)
    } else {
        None
    }
}
