//! Where a binary chunk's body ends when the file is damaged: a size that no longer leads to a
//! chunk header (a text-mode transfer, bytes a bad copy lost or added) is looked past for the
//! nearest known header, and a header whose type is garbage is explained by one a few bytes off.

use super::read::decode;
use super::{known_type, known_version, plausible_header, CHUNK_HEADER_LEN};
use crate::model::*;
use crate::{Error, ErrorKind, Place, Warning, WarningCode};

/// Where the body of a chunk whose size says it ends at `end` really ends. A body a few bytes
/// shorter or longer than its size, with a real chunk header right there instead of at `end`,
/// is the mark of a text-mode transfer inside the file (CR LF made LF or the reverse; a whole
/// file made CR LF is undone before, in transfer.rs): the body is taken to that header, with a
/// `stale-size` warning, and the walk goes on. Such a body rarely matches its layout any more:
/// a mesh is read past the damage, a small chunk as it was before the transfer when only one
/// way reads (`untransfer`), and any other kept as it is (`undecoded-chunk`), the rest of the
/// file read. The damaged dwarf of the corpus opens whole, where it was refused.
pub(super) fn resync(bytes: &[u8], body_start: usize, end: usize, head: &ChunkHeader, size: u32, warnings: &mut Vec<Warning>) -> usize {
    let chunk = (head.kind, head.id);
    // A known header where the size says, or the file's end: nothing to look for. (A type we do
    // not know there is looked past too, but kept when no known header is near.)
    if end == bytes.len() || bytes.len() < end + 4 || known_header_at(bytes, end) {
        return end;
    }
    let Some((p, shift)) = shifted_header(bytes, end, Some(body_start)) else { return end };
    // A header further on than a text-mode transfer shifts one is as well the next chunk's,
    // damaged, with a real one after it (kept as damage, in `past_damage`): this body is taken
    // to be longer than its size says only when it does not read exactly to its size.
    if shift > 8 {
        let (mut scratch, mut impossible) = (Vec::new(), None);
        let exact = known_version(head.kind, head.major, head.minor)
            && matches!(decode(bytes, head, body_start, Some(end), &mut scratch, &mut impossible), Ok((body, _, None)) if !matches!(body, Body::Raw(_)));
        if exact || !known_type(head.kind) {
            return end;
        }
    }
    let k = shift.unsigned_abs();
    let how = if shift < 0 { "earlier" } else { "later" };
    warnings.push(Warning {
        code: WarningCode::StaleSize,
        place: Place { chunk: Some(chunk), offset: (body_start - CHUNK_HEADER_LEN) as u64, ..Place::default() },
        message: format!(
            "its size says {size} bytes, but the next chunk header starts {k} byte{} {how}, at byte {p}: {}; the chunk is read to there",
            plural(k),
            damage(shift)
        ),
    });
    p
}

/// Whether a chunk header of a type we know starts at `p`.
pub(super) fn known_header_at(bytes: &[u8], p: usize) -> bool {
    plausible_header(bytes, p) && p + CHUNK_HEADER_LEN <= bytes.len() && known_type(ChunkType([bytes[p], bytes[p + 1], bytes[p + 2], bytes[p + 3]]))
}

/// How far off its size a body's end is looked for: a disk sector, the most a bad copy loses or
/// adds in one place that a reader can hope to step over, when what lies at `at` is no chunk
/// header at all; 8 bytes (a text-mode transfer shifts a small chunk by a byte or a few) when
/// it is one, of a type we do not know, which may well be the next chunk.
const SHIFT_WINDOW: usize = 512;

/// The nearest known chunk header up to [`SHIFT_WINDOW`] (or 8) bytes before or after `at`
/// (before only from `lowest` on, and not at all without it), earlier first at each distance:
/// where it starts, and how far off (negative when earlier).
fn shifted_header(bytes: &[u8], at: usize, lowest: Option<usize>) -> Option<(usize, isize)> {
    let window = if crate::binary::plausible_header(bytes, at) { 8 } else { SHIFT_WINDOW };
    (1..=window).find_map(|k| {
        let earlier = at.checked_sub(k).filter(|&p| lowest.is_some_and(|low| p >= low) && known_header_at(bytes, p));
        earlier.map(|p| (p, -(k as isize))).or_else(|| known_header_at(bytes, at + k).then_some((at + k, k as isize)))
    })
}

/// What a body `shift` bytes off its size says happened to the file: a few bytes, a text-mode
/// transfer (one per line break it met); more, bytes lost or added by a bad copy.
fn damage(shift: isize) -> &'static str {
    match (shift < 0, shift.unsigned_abs() <= 8) {
        (true, true) => "the file looks damaged by a text-mode transfer that turned CR LF into LF",
        (false, true) => "the file looks damaged by a text-mode transfer that turned LF into CR LF",
        (true, false) => "bytes look lost from it (a bad copy)",
        (false, false) => "bytes look added to it (a bad copy)",
    }
}

pub(super) fn plural(k: usize) -> &'static str {
    if k == 1 { "" } else { "s" }
}

/// The error for a header whose type is not four printable characters. The usual cause is that
/// the body before it was not as long as its size said (a text-mode transfer that turned CR LF
/// into LF, or the reverse): look for a real header a few bytes off and say so.
pub(super) fn garbage_header(bytes: &[u8], pos: usize, prev: Option<(ChunkType, u32, u64)>) -> Error {
    let shown = ChunkType([bytes[pos], bytes[pos + 1], bytes[pos + 2], bytes[pos + 3]]).display();
    let hint = match shifted_header(bytes, pos, prev.map(|(_, _, off)| off as usize + 21)) {
        Some((p, shift)) if shift < 0 => {
            let k = shift.unsigned_abs();
            format!(
                "; a {} chunk header starts {k} byte{} earlier, at byte {p}, so this chunk's body is {k} byte{} shorter than its size field says: {}",
                String::from_utf8_lossy(&bytes[p..p + 4]),
                plural(k),
                plural(k),
                damage(shift)
            )
        }
        Some((p, shift)) => format!(
            "; a {} chunk header starts {} byte{} later, at byte {p}, so this chunk's body is longer than its size field says: {}",
            String::from_utf8_lossy(&bytes[p..p + 4]),
            shift,
            plural(shift.unsigned_abs()),
            damage(shift)
        ),
        None => String::new(),
    };
    let (chunk, what) = match prev {
        Some((kind, id, off)) => (
            Some((kind, id)),
            format!("the body of this chunk (header at byte {off}) runs into a damaged chunk header at byte {pos}, of type \"{shown}\""),
        ),
        None => (None, format!("the first chunk header, at byte {pos}, has the garbage type \"{shown}\"")),
    };
    Error::new(ErrorKind::BadChunkHeader, Place { chunk, offset: pos as u64, ..Place::default() }, format!("{what}{hint}"))
}

