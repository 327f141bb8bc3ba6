//! The node prefix (name, local axes, transform) that `Grou`, `PolH`, `Lght`, `Came` and `Bone`
//! start with; and for `Came` and `Bone`, known only as far as that prefix, the bytes after it.

use super::cursor::Cursor;
use super::out::Out;
use crate::model::*;
use crate::Error;

pub fn read_prefix(cur: &mut Cursor) -> Result<NodePrefix, Error> {
    let name = cur.name()?;
    let axes = cur.axes()?;
    let transform = cur.transform()?;
    Ok(NodePrefix { name, axes, transform })
}

pub fn write_prefix(out: &mut Out, node: &NodePrefix) -> Result<(), Error> {
    out.name(&node.name)?;
    out.axes(&node.axes);
    out.transform(&node.transform);
    Ok(())
}

/// `Came` and `Bone`: the prefix, then bytes we keep without interpreting. Only possible when
/// the body's size is known.
pub fn read_rest(cur: &mut Cursor) -> Result<(NodePrefix, Vec<u8>), Error> {
    let node = read_prefix(cur)?;
    let rest = cur.take(cur.remaining(), "rest of the body")?.to_vec();
    Ok((node, rest))
}
