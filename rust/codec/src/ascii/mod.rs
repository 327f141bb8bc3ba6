//! The ASCII flavour: reader and writer.
//!
//! Chunk boundaries are found by content (a line that parses as a chunk header), since sizes in
//! hand-edited files are stale. Each body is decoded by its type's module; a body that does not
//! decode, or a type or version we do not know, is kept verbatim as [`Raw`] text with a warning.
//!
//! The writer prints what trueSpace prints (`rgb 1,1,1`, `Name Sphere,1`, `color (204, 204, 204)`,
//! `%g` numbers such as `6.90593e-005`, `%f` vertices), so trueSpace's own ASCII files are
//! rewritten byte for byte. A number whose trueSpace form would not read back as the same f32 is
//! printed in its shortest round-trip form (ryu) instead, so binary → ASCII → binary is
//! byte-identical. Other values trueSpace's spelling would lose get a form the reader also accepts:
//!
//! | value                                  | written as                          |
//! |----------------------------------------|-------------------------------------|
//! | NaN with a payload                     | `nan:7fc00001` (the bits)           |
//! | name `Sphere,3` / `NoName`, dupecount 0 | `Name "Sphere,3",0`, `Name "NoName",0` |
//! | name with a line break, leading blank   | quoted with `\n`, `\xNN` escapes    |
//! | ShBx colour that is not k/255          | `color (0.8000001, 1.0, 0.0)`       |
//! | ShBx string with a line break          | `string hex:61 0a 62`               |
//! | unknown ShBx parameter type            | `type17 hex:...`                    |
//! | shader / facet byte trueSpace lacks    | `shader: 0x78`, `facet: 0x78,40`    |
//! | angle stored with faceted / smooth     | `facet: faceted,30`                 |
//! | hole flags other than 0x08             | `Hole verts 4 flags 24`             |
//! | PrTx reserved byte not 0               | `granite: reserved 5`               |
//! | Came / Bone bytes from a binary file   | `BinaryData:01 02 ...`              |
//!
//! Raw chunks from a binary file cannot be written as ASCII: they are dropped, each with a
//! `dropped-chunk` warning.

pub(crate) mod decimal;
pub mod encoding;
pub(crate) mod cursor;
pub(crate) mod fields;
pub(crate) mod node;
pub(crate) mod out;
pub(crate) mod layout;
mod salvage;
mod scan;
pub(crate) mod text;
mod write;

pub use write::write;
pub(crate) use write::{after_end_fits, body, check_chunk, ends_with_end, verbatim};

use crate::error::{Error, ErrorKind, Place, Warning, WarningCode};
use crate::model::*;
use crate::progress::Ticker;
use crate::Decoded;
use crate::chunks::{axes, bitm, bone, came, chan, grou, lght, material, obrq, olay, phan, polh, rsob, shbx, unit};
use cursor::{place_in, Cursor};

pub use crate::chunks::shbx::ascii::default_long_name;

pub(crate) const FILE_HEADER: &[u8; 32] = b"Caligari V00.01ALH             \n";

pub fn read(bytes: &[u8]) -> Result<Decoded, Error> {
    read_ticked(bytes, &mut Ticker::new(&mut |_, _| {}, bytes.len()), Layout::Check, false).map(|(d, _)| d)
}

/// Whether [`read_ticked`] checks the layout of the chunks it reads exactly (see
/// [`layout`]), or leaves that to [`layout::check`] for a file that may never be written back.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Layout {
    Check,
    Defer,
}

