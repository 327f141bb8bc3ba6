//! The binary flavour: a 32-byte header, then chunks of a 20-byte header (type, major, minor,
//! id, parent, size) and a body. [`read`] walks the chunks and decodes every body it knows;
//! [`write`] mirrors it, so that a file read and written back is byte-identical.

mod bounds;
pub(crate) mod cursor;
pub mod header;
pub(crate) mod node;
pub(crate) mod out;
mod read;
mod untransfer;
pub(crate) mod transfer;
mod write;

use crate::model::ChunkType;

pub use read::read;
pub(crate) use read::read_ticked;
pub use write::write;
pub(crate) use write::check_chunk;

/// Bytes of a binary chunk header.
pub const CHUNK_HEADER_LEN: usize = 20;
/// The size field's "unknown" value (-1).
pub const UNKNOWN_SIZE: u32 = u32::MAX;

/// The chunk versions whose layout this module decodes; any other is kept raw.
pub fn known_version(kind: ChunkType, major: u16, minor: u16) -> bool {
    crate::registry::knows(kind, major, minor)
}

/// Whether this is a chunk type this crate has a layout for (in some version).
pub fn known_type(kind: ChunkType) -> bool {
    crate::registry::lookup(kind).is_some()
}

/// A chunk type is four printable ASCII characters (`END ` has a space); anything else means
/// the reader has lost its place in the file.
pub fn valid_type(t: &[u8]) -> bool {
    t.len() == 4 && t.iter().all(|b| (0x20..0x7f).contains(b))
}

/// Whether a chunk header could start at `pos` (or the file ends there): used to find the end
/// of bodies whose size is -1, and to diagnose damaged files.
pub fn plausible_header(file: &[u8], pos: usize) -> bool {
    if pos == file.len() {
        return true;
    }
    let Some(h) = file.get(pos..pos + CHUNK_HEADER_LEN) else { return false };
    let size = u32::from_le_bytes([h[16], h[17], h[18], h[19]]);
    valid_type(&h[..4]) && (size == UNKNOWN_SIZE || (pos + CHUNK_HEADER_LEN) as u64 + u64::from(size) <= file.len() as u64)
}
