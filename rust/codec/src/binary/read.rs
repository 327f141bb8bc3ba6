//! Walks the chunk headers and decodes each body with its type's layout.

use super::cursor::Cursor;
use super::header;
use crate::chunks::{axes, bitm, bone, came, chan, grou, lght, material, obrq, olay, phan, polh, rsob, shbx, unit};
use super::bounds::{garbage_header, known_header_at, plural, resync};
use super::{known_type, known_version, valid_type, CHUNK_HEADER_LEN, UNKNOWN_SIZE};
use crate::model::*;
use crate::progress::Ticker;
use crate::{Decoded, Error, ErrorKind, Place, Warning, WarningCode};

pub fn read(bytes: &[u8]) -> Result<Decoded, Error> {
    read_ticked(bytes, &mut Ticker::new(&mut |_, _| {}, bytes.len()))
}

pub(crate) fn read_ticked(bytes: &[u8], ticker: &mut Ticker) -> Result<Decoded, Error> {
    let (flavour, mut warnings) = header::check(bytes)?;
    if flavour != Flavour::Binary {
        return Err(Error::new(
            ErrorKind::Unsupported,
            Place { offset: 15, ..Place::default() },
            "this is an ASCII trueSpace file; the binary reader reads binary files only",
        ));
    }
    let mut chunks: Vec<Chunk> = Vec::new();
    let mut pos = header::LEN;
    // The first count that cannot be right: its chunk is kept and the file read on, unless
    // nothing else in the file can be shown.
    let mut impossible: Option<Error> = None;
    // What reading shifted small chunks as before a transfer may cost in all: each way tried
    // reads the chunk again, and a hostile file could hold many such chunks.
    let mut untransfer_budget = (1usize << 24) + 4 * bytes.len();
    loop {
        if pos == bytes.len() {
            warnings.push(Warning {
                code: WarningCode::MissingEnd,
                place: Place { offset: pos as u64, ..Place::default() },
                message: "the file ends without an END chunk".into(),
            });
            break;
        }
        let prev = chunks.last().map(|c| (c.header.kind, c.header.id, c.span.offset));
        let Some(h) = bytes.get(pos..pos + CHUNK_HEADER_LEN) else {
            let e = Error::new(
                ErrorKind::Truncated,
                Place { chunk: prev.map(|p| (p.0, p.1)), offset: pos as u64, ..Place::default() },
                format!(
                    "the file ends {} bytes into the next chunk header (a header is 20 bytes): it is truncated",
                    bytes.len() - pos
                ),
            );
            stop_early(e, WarningCode::Truncated, &chunks, bytes.len() - pos, &mut warnings)?;
            break;
        };
        let u16_at = |i: usize| u16::from_le_bytes([h[i], h[i + 1]]);
        let u32_at = |i: usize| u32::from_le_bytes([h[i], h[i + 1], h[i + 2], h[i + 3]]);
        let head = ChunkHeader { kind: ChunkType([h[0], h[1], h[2], h[3]]), major: u16_at(4), minor: u16_at(6), id: u32_at(8), parent: u32_at(12) };
        let size = u32_at(16);
        let body_start = pos + CHUNK_HEADER_LEN;
        if !valid_type(&h[..4]) {
            // A known header less than a header's length on: the chunk before was that much
            // longer than its size says (bytes added to it), and the next is that one.
            if let Some(next) = (pos + 1..body_start).find(|&p| known_header_at(bytes, p)) {
                if let Some(last) = chunks.last_mut() {
                    lengthen(last, bytes, next, &mut warnings);
                    pos = next;
                    continue;
                }
            }
            let e = garbage_header(bytes, pos, prev);
            match next_chunk(bytes, body_start).filter(|_| size != UNKNOWN_SIZE) {
                Some(next) => chunks.push(past_damage(bytes, pos, head, size, next, e, &mut warnings)),
                None => {
                    stop_early(e, WarningCode::DamagedHeader, &chunks, bytes.len() - pos, &mut warnings)?;
                    break;
                }
            }
            pos = chunks.last().map_or(pos, |c| c.span.offset as usize + c.span.len as usize);
            continue;
        }
        let end = if size == UNKNOWN_SIZE {
            None
        } else {
            let end = body_start as u64 + u64::from(size);
            if end > bytes.len() as u64 {
                let place = Place { chunk: Some((head.kind, head.id)), offset: pos as u64, ..Place::default() };
                let said = format!("its size field says {size} bytes but only {} remain in the file", bytes.len() - body_start);
                if let Some(next) = next_chunk(bytes, body_start) {
                    let e = Error::new(ErrorKind::BadChunkHeader, place, format!("{said}: its size field is damaged"));
                    chunks.push(past_damage(bytes, pos, head, size, next, e, &mut warnings));
                    pos = next;
                    continue;
                }
                if let Some(chunk) = cut_mesh(bytes, pos, &head, size, &said, &mut warnings) {
                    chunks.push(chunk);
                    pos = bytes.len();
                    break;
                }
                let e = Error::new(ErrorKind::BadChunkHeader, place, format!("{said}: the file is truncated"));
                stop_early(e, WarningCode::Truncated, &chunks, bytes.len() - pos, &mut warnings)?;
                break;
            }
            Some(end as usize)
        };
        let moved = end.map(|e| (e, resync(bytes, body_start, e, &head, size, &mut warnings))).filter(|(a, b)| a != b).map(|(_, b)| b);
        let (body, body_end, original) = match moved {
            Some(end) => read_moved(bytes, &head, pos, body_start, end, size as usize, &mut untransfer_budget, &mut warnings),
            None => match decode(bytes, &head, body_start, end, &mut warnings, &mut impossible) {
                Ok(read) => read,
                // Size -1, and the layout does not find the end: nothing says where to go on.
                Err(e) if end.is_none() => {
                    let code = match e.kind() {
                        ErrorKind::Truncated => WarningCode::Truncated,
                        ErrorKind::CountTooLarge => WarningCode::ImpossibleCount,
                        _ => WarningCode::DamagedHeader,
                    };
                    stop_early(e, code, &chunks, bytes.len() - pos, &mut warnings)?;
                    break;
                }
                Err(e) => return Err(e),
            },
        };
        chunks.push(Chunk {
            header: head,
            span: Span {
                offset: pos as u64,
                line: 0,
                declared_size: if size == UNKNOWN_SIZE { -1 } else { i64::from(size) },
                len: (body_end - pos) as u64,
            },
            body,
            original,
        });
        pos = body_end;
        ticker.at(pos);
        if head.kind == ChunkType::END {
            if pos < bytes.len() {
                warnings.push(Warning {
                    code: WarningCode::TrailingData,
                    place: Place { chunk: Some((head.kind, head.id)), offset: pos as u64, ..Place::default() },
                    message: format!("{} bytes follow the END chunk; they are kept and written back", bytes.len() - pos),
                });
            }
            break;
        }
    }
    if let Some(e) = impossible {
        if chunks.iter().all(|c| matches!(c.body, Body::End | Body::Raw(_))) {
            return Err(e);
        }
    }
    let extras = FileExtras {
        header_padding: (bytes[18..header::LEN] != header::bytes(Flavour::Binary)[18..]).then(|| bytes[18..header::LEN].to_vec()),
        after_end: bytes.get(pos..).unwrap_or(&[]).to_vec(),
        end_line: None,
        before_chunks: Vec::new(),
        line_breaks: LineBreaks::Lf,
        encoding: TextEncoding::Bytes,
    };
    Ok(Decoded { file: File { flavour: Flavour::Binary, chunks, extras }, warnings, repaired: None })
}

