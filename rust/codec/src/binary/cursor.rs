//! A bounds-checked reader over one chunk body. Every read either succeeds or returns an error
//! that names the chunk and the byte offset, so no input can make the decoder panic.

use crate::chunks::I16Field;
use crate::model::{ChunkType, LocalAxes, Name, Transform, Vec2, Vec3};
use crate::{Error, ErrorKind, Place};

pub struct Cursor<'a> {
    data: &'a [u8],
    pos: usize,
    /// One past the last byte this cursor may read (the body end, or the file end for size -1).
    end: usize,
    chunk: (ChunkType, u32),
    /// Set by a reader that gave up on part of the body or assumed a field (a forgiving read),
    /// saying what: the typed body may not write back as the bytes were, so they are kept.
    pub forgiven: Option<&'static str>,
}

impl<'a> Cursor<'a> {
    pub fn new(data: &'a [u8], start: usize, end: usize, chunk: (ChunkType, u32)) -> Cursor<'a> {
        Cursor { data, pos: start, end: end.min(data.len()), chunk, forgiven: None }
    }

    pub fn pos(&self) -> usize {
        self.pos
    }

    pub fn set_pos(&mut self, pos: usize) {
        self.pos = pos.min(self.end);
    }

    pub fn remaining(&self) -> usize {
        self.end - self.pos
    }

    pub fn at_end(&self) -> bool {
        self.pos == self.end
    }

    /// The whole file, for looking ahead past the body (size -1 chunks).
    pub fn file(&self) -> &'a [u8] {
        self.data
    }

    pub fn place(&self) -> Place {
        Place { chunk: Some(self.chunk), offset: self.pos as u64, line: 0, column: 0 }
    }

    pub fn error(&self, kind: ErrorKind, message: impl Into<String>) -> Error {
        Error::new(kind, self.place(), message)
    }

    /// The layout does not explain these bytes (the caller may keep the body raw).
    pub fn bad(&self, message: impl Into<String>) -> Error {
        self.error(ErrorKind::BadBody, message)
    }

    pub fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], Error> {
        if n > self.remaining() {
            let message = format!("{what} needs {n} bytes but only {} remain in the chunk", self.remaining());
            return Err(Error::truncated(self.place(), what, Some(n as u64), Some(self.remaining() as u64), message));
        }
        let s = &self.data[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    pub fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], Error> {
        let s = self.take(N, what)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }

    pub fn peek(&self, n: usize) -> Option<&'a [u8]> {
        self.data.get(self.pos..self.pos.checked_add(n)?).filter(|_| self.pos + n <= self.end)
    }

    pub fn u8(&mut self, what: &str) -> Result<u8, Error> {
        Ok(self.array::<1>(what)?[0])
    }
    pub fn u16(&mut self, what: &str) -> Result<u16, Error> {
        Ok(u16::from_le_bytes(self.array(what)?))
    }
    pub fn i16(&mut self, what: &str) -> Result<i16, Error> {
        Ok(i16::from_le_bytes(self.array(what)?))
    }
    pub fn u32(&mut self, what: &str) -> Result<u32, Error> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    pub fn i32(&mut self, what: &str) -> Result<i32, Error> {
        Ok(i32::from_le_bytes(self.array(what)?))
    }
    pub fn u64(&mut self, what: &str) -> Result<u64, Error> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    pub fn f32(&mut self, what: &str) -> Result<f32, Error> {
        Ok(f32::from_le_bytes(self.array(what)?))
    }

    /// The i16 fields of a small fixed-layout chunk, in order.
    pub fn i16s<const N: usize>(&mut self, fields: &[I16Field; N]) -> Result<[i16; N], Error> {
        let mut v = [0; N];
        for (field, slot) in fields.iter().zip(v.iter_mut()) {
            *slot = self.i16(field.binary)?;
        }
        Ok(v)
    }

    pub fn vec3(&mut self, what: &str) -> Result<Vec3, Error> {
        let b = self.take(12, what)?;
        Ok([f32_at(b, 0), f32_at(b, 4), f32_at(b, 8)])
    }

    pub fn f32s<const N: usize>(&mut self, what: &str) -> Result<[f32; N], Error> {
        let b = self.take(4 * N, what)?;
        let mut out = [0f32; N];
        for (i, v) in out.iter_mut().enumerate() {
            *v = f32_at(b, 4 * i);
        }
        Ok(out)
    }

    /// Refuses a count whose items cannot fit in what remains, before anything is allocated.
    pub fn check_count(&self, count: u64, item_size: u64, what: &str) -> Result<usize, Error> {
        let need = count.saturating_mul(item_size);
        if need > self.remaining() as u64 {
            let room = self.remaining() as u64;
            let message = format!("{what} count {count} needs at least {need} bytes but only {room} remain in the chunk");
            return Err(Error::count(self.place(), what, count, item_size, Some(room), message));
        }
        Ok(count as usize)
    }

    /// `str`: u16 length + bytes.
    pub fn str(&mut self, what: &str) -> Result<&'a [u8], Error> {
        let n = self.u16(what)? as usize;
        self.take(n, what)
    }

    pub fn name(&mut self) -> Result<Name, Error> {
        let dupecount = self.i16("name dupecount")?;
        let text = self.str("name")?.iter().map(|&b| char::from(b)).collect();
        Ok(Name { text, dupecount })
    }

    pub fn axes(&mut self) -> Result<LocalAxes, Error> {
        let f: [f32; 12] = self.f32s("local axes")?;
        Ok(LocalAxes {
            center: [f[0], f[1], f[2]],
            x: [f[3], f[4], f[5]],
            y: [f[6], f[7], f[8]],
            z: [f[9], f[10], f[11]],
        })
    }

    pub fn transform(&mut self) -> Result<Transform, Error> {
        let f: [f32; 12] = self.f32s("transform")?;
        Ok([
            [f[0], f[1], f[2], f[3]],
            [f[4], f[5], f[6], f[7]],
            [f[8], f[9], f[10], f[11]],
            [0.0, 0.0, 0.0, 1.0],
        ])
    }

    /// `n` records of 3 floats, read in one pass over the bytes.
    pub fn vec3_array(&mut self, n: usize, what: &str) -> Result<Vec<Vec3>, Error> {
        let b = self.take(n * 12, what)?;
        Ok(b.chunks_exact(12).map(|c| [f32_at(c, 0), f32_at(c, 4), f32_at(c, 8)]).collect())
    }

    pub fn vec2_array(&mut self, n: usize, what: &str) -> Result<Vec<Vec2>, Error> {
        let b = self.take(n * 8, what)?;
        Ok(b.chunks_exact(8).map(|c| [f32_at(c, 0), f32_at(c, 4)]).collect())
    }
}

#[inline(always)]
pub fn f32_at(b: &[u8], i: usize) -> f32 {
    f32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]])
}

#[inline(always)]
pub fn i32_at(b: &[u8], i: usize) -> i32 {
    i32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]])
}
