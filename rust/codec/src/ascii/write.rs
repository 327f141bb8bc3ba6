//! The ASCII writer: each chunk's header line and body as trueSpace prints them (see the
//! module above for the forms), text kept from the file written back as it came.

use super::out::Out;
use super::{encoding, layout, node, scan, warn, FILE_HEADER};
use crate::chunks::{axes, bitm, bone, came, chan, grou, lght, material, obrq, olay, phan, polh, rsob, shbx, unit};
use crate::error::{Error, Place, WarningCode};
use crate::model::*;
use crate::Written;

pub fn write(file: &File) -> Result<Written, Error> {
    let mut written = write_lines(file)?;
    if file.extras.line_breaks == LineBreaks::Cr {
        // The reader made every `\r` a `\n` and the file had no `\n`: this is the way back.
        for b in &mut written.bytes {
            if *b == b'\n' {
                *b = b'\r';
            }
        }
    }
    if file.extras.encoding != TextEncoding::Bytes {
        written.bytes = encoding::redo(std::mem::take(&mut written.bytes), file.extras.encoding);
    }
    Ok(written)
}

fn write_lines(file: &File) -> Result<Written, Error> {
    let (crlf, sizes_count_cr) = match file.extras.line_breaks {
        LineBreaks::Lf | LineBreaks::Cr => (false, false),
        LineBreaks::Crlf { sizes_count_cr } => (true, sizes_count_cr),
    };
    let nl: &[u8] = if crlf { b"\r\n" } else { b"\n" };
    let mut bytes = FILE_HEADER[..31].to_vec();
    bytes.extend_from_slice(nl);
    bytes.extend_from_slice(&file.extras.before_chunks);
    let mut warnings = Vec::new();
    let n = file.chunks.len();
    for (i, chunk) in file.chunks.iter().enumerate() {
        let h = &chunk.header;
        let place = Place { chunk: Some((h.kind, h.id)), ..Place::default() };
        // An END of a version we do not know still ends the file (its binary bytes, if any, are
        // what the reader said ASCII cannot hold).
        if matches!(chunk.body, Body::End) || (h.kind == ChunkType::END && matches!(&chunk.body, Body::Raw(r) if r.flavour != Flavour::Ascii)) {
            if let Some(line) = file.extras.end_line.as_ref().filter(|_| i + 1 == n) {
                bytes.extend_from_slice(line);
                continue;
            }
            push_header(&mut bytes, h);
            bytes.extend_from_slice(format!("{:>8}", 0).as_bytes());
            if i + 1 < n {
                bytes.push(b'\n');
            }
            continue;
        }
        if let Body::Raw(r) = &chunk.body {
            if r.flavour != Flavour::Ascii {
                warnings.push(warn(
                    WarningCode::DroppedChunk,
                    place,
                    format!("chunk {} id {} came from a binary file and is not understood, so it cannot be written as ASCII; it was left out", h.kind.display().trim_end(), h.id),
                ));
                continue;
            }
        }
        if let Some(original) = chunk.original.as_ref().filter(|o| o.raw.flavour != Flavour::Ascii) {
            let message = format!("{} id {} was {}", h.kind.display().trim_end(), h.id, original.normalised.join("; "));
            warnings.push(warn(WarningCode::NormalisedChunk, place, message));
        }
        let mut o = Out::default();
        let res = match &chunk.original {
            // A salvaged chunk's text is what the user gave: it goes back as it was.
            Some(original) if original.raw.flavour == Flavour::Ascii => verbatim(&mut o, &original.raw.data),
            _ => body(&mut o, &chunk.body).map(|()| {
                if crlf && !matches!(chunk.body, Body::Raw(_)) {
                    o.buf = layout::to_crlf(std::mem::take(&mut o.buf));
                }
            }),
        };
        if let Err(why) = res {
            return Err(Error::cannot_write(place, why));
        }
        // The next header must start a line.
        if i + 1 < n && o.buf.last().is_some_and(|&c| c != b'\n') {
            o.buf.extend_from_slice(nl);
        }
        // A text conversion left the sizes counting one byte per line break.
        let crs = if crlf && !sizes_count_cr { bytecount::count(&o.buf, b'\r') } else { 0 };
        let mut size = (o.buf.len() + 1 - crs) as i64;
        // Text kept as it was keeps the size it was given, stale or not: the chunk goes back as
        // the user had it (the reader finds its end by content all the same).
        if chunk.original.as_ref().is_some_and(|o| o.raw.flavour == Flavour::Ascii) && (0..100_000_000).contains(&chunk.span.declared_size) && i + 1 < n {
            size = chunk.span.declared_size;
        }
        // Fields written (not text kept) of a version read with an assumed layout go under that
        // layout's version.
        let verbatim_text = chunk.original.as_ref().is_some_and(|o| o.raw.flavour == Flavour::Ascii) || matches!(chunk.body, Body::Raw(_));
        push_header(&mut bytes, &if verbatim_text { *h } else { crate::registry::written_version(h) });
        bytes.extend_from_slice(format!("{size:08}").as_bytes());
        bytes.extend_from_slice(nl);
        bytes.extend_from_slice(&o.buf);
    }
    let after = &file.extras.after_end;
    if !after.is_empty() && !ends_with_end(file) {
        let message = format!("the {} bytes a cut or damaged binary file ends with are not understood, so they cannot be written as ASCII; they were left out", after.len());
        warnings.push(warn(WarningCode::DroppedChunk, Place::default(), message));
        return Ok(Written { bytes, warnings });
    }
    if !after_end_fits(after) {
        // Bytes from a binary file glued to `Size        0` would break the END line: they go
        // on a line of their own (the reader said so at open time).
        bytes.push(b'\n');
    }
    bytes.extend_from_slice(after);
    Ok(Written { bytes, warnings })
}

