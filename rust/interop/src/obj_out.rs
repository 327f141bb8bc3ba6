//! A trueSpace file → Wavefront OBJ + MTL, with the textures it names.
//!
//! One `g` group per object, `usemtl` per material; positions in world space, Y up, metres
//! (what Blender's and three.js's OBJ readers expect); UVs and normals as the glTF export has
//! them. Materials: Kd the colour, Ka = ka × colour, Ks = ks × white (× colour for metal, 0 for
//! flat), Ns from the highlight size through the same roughness the glTF export uses, d the
//! opacity, map_Kd the texture file (copied beside the .obj when it is found, as a PNG when no
//! browser shows its format) with its offset and repeat as `-o` and `-s`, and map_d a mask of
//! its alpha where that cuts the surface ([`image_out::for_obj`]).

use std::fmt::Write as _;

use cobweb_codec::{Error, File, Place, Shader};
use cobweb_gltf::{Warning, WarningCode};
use cobweb_gltf::TextureResolver;

use crate::image_out;
use crate::triangles::{self, Look, ObjectMesh, Space};
use crate::{Counts, Exported, OutFile};

/// `stem` names the .obj and .mtl (`dwarf` → `dwarf.obj`, `dwarf.mtl`).
pub fn to_obj(file: &File, stem: &str, textures: &dyn TextureResolver) -> Result<Exported, Error> {
    to_obj_beside(file, stem, textures, &|_, _| false)
}

/// [`to_obj`] into a folder that may hold files already: `taken(name, bytes)` says a file of that
/// name is there with other bytes, and an image is then given a numbered name rather than
/// written over it (models converted into one folder, each with its own `skin.bmp`, or a
/// user's own `leaf.png` beside the `leaf.tga` that becomes a PNG).
pub fn to_obj_beside(file: &File, stem: &str, textures: &dyn TextureResolver, taken: &dyn Fn(&str, &[u8]) -> bool) -> Result<Exported, Error> {
    let mut warnings = Vec::new();
    let objects = triangles::objects(file, Space::YUpMetres, true, &mut warnings);
    if objects.is_empty() {
        return Err(Error::cannot_write(Place::default(), "the file has no mesh with a face to write"));
    }
    let mtl_name = format!("{stem}.mtl");
    let mut obj = String::new();
    let mut mtl = String::new();
    let mut beside = Beside { images: Vec::new(), taken };
    let mut counts = Counts::default();
    let _ = writeln!(obj, "# written by cobweb from a trueSpace file\nmtllib {}", mtl_name);
    let _ = writeln!(mtl, "# written by cobweb from a trueSpace file");
    // OBJ indices are 1-based and count across the whole file.
    let (mut v0, mut t0, mut n0) = (1usize, 1usize, 1usize);
    for object in &objects {
        let group = token(&object.name);
        let _ = writeln!(obj, "g {group}");
        for p in &object.positions {
            let _ = writeln!(obj, "v {} {} {}", p[0], p[1], p[2]);
        }
        if let Some(uvs) = &object.uvs {
            for t in uvs {
                let _ = writeln!(obj, "vt {} {}", t[0], t[1]);
            }
        }
        for n in &object.normals {
            let _ = writeln!(obj, "vn {} {} {}", n[0], n[1], n[2]);
        }
        for part in &object.parts {
            let name = format!("{group}_mat{}", part.number);
            write_material(&mut mtl, &name, part.material.as_ref(), textures, &mut beside, object, &mut warnings, file);
            let _ = writeln!(obj, "usemtl {name}");
            for tri in part.indices.chunks_exact(3) {
                obj.push('f');
                for &i in tri {
                    let i = i as usize;
                    match object.uvs {
                        Some(_) => {
                            let _ = write!(obj, " {}/{}/{}", v0 + i, t0 + i, n0 + i);
                        }
                        None => {
                            let _ = write!(obj, " {}//{}", v0 + i, n0 + i);
                        }
                    }
                }
                obj.push('\n');
            }
            counts.parts += 1;
            counts.triangles += part.indices.len() / 3;
        }
        counts.objects += 1;
        counts.vertices += object.positions.len();
        v0 += object.positions.len();
        n0 += object.normals.len();
        t0 += object.uvs.as_ref().map_or(0, Vec::len);
    }
    let mut files = vec![OutFile { name: format!("{stem}.obj"), bytes: obj.into_bytes() }, OutFile { name: mtl_name, bytes: mtl.into_bytes() }];
    files.extend(beside.images);
    Ok(Exported { files, warnings, counts })
}

/// A name as one OBJ/MTL token: whitespace would split it into several group names.
fn token(name: &str) -> String {
    let t: String = name.chars().map(|c| if c.is_whitespace() || c.is_control() { '_' } else { c }).collect();
    if t.is_empty() {
        "object".into()
    } else {
        t
    }
}

/// The Blinn-Phong exponent that the glTF export's roughness stands for (its inverse mapping:
/// roughness⁴ = 2 / (Ns + 2)).
fn shininess(roughness: f32) -> f32 {
    let r4 = roughness.clamp(0.05, 1.0).powi(4);
    (2.0 / r4 - 2.0).clamp(0.0, 1000.0)
}

