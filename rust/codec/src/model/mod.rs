//! The typed model of a trueSpace file: what both readers produce and both writers consume.
//!
//! Every field that either flavour stores is kept here, so that binary → model → binary is
//! byte-identical and binary → ASCII → binary loses nothing. Chunks we cannot interpret are kept
//! as [`Raw`] bodies in the flavour they came in.

pub use crate::chunks::material::{
    BumpMap, EnvironmentMap, Facet, Granite, Marble, Material, Procedural, Rgba, Shader, ShaderBox, ShaderParam, ShaderRecord, ShaderValue, TextureMap, Wood,
};
pub use crate::chunks::chan::{Channel, ChannelKind, Key};
pub use crate::chunks::phan::{Physics, PhysicsKind, PhysicsValue, PHYSICS_V07_LAYOUT};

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
    /// Everything after the `END ` chunk: binary bytes after its 20-byte header, or the ASCII
    /// text after `Size        0` (a final newline an editor added, say).
    #[serde(serialize_with = "serde_text::byte_count")]
    pub after_end: Vec<u8>,
    /// How an ASCII file ends its lines, so that the ASCII writer ends them the same way.
    pub line_breaks: LineBreaks,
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
    /// The body text from the header line's newline up to the next chunk header.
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

#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Group {
    pub node: NodePrefix,
}

/// One entry of a PolH face list: a face or a hole belonging to the face before it.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaceEntry {
    /// Binary flags byte (0x08 = hole, 0x10 = backcull). For holes the hole bit is set.
    pub flags: u8,
    /// Material index (`mat#` of a child material). Holes store none; kept 0 for them.
    pub material: u16,
    /// Range into [`PolyMesh::corners`].
    pub first_corner: u32,
    pub corner_count: u16,
}

impl FaceEntry {
    pub const HOLE: u8 = 0x08;
    pub const BACKCULL: u8 = 0x10;
    pub fn is_hole(&self) -> bool {
        self.flags & Self::HOLE != 0
    }
}

/// A face corner: an index into the vertex list and one into the UV list (signed on disk).
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Corner {
    pub vertex: i32,
    pub uv: i32,
}

/// `PolH`: a polygon mesh, V0.02 to V0.08.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct PolyMesh {
    pub node: NodePrefix,
    /// Object-local positions ("World Vertices" in the file, despite the name).
    pub vertices: Vec<Vec3>,
    pub uvs: Vec<Vec2>,
    /// Faces and holes in file order; a hole belongs to the nearest face before it.
    pub faces: Vec<FaceEntry>,
    /// All corners of all faces and holes, flattened.
    pub corners: Vec<Corner>,
    /// V0.05 and later.
    pub draw_flags: Option<u32>,
    /// V0.06 and V0.07 only.
    pub radiosity_quality: Option<i16>,
}

impl PolyMesh {
    /// The face an entry of [`PolyMesh::faces`] belongs to: itself for a face, the nearest face
    /// before it for a hole (`None` for a hole with no face before it).
    pub fn outline_of(&self, entry: usize) -> Option<usize> {
        self.faces.get(..=entry)?.iter().rposition(|f| !f.is_hole())
    }

    /// The corners of one face or hole (empty if its range is out of bounds).
    pub fn corners_of(&self, face: &FaceEntry) -> &[Corner] {
        let start = face.first_corner as usize;
        self.corners.get(start..start + face.corner_count as usize).unwrap_or(&[])
    }
}

/// `Unit` V0.01: the unit the file's coordinates are in.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    pub units: i16,
}

/// `OLay` V0.01.
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layer {
    pub layer_index: i16,
    pub show_notebook: i16,
    pub object_mode_off: i16,
}

/// `ObRQ` V0.01: object radiosity settings (8 bytes in binary).
#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq)]
pub struct RadiosityQuality {
    pub quality: i16,
    pub max_area: i16,
    pub min_area: i16,
    pub mesh_accuracy: i16,
}

/// `BitM` V0.01: the file's thumbnail (a zlib-compressed BITMAPINFOHEADER image).
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Thumbnail {
    /// The BITMAPINFOHEADER bytes (usually 40).
    #[serde(serialize_with = "serde_text::hex")]
    pub header: Vec<u8>,
    /// Size of the unpacked pixel buffer as declared.
    pub raw_size: u32,
    /// The zlib stream, kept as written so it round-trips byte for byte.
    #[serde(serialize_with = "serde_text::byte_count")]
    pub zipped: Vec<u8>,
}

/// `RSOb` V0.01: trueSpace 7's opaque object stream.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Stream {
    pub version: u32,
    #[serde(serialize_with = "serde_text::byte_count")]
    pub data: Vec<u8>,
}

#[derive(serde::Serialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    Infinite,
    Local,
    Spot,
    Other(i16),
}

/// `Lght`: a light (layout from another public reader; no real sample known).
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Light {
    pub node: NodePrefix,
    pub kind: LightKind,
    pub shadows: i16,
    pub shadow_type: Option<i16>,
    pub shadow_resolution: Option<i16>,
    pub shadow_sharpness: Option<i16>,
    pub color: Vec3,
    pub angle: f32,
    pub hotspot: f32,
    pub falloff: i16,
}

/// `Came`: a camera. Only the node prefix is known; the rest is kept verbatim.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Camera {
    pub node: NodePrefix,
    /// Bytes (binary) or text (ASCII) after the prefix, in `rest_flavour`.
    #[serde(serialize_with = "serde_text::byte_count")]
    pub rest: Vec<u8>,
    pub rest_flavour: Flavour,
}

/// `Bone`: a skeleton bone. Only the node prefix is known; the rest is kept verbatim.
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Bone {
    pub node: NodePrefix,
    #[serde(serialize_with = "serde_text::byte_count")]
    pub rest: Vec<u8>,
    pub rest_flavour: Flavour,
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
