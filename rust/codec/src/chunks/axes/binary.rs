//! `Axes` in binary: the local axes as the node prefix stores them (four vec3s).

use crate::binary::cursor::Cursor;
use crate::binary::out::Out;
use crate::model::LocalAxes;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<LocalAxes, Error> {
    cur.axes()
}

pub fn write(out: &mut Out, a: &LocalAxes) {
    out.axes(a);
}