#[allow(clippy::too_many_arguments)]
fn write_material(mtl: &mut String, name: &str, look: Option<&Look>, textures: &dyn TextureResolver, beside: &mut Beside, object: &ObjectMesh, warnings: &mut Vec<Warning>, file: &File) {
    let spec = look.map(|l| l.spec.clone()).unwrap_or_else(cobweb_gltf::material::fallback);
    let c = spec.base_color;
    let (ka, ks, shader) = match look {
        Some(l) => (finite01(l.source.ka), finite01(l.source.ks), l.source.shader),
        None => (0.1, 0.0, Shader::Flat),
    };
    let ks_rgb = match shader {
        Shader::Flat => [0.0; 3],
        Shader::Metal => [ks * c[0], ks * c[1], ks * c[2]],
        _ => [ks; 3],
    };
    let _ = writeln!(mtl, "\nnewmtl {name}");
    let _ = writeln!(mtl, "Ka {} {} {}", ka * c[0], ka * c[1], ka * c[2]);
    let _ = writeln!(mtl, "Kd {} {} {}", c[0], c[1], c[2]);
    let _ = writeln!(mtl, "Ks {} {} {}", ks_rgb[0], ks_rgb[1], ks_rgb[2]);
    let _ = writeln!(mtl, "Ns {}", shininess(spec.roughness));
    let _ = writeln!(mtl, "d {}", spec.alpha);
    let _ = writeln!(mtl, "illum {}", if shader == Shader::Flat { 1 } else { 2 });
    let Some(texture) = &spec.texture else { return };
    let mut mask = None;
    let map = match textures.find(&texture.path) {
        Some(image) => {
            let out = image_out::for_obj(&token(&image.name), image.bytes, texture.overlay.then_some(c));
            mask = out.mask.map(|(name, bytes)| beside.add(name, bytes));
            beside.add(out.colour.0, out.colour.1)
        }
        None => {
            let wanted = token(&stored_base_name(&texture.path));
            warnings.push(Warning {
                code: WarningCode::MissingTexture,
                place: cobweb_gltf::scene::chunk_place(file, object.chunk),
                message: format!("{}: texture {} was not found; map_Kd names it without the file", object.name, cobweb_codec::serde_text::to_text(&texture.path)),
            });
            wanted
        }
    };
    let _ = writeln!(mtl, "map_Kd {}{map}", placement(texture));
    if let Some(mask) = mask {
        let _ = writeln!(mtl, "map_d {}{mask}", placement(texture));
    }
}

/// The images going beside the .obj, and what is there already.
struct Beside<'a> {
    images: Vec<OutFile>,
    taken: &'a dyn Fn(&str, &[u8]) -> bool,
}

impl Beside<'_> {
    /// Adds an image under `name` (once: materials share textures) and gives the name; a
    /// different image already under that name, among these (whatever the case: Windows and
    /// macOS folders take `Skin.bmp` for `skin.bmp`) or in the folder, gets a numbered one
    /// instead.
    fn add(&mut self, name: String, bytes: Vec<u8>) -> String {
        let among = |images: &[OutFile], c: &str| images.iter().position(|f| f.name.eq_ignore_ascii_case(c));
        let chosen = crate::file_names::first_free(&name, |c| match among(&self.images, c) {
            Some(i) => self.images[i].bytes == bytes,
            None => !(self.taken)(c, &bytes),
        });
        if let Some(i) = among(&self.images, &chosen) {
            return self.images[i].name.clone();
        }
        self.images.push(OutFile { name: chosen.clone(), bytes });
        chosen
    }
}

/// trueSpace's texture offset and repeat as MTL's `-o` and `-s` options (with a blank after),
/// or nothing for the default placement. OBJ's V runs up as trueSpace's does, so the numbers go
/// as they are (t = uv·repeat + offset), as three.js's and Blender's MTL readers apply them.
fn placement(t: &cobweb_gltf::material::TextureRef) -> String {
    let fix = |v: f32, d: f32| if v.is_finite() { v } else { d };
    let (offset, repeat) = ([fix(t.offset[0], 0.0), fix(t.offset[1], 0.0)], [fix(t.repeat[0], 1.0), fix(t.repeat[1], 1.0)]);
    let mut out = String::new();
    if offset != [0.0, 0.0] {
        let _ = write!(out, "-o {} {} 0 ", offset[0], offset[1]);
    }
    if repeat != [1.0, 1.0] {
        let _ = write!(out, "-s {} {} 1 ", repeat[0], repeat[1]);
    }
    out
}

/// The last component of a stored path, its case kept (a reader on a case-sensitive system
/// needs the name as the file was called).
fn stored_base_name(path: &[u8]) -> String {
    let path = cobweb_gltf::resolve::stored_name(path);
    let start = path.iter().rposition(|&b| b == b'\\' || b == b'/' || b == b':').map_or(0, |i| i + 1);
    cobweb_codec::serde_text::to_text(&path[start..]).trim().to_string()
}

fn finite01(x: f32) -> f32 {
    if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    }
}
