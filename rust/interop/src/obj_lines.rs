//! What tobj is given of an OBJ file. tobj refuses the whole file over one line it cannot read
//! (`vt 0.5`, which the OBJ document allows; `v 1 x 0`; a weight of 0; a face corner naming a
//! vertex the file lacks; `usemtl` without a name), and says only what kind of line it was, not
//! where. Each such line is made readable here, or left out, with a note that names it: a
//! forgiving reader keeps the rest of a 100,000-face file over one bad line.
//!
//! Index checks also keep tobj from computing with indices it does not check: it multiplies
//! an index by 3 unchecked, so one near 2^64 wraps past its own bounds check.

use std::borrow::Cow;

use crate::text_in::logical_lines;

pub struct Cleaned<'a> {
    /// The text for tobj, one logical line per line; borrowed when nothing had to change.
    pub text: Cow<'a, str>,
    /// A note per line changed or left out, naming it.
    pub notes: Vec<String>,
    /// Faces (`f` lines) tobj is given.
    pub faces: usize,
    /// The first face left out: its line and why.
    pub first_left_out: Option<(usize, String)>,
}

/// Notes kept, one per line; past them a count. A hostile 40 MB file of `v x` lines would
/// otherwise make 10 million notes, a gigabyte of text.
pub const MAX_NOTES: usize = 100;

#[derive(Default)]
struct Notes {
    list: Vec<String>,
    more: usize,
}

impl Notes {
    fn push(&mut self, note: String) {
        match self.list.len() < MAX_NOTES {
            true => self.list.push(note),
            false => self.more += 1,
        }
    }
}

enum Edit {
    Replace(String),
    Drop,
}

/// Which list a line adds to: positions, texture coordinates, normals.
fn list(word: Option<&str>) -> Option<usize> {
    ["v", "vt", "vn"].iter().position(|&kind| Some(kind) == word)
}

pub fn clean(text: &str) -> Cleaned<'_> {
    let mut totals = [0i64; 3];
    let mut continued = false;
    for (_, line) in logical_lines(text) {
        continued |= matches!(line, Cow::Owned(_));
        if let Some(k) = list(line.split_whitespace().next()) {
            totals[k] += 1;
        }
    }
    let mut counts = [0i64; 3];
    let (mut changed, mut notes, mut faces, mut first_left_out) = (false, Notes::default(), 0usize, None);
    // A face naming a vertex defined further down: tobj needs it defined before the object
    // ends (it refuses the file otherwise, naming no line).
    let mut ahead = false;
    for (n, line) in logical_lines(text) {
        let seen = look(&line, &totals, &mut counts);
        changed |= seen.edit.is_some();
        ahead |= seen.ahead;
        faces += usize::from(seen.face);
        if let Some(why) = seen.why {
            notes.push(format!("line {n}: {why}"));
        }
        if let (Some(why), None) = (seen.face_left_out, &first_left_out) {
            first_left_out = Some((n, why));
        }
    }
    // The edits are worked out again rather than kept: kept, a hostile file of bad lines would
    // hold a string per line.
    let text = if !changed && !continued && !ahead {
        Cow::Borrowed(text)
    } else {
        // With a face ahead of its vertices, every vertex line goes first and relative
        // (negative) indices become absolute, which reads as the file means.
        let (mut out, mut rest) = (String::with_capacity(text.len()), String::new());
        let mut counts = [0i64; 3];
        for (_, line) in logical_lines(text) {
            let first = line.split_whitespace().next();
            let seen = look(&line, &totals, &mut counts);
            let to = if ahead && list(first).is_none() { &mut rest } else { &mut out };
            match seen.edit {
                Some(Edit::Replace(with)) => to.push_str(&with),
                Some(Edit::Drop) => {}
                None if ahead && matches!(first, Some("f") | Some("l")) => to.push_str(&absolute(&line, &counts)),
                None => to.push_str(&line),
            }
            to.push('\n');
        }
        out.push_str(&rest);
        Cow::Owned(out)
    };
    let more = notes.more;
    let mut notes = notes.list;
    if more > 0 {
        notes.push(format!("{more} more lines were changed or left out in the same ways (the first {MAX_NOTES} are listed)"));
    }
    Cleaned { text, notes, faces, first_left_out }
}

