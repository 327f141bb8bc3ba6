//! Textures as trueSpace can read them: JPEG, BMP and TGA are kept as they are; anything else
//! (PNG, ...) is decoded and written as a 24-bit BMP under the same stem, or as a 32-bit TGA
//! when its alpha is to be kept (trueSpace shows a texture's alpha as transparency).

use cobweb_gltf::texture::{load, Coverage};

use crate::import::ImageIn;

fn stem_and_ext(name: &str) -> (&str, String) {
    match name.rsplit_once('.') {
        Some((stem, ext)) if !stem.is_empty() && !ext.contains('/') => (stem, ext.to_ascii_lowercase()),
        _ => (name, String::new()),
    }
}

/// The file name is the base name of `name` (a URI path or an image name). `keep_alpha`: the
/// image's transparent parts are meant to be (a glTF MASK or BLEND material uses it).
pub fn for_truespace(name: &str, bytes: Vec<u8>, keep_alpha: bool) -> Result<ImageIn, String> {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name).trim();
    let base = if base.is_empty() { "texture" } else { base };
    let (stem, ext) = stem_and_ext(base);
    match image::guess_format(&bytes) {
        Ok(image::ImageFormat::Jpeg) => {
            let name = if ext == "jpg" || ext == "jpeg" { base.to_string() } else { format!("{stem}.jpg") };
            Ok(ImageIn { name, bytes })
        }
        Ok(image::ImageFormat::Bmp) => {
            let name = if ext == "bmp" { base.to_string() } else { format!("{stem}.bmp") };
            Ok(ImageIn { name, bytes })
        }
        // TGA has no magic number: its name tells it.
        _ if ext == "tga" && load(&bytes, image::ImageFormat::Tga).is_ok() => Ok(ImageIn { name: base.to_string(), bytes }),
        _ => {
            let format = image::guess_format(&bytes).map_err(|e| format!("{base} cannot be decoded ({e})"))?;
            let decoded = load(&bytes, format).map_err(|e| format!("{base} cannot be decoded ({e})"))?;
            let mut out = std::io::Cursor::new(Vec::new());
            if keep_alpha && matches!(Coverage::of(&decoded), Coverage::Cutout | Coverage::Blended) {
                // Uncompressed, which every TGA reader of trueSpace's time takes.
                let rgba = decoded.to_rgba8();
                image::codecs::tga::TgaEncoder::new(&mut out)
                    .disable_rle()
                    .encode(&rgba, rgba.width(), rgba.height(), image::ExtendedColorType::Rgba8)
                    .map_err(|e| format!("{base} cannot be written as TGA ({e})"))?;
                return Ok(ImageIn { name: format!("{stem}.tga"), bytes: out.into_inner() });
            }
            decoded.to_rgb8().write_to(&mut out, image::ImageFormat::Bmp).map_err(|e| format!("{base} cannot be written as BMP ({e})"))?;
            Ok(ImageIn { name: format!("{stem}.bmp"), bytes: out.into_inner() })
        }
    }
}
