//! `Grou` in ASCII: the node prefix (`Name`, local axes, `Transform`).

use crate::ascii::cursor::Cursor;
use crate::ascii::fields::{Fields, Mode};
use crate::ascii::node::{node_fields, read_node, write_node, NODE_LABELS};
use crate::ascii::out::Out;
use crate::error::Error;
use crate::model::Group;

pub fn read(c: &mut Cursor) -> Result<Group, Error> {
    read_node(c).map(|node| Group { node })
}

/// The prefix field by field, whatever is irregular (see [`Fields`]); for `Grou`, whose body is
/// only this.
pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Group, Fields<'c, 'a>) {
    let mut f = Fields::new(c, Mode::Tolerant, NODE_LABELS);
    let node = node_fields(&mut f);
    (Group { node }, f)
}

pub fn write(o: &mut Out, g: &Group) -> Result<(), String> {
    write_node(o, &g.node)
}
