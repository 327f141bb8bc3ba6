//! What the importers (glTF, OBJ) hand to the trueSpace builder: a node tree in glTF's
//! conventions (Y up, counter-clockwise fronts, V down from the top), triangles per material.

use std::fmt;

/// Column-major 4×4, as glTF stores it (`m[column][row]`).
pub type ColumnMajor = [[f32; 4]; 4];

pub struct SceneIn {
    pub roots: Vec<NodeIn>,
    pub materials: Vec<MaterialIn>,
    /// Images as they will be written beside the .cob (name already chosen, bytes converted).
    pub images: Vec<ImageIn>,
}

pub struct NodeIn {
    pub name: String,
    /// Object-to-world in the source's space (Y up).
    pub world: ColumnMajor,
    pub mesh: Option<MeshIn>,
    pub light: Option<LightIn>,
    pub children: Vec<NodeIn>,
}

pub struct MeshIn {
    pub parts: Vec<PartIn>,
}

/// One glTF primitive / one OBJ material's faces.
pub struct PartIn {
    /// Index into [`SceneIn::materials`]; `None` for the default material.
    pub material: Option<usize>,
    pub positions: Vec<[f32; 3]>,
    pub normals: Option<Vec<[f32; 3]>>,
    /// glTF's convention: V down from the top.
    pub uvs: Option<Vec<[f32; 2]>>,
    /// Counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

pub struct MaterialIn {
    pub name: String,
    /// Display (sRGB) colour, as trueSpace stores it, and opacity.
    pub color: [f32; 3],
    pub alpha: f32,
    pub metallic: f32,
    pub roughness: f32,
    /// Index into [`SceneIn::images`].
    pub texture: Option<usize>,
    /// Where the texture sits on the UVs, as trueSpace keeps it: t = uv·repeat + offset.
    pub placement: Placement,
}

/// A texture's offset and repeat (V up, as trueSpace and OBJ have it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub offset: [f32; 2],
    pub repeat: [f32; 2],
}

impl Default for Placement {
    fn default() -> Placement {
        Placement { offset: [0.0, 0.0], repeat: [1.0, 1.0] }
    }
}

pub struct ImageIn {
    pub name: String,
    pub bytes: Vec<u8>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightType {
    Directional,
    Point,
    Spot,
}

pub struct LightIn {
    pub kind: LightType,
    /// Display colour.
    pub color: [f32; 3],
    /// Full cone angles in degrees (spot lights).
    pub angle: f32,
    pub hotspot: f32,
}

/// Why an input could not be converted: where (a JSON path such as `buffers[0]`, or `line 12`,
/// with the file it names when that is another file) and what.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ImportError {
    pub place: String,
    pub message: String,
}

impl ImportError {
    pub fn new(place: impl Into<String>, message: impl Into<String>) -> ImportError {
        ImportError { place: place.into(), message: message.into() }
    }
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.place, self.message)
    }
}

impl std::error::Error for ImportError {}

/// Finds files a model refers to (a glTF's .bin and images, an OBJ's .mtl and textures): among
/// the files the user dropped, or beside the input for the CLI. `name` is as written in the model.
pub trait FileSource {
    fn find(&self, name: &str) -> Option<Vec<u8>>;
}

/// Finds nothing: only self-contained inputs (GLB, data URIs) convert.
pub struct NoFiles;

impl FileSource for NoFiles {
    fn find(&self, _name: &str) -> Option<Vec<u8>> {
        None
    }
}

/// Files in one folder, matched by the path relative to it, then by base name ignoring case.
pub struct DirectoryFiles(pub std::path::PathBuf);

impl FileSource for DirectoryFiles {
    fn find(&self, name: &str) -> Option<Vec<u8>> {
        let relative = name.replace('\\', "/");
        if let Ok(bytes) = std::fs::read(self.0.join(&relative)) {
            return Some(bytes);
        }
        let wanted = cobweb_gltf::resolve::base_name(name.as_bytes());
        let entries = std::fs::read_dir(&self.0).ok()?;
        let mut paths: Vec<std::path::PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file()).collect();
        paths.sort();
        let hit = paths.into_iter().find(|p| p.file_name().map(|n| cobweb_gltf::resolve::base_name(n.to_string_lossy().as_bytes()) == wanted).unwrap_or(false))?;
        std::fs::read(hit).ok()
    }
}

/// Files the caller holds (the viewer's dropped files), matched by base name ignoring case.
pub struct FileSet(pub Vec<(String, Vec<u8>)>);

impl FileSource for FileSet {
    fn find(&self, name: &str) -> Option<Vec<u8>> {
        let wanted = cobweb_gltf::resolve::base_name(name.as_bytes());
        self.0.iter().find(|(n, _)| cobweb_gltf::resolve::base_name(n.as_bytes()) == wanted).map(|(_, b)| b.clone())
    }
}
