//! A byte-level cursor over one chunk body: whitespace-separated tokens the way trueSpace's
//! scanf-style reader sees them, with errors that carry the line and column.
//!
//! Line and column are worked out only when an error is made (counting newlines back to the chunk
//! start), so the hot path (vertex lists) pays nothing for them.

use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{Error, ErrorKind, Place};
use crate::model::ChunkType;

pub struct Cursor<'a> {
    /// The whole file, so that offsets and lines are file-wide.
    file: &'a [u8],
    pub pos: usize,
    /// End of this chunk's body.
    pub end: usize,
    /// Offset and 1-based line of `line_start_pos`, a position known to start a line.
    anchor_pos: usize,
    anchor_line: u32,
    /// A later line start whose line is known (offset in the high half, line in the low), left
    /// by the last place asked for: places are counted from it, so that warnings down a long
    /// chunk do not each recount from its start. Atomic because list readers share cursors
    /// across threads; any value it holds is a true (line start, line) pair.
    hint: AtomicU64,
    pub chunk: Option<(ChunkType, u32)>,
}

impl<'a> Cursor<'a> {
    pub fn new(file: &'a [u8], start: usize, end: usize, line: u32, chunk: Option<(ChunkType, u32)>) -> Cursor<'a> {
        Cursor { file, pos: start, end, anchor_pos: start, anchor_line: line, hint: AtomicU64::new(pack(start, line)), chunk }
    }

    /// A cursor over the same chunk at `pos`, for reading part of a list on another thread.
    #[cfg_attr(not(feature = "parallel"), allow(dead_code))]
    pub fn at(&self, pos: usize) -> Cursor<'a> {
        Cursor { pos, hint: AtomicU64::new(self.hint.load(Ordering::Relaxed)), ..*self }
    }