/// Reads an ASCII file. With `leave_uvs` (and the layout check deferred, which would compare a
/// mesh without its UVs with its text), big UV lists are left unread: the chunks they are in
/// and where they are come back beside the file.
pub(crate) fn read_ticked(bytes: &[u8], ticker: &mut Ticker, layout: Layout, leave_uvs: bool) -> Result<(Decoded, Vec<(usize, polh::ascii::UnreadUvs)>), Error> {
    let leave_uvs = leave_uvs && layout == Layout::Defer;
    let mut unread_uvs = Vec::new();
    let mut pos = scan::file_header(bytes)?;
    // A text conversion turns every `\n` into `\r\n`, the header's first: typed chunks are then
    // compared with (and written in) that form.
    let crlf = pos >= 2 && bytes[pos - 2] == b'\r';
    let mut sizes_count_cr = None;
    let mut warnings = Vec::new();
    let mut chunks = Vec::new();
    let mut after_end = Vec::new();
    let mut end_line = None;
    let mut before_chunks = Vec::new();
    let mut line: u32 = 2;
    if bytes.windows(2).take(4096).any(|w| w == b"\r\n") {
        warnings.push(warn(WarningCode::Crlf, Place { chunk: None, offset: 0, line: 1, column: 1 }, "the file has CRLF line endings (it went through a text conversion); read anyway"));
    }
    loop {
        // Blank lines between chunks carry nothing.
        while pos < bytes.len() && matches!(bytes[pos], b'\n' | b'\r' | b' ' | b'\t') {
            if bytes[pos] == b'\n' {
                line += 1;
            }
            pos += 1;
        }
        if pos >= bytes.len() {
            let place = Place { chunk: chunks.last().map(|c: &Chunk| (c.header.kind, c.header.id)), offset: pos as u64, line, column: 1 };
            warnings.push(warn(WarningCode::MissingEnd, place, "the file ends without an `END ` chunk; it may be truncated"));
            break;
        }
        let Some(h) = scan::header_line(bytes, pos) else {
            if let Some(line_end) = scan::loose_end(bytes, pos) {
                let text = &bytes[pos..line_end];
                let place = Place { chunk: Some((ChunkType::END, 0)), offset: pos as u64, line, column: 1 };
                let message = format!("the last line reads `{}`, not an END chunk header such as `END V1.00 Id 0 Parent 0 Size 0`; read as the end of the file, and written back as it is", cursor::show(text));
                warnings.push(warn(WarningCode::LooseEnd, place, message));
                end_line = Some(text.to_vec());
                after_end = bytes[line_end..].to_vec();
                let header = ChunkHeader { kind: ChunkType::END, major: 1, minor: 0, id: 0, parent: 0 };
                let span = Span { offset: pos as u64, line, declared_size: 0, len: (line_end - pos) as u64 };
                chunks.push(Chunk::new(header, span, Body::End));
                break;
            }
            let place = place_in(bytes, pos, line, pos, chunks.last().map(|c: &Chunk| (c.header.kind, c.header.id)));
            let end = bytes[pos..].iter().position(|&c| c == b'\n').map_or(bytes.len(), |i| pos + i).min(pos + 60);
            // Text before the first chunk header (only there can a line be no chunk's: later
            // ones belong to the chunk before them) is kept, and the chunks after it read.
            if let Some(first) = scan::next_header(bytes, pos).filter(|_| chunks.is_empty() && before_chunks.is_empty()) {
                let message = format!("`{}` and what follows up to line {} is before the first chunk header and no chunk; kept and written back", cursor::show(&bytes[pos..end]), line + count_newlines(&bytes[pos..first]));
                warnings.push(warn(WarningCode::SkippedText, Place { chunk: None, ..place }, message));
                before_chunks = bytes[pos..first].to_vec();
                line += count_newlines(&bytes[pos..first]);
                pos = first;
                continue;
            }
            return Err(Error::new(
                ErrorKind::BadChunkHeader,
                Place { chunk: None, ..place },
                format!(
                    "expected a chunk header such as `PolH V0.08 Id 1 Parent 0 Size 00000100`, found `{}`",
                    cursor::show(&bytes[pos..end])
                ),
            ));
        };
        let who = Some((h.header.kind, h.header.id));
        let header_place = Place { chunk: who, offset: h.start as u64, line, column: 1 };
        // Blanks before a header were passed over above, as those between chunks are.
        let line_start = bytes[..h.start].iter().rposition(|&c| c == b'\n').map_or(0, |i| i + 1);
        if h.irregular || line_start < h.start {
            let text = &bytes[line_start..h.newline];
            let shown = cursor::show(text.strip_suffix(b"\r").unwrap_or(text).trim_ascii());
            let hd = &h.header;
            warnings.push(warn(WarningCode::SalvagedField, header_place, format!("the chunk header `{shown}` is not as trueSpace writes it (blanks, tabs or case); read as `{} V{}.{:02} Id {} Parent {}`, and written back so", hd.kind.display().trim_end(), hd.major, hd.minor, hd.id, hd.parent)));
        }
        if let Some(field) = h.damaged_size {
            let shown = cursor::show(field.trim_ascii_end());
            warnings.push(warn(WarningCode::StaleSize, header_place, format!("its Size field reads `{shown}`, which is no number (a damaged byte); the chunk runs to the next chunk header, and is written back with the size it has")));
        }

        if h.header.kind == ChunkType::END {
            // From the last digit of `Size        0`: END has no newline of its own, and a `\r`
            // before the next newline belongs to what follows, not to the header.
            let header_text = &bytes[h.start..h.newline.min(bytes.len())];
            let size_end = h.start + header_text.iter().rposition(u8::is_ascii_digit).map_or(header_text.len(), |i| i + 1);
            let rest = &bytes[size_end..];
            if !rest.iter().all(u8::is_ascii_whitespace) {
                warnings.push(warn(WarningCode::TrailingData, header_place, format!("{} bytes follow the `END ` chunk; they are kept and written back", rest.len())));
            }
            after_end = rest.to_vec();
            let span = Span { offset: h.start as u64, line, declared_size: h.declared_size, len: (h.newline - h.start) as u64 };
            chunks.push(Chunk::new(h.header, span, Body::End));
            break;
        }

        let (mut end, mut trusted) = scan::body_end(bytes, &h);
        let body_line = line + 1;
        let mut read = read_body(bytes, &h, end, body_line, ticker, crlf, leave_uvs);
        // A size that lands on a later header may have jumped over one: text kept verbatim must
        // not hold a header line (it would read back as a chunk of its own), so such a body ends
        // at the first header inside it. A typed body could not have read past one.
        if trusted && read.keeps_text() {
            if let Some(inner) = scan::header_inside(bytes, h.body_start, end) {
                end = inner;
                trusted = false;
                read = read_body(bytes, &h, end, body_line, ticker, crlf, leave_uvs);
            }
        }
        if crlf && sizes_count_cr.is_none() && h.declared_size > 0 {
            sizes_count_cr = sizes_count_cr_in(bytes, &h, end);
        }
        // Size -1 means "unknown", which the document allows.
        if !trusted && h.declared_size != -1 && !size_fits_without_cr(bytes, &h, end) {
            warnings.push(warn(
                WarningCode::StaleSize,
                header_place,
                format!("Size says {} but the body runs to the next chunk header ({} bytes); the file was probably edited by hand", h.declared_size, end - h.newline),
            ));
        }
        warnings.extend(read.warnings);
        if let Some(u) = read.unread_uvs {
            unread_uvs.push((chunks.len(), u));
        }
        let (body, original) = (read.body, read.original);
        let span = Span { offset: h.start as u64, line, declared_size: h.declared_size, len: (end - h.start) as u64 };
        chunks.push(Chunk { header: h.header, span, body, original });
        line += count_newlines(&bytes[h.start..end]);
        pos = end;
        ticker.at(pos);
    }
    let line_breaks = if crlf { LineBreaks::Crlf { sizes_count_cr: sizes_count_cr.unwrap_or(false) } } else { LineBreaks::Lf };
    let mut file = File { flavour: Flavour::Ascii, chunks, extras: FileExtras { header_padding: None, before_chunks, after_end, end_line, line_breaks, encoding: TextEncoding::Bytes } };
    // Chunks read exactly against the writer's layout: the same check `check_layout` makes later
    // for a file read with it deferred, so that both give one result.
    if layout == Layout::Check {
        let n = file.chunks.len();
        layout::check(&mut file, bytes, 0..n);
    }
    Ok((Decoded { file, warnings, repaired: None }, unread_uvs))
}

