//! The ASCII container: the file header line and chunk header lines
//! (`PolH V0.08 Id 497163284 Parent 497130340 Size 00013948`), with chunk boundaries found by
//! content. The Size field is only a hint: hand-edited files carry stale sizes.

use crate::error::{Error, ErrorKind, Place};
use crate::model::{ChunkHeader, ChunkType};

/// A chunk header line as found in the file.
#[derive(Clone, Copy, Debug)]
pub struct HeaderLine {
    pub header: ChunkHeader,
    pub declared_size: i64,
    /// The Size field as written when it is not a number (a damaged byte: `Size M0015541`):
    /// the size is then unknown (-1), and the body runs to the next header as ever.
    pub damaged_size: Option<[u8; 12]>,
    /// Offset of the first byte of the line.
    pub start: usize,
    /// Offset just past the line's `\n` (or the end of the file).
    pub body_start: usize,
    /// Offset of the `\n` ending the line (the file length when there is none).
    pub newline: usize,
}

/// Checks the 32-byte file header; returns where the first chunk starts.
pub fn file_header(bytes: &[u8]) -> Result<usize, Error> {
    let at = |offset: usize| Place { chunk: None, offset: offset as u64, line: 1, column: offset as u32 + 1 };
    if bytes.len() < 15 || &bytes[..15] != b"Caligari V00.01" {
        let kind = if b"Caligari V00.01".starts_with(&bytes[..bytes.len().min(15)]) { ErrorKind::Truncated } else { ErrorKind::NotCaligari };
        return Err(Error::new(kind, at(0), "this is not a trueSpace file: it does not start with `Caligari V00.01`"));
    }
    if bytes.len() < 18 {
        return Err(Error::new(ErrorKind::Truncated, at(bytes.len()), "the file ends inside its 32-byte header"));
    }
    match &bytes[16..18] {
        b"LH" => {}
        b"HL" => return Err(Error::unsupported(at(16), "HL", "big-endian (`HL`) trueSpace files are not supported; no real file uses them")),
        other => return Err(Error::unsupported(at(16), super::cursor::show(other), format!("unknown byte order `{}` in the header (expected `LH`)", super::cursor::show(other)))),
    }
    // The rest of the line is padding; a CRLF conversion turns its `\n` into `\r\n`.
    let rest = &bytes[18..];
    let nl = rest.iter().position(|&c| c == b'\n').map(|i| i + 18);
    match nl {
        Some(nl) if bytes[18..nl].iter().all(|&c| c == b' ' || c == b'\r') => Ok(nl + 1),
        Some(nl) if nl < 64 => Err(Error::new(ErrorKind::BadChunkHeader, at(18), "the file header should end in 13 spaces and a newline")),
        _ if bytes.len() < 32 => Err(Error::new(ErrorKind::Truncated, at(bytes.len()), "the file ends inside its 32-byte header")),
        _ => Err(Error::new(ErrorKind::BadChunkHeader, at(18), "the file header should end in 13 spaces and a newline")),
    }
}

/// Parses the line starting at `start` as a chunk header, if it is one.
pub fn header_line(bytes: &[u8], start: usize) -> Option<HeaderLine> {
    let rest = bytes.get(start..)?;
    if rest.len() < 6 || &rest[4..6] != b" V" || !rest[..4].iter().all(|c| (0x20..0x7f).contains(c)) {
        return None;
    }
    let newline = rest.iter().position(|&c| c == b'\n').map(|i| start + i).unwrap_or(bytes.len());
    let mut line = &bytes[start + 6..newline];
    if let Some(l) = line.strip_suffix(b"\r") {
        line = l;
    }
    let mut p = Fields { s: line };
    let major = p.num()?;
    p.lit(b".")?;
    let minor = p.num()?;
    p.lit(b" Id ")?;
    let id = p.num()?;
    p.lit(b" Parent ")?;
    let parent = p.num()?;
    p.lit(b" Size ")?;
    p.blanks();
    let field = p.s;
    let neg = p.s.first() == Some(&b'-');
    if neg {
        p.s = &p.s[1..];
    }
    let size = p.num();
    p.blanks();
    let (declared_size, damaged_size) = match size {
        Some(size) if p.s.is_empty() => (if neg { -(size as i64) } else { size as i64 }, None),
        // The size is only a hint (the body is found by content), so a Size field a damaged
        // byte or two made no number does not stop the line from being the header it is: one
        // word of at most 12 bytes, the rest of the line blank.
        _ => {
            let word = field.iter().take_while(|c| !matches!(c, b' ' | b'\t')).count();
            if word == 0 || word > 12 || !field[word..].iter().all(|c| matches!(c, b' ' | b'\t')) {
                return None;
            }
            let mut kept = [b' '; 12];
            kept[..word].copy_from_slice(&field[..word]);
            (-1, Some(kept))
        }
    };
    let kind = ChunkType([rest[0], rest[1], rest[2], rest[3]]);
    Some(HeaderLine {
        header: ChunkHeader { kind, major: u16::try_from(major).ok()?, minor: u16::try_from(minor).ok()?, id: u32::try_from(id).ok()?, parent: u32::try_from(parent).ok()? },
        declared_size,
        damaged_size,
        start,
        body_start: (newline + 1).min(bytes.len()),
        newline,
    })
}

