//! A `PolH` whose strict read failed, read again so that one odd line never costs the mesh:
//! the node prefix field by field, then each list line by line up to the next label, whatever
//! its count says. A line that is not part of a list is skipped; numbers wrapped over two lines
//! still make one vertex; a face line with a missing `flags` or `mat` takes 0; corners are read
//! whatever blanks they hold. Each of these is a warning naming the line and what was assumed,
//! and only what cannot be read (a stray line, a partial vertex, a face without corners) is
//! left out, said so in its warning.

use crate::ascii::cursor::{show, Cursor};
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::node::node_fields;
use crate::error::WarningCode;
use crate::model::{Corner, FaceEntry, PolyMesh};
use crate::registry::fields::{polh_draw_flags, polh_radiosity};

const LABELS: &[&[u8]] = &[
    b"Name", b"center", b"x axis", b"y axis", b"z axis", b"Transform", b"World Vertices", b"Texture Vertices", b"Faces", b"DrawFlags",
    b"Radiosity Quality:",
];

/// The three lists, each with its label and the first word a hand edit is likely to leave of it.
const VERTICES: (&[u8], &[u8], &str) = (b"World Vertices", b"World", "vertex");
const UVS: (&[u8], &[u8], &str) = (b"Texture Vertices", b"Texture", "texture vertex");
const FACES: (&[u8], &[u8], &str) = (b"Faces", b"Faces", "face");

pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>, minor: u16) -> (PolyMesh, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, LABELS);
    let node = node_fields(&mut f);
    let n = section(&mut f, VERTICES);
    let vertices = numbers::<3>(&mut f, VERTICES, n);
    let n = section(&mut f, UVS);
    let uvs = numbers::<2>(&mut f, UVS, n);
    let n = section(&mut f, FACES);
    let (faces, corners) = face_list(&mut f, n);
    let draw_flags = tail(&mut f, b"DrawFlags", "the draw flags", polh_draw_flags(minor), minor, |c| c.u32("DrawFlags"));
    let radiosity_quality = tail(&mut f, b"Radiosity Quality:", "the radiosity quality", polh_radiosity(minor), minor, |c| c.i16("the radiosity quality"));
    (PolyMesh { node, vertices, uvs, faces, corners, draw_flags, radiosity_quality }, f)
}

/// A list's count as the file gives it, and where.
type Declared = (Option<usize>, usize);

/// Past a list's label and its count. `None` for the count when it is missing or unreadable
/// (the list is then read up to the next label all the same).
fn section(f: &mut Fields, (label, word, what): (&[u8], &[u8], &str)) -> Declared {
    let save = f.c.pos;
    f.c.skip_ws();
    let label_at = f.c.pos;
    f.c.pos = save;
    if !f.find_label(label, &format!("the {what} list")) {
        f.c.skip_ws();
        let at = f.c.pos;
        let rest = f.c.bytes();
        if rest.get(..word.len()).is_some_and(|w| w.eq_ignore_ascii_case(word)) {
            // `Texture Verts 4`: the label as a hand edit left it.
            let line = f.c.rest_of_line();
            let count = line.rsplit(|b| b.is_ascii_whitespace()).find(|t| !t.is_empty()).and_then(|t| std::str::from_utf8(t).ok()?.parse().ok());
            f.warn(WarningCode::SalvagedField, at, format!("`{}` taken for `{}`", show(line), show(label)));
            return (count, at);
        }
        f.warn(WarningCode::SalvagedField, at, format!("no `{}` line; what follows, up to the next label, is read as the {what} list", show(label)));
        return (None, at);
    }
    f.c.skip_blanks();
    let at = f.c.pos;
    let line = f.c.rest_of_line();
    match std::str::from_utf8(line).ok().and_then(|s| s.trim_ascii_end().parse::<usize>().ok()) {
        Some(n) => {
            f.read += 1;
            f.skip_repeats_of(label);
            (Some(n), at)
        }
        None => {
            f.warn(WarningCode::SalvagedField, at, format!("the {what} count `{}` does not read; the {what}s are counted as read", show(line)));
            (None, label_at)
        }
    }
}