/// Whether this chunk's size counts the `\r`s of its body; `None` when it cannot tell (no `\r`,
/// or a size that fits neither way).
fn sizes_count_cr_in(bytes: &[u8], h: &scan::HeaderLine, end: usize) -> Option<bool> {
    let crs = crate::batches::count_byte(&bytes[h.newline..end], b'\r') as i64;
    let len = (end - h.newline) as i64;
    match () {
        _ if crs == 0 => None,
        _ if len == h.declared_size => Some(true),
        _ if len - crs == h.declared_size => Some(false),
        _ => None,
    }
}

/// One chunk's body as the reader makes it: typed, salvaged field by field (with the original
/// text kept), or kept as text.
struct BodyRead {
    body: Body,
    original: Option<Box<Original>>,
    warnings: Vec<Warning>,
    /// A typed mesh's UV list left unread.
    unread_uvs: Option<polh::ascii::UnreadUvs>,
}

impl BodyRead {
    /// Whether the chunk keeps some of its text verbatim.
    fn keeps_text(&self) -> bool {
        self.original.is_some()
            || matches!(&self.body, Body::Raw(_))
            || matches!(&self.body, Body::Camera(Camera { rest_flavour: Flavour::Ascii, .. }) | Body::Bone(Bone { rest_flavour: Flavour::Ascii, .. }))
    }
}