/// What one logical line needs.
struct Seen {
    edit: Option<Edit>,
    /// Why it was changed or left out, for a note.
    why: Option<String>,
    /// A face tobj is given.
    face: bool,
    /// A face left out, and why.
    face_left_out: Option<String>,
    /// A corner names a vertex defined further down.
    ahead: bool,
}

/// What `line` needs, `counts` being how many of each list came before it (counted on).
fn look(line: &str, totals: &[i64; 3], counts: &mut [i64; 3]) -> Seen {
    let mut seen = Seen { edit: None, why: None, face: false, face_left_out: None, ahead: false };
    let mut words = line.split_whitespace();
    let first = words.next();
    if let Some(k) = list(first) {
        counts[k] += 1;
        // On the stack: this runs for every vertex line of the file.
        let (mut held, mut n) = ([""; 8], 0);
        for w in words.take(8) {
            (held[n], n) = (w, n + 1);
        }
        if let Some((edit, note)) = numbers(k, &held[..n]) {
            seen.edit = Some(edit);
            seen.why = note.map(|note| format!("`{}` {note}", line.trim()));
        }
        return seen;
    }
    match first {
        Some(kind @ ("f" | "l")) => match corners_in_range(words, totals, counts) {
            Ok(later) => (seen.face, seen.ahead) = (kind == "f", later),
            Err(why) => {
                seen.why = Some(format!("{why}; the {} is left out", if kind == "f" { "face" } else { "line" }));
                seen.face_left_out = (kind == "f").then_some(why);
                seen.edit = Some(Edit::Drop);
            }
        },
        Some("usemtl") if words.next().is_none() => {
            seen.why = Some("`usemtl` without a name; the faces after it keep the material before it".into());
            seen.edit = Some(Edit::Drop);
        }
        _ => {}
    }
    seen
}

/// The line tobj is given instead of a `v`, `vt` or `vn` line with `words` after its keyword,
/// and a note when what it says had to be assumed; `None` when tobj reads the line as it is.
fn numbers(k: usize, words: &[&str]) -> Option<(Edit, Option<&'static str>)> {
    let mut all = [None; 8];
    for (p, w) in all.iter_mut().zip(words) {
        *p = w.parse::<f32>().ok();
    }
    let parsed = &all[..words.len().min(8)];
    let need = [3, 2, 3][k];
    let whole = parsed.len() >= need && parsed[..need].iter().all(Option::is_some);
    let keyword = ["v", "vt", "vn"][k];
    // The first `need` numbers as written, 0 for each missing or unreadable one.
    let taken = |upto: usize| -> String {
        let mut s = String::from(keyword);
        for (i, word) in words.iter().chain(std::iter::repeat(&"0")).take(upto).enumerate() {
            s.push(' ');
            s.push_str(if parsed.get(i).copied().flatten().is_some() { word } else { "0" });
        }
        s
    };
    match k {
        0 => match (whole, parsed.len()) {
            (true, 3) => None,
            // A weight: tobj divides by it, as assimp does.
            (true, 4) if parsed[3].is_some_and(|w| w != 0.0 && w.is_finite()) => None,
            (true, 4) => Some((Edit::Replace(taken(3)), Some("has a weight of 0 or one that is not a number; it is left out"))),
            // Colours (x y z r g b): not carried, and tobj refuses a file where some vertices
            // have them and some do not.
            (true, 6) => Some((Edit::Replace(taken(3)), None)),
            (true, _) => Some((Edit::Replace(taken(3)), Some("has numbers past the position other than a weight or a colour; they are left out"))),
            (false, _) => Some((Edit::Replace(taken(3)), Some("is not a position of three numbers; what is missing or unreadable is taken as 0"))),
        },
        1 => match (whole, parsed.first()) {
            (true, _) => None,
            // `vt u`: the OBJ document's v defaults to 0.
            (false, Some(Some(_))) if parsed.len() == 1 => Some((Edit::Replace(taken(2)), None)),
            _ => Some((Edit::Replace(taken(2)), Some("is not a texture coordinate; what is missing or unreadable is taken as 0"))),
        },
        _ => match whole {
            true => None,
            false => Some((Edit::Replace(taken(3)), Some("is not a normal of three numbers; what is missing or unreadable is taken as 0"))),
        },
    }
}

