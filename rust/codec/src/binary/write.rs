//! Writes a model as binary, mirroring [`super::read`]: same layouts, same field order, so that
//! every file read and written back is byte-identical.

use super::out::Out;
use super::{header, known_version, node, CHUNK_HEADER_LEN, UNKNOWN_SIZE};
use crate::chunks::{axes, bitm, bone, came, chan, grou, lght, material, obrq, olay, phan, polh, rsob, shbx, unit};
use crate::model::*;
use crate::{Error, Place, Warning, WarningCode, Written};

pub fn write(file: &File) -> Result<Written, Error> {
    let mut buf = Vec::with_capacity(estimate(file));
    buf.extend_from_slice(&header::bytes(Flavour::Binary));
    if let Some(padding) = file.extras.header_padding.as_deref().filter(|p| p.len() == header::LEN - 18) {
        buf[18..header::LEN].copy_from_slice(padding);
    }
    let mut warnings = Vec::new();
    if !file.extras.before_chunks.is_empty() {
        let message = format!("the {} bytes of ASCII text before the first chunk cannot be written as binary; they were left out", file.extras.before_chunks.len());
        warnings.push(Warning { code: WarningCode::DroppedChunk, place: Place { offset: header::LEN as u64, ..Place::default() }, message });
    }
    for chunk in &file.chunks {
        let h = &chunk.header;
        let place = |offset: usize| Place { chunk: Some((h.kind, h.id)), offset: offset as u64, ..Place::default() };
        if ascii_only(&chunk.body) {
            warnings.push(Warning {
                code: WarningCode::DroppedChunk,
                place: place(buf.len()),
                message: format!(
                    "{} V{}.{:02} id {} holds ASCII text we do not interpret, which cannot be written as binary; it was left out",
                    h.kind, h.major, h.minor, h.id
                ),
            });
            continue;
        }
        if let Some(original) = chunk.original.as_ref().filter(|o| o.raw.flavour == Flavour::Binary) {
            // Typed from bytes its layout does not account for (cut by the file's end, read past
            // a damaged size, bytes after its fields): they go back, header and all, as they came.
            buf.extend_from_slice(&original.raw.data);
            continue;
        }
        let h = &fields_header(chunk);
        check_body_matches(h, &chunk.body).map_err(|m| Error::cannot_write(place(buf.len()), m))?;
        if let Some(original) = &chunk.original {
            let what = if original.normalised.is_empty() { "its text was irregular".to_string() } else { original.normalised.join("; ") };
            warnings.push(Warning {
                code: WarningCode::NormalisedChunk,
                place: place(buf.len()),
                message: format!("{} id {} was read from ASCII text that binary cannot hold as it is; written from the fields read, normalised: {what}", h.kind.display().trim_end(), h.id),
            });
        }
        if let Some(row) = node_of(&chunk.body).map(|n| n.transform[3]).filter(|r| *r != [0.0, 0.0, 0.0, 1.0]) {
            warnings.push(Warning {
                code: WarningCode::TransformRowDropped,
                place: place(buf.len()),
                message: format!("binary stores 3 rows of the transform; the 4th row {row:?} (not 0 0 0 1) was left out"),
            });
        }
        if let (Body::End, Some(line)) = (&chunk.body, &file.extras.end_line) {
            warnings.push(Warning {
                code: WarningCode::NormalisedChunk,
                place: place(buf.len()),
                message: format!("the file's last line `{}` is written as binary's END chunk", crate::ascii::cursor::show(line)),
            });
        }
        let start = buf.len();
        buf.extend_from_slice(&h.kind.0);
        buf.extend_from_slice(&h.major.to_le_bytes());
        buf.extend_from_slice(&h.minor.to_le_bytes());
        buf.extend_from_slice(&h.id.to_le_bytes());
        buf.extend_from_slice(&h.parent.to_le_bytes());
        buf.extend_from_slice(&[0; 4]);
        let mut out = Out { buf: &mut buf, chunk: (h.kind, h.id) };
        body(&mut out, h, &chunk.body)?;
        let len = buf.len() - start - CHUNK_HEADER_LEN;
        let size = u32::try_from(len)
            .ok()
            .filter(|&s| s != UNKNOWN_SIZE)
            .ok_or_else(|| Error::too_large(place(start), "body size", len as u64, u64::from(UNKNOWN_SIZE - 1), format!("its body is {len} bytes; a chunk holds less than 4 GiB")))?;
        let size = if chunk.span.declared_size == -1 && unsized_ok(&chunk.body) { UNKNOWN_SIZE } else { size };
        let size = stale_size_kept(chunk).unwrap_or(size);
        buf[start + 16..start + 20].copy_from_slice(&size.to_le_bytes());
    }
    buf.extend_from_slice(&file.extras.after_end);
    Ok(Written { bytes: buf, warnings })
}

/// The size a raw chunk was read with when it was not its body's length (a body a text-mode
/// transfer cut or lengthened, read to the next real header): written back as it was, so that
/// the file goes back byte for byte. Only for a chunk whose span is exactly its header and data.
fn stale_size_kept(chunk: &Chunk) -> Option<u32> {
    let Body::Raw(Raw { flavour: Flavour::Binary, data }) = &chunk.body else { return None };
    let declared = u32::try_from(chunk.span.declared_size).ok().filter(|&s| s != UNKNOWN_SIZE)?;
    (declared as usize != data.len() && chunk.span.len == (CHUNK_HEADER_LEN + data.len()) as u64).then_some(declared)
}

fn ascii_only(body: &Body) -> bool {
    match body {
        Body::Raw(r) => r.flavour == Flavour::Ascii,
        Body::Camera(Camera { rest_flavour, .. }) | Body::Bone(Bone { rest_flavour, .. }) => *rest_flavour == Flavour::Ascii,
        _ => false,
    }
}

