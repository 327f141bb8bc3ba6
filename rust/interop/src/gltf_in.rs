//! glTF 2.0 (GLB or `.gltf`) → [`SceneIn`], with the `gltf` crate's validating reader. Buffers
//! and images come from the GLB's BIN chunk, data URIs, or the caller's [`FileSource`], never
//! from the file system behind the caller's back. Every accessor is checked against its buffer
//! before it is read, so a bad count is an error naming it, not a huge allocation or a panic.

use base64::Engine as _;
use gltf::mesh::Mode;

use crate::image_out;
use crate::import::*;

pub struct Read {
    pub scene: SceneIn,
    pub warnings: Vec<String>,
}

fn err(place: impl Into<String>, message: impl Into<String>) -> ImportError {
    ImportError::new(place, message)
}

/// `%20` and friends in a URI, as the glTF spec says URIs are encoded.
fn percent_decode(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let Some(b) = std::str::from_utf8(&bytes[i + 1..i + 3]).ok().and_then(|h| u8::from_str_radix(h, 16).ok()) {
                out.push(b);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// A `data:` URI's bytes (`;base64` only, as glTF writers use).
fn data_uri(uri: &str, place: &str) -> Result<Vec<u8>, ImportError> {
    let (head, data) = uri.split_once(',').ok_or_else(|| err(place, "the data URI has no comma before its data"))?;
    if !head.ends_with(";base64") {
        return Err(err(place, format!("the data URI `{}` is not base64", head.chars().take(60).collect::<String>())));
    }
    base64::engine::general_purpose::STANDARD.decode(data.trim()).map_err(|e| err(place, format!("the data URI's base64 is broken: {e}")))
}

fn load(uri: &str, place: &str, files: &dyn FileSource) -> Result<Vec<u8>, ImportError> {
    if uri.starts_with("data:") {
        return data_uri(uri, place);
    }
    let name = percent_decode(uri);
    files.find(&name).ok_or_else(|| err(format!("{place} ({name})"), format!("the file {name} it names was not found (give it beside the model, or drop it with the model)")))
}

/// The GLB header's total length, checked before the `gltf` crate reads it: it subtracts the
/// header's 12 bytes from that length unchecked (an overflow panic in a build with overflow
/// checks, a wrapped length otherwise).
fn check_glb_header(bytes: &[u8]) -> Result<(), ImportError> {
    if let Some(field) = bytes.strip_prefix(b"glTF").and_then(|rest| rest.get(4..8)) {
        let length = u32::from_le_bytes(field.try_into().expect("four bytes"));
        if length < 12 {
            return Err(err("GLB header, byte 8", format!("the file's length is given as {length} bytes, less than the 12-byte header itself")));
        }
    }
    Ok(())
}

/// Every primitive's POSITION names an accessor the file has: the `gltf` crate's validation
/// looks that accessor up unchecked (a panic), before its own index checks would refuse it.
fn check_position_accessors(root: &gltf::json::Root) -> Result<(), ImportError> {
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let position = primitive.attributes.get(&gltf::json::validation::Checked::Valid(gltf::Semantic::Positions));
            if let Some(index) = position.filter(|i| i.value() >= root.accessors.len()) {
                return Err(err(
                    format!("meshes[{m}].primitives[{p}].attributes.POSITION"),
                    format!("names accessor {}, but the file has {}", index.value(), root.accessors.len()),
                ));
            }
        }
    }
    Ok(())
}

/// The document, validated by the `gltf` crate once the checks above have passed.
fn parse(bytes: &[u8]) -> Result<gltf::Gltf, ImportError> {
    check_glb_header(bytes)?;
    let unchecked = gltf::Gltf::from_slice_without_validation(bytes).map_err(|e| err("glTF", e.to_string()))?;
    let mut root = unchecked.document.into_json();
    check_position_accessors(&root)?;
    // Read by `gltf_accessor` (integer positions, normals and UVs); the `gltf` crate would
    // refuse the file for requiring an extension it does not know.
    root.extensions_required.retain(|e| e != "KHR_mesh_quantization");
    let document = gltf::Document::from_json(root).map_err(|e| err("glTF", e.to_string()))?;
    Ok(gltf::Gltf { document, blob: unchecked.blob })
}

