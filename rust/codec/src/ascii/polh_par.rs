//! The big PolH lists (vertices, UVs, faces) read on several threads (feature `parallel`).
//!
//! A list is cut at line starts into pieces, each piece is read with the very same token rules
//! as the serial reader (`Cursor::f32`, `face_entry`) over the same chunk bounds, and the pieces
//! are joined. No token can span a line break, so the serial reader passes through every cut too
//! and reads the same tokens; joining is then exact as long as every piece reads cleanly and the
//! counts add up. Anything else (an error, a count that does not match, a vertex split over two
//! lines) returns `None` and the caller reads the list serially, which reports the first error
//! with its line and column exactly as before.
//!
//! Without the feature both functions return `None` at once.

use super::cursor::Cursor;
use crate::model::{Corner, FaceEntry};

#[cfg(feature = "parallel")]
mod imp {
    use super::super::cursor::Cursor;
    use super::super::polh::face_entry;
    use crate::model::{Corner, FaceEntry};
    use rayon::prelude::*;

    /// Below this many bytes a list is read serially: threads would cost more than they save.
    const MIN_PARALLEL_BYTES: usize = 1 << 20;
    /// Pieces are at least this large.
    const MIN_PIECE_BYTES: usize = 1 << 18;

    /// Cuts `[start, end)` into about `pieces` ranges, each beginning right after a line break
    /// found by `cut` (which returns the offset of a cut at or after its argument, or `None`).
    fn cuts(start: usize, end: usize, cut: impl Fn(usize) -> Option<usize>) -> Vec<(usize, usize)> {
        let len = end - start;
        let pieces = (rayon::current_num_threads() * 4).min(len / MIN_PIECE_BYTES).max(1);
        let mut bounds = vec![start];
        for k in 1..pieces {
            let target = start + len / pieces * k;
            if let Some(b) = cut(target) {
                if b > *bounds.last().unwrap_or(&start) && b < end {
                    bounds.push(b);
                }
            }
        }
        bounds.push(end);
        bounds.windows(2).map(|w| (w[0], w[1])).collect()
    }

    /// The offset just after the first `\n` at or after `from` and before `end`.
    fn next_line(file: &[u8], from: usize, end: usize) -> Option<usize> {
        memchr::memchr(b'\n', &file[from..end]).map(|i| from + i + 1)
    }

    pub fn floats<const K: usize>(c: &mut Cursor, n: usize, next: &[u8]) -> Option<Vec<[f32; K]>> {
        let file = c.file();
        let start = c.pos;
        if rayon::current_num_threads() < 2 || c.end.saturating_sub(start) < MIN_PARALLEL_BYTES {
            return None;
        }
        // The list ends where the next label starts: no number contains it.
        let stop = start + memchr::memmem::find(&file[start..c.end], next)?;
        let ranges = cuts(start, stop, |t| next_line(file, t, stop));
        let base = &*c;
        let parts: Vec<Option<Vec<[f32; K]>>> = ranges
            .par_iter()
            .map(|&(a, b)| {
                let mut w = base.at(a);
                let mut out = Vec::with_capacity((b - a) / (K * 6) + 1);
                loop {
                    w.skip_ws();
                    if w.pos >= b {
                        break;
                    }
                    let mut item = [0.0; K];
                    for v in &mut item {
                        *v = w.f32().ok()?;
                        // A piece must end on a whole item (one vertex per line, as written).
                        if w.pos > b {
                            return None;
                        }
                    }
                    out.push(item);
                }
                Some(out)
            })
            .collect();
        let parts: Vec<Vec<[f32; K]>> = parts.into_iter().collect::<Option<_>>()?;
        if parts.iter().map(Vec::len).sum::<usize>() != n {
            return None;
        }
        let mut parts = parts.into_iter();
        let mut out = parts.next().unwrap_or_default();
        out.reserve_exact(n - out.len());
        for p in parts {
            out.extend_from_slice(&p);
        }
        c.pos = stop;
        Some(out)
    }

    struct Piece {
        faces: Vec<FaceEntry>,
        corners: Vec<Corner>,
        end: usize,
    }

