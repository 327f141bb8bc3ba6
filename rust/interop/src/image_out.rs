//! Textures as trueSpace can read them: JPEG, BMP and TGA are kept as they are; anything else
//! (PNG, ...) is decoded and written as a 24-bit BMP under the same stem, or as a 32-bit TGA
//! when its alpha is to be kept (trueSpace shows a texture's alpha as transparency). And the
//! other way, what an OBJ's readers need of a trueSpace texture ([`for_obj`]).

use cobweb_gltf::texture::{composited, decode, load, png, Coverage};
use image::DynamicImage;

use crate::import::ImageIn;

/// The file name an image is written under: the base name of `name` (a URI path, an image's
/// name, an MTL's path), or `texture` when that is empty.
fn file_name(name: &str) -> &str {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name).trim();
    if base.is_empty() {
        "texture"
    } else {
        base
    }
}

fn stem_and_ext(name: &str) -> (&str, String) {
    match name.rsplit_once('.') {
        Some((stem, ext)) if !stem.is_empty() && !ext.contains('/') => (stem, ext.to_ascii_lowercase()),
        _ => (name, String::new()),
    }
}

/// The file name is the base name of `name` (a URI path or an image name). `keep_alpha`: the
/// image's transparent parts are meant to be (a glTF MASK or BLEND material uses it).
pub fn for_truespace(name: &str, bytes: Vec<u8>, keep_alpha: bool) -> Result<ImageIn, String> {
    let base = file_name(name);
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
            written(base, stem, &decoded, keep_alpha)
        }
    }
}

/// A decoded image as trueSpace reads it: a 32-bit TGA when its alpha is kept and cuts out or
/// blends, else a 24-bit BMP, under `stem`.
fn written(base: &str, stem: &str, decoded: &DynamicImage, keep_alpha: bool) -> Result<ImageIn, String> {
    let mut out = std::io::Cursor::new(Vec::new());
    if keep_alpha && matches!(Coverage::of(decoded), Coverage::Cutout | Coverage::Blended) {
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

/// A trueSpace texture's images for an MTL: `colour` for `map_Kd`, and `mask` for `map_d`.
pub struct ObjImages {
    pub colour: (String, Vec<u8>),
    pub mask: Option<(String, Vec<u8>)>,
}

/// `name` is the texture's file name as the OBJ names it. An image whose clear parts cut the
/// surface (Mat1 without TXTR_OVERLAY) keeps its file for `map_Kd` and gets a mask for `map_d`:
/// grey and alpha both the image's alpha, since three.js's MTLLoader reads an alpha map's
/// green channel and Blender's importer its alpha. An overlay (`under`: the object's colour,
/// which shows where the image is clear) is composited over that colour as the glTF export
/// does: MTL has no such mode, and the image alone would show whatever its clear pixels hold.
/// A format no browser shows (TGA) becomes a PNG of the same pixels ([`web_readable`]). An
/// image that does not decode is kept as it is, without a mask.
pub fn for_obj(name: &str, bytes: Vec<u8>, under: Option<[f32; 3]>) -> ObjImages {
    let (stem, _) = stem_and_ext(name);
    let Ok(decoded) = decode(name, &bytes) else {
        return ObjImages { colour: (name.to_string(), bytes), mask: None };
    };
    if let Some(under) = under {
        if let Some(over) = composited(&decoded, under).and_then(|over| png(&over).ok()) {
            let [r, g, b] = under.map(|c| if c.is_finite() { (c.clamp(0.0, 1.0) * 255.0).round() as u8 } else { 0 });
            return ObjImages { colour: (format!("{stem}_over_{r:02x}{g:02x}{b:02x}.png"), over), mask: None };
        }
    }
    let mask = if under.is_none() { mask_of(&decoded).map(|png| (format!("{stem}_alpha.png"), png)) } else { None };
    ObjImages { colour: web_readable(name, stem, bytes, &decoded), mask }
}

/// The texture as an OBJ's readers can load it: browsers (and so three.js's loaders, which hand
/// images to the browser) show PNG, JPEG, BMP, GIF and WebP, kept as they are; anything else
/// (TGA, which Blender and assimp read but no browser does) goes as a PNG of the same pixels,
/// alpha included, under the same stem.
fn web_readable(name: &str, stem: &str, bytes: Vec<u8>, decoded: &DynamicImage) -> (String, Vec<u8>) {
    use image::ImageFormat::{Bmp, Gif, Jpeg, Png, WebP};
    if matches!(image::guess_format(&bytes), Ok(Png | Jpeg | Bmp | Gif | WebP)) {
        return (name.to_string(), bytes);
    }
    match png(decoded) {
        Ok(png) => (format!("{stem}.png"), png),
        Err(_) => (name.to_string(), bytes),
    }
}

/// The alpha of an image that cuts out or blends, as a grey-and-alpha PNG.
fn mask_of(decoded: &DynamicImage) -> Option<Vec<u8>> {
    if !matches!(Coverage::of(decoded), Coverage::Cutout | Coverage::Blended) {
        return None;
    }
    let rgba = decoded.to_rgba8();
    let mask = image::GrayAlphaImage::from_fn(rgba.width(), rgba.height(), |x, y| {
        let a = rgba.get_pixel(x, y)[3];
        image::LumaA([a, a])
    });
    let mut out = std::io::Cursor::new(Vec::new());
    mask.write_to(&mut out, image::ImageFormat::Png).ok()?;
    Some(out.into_inner())
}

/// An OBJ texture (`name`, `bytes`) whose `map_d` is another image (`mask`): the texture with
/// the mask's alpha, or its grey when it has no alpha, as trueSpace's transparency. A mask that
/// does not decode or is another size leaves the texture's own alpha, and says so.
pub fn with_mask(name: &str, bytes: Vec<u8>, mask_name: &str, mask: &[u8]) -> (Result<ImageIn, String>, Option<String>) {
    let (colour, alpha) = match (decode(name, &bytes), decode(mask_name, mask)) {
        (Ok(c), Ok(a)) if c.width() == a.width() && c.height() == a.height() => (c, a),
        (Ok(c), Ok(a)) => {
            let note = format!("the alpha map {mask_name} is {}×{}, the texture {name} {}×{}; the texture's own alpha is used", a.width(), a.height(), c.width(), c.height());
            return (for_truespace(name, bytes, true), Some(note));
        }
        (_, Err(e)) => return (for_truespace(name, bytes, true), Some(format!("the alpha map cannot be decoded ({e}); the texture's own alpha is used"))),
        (Err(e), _) => return (Err(format!("cannot be decoded ({e})")), None),
    };
    // Its alpha when that holds anything, else its grey (a mask without alpha, or opaque alpha).
    let own = alpha.color().has_alpha().then(|| alpha.to_rgba8().pixels().map(|p| p[3]).collect::<Vec<u8>>());
    let alpha = own.filter(|a| a.iter().any(|&v| v != 255)).unwrap_or_else(|| alpha.to_luma8().into_raw());
    let mut rgba = colour.to_rgba8();
    for (p, a) in rgba.pixels_mut().zip(alpha) {
        p[3] = a;
    }
    let base = file_name(name);
    let (stem, _) = stem_and_ext(base);
    (written(base, stem, &DynamicImage::ImageRgba8(rgba), true), None)
}
