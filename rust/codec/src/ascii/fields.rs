//! Labelled fields (`rgb 1,1,1`, `Shader class: color`) read in one of two modes.
//!
//! Strict: the layout exactly as trueSpace writes it; the first surprise is an error, and the
//! chunk is read again tolerantly. Tolerant (real files, often edited by hand): a field whose
//! label is not where expected is looked for further on, up to the next label the chunk knows;
//! a value that does not read takes a default; text that matches nothing is skipped. Each of
//! these is a warning naming the field, its line and what was assumed, so a material is never
//! lost for one odd line. Harmless irregularities that a rewrite would still change (a blank
//! after a counted path, a wrapped hex dump) are only noted, for the conversion's warning.

use crate::WarningCode;
use super::cursor::{show, Cursor};
use crate::chunks::I16Field;
use crate::error::{Error, Warning};

#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Strict,
    Tolerant,
}

pub struct Fields<'c, 'a> {
    pub c: &'c mut Cursor<'a>,
    pub mode: Mode,
    /// Every label of the chunk type: where a search for a missing field stops.
    labels: &'static [&'static [u8]],
    pub warnings: Vec<Warning>,
    /// What a typed rewrite changes, one phrase each (loud and quiet ones).
    pub normalised: Vec<String>,
    /// Fields that were read as written: a tolerant read with none keeps the chunk as text.
    pub read: usize,
    /// The label a tolerant search found last (its index in `labels`): a line with it again
    /// where the next field is looked for repeats the field just read (a line pasted twice).
    last: Option<usize>,
}

