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
    /// 1-based line and column, for ASCII input (0 when binary). Column 0 on a line means the
    /// line as a whole (a chunk's header line, for what concerns the whole chunk).
    pub line: u32,
    pub column: u32,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some((kind, id)) = self.chunk {
            write!(f, "chunk {} id {} ", kind.display().trim_end(), id)?;
        }
        if self.line > 0 && self.column > 0 {
            write!(f, "at line {} column {}", self.line, self.column)
        } else if self.line > 0 {
            write!(f, "at line {}", self.line)
        } else {
            write!(f, "at byte {}", self.offset)
        }
    }
}

/// Why a file cannot be read or a model cannot be written, grouped by cause as image-png groups
/// its errors: the input's format, a limit the input cannot justify, or what a writer refuses.
/// Each cause carries the facts it has (expected and found, a count and the room for it, the
/// field), so that a caller can act on them without reading the sentence.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(untagged)]
pub enum Cause {
    Format(FormatError),
    Limits(LimitsError),
    CannotWrite(WriteError),
}

/// The bytes are not a trueSpace file we can read, or not what their layout says.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum FormatError {
    /// Not a Caligari file at all (the first 15 bytes do not match).
    NotCaligari,
    /// A header we recognise but do not support (big-endian `HL`, an unknown flavour letter):
    /// what the header holds there.
    Unsupported {
        #[serde(skip_serializing_if = "Option::is_none")]
        found: Option<String>,
    },
    /// The input ends inside a header or a chunk: what was being read, how many bytes it needs
    /// and how many are left, where known.
    Truncated {
        #[serde(skip_serializing_if = "Option::is_none")]
        what: Option<String>,
        #[serde(skip_serializing_if = "Option::is_none")]
        needed: Option<u64>,
        #[serde(skip_serializing_if = "Option::is_none")]
        available: Option<u64>,
    },
    /// A chunk header that cannot be right (garbage type, size beyond the file).
    BadChunkHeader,
    /// A chunk body that does not match its type's layout: what the layout wants there and
    /// what the file has, where known.
    BadBody {
        #[serde(skip_serializing_if = "Option::is_none")]
        expected: Option<String>,
        #[serde(skip_serializing_if = "Option::is_none")]
        found: Option<String>,
    },
}

/// A count that the rest of the input cannot possibly hold, refused before anything is
/// allocated for it: `count` items of `what`, each at least `item_bytes` long, where
/// `available` bytes are left (absent when the count is beyond what this machine can address).
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(tag = "kind", rename = "count-too-large")]
pub struct LimitsError {
    pub what: String,
    pub count: u64,
    pub item_bytes: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub available: Option<u64>,
}

/// What a writer refuses to write, and why.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum WriteError {
    /// A value larger than the field it goes into: `field` is `value`, the field holds `max`.
    TooLarge { field: String, value: u64, max: u64 },
    /// Something the flavour, the chunk type or its version cannot hold (a field that version
    /// lacks, a character a name cannot hold, a body under another type, nothing to write).
    Unrepresentable,
}

/// What kind of problem, flat, stable across the wasm boundary: the UI and tests branch on
/// this (or on its [`code`](ErrorKind::code)), not on text. [`Error::kind`] derives it from the
/// cause.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    NotCaligari,
    Unsupported,
    Truncated,
    BadChunkHeader,
    BadBody,
    CountTooLarge,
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

impl Cause {
    /// The group, for JSON: `format`, `limits` or `cannot-write`.
    pub fn name(&self) -> &'static str {
        match self {
            Cause::Format(_) => "format",
            Cause::Limits(_) => "limits",
            Cause::CannotWrite(_) => "cannot-write",
        }
    }

    pub fn kind(&self) -> ErrorKind {
        match self {
            Cause::Format(FormatError::NotCaligari) => ErrorKind::NotCaligari,
            Cause::Format(FormatError::Unsupported { .. }) => ErrorKind::Unsupported,
            Cause::Format(FormatError::Truncated { .. }) => ErrorKind::Truncated,
            Cause::Format(FormatError::BadChunkHeader) => ErrorKind::BadChunkHeader,
            Cause::Format(FormatError::BadBody { .. }) => ErrorKind::BadBody,
            Cause::Limits(_) => ErrorKind::CountTooLarge,
            Cause::CannotWrite(_) => ErrorKind::CannotWrite,
        }
    }
}

impl From<ErrorKind> for Cause {
    /// The cause of that kind with no facts beyond the sentence.
    fn from(kind: ErrorKind) -> Cause {
        match kind {
            ErrorKind::NotCaligari => Cause::Format(FormatError::NotCaligari),
            ErrorKind::Unsupported => Cause::Format(FormatError::Unsupported { found: None }),
            ErrorKind::Truncated => Cause::Format(FormatError::Truncated { what: None, needed: None, available: None }),
            ErrorKind::BadChunkHeader => Cause::Format(FormatError::BadChunkHeader),
            ErrorKind::BadBody => Cause::Format(FormatError::BadBody { expected: None, found: None }),
            ErrorKind::CountTooLarge => {
                Cause::Limits(LimitsError { what: String::new(), count: 0, item_bytes: 0, available: None })
            }
            ErrorKind::CannotWrite => Cause::CannotWrite(WriteError::Unrepresentable),
        }
    }
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub cause: Cause,
    pub place: Place,
    /// A sentence for a user, without the place (Display adds it).
    pub message: String,
}

