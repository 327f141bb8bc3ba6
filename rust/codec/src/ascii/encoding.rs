//! The text encodings an editor may save an ASCII file in after a hand edit: UTF-8 with a byte
//! order mark (Notepad's "UTF-8" before 2019) and UTF-16 with one (Notepad's "Unicode"). trueSpace
//! writes one byte per character and no mark, so neither starts with `Caligari`. The reader takes
//! the text out of its encoding, reads it as any other, and the writer puts it back.

use crate::error::{Error, ErrorKind, Place, Warning, WarningCode};
use crate::model::TextEncoding;

const UTF8_BOM: &[u8] = b"\xef\xbb\xbf";
const MAGIC: &[u8] = b"Caligari ";

/// The file's text as one byte per character, and how it was encoded: `None` when the file does
/// not start with a byte order mark and then `Caligari` (so that nothing else is touched). A
/// character past U+00FF (a name typed in another script) makes the whole text UTF-8.
pub fn undo(bytes: &[u8]) -> Option<Result<(Vec<u8>, TextEncoding), Error>> {
    if let Some(rest) = bytes.strip_prefix(UTF8_BOM).filter(|r| r.starts_with(MAGIC)) {
        return Some(Ok((rest.to_vec(), TextEncoding::Utf8Bom)));
    }
    let big_endian = match bytes.get(..2)? {
        b"\xff\xfe" => false,
        b"\xfe\xff" => true,
        _ => return None,
    };
    let unit = |p: &[u8]| if big_endian { u16::from_be_bytes([p[0], p[1]]) } else { u16::from_le_bytes([p[0], p[1]]) };
    let body = &bytes[2..];
    let starts = body.len() >= 2 * MAGIC.len() && body.chunks_exact(2).zip(MAGIC).all(|(p, &m)| unit(p) == u16::from(m));
    if !starts {
        return None;
    }
    if body.len() % 2 == 1 {
        let message = "the file is UTF-16 text (an editor's \"Unicode\"), but it ends in half a character: it is truncated";
        return Some(Err(Error::new(ErrorKind::Truncated, Place { offset: bytes.len() as u64 - 1, ..Place::default() }, message)));
    }
    let mut text = String::with_capacity(body.len() / 2);
    for (i, c) in char::decode_utf16(body.chunks_exact(2).map(unit)).enumerate() {
        match c {
            Ok(c) => text.push(c),
            Err(_) => {
                let message = "the file is UTF-16 text (an editor's \"Unicode\"), but a character there is half of a pair, which no text has";
                return Some(Err(Error::new(ErrorKind::BadChunkHeader, Place { offset: 2 + 2 * i as u64, ..Place::default() }, message)));
            }
        }
    }
    let utf8 = text.chars().any(|c| u32::from(c) > 0xff);
    let plain = if utf8 { text.into_bytes() } else { text.chars().map(|c| c as u8).collect() };
    Some(Ok((plain, TextEncoding::Utf16 { big_endian, utf8 })))
}

/// The written text in the encoding the file came in.
pub fn redo(bytes: Vec<u8>, encoding: TextEncoding) -> Vec<u8> {
    match encoding {
        TextEncoding::Bytes => bytes,
        TextEncoding::Utf8Bom => [UTF8_BOM, &bytes].concat(),
        TextEncoding::Utf16 { big_endian, utf8 } => {
            let text: String = if utf8 { String::from_utf8_lossy(&bytes).into_owned() } else { bytes.iter().map(|&b| char::from(b)).collect() };
            let mut out = Vec::with_capacity(2 + 2 * text.len());
            out.extend_from_slice(if big_endian { b"\xfe\xff" } else { b"\xff\xfe" });
            for u in text.encode_utf16() {
                out.extend_from_slice(&if big_endian { u.to_be_bytes() } else { u.to_le_bytes() });
            }
            out
        }
    }
}

/// Said at open time: offsets in other messages count in the text as read (one byte per
/// character), not in the file's bytes.
pub fn warning(encoding: TextEncoding) -> Warning {
    let how = match encoding {
        TextEncoding::Bytes => "one byte per character",
        TextEncoding::Utf8Bom => "UTF-8 with a byte order mark (an editor's \"UTF-8\")",
        TextEncoding::Utf16 { .. } => "UTF-16 (an editor's \"Unicode\")",
    };
    let message = format!("the file was saved as {how}, which trueSpace does not read; it is read as text, byte offsets count in that text, and the ASCII file is written back as it came");
    Warning { code: WarningCode::TextEncoding, place: Place::default(), message }
}
