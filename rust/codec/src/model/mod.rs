//! The typed model of a trueSpace file: what both readers produce and both writers consume.
//!
//! Every field that either flavour stores is kept here, so that binary → model → binary is
//! byte-identical and binary → ASCII → binary loses nothing. Chunks we cannot interpret are kept
//! as [`Raw`] bodies in the flavour they came in.

// Each interpreted kind's model lives with its readers and writers in `chunks`; these are its
// public names.
pub use crate::chunks::bitm::Thumbnail;
pub use crate::chunks::bone::Bone;
pub use crate::chunks::came::Camera;
pub use crate::chunks::chan::{Channel, ChannelKind, Key};
pub use crate::chunks::grou::Group;
pub use crate::chunks::lght::{Light, LightKind};
pub use crate::chunks::material::{BumpMap, EnvironmentMap, Facet, Granite, Marble, Material, Procedural, Rgba, Shader, TextureMap, Wood};
pub use crate::chunks::obrq::RadiosityQuality;
pub use crate::chunks::olay::Layer;
pub use crate::chunks::phan::{Physics, PhysicsKind, PhysicsValue, PHYSICS_V07_LAYOUT};
pub use crate::chunks::polh::{Corner, FaceEntry, PolyMesh};
pub use crate::chunks::rsob::Stream;
pub use crate::chunks::shbx::{ShaderBox, ShaderParam, ShaderRecord, ShaderValue};
pub use crate::chunks::unit::Unit;

/// The two encodings of the same container.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[serde(rename_all = "lowercase")]
pub enum Flavour {
    Ascii,
    Binary,
}

/// A whole `.cob` or `.scn` file.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct File {
    /// The flavour the file was read in (writers take the flavour as an argument).
    pub flavour: Flavour,
    /// Chunks in file order; the last one is normally `END `.
    pub chunks: Vec<Chunk>,
    /// What the file holds outside its chunks, written back as it was.
    pub extras: FileExtras,
}

/// Bytes a file holds outside header fields and chunks. trueSpace writes none; a damaged or
/// hand-edited file may, and nothing the user gave is dropped.
#[derive(serde::Serialize, Clone, Debug, PartialEq, Eq, Default)]
pub struct FileExtras {
    /// Bytes 18..32 of a binary header when they are not trueSpace's 13 spaces and newline.
    #[serde(serialize_with = "serde_text::byte_count_opt")]
    pub header_padding: Option<Vec<u8>>,
    /// ASCII text between the file header and the first chunk header (a note typed there, a
    /// first chunk whose header line was lost): kept and written back in its place.
    #[serde(serialize_with = "serde_text::byte_count")]
    pub before_chunks: Vec<u8>,
    /// Everything after the `END ` chunk: binary bytes after its 20-byte header, or the ASCII
    /// text after `Size        0` (a final newline an editor added, say). In a binary file cut
    /// short or damaged past reading on (no `END `), the bytes from where reading stopped.
    #[serde(serialize_with = "serde_text::byte_count")]
    pub after_end: Vec<u8>,
    /// An ASCII file's last line when it ends the file without being an END chunk header
    /// (`END`, `END X`: written by hand or by a program of its own), written back in its place.
    #[serde(serialize_with = "serde_text::byte_count_opt")]
    pub end_line: Option<Vec<u8>>,
    /// How an ASCII file ends its lines, so that the ASCII writer ends them the same way.
    pub line_breaks: LineBreaks,
    /// The text encoding an editor saved an ASCII file in, so that the ASCII writer uses it too.
    pub encoding: TextEncoding,
}

/// An ASCII file's encoding: trueSpace writes one byte per character; an editor may have saved
/// it as UTF-8 with a byte order mark, or as UTF-16.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum TextEncoding {
    #[default]
    Bytes,
    Utf8Bom,
    Utf16 {
        big_endian: bool,
        /// The text held characters past U+00FF, so the model holds it as UTF-8.
        utf8: bool,
    },
}

/// An ASCII file's line endings: trueSpace writes `\n`; a text conversion makes them `\r\n`,
/// usually leaving the sizes counting one byte per line break (as before the conversion).
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum LineBreaks {
    #[default]
    Lf,
    Crlf {
        /// The chunk sizes count the `\r`s (a program that writes CRLF itself, not a conversion).
        sizes_count_cr: bool,
    },
    /// `\r` alone (classic Mac OS's text conversion): read as `\n`, and written back as `\r`.
    Cr,
}

