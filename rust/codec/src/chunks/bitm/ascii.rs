//! `BitM` in ASCII: `ThumbNailHdrSize`, the header as one `ThumbHeader:` hex line, the pixel
//! buffer's size, then `ColorBufZipSize` and the zlib stream as one `ZippedThumbnail:` hex line.

use crate::WarningCode;
use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::error::{Error, ErrorKind};
use crate::model::Thumbnail;

/// The labels of `BitM` and `RSOb`, trueSpace's two hex chunks, together: in a hand-edited file a
/// search for a misplaced field of one stops at a line of the other.
pub(crate) const LABELS: &[&[u8]] = &[
    b"ThumbNailHdrSize", b"ThumbHeader:", b"ColorBufSize", b"ColorBufZipSize", b"ZippedThumbnail:", b"RosettaVersion",
    b"RosettaObjStreamSize:", b"RosettaObjStream:",
];

pub fn read(c: &mut Cursor) -> Result<Thumbnail, Error> {
    thumbnail_fields(&mut Fields::new(c, Mode::Strict, LABELS))
}

/// Whatever is irregular: hex wrapped over lines, sizes that disagree with the bytes.
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Thumbnail, Fields<'c, 'a>) {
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
    let header = f.hex(b"ThumbHeader:", "the thumbnail header")?;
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
    let zipped = f.hex(b"ZippedThumbnail:", "the compressed thumbnail")?;
    if zipped.len() != zip_size as usize {
        let message = format!("ColorBufZipSize says {zip_size} bytes, but ZippedThumbnail holds {}", zipped.len());
        if !f.tolerant() {
            return Err(f.c.err(ErrorKind::BadBody, message));
        }
        f.warn(WarningCode::SalvagedField, at, format!("{message}; the bytes were kept"));
    }
    Ok(Thumbnail { header, raw_size, zipped })
}

pub fn write(o: &mut Out, t: &Thumbnail) {
    o.s("ThumbNailHdrSize ").i(t.header.len() as i64).nl();
    o.s("ThumbHeader:").hex(&t.header).nl();
    o.s("ColorBufSize ").i(i64::from(t.raw_size)).nl();
    o.s("ColorBufZipSize ").i(t.zipped.len() as i64).nl();
    o.s("ZippedThumbnail:").hex(&t.zipped).nl();
}
