//! `Chan` in binary. The key layout depends on the channel type, so a
//! channel of a type we do not know is kept raw.

use super::kind_of;
use crate::binary::cursor::{f32_at, Cursor};
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

/// Floats per key: time, acc, [tension, continuity, bias], value.
fn key_floats(kind: ChannelKind) -> usize {
    match kind {
        ChannelKind::Rotate => 2 + 4,
        ChannelKind::Move => 2 + 3 + 3,
        ChannelKind::Vertex => 2 + 3,
    }
}

pub fn read(cur: &mut Cursor) -> Result<Channel, Error> {
    let name = cur.str("channel name")?.to_vec();
    let type_name = cur.str("channel type")?.to_vec();
    let Some(kind) = kind_of(&type_name) else {
        return Err(cur.bad(format!(
            "channel type {:?} has no known key layout",
            String::from_utf8_lossy(&type_name)
        )));
    };
    let vertex = if kind == ChannelKind::Vertex { Some(cur.i32("vertex index")?) } else { None };
    let flags = cur.u16("channel flags")?;
    let count = cur.u16("key count")?;
    let floats = key_floats(kind);
    let count = cur.check_count(count.into(), 4 * floats as u64, "key")?;
    let bytes = cur.take(count * floats * 4, "keys")?;
    let keys = bytes
        .chunks_exact(floats * 4)
        .map(|k| {
            let f = |i: usize| f32_at(k, 4 * i);
            match kind {
                ChannelKind::Rotate => Key { time: f(0), acc: f(1), tcb: None, value: [f(2), f(3), f(4), f(5)] },
                ChannelKind::Move => {
                    Key { time: f(0), acc: f(1), tcb: Some([f(2), f(3), f(4)]), value: [f(5), f(6), f(7), 0.0] }
                }
                ChannelKind::Vertex => Key { time: f(0), acc: f(1), tcb: None, value: [f(2), f(3), f(4), 0.0] },
            }
        })
        .collect();
    Ok(Channel { name, type_name, kind: Some(kind), vertex, flags, keys })
}

pub fn write(out: &mut Out, c: &Channel) -> Result<(), Error> {
    let kind = kind_of(&c.type_name);
    if kind.is_none() || kind != c.kind {
        return Err(out.error(format!(
            "channel type {:?} does not match a known kind (Rotate, Move, Vertex) agreeing with {:?}",
            String::from_utf8_lossy(&c.type_name),
            c.kind
        )));
    }
    let kind = c.kind.unwrap_or(ChannelKind::Rotate);
    if (kind == ChannelKind::Vertex) != c.vertex.is_some() {
        return Err(out.error("only a Vertex channel stores a vertex index, and it must"));
    }
    let count = u16::try_from(c.keys.len())
        .map_err(|_| out.error(format!("{} keys; a channel holds at most 65535", c.keys.len())))?;
    out.str(&c.name, "channel name")?;
    out.str(&c.type_name, "channel type")?;
    if let Some(v) = c.vertex {
        out.i32(v);
    }
    out.u16(c.flags);
    out.u16(count);
    for k in &c.keys {
        if (kind == ChannelKind::Move) != k.tcb.is_some() {
            return Err(out.error("only Move keys store tension, continuity and bias, and they must"));
        }
        out.f32(k.time);
        out.f32(k.acc);
        if let Some(tcb) = k.tcb {
            out.vec3(tcb);
        }
        let n = if kind == ChannelKind::Rotate { 4 } else { 3 };
        out.f32s(&k.value[..n]);
    }
    Ok(())
}
