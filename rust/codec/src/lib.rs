//! cobweb-codec: reads and writes Caligari trueSpace `.cob` / `.scn` files, ASCII and binary,
//! without losing anything. It knows nothing of glTF or the web.
//!
//! ```no_run
//! let bytes = std::fs::read("dwarf.cob").unwrap();
//! let decoded = cobweb_codec::read(&bytes).unwrap();
//! for w in &decoded.warnings { eprintln!("warning: {w}"); }
//! let ascii = cobweb_codec::write(&decoded.file, cobweb_codec::Flavour::Ascii).unwrap();
//! std::fs::write("dwarf_ascii.cob", &ascii.bytes).unwrap();
//!
//! // Parent links: ids repeat, so they are resolved by position.
//! let (parents, _orphans) = cobweb_codec::tree::parents(&decoded.file);
//! # let _ = parents;
//! ```
//!
//! What is not the format lives in crates of its own: `cobweb-info` (the `info` summary and a
//! chunk's fields, as JSON) and `cobweb-scenes` (the sample scene, the benchmark sphere).

pub mod error;
pub mod model;
mod progress;

pub use error::{Cause, Code, Error, ErrorKind, FormatError, LimitsError, Place, Warning, WarningCode, WriteError};
pub use model::*;

/// A file read from bytes, with what the reader noticed on the way.
#[derive(Clone, Debug)]
pub struct Decoded {
    pub file: File,
    pub warnings: Vec<Warning>,
    /// The bytes the file was read from when they are not the input's: a binary file damaged
    /// by a text-mode transfer, with the damage undone, or an ASCII file's `\r` line breaks
    /// made `\n`. Spans and places refer to these.
    pub repaired: Option<Vec<u8>>,
}

/// Bytes written from a model, with what could not be written (dropped chunks).
#[derive(Clone, Debug)]
pub struct Written {
    pub bytes: Vec<u8>,
    pub warnings: Vec<Warning>,
}

pub mod ascii;
pub mod batches;
pub mod binary;
mod chunks;
/// For the fuzzer only: the size from which big PolH lists are read in pieces on threads.
#[cfg(fuzzing)]
pub use chunks::polh::read_lists_in_pieces_from;
pub mod crossing;
pub mod registry;
pub mod threshold;
pub use chunks::bitm::image as thumbnail;
pub mod tree;
pub mod validate;
pub mod warnings;

/// The 32-byte header every Caligari file starts with.
pub const HEADER_LEN: usize = binary::header::LEN;

/// The flavour a file's header announces, or why it is not a file we can read (not Caligari,
/// truncated header, big-endian, unknown flavour letter).
pub fn flavour_of(bytes: &[u8]) -> Result<Flavour, Error> {
    // The header is all that is needed: the text of its first 64 characters.
    match ascii::encoding::undo(&bytes[..bytes.len().min(2 + 2 * 64)]) {
        Some(text) => text.and_then(|(plain, _)| binary::header::check(&plain)).map(|(flavour, _)| flavour),
        None => binary::header::check(bytes).map(|(flavour, _)| flavour),
    }
}

/// Reads a file of either flavour, told apart by its header.
pub fn read(bytes: &[u8]) -> Result<Decoded, Error> {
    read_with_progress(bytes, &mut |_, _| {})
}

/// [`read`], calling `progress(bytes done, bytes total)` now and then: after each chunk and, inside
/// a big mesh, every few thousand faces. The last call has `done == total`.
pub fn read_with_progress(bytes: &[u8], progress: &mut dyn FnMut(u64, u64)) -> Result<Decoded, Error> {
    read_as(bytes, progress, ascii::Layout::Check, None)
}

/// [`read_with_progress`] for a file that is read to be converted to another format (glTF, OBJ,
/// STL) and may never be written back as a trueSpace file. Only what decides how a chunk is
/// written back is left out: the ASCII reader's layout check, which writes every chunk read
/// exactly once more to see whether it keeps its own text (half the read of a big ASCII mesh).
/// The model, the warnings and every field are those of [`read`]; should the file be written
/// back after all, [`check_layout`] first.
pub fn read_for_conversion(bytes: &[u8], progress: &mut dyn FnMut(u64, u64)) -> Result<Decoded, Error> {
    read_as(bytes, progress, ascii::Layout::Defer, None)
}

/// Which meshes (chunk indices of a file read) a conversion uses the UVs of.
pub type UvsWanted<'w> = &'w dyn Fn(&File, usize) -> bool;

/// [`read_for_conversion`] for a conversion that uses a mesh's UVs only where `wanted(file,
/// chunk)` says so, asked once the whole file is read (a GLB gives UVs only to objects with a
/// texture; trueSpace writes them for every object, and in an ASCII mesh they are a third of
/// the numbers). A big ASCII mesh's UV list is passed over as it is read and read afterwards
/// if it is wanted; a mesh whose UVs are not wanted has its `uvs` empty, so such a file must
/// not be written back. Everything else, the warnings included, is what [`read_for_conversion`]
/// gives; only damage inside a list nobody reads goes unsaid. Should a wanted list not read
/// cleanly, the file is read again in full, so that its damage is handled and said as ever.
pub fn read_for_conversion_skipping_uvs(bytes: &[u8], progress: &mut dyn FnMut(u64, u64), wanted: UvsWanted) -> Result<Decoded, Error> {
    read_as(bytes, progress, ascii::Layout::Defer, Some(wanted))
}

