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

pub fn decode(t: &Thumbnail) -> Result<Rgb, Error> {
    let h = &t.header;
    if h.len() < 40 {
        return Err(err(format!("the thumbnail header is {} bytes; a BITMAPINFOHEADER is 40", h.len())));
    }
    let i32_at = |i: usize| i32::from_le_bytes([h[i], h[i + 1], h[i + 2], h[i + 3]]);
    let u16_at = |i: usize| u16::from_le_bytes([h[i], h[i + 1]]);
    let (width, height, bits, compression) = (i32_at(4), i32_at(8), u16_at(14), i32_at(16));
    if bits != 24 || compression != 0 {
        return Err(err(format!("the thumbnail is {bits}-bit with compression {compression}; only uncompressed 24-bit is known")));
    }
    let w = u32::try_from(width).ok().filter(|w| (1..=MAX_SIDE).contains(w));
    let rows = height.unsigned_abs();
    let (Some(w), true) = (w, (1..=MAX_SIDE).contains(&rows)) else {
        return Err(err(format!("the thumbnail claims {width} x {height} pixels")));
    };
    let stride = (w as usize * 3 + 3) & !3;
    let need = stride * rows as usize;
    if t.raw_size as usize != need {
        return Err(err(format!(
            "the thumbnail declares {} bytes of pixels but {w} x {rows} pixels in 24-bit rows take {need}",
            t.raw_size
        )));
    }
    let mut raw = Vec::with_capacity(need);
    // One byte more than declared, to notice a stream that would inflate beyond it.
    flate2::read::ZlibDecoder::new(&t.zipped[..])
        .take(need as u64 + 1)
        .read_to_end(&mut raw)
        .map_err(|e| err(format!("the thumbnail's zlib data is damaged: {e}")))?;
    if raw.len() != need {
        return Err(err(format!("the thumbnail inflates to {} bytes, not the {need} it declares", raw.len())));
    }
    let mut pixels = Vec::with_capacity(w as usize * 3 * rows as usize);
    let bottom_up = height > 0;
    for r in 0..rows as usize {
        let src_row = if bottom_up { rows as usize - 1 - r } else { r };
        let row = &raw[src_row * stride..src_row * stride + w as usize * 3];
        for bgr in row.chunks_exact(3) {
            pixels.extend_from_slice(&[bgr[2], bgr[1], bgr[0]]);
        }
    }
    Ok(Rgb { width: w, height: rows, pixels })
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
