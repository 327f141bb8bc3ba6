//! The writing side of [`super::cursor`]: little-endian fields appended to a buffer, with the
//! checks that a model's value fits the field it goes into.

use crate::model::{ChunkType, LocalAxes, Name, Transform, Vec2, Vec3};
use crate::{Error, Place};

pub struct Out<'a> {
    pub buf: &'a mut Vec<u8>,
    pub chunk: (ChunkType, u32),
}

impl Out<'_> {
    pub fn error(&self, message: impl Into<String>) -> Error {
        Error::cannot_write(self.place(), message)
    }

    fn place(&self) -> Place {
        Place { chunk: Some(self.chunk), offset: self.buf.len() as u64, line: 0, column: 0 }
    }

    pub fn bytes(&mut self, b: &[u8]) {
        self.buf.extend_from_slice(b);
    }
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn u16(&mut self, v: u16) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn i16(&mut self, v: i16) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn f32(&mut self, v: f32) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn f32s(&mut self, v: &[f32]) {
        for x in v {
            self.f32(*x);
        }
    }
    pub fn vec2(&mut self, v: Vec2) {
        self.f32s(&v);
    }
    pub fn vec3(&mut self, v: Vec3) {
        self.f32s(&v);
    }

    /// A count stored as u32.
    pub fn count(&mut self, n: usize, what: &str) -> Result<(), Error> {
        let n = u32::try_from(n)
            .map_err(|_| Error::too_large(self.place(), what, n as u64, u32::MAX.into(), format!("{what}: {n} is more than a u32 count holds")))?;
        self.u32(n);
        Ok(())
    }

    pub fn str(&mut self, s: &[u8], what: &str) -> Result<(), Error> {
        let n = u16::try_from(s.len())
            .map_err(|_| Error::too_large(self.place(), what, s.len() as u64, u16::MAX.into(), format!("{what} is {} bytes long; a string holds at most 65535", s.len())))?;
        self.u16(n);
        self.bytes(s);
        Ok(())
    }

    pub fn name(&mut self, name: &Name) -> Result<(), Error> {
        let mut bytes = Vec::with_capacity(name.text.len());
        for c in name.text.chars() {
            let b = u8::try_from(u32::from(c)).map_err(|_| {
                self.error(format!("name {:?} has the character {c:?}, which a trueSpace name (one byte per character) cannot hold", name.text))
            })?;
            bytes.push(b);
        }
        self.i16(name.dupecount);
        self.str(&bytes, "name")
    }

    pub fn axes(&mut self, a: &LocalAxes) {
        for v in [a.center, a.x, a.y, a.z] {
            self.vec3(v);
        }
    }

    /// Only the first three rows: binary assumes the fourth is `[0,0,0,1]`.
    pub fn transform(&mut self, t: &Transform) {
        for row in &t[..3] {
            self.f32s(row);
        }
    }
}