    pub fn faces(c: &mut Cursor, n: usize) -> Option<(Vec<FaceEntry>, Vec<Corner>)> {
        let file = c.file();
        let start = c.pos;
        let end = c.end;
        if rayon::current_num_threads() < 2 || end.saturating_sub(start) < MIN_PARALLEL_BYTES {
            return None;
        }
        let finder = memchr::memmem::Finder::new(b"\nFace verts ");
        let ranges = cuts(start, end, |t| finder.find(&file[t..end]).map(|i| t + i + 1));
        let last = ranges.len() - 1;
        let base = &*c;
        let parts: Vec<Option<Piece>> = ranges
            .par_iter()
            .enumerate()
            .map(|(k, &(a, b))| {
                let mut w = base.at(a);
                let mut faces = Vec::with_capacity((b - a) / 40 + 1);
                let mut corners = Vec::with_capacity((b - a) / 10 + 1);
                loop {
                    let before = w.pos;
                    w.skip_ws();
                    if w.pos >= b {
                        w.pos = before;
                        break;
                    }
                    // The last piece runs into what follows the list (`DrawFlags`...).
                    if k == last && !(w.looking_at(b"Face") || w.looking_at(b"Hole")) {
                        w.pos = before;
                        break;
                    }
                    face_entry(&mut w, &mut faces, &mut corners).ok()?;
                    if w.pos > b {
                        return None;
                    }
                }
                Some(Piece { faces, corners, end: w.pos })
            })
            .collect();
        let parts: Vec<Piece> = parts.into_iter().collect::<Option<_>>()?;
        if parts.iter().map(|p| p.faces.len()).sum::<usize>() != n {
            return None;
        }
        let mut parts = parts.into_iter();
        let first = parts.next()?;
        let (mut faces, mut corners, mut at) = (first.faces, first.corners, first.end);
        faces.reserve_exact(n - faces.len());
        for p in parts {
            // The serial reader numbers corners as `corners.len() as u32`; so do we.
            let offset = corners.len();
            faces.extend(p.faces.iter().map(|f| FaceEntry { first_corner: (offset + f.first_corner as usize) as u32, ..*f }));
            corners.extend_from_slice(&p.corners);
            at = p.end;
        }
        c.pos = at;
        Some((faces, corners))
    }
}

/// `n` items of `K` numbers ending where the label `next` begins, on several threads; `None`
/// when the caller should read them serially. On success the cursor is at `next`.
#[inline]
pub fn par_floats<const K: usize>(c: &mut Cursor, n: usize, next: &[u8]) -> Option<Vec<[f32; K]>> {
    #[cfg(feature = "parallel")]
    {
        imp::floats::<K>(c, n, next)
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = (c, n, next);
        None
    }
}

/// `n` face entries on several threads; `None` when the caller should read them serially.
#[inline]
pub fn par_faces(c: &mut Cursor, n: usize) -> Option<(Vec<FaceEntry>, Vec<Corner>)> {
    #[cfg(feature = "parallel")]
    {
        imp::faces(c, n)
    }
    #[cfg(not(feature = "parallel"))]
    {
        let _ = (c, n);
        None
    }
}

#[cfg(all(test, feature = "parallel"))]
mod tests {
    use crate::{read, synth, write, Flavour};

    /// The reader on one thread, where the lists are read serially.
    fn serial<T: Send>(f: impl FnOnce() -> T + Send) -> T {
        rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool").install(f)
    }

    fn two<T: Send>(f: impl FnOnce() -> T + Send) -> T {
        rayon::ThreadPoolBuilder::new().num_threads(2).build().expect("pool").install(f)
    }

    fn sphere() -> Vec<u8> {
        write(&synth::uv_sphere(160, 160), Flavour::Ascii).expect("write").bytes
    }

    #[test]
    fn threaded_reading_gives_the_serial_model() {
        let bytes = sphere();
        assert!(bytes.len() > 2 << 20, "big enough to be read in pieces");
        let a = serial(|| read(&bytes)).expect("serial");
        let b = two(|| read(&bytes)).expect("threaded");
        assert_eq!(format!("{:?}", a.file), format!("{:?}", b.file));
        assert_eq!(format!("{:?}", a.warnings), format!("{:?}", b.warnings));
    }

    /// Damage in the middle of each list: the threaded reader must report what the serial one
    /// reports (same chunk, line, column, message), or read the same model.
    #[test]
    fn damage_mid_list_gives_the_serial_error() {
        let bytes = sphere();
        let text = String::from_utf8(bytes.clone()).expect("ascii");
        let at = |label: &str| text.find(label).expect("label");
        let (v, t, f) = (at("World Vertices"), at("Texture Vertices"), at("\nFaces"));
        let mid = |a: usize, b: usize| a + text[a + (b - a) / 2..].find('\n').expect("line") + (b - a) / 2 + 1;
        let end = text.rfind("DrawFlags").expect("DrawFlags");
        let cases: Vec<(usize, &[u8])> = vec![
            (mid(v, t), b"x"),
            (mid(v, t), b"1 "),
            (mid(v, t), b"\n"),
            (mid(t, f), b"0.5 "),
            (mid(t, f), b"nan:"),
            (mid(f, end), b"Face verts 3 flags 0 mat 0\n"),
            (mid(f, end), b"<1,2> "),
            (mid(f, end), b"Hole verts 0\n"),
            (mid(f, end), b"Face verts 99999 flags 0 mat 0\n"),
            (mid(f, end) + 3, b"Q"),
            (end - 2, b" <1,2>"),
            (t, b"Texture Vertices 1\n0 0\n"),
        ];
        for (pos, insert) in cases {
            let mut damaged = bytes.clone();
            damaged.splice(pos..pos, insert.iter().copied());
            let a = serial(|| read(&damaged));
            let b = two(|| read(&damaged));
            let show = |r: &Result<crate::Decoded, crate::Error>| match r {
                Ok(d) => format!("{:?} {:?}", d.file, d.warnings),
                Err(e) => format!("error {e:?}"),
            };
            assert!(show(&a) == show(&b), "inserting {:?} at {pos}", String::from_utf8_lossy(insert));
        }
    }
}
