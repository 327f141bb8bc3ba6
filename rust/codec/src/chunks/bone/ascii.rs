//! `Bone` in ASCII: the node prefix, then the rest of the body as it came (see
//! [`read_prefixed`]).

use crate::ascii::cursor::Cursor;
use crate::ascii::fields::Fields;
use crate::ascii::node::{read_prefixed, read_prefixed_tolerant, write_prefixed};
use crate::ascii::out::Out;
use crate::error::Error;
use crate::model::Bone;

pub fn read(c: &mut Cursor) -> Result<Bone, Error> {
    let (node, rest, rest_flavour) = read_prefixed(c)?;
    Ok(Bone { node, rest, rest_flavour })
}

pub fn write(o: &mut Out, b: &Bone) -> Result<(), String> {
    write_prefixed(o, &b.node, &b.rest, b.rest_flavour)
}

pub fn read_tolerant<'c, 'a>(c: &'c mut Cursor<'a>) -> (Bone, Fields<'c, 'a>) {
    let (node, rest, rest_flavour, f) = read_prefixed_tolerant(c);
    (Bone { node, rest, rest_flavour }, f)
}