/// A binary file cut short (a download or copy that stopped) or damaged past reading further:
/// the chunks before the place stay readable, and the bytes from there on are kept, unread, and
/// written back after them, so that the file goes back as it came. With nothing read before
/// it, there is nothing to show, and the error is the answer.
fn stop_early(e: Error, code: WarningCode, chunks: &[Chunk], kept: usize, warnings: &mut Vec<Warning>) -> Result<(), Error> {
    if chunks.is_empty() {
        return Err(e);
    }
    let n = chunks.len();
    let message = format!(
        "{}; the {n} chunk{} before it {} read, and the {kept} byte{} from here on are kept as they are and written back",
        e.message,
        plural(n),
        if n == 1 { "is" } else { "are" },
        plural(kept)
    );
    warnings.push(Warning { code, place: e.place, message });
    Ok(())
}

/// Where the next chunk starts after damage at `from`: the first header of a type and version we
/// know whose size ends at the file's end or at another header of a type we know. (The scan is
/// linear, and each damage is scanned past once.)
fn next_chunk(bytes: &[u8], from: usize) -> Option<usize> {
    (from..bytes.len().saturating_sub(CHUNK_HEADER_LEN - 1)).find(|&p| {
        let h = &bytes[p..p + CHUNK_HEADER_LEN];
        let kind = ChunkType([h[0], h[1], h[2], h[3]]);
        let size = u32::from_le_bytes([h[16], h[17], h[18], h[19]]);
        let end = (p + CHUNK_HEADER_LEN) as u64 + u64::from(size);
        size != UNKNOWN_SIZE
            && known_version(kind, u16::from_le_bytes([h[4], h[5]]), u16::from_le_bytes([h[6], h[7]]))
            && (end == bytes.len() as u64 || (end < bytes.len() as u64 && known_header_at(bytes, end as usize)))
    })
}

