//! cobweb-gltf: turns a decoded trueSpace file into glTF 2.0 (GLB, or `.gltf` with the buffer
//! embedded). (Being written; the API below is the contract the wasm face and the CLI use.)

use cobweb_codec::{Error, ErrorKind, File, Place, Warning};

mod math;
pub mod scene;
pub mod triangulate;
pub mod mesh;


/// An image file the caller found for a texture path named in the model.
#[derive(Clone, Debug)]
pub struct Image {
    /// The file name it was found under (for messages).
    pub name: String,
    pub bytes: Vec<u8>,
}

/// Finds texture images for the paths a model names (Mat1 `t:` paths, ShBx "file name").
pub trait TextureResolver {
    /// `path` is as stored in the file (maybe a Windows path); match by base name.
    fn find(&self, path: &[u8]) -> Option<Image>;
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
}

#[derive(Clone, Debug)]
pub struct Converted {
    /// GLB bytes, or the `.gltf` JSON text as bytes.
    pub bytes: Vec<u8>,
    pub warnings: Vec<Warning>,
    pub stats: Stats,
}

/// Converts to a binary glTF (GLB).
pub fn to_glb(_file: &File, _textures: &dyn TextureResolver) -> Result<Converted, Error> {
    Err(Error::new(ErrorKind::Unsupported, Place::default(), "glTF conversion is not written yet"))
}

/// Converts to a `.gltf` JSON document with its buffer (and images) embedded as data URIs.
pub fn to_gltf(_file: &File, _textures: &dyn TextureResolver) -> Result<Converted, Error> {
    Err(Error::new(ErrorKind::Unsupported, Place::default(), "glTF conversion is not written yet"))
}
