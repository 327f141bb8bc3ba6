//! `ObRQ` in binary: the i16s of [`FIELDS`] in order.

use super::FIELDS;
use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::RadiosityQuality;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<RadiosityQuality, Error> {
    cur.i16s(&FIELDS).map(RadiosityQuality::from_fields)
}

pub fn write(out: &mut Out, v: &RadiosityQuality) {
    for x in v.fields() {
        out.i16(x);
    }
}
