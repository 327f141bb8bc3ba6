//! `Unit` in ASCII: one labelled line per field of [`FIELDS`] (`Units 2`).

use super::FIELDS;
use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::out::Out;
use crate::chunks::I16_LABELS;
use crate::error::Error;
use crate::model::Unit;

pub fn read(c: &mut Cursor) -> Result<Unit, Error> {
    Fields::new(c, Mode::Strict, I16_LABELS.as_slice()).i16s(&FIELDS).map(Unit::from_fields)
}

/// Field by field (see [`Fields`]); a field that does not read takes its default.
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Unit, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, I16_LABELS.as_slice());
    let v = f.i16s(&FIELDS).map(Unit::from_fields).expect("a tolerant read does not fail");
    (v, f)
}

pub fn write(o: &mut Out, v: &Unit) {
    o.i16_lines(&FIELDS, &v.fields());
}