/// Whether the line at the cursor starts the next section (a label, or a list label's first word).
fn at_section(f: &mut Fields) -> bool {
    if f.at_label() {
        return true;
    }
    let save = f.c.pos;
    f.c.skip_ws();
    let rest = f.c.bytes();
    f.c.pos = save;
    [VERTICES.1, UVS.1].iter().any(|w| rest.get(..w.len()).is_some_and(|h| h.eq_ignore_ascii_case(w)) && rest.get(w.len()).is_none_or(u8::is_ascii_whitespace))
}

/// Items of `K` numbers up to the next section. Numbers run on over line breaks (a vertex
/// wrapped by an editor is one vertex); a line that holds a word is skipped, unless the numbers
/// before the word complete an item (then only the word and what follows it are). A line that
/// does not read as an item, where the count says one more is, keeps its place in the list
/// ([`keep_places`]): faces name vertices and UVs by index, and leaving it out would move every
/// one after it.
fn numbers<const K: usize>(f: &mut Fields, (label, _, what): (&[u8], &[u8], &str), declared: Declared) -> Vec<[f32; K]> {
    let mut items = Vec::new();
    let mut unread: Vec<Unread> = Vec::new();
    let mut pending: Vec<f32> = Vec::with_capacity(K);
    let mut pending_at = f.c.pos;
    while !f.c.at_end() && !at_section(f) {
        let line_at = f.c.pos;
        // A face entry where numbers should be: the labels between were lost (a run of bytes
        // a damaged copy zeroed), and the faces begin here.
        if entry_word(f.c).is_some() {
            f.c.pos = line_at;
            break;
        }
        let mut line = Vec::new();
        while let Some(v) = f.c.number_token() {
            line.push(v);
        }
        f.c.skip_blanks();
        let word_at = f.c.pos;
        let rest = f.c.rest_of_line();
        // Past its count, a line that is not one whole item is no longer this list's: the next
        // list, whose label was lost (UV pairs after the vertices). Lines of whole items past a
        // count are a count gone stale, and kept.
        let blank = line.is_empty() && rest.is_empty();
        if declared.0.is_some_and(|n| items.len() + unread.len() >= n) && pending.is_empty() && !blank && (line.len() != K || !rest.is_empty()) {
            f.c.pos = line_at;
            break;
        }
        if !rest.is_empty() {
            if !line.is_empty() && (pending.len() + line.len()).is_multiple_of(K) {
                let shown = show(&rest[..rest.len().min(60)]);
                f.warn(WarningCode::SkippedText, word_at, format!("`{shown}` after a {what} is not part of it; skipped"));
            } else {
                let whole = &f.c.file()[line_at..word_at + rest.len()];
                let shown = show(&whole[..whole.len().min(60)]).to_string();
                // Numbers separated by commas or semicolons (another writer's, a hand edit's):
                // whole items, read as such.
                let separated = tokens(whole);
                if pending.is_empty() && !separated.is_empty() && separated.len().is_multiple_of(K) && separated.iter().all(Option::is_some) && whole.iter().any(|b| matches!(b, b',' | b';')) {
                    let values: Vec<f32> = separated.into_iter().flatten().collect();
                    items.extend(values.chunks_exact(K).map(|c| std::array::from_fn(|k| c[k])));
                    f.warn(WarningCode::SalvagedField, line_at, format!("`{shown}`: its numbers are separated by `,` or `;`, read as {} {what}(s)", values.len() / K));
                    f.read += 1;
                    continue;
                }
                if pending.is_empty() {
                    unread.push(Unread { index: items.len(), at: line_at, shown, tokens: tokens(whole) });
                } else {
                    f.warn(WarningCode::SkippedText, line_at, format!("`{shown}` is not a {what}; skipped"));
                }
                continue;
            }
        }
        // A whole item on its own line after numbers that made none: those were an item a
        // damaged line left short, not one an editor wrapped.
        if !pending.is_empty() && line.len() == K && rest.is_empty() {
            let short = &f.c.file()[pending_at..line_at];
            let shown = show(short.trim_ascii_end()).to_string();
            unread.push(Unread { index: items.len(), at: pending_at, shown, tokens: Vec::new() });
            pending.clear();
        }
        if pending.is_empty() {
            pending_at = line_at;
        }
        for v in line {
            pending.push(v);
            if pending.len() == K {
                items.push(std::array::from_fn(|k| pending[k]));
                pending.clear();
            }
        }
        f.read += 1;
    }
    if !pending.is_empty() {
        let short = &f.c.file()[pending_at..f.c.pos];
        unread.push(Unread { index: items.len(), at: pending_at, shown: show(short.trim_ascii_end()).to_string(), tokens: Vec::new() });
    }
    let items = keep_places(f, what, declared, items, unread);
    counted(f, label, what, declared, items.len());
    items
}

