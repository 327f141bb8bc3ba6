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
    /// Written otherwise than trueSpace writes headers (blanks before it or between its fields,
    /// tabs, its words or type in another case): read all the same, and written back in
    /// trueSpace's form.
    pub irregular: bool,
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

/// Parses the line starting at `start` as a chunk header, if it is one. Besides trueSpace's own
/// form, a header an editor or another program changed reads too: blanks before it, runs of
/// blanks or tabs between its fields, its words and a known chunk type in another case
/// (`polh v0.06 id 2  parent 0  size 00000137`). Such a header is [`HeaderLine::irregular`].
pub fn header_line(bytes: &[u8], start: usize) -> Option<HeaderLine> {
    let rest = bytes.get(start..)?;
    let lead = rest.iter().take(8).take_while(|&&c| c == b' ' || c == b'\t').count();
    let mut written: [u8; 4] = rest.get(lead..lead + 4)?.try_into().ok()?;
    // `END ` holds its blank (a tab, when an editor made every blank one).
    let tab_in_type = written[3] == b'\t';
    if tab_in_type {
        written[3] = b' ';
    }
    if written[0] == b' ' || !written.iter().all(|c| (0x20..0x7f).contains(c)) {
        return None;
    }
    // Every type but `END ` is followed by a blank.
    let after_type = rest[lead + 4..].iter().take_while(|&&c| c == b' ' || c == b'\t').count();
    let v = lead + 4 + after_type;
    if (after_type == 0 && written[3] != b' ') || !matches!(rest.get(v), Some(b'V' | b'v')) || !rest.get(v + 1).is_some_and(u8::is_ascii_digit) {
        return None;
    }
    let newline = rest.iter().position(|&c| c == b'\n').map(|i| start + i).unwrap_or(bytes.len());
    let mut line = &bytes[start + v + 1..newline];
    if let Some(l) = line.strip_suffix(b"\r") {
        line = l;
    }
    let mut p = Fields { s: line, irregular: lead > 0 || tab_in_type || rest[v] != b'V' || after_type != 1 || rest[lead + 4] == b'\t' };
    let major = p.num()?;
    p.lit(b".")?;
    let minor = p.num()?;
    p.word(b"Id")?;
    let id = p.num()?;
    p.word(b"Parent")?;
    let parent = p.num()?;
    p.word(b"Size")?;
    let irregular = p.irregular;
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
    let written = ChunkType(written);
    // A known type in another case is that type (`POLH`, `mat1`).
    let kind = crate::registry::KINDS.iter().map(|k| k.code).find(|k| k.0.eq_ignore_ascii_case(&written.0)).unwrap_or(written);
    Some(HeaderLine {
        header: ChunkHeader { kind, major: u16::try_from(major).ok()?, minor: u16::try_from(minor).ok()?, id: u32::try_from(id).ok()?, parent: u32::try_from(parent).ok()? },
        declared_size,
        damaged_size,
        irregular: irregular || kind != written,
        start,
        body_start: (newline + 1).min(bytes.len()),
        newline,
    })
}

struct Fields<'a> {
    s: &'a [u8],
    /// Something in the line is not as trueSpace writes it (blanks, case).
    irregular: bool,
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
    /// ` Id ` as trueSpace writes it, or with more blanks or tabs around it, in any case.
    fn word(&mut self, w: &[u8]) -> Option<()> {
        let before = self.s.iter().take_while(|&&c| c == b' ' || c == b'\t').count();
        let written = self.s.get(before..before + w.len())?;
        if before == 0 || !written.eq_ignore_ascii_case(w) {
            return None;
        }
        let after = self.s[before + w.len()..].iter().take_while(|&&c| c == b' ' || c == b'\t').count();
        if after == 0 {
            return None;
        }
        // Size's number may be padded with blanks (`Size        0`); the other fields' are not.
        self.irregular |= before != 1 || self.s.first() == Some(&b'\t') || written != w || (w != b"Size" && after != 1) || self.s[before + w.len()..][..after].contains(&b'\t');
        self.s = &self.s[before + w.len() + after..];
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
    (first_line(bytes, h.body_start, bytes.len(), |p| next_chunk_at(bytes, p)).unwrap_or(bytes.len()), false)
}

/// The first line starting in `start..end` (at a line's start) for which `is` holds.
fn first_line(bytes: &[u8], start: usize, end: usize, is: impl Fn(usize) -> bool) -> Option<usize> {
    let mut p = start;
    while p < end {
        if is(p) {
            return Some(p);
        }
        p = bytes[p..end].iter().position(|&c| c == b'\n').map(|i| p + i + 1)?;
    }
    None
}

/// The next line from `start` on (at a line's start) that reads as a chunk header, if any.
pub fn next_header(bytes: &[u8], start: usize) -> Option<usize> {
    first_line(bytes, start, bytes.len(), |p| header_line(bytes, p).is_some())
}

/// The first line in `start..end` that reads as a chunk header or a loose END, if any.
pub fn header_inside(bytes: &[u8], start: usize, end: usize) -> Option<usize> {
    first_line(bytes, start, end, |p| header_line(&bytes[..end], p).is_some() || loose_end(bytes, p).is_some())
}