fn read_body(bytes: &[u8], h: &scan::HeaderLine, end: usize, body_line: u32, ticker: &mut Ticker, crlf: bool, leave_uvs: bool) -> BodyRead {
    let who = Some((h.header.kind, h.header.id));
    let header_place = Place { chunk: who, offset: h.start as u64, line: body_line - 1, column: 1 };
    let mut warnings = Vec::new();
    let mut original = None;
    let mut c = Cursor::new(bytes, h.body_start, end, body_line, who);
    let mut unread = None;
    let assumed = crate::registry::assumed_minor(h.header.kind, h.header.major, h.header.minor);
    // A mesh of an assumed layout keeps its text, and is read whole.
    let leave_uvs = leave_uvs && assumed.is_none();
    let body = match decode(&h.header, &mut c, ticker, leave_uvs.then_some(&mut unread)) {
        Decoded1::Body(mut b) => {
            if crlf {
                lf_rest(&mut b);
            }
            if let Some(minor) = assumed {
                // Read as a version we know: its text goes back as it was, under its own version.
                let (warning, note) = assumed_layout(&h.header, header_place, minor, "read");
                warnings.push(warning);
                original = Some(Box::new(Original { raw: Raw { flavour: Flavour::Ascii, data: bytes[h.body_start.min(end)..end].to_vec() }, normalised: vec![note] }));
            }
            b
        }
        Decoded1::Unknown(code, why) => {
            unread = None;
            warnings.push(warn(code, header_place, why));
            raw(bytes, h.body_start, end)
        }
        Decoded1::Failed(e) => {
            // The salvage reads the whole mesh again, its UVs included.
            unread = None;
            let mut c = Cursor::new(bytes, h.body_start, end, body_line, who);
            match (salvage::read(&h.header, &mut c), assumed) {
                (Some(mut s), _) => {
                    if crlf {
                        lf_rest(&mut s.body);
                    }
                    if let Some(minor) = assumed {
                        let (warning, note) = assumed_layout(&h.header, header_place, minor, "read field by field");
                        warnings.push(warning);
                        s.normalised.insert(0, note);
                    }
                    warnings.extend(s.warnings);
                    original = Some(Box::new(Original { raw: Raw { flavour: Flavour::Ascii, data: bytes[h.body_start.min(end)..end].to_vec() }, normalised: s.normalised }));
                    s.body
                }
                (None, Some(minor)) => {
                    let hd = &h.header;
                    let message = format!(
                        "{} V{}.{:02} is a version this reader does not know, and it does not read as V{}.{minor:02}, the nearest it knows ({}); the chunk is kept as text",
                        hd.kind.display().trim_end(),
                        hd.major,
                        hd.minor,
                        hd.major,
                        e.message
                    );
                    warnings.push(Warning { code: WarningCode::UnknownVersion, place: header_place, message });
                    raw(bytes, h.body_start, end)
                }
                (None, None) => {
                    warnings.push(Warning { code: WarningCode::UndecodedChunk, place: e.place, message: format!("{}; the chunk is kept as text", e.message) });
                    raw(bytes, h.body_start, end)
                }
            }
        }
    };
    BodyRead { body, original, warnings, unread_uvs: unread }
}

