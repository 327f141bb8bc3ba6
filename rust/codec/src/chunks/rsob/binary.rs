//! `RSOb` in binary: the stream version, its u64 length, then its bytes.

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<Stream, Error> {
    let version = cur.u32("stream version")?;
    let len = cur.u64("stream length")?;
    let len = cur.check_count(len, 1, "stream byte")?;
    Ok(Stream { version, data: cur.take(len, "stream")?.to_vec() })
}

pub fn write(out: &mut Out, s: &Stream) {
    out.u32(s.version);
    out.u64(s.data.len() as u64);
    out.bytes(&s.data);
}
