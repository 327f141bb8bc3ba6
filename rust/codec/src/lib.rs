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