/// What is said of a chunk of a version we have no layout for, read (`how`) with the layout of
/// `minor`: its warning, and the note a copy in the other flavour gives.
fn assumed_layout(h: &ChunkHeader, place: Place, minor: u16, how: &str) -> (Warning, String) {
    let message = format!(
        "{} V{}.{:02} is a version this reader does not know; {how} as V{}.{minor:02}, the nearest it knows, and the text kept",
        h.kind.display().trim_end(),
        h.major,
        h.minor,
        h.major
    );
    (warn(WarningCode::UnknownVersion, place, message), format!("read as V{}.{minor:02}, the nearest version we know, and written as V{}.{minor:02}", h.major, h.major))
}

/// In a CRLF file, the text a camera or bone keeps past its prefix is held with `\n` line
/// breaks, as the same chunk of an LF file (the writer puts the `\r`s back).
fn lf_rest(b: &mut Body) {
    if let Body::Camera(Camera { rest, rest_flavour: Flavour::Ascii, .. }) | Body::Bone(Bone { rest, rest_flavour: Flavour::Ascii, .. }) = b {
        if rest.windows(2).any(|w| w == b"\r\n") {
            let mut out = Vec::with_capacity(rest.len());
            let mut i = 0;
            while i < rest.len() {
                if !(rest[i] == b'\r' && rest.get(i + 1) == Some(&b'\n')) {
                    out.push(rest[i]);
                }
                i += 1;
            }
            *rest = out;
        }
    }
}

/// A CRLF conversion makes every size stale by the number of CRs; that is not worth a warning per
/// chunk (the file gets one `crlf` warning).
fn size_fits_without_cr(bytes: &[u8], h: &scan::HeaderLine, end: usize) -> bool {
    let crs = crate::batches::count_byte(&bytes[h.newline..end], b'\r') as i64;
    crs > 0 && (end - h.newline) as i64 - crs == h.declared_size
}

/// Newlines in `b` (this runs over the whole file); big bodies are counted in halves on two
/// threads with the `parallel` feature.
fn count_newlines(b: &[u8]) -> u32 {
    #[cfg(feature = "parallel")]
    if b.len() >= 1 << 20 && rayon::current_num_threads() > 1 {
        let (x, y) = b.split_at(b.len() / 2);
        let (m, n) = rayon::join(|| count_newlines(x), || count_newlines(y));
        return m.wrapping_add(n);
    }
    count_newlines_serial(b)
}

fn count_newlines_serial(b: &[u8]) -> u32 {
    // Wrapping like the line counter it feeds: a file of 4 G lines is absurd, not an error.
    crate::batches::count_byte(b, b'\n') as u32
}

fn raw(bytes: &[u8], start: usize, end: usize) -> Body {
    Body::Raw(Raw { flavour: Flavour::Ascii, data: bytes[start.min(end)..end].to_vec() })
}

fn warn(code: WarningCode, place: Place, message: impl Into<String>) -> Warning {
    Warning { code, place, message: message.into() }
}

// One per chunk, moved once: boxing the body would only add an allocation.
#[allow(clippy::large_enum_variant)]
enum Decoded1 {
    Body(Body),
    Unknown(WarningCode, String),
    Failed(Error),
}