/// Whether the file's last chunk is `END ` (after it, kept bytes are the file's own tail; without
/// it, the unread rest of a binary file cut short).
pub(crate) fn ends_with_end(file: &File) -> bool {
    file.chunks.last().is_some_and(|c| c.header.kind == ChunkType::END)
}

/// Whether bytes kept after END can follow `Size        0` as they are: the rest of that line
/// must be blank, or the END line no longer reads as a header.
pub(crate) fn after_end_fits(after: &[u8]) -> bool {
    let line = after.split(|&c| c == b'\n').next().unwrap_or(&[]);
    let line = if after.len() > line.len() { line.strip_suffix(b"\r").unwrap_or(line) } else { line };
    line.iter().all(|&c| c == b' ' || c == b'\t')
}

/// One chunk's body as text. Raw binary bodies are the caller's business.
pub(crate) fn body(o: &mut Out, body: &Body) -> Result<(), String> {
    match body {
        Body::End => {}
        Body::Group(g) => grou::ascii::write(o, g)?,
        Body::PolH(m) => polh::ascii::write(o, m)?,
        Body::Material(m) => material::ascii::write(o, m)?,
        Body::Unit(u) => unit::ascii::write(o, u),
        Body::Layer(l) => olay::ascii::write(o, l),
        Body::RadiosityQuality(r) => obrq::ascii::write(o, r),
        Body::Axes(a) => axes::ascii::write(o, a),
        Body::ShaderBox(s) => shbx::ascii::write(o, s),
        Body::Thumbnail(t) => bitm::ascii::write(o, t),
        Body::Channel(ch) => chan::ascii::write(o, ch)?,
        Body::Physics(p) => phan::ascii::write(o, p),
        Body::Stream(s) => rsob::ascii::write(o, s),
        Body::Light(l) => lght::ascii::write(o, l)?,
        Body::Camera(cam) => came::ascii::write(o, cam)?,
        Body::Bone(b) => bone::ascii::write(o, b)?,
        Body::Raw(r) => verbatim(o, &r.data)?,
    }
    Ok(())
}

/// Whether [`write`] writes this chunk as it is: `Err` says what it would drop or refuse. A
/// mesh's lists are not printed for the check; only its name and axes can fail.
pub(crate) fn check_chunk(chunk: &Chunk) -> Result<(), String> {
    if let Some(original) = chunk.original.as_ref().filter(|o| o.raw.flavour != Flavour::Ascii) {
        return Err(format!("it was {}: an ASCII copy holds the fields read, not its bytes", original.normalised.join("; ")));
    }
    let mut o = Out::default();
    match &chunk.body {
        Body::Raw(r) if r.flavour != Flavour::Ascii => Err("it holds binary data we do not interpret, which ASCII cannot hold".into()),
        Body::PolH(m) => node::write_node(&mut o, &m.node),
        b => body(&mut o, b),
    }
}

/// Text kept from an ASCII file goes back as it was, unless a line of it would be taken for a
/// chunk header on reading (only a model built by hand can hold such text).
pub(crate) fn verbatim(o: &mut Out, data: &[u8]) -> Result<(), String> {
    let mut p = 0;
    while p < data.len() {
        if scan::header_line(data, p).is_some() {
            return Err(format!("its text has a line that reads as a chunk header: {:?}", String::from_utf8_lossy(&data[p..data.len().min(p + 60)])));
        }
        p = data[p..].iter().position(|&c| c == b'\n').map_or(data.len(), |i| p + i + 1);
    }
    o.b(data);
    Ok(())
}

/// `PolH V0.08 Id 1 Parent 0 Size ` (the size is added by the caller).
fn push_header(bytes: &mut Vec<u8>, h: &ChunkHeader) {
    bytes.extend_from_slice(&h.kind.0);
    bytes.extend_from_slice(format!(" V{}.{:02} Id {} Parent {} Size ", h.major, h.minor, h.id, h.parent).as_bytes());
}

