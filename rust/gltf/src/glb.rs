//! The GLB container (12-byte header, JSON chunk, BIN chunk) around a document and its buffer.

use std::io::Write;

use crate::buffer::Buffers;
use crate::Error;

/// A GLB whose binary chunk is still in the pieces the converter made: written to a file piece
/// by piece ([`Glb::write_to`]), or copied once into one vector of its exact size
/// ([`Glb::to_bytes`]).
pub struct Glb {
    /// Header, JSON chunk, and the BIN chunk's own header.
    head: Vec<u8>,
    bin: Buffers,
}

impl Glb {
    /// `json` is padded with spaces here; `bin` must already be padded to 4 bytes.
    pub(crate) fn new(mut json: Vec<u8>, bin: Buffers) -> Result<Glb, Error> {
        while json.len() % 4 != 0 {
            json.push(b' ');
        }
        let length = 12 + 8 + json.len() + if bin.is_empty() { 0 } else { 8 + bin.len() };
        let length = u32::try_from(length).map_err(|_| Error::TooLarge { bytes: length as u64, max: u32::MAX.into() })?;
        let mut head = Vec::with_capacity(28 + json.len());
        head.extend_from_slice(b"glTF");
        head.extend_from_slice(&2u32.to_le_bytes());
        head.extend_from_slice(&length.to_le_bytes());
        head.extend_from_slice(&(json.len() as u32).to_le_bytes());
        head.extend_from_slice(b"JSON");
        head.extend_from_slice(&json);
        if !bin.is_empty() {
            head.extend_from_slice(&(bin.len() as u32).to_le_bytes());
            head.extend_from_slice(b"BIN\0");
        }
        Ok(Glb { head, bin })
    }

    /// The GLB's length in bytes.
    pub fn len(&self) -> usize {
        self.head.len() + self.bin.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The GLB's bytes in order, in pieces that together are the whole file.
    pub fn pieces(&self) -> impl Iterator<Item = &[u8]> {
        std::iter::once(self.head.as_slice()).chain(self.bin.pieces())
    }

    /// Writes the GLB, piece by piece (no copy of the buffer is made).
    pub fn write_to(&self, out: &mut dyn Write) -> std::io::Result<()> {
        for piece in self.pieces() {
            out.write_all(piece)?;
        }
        Ok(())
    }

    /// The GLB in one vector.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(self.len());
        for piece in self.pieces() {
            bytes.extend_from_slice(piece);
        }
        bytes
    }
}