fn decode(h: &ChunkHeader, c: &mut Cursor, ticker: &mut Ticker, unread_uvs: Option<&mut Option<polh::ascii::UnreadUvs>>) -> Decoded1 {
    let Some(kind) = crate::registry::lookup(h.kind) else {
        return Decoded1::Unknown(WarningCode::UnknownChunk, format!("chunk type `{}` is not known; the chunk is kept as text", h.kind.display()));
    };
    if !kind.knows_version(h.major, h.minor) && crate::registry::assumed_minor(h.kind, h.major, h.minor).is_none() {
        return Decoded1::Unknown(
            WarningCode::UnknownVersion,
            format!("{} V{}.{:02} is a version this reader does not know; the chunk is kept as text", h.kind.display().trim_end(), h.major, h.minor),
        );
    }
    let result: Result<Body, Error> = match &h.kind.0 {
        b"Grou" => grou::ascii::read(c).map(Body::Group),
        b"PolH" => polh::ascii::read(c, ticker, unread_uvs).map(Body::PolH),
        b"Mat1" => material::ascii::read(c, false).map(Body::Material),
        b"PrTx" => material::ascii::read(c, true).map(Body::Material),
        b"Unit" => unit::ascii::read(c).map(Body::Unit),
        b"OLay" => olay::ascii::read(c).map(Body::Layer),
        b"ObRQ" => obrq::ascii::read(c).map(Body::RadiosityQuality),
        b"Axes" => axes::ascii::read(c).map(Body::Axes),
        b"ShBx" => shbx::ascii::read(c).map(Body::ShaderBox),
        b"BitM" => bitm::ascii::read(c).map(Body::Thumbnail),
        b"Chan" => chan::ascii::read(c).map(Body::Channel),
        b"PhAn" => phan::ascii::read(c).map(Body::Physics),
        b"RSOb" => rsob::ascii::read(c).map(Body::Stream),
        b"Lght" => lght::ascii::read(c).map(Body::Light),
        b"Came" => came::ascii::read(c).map(Body::Camera),
        b"Bone" => bone::ascii::read(c).map(Body::Bone),
        // `END ` is handled by the walk; a registry entry without an ASCII layout is kept.
        _ => return Decoded1::Unknown(WarningCode::UnknownVersion, format!("{} has no ASCII layout here; the chunk is kept as text", h.kind.display().trim_end())),
    };
    match result {
        Err(e) => Decoded1::Failed(e),
        Ok(body) => {
            if c.at_end() {
                Decoded1::Body(body)
            } else {
                Decoded1::Failed(c.expected("the end of the chunk"))
            }
        }
    }
}

/// The bytes of an ASCII file whose lines end in `\r` alone, as classic Mac OS's text
/// conversion leaves them, with each `\r` made `\n`; `None` for any other file. Told by the
/// header's line break (byte 31) and by no `\n` anywhere: then every `\r` was one, and turning
/// them back gives the file byte for byte.
pub fn cr_only(bytes: &[u8]) -> Option<Vec<u8>> {
    if bytes.get(31) != Some(&b'\r') || bytes.get(32) == Some(&b'\n') || bytes.contains(&b'\n') {
        return None;
    }
    Some(bytes.iter().map(|&b| if b == b'\r' { b'\n' } else { b }).collect())
}

pub fn cr_only_warning() -> Warning {
    warn(WarningCode::CrLineBreaks, Place { chunk: None, offset: 31, line: 1, column: 32 }, "the file's lines end in CR alone (a classic Mac OS text conversion); read as line breaks, and written back as they were")
}

/// For the `ascii_fields` fuzz target and its regression tests: runs every field reader (numbers,
/// comma lists, counts, names, quoted text, hex lines, counted paths, corners, face lines) over
/// `data` until the text is used up. It only has to return; and wherever it stands, the
/// plain-decimal shortcut must read what fast-float reads.
#[doc(hidden)]
pub fn fields_fuzz(data: &[u8]) {
    let mut c = Cursor::new(data, 0, data.len(), 1, None);
    while !c.at_end() {
        let round = c.pos;
        assert!(decimal::agrees_with_fast_float(c.bytes()), "the plain-decimal shortcut and fast-float differ at byte {round}");
        for step in 0..9 {
            let _ = match step {
                0 => c.int().map(drop),
                1 => c.f32().map(drop),
                2 => c.f32_list::<3>().map(drop),
                3 => c.count("fuzz", 1).map(drop),
                4 => c.hex_line().map(drop),
                5 => material::ascii::path_fuzz(&mut c).map(drop),
                6 => {
                    c.corner();
                    Ok(())
                }
                7 => {
                    c.face_line();
                    Ok(())
                }
                _ => {
                    let line = c.rest_of_line();
                    let _ = node::parse_name(line);
                    let _ = text::parse_quoted(line);
                    let _ = text::read_field(line);
                    Ok(())
                }
            };
        }
        if c.pos == round {
            // Nothing took a byte in a whole round: move on by one.
            c.pos += 1;
        }
    }
}
