//! The layout check of the ASCII reader: a chunk read exactly is written once more and compared
//! with its text, and keeps that text when the writer would lay it out otherwise, so that a
//! hand-laid file goes back byte for byte.

use super::out::Out;
use crate::chunks::polh;
use crate::model::*;

/// A chunk read exactly but laid out otherwise than the writer lays it out (extra blanks, a
/// wrapped line, `1.0` for `1`) keeps its text, so that it goes back as it was. Checking means
/// writing every typed chunk once more; with the `parallel` feature the chunks are shared out.
fn keep_irregular_layouts(chunks: &mut [Chunk], typed: &[(usize, std::ops::Range<usize>)], bytes: &[u8], crlf: bool) {
    let check = |(k, range): &(usize, std::ops::Range<usize>)| {
        let c = &chunks[*k];
        layout_differs(&c.body, &bytes[range.clone()], crlf, c.span.line + 1).map(|note| (*k, range.clone(), note))
    };
    #[cfg(feature = "parallel")]
    let notes: Vec<_> = {
        use rayon::prelude::*;
        typed.par_iter().filter_map(check).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let notes: Vec<_> = typed.iter().filter_map(check).collect();
    for (k, range, note) in notes {
        chunks[k].original = Some(Box::new(Original { raw: Raw { flavour: Flavour::Ascii, data: bytes[range.clone()].to_vec() }, normalised: vec![note] }));
    }
}

/// The layout check of the chunks `which` of a file read from `bytes`: made by the reader at
/// the end of a read, or afterwards for a file read with it deferred. Each chunk's text is found
/// again from its span: its body starts after the header's line break and runs to the span's
/// end. Chunks that already keep their text (salvaged, or checked before) are left as they
/// are, so a second call changes nothing.
pub(crate) fn check(file: &mut File, bytes: &[u8], which: std::ops::Range<usize>) {
    if file.flavour != Flavour::Ascii {
        return;
    }
    let crlf = matches!(file.extras.line_breaks, LineBreaks::Crlf { .. });
    let which = which.start.min(file.chunks.len())..which.end.min(file.chunks.len());
    let typed: Vec<_> = which
        .filter_map(|k| {
            let c = &file.chunks[k];
            if c.original.is_some() || matches!(c.body, Body::Raw(_) | Body::End) {
                return None;
            }
            let start = usize::try_from(c.span.offset).ok()?;
            let end = start.checked_add(usize::try_from(c.span.len).ok()?)?;
            let header = bytes.get(start..end)?;
            let body_start = start + header.iter().position(|&b| b == b'\n').map_or(header.len(), |i| i + 1);
            Some((k, body_start..end))
        })
        .collect();
    keep_irregular_layouts(&mut file.chunks, &typed, bytes, crlf);
}

/// `None` when the writer writes `body` back as exactly `text`; otherwise a note of the first
/// line where they part, for the conversion's warning.
fn layout_differs(body: &Body, text: &[u8], crlf: bool, body_line: u32) -> Option<String> {
    let same = match body {
        Body::PolH(m) if !crlf => polh_same_prefix(m, text)?,
        _ => {
            let written = render(body, crlf);
            let written = match &written {
                Ok(w) if w.as_slice() == text => return None,
                Ok(w) => w.as_slice(),
                Err(_) => &[][..],
            };
            written.iter().zip(text).take_while(|(a, b)| a == b).count()
        }
    };
    let line = body_line + bytecount::count(&text[..same], b'\n') as u32;
    Some(format!("line {line}: blanks, line breaks or number forms as written (not as trueSpace lays them out)"))
}

/// What [`render`] and a comparison give for a mesh of an LF file: `None` when its text is
/// exactly what the writer writes, else the length of their common start. The mesh is written
/// in pieces compared as they come, so that its text (71 MB on the benchmark sphere) is never
/// written out whole, and a difference stops the writing. With the `parallel` feature a big
/// mesh's head (up to `Faces`) and faces are compared on two threads; should either differ,
/// the whole is compared again in one go, for the exact place.
fn polh_same_prefix(m: &PolyMesh, text: &[u8]) -> Option<usize> {
    #[cfg(feature = "parallel")]
    if text.len() >= 1 << 20 && rayon::current_num_threads() > 1 {
        if let Some(cut) = memchr::memmem::find(text, b"\nFaces ").map(|i| i + 1) {
            let (head, faces) = text.split_at(cut);
            let (a, b) = rayon::join(|| part_same_prefix(m, polh::ascii::Part::Head, head), || part_same_prefix(m, polh::ascii::Part::Faces, faces));
            if a.is_none() && b.is_none() {
                return None;
            }
        }
    }
    part_same_prefix(m, polh::ascii::Part::Whole, text)
}

/// [`polh_same_prefix`] of one part of the mesh's text.
fn part_same_prefix(m: &PolyMesh, part: polh::ascii::Part, text: &[u8]) -> Option<usize> {
    let mut o = Out::default();
    o.buf.reserve(polh::ascii::PIECE + 4096);
    // Bytes matched so far, whether a piece differed, and the last byte written.
    let (at, differs, last) = (std::cell::Cell::new(0usize), std::cell::Cell::new(false), std::cell::Cell::new(None));
    let compare = |o: &mut Out| {
        let (piece, from) = (&o.buf[..], at.get());
        let theirs = &text[from.min(text.len())..text.len().min(from + piece.len())];
        let same = if piece == theirs { piece.len() } else { piece.iter().zip(theirs).take_while(|(a, b)| a == b).count() };
        last.set(piece.last().copied().or(last.get()));
        at.set(from + same);
        differs.set(same < piece.len());
        o.buf.clear();
        !differs.get()
    };
    let whole = match polh::ascii::write_part(&mut o, m, part, &mut &compare) {
        Ok(true) => compare(&mut o),
        Ok(false) => false,
        Err(_) => return Some(0),
    };
    // `render` ends the text with a line break when the writer did not.
    if whole && part != polh::ascii::Part::Head && last.get().is_some_and(|c| c != b'\n') {
        o.buf.push(b'\n');
        compare(&mut o);
    }
    if !differs.get() && at.get() == text.len() {
        return None;
    }
    Some(at.get())
}

/// A typed body as the writer writes it in a file (with the line break that ends it).
fn render(body: &Body, crlf: bool) -> Result<Vec<u8>, String> {
    let mut o = Out::default();
    super::body(&mut o, body)?;
    if o.buf.last().is_some_and(|&c| c != b'\n') {
        o.buf.push(b'\n');
    }
    Ok(if crlf { to_crlf(o.buf) } else { o.buf })
}

/// Every `\n` not already after a `\r` becomes `\r\n`.
pub(super) fn to_crlf(text: Vec<u8>) -> Vec<u8> {
    let mut out = Vec::with_capacity(text.len() + text.len() / 16);
    for (i, &c) in text.iter().enumerate() {
        if c == b'\n' && (i == 0 || text[i - 1] != b'\r') {
            out.push(b'\r');
        }
        out.push(c);
    }
    out
}
