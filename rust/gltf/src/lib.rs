//! cobweb-gltf: turns a decoded trueSpace file into glTF 2.0 (GLB, or `.gltf` with the buffer
//! and images embedded as data URIs).
//!
//! Data flows one way: chunks → [`scene`] (node tree, matrices, names) → [`mesh`] (triangulated,
//! indexed, with normals) and [`material`] (PBR parameters, textures through a
//! [`TextureResolver`]) → one glTF document.

use base64::Engine as _;
use cobweb_codec::File;
use gltf_json as json;

mod animation;
mod buffer;
mod document;
mod error;
mod glb;
mod gltf_material;
pub mod material;
pub mod math;
mod morph;
pub mod mesh;
pub mod procedural;
pub mod resolve;
pub mod scene;
mod tangent;
pub mod texture;
pub mod triangulate;
pub mod warning;

pub use error::Error;
pub use glb::Glb;
#[cfg(fuzzing)]
pub use mesh::work_in_halves_from;
pub use resolve::{DirectoryResolver, TextureSet};
pub use warning::{Warning, WarningCode};

/// Whether the glTF of the mesh in chunk `chunk` carries its UVs: when a material it owns names
/// a texture or bump map. For [`cobweb_codec::read_for_conversion_skipping_uvs`], which asks it
/// of each big ASCII mesh once the file is read; it takes in every material the mesh owns (the
/// conversion ignores a second one with the same number), so it never says no where the
/// conversion would use them. Walks the file's chunks once per call.
pub fn uses_uvs(file: &File, chunk: usize) -> bool {
    use cobweb_codec::Body;
    let (parents, _) = cobweb_codec::tree::parents(file);
    let owned_by = |p: usize| parents.iter().enumerate().filter(move |(_, q)| **q == Some(p)).map(|(k, _)| k);
    owned_by(chunk).any(|k| match &file.chunks[k].body {
        Body::Material(m) => {
            let shader_box = owned_by(k).find_map(|j| match &file.chunks[j].body {
                Body::ShaderBox(s) => Some(s),
                _ => None,
            });
            material::spec(m, shader_box).wants_uvs()
        }
        _ => false,
    })
}

/// An image file the caller found for a texture path named in the model.
#[derive(Clone, Debug)]
pub struct Image {
    /// The file name it was found under (for messages, and to tell TGA by its extension).
    pub name: String,
    pub bytes: Vec<u8>,
}

/// Finds texture images for the paths a model names (Mat1 `t:` paths, ShBx "file name").
pub trait TextureResolver {
    /// `path` is as stored in the file (maybe a Windows path); match by base name.
    fn find(&self, path: &[u8]) -> Option<Image>;
    /// When several files match `path`: a sentence naming the one `find` gives and the others.
    fn choice(&self, _path: &[u8]) -> Option<String> {
        None
    }
}

/// A resolver that finds nothing: textures become warnings and materials keep their colour.
pub struct NoTextures;

impl TextureResolver for NoTextures {
    fn find(&self, _path: &[u8]) -> Option<Image> {
        None
    }
}

/// What the conversion made, counted.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub nodes: usize,
    pub meshes: usize,
    pub vertices: usize,
    pub triangles: usize,
    pub materials: usize,
    pub textures: usize,
    /// Base names (lower case) of textures the model names that were not found, each once.
    pub missing_textures: Vec<String>,
}

#[derive(Clone, Debug)]
pub struct Converted {
    /// GLB bytes, or the `.gltf` JSON text as bytes.
    pub bytes: Vec<u8>,
    pub warnings: Vec<Warning>,
    pub stats: Stats,
}

/// Choices for the conversion; `Options::default()` is what `to_glb` / `to_gltf` use.
#[derive(Clone, Debug)]
pub struct Options {
    /// Write NORMAL attributes (from each material's facet type). Default on.
    pub normals: bool,
    /// Bake PrTx granite / marble / wood into vertex colours. Default on.
    pub bake_procedural: bool,
    /// Convert Chan animation channels (when supported). Default on.
    pub animations: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options { normals: true, bake_procedural: true, animations: true }
    }
}

