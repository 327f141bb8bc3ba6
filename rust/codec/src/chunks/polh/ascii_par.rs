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
//!
//! Only lists of a megabyte or more are read in pieces, which fuzz inputs never are: in a
//! fuzzing build (`cfg(fuzzing)`) [`read_lists_in_pieces_from`] lowers that size and the
//! pieces' own, so that the pieces can be checked against the serial read on small files.

use crate::ascii::cursor::Cursor;
use crate::model::{Corner, FaceEntry};
use crate::threshold::Threshold;

#[cfg(feature = "parallel")]
mod imp {
    use crate::ascii::cursor::Cursor;
    use crate::chunks::polh::ascii::{face_entry, FaceSink};
    use crate::model::{Corner, FaceEntry};
    use rayon::prelude::*;
    use std::mem::MaybeUninit;

    /// Cuts `[start, end)` into about `pieces` ranges, each beginning right after a line break
    /// found by `cut` (which returns the offset of a cut at or after its argument, or `None`).
    fn cuts(start: usize, end: usize, cut: impl Fn(usize) -> Option<usize>) -> Vec<(usize, usize)> {
        let len = end - start;
        let pieces = (rayon::current_num_threads() * 4).min(len / super::MIN_PIECE_BYTES.get()).max(1);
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

    /// Where a one-per-line list at the cursor starts (its first item) and stops (where the
    /// label `next` begins: no number contains it).
    fn list_span(c: &Cursor, next: &[u8]) -> Option<(usize, usize)> {
        let mut w = c.at(c.pos);
        w.skip_ws();
        let start = w.pos;
        Some((start, start + memchr::memmem::find(&c.file()[start..c.end], next)?))
    }

    /// Pieces are read straight into their place in one list: a piece's first item is known
    /// from the line breaks before it (one item per line, as written), and each piece must then
    /// hold exactly as many items as lines, or the list is read serially.
    pub fn floats<const K: usize>(c: &mut Cursor, n: usize, next: &[u8]) -> Option<Vec<[f32; K]>> {
        let file = c.file();
        if rayon::current_num_threads() < 2 || c.end.saturating_sub(c.pos) < super::MIN_PARALLEL_BYTES.get() {
            return None;
        }
        // From the first item, so that each piece's line breaks are its items' ends.
        let (start, stop) = list_span(c, next)?;
        let ranges = cuts(start, stop, |t| next_line(file, t, stop));
        let counts: Vec<usize> = ranges.par_iter().map(|&(a, b)| bytecount::count(&file[a..b], b'\n')).collect();
        if counts.iter().sum::<usize>() != n {
            return None;
        }
        let mut out: Vec<[f32; K]> = Vec::with_capacity(n);
        let mut places = Vec::with_capacity(ranges.len());
        let mut rest = &mut out.spare_capacity_mut()[..n];
        for &k in &counts {
            let (here, after) = rest.split_at_mut(k);
            places.push(here);
            rest = after;
        }
        let base = &*c;
        let clean = ranges.par_iter().zip(places.into_par_iter()).all(|(&(a, b), place)| {
            let mut w = base.at(a);
            for slot in place.iter_mut() {
                let mut item = [0.0f32; K];
                for v in item.iter_mut() {
                    match w.f32() {
                        Ok(x) if w.pos <= b => *v = x,
                        _ => return false,
                    }
                }
                slot.write(item);
            }
            w.skip_ws();
            w.pos >= b
        });
        if !clean {
            return None;
        }
        // SAFETY: the pieces' slots tile `0..n` (their counts sum to `n`), and a piece is clean
        // only after writing every one of its slots, so all `n` are initialised.
        unsafe { out.set_len(n) };
        c.pos = stop;
        Some(out)
    }

    /// Where `n` one-per-line items ending at the label `next` start, the cursor moved to
    /// `next` without reading them; `None` (cursor unmoved) when the lines do not number `n`.
    pub fn skip_lines(c: &mut Cursor, n: usize, next: &[u8]) -> Option<usize> {
        let file = c.file();
        let (start, stop) = list_span(c, next)?;
        if crate::batches::count_byte(&file[start..stop], b'\n') != n {
            return None;
        }
        c.pos = stop;
        Some(start)
    }

    /// A piece's own part of the face and corner lists; `base` is the index of its first
    /// corner in the whole list.
    struct Place<'s> {
        faces: &'s mut [MaybeUninit<FaceEntry>],
        corners: &'s mut [MaybeUninit<Corner>],
        nf: usize,
        nc: usize,
        base: usize,
    }

