//! `RSOb` in ASCII: `RosettaVersion`, then the stream's u64 size and its bytes, each one hex line.

use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::chunks::bitm::ascii::LABELS;
use crate::error::{Error, ErrorKind};
use crate::model::Stream;
use crate::WarningCode;

pub fn read(c: &mut Cursor) -> Result<Stream, Error> {
    c.expect(b"RosettaVersion")?;
    let version = c.u32("RosettaVersion")?;
    c.expect(b"RosettaObjStreamSize:")?;
    let size = c.hex_line()?;
    let Ok(size) = <[u8; 8]>::try_from(size.as_slice()) else {
        return Err(c.err(ErrorKind::BadBody, "RosettaObjStreamSize should be 8 hex bytes (a little-endian u64)"));
    };
    let size = u64::from_le_bytes(size);
    c.expect(b"RosettaObjStream:")?;
    let data = c.hex_line()?;
    if data.len() as u64 != size {
        return Err(c.err(ErrorKind::BadBody, format!("RosettaObjStreamSize says {size} bytes, but RosettaObjStream holds {}", data.len())));
    }
    Ok(Stream { version, data })
}

pub fn write(o: &mut Out, s: &Stream) {
    o.s("RosettaVersion ").i(i64::from(s.version)).nl();
    o.s("RosettaObjStreamSize:").hex(&(s.data.len() as u64).to_le_bytes()).nl();
    o.s("RosettaObjStream:").hex(&s.data).nl();
}

/// Whatever is irregular: hex wrapped over lines, a size that disagrees with the bytes (the
/// bytes are kept; the size is written from them).
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Stream, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let tolerant = "a tolerant read does not fail";
    let version = f.field(b"RosettaVersion", "the stream version", 0, |c| c.u32("RosettaVersion")).expect(tolerant);
    let at = f.c.pos;
    let size = f.hex(b"RosettaObjStreamSize:", "the stream size").expect(tolerant);
    let data = f.hex(b"RosettaObjStream:", "the stream").expect(tolerant);
    let size = <[u8; 8]>::try_from(size.as_slice()).ok().map(u64::from_le_bytes);
    if size != Some(data.len() as u64) {
        let said = size.map_or_else(|| "RosettaObjStreamSize is not 8 hex bytes".to_string(), |n| format!("RosettaObjStreamSize says {n} bytes"));
        f.warn(WarningCode::SalvagedField, at, format!("{said}, but RosettaObjStream holds {}; the bytes were kept", data.len()));
    }
    (Stream { version, data }, f)
}