    /// The whole file (offsets into it are file-wide).
    #[cfg_attr(not(feature = "parallel"), allow(dead_code))]
    pub fn file(&self) -> &'a [u8] {
        self.file
    }

    /// The place of byte `pos`, for messages.
    pub fn place_at(&self, pos: usize) -> Place {
        let (hint_pos, hint_line) = unpack(self.hint.load(Ordering::Relaxed));
        let (from, line) = if pos >= hint_pos && hint_pos > self.anchor_pos { (hint_pos, hint_line) } else { (self.anchor_pos, self.anchor_line) };
        let place = place_in(self.file, from, line, pos, self.chunk);
        let pos = pos.min(self.file.len());
        if pos >= self.anchor_pos {
            let line_start = pos - (place.column as usize - 1);
            if line_start > hint_pos && line_start <= u32::MAX as usize {
                self.hint.store(pack(line_start, place.line), Ordering::Relaxed);
            }
        }
        place
    }

    pub fn err(&self, kind: ErrorKind, message: impl Into<String>) -> Error {
        Error::new(kind, self.place_at(self.pos), message)
    }

    /// An error describing what was expected and what is actually at the cursor.
    pub fn expected(&self, what: &str) -> Error {
        let found = self.peek_token();
        let message = if found.is_empty() {
            format!("expected {what}, but the chunk ends here")
        } else {
            format!("expected {what}, found `{}`", show(found))
        };
        let place = self.place_at(self.pos);
        if found.is_empty() {
            Error::truncated(place, what, None, Some(0), message)
        } else {
            Error::mismatch(place, what, show(found), message)
        }
    }

    pub fn bytes(&self) -> &'a [u8] {
        &self.file[self.pos.min(self.end)..self.end]
    }

    pub fn remaining(&self) -> usize {
        self.end.saturating_sub(self.pos)
    }

    /// Skips spaces, tabs, CR and LF.
    #[inline]
    pub fn skip_ws(&mut self) {
        let b = self.file;
        while self.pos < self.end && matches!(b[self.pos], b' ' | b'\t' | b'\r' | b'\n') {
            self.pos += 1;
        }
    }

    /// Skips spaces and tabs only (stays on the line).
    #[inline]
    pub fn skip_blanks(&mut self) {
        let b = self.file;
        while self.pos < self.end && matches!(b[self.pos], b' ' | b'\t') {
            self.pos += 1;
        }
    }

    pub fn at_end(&mut self) -> bool {
        self.skip_ws();
        self.pos >= self.end
    }

    fn peek_token(&self) -> &'a [u8] {
        let mut p = self.pos;
        let b = self.file;
        while p < self.end && matches!(b[p], b' ' | b'\t' | b'\r' | b'\n') {
            p += 1;
        }
        let s = p;
        while p < self.end && !matches!(b[p], b' ' | b'\t' | b'\r' | b'\n') && p - s < 40 {
            p += 1;
        }
        &b[s..p]
    }

    /// True (and consumed) when the next text is `word` (after whitespace).
    #[inline]
    pub fn eat(&mut self, word: &[u8]) -> bool {
        let save = self.pos;
        self.skip_ws();
        if starts_with(&self.file[self.pos..self.end], word) {
            self.pos += word.len();
            true
        } else {
            self.pos = save;
            false
        }
    }

    /// True when the next text is `word`, without consuming it.
    pub fn looking_at(&mut self, word: &[u8]) -> bool {
        let save = self.pos;
        self.skip_ws();
        let r = self.bytes().starts_with(word);
        self.pos = save;
        r
    }

    pub fn expect(&mut self, word: &[u8]) -> Result<(), Error> {
        if self.eat(word) {
            Ok(())
        } else {
            self.skip_ws();
            Err(self.expected(&format!("`{}`", show(word))))
        }
    }

    /// A float; integers, `e-006` exponents, `inf`, `nan`, our `nan:7fc00001` form and MSVC's
    /// `1.#QNAN0`, `-1.#IND00`, `1.#INF00` accepted.
    #[inline]
    pub fn f32(&mut self) -> Result<f32, Error> {
        self.skip_ws();
        let s = self.bytes();
        if let Some((v, n)) = super::decimal::plain_f32(s) {
            self.pos += n;
            return Ok(v);
        }
        match fast_float2::parse_partial::<f32, _>(s) {
            Ok((v, n)) if n > 0 => {
                if v.is_nan() {
                    return self.nan_tail(n);
                }
                if s.get(n) == Some(&b'#') {
                    if let Some((v, n)) = super::decimal::msvc_special(s) {
                        self.pos += n;
                        return Ok(v);
                    }
                }
                self.pos += n;
                Ok(v)
            }
            _ => Err(self.expected("a number")),
        }
    }

    /// After fast-float read a NaN: our lossless form appends `:XXXXXXXX`, the bit pattern.
    fn nan_tail(&mut self, n: usize) -> Result<f32, Error> {
        let rest = &self.bytes()[n..];
        if rest.first() == Some(&b':') && rest.len() >= 9 {
            if let Some(bits) = std::str::from_utf8(&rest[1..9]).ok().and_then(|h| u32::from_str_radix(h, 16).ok()) {
                self.pos += n + 9;
                return Ok(f32::from_bits(bits));
            }
        }
        self.pos += n;
        Ok(f32::NAN)
    }

    /// An integer. A float that happens to be integral (`3.0`) is accepted too.
    #[inline]
    pub fn int(&mut self) -> Result<i64, Error> {
        self.skip_ws();
        let b = self.file;
        let end = self.end;
        let mut p = self.pos;
        let neg = p < end && b[p] == b'-';
        if neg || (p < end && b[p] == b'+') {
            p += 1;
        }
        let start = p;
        let mut v: i64 = 0;
        while p < end {
            let d = b[p].wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            // Checked before the digit is taken: 19 nines overflow an i64.
            if p - start >= 18 {
                return Err(self.err(ErrorKind::BadBody, "this integer is too long"));
            }
            v = v * 10 + i64::from(d);
            p += 1;
        }
        if p == start {
            return Err(self.expected("an integer"));
        }
        if p < end && matches!(b[p], b'.' | b'e' | b'E') {
            let save = self.pos;
            let f = self.f32()?;
            if f.fract() == 0.0 && f.abs() < 1e15 {
                return Ok(f as i64);
            }
            self.pos = save;
            return Err(self.expected("an integer"));
        }
        self.pos = p;
        Ok(if neg { -v } else { v })
    }

    /// A number that is a whole word on this line; `None` (cursor unmoved) at the line's end or
    /// before a word that is not one (`3cm`, `three`).
    pub fn number_token(&mut self) -> Option<f32> {
        self.skip_blanks();
        let at = self.pos;
        if self.bytes().first().is_none_or(u8::is_ascii_whitespace) {
            return None;
        }
        match self.f32() {
            Ok(v) if self.bytes().first().is_none_or(u8::is_ascii_whitespace) => Some(v),
            _ => {
                self.pos = at;
                None
            }
        }
    }

    /// `Face verts N flags F mat M` exactly as trueSpace writes it, on the fast path; `None`
    /// (cursor unmoved) otherwise, and the caller reads the line token by token.
    #[inline]
    pub fn face_line(&mut self) -> Option<(u16, u8, u16)> {
        let save = self.pos;
        self.skip_ws();
        let b = &self.file[self.pos..self.end];
        let mut p = 0;
        let field = |lit: &[u8], p: &mut usize, max: u64| -> Option<u64> {
            if !starts_with(&b[*p..], lit) {
                return None;
            }
            *p += lit.len();
            let start = *p;
            let mut v: u64 = 0;
            while *p < b.len() && *p - start < 6 {
                let d = b[*p].wrapping_sub(b'0');
                if d > 9 {
                    break;
                }
                v = v * 10 + u64::from(d);
                *p += 1;
            }
            (*p > start && v <= max).then_some(v)
        };
        let parsed = (|| {
            let n = field(b"Face verts ", &mut p, u64::from(u16::MAX))?;
            let f = field(b" flags ", &mut p, u64::from(u8::MAX))?;
            let m = field(b" mat ", &mut p, u64::from(u16::MAX))?;
            matches!(b.get(p), Some(b'\n' | b'\r' | b' ')).then_some((n as u16, f as u8, m as u16))
        })();
        match parsed {
            Some(v) => {
                self.pos += p;
                Some(v)
            }
            None => {
                self.pos = save;
                None
            }
        }
    }

    /// A face corner `<12,34>` on the fast path; `None` (cursor unmoved) for anything unusual,
    /// which the caller then reads token by token for a precise error.
    #[inline]
    pub fn corner(&mut self) -> Option<(i32, i32)> {
        let s = &self.file[self.pos..self.end];
        let mut i = 0;
        while let Some(b' ' | b'\t' | b'\r' | b'\n') = s.get(i) {
            i += 1;
        }
        if s.get(i) != Some(&b'<') {
            return None;
        }
        i += 1;
        let (vertex, n) = small_int(&s[i..], b',')?;
        i += n;
        let (uv, n) = small_int(&s[i..], b'>')?;
        self.pos += i + n;
        Some((vertex, uv))
    }

    pub fn int_in<T: TryFrom<i64>>(&mut self, what: &str) -> Result<T, Error> {
        let save = self.pos;
        let v = self.int()?;
        T::try_from(v).map_err(|_| {
            self.pos = save;
            self.skip_ws();
            self.err(ErrorKind::BadBody, format!("{what} {v} is out of range"))
        })
    }

    pub fn i16(&mut self, what: &str) -> Result<i16, Error> {
        self.int_in(what)
    }
    pub fn u16(&mut self, what: &str) -> Result<u16, Error> {
        self.int_in(what)
    }
    pub fn i32(&mut self, what: &str) -> Result<i32, Error> {
        self.int_in(what)
    }
    pub fn u32(&mut self, what: &str) -> Result<u32, Error> {
        self.int_in(what)
    }
    pub fn u8(&mut self, what: &str) -> Result<u8, Error> {
        self.int_in(what)
    }

    pub fn vec3(&mut self) -> Result<[f32; 3], Error> {
        Ok([self.f32()?, self.f32()?, self.f32()?])
    }

    /// `a,b,c`: numbers separated by commas (spaces around them allowed).
    pub fn f32_list<const N: usize>(&mut self) -> Result<[f32; N], Error> {
        let mut out = [0.0; N];
        for (i, v) in out.iter_mut().enumerate() {
            if i > 0 {
                self.expect(b",")?;
            }
            *v = self.f32()?;
        }
        Ok(out)
    }

    /// `a,b,c` as [`Cursor::f32_list`], or with `;` or blanks alone between the numbers, on
    /// one line (hand edits and other writers): the numbers, and whether a separator was not a
    /// comma.
    pub fn f32_list_loose<const N: usize>(&mut self) -> Result<([f32; N], bool), Error> {
        let mut out = [0.0; N];
        let mut irregular = false;
        for (i, v) in out.iter_mut().enumerate() {
            if i > 0 {
                let before = self.pos;
                self.skip_blanks();
                let blanks_then_number = self.pos > before && self.bytes().first().is_some_and(|b| b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.'));
                if self.eat(b",") {
                } else if blanks_then_number || self.eat(b";") {
                    irregular = true;
                } else {
                    self.pos = before;
                    return Err(self.expected("`,`"));
                }
                self.skip_blanks();
            }
            *v = self.f32()?;
        }
        Ok((out, irregular))
    }

    /// The rest of the current line after blanks, without its line ending; moves past it.
    pub fn rest_of_line(&mut self) -> &'a [u8] {
        self.skip_blanks();
        let s = self.bytes();
        let n = s.iter().position(|&c| c == b'\n').unwrap_or(s.len());
        self.pos += (n + 1).min(s.len());
        let line = &s[..n];
        line.strip_suffix(b"\r").unwrap_or(line)
    }

    /// A count (`World Vertices 114`): not negative, and small enough that `count` items of at
    /// least `min_bytes` each fit in what is left of the chunk.
    pub fn count(&mut self, what: &str, min_bytes: u64) -> Result<usize, Error> {
        self.skip_ws();
        let at = self.pos;
        let n = self.int()?;
        if n < 0 {
            return Err(Error::new(ErrorKind::BadBody, self.place_at(at), format!("a {what} count cannot be negative ({n})")));
        }
        self.check_count(n as u64, min_bytes, what, at)
    }

    /// Checks that `count` items of at least `min_bytes` each can still fit in the chunk, before
    /// anything is allocated for them.
    pub fn check_count(&self, count: u64, min_bytes: u64, what: &str, at: usize) -> Result<usize, Error> {
        let room = self.remaining() as u64;
        let mut at = at;
        while at < self.end && matches!(self.file[at], b' ' | b'\t' | b'\r' | b'\n') {
            at += 1;
        }
        if count.saturating_mul(min_bytes) > room {
            let message = format!("{what} count {count} cannot be right: the rest of the chunk ({room} bytes) holds at most {}", room / min_bytes.max(1));
            return Err(Error::count(self.place_at(at), what, count, min_bytes, Some(room), message));
        }
        usize::try_from(count).map_err(|_| Error::count(self.place_at(self.pos), what, count, min_bytes, None, format!("{what} count {count} is too large")))
    }

    /// Hex bytes `28 00 5e ...` up to the end of the line.
    pub fn hex_line(&mut self) -> Result<Vec<u8>, Error> {
        self.skip_blanks();
        let content_start = self.pos;
        let line = self.rest_of_line();
        let mut out = Vec::with_capacity(line.len() / 3 + 1);
        let mut i = 0;
        while i < line.len() {
            let c = line[i];
            if c == b' ' || c == b'\t' {
                i += 1;
                continue;
            }
            match (hex_val(c), line.get(i + 1).copied().and_then(hex_val)) {
                (Some(h), Some(l)) => out.push(h << 4 | l),
                _ => return Err(Error::new(ErrorKind::BadBody, self.place_at(content_start + i), "expected two hex digits")),
            }
            i += 2;
        }
        Ok(out)
    }
}

