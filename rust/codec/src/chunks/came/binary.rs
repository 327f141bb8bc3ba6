//! `Came` in binary: the node prefix, then the bytes after it, kept. Its end comes from its
//! size alone (the walk refuses one of size -1).

use crate::binary::cursor::Cursor;
use crate::binary::node::{read_rest, write_prefix};
use crate::binary::out::Out;
use crate::model::{Camera, Flavour};
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<Camera, Error> {
    let (node, rest) = read_rest(cur)?;
    Ok(Camera { node, rest, rest_flavour: Flavour::Binary })
}

pub fn write(out: &mut Out, cam: &Camera) -> Result<(), Error> {
    write_prefix(out, &cam.node)?;
    out.bytes(&cam.rest);
    Ok(())
}
