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

/// Something recoverable: the data is kept, but the user should know. `C` is the code's type:
/// the codec's [`WarningCode`]; the glTF converter has codes of its own.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning<C = WarningCode> {
    pub code: C,
    pub place: Place,
    pub message: String,
}

/// A warning code with a stable text form, for JSON and the wasm face.
pub trait Code: Copy + std::fmt::Debug + Eq {
    fn as_str(&self) -> &'static str;
}

/// The text form itself, for lists that hold warnings of several crates.
impl Code for &'static str {
    fn as_str(&self) -> &'static str {
        self
    }
}

impl<C: Code> Warning<C> {
    pub fn new(code: C, place: Place, message: impl Into<String>) -> Warning<C> {
        Warning { code, place, message: message.into() }
    }

    /// The same warning with its code as text, to sit in one list with other crates' warnings.
    pub fn erased(self) -> Warning<&'static str> {
        Warning { code: self.code.as_str(), place: self.place, message: self.message }
    }
}

impl<C> std::fmt::Display for Warning<C> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.place, self.message)
    }
}

/// What a warning is about, the same for both flavours. Its text form (`stale-size`) is stable:
/// JSON, the wasm face and the UI use it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum WarningCode {
    /// The binary header's padding is not trueSpace's 13 spaces and a newline (kept).
    OddHeader,
    /// The file went through a CR LF conversion (ASCII; read anyway).
    Crlf,
    /// An ASCII Size field does not point at the next chunk header (hand-edited file).
    StaleSize,
    /// A chunk type we do not know; kept verbatim.
    UnknownChunk,
    /// A known chunk type in a version we do not know; kept verbatim.
    UnknownVersion,
    /// A known chunk whose body does not match its layout; kept verbatim.
    UndecodedChunk,
    /// The file ends without an `END ` chunk.
    MissingEnd,
    /// Bytes after the `END ` chunk (kept and written back).
    TrailingData,
    /// A parent id that names no earlier chunk that can own children.
    OrphanParent,
    /// A chunk the other flavour cannot hold: writing that flavour drops it or fails.
    FlavourBound,
    /// A chunk left out of the output because the flavour written cannot hold it.
    DroppedChunk,
    /// A binary Transform's 4th row that is not `0 0 0 1` (binary stores 3 rows).
    TransformRowDropped,
    /// A field of an irregular ASCII chunk read in spite of the irregularity, or assumed.
    SalvagedField,
    /// Text inside an ASCII chunk that is no field of it, passed over (and kept).
    SkippedText,
    /// A counted ASCII path whose count no longer matches (edited by hand); the rest of the line taken.
    StalePathCount,
    /// A salvaged chunk written in the other flavour: its interpreted fields, normalised.
    NormalisedChunk,
}

impl Code for WarningCode {
    fn as_str(&self) -> &'static str {
        WarningCode::as_str(self)
    }
}

impl WarningCode {
    pub const ALL: [WarningCode; 16] = [
        WarningCode::OddHeader,
        WarningCode::Crlf,
        WarningCode::StaleSize,
        WarningCode::UnknownChunk,
        WarningCode::UnknownVersion,
        WarningCode::UndecodedChunk,
        WarningCode::MissingEnd,
        WarningCode::TrailingData,
        WarningCode::OrphanParent,
        WarningCode::FlavourBound,
        WarningCode::DroppedChunk,
        WarningCode::TransformRowDropped,
        WarningCode::SalvagedField,
        WarningCode::SkippedText,
        WarningCode::StalePathCount,
        WarningCode::NormalisedChunk,
    ];

    pub fn as_str(&self) -> &'static str {
        match self {
            WarningCode::OddHeader => "odd-header",
            WarningCode::Crlf => "crlf",
            WarningCode::StaleSize => "stale-size",
            WarningCode::UnknownChunk => "unknown-chunk",
            WarningCode::UnknownVersion => "unknown-version",
            WarningCode::UndecodedChunk => "undecoded-chunk",
            WarningCode::MissingEnd => "missing-end",
            WarningCode::TrailingData => "trailing-data",
            WarningCode::OrphanParent => "orphan-parent",
            WarningCode::FlavourBound => "flavour-bound",
            WarningCode::DroppedChunk => "dropped-chunk",
            WarningCode::TransformRowDropped => "transform-row-dropped",
            WarningCode::SalvagedField => "salvaged-field",
            WarningCode::SkippedText => "skipped-text",
            WarningCode::StalePathCount => "stale-path-count",
            WarningCode::NormalisedChunk => "normalised-chunk",
        }
    }
}

impl std::fmt::Display for WarningCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl serde::Serialize for WarningCode {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

/// Tests and callers may compare with the stable text form.
impl PartialEq<&str> for WarningCode {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

#[cfg(test)]
mod tests {
    use super::WarningCode;

    #[test]
    fn every_warning_code_has_its_own_text() {
        let mut texts: Vec<_> = WarningCode::ALL.iter().map(WarningCode::as_str).collect();
        texts.sort_unstable();
        texts.dedup();
        assert_eq!(texts.len(), WarningCode::ALL.len());
    }
}