impl Cursor<'_> {
    /// Hex bytes as an editor may have left them: runs of hex digits over any number of lines,
    /// a line break even between the two digits of one byte (`82 0` / `a 8d` is 82 0a 8d), up
    /// to the first word that is not hex (the next label). Also whether it ran over lines.
    pub fn hex_dump(&mut self) -> Result<(Vec<u8>, bool), Error> {
        self.skip_blanks();
        let b = self.file;
        let start = self.pos;
        let mut digits = Vec::new();
        let mut p = self.pos;
        let mut lines = false;
        let mut taken = p;
        loop {
            let mut q = p;
            while q < self.end && matches!(b[q], b' ' | b'\t' | b'\r' | b'\n') {
                q += 1;
            }
            let word_start = q;
            while q < self.end && !b[q].is_ascii_whitespace() {
                q += 1;
            }
            let word = &b[word_start..q];
            if word.is_empty() || !word.iter().all(u8::is_ascii_hexdigit) {
                break;
            }
            lines |= b[p..word_start].contains(&b'\n');
            digits.extend(word.iter().filter_map(|&c| hex_val(c)));
            p = q;
            taken = q;
        }
        if digits.len() % 2 != 0 {
            return Err(Error::new(ErrorKind::BadBody, self.place_at(start), format!("an odd number of hex digits ({}): a byte is cut short", digits.len())));
        }
        self.pos = taken;
        Ok((digits.chunks(2).map(|d| d[0] << 4 | d[1]).collect(), lines))
    }
}

