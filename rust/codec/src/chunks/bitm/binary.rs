//! `BitM` in binary: the header's size and bytes, the pixel buffer's size, then the zlib
//! stream's size and bytes.

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::*;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<Thumbnail, Error> {
    let header_len = cur.u32("thumbnail header size")?;
    let header_len = cur.check_count(header_len.into(), 1, "thumbnail header byte")?;
    let header = cur.take(header_len, "thumbnail header")?.to_vec();
    let raw_size = cur.u32("thumbnail pixel size")?;
    let zipped_len = cur.u32("thumbnail zipped size")?;
    let zipped_len = cur.check_count(zipped_len.into(), 1, "thumbnail zipped byte")?;
    let zipped = cur.take(zipped_len, "thumbnail data")?.to_vec();
    Ok(Thumbnail { header, raw_size, zipped })
}

pub fn write(out: &mut Out, t: &Thumbnail) -> Result<(), Error> {
    out.count(t.header.len(), "thumbnail header size")?;
    out.bytes(&t.header);
    out.u32(t.raw_size);
    out.count(t.zipped.len(), "thumbnail zipped size")?;
    out.bytes(&t.zipped);
    Ok(())
}
