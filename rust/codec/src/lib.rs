//! cobweb-codec: reads and writes Caligari trueSpace `.cob` / `.scn` files, ASCII and binary,
//! without losing anything. It knows nothing of glTF or the web.
//!
//! ```no_run
//! let bytes = std::fs::read("dwarf.cob").unwrap();
//! let decoded = cobweb_codec::read(&bytes).unwrap();
//! for w in &decoded.warnings { eprintln!("warning: {w}"); }
//! let ascii = cobweb_codec::write(&decoded.file, cobweb_codec::Flavour::Ascii).unwrap();
//! std::fs::write("dwarf_ascii.cob", &ascii.bytes).unwrap();
//! ```

pub mod error;
pub mod model;
pub mod sample;

pub use error::{Error, ErrorKind, Place, Warning};
pub use model::*;

/// A file read from bytes, with what the reader noticed on the way.
#[derive(Clone, Debug)]
pub struct Decoded {
    pub file: File,
    pub warnings: Vec<Warning>,
}

/// Bytes written from a model, with what could not be written (dropped chunks).
#[derive(Clone, Debug)]
pub struct Written {
    pub bytes: Vec<u8>,
    pub warnings: Vec<Warning>,
}

pub mod ascii;
pub mod binary;

/// The 32-byte header every Caligari file starts with.
pub const HEADER_LEN: usize = 32;

/// Reads a file of either flavour, told apart by its header.
pub fn read(bytes: &[u8]) -> Result<Decoded, Error> {
    match bytes.get(15) {
        Some(b'A') => ascii::read(bytes),
        _ => binary::read(bytes),
    }
}

/// Writes a model in the flavour asked for. Raw chunks of the other flavour cannot be
/// converted: they are dropped, each with a `dropped-chunk` warning naming its type and id.
pub fn write(file: &File, flavour: Flavour) -> Result<Written, Error> {
    match flavour {
        Flavour::Ascii => ascii::write(file),
        Flavour::Binary => binary::write(file),
    }
}