/// `chunk`, read to its size, made to run to `next` (a few bytes further, where the next header
/// is): the bytes between are kept with it and written back, and the warning says so.
fn lengthen(chunk: &mut Chunk, bytes: &[u8], next: usize, warnings: &mut Vec<Warning>) {
    let start = chunk.span.offset as usize;
    let added = next - (start + chunk.span.len as usize);
    chunk.span.len = (next - start) as u64;
    match (&mut chunk.body, &mut chunk.original) {
        (_, Some(original)) if original.raw.flavour == Flavour::Binary => original.raw.data = bytes[start..next].to_vec(),
        (Body::Raw(raw), None) => raw.data = bytes[start + CHUNK_HEADER_LEN..next].to_vec(),
        (_, original) => *original = kept_bytes(&bytes[start..next], format!("{added} bytes after its fields, where its size ends, left out")),
    }
    let (h, declared) = (chunk.header, chunk.span.declared_size);
    warnings.push(Warning {
        code: WarningCode::StaleSize,
        place: Place { chunk: Some((h.kind, h.id)), offset: start as u64, ..Place::default() },
        message: format!(
            "its size says {declared} bytes, but the next chunk header starts {added} byte{} later, at byte {next}: bytes look added to it (a bad copy); they are kept with it and written back",
            plural(added)
        ),
    });
}

/// A damaged chunk, from its header at `pos` to the next chunk at `next`: typed when its body
/// reads as its layout there (a size field hit by the damage), kept as it is otherwise; its
/// bytes are written back as they came either way.
fn past_damage(bytes: &[u8], pos: usize, head: ChunkHeader, size: u32, next: usize, e: Error, warnings: &mut Vec<Warning>) -> Chunk {
    let start = pos + CHUNK_HEADER_LEN;
    let span = Span { offset: pos as u64, line: 0, declared_size: i64::from(size), len: (next - pos) as u64 };
    let (mut scratch, mut impossible) = (Vec::new(), None);
    let typed = valid_type(&head.kind.0).then(|| decode(bytes, &head, start, Some(next), &mut scratch, &mut impossible).ok()).flatten().filter(|(b, _, _)| !matches!(b, Body::Raw(_)));
    let how = if typed.is_some() { "read to there" } else { "kept as they are" };
    warnings.push(Warning {
        code: WarningCode::DamagedHeader,
        place: e.place,
        message: format!(
            "{}; the {} bytes to the next chunk header, at byte {next}, are {how} and written back as they came, and reading goes on from there",
            e.message,
            next - pos
        ),
    });
    match typed {
        Some((body, _, _)) => {
            let note = format!("read to the next chunk header, at byte {next}, its size field being damaged");
            Chunk { header: head, span, body, original: kept_bytes(&bytes[pos..next], note) }
        }
        None => Chunk { header: head, span, body: Body::Raw(Raw { flavour: Flavour::Binary, data: bytes[start..next].to_vec() }), original: None },
    }
}