/// Whether [`write`] writes this chunk as it is: `Err` says what it would drop or refuse. A
/// mesh's lists are not written for the check (they always fit); its version's tail is checked.
pub(crate) fn check_chunk(chunk: &Chunk) -> Result<(), String> {
    let h = &fields_header(chunk);
    if ascii_only(&chunk.body) {
        return Err("it holds ASCII text we do not interpret, which binary cannot hold".into());
    }
    check_body_matches(h, &chunk.body)?;
    if let Some(row) = node_of(&chunk.body).map(|n| n.transform[3]).filter(|r| *r != [0.0, 0.0, 0.0, 1.0]) {
        return Err(format!("binary stores 3 rows of the transform; the 4th row {row:?} (not 0 0 0 1) would be left out"));
    }
    let mut scratch = Vec::new();
    let mut out = Out { buf: &mut scratch, chunk: (h.kind, h.id) };
    let done = match &chunk.body {
        Body::PolH(m) => polh::binary::check_tail(m, h.minor).map_err(|m| out.error(m)).and_then(|()| node::write_prefix(&mut out, &m.node)),
        b => body(&mut out, h, b),
    };
    done.map_err(|e| e.message)
}

/// The header a chunk written from its fields goes under: a version read with an assumed
/// layout is written as that layout's version. Bytes kept as they came keep their own.
fn fields_header(chunk: &Chunk) -> ChunkHeader {
    match chunk.body {
        Body::Raw(_) => chunk.header,
        _ => crate::registry::written_version(&chunk.header),
    }
}

fn node_of(body: &Body) -> Option<&NodePrefix> {
    match body {
        Body::Group(g) => Some(&g.node),
        Body::PolH(m) => Some(&m.node),
        Body::Light(l) => Some(&l.node),
        Body::Camera(c) => Some(&c.node),
        Body::Bone(b) => Some(&b.node),
        _ => None,
    }
}

/// A chunk read with size -1 is written with size -1 when reading it back finds the same end.
fn unsized_ok(body: &Body) -> bool {
    match body {
        Body::Raw(_) | Body::Camera(_) | Body::Bone(_) => false,
        Body::ShaderBox(s) => shbx::binary::unsized_ok(s),
        _ => true,
    }
}

fn estimate(file: &File) -> usize {
    file.chunks
        .iter()
        .map(|c| {
            CHUNK_HEADER_LEN
                + match &c.body {
                    Body::PolH(m) => 200 + m.vertices.len() * 12 + m.uvs.len() * 8 + m.faces.len() * 5 + m.corners.len() * 8,
                    Body::Raw(r) => r.data.len(),
                    Body::Thumbnail(t) => 64 + t.zipped.len(),
                    Body::Stream(s) => 12 + s.data.len(),
                    Body::Channel(c) => 64 + c.keys.len() * 32,
                    _ => 128,
                }
        })
        .sum::<usize>()
        + header::LEN
}

fn check_body_matches(h: &ChunkHeader, body: &Body) -> Result<(), String> {
    let expected: &[u8; 4] = match body {
        Body::Raw(_) => return Ok(()),
        Body::End => b"END ",
        Body::Group(_) => b"Grou",
        Body::PolH(_) => b"PolH",
        Body::Material(m) if m.is_procedural_chunk => b"PrTx",
        Body::Material(_) => b"Mat1",
        Body::Unit(_) => b"Unit",
        Body::Layer(_) => b"OLay",
        Body::RadiosityQuality(_) => b"ObRQ",
        Body::Axes(_) => b"Axes",
        Body::ShaderBox(_) => b"ShBx",
        Body::Thumbnail(_) => b"BitM",
        Body::Channel(_) => b"Chan",
        Body::Physics(_) => b"PhAn",
        Body::Stream(_) => b"RSOb",
        Body::Light(_) => b"Lght",
        Body::Camera(_) => b"Came",
        Body::Bone(_) => b"Bone",
    };
    if &h.kind.0 != expected {
        return Err(format!("a {} body cannot be written under the chunk type {}", ChunkType(*expected), h.kind));
    }
    if !known_version(h.kind, h.major, h.minor) {
        return Err(format!(
            "{} V{}.{:02} has no layout this writer knows; keep such a chunk as a raw body",
            h.kind, h.major, h.minor
        ));
    }
    Ok(())
}

fn body(out: &mut Out, h: &ChunkHeader, body: &Body) -> Result<(), Error> {
    let minor = h.minor;
    match body {
        Body::End => {}
        Body::Group(g) => grou::binary::write(out, g)?,
        Body::PolH(m) => polh::binary::write(out, m, minor)?,
        Body::Material(m) => material::binary::write(out, m, minor)?,
        Body::Unit(u) => unit::binary::write(out, u),
        Body::Layer(l) => olay::binary::write(out, l),
        Body::RadiosityQuality(r) => obrq::binary::write(out, r),
        Body::Axes(a) => axes::binary::write(out, a),
        Body::ShaderBox(s) => shbx::binary::write(out, s, minor)?,
        Body::Thumbnail(t) => bitm::binary::write(out, t)?,
        Body::Channel(c) => chan::binary::write(out, c)?,
        Body::Physics(p) => phan::binary::write(out, p)?,
        Body::Stream(s) => rsob::binary::write(out, s),
        Body::Light(l) => lght::binary::write(out, l, minor)?,
        Body::Camera(c) => came::binary::write(out, c)?,
        Body::Bone(b) => bone::binary::write(out, b)?,
        Body::Raw(r) => out.bytes(&r.data),
    }
    Ok(())
}