    impl FaceSink for Place<'_> {
        #[inline]
        fn next_corner(&self) -> usize {
            self.base + self.nc
        }
        #[inline]
        fn corner(&mut self, corner: Corner) -> bool {
            let Some(slot) = self.corners.get_mut(self.nc) else { return false };
            slot.write(corner);
            self.nc += 1;
            true
        }
        #[inline]
        fn face(&mut self, face: FaceEntry) -> bool {
            let Some(slot) = self.faces.get_mut(self.nf) else { return false };
            slot.write(face);
            self.nf += 1;
            true
        }
    }

    /// Like `floats`, pieces are read into their place in lists made once: each entry's line
    /// has one `v` (of `verts`) and each corner one `<`, so counting those tells where each
    /// piece's faces and corners go. A piece that does not fill its room exactly sends the
    /// list to the serial reader.
    pub fn faces(c: &mut Cursor, n: usize) -> Option<(Vec<FaceEntry>, Vec<Corner>)> {
        let file = c.file();
        let start = c.pos;
        let end = c.end;
        if rayon::current_num_threads() < 2 || end.saturating_sub(start) < super::MIN_PARALLEL_BYTES.get() {
            return None;
        }
        let finder = memchr::memmem::Finder::new(b"\nFace verts ");
        let ranges = cuts(start, end, |t| finder.find(&file[t..end]).map(|i| t + i + 1));
        let counts: Vec<(usize, usize)> = ranges.par_iter().map(|&(a, b)| (bytecount::count(&file[a..b], b'v'), bytecount::count(&file[a..b], b'<'))).collect();
        if counts.iter().map(|k| k.0).sum::<usize>() != n {
            return None;
        }
        let corner_total: usize = counts.iter().map(|k| k.1).sum();
        let mut faces: Vec<FaceEntry> = Vec::with_capacity(n);
        let mut corners: Vec<Corner> = Vec::with_capacity(corner_total);
        let mut places = Vec::with_capacity(ranges.len());
        let (mut face_rest, mut corner_rest, mut base) = (&mut faces.spare_capacity_mut()[..n], &mut corners.spare_capacity_mut()[..corner_total], 0);
        for &(nf, nc) in &counts {
            let (f, f_after) = face_rest.split_at_mut(nf);
            let (k, k_after) = corner_rest.split_at_mut(nc);
            places.push(Place { faces: f, corners: k, nf: 0, nc: 0, base });
            (face_rest, corner_rest, base) = (f_after, k_after, base + nc);
        }
        let last = ranges.len() - 1;
        let base_cursor = &*c;
        let ends: Vec<Option<usize>> = ranges
            .par_iter()
            .zip(places.into_par_iter())
            .enumerate()
            .map(|(k, (&(a, b), mut place))| {
                let mut w = base_cursor.at(a);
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
                    face_entry(&mut w, &mut place).ok()?;
                    if w.pos > b {
                        return None;
                    }
                }
                (place.nf == place.faces.len() && place.nc == place.corners.len()).then_some(w.pos)
            })
            .collect();
        let ends: Vec<usize> = ends.into_iter().collect::<Option<_>>()?;
        // SAFETY: the places tile `0..n` faces and `0..corner_total` corners, each is written
        // front to back without gaps (`nf`, `nc`), and every piece came back (`Some` above) only
        // with its places exactly filled, so every slot of both lists is initialised.
        unsafe {
            faces.set_len(n);
            corners.set_len(corner_total);
        }
        c.pos = *ends.last()?;
        Some((faces, corners))
    }
}

/// Below this many bytes a list is read serially: threads would cost more than they save.
#[cfg_attr(not(feature = "parallel"), allow(dead_code))]
static MIN_PARALLEL_BYTES: Threshold = Threshold::new(1 << 20);
/// Pieces are at least this large.
#[cfg_attr(not(feature = "parallel"), allow(dead_code))]
static MIN_PIECE_BYTES: Threshold = Threshold::new(1 << 18);

/// Fuzzing builds only: PolH lists of `bytes` bytes or more are read in pieces (with the
/// `parallel` feature and a second thread), pieces of any size; 0 restores the usual sizes.
#[cfg(fuzzing)]
pub fn read_lists_in_pieces_from(bytes: usize) {
    MIN_PARALLEL_BYTES.lower(bytes);
    MIN_PIECE_BYTES.lower(if bytes == 0 { 0 } else { 1 });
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

/// For a conversion that may not use them: a big list of `n` items, one per line, ending where
/// the label `next` begins, passed over unread. Where its first item starts, the cursor then at
/// `next`; `None` (cursor unmoved) for a small list or one whose lines do not number `n` (read
/// it then). Without the `parallel` feature (no memchr) nothing is passed over.
#[inline]
pub fn skip_big_list(c: &mut Cursor, n: usize, next: &[u8]) -> Option<usize> {
    if c.end.saturating_sub(c.pos) < MIN_PARALLEL_BYTES.get() {
        return None;
    }
    #[cfg(feature = "parallel")]
    {
        imp::skip_lines(c, n, next)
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