pub fn read(bytes: &[u8], files: &dyn FileSource) -> Result<Read, ImportError> {
    let gltf = parse(bytes)?;
    let mut warnings = Vec::new();
    let doc = &gltf.document;
    for ext in doc.extensions_required() {
        if !matches!(ext, "KHR_lights_punctual" | "KHR_texture_transform" | "KHR_materials_pbrSpecularGlossiness") {
            return Err(err("extensionsRequired", format!("the extension {ext} is required and not supported")));
        }
    }
    let mut buffers = Vec::new();
    for b in doc.buffers() {
        let place = format!("buffers[{}]", b.index());
        let data = match b.source() {
            gltf::buffer::Source::Bin => gltf.blob.clone().ok_or_else(|| err(&place, "names the GLB's BIN chunk, which the file does not have"))?,
            gltf::buffer::Source::Uri(uri) => load(uri, &place, files)?,
        };
        if data.len() < b.length() {
            return Err(err(place, format!("holds {} bytes but declares {}", data.len(), b.length())));
        }
        buffers.push(data);
    }
    // Every view inside its buffer, every accessor inside its view.
    for v in doc.views() {
        let end = v.offset().checked_add(v.length());
        if !matches!(end, Some(e) if e <= buffers[v.buffer().index()].len()) {
            return Err(err(format!("bufferViews[{}]", v.index()), format!("bytes {}..{} lie outside buffer {}", v.offset(), v.offset() as u128 + v.length() as u128, v.buffer().index())));
        }
    }
    for a in doc.accessors() {
        crate::gltf_accessor::check(&a)?;
    }
    // Images that a material shows with their alpha: kept with it for trueSpace.
    let see_through: std::collections::HashSet<usize> = doc
        .materials()
        .filter(|m| m.alpha_mode() != gltf::material::AlphaMode::Opaque)
        .filter_map(|m| base_texture(&m).map(|t| t.texture().source().index()))
        .collect();
    let mut images = Vec::new();
    // Read from the JSON, not `Image::source`, which unwraps a missing `uri` and a missing
    // `mimeType` beside a `bufferView` (both required by glTF; its validation checks neither).
    for (index, img) in doc.as_json().images.iter().enumerate() {
        let place = format!("images[{index}]");
        let label = || img.name.clone().unwrap_or_else(|| format!("image{index}"));
        let (bytes, name) = match (&img.buffer_view, &img.uri) {
            (Some(view), _) => {
                // Validated: the view exists and lies inside its buffer (checked above).
                let view = doc.views().nth(view.value()).ok_or_else(|| err(&place, "names a bufferView the file does not have"))?;
                (buffers[view.buffer().index()][view.offset()..view.offset() + view.length()].to_vec(), label())
            }
            (None, Some(uri)) => {
                let name = if uri.starts_with("data:") { label() } else { percent_decode(uri) };
                (load(uri, &place, files)?, name)
            }
            (None, None) => {
                warnings.push(format!("{place}: has neither a uri nor a bufferView; the material keeps its colour"));
                images.push(None);
                continue;
            }
        };
        match image_out::for_truespace(&name, bytes, see_through.contains(&index)) {
            Ok(image) => images.push(Some(image)),
            Err(e) => {
                warnings.push(format!("{place}: {e}; the material keeps its colour"));
                images.push(None);
            }
        }
    }
    let mut kept_images = Vec::new();
    let mut image_index = Vec::new();
    for image in images {
        image_index.push(image.map(|i| {
            // Two images of one name would overwrite each other beside the .cob.
            let name = crate::file_names::first_free(&i.name, |c| !kept_images.iter().any(|k: &ImageIn| k.name.eq_ignore_ascii_case(c)));
            kept_images.push(ImageIn { name, bytes: i.bytes });
            kept_images.len() - 1
        }));
    }
    let materials = doc
        .materials()
        .map(|m| {
            let pbr = m.pbr_metallic_roughness();
            // The specular-glossiness workflow (Sketchfab's exports of 2018–2020), where a file
            // gives it, in preference to its metallic-roughness fallback as the extension asks.
            let gloss = m.pbr_specular_glossiness();
            let (c, metallic, roughness) = match &gloss {
                Some(g) => (g.diffuse_factor(), 0.0, 1.0 - g.glossiness_factor()),
                None => (pbr.base_color_factor(), pbr.metallic_factor(), pbr.roughness_factor()),
            };
            let texture = base_texture(&m).and_then(|t| image_index.get(t.texture().source().index()).copied().flatten());
            if m.alpha_mode() == gltf::material::AlphaMode::Mask {
                warnings.push(format!("materials[{}]: an alpha mask has no cutoff in trueSpace; its texture's alpha is kept, which trueSpace shows as transparency", m.index().unwrap_or(0)));
            }
            MaterialIn {
                name: m.name().unwrap_or("material").to_string(),
                color: [srgb(c[0]), srgb(c[1]), srgb(c[2])],
                alpha: if m.alpha_mode() == gltf::material::AlphaMode::Opaque { 1.0 } else { c[3] },
                metallic,
                roughness,
                texture,
                // KHR_texture_transform is baked into the UVs instead (it may rotate).
                placement: Default::default(),
            }
        })
        .collect();
    let scene = doc.default_scene().or_else(|| doc.scenes().next());
    let mut roots = Vec::new();
    if let Some(scene) = scene {
        check_forest(&doc, &scene)?;
        within_budget(&scene)?;
        for n in scene.nodes() {
            roots.push(node(&n, &IDENTITY, &buffers, &mut warnings, 0)?);
        }
    } else {
        warnings.push("the file has no scene: nothing to convert".into());
    }
    if doc.skins().next().is_some() {
        warnings.push("skins are not converted: meshes are written in their rest pose".into());
    }
    if doc.animations().next().is_some() {
        warnings.push("animations are not converted".into());
    }
    Ok(Read { scene: SceneIn { roots, materials, images: kept_images }, warnings })
}

