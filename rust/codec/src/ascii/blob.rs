//! Chunks trueSpace writes as hex bytes: `BitM` (the thumbnail) and `RSOb` (trueSpace 7's
//! object stream).

use super::cursor::Cursor;
use super::out::Out;
use crate::error::{Error, ErrorKind};
use crate::model::{Stream, Thumbnail};

pub fn read_thumbnail(c: &mut Cursor) -> Result<Thumbnail, Error> {
    c.expect(b"ThumbNailHdrSize")?;
    let at = c.pos;
    let header_size = c.u32("the thumbnail header size")?;
    c.check_count(u64::from(header_size), 3, "thumbnail header byte", at)?;
    c.expect(b"ThumbHeader:")?;
    let header = c.hex_line()?;
    if header.len() != header_size as usize {
        return Err(c.err(ErrorKind::BadBody, format!("ThumbNailHdrSize says {header_size} bytes, but ThumbHeader holds {}", header.len())));
    }
    c.expect(b"ColorBufSize")?;
    let raw_size = c.u32("ColorBufSize")?;
    c.expect(b"ColorBufZipSize")?;
    let zip_size = c.u32("ColorBufZipSize")?;
    c.expect(b"ZippedThumbnail:")?;
    let zipped = c.hex_line()?;
    if zipped.len() != zip_size as usize {
        return Err(c.err(ErrorKind::BadBody, format!("ColorBufZipSize says {zip_size} bytes, but ZippedThumbnail holds {}", zipped.len())));
    }
    Ok(Thumbnail { header, raw_size, zipped })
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