/// A line of a list that did not read as an item: where, as shown in a warning, and its words
/// (between blanks, commas and semicolons), each a number or not (empty when their places are
/// unknown).
struct Unread {
    index: usize,
    at: usize,
    shown: String,
    tokens: Vec<Option<f32>>,
}

fn tokens(line: &[u8]) -> Vec<Option<f32>> {
    line.split(|b| b.is_ascii_whitespace() || matches!(b, b',' | b';')).filter(|t| !t.is_empty()).map(number_word).collect()
}

/// A word that is a number as the list readers read one, MSVC's `-1.#IND00` and our
/// `nan:7fc00001` forms included, so that a damaged line's numbers keep what a whole line's
/// would.
fn number_word(word: &[u8]) -> Option<f32> {
    let mut c = Cursor::new(word, 0, word.len(), 1, None);
    c.f32().ok().filter(|_| c.pos == word.len())
}

/// When the items read and the lines that did not read make exactly the list's count, each such
/// line is an item damaged or mistyped in place: it keeps its index, with the numbers that read
/// where its words stand and the item before's for the rest. Otherwise they were lines that are
/// no items (notes, strays), and are skipped.
fn keep_places<const K: usize>(f: &mut Fields, what: &str, (declared, _): Declared, items: Vec<[f32; K]>, unread: Vec<Unread>) -> Vec<[f32; K]> {
    if unread.is_empty() {
        return items;
    }
    if declared != Some(items.len() + unread.len()) {
        for u in unread {
            if u.tokens.is_empty() {
                f.warn(WarningCode::SalvagedField, u.at, format!("`{}` makes no whole {what}; left out", u.shown));
            } else {
                f.warn(WarningCode::SkippedText, u.at, format!("`{}` is not a {what}; skipped", u.shown));
            }
        }
        return items;
    }
    let mut out = Vec::with_capacity(items.len() + unread.len());
    let mut read = items.into_iter();
    let mut taken = 0;
    for u in unread {
        out.extend(read.by_ref().take(u.index - taken));
        taken = u.index;
        // The neighbour an unreadable number is taken from: the item before, or for the first
        // the item after, so that the face keeps to the surface around it.
        let (neighbour, side) = match out.last() {
            Some(p) => (*p, "before"),
            None => (read.as_slice().first().copied().unwrap_or([0.0; K]), "after"),
        };
        let placed = u.tokens.len() == K;
        let value: [f32; K] = std::array::from_fn(|k| if placed { u.tokens[k].unwrap_or(neighbour[k]) } else { neighbour[k] });
        let fill = if !placed {
            format!("its numbers cannot be placed, so it is the {what} {side} it")
        } else {
            format!("what does not read taken from the {what} {side} it")
        };
        let shown_value = value.iter().map(|v| v.to_string()).collect::<Vec<_>>().join(" ");
        f.warn(
            WarningCode::SalvagedField,
            u.at,
            format!("`{}` is no whole {what}, but the list's count says it is one: kept in its place as {what} {} ({shown_value}; {fill}), so that the faces keep theirs", u.shown, out.len()),
        );
        out.push(value);
    }
    out.extend(read);
    out
}
/// A list whose count (stale after a hand edit) disagrees with what was read keeps what was read.
fn counted(f: &mut Fields, label: &[u8], what: &str, (declared, at): Declared, read: usize) {
    if let Some(n) = declared.filter(|&n| n != read) {
        f.warn(WarningCode::SalvagedField, at, format!("`{}` says {n}, but {read} {what}(s) were read; the {read} are kept", show(label)));
    }
}