/// The layout check [`read`] makes, for the chunks `which` (indices into `file.chunks`) of a
/// file [`read_for_conversion`] read from `bytes`: afterwards those chunks are what [`read`]
/// gives, and written back keep their text. Checking a chunk twice changes nothing; a binary
/// file has nothing to check.
pub fn check_layout(file: &mut File, bytes: &[u8], which: std::ops::Range<usize>) {
    ascii::layout::check(file, bytes, which);
}

/// An ASCII text read, its UV lists left unread where `uvs` allows and read afterwards where
/// wanted (see [`read_for_conversion_skipping_uvs`]).
fn read_ascii(text: &[u8], ticker: &mut progress::Ticker, layout: ascii::Layout, uvs: Option<UvsWanted>) -> Result<Decoded, Error> {
    let (mut decoded, unread) = ascii::read_ticked(text, ticker, layout, uvs.is_some())?;
    let Some(wanted) = uvs else { return Ok(decoded) };
    let wanted: Vec<_> = unread.into_iter().filter(|&(k, _)| wanted(&decoded.file, k)).collect();
    for (k, u) in wanted {
        let chunk = &decoded.file.chunks[k];
        match chunks::polh::ascii::read_unread_uvs(text, chunk, u) {
            Some(list) => {
                if let Body::PolH(m) = &mut decoded.file.chunks[k].body {
                    m.uvs = list;
                }
            }
            None => return ascii::read_ticked(text, ticker, layout, false).map(|(d, _)| d),
        }
    }
    Ok(decoded)
}

fn read_as(bytes: &[u8], progress: &mut dyn FnMut(u64, u64), layout: ascii::Layout, uvs: Option<UvsWanted>) -> Result<Decoded, Error> {
    // Saved by an editor as UTF-8 with a mark, or as UTF-16: the text is read as any other (its
    // plain form has no mark, so this happens once), and the spans point into that text.
    if let Some(text) = ascii::encoding::undo(bytes) {
        let (plain, encoding) = text?;
        let mut decoded = read_as(&plain, progress, layout, uvs)?;
        decoded.file.extras.encoding = encoding;
        decoded.warnings.insert(0, ascii::encoding::warning(encoding));
        decoded.repaired = Some(decoded.repaired.take().unwrap_or(plain));
        return Ok(decoded);
    }
    let mut ticker = progress::Ticker::new(progress, bytes.len());
    let mut decoded = match flavour_of(bytes)? {
        Flavour::Ascii => match ascii::cr_only(bytes) {
            Some(fixed) => {
                let mut decoded = read_ascii(&fixed, &mut ticker, layout, uvs)?;
                decoded.file.extras.line_breaks = LineBreaks::Cr;
                decoded.warnings.insert(0, ascii::cr_only_warning());
                decoded.repaired = Some(fixed);
                decoded
            }
            None => read_ascii(bytes, &mut ticker, layout, uvs)?,
        },
        Flavour::Binary => match binary::transfer::undo(bytes) {
            Some((fixed, crs)) => {
                let mut decoded = binary::read_ticked(&fixed, &mut ticker)?;
                decoded.warnings.insert(0, binary::transfer::warning(crs));
                decoded.repaired = Some(fixed);
                decoded
            }
            None => binary::read_ticked(bytes, &mut ticker)?,
        },
    };
    // A thumbnail that shows only in part, or not at all, is said when the file opens: the
    // viewer and the gallery show what there is without a word.
    for c in &decoded.file.chunks {
        if let Body::Thumbnail(t) = &c.body {
            let note = match thumbnail::decode_noting(t) {
                Ok((_, note)) => note,
                Err(e) => Some(format!("the thumbnail cannot be shown: {}", e.message)),
            };
            if let Some(message) = note {
                let place = Place { chunk: Some((c.header.kind, c.header.id)), offset: c.span.offset, line: if decoded.file.flavour == Flavour::Ascii { c.span.line } else { 0 }, column: 0 };
                decoded.warnings.push(Warning { code: WarningCode::BadThumbnail, place, message });
            }
        }
    }
    // Said at open time, so that the other flavour's export can be offered or refused up front.
    let bound = crossing::bound_chunks(&decoded.file, crossing::other(decoded.file.flavour));
    decoded.warnings.extend(bound);
    decoded.warnings = warnings::fold_alike(std::mem::take(&mut decoded.warnings));
    ticker.at(bytes.len());
    Ok(decoded)
}

/// Writes a model in the flavour asked for. Raw chunks of the other flavour cannot be
/// converted: they are dropped, each with a `dropped-chunk` warning naming its type and id.
pub fn write(file: &File, flavour: Flavour) -> Result<Written, Error> {
    match flavour {
        Flavour::Ascii => ascii::write(file),
        Flavour::Binary => binary::write(file),
    }
}
