//! `OLay` in binary: the i16s of [`FIELDS`] in order.

use super::FIELDS;
use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::Layer;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<Layer, Error> {
    cur.i16s(&FIELDS).map(Layer::from_fields)
}

pub fn write(out: &mut Out, v: &Layer) {
    for x in v.fields() {
        out.i16(x);
    }
}
