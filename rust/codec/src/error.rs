//! Errors and warnings. Every one says where: the chunk (type and id) and the byte offset
//! (binary) or line and column (ASCII), so a user can find the problem in the file.

use crate::model::ChunkType;

/// Where in the input something happened.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Place {
    /// The chunk being read, when there is one.
    pub chunk: Option<(ChunkType, u32)>,
    /// Byte offset from the start of the file.
    pub offset: u64,
    /// 1-based line and column, for ASCII input (0 when binary).
    pub line: u32,
    pub column: u32,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some((kind, id)) = self.chunk {
            write!(f, "chunk {} id {} ", kind.display().trim_end(), id)?;
        }
        if self.line > 0 {
            write!(f, "at line {} column {}", self.line, self.column)
        } else {
            write!(f, "at byte {}", self.offset)
        }
    }
}

/// What kind of problem, stable across the wasm boundary (the UI branches on this, not on text).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// Not a Caligari file at all (the first 15 bytes do not match).
    NotCaligari,
    /// A header we recognise but do not support (big-endian `HL`, unknown flavour letter).
    Unsupported,
    /// The input ends inside a header or a chunk.
    Truncated,
    /// A chunk header that cannot be right (garbage type, size beyond the file).
    BadChunkHeader,
    /// A chunk body that does not match its type's layout.
    BadBody,
    /// A count that the remaining input cannot possibly hold.
    CountTooLarge,
    /// The model cannot be written as asked (e.g. a value that does not fit its field).
    CannotWrite,
}

impl ErrorKind {
    /// A short stable code, for JSON and the wasm face.
    pub fn code(&self) -> &'static str {
        match self {
            ErrorKind::NotCaligari => "not-caligari",
            ErrorKind::Unsupported => "unsupported",
            ErrorKind::Truncated => "truncated",
            ErrorKind::BadChunkHeader => "bad-chunk-header",
            ErrorKind::BadBody => "bad-body",
            ErrorKind::CountTooLarge => "count-too-large",
            ErrorKind::CannotWrite => "cannot-write",
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub kind: ErrorKind,
    pub place: Place,
    /// A sentence for a user, without the place (Display adds it).
    pub message: String,
}

impl Error {
    pub fn new(kind: ErrorKind, place: Place, message: impl Into<String>) -> Error {
        Error { kind, place, message: message.into() }
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.place, self.message)
    }
}

impl std::error::Error for Error {}

/// Something recoverable: the data is kept, but the user should know.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// Stable short code, e.g. `stale-size`, `unknown-chunk`, `orphan-parent`, `dropped-chunk`.
    pub code: &'static str,
    pub place: Place,
    pub message: String,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.place, self.message)
    }
}