const IDENTITY: ColumnMajor = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];

fn mul(a: &ColumnMajor, b: &ColumnMajor) -> ColumnMajor {
    let mut r = [[0.0f32; 4]; 4];
    for c in 0..4 {
        for row in 0..4 {
            r[c][row] = (0..4).map(|k| a[k][row] as f64 * b[c][k] as f64).sum::<f64>() as f32;
        }
    }
    r
}

/// Linear → sRGB display value: the inverse of the export's sRGB → linear.
pub fn srgb(c: f32) -> f32 {
    let c = if c.is_finite() { c.clamp(0.0, 1.0) } else { 1.0 };
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Triangles an import writes at most, unless the file holds more itself (ten benchmark
/// spheres). trueSpace has no instancing, so every node that uses a mesh gets its own copy: a
/// 584 KB glTF of 2,000 nodes on one 20,000-triangle mesh wrote a 1.4 GB .cob with 4 GB of
/// memory, and ten times the nodes would take ten times that.
pub const MAX_TRIANGLES: usize = 10_000_000;

/// glTF's nodes make disjoint trees: a node has one parent at most, a scene's roots none, and
/// each is listed once. Checked before the nodes are walked: a 1.5 KB file whose 60 nodes each
/// listed the next one twice made the walk 2^60 steps long, and a cycle never ended.
fn check_forest(doc: &gltf::Document, scene: &gltf::Scene) -> Result<(), ImportError> {
    let count = doc.nodes().len();
    let mut parent: Vec<Option<usize>> = vec![None; count];
    for n in doc.nodes() {
        for c in n.children() {
            if let Some(first) = parent[c.index()].replace(n.index()) {
                return Err(err(format!("nodes[{}]", c.index()), format!("is a child of nodes[{first}] and again of nodes[{}]; glTF's nodes make trees, one parent each", n.index())));
            }
        }
    }
    let mut listed = vec![false; count];
    for n in scene.nodes() {
        if let Some(p) = parent[n.index()] {
            return Err(err(format!("nodes[{}]", n.index()), format!("is a root of the scene and a child of nodes[{p}]")));
        }
        if std::mem::replace(&mut listed[n.index()], true) {
            return Err(err(format!("nodes[{}]", n.index()), "is listed twice among the scene's roots"));
        }
    }
    Ok(())
}

/// Refuses a scene whose nodes would write more than [`MAX_TRIANGLES`] triangles, or twice
/// what its meshes hold each once if that is more (a single scan of 20 million converts),
/// before any mesh is decoded. The nodes make trees (`check_forest`), so each is met once.
fn within_budget(scene: &gltf::Scene) -> Result<(), ImportError> {
    let (mut written, mut held) = (0usize, 0usize);
    let mut counted = std::collections::HashSet::new();
    let mut stack: Vec<gltf::Node> = scene.nodes().collect();
    while let Some(n) = stack.pop() {
        if let Some(m) = n.mesh() {
            let t = triangles_in(&m);
            written = written.saturating_add(t);
            if counted.insert(m.index()) {
                held = held.saturating_add(t);
            }
        }
        stack.extend(n.children());
    }
    let most = MAX_TRIANGLES.max(held.saturating_mul(2));
    if written > most {
        return Err(err(
            format!("scenes[{}]", scene.index()),
            format!("its nodes use meshes of {written} triangles in all, more than the {most} an import writes for meshes of {held} (trueSpace has no instancing: each node gets its own copy of its mesh)"),
        ));
    }
    Ok(())
}

/// The triangles `m` holds, from its accessors' counts (before anything is decoded).
fn triangles_in(m: &gltf::Mesh) -> usize {
    m.primitives()
        .map(|p| p.indices().map(|a| a.count()).or_else(|| p.get(&gltf::Semantic::Positions).map(|a| a.count())).unwrap_or(0) / 3)
        .fold(0, usize::saturating_add)
}

fn node(n: &gltf::Node, parent: &ColumnMajor, buffers: &[Vec<u8>], warnings: &mut Vec<String>, depth: usize) -> Result<NodeIn, ImportError> {
    if depth > 256 {
        return Err(err(format!("nodes[{}]", n.index()), "the node tree is more than 256 deep"));
    }
    let world = mul(parent, &n.transform().matrix());
    let name = n.name().map(str::to_string).unwrap_or_else(|| format!("node{}", n.index()));
    if n.camera().is_some() {
        warnings.push(format!("nodes[{}] ({name}): cameras are not converted (trueSpace's Came layout is not known)", n.index()));
    }
    if n.skin().is_some() {
        warnings.push(format!("nodes[{}] ({name}): its skin is not converted", n.index()));
    }
    let mesh = match n.mesh() {
        Some(m) => Some(mesh(&m, buffers, warnings)?),
        None => None,
    };
    let light = n.light().map(|l| {
        use gltf::khr_lights_punctual::Kind;
        let c = l.color();
        let (kind, angle, hotspot) = match l.kind() {
            Kind::Directional => (LightType::Directional, 0.0, 0.0),
            Kind::Point => (LightType::Point, 0.0, 0.0),
            Kind::Spot { inner_cone_angle, outer_cone_angle } => (LightType::Spot, (outer_cone_angle * 2.0).to_degrees(), (inner_cone_angle * 2.0).to_degrees()),
        };
        LightIn { kind, color: [srgb(c[0]), srgb(c[1]), srgb(c[2])], angle, hotspot }
    });
    let mut children = Vec::new();
    for c in n.children() {
        children.push(node(&c, &world, buffers, warnings, depth + 1)?);
    }
    Ok(NodeIn { name, world, mesh, light, children })
}

fn mesh(m: &gltf::Mesh, buffers: &[Vec<u8>], warnings: &mut Vec<String>) -> Result<MeshIn, ImportError> {
    let mut parts = Vec::new();
    if m.weights().is_some() || m.primitives().any(|p| p.morph_targets().next().is_some()) {
        warnings.push(format!("meshes[{}]: morph targets are not converted (the base shape is)", m.index()));
    }
    for p in m.primitives() {
        let place = format!("meshes[{}].primitives[{}]", m.index(), p.index());
        let check = |semantic: &str, a: Option<gltf::Accessor>, dims: &[gltf::accessor::Dimensions], types: &[gltf::accessor::DataType]| -> Result<(), ImportError> {
            if let Some(a) = a {
                if !dims.contains(&a.dimensions()) || !types.contains(&a.data_type()) {
                    return Err(err(format!("{place}.{semantic} (accessors[{}])", a.index()), format!("{:?} {:?} is not a type glTF allows here", a.dimensions(), a.data_type())));
                }
            }
            Ok(())
        };
        use gltf::accessor::{DataType as T, Dimensions as D};
        // The base colour texture's UV set, which a texture transform may change.
        let texture = base_texture(&p.material());
        let transform = texture.as_ref().and_then(|t| t.texture_transform());
        let set = transform.as_ref().and_then(|x| x.tex_coord()).or(texture.as_ref().map(|t| t.tex_coord())).unwrap_or(0);
        let uv_semantic = format!("TEXCOORD_{set}");
        // The types glTF allows, with KHR_mesh_quantization's integers.
        check("POSITION", p.get(&gltf::Semantic::Positions), &[D::Vec3], &[T::F32, T::I8, T::U8, T::I16, T::U16])?;
        check("NORMAL", p.get(&gltf::Semantic::Normals), &[D::Vec3], &[T::F32, T::I8, T::I16])?;
        check(&uv_semantic, p.get(&gltf::Semantic::TexCoords(set)), &[D::Vec2], &[T::F32, T::I8, T::U8, T::I16, T::U16])?;
        check("indices", p.indices(), &[D::Scalar], &[T::U8, T::U16, T::U32])?;
        let Some(positions) = p.get(&gltf::Semantic::Positions) else {
            warnings.push(format!("{place}: no POSITION; left out"));
            continue;
        };
        let positions: Vec<[f32; 3]> = crate::gltf_accessor::floats(&positions, buffers)?;
        let normals = p.get(&gltf::Semantic::Normals).map(|a| crate::gltf_accessor::floats(&a, buffers)).transpose()?;
        let mut uvs = p.get(&gltf::Semantic::TexCoords(set)).map(|a| crate::gltf_accessor::floats::<2>(&a, buffers)).transpose()?;
        if let (Some(uvs), Some(x)) = (uvs.as_mut(), &transform) {
            transform_uvs(uvs, x.offset(), x.rotation(), x.scale());
        }
        let indices: Vec<u32> = match p.indices() {
            Some(a) => crate::gltf_accessor::indices(&a, buffers)?,
            None => (0..positions.len() as u32).collect(),
        };
        if let Some(bad) = indices.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(err(format!("{place}.indices"), format!("index {bad} is past the {} vertices", positions.len())));
        }
        let triangles: Vec<[u32; 3]> = match p.mode() {
            Mode::Triangles => indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
            Mode::TriangleStrip => (2..indices.len()).map(|k| if k % 2 == 0 { [indices[k - 2], indices[k - 1], indices[k]] } else { [indices[k - 1], indices[k - 2], indices[k]] }).collect(),
            Mode::TriangleFan => (2..indices.len()).map(|k| [indices[0], indices[k - 1], indices[k]]).collect(),
            other => {
                warnings.push(format!("{place}: {other:?} primitives are not faces; left out"));
                continue;
            }
        };
        if normals.as_ref().is_some_and(|n| n.len() != positions.len()) || uvs.as_ref().is_some_and(|t| t.len() != positions.len()) {
            return Err(err(place, "its attributes do not all have the same count"));
        }
        parts.push(PartIn { material: p.material().index(), positions, normals, uvs, triangles });
    }
    Ok(MeshIn { parts })
}

/// The texture that colours a material: the specular-glossiness diffuse texture where the
/// material has that workflow, else the base colour texture.
fn base_texture<'a>(m: &gltf::Material<'a>) -> Option<gltf::texture::Info<'a>> {
    match m.pbr_specular_glossiness() {
        Some(g) => g.diffuse_texture(),
        None => m.pbr_metallic_roughness().base_color_texture(),
    }
}