struct Fields<'a> {
    s: &'a [u8],
}

impl Fields<'_> {
    fn num(&mut self) -> Option<u64> {
        let n = self.s.iter().take_while(|c| c.is_ascii_digit()).count();
        if n == 0 || n > 12 {
            return None;
        }
        let v = self.s[..n].iter().fold(0u64, |a, &c| a * 10 + u64::from(c - b'0'));
        self.s = &self.s[n..];
        Some(v)
    }
    fn lit(&mut self, l: &[u8]) -> Option<()> {
        self.s = self.s.strip_prefix(l)?;
        Some(())
    }
    fn blanks(&mut self) {
        while let Some((b' ' | b'\t', r)) = self.s.split_first() {
            self.s = r;
        }
    }
}

/// A last line reading `END`, `END X` or `END V1.00` (no header: a file written by hand or by a
/// program of its own) ends the file as the END chunk does. Only as the last line: with more
/// after it, it is text of the chunk it is in. Returns where the line's text ends (before a
/// `\r` or `\n`).
pub fn loose_end(bytes: &[u8], start: usize) -> Option<usize> {
    let rest = bytes.get(start..)?;
    if !rest.starts_with(b"END") || !matches!(rest.get(3), None | Some(b' ' | b'\t' | b'\r' | b'\n')) {
        return None;
    }
    let line_end = rest.iter().position(|&c| c == b'\n' || c == b'\r').map_or(bytes.len(), |i| start + i);
    bytes[line_end..].iter().all(u8::is_ascii_whitespace).then_some(line_end)
}

/// Whether the line at `p` starts the next chunk: a chunk header, or the file's last line
/// written as a loose END.
fn next_chunk_at(bytes: &[u8], p: usize) -> bool {
    header_line(bytes, p).is_some() || loose_end(bytes, p).is_some()
}

/// Where this chunk's body ends: at the next chunk header line, a loose END (or the end of the
/// file). Returns the end and whether the declared size pointed there.
pub fn body_end(bytes: &[u8], h: &HeaderLine) -> (usize, bool) {
    // Fast path: trust the size when it lands exactly on a header line.
    if h.declared_size >= 1 {
        let end = h.newline as u64 + h.declared_size as u64;
        if let Ok(end) = usize::try_from(end) {
            if end == bytes.len() && end > h.newline {
                return (end, true);
            }
            if end < bytes.len() && end > h.newline && bytes[end - 1] == b'\n' && next_chunk_at(bytes, end) {
                return (end, true);
            }
        }
    }
    let mut p = h.body_start;
    while p < bytes.len() {
        if next_chunk_at(bytes, p) {
            return (p, false);
        }
        match bytes[p..].iter().position(|&c| c == b'\n') {
            Some(i) => p += i + 1,
            None => break,
        }
    }
    (bytes.len(), false)
}

/// The first line in `start..end` that reads as a chunk header or a loose END, if any.
pub fn header_inside(bytes: &[u8], start: usize, end: usize) -> Option<usize> {
    let mut p = start;
    while p < end {
        if header_line(&bytes[..end], p).is_some() || loose_end(bytes, p).is_some() {
            return Some(p);
        }
        p = bytes[p..end].iter().position(|&c| c == b'\n').map(|i| p + i + 1)?;
    }
    None
}