/// A mesh chunk the file's end cuts into: what it holds before the cut, typed, for the viewer;
/// its bytes, to the file's end, kept as the chunk's original and written back as they are.
fn cut_mesh(bytes: &[u8], pos: usize, head: &ChunkHeader, size: u32, said: &str, warnings: &mut Vec<Warning>) -> Option<Chunk> {
    if head.kind != ChunkType(*b"PolH") || !known_version(head.kind, head.major, head.minor) {
        return None;
    }
    let mut cur = Cursor::new(bytes, pos + CHUNK_HEADER_LEN, bytes.len(), (head.kind, head.id));
    let (mesh, read) = polh::binary::read_cut(&mut cur, head.minor)?;
    warnings.push(Warning {
        code: WarningCode::Truncated,
        place: Place { chunk: Some((head.kind, head.id)), offset: pos as u64, ..Place::default() },
        message: format!("{said}: the file is truncated; read: {read}; the chunk's bytes are kept as they are and written back"),
    });
    let span = Span { offset: pos as u64, line: 0, declared_size: i64::from(size), len: (bytes.len() - pos) as u64 };
    let note = format!("cut short by the file's end; written with what was read ({read})");
    Some(Chunk { header: *head, span, body: Body::PolH(mesh), original: kept_bytes(&bytes[pos..], note) })
}

/// A typed chunk's bytes, header included, as its original: the binary writer writes them back
/// as they came; `note` says what an ASCII copy, written from the fields, leaves out.
fn kept_bytes(chunk: &[u8], note: String) -> Option<Box<Original>> {
    Some(Box::new(Original { raw: Raw { flavour: Flavour::Binary, data: chunk.to_vec() }, normalised: vec![note] }))
}