/// KHR_texture_transform baked into the UVs: uv' = T · R · S · uv, as the extension says, with
/// R turning counter-clockwise in glTF's UV space (v down): u' = cos·u + sin·v. The GLSL in the
/// extension's text turns the other way (KhronosGroup/glTF#1563); its sample model, Blender's,
/// Babylon's and three.js's importers all turn this way.
fn transform_uvs(uvs: &mut [[f32; 2]], offset: [f32; 2], rotation: f32, scale: [f32; 2]) {
    let (sin, cos) = rotation.sin_cos();
    for uv in uvs {
        let (u, v) = (uv[0] * scale[0], uv[1] * scale[1]);
        *uv = [cos * u + sin * v + offset[0], -sin * u + cos * v + offset[1]];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_texture_transform_scales_then_rotates_then_offsets_the_uvs() {
        // The extension's own example: a quarter turn maps (1, 0) to (0, −1).
        let mut uvs = [[1.0, 0.0], [0.5, 0.5]];
        transform_uvs(&mut uvs, [0.25, 0.5], std::f32::consts::FRAC_PI_2, [2.0, 1.0]);
        let close = |a: [f32; 2], b: [f32; 2]| (a[0] - b[0]).abs() < 1e-6 && (a[1] - b[1]).abs() < 1e-6;
        assert!(close(uvs[0], [0.25, -1.5]), "{:?}", uvs[0]);
        assert!(close(uvs[1], [0.75, -0.5]), "{:?}", uvs[1]);
    }

    #[test]
    fn srgb_undoes_the_exports_linear_conversion() {
        for k in 0..=255 {
            let display = k as f32 / 255.0;
            let linear = if display <= 0.04045 { display / 12.92 } else { ((display + 0.055) / 1.055).powf(2.4) };
            assert!((srgb(linear) - display).abs() < 1e-5, "{display}");
        }
    }

    #[test]
    fn uris_are_percent_decoded_and_a_stray_percent_is_kept() {
        assert_eq!(percent_decode("my%20scene.bin"), "my scene.bin");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("a%zzb"), "a%zzb");
        assert_eq!(percent_decode("%C3%A9t%C3%A9.png"), "été.png");
    }

    #[test]
    fn a_data_uri_that_is_not_base64_is_refused() {
        assert!(data_uri("data:application/octet-stream,abc", "buffers[0]").unwrap_err().message.contains("not base64"));
        assert_eq!(data_uri("data:application/octet-stream;base64,AAEC", "buffers[0]").unwrap(), vec![0, 1, 2]);
    }
}