/// Whether a `Face` or `Hole` entry starts at the cursor (any case); consumes the word.
fn entry_word(c: &mut Cursor) -> Option<bool> {
    let save = c.pos;
    c.skip_ws();
    let rest = c.bytes();
    for (word, hole) in [(&b"Face"[..], false), (b"Hole", true)] {
        if rest.get(..4).is_some_and(|h| h.eq_ignore_ascii_case(word)) && rest.get(4).is_none_or(|b| b.is_ascii_whitespace()) {
            c.pos += 4;
            return Some(hole);
        }
    }
    c.pos = save;
    None
}

fn face_list(f: &mut Fields, declared: Declared) -> (Vec<FaceEntry>, Vec<Corner>) {
    let (mut faces, mut corners) = (Vec::new(), Vec::new());
    while !f.c.at_end() && !f.at_label() {
        let at = f.c.pos;
        let Some(hole) = entry_word(f.c) else {
            f.skip_line("a face");
            continue;
        };
        let (count, flags, material) = entry_line(f, at, hole);
        let first_corner = corners.len() as u32;
        let read = corner_run(f, &mut corners);
        if read == 0 && count != Some(0) {
            f.warn(WarningCode::SalvagedField, at, "a face without one readable corner; left out".into());
            continue;
        }
        if let Some(n) = count.filter(|&n| n != read) {
            f.warn(WarningCode::SalvagedField, at, format!("`verts {n}`, but {read} corner(s) follow; the {read} are kept"));
        }
        let corner_count = u16::try_from(read).unwrap_or(u16::MAX);
        corners.truncate(first_corner as usize + usize::from(corner_count));
        let flags = if hole { flags | FaceEntry::HOLE } else { flags };
        faces.push(FaceEntry { flags, material, first_corner, corner_count });
        f.read += 1;
    }
    counted(f, FACES.0, FACES.2, declared, faces.len());
    (faces, corners)
}

/// The rest of a `Face verts 4 flags 0 mat 1` line: its words in any order and case. A face
/// without `flags` or `mat` takes 0 (the first material), said in a warning.
fn entry_line(f: &mut Fields, at: usize, hole: bool) -> (Option<usize>, u8, u16) {
    let line = f.c.rest_of_line();
    let mut words = line.split(|b| b.is_ascii_whitespace()).filter(|w| !w.is_empty()).peekable();
    let (mut count, mut flags, mut material, mut odd) = (None, None, None, Vec::new());
    while let Some(w) = words.next() {
        let value = |v: Option<&&[u8]>| v.and_then(|v| std::str::from_utf8(v).ok()?.parse::<i64>().ok());
        let slot: Option<&mut Option<i64>> = match w.to_ascii_lowercase().as_slice() {
            b"verts" => Some(&mut count),
            b"flags" => Some(&mut flags),
            b"mat" => Some(&mut material),
            _ => None,
        };
        match (slot, value(words.peek())) {
            (Some(slot), Some(v)) => {
                *slot = Some(v);
                words.next();
            }
            _ => odd.push(show(w)),
        }
    }
    if !odd.is_empty() {
        f.warn(WarningCode::SkippedText, at, format!("`{}` on a face line is not part of it; skipped", odd.join(" ")));
    }
    let count = count.and_then(|n| usize::try_from(n).ok());
    let flags = match flags.map(u8::try_from) {
        Some(Ok(v)) => v,
        None if hole => 0,
        _ => {
            f.warn(WarningCode::SalvagedField, at, "a face's flags are missing or out of range; assumed 0".into());
            0
        }
    };
    let material = match material.map(u16::try_from) {
        Some(Ok(v)) if !hole => v,
        None if hole => 0,
        _ if hole => {
            f.warn(WarningCode::SalvagedField, at, "a hole names a material, which holes do not have; left out".into());
            0
        }
        _ => {
            f.warn(WarningCode::SalvagedField, at, "a face's material index is missing or out of range; assumed 0 (the first material)".into());
            0
        }
    };
    (count, flags, material)
}

