//! Whether a file read in one flavour can be written in the other as it is. The viewer's
//! ASCII/binary toggle and `info` need to know at open time, not when a download fails: each
//! reader's result is checked against the other flavour's writer, chunk by chunk.

use crate::model::{Chunk, File, Flavour};
use crate::{ascii, binary, Place, Warning, WarningCode};

/// The other flavour.
pub fn other(flavour: Flavour) -> Flavour {
    match flavour {
        Flavour::Ascii => Flavour::Binary,
        Flavour::Binary => Flavour::Ascii,
    }
}

/// Whether `flavour`'s writer writes this chunk as it is; `Err` says what it would drop or refuse.
pub fn check_chunk(chunk: &Chunk, flavour: Flavour) -> Result<(), String> {
    match flavour {
        Flavour::Ascii => ascii::check_chunk(chunk),
        Flavour::Binary => binary::check_chunk(chunk),
    }
}

/// A `flavour-bound` warning for every chunk that `flavour` cannot hold as it is.
pub fn bound_chunks(file: &File, flavour: Flavour) -> Vec<Warning> {
    let name = match flavour {
        Flavour::Ascii => "ASCII",
        Flavour::Binary => "binary",
    };
    let mut bound: Vec<Warning> = file
        .chunks
        .iter()
        .filter_map(|c| {
            let why = check_chunk(c, flavour).err()?;
            let h = &c.header;
            let place = Place {
                chunk: Some((h.kind, h.id)),
                offset: c.span.offset,
                line: c.span.line,
                column: u32::from(c.span.line > 0),
            };
            let message = format!("{} V{}.{:02} id {} cannot be written as {name} as it is: {why}", h.kind.display().trim_end(), h.major, h.minor, h.id);
            Some(Warning::new(WarningCode::FlavourBound, place, message))
        })
        .collect();
    if flavour == Flavour::Binary && !file.extras.before_chunks.is_empty() {
        let message = format!("the {} bytes of text before the first chunk cannot be written as binary; a binary copy leaves them out", file.extras.before_chunks.len());
        // The text ends where the first chunk starts, and starts on the line after the file header.
        let offset = file.chunks.first().map_or(0, |c| c.span.offset.saturating_sub(file.extras.before_chunks.len() as u64));
        bound.push(Warning::new(WarningCode::FlavourBound, Place { offset, line: 2, column: 1, chunk: None }, message));
    }
    let after = &file.extras.after_end;
    if flavour == Flavour::Ascii && !after.is_empty() && !ascii::ends_with_end(file) {
        let last = file.chunks.last();
        let place = Place { chunk: last.map(|c| (c.header.kind, c.header.id)), offset: last.map_or(0, |c| c.span.offset + c.span.len), ..Place::default() };
        let message = format!("the {} bytes after the last chunk read (the file is cut short or damaged there) are not understood, so an ASCII copy leaves them out", after.len());
        bound.push(Warning::new(WarningCode::FlavourBound, place, message));
    } else if flavour == Flavour::Ascii && !ascii::after_end_fits(after) {
        let end = file.chunks.last().filter(|c| c.header.kind == crate::model::ChunkType::END);
        let place = Place { chunk: end.map(|c| (c.header.kind, c.header.id)), offset: end.map_or(0, |c| c.span.offset + c.span.len), ..Place::default() };
        let message = format!("the {} bytes after the END chunk cannot follow it on its line in ASCII; an ASCII copy puts them on a line of their own", after.len());
        bound.push(Warning::new(WarningCode::FlavourBound, place, message));
    }
    bound
}