/// Decodes one body. `end` is the body's end, or `None` for size -1: then the layout itself
/// must say where the body ends.
pub(super) fn decode(
    file: &[u8],
    head: &ChunkHeader,
    start: usize,
    end: Option<usize>,
    warnings: &mut Vec<Warning>,
    impossible: &mut Option<Error>,
) -> Result<(Body, usize, Option<Box<Original>>), Error> {
    let place = |offset: usize| Place { chunk: Some((head.kind, head.id)), offset: offset as u64, ..Place::default() };
    let version = format!("V{}.{:02}", head.major, head.minor);
    if !known_version(head.kind, head.major, head.minor) {
        let Some(end) = end else {
            return Err(Error::new(
                ErrorKind::BadChunkHeader,
                place(start - CHUNK_HEADER_LEN),
                format!("its size is -1 (unknown) and {} {version} has no layout we know, so its end cannot be found", head.kind),
            ));
        };
        let assumed = crate::registry::assumed_minor(head.kind, head.major, head.minor);
        if let Some(read) = assumed.and_then(|minor| decode_assumed(file, head, start, end, minor, warnings)) {
            return Ok(read);
        }
        let (code, message) = if let Some(minor) = assumed {
            (WarningCode::UnknownVersion, format!("{} {version} is a version we do not know, and it does not read as V{}.{minor:02}, the nearest we know; it is kept as it is", head.kind, head.major))
        } else if known_type(head.kind) {
            (WarningCode::UnknownVersion, format!("{} {version} is a version we do not know; it is kept as it is", head.kind))
        } else {
            (WarningCode::UnknownChunk, format!("chunk type {:?} is not one we know; it is kept as it is", head.kind.display()))
        };
        warnings.push(Warning { code, place: place(start - CHUNK_HEADER_LEN), message });
        return Ok((Body::Raw(Raw { flavour: Flavour::Binary, data: file[start..end].to_vec() }), end, None));
    }
    let sized = end.is_some();
    let mut cur = Cursor::new(file, start, end.unwrap_or(file.len()), (head.kind, head.id));
    let result = typed(&mut cur, head, sized);
    match (result, end) {
        (Ok(body), Some(end)) if cur.at_end() && cur.forgiven.is_none() => Ok((body, end, None)),
        (Ok(body), None) => Ok((body, cur.pos(), None)),
        // Bytes after every field its version has: a later version's fields, or a writer's
        // padding. The fields read are used; the chunk's bytes go back as they came.
        (Ok(body), Some(end)) => {
            let left = end - cur.pos();
            // A mesh with bytes after its faces may have lost faces to a damaged count: the read
            // that looks past damage is taken when it finds more.
            if let Body::PolH(m) = &body {
                if let Some((mesh, read)) = (left > 0).then(|| damaged_mesh(file, head, start, end)).flatten().filter(|(d, _)| d.faces.len() > m.faces.len()) {
                    warnings.push(Warning {
                        code: WarningCode::DamagedFaces,
                        place: place(start - CHUNK_HEADER_LEN),
                        message: format!("{} {version}: its face count says {}, but more faces follow; read: {read}; the chunk's bytes are kept and written back", head.kind, m.faces.len()),
                    });
                    let note = format!("its face list damaged; written with what was read ({read})");
                    return Ok((Body::PolH(mesh), end, kept_bytes(&file[start - CHUNK_HEADER_LEN..end], note)));
                }
            }
            let (message, note) = if left == 0 {
                // A forgiving read that used every byte but not every field (a record cut
                // before its flags, a mesh without its version's tail).
                let what = cur.forgiven.unwrap_or("it does not read whole");
                (format!("{} {version}: {what}; the fields read are used, and its bytes kept and written back", head.kind), format!("read forgivingly ({what})"))
            } else {
                (
                    format!("{} {version}: {left} byte{} follow its layout; its fields are read, and the bytes kept and written back", head.kind, plural(left)),
                    format!("read without the {left} byte{} that follow its layout", plural(left)),
                )
            };
            warnings.push(Warning { code: WarningCode::ExtraBytes, place: place(cur.pos()), message });
            Ok((body, end, kept_bytes(&file[start - CHUNK_HEADER_LEN..end], note)))
        }
        // A mesh whose faces damage broke: what reads, read (a face count the chunk cannot
        // hold, or a face that runs past the chunk, are its usual marks).
        (Err(e), Some(end)) if head.kind == ChunkType::POLH => {
            match damaged_mesh(file, head, start, end) {
                Some((mesh, read)) => {
                    warnings.push(Warning {
                        code: WarningCode::DamagedFaces,
                        place: e.place,
                        message: format!("{} {version}: {}; read: {read}; the chunk's bytes are kept and written back", head.kind, e.message),
                    });
                    let note = format!("its face list damaged; written with what was read ({read})");
                    Ok((Body::PolH(mesh), end, kept_bytes(&file[start - CHUNK_HEADER_LEN..end], note)))
                }
                None => Ok(undecoded(file, head, start, end, e, warnings, impossible)),
            }
        }
        (Err(e), Some(end)) => Ok(undecoded(file, head, start, end, e, warnings, impossible)),
        (Err(mut e), None) => {
            e.message = format!("{} (its size is -1, so its end must come from its layout)", e.message);
            Err(e)
        }
    }
}

