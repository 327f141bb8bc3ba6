//! `PolH` V0.02–V0.08: node prefix, `World Vertices`, `Texture Vertices`, `Faces` (faces and
//! `Hole` entries with their `<v,uv>` corners), then `DrawFlags` (V0.05+) and
//! `Radiosity Quality:` (V0.06/V0.07).

use crate::ascii::cursor::Cursor;
use crate::batches::try_in_batches;
use super::ascii_par::{par_faces, par_floats, skip_big_list};
use crate::ascii::node::{read_node, write_node};
use crate::ascii::out::{push_f32_f, push_int, Out};
use crate::error::{Error, ErrorKind};
use crate::progress::Ticker;
use crate::model::{Chunk, Corner, FaceEntry, PolyMesh, Vec2};

/// A mesh's UV list that a conversion which may not use it left unread (see
/// `crate::read_for_conversion_skipping_uvs`): where its first item starts and how many there are.
#[derive(Clone, Copy, Debug)]
pub(crate) struct UnreadUvs {
    pub start: usize,
    pub count: usize,
}

/// Given `unread`, a big UV list is passed over, the mesh's `uvs` left empty and the list's
/// place put in `unread`, for [`read_unread_uvs`] should the list be wanted after all.
pub(crate) fn read(c: &mut Cursor, ticker: &mut Ticker, unread: Option<&mut Option<UnreadUvs>>) -> Result<PolyMesh, Error> {
    let node = read_node(c)?;

    c.expect(b"World Vertices")?;
    // Shortest vertex line: `0 0 0\n`.
    let n = c.count("vertex", 6)?;
    let vertices = list::<3>(c, n, b"Texture Vertices")?;

    ticker.at(c.pos);
    c.expect(b"Texture Vertices")?;
    let n = c.count("texture vertex", 4)?;
    let skipped = unread.and_then(|slot| skip_big_list(c, n, b"Faces").map(|start| *slot = Some(UnreadUvs { start, count: n })));
    let uvs = match skipped {
        Some(()) => Vec::new(),
        None => list::<2>(c, n, b"Faces")?,
    };

    ticker.at(c.pos);
    c.expect(b"Faces")?;
    // Shortest face entry: `Hole verts 0\n`.
    let n = c.count("face", 13)?;
    let (faces, corners) = match par_faces(c, n) {
        Some(f) => f,
        None => {
            let mut lists = (Vec::with_capacity(n), Vec::with_capacity(n * 3));
            try_in_batches(0..n, |batch| {
                for i in batch {
                    if i % Ticker::EVERY == 0 {
                        ticker.at(c.pos);
                    }
                    face_entry(c, &mut lists)?;
                }
                Ok(())
            })?;
            lists
        }
    };

    let draw_flags = if c.eat(b"DrawFlags") { Some(c.u32("DrawFlags")?) } else { None };
    let radiosity_quality = if c.eat(b"Radiosity Quality:") { Some(c.i16("the radiosity quality")?) } else { None };
    Ok(PolyMesh { node, vertices, uvs, faces, corners, draw_flags, radiosity_quality })
}

/// `n` items of `K` numbers each, token by token (the reference reading of these lists).
/// `n` items of `K` numbers ending at the label `next`: in pieces on several threads when
/// they can be, else serially (which reports the first error exactly).
fn list<const K: usize>(c: &mut Cursor, n: usize, next: &[u8]) -> Result<Vec<[f32; K]>, Error> {
    match par_floats::<K>(c, n, next) {
        Some(v) => Ok(v),
        None => floats::<K>(c, n),
    }
}

pub(super) fn floats<const K: usize>(c: &mut Cursor, n: usize) -> Result<Vec<[f32; K]>, Error> {
    let mut out = Vec::with_capacity(n);
    try_in_batches(0..n, |batch| {
        for _ in batch {
            let mut item = [0.0; K];
            for v in &mut item {
                *v = c.f32()?;
            }
            out.push(item);
        }
        Ok(())
    })?;
    Ok(out)
}

/// The UV list [`read`] passed over in `chunk`, read from the same `text` as
/// [`read`] reads it; `None` where that read would not have read it cleanly (a damaged line),
/// for the caller then to read the file again in full, which says what the damage is.
pub(crate) fn read_unread_uvs(text: &[u8], chunk: &Chunk, u: UnreadUvs) -> Option<Vec<Vec2>> {
    let end = usize::try_from(chunk.span.offset.checked_add(chunk.span.len)?).ok()?.min(text.len());
    if u.start > end {
        return None;
    }
    // Places only matter for errors, and an error here sends the caller to the full read.
    let mut c = Cursor::new(text, u.start, end, chunk.span.line, Some((chunk.header.kind, chunk.header.id)));
    let uvs = list::<2>(&mut c, u.count, b"Faces").ok()?;
    c.expect(b"Faces").ok()?;
    Some(uvs)
}

/// Where face entries and corners go: growing lists (the serial reader), or a piece's own
/// part of lists made ready beforehand (the threaded one), which refuses more than its room.
pub(super) trait FaceSink {
    /// Index the next corner will have in the whole corner list.
    fn next_corner(&self) -> usize;
    fn corner(&mut self, corner: Corner) -> bool;
    fn face(&mut self, face: FaceEntry) -> bool;
}

impl FaceSink for (Vec<FaceEntry>, Vec<Corner>) {
    #[inline]
    fn next_corner(&self) -> usize {
        self.1.len()
    }
    #[inline]
    fn corner(&mut self, corner: Corner) -> bool {
        self.1.push(corner);
        true
    }
    #[inline]
    fn face(&mut self, face: FaceEntry) -> bool {
        self.0.push(face);
        true
    }
}