impl<'c, 'a> Fields<'c, 'a> {
    pub fn new(c: &'c mut Cursor<'a>, mode: Mode, labels: &'static [&'static [u8]]) -> Fields<'c, 'a> {
        Fields { c, mode, labels, warnings: Vec::new(), normalised: Vec::new(), read: 0, last: None }
    }

    pub fn tolerant(&self) -> bool {
        self.mode == Mode::Tolerant
    }

    /// A warning at byte `at` that also goes into the list of what was normalised.
    pub fn warn(&mut self, code: WarningCode, at: usize, message: String) {
        let place = self.c.place_at(at);
        self.normalised.push(format!("line {}: {message}", place.line));
        self.warnings.push(Warning { code, place, message });
    }

    /// An irregularity that loses nothing (no warning on reading; named when converting).
    pub fn quiet(&mut self, at: usize, what: &str) {
        let line = self.c.place_at(at).line;
        self.normalised.push(format!("line {line}: {what}"));
    }

    /// `label` and hex bytes. Strict: one line of hex, as trueSpace writes it. Tolerant: wrapped
    /// anywhere (a quiet note).
    pub fn hex(&mut self, label: &[u8], what: &str) -> Result<Vec<u8>, Error> {
        if !self.tolerant() {
            return self.field(label, what, Vec::new(), |c| c.hex_line());
        }
        let at = self.c.pos;
        let (bytes, wrapped) = self.field(label, what, (Vec::new(), false), |c| c.hex_dump())?;
        if wrapped {
            self.quiet(at, &format!("the line breaks inside {what}'s hex dump dropped"));
        }
        Ok(bytes)
    }

    /// One labelled line per i16 field, in order (`Units 2`).
    pub fn i16s<const N: usize>(&mut self, fields: &[I16Field; N]) -> Result<[i16; N], Error> {
        let mut v = [0; N];
        for (field, slot) in fields.iter().zip(v.iter_mut()) {
            *slot = self.field(field.label.as_bytes(), field.what, field.default, |c| c.i16(field.what))?;
        }
        Ok(v)
    }

    /// `label value`. Strict: the label must come next. Tolerant: see the module comment.
    pub fn field<T: std::fmt::Debug>(&mut self, label: &[u8], what: &str, default: T, read: impl FnOnce(&mut Cursor<'a>) -> Result<T, Error>) -> Result<T, Error> {
        if self.mode == Mode::Strict {
            self.c.expect(label)?;
            return read(self.c);
        }
        if !self.find(label, what) {
            let at = self.token_start();
            self.warn(WarningCode::SalvagedField, at, format!("no `{}` ({what}) where it belongs; assumed {default:?}", show(label)));
            return Ok(default);
        }
        self.value(label, what, default, read)
    }

    /// `label a,b,c`: N numbers. Tolerant: `;` or blanks between them are read too, with a
    /// warning (the colour is plain to read; a default would lose it).
    pub fn list<const N: usize>(&mut self, label: &[u8], what: &str, default: [f32; N]) -> Result<[f32; N], Error> {
        if self.mode == Mode::Strict {
            return self.field(label, what, default, |c| c.f32_list::<N>());
        }
        let at = std::cell::Cell::new(0usize);
        let (v, irregular) = self.field(label, what, (default, false), |c| {
            at.set(c.pos);
            c.f32_list_loose::<N>()
        })?;
        if irregular {
            self.warn(WarningCode::SalvagedField, at.get(), format!("{what} (`{}`): numbers not separated by commas; read as {v:?}", show(label)));
        }
        Ok(v)
    }

    /// `label value` that may be absent (`kd`, `reserved`, `Flags:`): `None` when the label is
    /// not next. A value that does not read is an error (strict) or `None` with a warning.
    pub fn optional<T>(&mut self, label: &[u8], what: &str, read: impl FnOnce(&mut Cursor<'a>) -> Result<T, Error>) -> Result<Option<T>, Error> {
        if !self.eat(label) {
            return Ok(None);
        }
        if self.mode == Mode::Strict {
            return read(self.c).map(Some);
        }
        let at = self.c.pos;
        match read(self.c) {
            Ok(v) => {
                self.read += 1;
                Ok(Some(v))
            }
            Err(e) => {
                self.c.pos = at;
                self.warnings.push(Warning { code: WarningCode::SalvagedField, place: e.place, message: format!("{what} (`{}`): {}; left out", show(label), e.message) });
                self.normalised.push(format!("line {}: {what} left out", e.place.line));
                self.skip_value();
                Ok(None)
            }
        }
    }

    /// The value after a label already consumed.
    pub fn value<T: std::fmt::Debug>(&mut self, label: &[u8], what: &str, default: T, read: impl FnOnce(&mut Cursor<'a>) -> Result<T, Error>) -> Result<T, Error> {
        if self.mode == Mode::Strict {
            return read(self.c);
        }
        let at = self.c.pos;
        match read(self.c) {
            Ok(v) => {
                self.read += 1;
                Ok(v)
            }
            Err(e) => {
                self.c.pos = at;
                let message = format!("{what} (`{}`): {}; assumed {default:?}", show(label), e.message);
                self.normalised.push(format!("line {}: {message}", e.place.line));
                self.warnings.push(Warning { code: WarningCode::SalvagedField, place: e.place, message });
                self.skip_value();
                Ok(default)
            }
        }
    }

    /// A block of numbers after its label (a `Transform`'s 16): `slots` holds the defaults and
    /// gets the values; `name(k)` names slot `k` for messages. Tolerant: a line that starts with
    /// no number (a note) is skipped; a word where a number belongs keeps that slot's default; a
    /// block cut short by the next label keeps the defaults of the rest.
    pub fn numbers(&mut self, what: &str, slots: &mut [f32], name: impl Fn(usize) -> String) -> Result<(), Error> {
        if self.mode == Mode::Strict {
            for v in slots.iter_mut() {
                *v = self.c.f32()?;
            }
            return Ok(());
        }
        // Its label's line pasted twice (`Transform` twice): the block starts after the repeat.
        if let Some(label) = self.last.map(|k| self.labels[k]) {
            self.skip_repeats_of(label);
        }
        let mut k = 0;
        while k < slots.len() {
            self.c.skip_ws();
            if self.c.pos >= self.c.end || self.at_label() {
                break;
            }
            let at = self.c.pos;
            if let Some(v) = self.c.number_token() {
                slots[k] = v;
                k += 1;
                self.read += 1;
                continue;
            }
            let file = self.c.file();
            let line_start = file[..at].iter().rev().find(|b| !matches!(b, b' ' | b'\t' | b'\r')).is_none_or(|&b| b == b'\n');
            if line_start {
                self.skip_line(&format!("part of {what}"));
                continue;
            }
            while self.c.pos < self.c.end && !file[self.c.pos].is_ascii_whitespace() {
                self.c.pos += 1;
            }
            let message = format!("{}: `{}` is not a number; assumed {:?}", name(k), show(&file[at..self.c.pos]), slots[k]);
            self.warn(WarningCode::SalvagedField, at, message);
            k += 1;
        }
        if k < slots.len() {
            let at = self.c.pos;
            self.warn(WarningCode::SalvagedField, at, format!("{what} ends after {k} of its {} numbers; {} on assumed {:?}", slots.len(), name(k), &slots[k..]));
        }
        Ok(())
    }

    /// Tolerant: the line at the cursor matched nothing expected; it is skipped with a warning.
    pub fn skip_line(&mut self, expected: &str) {
        self.c.skip_ws();
        let at = self.c.pos;
        let line = self.c.rest_of_line();
        let shown: String = show(&line[..line.len().min(60)]);
        self.warn(WarningCode::SkippedText, at, format!("`{shown}` is not {expected}; skipped"));
    }

    fn token_start(&mut self) -> usize {
        let save = self.c.pos;
        self.c.skip_ws();
        let at = self.c.pos;
        self.c.pos = save;
        at
    }

    /// Whether a label of this chunk type starts at `p` (and ends at a word boundary). A
    /// tolerant read takes it in any case (`World vertices`, `RGB`), and with more blanks or tabs
    /// between its words (`Shader  class:`).
    fn label_at(&self, p: usize, label: &[u8]) -> bool {
        self.label_len_at(p, label).is_some()
    }

    /// How many bytes of the file at `p` the label takes, if it is there (see [`Fields::label_at`]).
    fn label_len_at(&self, p: usize, label: &[u8]) -> Option<usize> {
        let s = &self.c.file()[p.min(self.c.end)..self.c.end];
        let n = if self.mode == Mode::Tolerant { loose_label_len(s, label)? } else { s.starts_with(label).then_some(label.len())? };
        let ends_word = matches!(label.last(), Some(b':' | b'#'));
        (ends_word || s.get(n).is_none_or(|b| b.is_ascii_whitespace())).then_some(n)
    }

    /// Tolerant: whether `label` comes next (after white space), as [`Fields::label_at`] reads
    /// labels; nothing is consumed.
    pub fn at(&mut self, label: &[u8]) -> bool {
        let save = self.c.pos;
        self.c.skip_ws();
        let found = self.label_at(self.c.pos, label);
        self.c.pos = save;
        found
    }

    /// Tolerant: moves past `label` if it comes before any other label of the chunk, skipping
    /// (with a warning) what lies before it. False, cursor unmoved, when it does not.
    fn find(&mut self, label: &[u8], what: &str) -> bool {
        let save = self.c.pos;
        self.c.skip_ws();
        let mut first = self.c.pos;
        let file = self.c.file();
        let mut p = first;
        // Lines that repeat the one before them or the field just read: where, and their label.
        let mut repeats: Vec<(usize, usize, usize)> = Vec::new();
        // A line that starts with no label is a stray line (a note left by hand): passed over
        // whole, whatever words it holds.
        let mut line_start = file[..first].iter().rev().find(|b| !matches!(b, b' ' | b'\t' | b'\r')).is_none_or(|&b| b == b'\n');
        while p < self.c.end {
            if line_start && !self.labels.iter().any(|l| self.label_at(p, l)) {
                while p < self.c.end && file[p] != b'\n' {
                    p += 1;
                }
            } else if let Some(n) = self.label_len_at(p, label) {
                self.note_case(p, label, n);
                if p > first {
                    let skipped = show(&file[first..p.min(first + 60)]);
                    self.warn(WarningCode::SkippedText, first, format!("`{}` before {what} (`{}`) is not part of it; skipped", skipped.trim_end(), show(label)));
                }
                self.c.pos = p + n;
                self.last = self.labels.iter().position(|l| l.eq_ignore_ascii_case(label));
                // Said only now: a search that finds nothing passes over them unsaid (the next
                // one may pass over them again).
                for (at, end, k) in repeats {
                    let repeat = show(&file[at..end.min(at + 60)]);
                    self.warn(WarningCode::SkippedText, at, format!("`{}` repeats the {} just read; the first is kept, this line skipped", repeat.trim_end(), show(self.labels[k])));
                }
                return true;
            } else if let Some(k) = self.labels.iter().position(|l| self.label_at(p, l)) {
                if !(line_start && (self.last == Some(k) || repeats_line_before(file, p))) {
                    break;
                }
                // The field just read, again: the first is kept, the repeat passed over (and
                // kept with the chunk's text), and the search goes on.
                let end = file[p..self.c.end].iter().position(|&b| b == b'\n').map_or(self.c.end, |i| p + i);
                repeats.push((p, end, k));
                if p == first {
                    first = (end + 1).min(self.c.end);
                }
                p = end;
                continue;
            }
            while p < self.c.end && !file[p].is_ascii_whitespace() {
                p += 1;
            }
            line_start = false;
            while p < self.c.end && file[p].is_ascii_whitespace() {
                line_start |= file[p] == b'\n';
                p += 1;
            }
        }
        self.c.pos = save;
        false
    }

    /// Tolerant: a label written in another case or with other blanks than trueSpace's (`n`
    /// bytes at `p`) is read, and said.
    fn note_case(&mut self, p: usize, label: &[u8], n: usize) {
        let written = &self.c.file()[p..p + n];
        if written != label {
            let message = format!("`{}` read as `{}`", show(written), show(label));
            self.warn(WarningCode::SalvagedField, p, message);
        }
    }

    /// `label` next (after white space), in any case when tolerant: consumed, true.
    pub fn eat(&mut self, label: &[u8]) -> bool {
        if self.mode == Mode::Strict {
            return self.c.eat(label);
        }
        let save = self.c.pos;
        self.c.skip_ws();
        let p = self.c.pos;
        if let Some(n) = loose_label_len(self.c.bytes(), label) {
            self.note_case(p, label, n);
            self.c.pos = p + n;
            self.last = self.labels.iter().position(|l| l.eq_ignore_ascii_case(label));
            return true;
        }
        self.c.pos = save;
        false
    }

    /// Tolerant: past lines that start with `label` again right after its field was read (a
    /// list's label and count pasted twice), each with a warning; the first is kept.
    pub fn skip_repeats_of(&mut self, label: &[u8]) {
        loop {
            let save = self.c.pos;
            self.c.skip_ws();
            let p = self.c.pos;
            if self.mode == Mode::Strict || !self.label_at(p, label) {
                self.c.pos = save;
                return;
            }
            let line = self.c.rest_of_line();
            let repeat = show(&line[..line.len().min(60)]);
            self.warn(WarningCode::SkippedText, p, format!("`{}` repeats the {} just read; the first is kept, this line skipped", repeat.trim_end(), show(label)));
        }
    }

    /// Past their count, items that are the one before them again (lines pasted twice): each
    /// `repeats` entry is an item's index (in increasing order), where its line starts and the
    /// line. The last ones are dropped until the count is met, each with a warning; the first of
    /// each is kept. One pass: a hostile file may hold millions of them.
    pub fn drop_repeats<T>(&mut self, items: &mut Vec<T>, repeats: Vec<(usize, usize, &[u8])>, count: usize, what: &str) {
        let extra = items.len().saturating_sub(count).min(repeats.len());
        let dropped = &repeats[repeats.len() - extra..];
        for &(_, at, line) in dropped {
            let shown = show(&line[..line.len().min(60)]);
            self.warn(WarningCode::SkippedText, at, format!("`{}` repeats the {what} before it; the first is kept, this line skipped", shown.trim_end()));
        }
        let mut next = dropped.iter().map(|r| r.0).peekable();
        let mut k = 0;
        items.retain(|_| {
            let drop = next.next_if_eq(&k).is_some();
            k += 1;
            !drop
        });
    }

    /// Whether a label of this chunk type comes next (after white space); nothing is consumed.
    pub fn at_label(&mut self) -> bool {
        let save = self.c.pos;
        self.c.skip_ws();
        let p = self.c.pos;
        self.c.pos = save;
        self.labels.iter().any(|l| self.label_at(p, l))
    }

    /// Public form of the tolerant search for a label: see [`Fields::field`].
    pub fn find_label(&mut self, label: &[u8], what: &str) -> bool {
        if self.mode == Mode::Strict {
            return self.c.eat(label);
        }
        self.find(label, what)
    }

    /// After a value that did not read: past its tokens, up to the next label or the line's end.
    fn skip_value(&mut self) {
        let file = self.c.file();
        loop {
            self.c.skip_blanks();
            let p = self.c.pos;
            if p >= self.c.end || matches!(file[p], b'\n' | b'\r') || self.labels.iter().any(|l| self.label_at(p, l)) {
                return;
            }
            while self.c.pos < self.c.end && !file[self.c.pos].is_ascii_whitespace() {
                self.c.pos += 1;
            }
            // A form feed or vertical tab is white space that `skip_blanks` leaves: step over
            // it, or this loop never ends (found by fuzzing).
            if self.c.pos == p {
                self.c.pos += 1;
            }
        }
    }
}

/// Whether the line at `p` (past its leading blanks) is the line before it again, blanks aside:
/// a line pasted twice, whichever labels it holds (`shader: phong  facet: auto40`).
fn repeats_line_before(file: &[u8], p: usize) -> bool {
    let Some(nl) = file[..p].iter().rposition(|&b| b == b'\n') else { return false };
    let before_start = file[..nl].iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let end = file[p..].iter().position(|&b| b == b'\n').map_or(file.len(), |i| p + i);
    file[before_start..nl].trim_ascii() == file[p..end].trim_ascii()
}

/// How many bytes at the start of `s` read as `label` in any case, each blank in the label
/// standing for one or more blanks or tabs (`Shader  class:`, `World\tVertices`).
fn loose_label_len(s: &[u8], label: &[u8]) -> Option<usize> {
    let mut i = 0;
    for &l in label {
        if l == b' ' {
            let run = s.get(i..)?.iter().take_while(|&&c| c == b' ' || c == b'\t').count();
            if run == 0 {
                return None;
            }
            i += run;
        } else {
            if !s.get(i)?.eq_ignore_ascii_case(&l) {
                return None;
            }
            i += 1;
        }
    }
    Some(i)
}
