//! cobweb-interop: the formats other tools read and write, to and from trueSpace files.
//!
//! Out of trueSpace: [`obj_out`] (Wavefront OBJ + MTL, textures beside them) and [`stl_out`]
//! (binary STL), both from the triangles and world matrices the glTF converter builds
//! ([`triangles`]), so that every format shows the same surface.
//!
//! Into trueSpace: [`gltf_in`] (GLB, .gltf) and [`obj_in`] (OBJ, its MTL read by [`mtl_in`])
//! read into one neutral scene ([`import`]), which [`cob_build`] turns into the codec's model,
//! written by the codec's own writers in either flavour, textures beside it ([`image_out`]).

pub mod cob_build;
pub mod file_names;
pub mod gltf_accessor;
pub mod gltf_in;
pub mod image_out;
pub mod import;
pub mod mtl_in;
pub mod obj_in;
pub mod obj_lines;
pub mod obj_out;
pub mod stl_out;
pub mod text_in;
pub mod triangles;

pub use import::{DirectoryFiles, FileSet, FileSource, ImportError, NoFiles};

use cobweb_gltf::Warning;

/// One file of a conversion's result: the main file first, then what travels with it (the
/// `.mtl`, textures), each named as it must be written beside the main file.
#[derive(Clone, Debug, PartialEq)]
pub struct OutFile {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// What a conversion made, counted: what a reader of the result should find.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Objects (meshes) written.
    pub objects: usize,
    /// One per object and material: what OBJ readers make a mesh of.
    pub parts: usize,
    /// Vertex records written (OBJ `v` lines; STL has 3 per triangle).
    pub vertices: usize,
    pub triangles: usize,
}

#[derive(Clone, Debug)]
pub struct Exported {
    /// The main file first.
    pub files: Vec<OutFile>,
    pub warnings: Vec<Warning>,
    pub counts: Counts,
}

/// A model converted into a trueSpace file.
#[derive(Clone, Debug)]
pub struct Imported {
    /// The `.cob` (or `.scn`, when the source has lights) first, then its textures.
    pub files: Vec<OutFile>,
    /// What was not converted, or converted approximately, one sentence each.
    pub warnings: Vec<String>,
    pub counts: cob_build::BuiltCounts,
}

/// The input formats [`to_cob`] takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// GLB or `.gltf` JSON (told apart by the `gltf` crate).
    Gltf,
    Obj,
}

impl Source {
    /// From a file name's extension, case-insensitively.
    pub fn from_name(name: &str) -> Option<Source> {
        let ext = name.rsplit_once('.')?.1.to_ascii_lowercase();
        match ext.as_str() {
            "glb" | "gltf" => Some(Source::Gltf),
            "obj" => Some(Source::Obj),
            _ => None,
        }
    }
}

/// Converts a glTF or OBJ model into a trueSpace file of `flavour`; `stem` names the output
/// (`stem.cob`, or `stem.scn` when there are lights), `files` gives what the model refers to.
/// Nothing is produced unless the whole model converts.
pub fn to_cob(bytes: &[u8], source: Source, stem: &str, files: &dyn FileSource, flavour: cobweb_codec::Flavour) -> Result<Imported, ImportError> {
    to_cob_beside(bytes, source, stem, files, flavour, &|_, _| false)
}

/// [`to_cob`] into a folder that may hold files already: `taken(name, bytes)` says a file of that
/// name is there with other bytes, and a texture is then given a numbered name (which the
/// trueSpace file names) rather than written over it.
pub fn to_cob_beside(bytes: &[u8], source: Source, stem: &str, files: &dyn FileSource, flavour: cobweb_codec::Flavour, taken: &dyn Fn(&str, &[u8]) -> bool) -> Result<Imported, ImportError> {
    let (mut scene, mut warnings) = match source {
        Source::Gltf => {
            let r = gltf_in::read(bytes, files)?;
            (r.scene, r.warnings)
        }
        Source::Obj => {
            let r = obj_in::read(bytes, files)?;
            (r.scene, r.warnings)
        }
    };
    warnings.extend(cob_build::storable_image_names(&mut scene.images));
    warnings.extend(unclaimed_names(&mut scene.images, taken));
    let mut built = cob_build::build(&scene);
    if flavour == cobweb_codec::Flavour::Ascii {
        cob_build::integer_free_colours(&mut built.file);
    }
    warnings.extend(built.warnings.iter().map(|w| w.message.clone()));
    if built.counts.objects == 0 && built.counts.lights == 0 {
        return Err(ImportError::new("model", "it holds no mesh with a triangle and no light: there is nothing to write"));
    }
    let written = cobweb_codec::write(&built.file, flavour).map_err(|e| ImportError::new("writing the trueSpace file", e.message))?;
    warnings.extend(written.warnings.iter().map(|w| w.message.clone()));
    let ext = if built.counts.lights > 0 { "scn" } else { "cob" };
    let mut out = vec![OutFile { name: format!("{stem}.{ext}"), bytes: written.bytes }];
    out.extend(scene.images.into_iter().filter(|i| !i.bytes.is_empty()).map(|i| OutFile { name: i.name, bytes: i.bytes }));
    Ok(Imported { files: out, warnings, counts: built.counts })
}

/// Renames each image to be written whose name `taken` says holds other bytes where it goes:
/// `name~2.ext`, `name~3.ext`..., unique among the others whatever their case.
fn unclaimed_names(images: &mut [import::ImageIn], taken: &dyn Fn(&str, &[u8]) -> bool) -> Vec<String> {
    let mut warnings = Vec::new();
    for i in 0..images.len() {
        if images[i].bytes.is_empty() || !taken(&images[i].name, &images[i].bytes) {
            continue;
        }
        let old = images[i].name.clone();
        let candidate = file_names::first_free(&old, |c| c != old && !images.iter().any(|o| o.name.eq_ignore_ascii_case(c)) && !taken(c, &images[i].bytes));
        warnings.push(format!("the texture {old} is written as {candidate}: where the trueSpace file goes, {old} holds another file"));
        images[i].name = candidate;
    }
    warnings
}