/// A four-character chunk type such as `PolH`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ChunkType(pub [u8; 4]);

impl ChunkType {
    pub const END: ChunkType = ChunkType(*b"END ");
    pub const GROU: ChunkType = ChunkType(*b"Grou");
    pub const POLH: ChunkType = ChunkType(*b"PolH");
    pub const MAT1: ChunkType = ChunkType(*b"Mat1");
    pub const PRTX: ChunkType = ChunkType(*b"PrTx");
    pub const UNIT: ChunkType = ChunkType(*b"Unit");
    pub const OLAY: ChunkType = ChunkType(*b"OLay");
    pub const OBRQ: ChunkType = ChunkType(*b"ObRQ");
    pub const AXES: ChunkType = ChunkType(*b"Axes");
    pub const SHBX: ChunkType = ChunkType(*b"ShBx");
    pub const BITM: ChunkType = ChunkType(*b"BitM");
    pub const CHAN: ChunkType = ChunkType(*b"Chan");
    pub const PHAN: ChunkType = ChunkType(*b"PhAn");
    pub const RSOB: ChunkType = ChunkType(*b"RSOb");
    pub const LGHT: ChunkType = ChunkType(*b"Lght");
    pub const CAME: ChunkType = ChunkType(*b"Came");
    pub const BONE: ChunkType = ChunkType(*b"Bone");

    /// The type as text, with non-printable bytes escaped (`\x00`), for messages and JSON.
    pub fn display(&self) -> String {
        self.0.iter().flat_map(|b| std::ascii::escape_default(*b)).map(char::from).collect()
    }
}

impl serde::Serialize for ChunkType {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.display())
    }
}

impl std::fmt::Debug for ChunkType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ChunkType({:?})", self.display())
    }
}

impl std::fmt::Display for ChunkType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.display())
    }
}

/// The header fields common to both flavours.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChunkHeader {
    pub kind: ChunkType,
    pub major: u16,
    pub minor: u16,
    pub id: u32,
    pub parent: u32,
}

/// Where a chunk was found in its source file. Not part of the model's equality: a model read
/// from ASCII equals the same model read from binary.
#[derive(serde::Serialize, Clone, Copy, Debug, Default)]
pub struct Span {
    /// Byte offset of the chunk header in the file.
    pub offset: u64,
    /// 1-based line of the header (ASCII only; 0 for binary).
    pub line: u32,
    /// The size field as written in the file (binary: body bytes, may be -1; ASCII: as written,
    /// possibly stale). The binary writer writes -1 again for a chunk that has -1 here, when the
    /// body's layout says where it ends; otherwise it writes the real size.
    pub declared_size: i64,
    /// Bytes the chunk occupies in the file, header included.
    pub len: u64,
}

impl PartialEq for Span {
    fn eq(&self, _: &Span) -> bool {
        true
    }
}

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Chunk {
    pub header: ChunkHeader,
    pub span: Span,
    pub body: Body,
    /// Set when the typed read of an ASCII chunk met something irregular (a stale count, a wrapped
    /// hex dump, an unquoted string, a line it did not expect), or read a text laid out otherwise
    /// than the ASCII writer lays it out (extra blanks, a wrapped line): `body` holds every field
    /// that could be read, and this the chunk's text, which the ASCII writer writes back instead
    /// of `body`.
    #[serde(skip)]
    pub original: Option<Box<Original>>,
}

/// A salvaged chunk's text as it was in the file, and what a typed rewrite of it normalises.
#[derive(Clone, Debug, PartialEq)]
pub struct Original {
    /// The body text from the header line's newline up to the next chunk header; or, for a
    /// binary chunk typed from bytes its layout does not account for (cut by the file's end,
    /// read past a damaged size, bytes after its fields), all its bytes, header included.
    pub raw: Raw,
    /// What the typed body holds differently from the text (one phrase each, with its line), for
    /// the warning a conversion to the other flavour gives.
    pub normalised: Vec<String>,
}

impl Chunk {
    /// A chunk read exactly as its type's layout says (nothing salvaged).
    pub fn new(header: ChunkHeader, span: Span, body: Body) -> Chunk {
        Chunk { header, span, body, original: None }
    }
}

