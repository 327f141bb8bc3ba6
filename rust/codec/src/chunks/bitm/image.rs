//! The `BitM` thumbnail: a BITMAPINFOHEADER and zlib-compressed bottom-up BGR rows, decoded to
//! top-down RGB. The declared sizes bound every allocation.

use std::io::Read;

use crate::model::Thumbnail;
use crate::{Error, ErrorKind, Place};

/// An RGB image, top row first, 3 bytes per pixel, no padding.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rgb {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<u8>,
}

/// Larger than any thumbnail trueSpace writes (94 x 94); a bound against hostile headers.
const MAX_SIDE: u32 = 4096;

fn err(message: impl Into<String>) -> Error {
    Error::new(ErrorKind::BadBody, Place { chunk: Some((crate::ChunkType::BITM, 0)), ..Place::default() }, message)
}

/// [`decode_noting`] without its note.
pub fn decode(t: &Thumbnail) -> Result<Rgb, Error> {
    decode_noting(t).map(|(rgb, _)| rgb)
}

/// The thumbnail as RGB, read as a forgiving viewer would: 24- or 32-bit rows, padded to four
/// bytes as BMP wants or packed, a declared pixel size that disagrees with the pixels, a zlib
/// stream cut short or running on (the rows it holds, the rest black). The note says what was
/// assumed; an error, why nothing can be shown. Allocation is bounded by what the compressed
/// bytes can inflate to.
pub fn decode_noting(t: &Thumbnail) -> Result<(Rgb, Option<String>), Error> {
    let h = &t.header;
    if h.len() < 40 {
        return Err(err(format!("the thumbnail header is {} bytes; a BITMAPINFOHEADER is 40", h.len())));
    }
    let i32_at = |i: usize| i32::from_le_bytes([h[i], h[i + 1], h[i + 2], h[i + 3]]);
    let u16_at = |i: usize| u16::from_le_bytes([h[i], h[i + 1]]);
    let (width, height, bits, compression) = (i32_at(4), i32_at(8), u16_at(14), i32_at(16));
    let bpp = match (bits, compression) {
        (24, 0) => 3,
        // BI_RGB or BI_BITFIELDS with the usual masks: B, G, R and a byte left over.
        (32, 0 | 3) => 4,
        _ => return Err(err(format!("the thumbnail is {bits}-bit with compression {compression}; only uncompressed 24- and 32-bit are known"))),
    };
    let w = u32::try_from(width).ok().filter(|w| (1..=MAX_SIDE).contains(w));
    let rows = height.unsigned_abs();
    let (Some(w), true) = (w, (1..=MAX_SIDE).contains(&rows)) else {
        return Err(err(format!("the thumbnail claims {width} x {height} pixels")));
    };
    let packed = w as usize * bpp;
    let stride = (packed + 3) & !3;
    let need = stride * rows as usize;
    // Deflate packs at most about 1032 bytes into one: more pixels than that cannot be there.
    if need > t.zipped.len().saturating_mul(1032).saturating_add(1 << 16) {
        return Err(err(format!("the thumbnail claims {w} x {rows} pixels, more than its {} compressed bytes can hold", t.zipped.len())));
    }
    let mut raw = Vec::with_capacity(need.min(t.zipped.len().saturating_mul(64)));
    // One byte more than the rows take, to notice a stream that runs on.
    let damaged = flate2::read::ZlibDecoder::new(&t.zipped[..]).take(need as u64 + 1).read_to_end(&mut raw).err();
    let mut notes = Vec::new();
    if let Some(e) = &damaged {
        notes.push(format!("its zlib data is damaged ({e})"));
    }
    if t.raw_size as usize != need && raw.len() != t.raw_size as usize {
        notes.push(format!("it declares {} bytes of pixels, where {w} x {rows} take {need}", t.raw_size));
    }
    // Rows packed without BMP's padding, when that is exactly what inflated.
    let row_len = if raw.len() < need && raw.len() == packed * rows as usize && packed != stride {
        notes.push("its rows are not padded to four bytes".into());
        packed
    } else {
        stride
    };
    if raw.len() > need {
        notes.push(format!("its data runs on past the {need} bytes its {w} x {rows} pixels take; the rest is left out"));
        raw.truncate(need);
    }
    let whole_rows = raw.len() / row_len;
    if whole_rows == 0 {
        return Err(err(format!("the thumbnail inflates to {} bytes, less than one row of {w} pixels", raw.len())));
    }
    if whole_rows < rows as usize {
        notes.push(format!("it holds {whole_rows} of its {rows} rows; the rest are shown black"));
    }
    let mut pixels = vec![0u8; w as usize * 3 * rows as usize];
    let bottom_up = height > 0;
    for src_row in 0..whole_rows {
        let r = if bottom_up { rows as usize - 1 - src_row } else { src_row };
        let row = &raw[src_row * row_len..src_row * row_len + packed];
        for (out, bgr) in pixels[r * w as usize * 3..(r + 1) * w as usize * 3].chunks_exact_mut(3).zip(row.chunks_exact(bpp)) {
            out.copy_from_slice(&[bgr[2], bgr[1], bgr[0]]);
        }
    }
    let note = (!notes.is_empty()).then(|| format!("the thumbnail was read as best it could be: {}", notes.join("; ")));
    Ok((Rgb { width: w, height: rows, pixels }, note))
}

/// The inverse of [`decode`]: a 24-bit bottom-up BITMAPINFOHEADER image, zlib-compressed, as
/// trueSpace stores its thumbnails (94 x 94). For models the project makes (and test fixtures).
pub fn encode(img: &Rgb) -> Thumbnail {
    use std::io::Write;
    let (w, h) = (img.width as usize, img.height as usize);
    let stride = (w * 3 + 3) & !3;
    let mut raw = Vec::with_capacity(stride * h);
    for r in (0..h).rev() {
        let start = raw.len();
        for rgb in img.pixels[r * w * 3..(r + 1) * w * 3].chunks_exact(3) {
            raw.extend_from_slice(&[rgb[2], rgb[1], rgb[0]]);
        }
        raw.resize(start + stride, 0);
    }
    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
    // Writing into a Vec cannot fail.
    let zipped = z.write_all(&raw).and_then(|()| z.finish()).unwrap_or_default();
    let mut header = vec![0u8; 40];
    header[0..4].copy_from_slice(&40u32.to_le_bytes());
    header[4..8].copy_from_slice(&(img.width as i32).to_le_bytes());
    header[8..12].copy_from_slice(&(img.height as i32).to_le_bytes());
    header[12..14].copy_from_slice(&1u16.to_le_bytes());
    header[14..16].copy_from_slice(&24u16.to_le_bytes());
    header[20..24].copy_from_slice(&(raw.len() as u32).to_le_bytes());
    Thumbnail { header, raw_size: raw.len() as u32, zipped }
}