/// One `Face` or `Hole` entry with its corners.
#[inline]
pub(super) fn face_entry(c: &mut Cursor, sink: &mut impl FaceSink) -> Result<(), Error> {
    let (count, flags, material, at) = match c.face_line() {
        Some((count, flags, material)) => (count, flags, material, c.pos),
        None => {
            let hole = if c.eat(b"Hole") {
                true
            } else {
                c.expect(b"Face")?;
                false
            };
            c.expect(b"verts")?;
            let at = c.pos;
            let count: u16 = c.u16("the vertex count of a face")?;
            let (flags, material) = if hole {
                (if c.eat(b"flags") { c.u8("face flags")? | FaceEntry::HOLE } else { FaceEntry::HOLE }, 0)
            } else {
                c.expect(b"flags")?;
                let f = c.u8("face flags")?;
                c.expect(b"mat")?;
                (f, c.u16("a material index")?)
            };
            (count, flags, material, at)
        }
    };
    c.check_count(u64::from(count), 5, "face corner", at)?;
    let first_corner = sink.next_corner() as u32;
    for _ in 0..count {
        let k = corner(c)?;
        if !sink.corner(k) {
            return Err(c.err(ErrorKind::BadBody, "more corners than this part of the list has room for"));
        }
    }
    if !sink.face(FaceEntry { flags, material, first_corner, corner_count: count }) {
        return Err(c.err(ErrorKind::BadBody, "more faces than this part of the list has room for"));
    }
    Ok(())
}

#[inline]
fn corner(c: &mut Cursor) -> Result<Corner, Error> {
    if let Some((vertex, uv)) = c.corner() {
        return Ok(Corner { vertex, uv });
    }
    c.expect(b"<")?;
    let vertex = c.i32("a vertex index")?;
    c.expect(b",")?;
    let uv = c.i32("a texture vertex index")?;
    c.expect(b">")?;
    Ok(Corner { vertex, uv })
}

pub fn write(o: &mut Out, m: &PolyMesh) -> Result<(), String> {
    o.buf.reserve(m.vertices.len() * 30 + m.uvs.len() * 20 + m.corners.len() * 12 + m.faces.len() * 30);
    write_in_pieces(o, m, &mut |_| true).map(drop)
}

/// Bytes [`write_in_pieces`] lets `o` hold before it hands them over.
pub const PIECE: usize = 1 << 16;

/// [`write`], handing `o` to `piece` whenever it holds [`PIECE`] bytes or more (a line is never
/// cut); `piece` may empty it, and returns false to stop the writing (then `Ok(false)`). The
/// layout check compares a 71 MB mesh with its text this way, without writing all of it out.
pub fn write_in_pieces(o: &mut Out, m: &PolyMesh, piece: &mut impl FnMut(&mut Out) -> bool) -> Result<bool, String> {
    write_part(o, m, Part::Whole, piece)
}

/// Which lines of a mesh [`write_part`] writes: all, or those before `Faces`, or the rest.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Whole,
    Head,
    Faces,
}

/// [`write_in_pieces`] of a part of the mesh's text (the two parts together are the whole).
pub fn write_part(o: &mut Out, m: &PolyMesh, part: Part, piece: &mut impl FnMut(&mut Out) -> bool) -> Result<bool, String> {
    macro_rules! handed {
        () => {
            if o.buf.len() >= PIECE && !piece(o) {
                return Ok(false);
            }
        };
    }
    // The faces part skips the head's lists.
    let (vertices, uvs) = if part == Part::Faces { (&[][..], &[][..]) } else { (&m.vertices[..], &m.uvs[..]) };
    if part != Part::Faces {
        write_node(o, &m.node)?;
        o.s("World Vertices ").i(m.vertices.len() as i64).nl();
    }
    for v in vertices {
        handed!();
        push_f32_f(&mut o.buf, v[0]);
        o.buf.push(b' ');
        push_f32_f(&mut o.buf, v[1]);
        o.buf.push(b' ');
        push_f32_f(&mut o.buf, v[2]);
        o.buf.push(b'\n');
    }
    if part != Part::Faces {
        o.s("Texture Vertices ").i(m.uvs.len() as i64).nl();
    }
    for v in uvs {
        handed!();
        push_f32_f(&mut o.buf, v[0]);
        o.buf.push(b' ');
        push_f32_f(&mut o.buf, v[1]);
        o.buf.push(b'\n');
    }
    if part == Part::Head {
        return Ok(true);
    }
    o.s("Faces ").i(m.faces.len() as i64).nl();
    for f in &m.faces {
        handed!();
        if f.is_hole() && f.material == 0 {
            o.s("Hole verts ").i(i64::from(f.corner_count));
            if f.flags != FaceEntry::HOLE {
                o.s(" flags ").i(i64::from(f.flags));
            }
        } else {
            o.s("Face verts ").i(i64::from(f.corner_count)).s(" flags ").i(i64::from(f.flags)).s(" mat ").i(i64::from(f.material));
        }
        o.nl();
        let start = f.first_corner as usize;
        let end = start + usize::from(f.corner_count);
        let Some(face_corners) = m.corners.get(start..end) else {
            return Err(format!("a face refers to corners {start}..{end}, but the mesh has only {}", m.corners.len()));
        };
        for k in face_corners {
            o.buf.push(b'<');
            push_int(&mut o.buf, i64::from(k.vertex));
            o.buf.push(b',');
            push_int(&mut o.buf, i64::from(k.uv));
            o.buf.extend_from_slice(b"> ");
        }
        o.nl();
    }
    if let Some(d) = m.draw_flags {
        o.s("DrawFlags ").i(i64::from(d)).nl();
    }
    if let Some(r) = m.radiosity_quality {
        o.s("Radiosity Quality: ").i(i64::from(r)).nl();
    }
    Ok(true)
}