/// An optionally negative decimal i32 ending in `stop`; returns it and the bytes used (`stop`
/// included).
#[inline]
fn small_int(s: &[u8], stop: u8) -> Option<(i32, usize)> {
    let neg = s.first() == Some(&b'-');
    let sign = usize::from(neg);
    let (v, i) = match s.get(sign..sign + 8).and_then(digits8) {
        Some((v, n)) if n < 8 => (i64::from(v), sign + n),
        _ => {
            let mut i = sign;
            let mut v: i64 = 0;
            while let Some(&c) = s.get(i) {
                let d = c.wrapping_sub(b'0');
                if d > 9 {
                    break;
                }
                v = v * 10 + i64::from(d);
                i += 1;
                if i > 11 {
                    return None;
                }
            }
            (v, i)
        }
    };
    if i == sign || s.get(i) != Some(&stop) {
        return None;
    }
    let v = i32::try_from(if neg { -v } else { v }).ok()?;
    Some((v, i + 1))
}

/// The leading decimal digits of an 8-byte window, read without a branch per digit (SWAR):
/// their value and count. `None` when the window does not start with a digit.
#[inline]
fn digits8(w: &[u8]) -> Option<(u32, usize)> {
    const LO7: u64 = 0x7f7f_7f7f_7f7f_7f7f;
    let word = u64::from_le_bytes(w.try_into().ok()?);
    let t = word ^ 0x3030_3030_3030_3030;
    // High bit of a byte set when it is not '0'..='9' (no carry crosses bytes: at most 0x7f + 0x76).
    let non_digit = (((t & LO7) + 0x7676_7676_7676_7676) | t) & 0x8080_8080_8080_8080;
    let n = (non_digit.trailing_zeros() / 8) as usize;
    if n == 0 {
        return None;
    }
    // Keep the n digit bytes, shifted up so that zero bytes pad in front, then fold pairwise.
    let mut v = if n == 8 { t } else { t << (8 * (8 - n)) };
    v = (v.wrapping_mul(10) + (v >> 8)) & 0x00ff_00ff_00ff_00ff;
    v = (v.wrapping_mul(100) + (v >> 16)) & 0x0000_ffff_0000_ffff;
    v = v.wrapping_mul(10000) + (v >> 32);
    Some(((v & 0xffff_ffff) as u32, n))
}

