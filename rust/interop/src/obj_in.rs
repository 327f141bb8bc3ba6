//! Wavefront OBJ (+ MTL, textures) → [`SceneIn`], with `tobj` (triangulated, one index per
//! corner). Consecutive tobj models of one name (a group that changes material) are one object.
//! OBJ is Y up with counter-clockwise fronts and V up; V is turned to glTF's convention here so
//! the trueSpace builder has one convention to undo.

use std::io::BufReader;

use crate::image_out;
use crate::import::*;

pub struct Read {
    pub scene: SceneIn,
    pub warnings: Vec<String>,
}

const IDENTITY: ColumnMajor = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

pub fn read(bytes: &[u8], files: &dyn FileSource) -> Result<Read, ImportError> {
    let (text, latin1) = crate::text_in::decode(bytes);
    let cleaned = crate::obj_lines::clean(&text);
    // With every face left out, why the first was is the error.
    if let (0, Some((line, what))) = (cleaned.faces, &cleaned.first_left_out) {
        return Err(ImportError::new(format!("line {line}"), what.clone()));
    }
    let mut warnings = Vec::new();
    if latin1 {
        warnings.push(crate::text_in::latin1_warning("the OBJ file"));
    }
    warnings.extend(cleaned.notes);
    let text = cleaned.text;
    let options = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let missing_mtl = std::cell::RefCell::new(Vec::new());
    let mtl_warnings = std::cell::RefCell::new(Vec::new());
    let placements = std::cell::RefCell::new(std::collections::HashMap::new());
    let loaded = tobj::load_obj_buf(&mut BufReader::new(text.as_bytes()), &options, |path| {
        let name = path.to_string_lossy().into_owned();
        match files.find(&name) {
            Some(mtl) => Ok(crate::mtl_in::read(&mtl, &name, &mut mtl_warnings.borrow_mut(), &mut placements.borrow_mut())),
            None => {
                missing_mtl.borrow_mut().push(name);
                Err(tobj::LoadError::OpenFileFailed)
            }
        }
    });
    let (models, materials) = loaded.map_err(|e| ImportError::new("OBJ", e.to_string()))?;
    warnings.extend(mtl_warnings.into_inner());
    for name in missing_mtl.into_inner() {
        warnings.push(format!("the material library {name} was not found; faces are grey"));
    }
    let materials = match materials {
        Ok(m) => m,
        Err(tobj::LoadError::OpenFileFailed) => Vec::new(),
        Err(e) => {
            warnings.push(format!("the material library could not be read ({e}); faces are grey"));
            Vec::new()
        }
    };
    let placements = placements.into_inner();
    let mut images: Vec<ImageIn> = Vec::new();
    let materials_in = materials
        .iter()
        .map(|m| {
            let texture = m.diffuse_texture.as_ref().and_then(|t| {
                let found = files.find(t);
                let Some(bytes) = found else {
                    warnings.push(format!("material {}: texture {t} was not found", m.name));
                    return None;
                };
                // MTL has no alpha mode: a texture's alpha is meant only where `map_d` says so,
                // naming the texture itself or a mask whose alpha (or grey) the texture takes.
                let converted = match m.dissolve_texture.as_deref() {
                    None => image_out::for_truespace(t, bytes, false),
                    Some(d) if same_file(d, t) => image_out::for_truespace(t, bytes, true),
                    Some(d) => match files.find(d) {
                        Some(mask) => {
                            let (image, note) = image_out::with_mask(t, bytes, d, &mask);
                            warnings.extend(note.map(|n| format!("material {}: {n}", m.name)));
                            image
                        }
                        None => {
                            warnings.push(format!("material {}: the alpha map {d} was not found; the texture's own alpha is used", m.name));
                            image_out::for_truespace(t, bytes, true)
                        }
                    },
                };
                match converted {
                    Ok(image) => Some(add_image(&mut images, image)),
                    Err(e) => {
                        warnings.push(format!("material {}: {e}", m.name));
                        None
                    }
                }
            });
            // Ns (Phong exponent) → roughness as the glTF export reads an exponent.
            let roughness = m.shininess.map_or(0.6, |n| (2.0 / (n.max(0.0) + 2.0)).sqrt().sqrt());
            MaterialIn {
                name: m.name.clone(),
                color: m.diffuse.unwrap_or([0.8, 0.8, 0.8]),
                alpha: m.dissolve.unwrap_or(1.0),
                metallic: 0.0,
                roughness,
                placement: placements.get(&m.name).copied().filter(|_| texture.is_some()).unwrap_or_default(),
                texture,
            }
        })
        .collect();
    let mut roots: Vec<NodeIn> = Vec::new();
    for model in models {
        let mesh = &model.mesh;
        let positions: Vec<[f32; 3]> = mesh.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
        // tobj lists a normal and a UV only for the corners that give one, so when some faces
        // give them and some do not, the lists no longer line up with the vertices.
        let whole = |len: usize, what: &str, warnings: &mut Vec<String>| {
            let whole = len == positions.len();
            if len > 0 && !whole {
                let name = if model.name.is_empty() { "object" } else { &model.name };
                warnings.push(format!("{name}: some faces give {what} and some do not, which cannot be told apart; its {what} are dropped"));
            }
            len > 0 && whole
        };
        let normals = whole(mesh.normals.len() / 3, "normals", &mut warnings).then(|| mesh.normals.chunks_exact(3).map(|n| [n[0], n[1], n[2]]).collect::<Vec<_>>());
        let uvs = whole(mesh.texcoords.len() / 2, "texture coordinates", &mut warnings).then(|| mesh.texcoords.chunks_exact(2).map(|t| [t[0], 1.0 - t[1]]).collect::<Vec<_>>());
        let triangles: Vec<[u32; 3]> = mesh.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        let part = PartIn { material: mesh.material_id.filter(|&i| i < materials.len()), positions, normals, uvs, triangles };
        match roots.last_mut() {
            Some(last) if last.name == model.name => {
                if let Some(m) = last.mesh.as_mut() {
                    m.parts.push(part);
                }
            }
            _ => roots.push(NodeIn {
                name: if model.name.is_empty() { "object".into() } else { model.name.clone() },
                world: IDENTITY,
                mesh: Some(MeshIn { parts: vec![part] }),
                light: None,
                children: Vec::new(),
            }),
        }
    }
    Ok(Read { scene: SceneIn { roots, materials: materials_in, images }, warnings })
}

/// Two names from an MTL for one file: the same base name, in any case.
fn same_file(a: &str, b: &str) -> bool {
    let base = |s: &str| s.rsplit(['/', '\\']).next().unwrap_or(s).trim().to_ascii_lowercase();
    base(a) == base(b)
}

/// The index of `image` among the files written beside the .cob: materials share a texture, but
/// one texture given different masks by two materials is two images, the second numbered.
fn add_image(images: &mut Vec<ImageIn>, mut image: ImageIn) -> usize {
    let among = |images: &[ImageIn], c: &str| images.iter().position(|i| i.name.eq_ignore_ascii_case(c));
    image.name = crate::file_names::first_free(&image.name, |c| among(images, c).is_none_or(|i| images[i].bytes == image.bytes));
    if let Some(i) = among(images, &image.name) {
        return i;
    }
    images.push(image);
    images.len() - 1
}