/// Corners `<v,uv>` (blanks allowed inside) up to the next entry or section; text that is no
/// corner is skipped with a warning. Returns how many were read.
fn corner_run(f: &mut Fields, corners: &mut Vec<Corner>) -> usize {
    let mut read = 0;
    loop {
        let save = f.c.pos;
        if f.c.at_end() || f.at_label() || entry_word(f.c).is_some() {
            f.c.pos = save;
            return read;
        }
        f.c.pos = save;
        f.c.skip_ws();
        let at = f.c.pos;
        match corner(f.c) {
            Some(k) => {
                corners.push(k);
                read += 1;
            }
            None => {
                f.c.pos = at;
                // Up to the next corner on this line, or the line's end.
                let rest = f.c.bytes();
                let line_len = rest.iter().position(|&b| b == b'\n').unwrap_or(rest.len()).max(1);
                let skip = rest[1..line_len].iter().position(|&b| b == b'<').map_or(line_len, |i| i + 1);
                let text = rest[..skip].trim_ascii_end();
                let shown = show(text);
                f.c.pos += skip;
                // Its vertex read, its UV index not (`<12,1x>`): the face keeps its shape, with
                // the UV of the corner before it in the face (none for a first corner).
                if let Some(vertex) = vertex_of(text) {
                    let uv = if read > 0 { corners.last().map_or(-1, |c| c.uv) } else { -1 };
                    corners.push(Corner { vertex, uv });
                    read += 1;
                    let whose = if uv >= 0 { "the UV of the corner before it" } else { "no UV" };
                    f.warn(WarningCode::SalvagedField, at, format!("`{shown}`: vertex {vertex} read, its UV index not; the corner is kept with {whose}"));
                    continue;
                }
                f.warn(WarningCode::SkippedText, at, format!("`{shown}` is not a face corner; skipped"));
            }
        }
    }
}

/// `<12,34>`, `< 12 , 34 >`.
/// The vertex index of a corner whose UV index does not read: `<`, the index, then `,`, `>`
/// or a blank.
fn vertex_of(text: &[u8]) -> Option<i32> {
    let rest = text.strip_prefix(b"<")?.trim_ascii_start();
    // The same integer reader as a whole corner's (`12.0` is 12).
    let mut c = Cursor::new(rest, 0, rest.len(), 1, None);
    let vertex = c.int().ok()?;
    if !rest.get(c.pos).is_some_and(|&b| b == b',' || b == b'>' || b.is_ascii_whitespace()) {
        return None;
    }
    i32::try_from(vertex).ok().filter(|v| *v >= 0)
}

fn corner(c: &mut Cursor) -> Option<Corner> {
    if let Some((vertex, uv)) = c.corner() {
        return Some(Corner { vertex, uv });
    }
    let index = |c: &mut Cursor| {
        c.skip_blanks();
        let v = c.int().ok()?;
        i32::try_from(v).ok()
    };
    let sym = |c: &mut Cursor, s: u8| {
        c.skip_blanks();
        (c.bytes().first() == Some(&s)).then(|| c.pos += 1)
    };
    sym(c, b'<')?;
    let vertex = index(c)?;
    sym(c, b',')?;
    let uv = index(c)?;
    sym(c, b'>')?;
    Some(Corner { vertex, uv })
}

/// `DrawFlags` / `Radiosity Quality:`, held as the version says: missing where the version has
/// it, 0 is assumed; present where it has not, it stays in the text only.
fn tail<T: std::fmt::Debug + Default>(f: &mut Fields, label: &[u8], what: &str, stored: bool, minor: u16, read: impl FnOnce(&mut Cursor) -> Result<T, crate::Error>) -> Option<T> {
    if stored {
        return Some(f.field(label, what, T::default(), read).expect("a tolerant read does not fail"));
    }
    let at = f.c.pos;
    let v = f.optional(label, what, read).expect("a tolerant read does not fail");
    if v.is_some() {
        f.warn(WarningCode::SalvagedField, at, format!("PolH V0.{minor:02} has no {what}; it stays in the text, a conversion leaves it out"));
    }
    None
}