/// The decoded body of a chunk, one variant per chunk type we understand.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub enum Body {
    End,
    Group(Group),
    PolH(PolyMesh),
    /// `Mat1`, and `PrTx` (which only differs by carrying a procedural texture).
    Material(Material),
    Unit(Unit),
    Layer(Layer),
    RadiosityQuality(RadiosityQuality),
    Axes(LocalAxes),
    ShaderBox(ShaderBox),
    Thumbnail(Thumbnail),
    Channel(Channel),
    Physics(Physics),
    Stream(Stream),
    Light(Light),
    Camera(Camera),
    Bone(Bone),
    /// A chunk we do not interpret (unknown type, or a version we do not know), kept verbatim.
    Raw(Raw),
}

/// An uninterpreted chunk body, exactly as it was in the file.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Raw {
    /// The flavour `data` is in; it can only be written back in that flavour.
    pub flavour: Flavour,
    /// Binary: the body bytes. ASCII: the text after the header line's newline up to the next
    /// chunk header.
    #[serde(serialize_with = "serde_text::byte_count")]
    pub data: Vec<u8>,
}

/// `Name` record: a name and its dupecount (`Sphere,1`).
#[derive(serde::Serialize, Clone, Debug, PartialEq, Eq, Default)]
pub struct Name {
    /// One char per stored byte (the file's bytes read as Latin-1), so that any name, whatever
    /// code page wrote it, is written back byte for byte.
    pub text: String,
    pub dupecount: i16,
}

impl Name {
    /// The name as a person reads it: up to its first NUL (a C writer that saved its whole
    /// fixed buffer leaves leftovers after it, which `text` keeps), its bytes read as UTF-8 when
    /// they form it (an editor's UTF-8 save) and one char per byte otherwise.
    pub fn readable(&self) -> String {
        let stored = self.text.split('\0').next().unwrap_or_default();
        let bytes: Vec<u8> = stored.chars().map(|c| u8::try_from(c).unwrap_or(b'?')).collect();
        serde_text::to_text(&bytes)
    }
}

pub type Vec2 = [f32; 2];
pub type Vec3 = [f32; 3];

/// Local axes record: centre and the three axis directions, in world coordinates.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct LocalAxes {
    pub center: Vec3,
    pub x: Vec3,
    pub y: Vec3,
    pub z: Vec3,
}

/// Object-to-world matrix, row-major, 4 rows (binary stores only the first 3; the 4th is
/// `[0,0,0,1]` there).
pub type Transform = [[f32; 4]; 4];

/// The prefix shared by Grou, PolH, Lght, Came and Bone.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct NodePrefix {
    pub name: Name,
    pub axes: LocalAxes,
    pub transform: Transform,
}

/// How byte strings appear in JSON: paths and names as text, opaque blobs by their length.
pub mod serde_text {
    use serde::Serializer;

    /// Bytes as text: UTF-8 when they are valid UTF-8, else Latin-1 (one char per byte), so a
    /// Windows path in any code page still reads as a path.
    pub fn to_text(bytes: &[u8]) -> String {
        match std::str::from_utf8(bytes) {
            Ok(s) => s.to_owned(),
            Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
        }
    }

    pub fn lossy<S: Serializer>(bytes: &[u8], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&to_text(bytes))
    }

    pub fn lossy_opt<S: Serializer>(bytes: &Option<Vec<u8>>, s: S) -> Result<S::Ok, S::Error> {
        match bytes {
            Some(b) => s.serialize_some(&to_text(b)),
            None => s.serialize_none(),
        }
    }

    /// Opaque data (zlib streams, raw bodies) would swamp a JSON view: give its size instead.
    pub fn byte_count<S: Serializer>(bytes: &[u8], s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u64(bytes.len() as u64)
    }

    #[allow(clippy::ref_option)]
    pub fn byte_count_opt<S: Serializer>(bytes: &Option<Vec<u8>>, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u64(bytes.as_ref().map_or(0, |b| b.len()) as u64)
    }

    pub fn hex<S: Serializer>(bytes: &[u8], s: S) -> Result<S::Ok, S::Error> {
        use std::fmt::Write;
        let mut out = String::with_capacity(bytes.len() * 3);
        for (i, b) in bytes.iter().enumerate() {
            if i > 0 {
                out.push(' ');
            }
            let _ = write!(out, "{b:02x}");
        }
        s.serialize_str(&out)
    }
}