/// Converts to a binary glTF (GLB).
pub fn to_glb(file: &File, textures: &dyn TextureResolver) -> Result<Converted, Error> {
    to_glb_with(file, textures, &Options::default())
}

/// Converts to a `.gltf` JSON document with its buffer (and images) embedded as data URIs.
pub fn to_gltf(file: &File, textures: &dyn TextureResolver) -> Result<Converted, Error> {
    to_gltf_with(file, textures, &Options::default())
}

pub fn to_glb_with(file: &File, textures: &dyn TextureResolver, options: &Options) -> Result<Converted, Error> {
    let parts = to_glb_parts(file, textures, options)?;
    Ok(Converted { bytes: parts.glb.to_bytes(), warnings: parts.warnings, stats: parts.stats })
}

/// What [`to_glb_parts`] made: the GLB still in pieces, with the conversion's warnings and counts.
pub struct GlbParts {
    pub glb: Glb,
    pub warnings: Vec<Warning>,
    pub stats: Stats,
}

/// [`to_glb_with`] without laying the GLB out in one vector: the CLI writes it to its file from
/// the pieces (the same bytes).
pub fn to_glb_parts(file: &File, textures: &dyn TextureResolver, options: &Options) -> Result<GlbParts, Error> {
    let document::Document { mut root, mut bin, images, warnings, stats } = document::build(file, textures, options);
    // Images go after the geometry, each in its own 4-byte-aligned view.
    for (i, image) in images.into_iter().enumerate() {
        let view = bin.view_owned(&mut root, image.bytes, None);
        root.images[i].buffer_view = Some(view);
    }
    bin.pad4();
    if !bin.is_empty() {
        root.buffers.push(json::Buffer { byte_length: json::validation::USize64(bin.len() as u64), name: None, uri: None, extensions: None, extras: None });
    }
    let json = json::serialize::to_vec(&root).map_err(|e| Error::encoding("glTF JSON", e))?;
    let glb = Glb::new(json, bin)?;
    Ok(GlbParts { glb, warnings, stats })
}

pub fn to_gltf_with(file: &File, textures: &dyn TextureResolver, options: &Options) -> Result<Converted, Error> {
    let document::Document { mut root, bin, images, warnings, stats } = document::build(file, textures, options);
    let bin = bin.to_bytes();
    let b64 = base64::engine::general_purpose::STANDARD;
    for (i, image) in images.iter().enumerate() {
        root.images[i].uri = Some(format!("data:{};base64,{}", image.mime, b64.encode(&image.bytes)));
        root.images[i].mime_type = None;
    }
    if !bin.is_empty() {
        root.buffers.push(json::Buffer {
            byte_length: json::validation::USize64(bin.len() as u64),
            name: None,
            uri: Some(format!("data:application/octet-stream;base64,{}", b64.encode(&bin))),
            extensions: None,
            extras: None,
        });
    }
    let bytes = json::serialize::to_vec_pretty(&root).map_err(|e| Error::encoding("glTF JSON", e))?;
    Ok(Converted { bytes, warnings, stats })
}

/// The file's BitM thumbnail as PNG bytes, when it has one (`Ok(None)` when it has none).
pub fn thumbnail_png(file: &File) -> Result<Option<Vec<u8>>, Error> {
    let Some(t) = file.chunks.iter().find_map(|c| match &c.body {
        cobweb_codec::Body::Thumbnail(t) => Some(t),
        _ => None,
    }) else {
        return Ok(None);
    };
    let rgb = cobweb_codec::thumbnail::decode(t)?;
    let (width, height, bytes) = (rgb.width, rgb.height, rgb.pixels.len());
    let img = image::RgbImage::from_raw(width, height, rgb.pixels).ok_or(Error::BadThumbnail { width, height, bytes })?;
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png).map_err(|e| Error::encoding("thumbnail PNG", e))?;
    Ok(Some(out.into_inner()))
}