impl Error {
    /// An error of `kind` that says no more than its sentence; the constructors below carry the
    /// facts where the caller has them.
    pub fn new(kind: ErrorKind, place: Place, message: impl Into<String>) -> Error {
        Error::of(kind.into(), place, message)
    }

    pub fn of(cause: Cause, place: Place, message: impl Into<String>) -> Error {
        Error { cause, place, message: message.into() }
    }

    /// The layout wanted `expected` and the file has `found` (a token, a value).
    pub fn mismatch(place: Place, expected: impl Into<String>, found: impl Into<String>, message: impl Into<String>) -> Error {
        let cause = FormatError::BadBody { expected: Some(expected.into()), found: Some(found.into()) };
        Error::of(Cause::Format(cause), place, message)
    }

    /// The input ends while `what` was being read (needing `needed` bytes where `available` are left).
    pub fn truncated(place: Place, what: impl Into<String>, needed: Option<u64>, available: Option<u64>, message: impl Into<String>) -> Error {
        Error::of(Cause::Format(FormatError::Truncated { what: Some(what.into()), needed, available }), place, message)
    }

    /// A header this reader does not support, holding `found`.
    pub fn unsupported(place: Place, found: impl Into<String>, message: impl Into<String>) -> Error {
        Error::of(Cause::Format(FormatError::Unsupported { found: Some(found.into()) }), place, message)
    }

    /// `count` items of `what`, each at least `item_bytes`, where `available` bytes are left.
    pub fn count(place: Place, what: impl Into<String>, count: u64, item_bytes: u64, available: Option<u64>, message: impl Into<String>) -> Error {
        Error::of(Cause::Limits(LimitsError { what: what.into(), count, item_bytes, available }), place, message)
    }

    /// A writer refuses something the flavour or the chunk's version cannot hold.
    pub fn cannot_write(place: Place, message: impl Into<String>) -> Error {
        Error::of(Cause::CannotWrite(WriteError::Unrepresentable), place, message)
    }

    /// A writer refuses `value` for `field`, which holds at most `max`.
    pub fn too_large(place: Place, field: impl Into<String>, value: u64, max: u64, message: impl Into<String>) -> Error {
        Error::of(Cause::CannotWrite(WriteError::TooLarge { field: field.into(), value, max }), place, message)
    }

    pub fn kind(&self) -> ErrorKind {
        self.cause.kind()
    }

    /// The stable code of [`Error::kind`] (`bad-body`, `count-too-large`...).
    pub fn code(&self) -> &'static str {
        self.kind().code()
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

/// Declares a warning-code enum with each code's variant and stable text written once: the
/// enum, `ALL`, `as_str`, `parse`, [`Code`], `Display` and comparison with the text. The form
/// `pub enum Name wraps Variant(Inner) { .. }` adds a variant holding another crate's code (its
/// text is the inner code's; `ALL` lists only the codes of its own).
#[macro_export]
macro_rules! warning_codes {
    ($(#[$m:meta])* pub enum $name:ident { $($(#[$d:meta])* $v:ident = $t:literal,)* }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name { $($(#[$d])* $v,)* }

        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$v,)*];

            pub fn as_str(&self) -> &'static str {
                match self { $($name::$v => $t,)* }
            }

            /// The code of a stable text, `None` for a text no code has.
            pub fn parse(text: &str) -> Option<$name> {
                match text { $($t => Some($name::$v),)* _ => None }
            }
        }

        $crate::warning_codes!(@common $name);
    };
    ($(#[$m:meta])* pub enum $name:ident wraps $(#[$wd:meta])* $w:ident($inner:ty) { $($(#[$d:meta])* $v:ident = $t:literal,)* }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name { $(#[$wd])* $w($inner), $($(#[$d])* $v,)* }

        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$v,)*];

            pub fn as_str(&self) -> &'static str {
                match self { $name::$w(c) => c.as_str(), $($name::$v => $t,)* }
            }

            /// The code of a stable text (its own first, then the wrapped codes').
            pub fn parse(text: &str) -> Option<$name> {
                match text { $($t => Some($name::$v),)* _ => <$inner>::parse(text).map($name::$w) }
            }
        }

        $crate::warning_codes!(@common $name);
    };
    (@common $name:ident) => {
        impl $crate::Code for $name {
            fn as_str(&self) -> &'static str {
                $name::as_str(self)
            }
        }

        impl ::std::fmt::Display for $name {
            fn fmt(&self, f: &mut ::std::fmt::Formatter<'_>) -> ::std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        /// Tests and callers may compare with the stable text form.
        impl PartialEq<&str> for $name {
            fn eq(&self, other: &&str) -> bool {
                self.as_str() == *other
            }
        }
    };
}

