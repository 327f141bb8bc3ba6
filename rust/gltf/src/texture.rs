//! Image bytes → what glTF can embed: PNG and JPEG as they are, anything else the image
//! library reads (BMP and TGA, trueSpace's usual formats) re-encoded as PNG; and bump maps
//! turned into tangent-space normal maps.

use image::{DynamicImage, ImageFormat};

/// An image ready to embed.
#[derive(Clone, Debug)]
pub struct Embedded {
    pub mime: &'static str,
    pub bytes: Vec<u8>,
    pub alpha: Coverage,
}

/// What an image's alpha channel does to a surface it covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coverage {
    /// No alpha channel, or every pixel opaque.
    Opaque,
    /// Pixels opaque or clear (leaves, fences, lettering), edges apart: glTF's MASK.
    Cutout,
    /// Partly transparent pixels make much of what is not opaque (glass, smoke): BLEND.
    Blended,
    /// An alpha channel clear everywhere, which would hide the whole surface: a writer that
    /// filled the channel with zeros, not a picture meant to be invisible. Taken as opaque.
    AllClear,
    /// An overlay's image composited over its object's colour ([`embed_over`]): opaque, and
    /// not the image as it is.
    Composited,
}

impl Coverage {
    /// Of a decoded image: partly transparent pixels (alpha 9–246) are counted against the
    /// clear ones; a cut-out's antialiased edge is a thin line beside its clear area.
    pub fn of(img: &DynamicImage) -> Coverage {
        if !img.color().has_alpha() {
            return Coverage::Opaque;
        }
        let (mut opaque, mut clear, mut partial) = (0u64, 0u64, 0u64);
        let mut count = |a: u8| match a {
            0..=8 => clear += 1,
            247..=255 => opaque += 1,
            _ => partial += 1,
        };
        // The usual layouts in place: a copy of a big texture would stay in a WASM memory.
        match img {
            DynamicImage::ImageRgba8(b) => b.pixels().for_each(|p| count(p[3])),
            DynamicImage::ImageLumaA8(b) => b.pixels().for_each(|p| count(p[1])),
            other => other.to_rgba8().pixels().for_each(|p| count(p[3])),
        }
        match (opaque, clear, partial) {
            (_, 0, 0) => Coverage::Opaque,
            (0, _, 0) => Coverage::AllClear,
            (_, c, p) if p > c => Coverage::Blended,
            _ => Coverage::Cutout,
        }
    }
}

fn format_of(name: &str, bytes: &[u8]) -> Option<ImageFormat> {
    image::guess_format(bytes).ok().or_else(|| ImageFormat::from_path(name).ok())
}

/// The memory an image of `len` bytes may decode into: deflate (PNG) packs at most about 1032
/// bytes into one, so a header claiming more pixels than that is refused before they are
/// allocated (a 100-byte file could otherwise take half a gigabyte, which a WebAssembly
/// memory never gives back). Images up to 16 MiB decoded pass whatever their size.
pub fn limits(len: usize) -> image::Limits {
    let mut limits = image::Limits::default();
    limits.max_alloc = Some((len as u64).saturating_mul(1100).saturating_add(16 << 20).min(512 << 20));
    limits
}

/// `bytes` decoded as `format`, within [`limits`].
pub fn load(bytes: &[u8], format: ImageFormat) -> image::ImageResult<DynamicImage> {
    let mut reader = image::ImageReader::with_format(std::io::Cursor::new(bytes), format);
    reader.limits(limits(bytes.len()));
    reader.decode()
}

/// `bytes` decoded within [`limits`], as the format its bytes show (or, for TGA, which has no
/// magic number, its name's); the error names the file.
pub fn decode(name: &str, bytes: &[u8]) -> Result<DynamicImage, String> {
    let format = format_of(name, bytes).ok_or_else(|| format!("{name}: not an image format we can read"))?;
    load(bytes, format).map_err(|e| format!("{name}: {e}"))
}

