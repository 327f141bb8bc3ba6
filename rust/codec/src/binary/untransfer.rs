//! A chunk whose body a text-mode transfer made a few bytes shorter (CR LF pairs in its data
//! made LF) or longer (LF bytes made CR LF), read as it was before the transfer: every way of
//! putting the lost CRs back before some of its line feeds (or of taking the added ones out) so
//! that the body is its size again is tried, and the body is taken when exactly one way reads
//! cleanly as its layout with plausible values. Meshes have their own reading past damage
//! (`damaged_mesh`); this is for the small chunks (materials, channels, shader boxes), where the
//! ways are few.

use super::cursor::Cursor;
use super::CHUNK_HEADER_LEN;
use crate::model::*;

/// Bytes lost or added that are tried; each is one CR of the transfer.
const MOST_SHIFT: usize = 3;
/// Line feeds (or CR LF pairs) a body may hold for its ways to be tried: C(16, 3) = 560.
const MOST_PLACES: usize = 16;
/// Bodies larger than this are not tried (the ways' reads must stay cheap).
const MOST_BODY: usize = 1 << 16;

/// The body as it was before the transfer, and where CRs were put back or taken out; `None`
/// unless exactly one way reads. Each way tried costs its length of `budget` (shared by a
/// file's chunks, so that no file can make this slow); `None` too when it runs out.
pub fn before_transfer(file: &[u8], head: &ChunkHeader, body_start: usize, end: usize, size: usize, budget: &mut usize, typed: &dyn Fn(&mut Cursor, &ChunkHeader) -> Option<Body>) -> Option<(Body, String)> {
    let body = &file[body_start..end];
    if body.len() > MOST_BODY || body.len().abs_diff(size) > MOST_SHIFT || body.len() == size {
        return None;
    }
    let shorter = body.len() < size;
    let k = body.len().abs_diff(size);
    // Shortened: a CR goes back before some LF. Lengthened: a CR before an LF comes out.
    let places: Vec<usize> = (0..body.len()).filter(|&i| body[i] == b'\n' && (shorter || (i > 0 && body[i - 1] == b'\r'))).collect();
    if places.len() < k || places.len() > MOST_PLACES {
        return None;
    }
    let mut found: Option<(Body, Vec<usize>)> = None;
    let mut chosen = Vec::with_capacity(k);
    let mut ambiguous = false;
    let mut spent = false;
    combinations(places.len(), k, &mut chosen, &mut |picks| {
        if *budget < size {
            spent = true;
            return false;
        }
        *budget -= size;
        let at: Vec<usize> = picks.iter().map(|&p| places[p]).collect();
        let mut candidate = file[body_start - CHUNK_HEADER_LEN..body_start].to_vec();
        let mut from = 0;
        for &i in &at {
            if shorter {
                candidate.extend_from_slice(&body[from..i]);
                candidate.push(b'\r');
                from = i;
            } else {
                candidate.extend_from_slice(&body[from..i - 1]);
                from = i;
            }
        }
        candidate.extend_from_slice(&body[from..]);
        let mut cur = Cursor::new(&candidate, CHUNK_HEADER_LEN, candidate.len(), (head.kind, head.id));
        if let Some(b) = typed(&mut cur, head).filter(|b| cur.at_end() && cur.forgiven.is_none() && plausible(b)) {
            if found.is_some() {
                ambiguous = true;
            }
            found = Some((b, at));
        }
        !ambiguous
    });
    let (b, at) = found.filter(|_| !ambiguous && !spent)?;
    let places: Vec<String> = at.iter().map(|&i| format!("byte {}", body_start + i)).collect();
    let how = if shorter { "a CR put back before the line feed at" } else { "the CR taken out before the line feed at" };
    Some((b, format!("{how} {}", places.join(", "))))
}

/// Calls `f` with each `k`-subset of `0..n` in order, while it returns true.
fn combinations(n: usize, k: usize, chosen: &mut Vec<usize>, f: &mut dyn FnMut(&[usize]) -> bool) -> bool {
    if chosen.len() == k {
        return f(chosen);
    }
    let from = chosen.last().map_or(0, |&l| l + 1);
    for i in from..n {
        chosen.push(i);
        let go_on = combinations(n, k, chosen, f);
        chosen.pop();
        if !go_on {
            return false;
        }
    }
    true
}

/// Whether a float is like a stored value rather than bytes read out of step: zero, or finite
/// and neither tiny (denormal-like) nor huge.
fn plain(x: f32) -> bool {
    x == 0.0 || (x.is_finite() && (1e-20..1e7).contains(&x.abs()))
}

/// A body read from bytes out of step by one or two shows it in its floats.
fn plausible(body: &Body) -> bool {
    match body {
        Body::Channel(c) => {
            c.keys.iter().all(|k| plain(k.time) && plain(k.acc) && k.value.iter().all(|&v| plain(v)) && k.tcb.is_none_or(|t| t.iter().all(|&v| plain(v))))
                && c.keys.windows(2).all(|w| w[0].time <= w[1].time)
        }
        Body::Material(m) => m.color.iter().chain(&[m.alpha, m.ka, m.ks, m.exp, m.ior]).all(|&v| plain(v)),
        _ => true,
    }
}

#[cfg(test)]
mod tests {
    use super::{before_transfer, combinations};
    use crate::model::*;

    #[test]
    fn a_shortened_chunk_reads_as_before_until_the_files_budget_is_spent() {
        // A Unit whose i16 was 0D 0A, made 0A by the transfer: the one way back reads. With no
        // budget left (a file that already spent it on other chunks), it is not tried.
        let mut file = b"Unit\0\0\x01\0\x07\0\0\0\0\0\0\0\x02\0\0\0".to_vec();
        file.push(b'\n');
        let head = ChunkHeader { kind: ChunkType(*b"Unit"), major: 0, minor: 1, id: 7, parent: 0 };
        let units = |cur: &mut super::Cursor, _: &ChunkHeader| cur.i16("units").ok().map(|units| Body::Unit(Unit { units }));
        let mut budget = 100;
        let (body, how) = before_transfer(&file, &head, 20, 21, 2, &mut budget, &units).expect("reads");
        assert_eq!(body, Body::Unit(Unit { units: 0x0a0d }));
        assert!(how.contains("byte 20"), "{how}");
        assert_eq!(budget, 98, "one way tried, its length spent");
        let mut spent = 1;
        assert!(before_transfer(&file, &head, 20, 21, 2, &mut spent, &units).is_none());
    }

    #[test]
    fn combinations_are_every_subset_once_in_order() {
        let mut seen = Vec::new();
        combinations(4, 2, &mut Vec::new(), &mut |c| {
            seen.push(c.to_vec());
            true
        });
        assert_eq!(seen, [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]]);
        let mut calls = 0;
        combinations(5, 1, &mut Vec::new(), &mut |_| {
            calls += 1;
            calls < 2
        });
        assert_eq!(calls, 2, "stops when told");
    }
}