/// A chunk of a version we do not know, read with the layout of `minor`, the nearest we know
/// ([`crate::registry::assumed_minor`]). A later version is taken as that layout plus what it
/// added: the fields read, forgivingly if need be (a material's sections up to the added bytes),
/// and the bytes after them. An earlier version has fewer fields, not more: taken only when it
/// reads cleanly and uses every byte. Its bytes are kept, so the file is written back as it came.
fn decode_assumed(file: &[u8], head: &ChunkHeader, start: usize, end: usize, minor: u16, warnings: &mut Vec<Warning>) -> Option<(Body, usize, Option<Box<Original>>)> {
    let mut cur = Cursor::new(file, start, end, (head.kind, head.id));
    let body = typed(&mut cur, &ChunkHeader { minor, ..*head }, true).ok()?;
    let left = end - cur.pos();
    if head.minor < minor && (cur.forgiven.is_some() || left > 0) {
        return None;
    }
    let after = match (left, cur.forgiven) {
        (0, None) => String::new(),
        (0, Some(what)) => format!(" ({what})"),
        (_, None) => format!(", which leaves {left} byte{} after its fields", plural(left)),
        (_, Some(what)) => format!(" ({what}), which leaves {left} byte{} after its fields", plural(left)),
    };
    warnings.push(Warning {
        code: WarningCode::UnknownVersion,
        place: Place { chunk: Some((head.kind, head.id)), offset: (start - CHUNK_HEADER_LEN) as u64, ..Place::default() },
        message: format!(
            "{} V{}.{:02} is a version we do not know; read as V{}.{minor:02}, the nearest we know{after}; its bytes are kept and written back",
            head.kind, head.major, head.minor, head.major
        ),
    });
    let note = format!("read as V{}.{minor:02}, the nearest version we know, and written as V{}.{minor:02} from the fields read", head.major, head.major);
    Some((body, end, kept_bytes(&file[start - CHUNK_HEADER_LEN..end], note)))
}

/// A body cut or lengthened by the damage (see `resync`): a mesh read past the damage, a small
/// chunk as it was before a text-mode transfer when only one way reads, anything else kept as it
/// is. Its bytes go back with the size it had (see `write`), so that nothing of the file is
/// lost or changed.
#[allow(clippy::too_many_arguments)]
fn read_moved(bytes: &[u8], head: &ChunkHeader, pos: usize, body_start: usize, end: usize, size: usize, budget: &mut usize, warnings: &mut Vec<Warning>) -> (Body, usize, Option<Box<Original>>) {
    let place = Place { chunk: Some((head.kind, head.id)), offset: pos as u64, ..Place::default() };
    let version = format!("V{}.{:02}", head.major, head.minor);
    let known = known_version(head.kind, head.major, head.minor);
    let read = if head.kind == ChunkType::POLH {
        // A mesh is read as far as it reads: its face list is where the bytes went.
        known.then(|| damaged_mesh(bytes, head, body_start, end)).flatten().map(|(mesh, read)| {
            let what = format!("its body is not as long as its size says; read: {read}");
            (Body::PolH(mesh), WarningCode::DamagedFaces, what, format!("its body damaged; written with what was read ({read})"))
        })
    } else {
        known.then(|| super::untransfer::before_transfer(bytes, head, body_start, end, size, budget, &|cur, h| typed(cur, h, true).ok())).flatten().map(|(body, how)| {
            let what = format!("a text-mode transfer changed its line feeds; read as it was before ({how})");
            (body, WarningCode::Crlf, what, format!("read as it was before a text-mode transfer ({how})"))
        })
    };
    match read {
        Some((body, code, what, note)) => {
            warnings.push(Warning { code, place, message: format!("{} {version}: {what}; the chunk's bytes are kept and written back", head.kind) });
            (body, end, kept_bytes(&bytes[pos..end], note))
        }
        None => {
            let message = format!("{} {version}: its body is not as long as its size says, so it is kept as it is, not read", head.kind);
            warnings.push(Warning { code: WarningCode::UndecodedChunk, place, message });
            (Body::Raw(Raw { flavour: Flavour::Binary, data: bytes[body_start..end].to_vec() }), end, None)
        }
    }
}