/// `img` as a PNG.
pub fn png(img: &DynamicImage) -> Result<Vec<u8>, String> {
    let mut out = std::io::Cursor::new(Vec::new());
    // PNG holds 8-bit RGB(A) everywhere; other layouts (16-bit, luma+alpha) go through RGBA8.
    let img = match img {
        DynamicImage::ImageRgb8(_) | DynamicImage::ImageRgba8(_) | DynamicImage::ImageLuma8(_) => img.clone(),
        other => DynamicImage::ImageRgba8(other.to_rgba8()),
    };
    img.write_to(&mut out, ImageFormat::Png).map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

/// PNG/JPEG unchanged (after checking they decode: a broken file must warn, not reach the
/// viewer); other formats converted to PNG.
pub fn embed(name: &str, bytes: &[u8]) -> Result<Embedded, String> {
    embedded(name, bytes, &decode(name, bytes)?)
}

/// [`embed`] of an image already decoded from `bytes`.
fn embedded(name: &str, bytes: &[u8], img: &DynamicImage) -> Result<Embedded, String> {
    let alpha = Coverage::of(img);
    Ok(match format_of(name, bytes) {
        Some(ImageFormat::Png) => Embedded { mime: "image/png", bytes: bytes.to_vec(), alpha },
        Some(ImageFormat::Jpeg) => Embedded { mime: "image/jpeg", bytes: bytes.to_vec(), alpha },
        _ => Embedded { mime: "image/png", bytes: png(img)?, alpha },
    })
}

/// [`embed`] for a texture trueSpace lays over the object's colour (TXTR_OVERLAY): where it is
/// transparent, `under` (sRGB) shows. glTF has no such mode, so an image with alpha is
/// composited over the colour into an opaque one; one without is embedded as it is.
pub fn embed_over(name: &str, bytes: &[u8], under: [f32; 3]) -> Result<Embedded, String> {
    let img = decode(name, bytes)?;
    match composited(&img, under) {
        Some(over) => Ok(Embedded { mime: "image/png", bytes: png(&over)?, alpha: Coverage::Composited }),
        None => embedded(name, bytes, &img),
    }
}

/// `img` laid over `under` (sRGB) as an overlay shows it, opaque; `None` when it has no clear
/// or partly clear parts, and so shows as it is.
pub fn composited(img: &DynamicImage, under: [f32; 3]) -> Option<DynamicImage> {
    if !matches!(Coverage::of(img), Coverage::Cutout | Coverage::Blended) {
        return None;
    }
    let under = under.map(|c| if c.is_finite() { c.clamp(0.0, 1.0) * 255.0 } else { 0.0 });
    let mut out = image::RgbImage::new(img.width(), img.height());
    for (o, p) in out.pixels_mut().zip(img.to_rgba8().pixels()) {
        let a = f32::from(p[3]) / 255.0;
        *o = image::Rgb(std::array::from_fn(|k| (f32::from(p[k]) * a + under[k] * (1.0 - a)).round() as u8));
    }
    Some(DynamicImage::ImageRgb8(out))
}

/// A bump (height) map → a normal map (OpenGL convention, +Y up the image, as glTF wants).
/// `amplitude` is trueSpace's relative bump amplitude.
pub fn normal_map(name: &str, bytes: &[u8], amplitude: f32) -> Result<Embedded, String> {
    let height = decode(name, bytes)?.to_luma8();
    let (w, h) = height.dimensions();
    if w == 0 || h == 0 {
        return Err(format!("{name}: empty image"));
    }
    let strength = if amplitude.is_finite() { amplitude.abs().clamp(0.05, 10.0) * 4.0 } else { 4.0 };
    let at = |x: i64, y: i64| -> f32 { height.get_pixel(x.rem_euclid(w as i64) as u32, y.rem_euclid(h as i64) as u32)[0] as f32 / 255.0 };
    let mut out = image::RgbImage::new(w, h);
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            let dx = (at(x + 1, y) - at(x - 1, y)) * 0.5 * strength;
            let dy = (at(x, y - 1) - at(x, y + 1)) * 0.5 * strength;
            let l = (dx * dx + dy * dy + 1.0).sqrt();
            let n = [-dx / l, -dy / l, 1.0 / l];
            out.put_pixel(x as u32, y as u32, image::Rgb(n.map(|c| ((c * 0.5 + 0.5) * 255.0).round() as u8)));
        }
    }
    Ok(Embedded { mime: "image/png", bytes: png(&DynamicImage::ImageRgb8(out))?, alpha: Coverage::Opaque })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(format: ImageFormat) -> Vec<u8> {
        let img = image::RgbImage::from_fn(4, 2, |x, y| image::Rgb([x as u8 * 60, y as u8 * 120, 7]));
        let mut out = std::io::Cursor::new(Vec::new());
        DynamicImage::ImageRgb8(img).write_to(&mut out, format).expect("encode");
        out.into_inner()
    }

    #[test]
    fn bmp_and_tga_textures_become_png() {
        for (format, name) in [(ImageFormat::Bmp, "wood.bmp"), (ImageFormat::Tga, "wood.tga")] {
            let e = embed(name, &sample(format)).expect("converted");
            assert_eq!(e.mime, "image/png");
            let back = image::load_from_memory_with_format(&e.bytes, ImageFormat::Png).expect("png").to_rgb8();
            assert_eq!(back.dimensions(), (4, 2));
            assert_eq!(back.get_pixel(3, 1).0, [180, 120, 7], "{name} pixels survive");
        }
    }

    /// A BMP as trueSpace-era paint programs saved them: 8-bit palettised (or 32-bit BGRA),
    /// bottom-up rows padded to 4 bytes.
    fn bmp(bits: u16, w: u32, h: u32, palette: &[[u8; 3]], pixel: impl Fn(u32, u32) -> Vec<u8>) -> Vec<u8> {
        let stride = ((w * u32::from(bits) / 8) + 3) & !3;
        let offset = 14 + 40 + palette.len() as u32 * 4;
        let mut b = Vec::new();
        b.extend_from_slice(b"BM");
        b.extend_from_slice(&(offset + stride * h).to_le_bytes());
        b.extend_from_slice(&[0; 4]);
        b.extend_from_slice(&offset.to_le_bytes());
        for v in [40u32, w, h] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&bits.to_le_bytes());
        for v in [0u32, stride * h, 2835, 2835, palette.len() as u32, 0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        for c in palette {
            b.extend_from_slice(&[c[2], c[1], c[0], 0]);
        }
        for y in (0..h).rev() {
            let mut row: Vec<u8> = (0..w).flat_map(|x| pixel(x, y)).collect();
            row.resize(stride as usize, 0);
            b.extend_from_slice(&row);
        }
        b
    }

    #[test]
    fn a_texture_whose_header_claims_more_pixels_than_its_bytes_can_hold_is_refused_before_they_are_allocated() {
        // One row of 8000 pixels (24 KB), its header patched to say 8000 rows: 192 MB decoded,
        // which the image crate's own default limit (512 MiB) would have allocated.
        let mut b = bmp(24, 8000, 1, &[], |_, _| vec![1, 2, 3]);
        b[22..26].copy_from_slice(&8000u32.to_le_bytes());
        let e = embed("big.bmp", &b).expect_err("refused");
        assert!(e.starts_with("big.bmp: ") && e.to_lowercase().contains("limit"), "{e}");
        // The same image whole, and small, still converts.
        let small = bmp(24, 300, 200, &[], |x, y| vec![x as u8, y as u8, 9]);
        assert_eq!(image::load_from_memory(&embed("s.bmp", &small).expect("converts").bytes).expect("png").to_rgb8().dimensions(), (300, 200));
    }

    #[test]
    fn palettised_and_32_bit_bmp_textures_become_png_with_their_colours() {
        let palette = [[10, 20, 30], [200, 40, 20], [0, 180, 90]];
        let eight = bmp(8, 5, 3, &palette, |x, y| vec![((x + y) % 3) as u8]);
        let e = embed("TECH01.BMP", &eight).expect("8-bit palettised BMP");
        let img = image::load_from_memory_with_format(&e.bytes, ImageFormat::Png).expect("png").to_rgb8();
        assert_eq!(img.dimensions(), (5, 3));
        assert_eq!(img.get_pixel(1, 0).0, [200, 40, 20]);
        assert_eq!(img.get_pixel(1, 1).0, [0, 180, 90]);
        let thirty_two = bmp(32, 2, 2, &[], |x, _| if x == 0 { vec![20, 40, 200, 255] } else { vec![90, 180, 0, 255] });
        let img = image::load_from_memory(&embed("a.bmp", &thirty_two).expect("32-bit BMP").bytes).expect("png").to_rgb8();
        assert_eq!((img.get_pixel(0, 0).0, img.get_pixel(1, 1).0), ([200, 40, 20], [0, 180, 90]));
    }

    #[test]
    fn jpeg_and_png_are_embedded_unchanged() {
        let png_bytes = sample(ImageFormat::Png);
        assert_eq!(embed("a.png", &png_bytes).expect("png").bytes, png_bytes);
        let jpg = sample(ImageFormat::Jpeg);
        let e = embed("a.jpg", &jpg).expect("jpeg");
        assert_eq!((e.mime, e.bytes), ("image/jpeg", jpg));
    }

    #[test]
    fn a_broken_image_is_an_error_not_a_panic() {
        assert!(embed("x.bmp", b"BM not really").is_err());
        assert!(embed("x.tga", &[0u8; 3]).is_err());
    }

    #[test]
    fn a_flat_bump_map_gives_straight_up_normals() {
        let mut out = std::io::Cursor::new(Vec::new());
        DynamicImage::ImageLuma8(image::GrayImage::from_pixel(8, 8, image::Luma([90]))).write_to(&mut out, ImageFormat::Png).expect("encode");
        let n = normal_map("b.png", &out.into_inner(), 1.0).expect("normal map");
        let img = image::load_from_memory(&n.bytes).expect("png").to_rgb8();
        assert_eq!(img.get_pixel(3, 3).0, [128, 128, 255]);
    }
}
