//! `Grou` in binary: the node prefix.

use crate::binary::cursor::Cursor;
use crate::binary::node::{read_prefix, write_prefix};
use crate::binary::out::Out;
use crate::model::Group;
use crate::Error;

pub fn read(cur: &mut Cursor) -> Result<Group, Error> {
    Ok(Group { node: read_prefix(cur)? })
}

pub fn write(out: &mut Out, g: &Group) -> Result<(), Error> {
    write_prefix(out, &g.node)
}