/// The mesh in `start..end` read past damage: in its face list ([`polh::binary::read_damaged`])
/// or before it, its lists found by content ([`polh::relaid::read_relaid`]), whichever keeps
/// more faces.
fn damaged_mesh(file: &[u8], head: &ChunkHeader, start: usize, end: usize) -> Option<(PolyMesh, String)> {
    let cursor = || Cursor::new(file, start, end, (head.kind, head.id));
    let in_faces = polh::binary::read_damaged(&mut cursor(), head.minor);
    let relaid = polh::relaid::read_relaid(&mut cursor(), head.minor);
    // More faces, then every UV a face names present (a UV count damage made 0 reads the faces
    // without their UVs).
    let score = |m: &PolyMesh| (m.faces.len(), m.corners.iter().all(|c| c.uv < 0 || (c.uv as usize) < m.uvs.len()));
    match (in_faces, relaid) {
        (Some(a), Some(b)) => Some(if score(&b.0) > score(&a.0) { b } else { a }),
        (a, b) => a.or(b),
    }
}

/// A chunk that does not read as its layout, kept as it is: a count it cannot hold (a damaged
/// byte, or a hostile file, for which nothing was allocated) or any other mismatch.
fn undecoded(file: &[u8], head: &ChunkHeader, start: usize, end: usize, e: Error, warnings: &mut Vec<Warning>, impossible: &mut Option<Error>) -> (Body, usize, Option<Box<Original>>) {
    let version = format!("V{}.{:02}", head.major, head.minor);
    if e.kind() == ErrorKind::CountTooLarge {
        warnings.push(Warning {
            code: WarningCode::ImpossibleCount,
            place: e.place,
            message: format!("{} {version}: {}; the chunk is kept as it is, and the file read on", head.kind, e.message),
        });
        impossible.get_or_insert(e);
    } else {
        warnings.push(Warning {
            code: WarningCode::UndecodedChunk,
            place: e.place,
            message: format!("{} {version} does not match its layout ({}); the chunk is kept as it is", head.kind, e.message),
        });
    }
    (Body::Raw(Raw { flavour: Flavour::Binary, data: file[start..end].to_vec() }), end, None)
}

fn typed(cur: &mut Cursor, head: &ChunkHeader, sized: bool) -> Result<Body, Error> {
    let minor = head.minor;
    Ok(match &head.kind.0 {
        b"END " => Body::End,
        b"Grou" => Body::Group(grou::binary::read(cur)?),
        b"PolH" => Body::PolH(polh::binary::read(cur, minor, sized)?),
        b"Mat1" => Body::Material(material::binary::read(cur, false, minor, sized)?),
        b"PrTx" => Body::Material(material::binary::read(cur, true, minor, sized)?),
        b"Unit" => Body::Unit(unit::binary::read(cur)?),
        b"OLay" => Body::Layer(olay::binary::read(cur)?),
        b"ObRQ" => Body::RadiosityQuality(obrq::binary::read(cur)?),
        b"Axes" => Body::Axes(axes::binary::read(cur)?),
        b"ShBx" => Body::ShaderBox(shbx::binary::read(cur, minor, sized)?),
        b"BitM" => Body::Thumbnail(bitm::binary::read(cur)?),
        b"Chan" => Body::Channel(chan::binary::read(cur)?),
        b"PhAn" => Body::Physics(phan::binary::read(cur)?),
        b"RSOb" => Body::Stream(rsob::binary::read(cur)?),
        b"Lght" => Body::Light(lght::binary::read(cur, minor)?),
        b"Came" | b"Bone" if !sized => {
            return Err(Error::new(
                ErrorKind::BadChunkHeader,
                cur.place(),
                format!("{} is only partly understood, so with size -1 its end cannot be found", head.kind),
            ))
        }
        b"Came" => Body::Camera(came::binary::read(cur)?),
        b"Bone" => Body::Bone(bone::binary::read(cur)?),
        _ => return Err(cur.bad("no layout")),
    })
}