/// A face or line with its relative (negative) indices made absolute, `counts` being how many
/// of each list were defined before it.
fn absolute(line: &str, counts: &[i64; 3]) -> String {
    let mut words = line.split_whitespace();
    let mut out = String::from(words.next().unwrap_or_default());
    for corner in words {
        out.push(' ');
        let fields: Vec<String> = corner
            .split('/')
            .enumerate()
            .map(|(k, f)| match f.parse::<i64>() {
                Ok(i) if i < 0 && k < 3 => (counts[k] + i + 1).to_string(),
                _ => f.to_string(),
            })
            .collect();
        out.push_str(&fields.join("/"));
    }
    out
}

/// Whether every corner of a face or line names a vertex, UV and normal the file defines: OBJ
/// indices are 1-based, or count back from the last one defined so far when negative. `Ok(true)`
/// when one is defined further down.
fn corners_in_range<'w>(words: impl Iterator<Item = &'w str>, totals: &[i64; 3], counts: &[i64; 3]) -> Result<bool, String> {
    let mut later = false;
    for corner in words {
        for (k, field) in corner.split('/').enumerate().take(3) {
            if field.is_empty() {
                continue;
            }
            let what = ["vertex", "texture coordinate", "normal"][k];
            let Ok(i) = field.parse::<i64>() else {
                return Err(format!("`{corner}` is not a face corner"));
            };
            if i == 0 || i > totals[k] {
                return Err(format!("the face corner `{corner}` names {what} {i}, but the file defines {}", totals[k]));
            }
            if i < -counts[k] {
                return Err(format!("the face corner `{corner}` names {what} {i}, but only {} are defined before this line", counts[k]));
            }
            later |= i > counts[k];
        }
    }
    Ok(later)
}

#[cfg(test)]
mod tests {
    use super::clean;

    #[test]
    fn lines_tobj_would_refuse_are_made_readable_or_left_out_each_with_a_note_naming_it() {
        let text = "v 0 0 0\nv 1 x 0\nv 1 1 0 0\nv 0 1 0 1 0.5 0.25\nv 2 2 2 2\nvt 0.5\nvt\nvn 0 0\nusemtl\nf 1 2 3\nf 0 1 2\nf 1 2 9\nl 1 2\n";
        let c = clean(text);
        assert_eq!(c.text, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 2 2\nvt 0.5 0\nvt 0 0\nvn 0 0 0\n\nf 1 2 3\n\n\nl 1 2\n");
        assert_eq!(c.faces, 1);
        assert_eq!(c.first_left_out, Some((11, "the face corner `0` names vertex 0, but the file defines 5".to_string())));
        let lines: Vec<&str> = c.notes.iter().map(|n| n.split(':').next().unwrap()).collect();
        // Not the colours (dropped silently: not carried) nor `vt 0.5` (allowed).
        assert_eq!(lines, ["line 2", "line 3", "line 7", "line 8", "line 9", "line 11", "line 12"]);
        assert!(c.notes[5].ends_with("the face is left out"), "{}", c.notes[5]);
    }

    #[test]
    fn faces_ahead_of_their_vertices_get_every_vertex_first_and_absolute_indices() {
        // The first object's face names vertices defined in the second: tobj ends the object at
        // `o b`, before they exist, and refused the file.
        let c = clean("o a\nf 1 2 3\no b\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf 1 -1 2\n");
        assert_eq!(c.text, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\no a\nf 1 2 3\no b\nf 1 2 3\nf 1 4 2\n");
        assert!(c.notes.is_empty());
    }

    #[test]
    fn past_a_hundred_notes_the_rest_are_counted() {
        let text = "v x\n".repeat(1000) + "f 1 2 3\n";
        let c = clean(&text);
        assert_eq!(c.notes.len(), super::MAX_NOTES + 1);
        assert!(c.notes[0].starts_with("line 1:") && c.notes[99].starts_with("line 100:"), "{}", c.notes[99]);
        assert!(c.notes[100].starts_with("900 more lines"), "{}", c.notes[100]);
    }

    #[test]
    fn a_file_tobj_reads_as_it_is_is_passed_on_as_it_is() {
        let text = "o a\nv 0 0 0\nv 1 0 0 1\nv 0 1 0\nvt 0 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 -1/1/1\n";
        let c = clean(text);
        assert!(matches!(c.text, std::borrow::Cow::Borrowed(_)));
        assert!(c.notes.is_empty());
    }
}