/// A byte loop beats a `memcmp` call for the short labels compared here.
#[inline]
fn starts_with(hay: &[u8], word: &[u8]) -> bool {
    hay.len() >= word.len() && hay.iter().zip(word).all(|(a, b)| a == b)
}

fn hex_val(c: u8) -> Option<u8> {
    match c {
        b'0'..=b'9' => Some(c - b'0'),
        b'a'..=b'f' => Some(c - b'a' + 10),
        b'A'..=b'F' => Some(c - b'A' + 10),
        _ => None,
    }
}

fn pack(pos: usize, line: u32) -> u64 {
    // A start beyond 4 GiB is not kept as a hint (the chunk's own anchor then serves).
    (u64::try_from(pos).unwrap_or(0).min(u32::MAX as u64) << 32) | line as u64
}

fn unpack(v: u64) -> (usize, u32) {
    ((v >> 32) as usize, v as u32)
}

/// The place of `pos`, counting lines from a known line start.
pub fn place_in(file: &[u8], anchor_pos: usize, anchor_line: u32, pos: usize, chunk: Option<(ChunkType, u32)>) -> Place {
    let pos = pos.min(file.len());
    let (from, base) = if pos >= anchor_pos { (anchor_pos, anchor_line) } else { (0, 1) };
    let seg = &file[from..pos];
    let newlines = seg.iter().filter(|&&c| c == b'\n').count() as u32;
    let line_start = seg.iter().rposition(|&c| c == b'\n').map(|i| from + i + 1).unwrap_or(from);
    Place { chunk, offset: pos as u64, line: base + newlines, column: (pos - line_start) as u32 + 1 }
}

/// Bytes shown in a message: printable ASCII as is, the rest escaped.
pub fn show(b: &[u8]) -> String {
    b.iter().flat_map(|c| std::ascii::escape_default(*c)).map(char::from).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digits8_reads_every_length_like_the_byte_loop() {
        for text in ["7,xxxxxx", "12>xxxxx", "1234567,", "0000001>", "98765432", "x1234567"] {
            let want = {
                let n = text.bytes().take_while(u8::is_ascii_digit).count();
                (n > 0).then(|| (text[..n].parse::<u32>().unwrap(), n))
            };
            assert_eq!(digits8(text.as_bytes()), want, "{text}");
        }
        assert_eq!(small_int(b"-42,rest....", b','), Some((-42, 4)));
        assert_eq!(small_int(b"3>", b'>'), Some((3, 2)));
        assert_eq!(small_int(b"123456789012,", b','), None);
    }
}
