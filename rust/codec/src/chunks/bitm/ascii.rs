//! Chunks trueSpace writes as hex bytes: `BitM` (the thumbnail) and `RSOb` (trueSpace 7's
//! object stream).

use crate::WarningCode;
use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::error::{Error, ErrorKind};
use crate::model::{Stream, Thumbnail};

const LABELS: &[&[u8]] = &[
    b"ThumbNailHdrSize", b"ThumbHeader:", b"ColorBufSize", b"ColorBufZipSize", b"ZippedThumbnail:", b"RosettaVersion",
    b"RosettaObjStreamSize:", b"RosettaObjStream:",
];

pub fn read_thumbnail(c: &mut Cursor) -> Result<Thumbnail, Error> {
    thumbnail_fields(&mut Fields::new(c, Mode::Strict, LABELS))
}

/// Whatever is irregular: hex wrapped over lines, sizes that disagree with the bytes.
pub fn read_thumbnail_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Thumbnail, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let t = thumbnail_fields(&mut f).expect("a tolerant read does not fail");
    (t, f)
}

fn thumbnail_fields(f: &mut Fields) -> Result<Thumbnail, Error> {
    let at = f.c.pos;
    let header_size = f.field(b"ThumbNailHdrSize", "the thumbnail header size", 40, |c| {
        let at = c.pos;
        let n = c.u32("the thumbnail header size")?;
        c.check_count(u64::from(n), 3, "thumbnail header byte", at)?;
        Ok(n)
    })?;
    let header = hex(f, b"ThumbHeader:", "the thumbnail header")?;
    if header.len() != header_size as usize {
        let message = format!("ThumbNailHdrSize says {header_size} bytes, but ThumbHeader holds {}", header.len());
        if !f.tolerant() {
            return Err(f.c.err(ErrorKind::BadBody, message));
        }
        f.warn(WarningCode::SalvagedField, at, format!("{message}; the bytes were kept"));
    }
    let raw_size = f.field(b"ColorBufSize", "the thumbnail's pixel buffer size", 0, |c| c.u32("ColorBufSize"))?;
    let at = f.c.pos;
    let zip_size = f.field(b"ColorBufZipSize", "the thumbnail's compressed size", 0, |c| c.u32("ColorBufZipSize"))?;
    let zipped = hex(f, b"ZippedThumbnail:", "the compressed thumbnail")?;
    if zipped.len() != zip_size as usize {
        let message = format!("ColorBufZipSize says {zip_size} bytes, but ZippedThumbnail holds {}", zipped.len());
        if !f.tolerant() {
            return Err(f.c.err(ErrorKind::BadBody, message));
        }
        f.warn(WarningCode::SalvagedField, at, format!("{message}; the bytes were kept"));
    }
    Ok(Thumbnail { header, raw_size, zipped })
}

/// Strict: one line of hex, as trueSpace writes it. Tolerant: wrapped anywhere (a quiet note).
fn hex(f: &mut Fields, label: &[u8], what: &str) -> Result<Vec<u8>, Error> {
    if !f.tolerant() {
        return f.field(label, what, Vec::new(), |c| c.hex_line());
    }
    let at = f.c.pos;
    let (bytes, wrapped) = f.field(label, what, (Vec::new(), false), |c| c.hex_dump())?;
    if wrapped {
        f.quiet(at, &format!("the line breaks inside {what}'s hex dump dropped"));
    }
    Ok(bytes)
}

pub fn write_thumbnail(o: &mut Out, t: &Thumbnail) {
    o.s("ThumbNailHdrSize ").i(t.header.len() as i64).nl();
    o.s("ThumbHeader:").hex(&t.header).nl();
    o.s("ColorBufSize ").i(i64::from(t.raw_size)).nl();
    o.s("ColorBufZipSize ").i(t.zipped.len() as i64).nl();
    o.s("ZippedThumbnail:").hex(&t.zipped).nl();
}

pub fn read_stream(c: &mut Cursor) -> Result<Stream, Error> {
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

pub fn write_stream(o: &mut Out, s: &Stream) {
    o.s("RosettaVersion ").i(i64::from(s.version)).nl();
    o.s("RosettaObjStreamSize:").hex(&(s.data.len() as u64).to_le_bytes()).nl();
    o.s("RosettaObjStream:").hex(&s.data).nl();
}

/// Whatever is irregular: hex wrapped over lines, a size that disagrees with the bytes (the
/// bytes are kept; the size is written from them).
pub fn read_stream_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Stream, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let tolerant = "a tolerant read does not fail";
    let version = f.field(b"RosettaVersion", "the stream version", 0, |c| c.u32("RosettaVersion")).expect(tolerant);
    let at = f.c.pos;
    let size = hex(&mut f, b"RosettaObjStreamSize:", "the stream size").expect(tolerant);
    let data = hex(&mut f, b"RosettaObjStream:", "the stream").expect(tolerant);
    let size = <[u8; 8]>::try_from(size.as_slice()).ok().map(u64::from_le_bytes);
    if size != Some(data.len() as u64) {
        let said = size.map_or_else(|| "RosettaObjStreamSize is not 8 hex bytes".to_string(), |n| format!("RosettaObjStreamSize says {n} bytes"));
        f.warn(WarningCode::SalvagedField, at, format!("{said}, but RosettaObjStream holds {}; the bytes were kept", data.len()));
    }
    (Stream { version, data }, f)
}
