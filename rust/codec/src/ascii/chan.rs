//! `Chan` V0.11/V0.12, an animation channel: `Name`, `type` (Rotate, Move, Vertex), `vertex N`
//! for vertex channels, `flags F frames N`, then one line per key:
//! `time 0 acc 0 orientation 1  0 0 0` (w x y z), `time 0 acc 0 t 0 c 0 b 0 position x y z`, or
//! `time 0 acc 0 position x y z`.

use super::cursor::Cursor;
use super::out::Out;
use super::text::{read_field, write_field};
use crate::error::{Error, ErrorKind};
use crate::model::{Channel, ChannelKind, Key};

pub fn read(c: &mut Cursor) -> Result<Channel, Error> {
    c.expect(b"Name")?;
    let name = read_field(c.rest_of_line());
    c.expect(b"type")?;
    c.skip_blanks();
    let at = c.pos;
    let type_name = read_field(c.rest_of_line());
    let kind = match type_name.as_slice() {
        b"Rotate" => ChannelKind::Rotate,
        b"Move" => ChannelKind::Move,
        b"Vertex" => ChannelKind::Vertex,
        other => {
            return Err(Error::new(
                ErrorKind::BadBody,
                c.place_at(at),
                format!("unknown channel type `{}`: its key layout is not known", super::cursor::show(other)),
            ))
        }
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