warning_codes! {
    /// What a warning is about, the same for both flavours. Its text form (`stale-size`) is stable:
    /// JSON, the wasm face and the UI use it.
    pub enum WarningCode {
        /// The binary header's padding is not trueSpace's 13 spaces and a newline (kept).
        OddHeader = "odd-header",
        /// The file went through a CR LF conversion (ASCII: read anyway; binary: undone).
        Crlf = "crlf",
        /// A thumbnail read as best it could be (rows missing, sizes disagreeing), or not at all.
        BadThumbnail = "bad-thumbnail",
        /// An ASCII file whose lines end in `\r` alone (classic Mac OS): read as `\n`.
        CrLineBreaks = "cr-line-breaks",
        /// An ASCII file an editor saved as UTF-8 with a byte order mark, or as UTF-16: read as text.
        TextEncoding = "text-encoding",
        /// An ASCII Size field does not point at the next chunk header (hand-edited file).
        StaleSize = "stale-size",
        /// A chunk type we do not know; kept verbatim.
        UnknownChunk = "unknown-chunk",
        /// A known chunk type in a version we do not know; kept verbatim.
        UnknownVersion = "unknown-version",
        /// A known chunk whose body does not match its layout; kept verbatim.
        UndecodedChunk = "undecoded-chunk",
        /// The file ends without an `END ` chunk.
        MissingEnd = "missing-end",
        /// An ASCII file's last line is `END` without a chunk header's fields (`END`, `END X`):
        /// read as the END chunk, and written back as it was.
        LooseEnd = "loose-end",
        /// Bytes after the `END ` chunk (kept and written back).
        TrailingData = "trailing-data",
        /// A binary chunk that reads only in part as its version's layout (bytes after it, a tail
        /// field missing, a section or parameter type we do not know): the fields read are used,
        /// its bytes kept.
        ExtraBytes = "extra-bytes",
        /// A binary file that ends inside a chunk: what comes before is read, the rest kept.
        Truncated = "truncated",
        /// A binary chunk header too damaged to read on from: what comes before is read, the rest kept.
        DamagedHeader = "damaged-header",
        /// A binary chunk whose count of items cannot fit in it (a damaged count, or a hostile
        /// file): kept verbatim, and the rest of the file read.
        ImpossibleCount = "impossible-count",
        /// A binary mesh whose face list damaged bytes broke: the faces that read are used, the
        /// damaged stretch passed over, the chunk's bytes kept.
        DamagedFaces = "damaged-faces",
        /// A parent id that names no earlier chunk that can own children.
        OrphanParent = "orphan-parent",
        /// A chunk the other flavour cannot hold: writing that flavour drops it or fails.
        FlavourBound = "flavour-bound",
        /// A chunk left out of the output because the flavour written cannot hold it.
        DroppedChunk = "dropped-chunk",
        /// A binary Transform's 4th row that is not `0 0 0 1` (binary stores 3 rows).
        TransformRowDropped = "transform-row-dropped",
        /// A field of an irregular ASCII chunk read in spite of the irregularity, or assumed.
        SalvagedField = "salvaged-field",
        /// Text inside an ASCII chunk that is no field of it, passed over (and kept).
        SkippedText = "skipped-text",
        /// A counted ASCII path whose count no longer matches (edited by hand); the rest of the line taken.
        StalePathCount = "stale-path-count",
        /// A salvaged chunk written in the other flavour: its interpreted fields, normalised.
        NormalisedChunk = "normalised-chunk",
    }
}

impl serde::Serialize for WarningCode {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::{Place, WarningCode};
    use crate::model::ChunkType;

    #[test]
    fn a_place_names_the_column_only_when_it_has_one() {
        let chunk = Some((ChunkType(*b"PolH"), 7));
        assert_eq!(Place { chunk, offset: 90, line: 4, column: 3 }.to_string(), "chunk PolH id 7 at line 4 column 3");
        // A warning about the whole chunk points at its header line, not at a column 0.
        assert_eq!(Place { chunk, offset: 90, line: 4, column: 0 }.to_string(), "chunk PolH id 7 at line 4");
        assert_eq!(Place { chunk, offset: 90, line: 0, column: 0 }.to_string(), "chunk PolH id 7 at byte 90");
    }

    #[test]
    fn every_warning_code_parses_back_from_its_text() {
        for code in WarningCode::ALL {
            assert_eq!(WarningCode::parse(code.as_str()), Some(*code));
        }
        assert_eq!(WarningCode::parse("no-such-code"), None);
    }

    #[test]
    fn every_warning_code_has_its_own_text() {
        let mut texts: Vec<_> = WarningCode::ALL.iter().map(WarningCode::as_str).collect();
        texts.sort_unstable();
        texts.dedup();
        assert_eq!(texts.len(), WarningCode::ALL.len());
    }
}
