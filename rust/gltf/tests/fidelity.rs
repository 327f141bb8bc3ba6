//! What a file says reaches the GLB: over the corpus and the trueSpace 5 fixtures (with their
//! hand-edit mutations, and a scene holding a chunk of every interpreted type, each chunk
//! mutated in turn), no chunk of a type the reader interprets is left as text only, and every
//! material that names a texture which is present comes out textured.

use crate::common;
#[path = "../../codec/tests/common/ts5.rs"]
mod ts5;
#[path = "../../codec/tests/common/edits.rs"]
mod edits;

use cobweb_codec::{registry, Body, ChunkType, File};
use cobweb_gltf::{material, scene, to_glb, DirectoryResolver, TextureResolver};
use common::*;
use serde_json::Value;

/// The files trueSpace wrote, and the older ASCII molecule.
fn corpus_files() -> impl Iterator<Item = &'static str> {
    TRUESPACE.into_iter().chain(["history/molecule_ascii.pre-5819.cob"])
}

/// The trueSpace 5 fixture as written, and as hand edits leave it (each edit one quirk of
/// ../shared/FORMAT-NOTES.md or a mutation of one), with the texture names they hold.
fn fixtures() -> Vec<(String, Vec<u8>)> {
    let wrap = |b: &str| b.replace("ZippedThumbnail:78 9c ", "ZippedThumbnail:78 9\nc ");
    let mut out = vec![
        ("as written".to_string(), ts5::assemble(&ts5::ts5_chunks())),
        ("stale count".into(), ts5::with("Mat1", |b| b.replace("30D:\\Source\\T3dcodeII\\tech01.bmp ", "30maps/Tech01.BMP"))),
        ("extra blanks".into(), ts5::with("Mat1", |b| b.replace("rgb ", "rgb   ").replace(" \n", "   \n"))),
        ("odd line".into(), ts5::with("Mat1", |b| b.replace("alpha", "edited by hand\nalpha"))),
        ("unquoted string".into(), ts5::with("ShBx", |b| b.replace("string \"D:\\Source\\T3dcodeII\\tech01.bmp\"", "string assets/tech01.bmp"))),
        ("wrapped hex".into(), ts5::with("BitM", wrap)),
    ];
    out.push(("crlf".into(), ts5::crlf(&out[0].1)));
    out.extend(scene_fixtures());
    out
}

/// The trueSpace 5 file with a chunk of every other interpreted type around it, as written, as
/// a CRLF copy, and with each chunk edited in each of the ways of `edits::MUTATIONS`.
fn scene_fixtures() -> Vec<(String, Vec<u8>)> {
    let chunks = ts5::scene_chunks();
    let mut out = vec![("scene".to_string(), ts5::assemble(&chunks)), ("scene crlf".into(), ts5::crlf(&ts5::assemble(&chunks)))];
    for (k, (header, body)) in chunks.iter().enumerate() {
        for (name, edit) in edits::MUTATIONS {
            if let Some(edited) = edit(body) {
                let mut mutated = chunks.clone();
                mutated[k].1 = edited;
                out.push((format!("scene, {header} with {name}"), ts5::assemble(&mutated)));
            }
        }
    }
    out
}

fn uninterpreted(file: &File) -> Vec<String> {
    file.chunks
        .iter()
        // Every type the registry lists is one the reader interprets (in the versions it knows).
        .filter(|c| matches!(c.body, Body::Raw(_)) && registry::knows(c.header.kind, c.header.major, c.header.minor))
        .map(|c| format!("{} V{}.{:02} id {}", c.header.kind, c.header.major, c.header.minor, c.header.id))
        .collect()
}

#[test]
fn no_chunk_of_an_interpreted_type_is_left_as_text_in_the_corpus_or_the_fixtures() {
    for name in corpus_files() {
        let file = read(name);
        assert_eq!(uninterpreted(&file), Vec::<String>::new(), "{name}");
    }
    for (name, bytes) in fixtures() {
        let d = cobweb_codec::read(&bytes).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(uninterpreted(&d.file), Vec::<String>::new(), "{name}: {:?}", d.warnings);
    }
}

/// For each material whose texture (Mat1 map or ShBx "file name") the resolver has: the glTF
/// material made for it has a base colour texture.
fn assert_present_textures_used(name: &str, file: &File, resolver: &dyn TextureResolver) -> usize {
    let converted = to_glb(file, resolver).unwrap_or_else(|e| panic!("{name}: {e}"));
    let json = glb_json(&converted.bytes);
    let textured: Vec<&str> = json["materials"]
        .as_array()
        .map(|m| m.iter().filter(|m| !m["pbrMetallicRoughness"]["baseColorTexture"].is_null()).filter_map(|m| m["name"].as_str()).collect())
        .unwrap_or_default();
    let mut warnings = Vec::new();
    let sc = scene::build(file, &mut warnings);
    let mut checked = 0;
    for node in &sc.nodes {
        if file.chunks[node.chunk].header.kind != ChunkType::POLH {
            continue;
        }
        for (k, m) in sc.children_of(file, node.chunk, |b| match b {
            Body::Material(m) => Some(m),
            _ => None,
        }) {
            let shader_box = sc.children_of(file, k, |b| match b {
                Body::ShaderBox(s) => Some(s),
                _ => None,
            });
            let spec = material::spec(m, shader_box.first().map(|(_, s)| *s));
            let Some(t) = spec.texture.filter(|t| resolver.find(&t.path).is_some()) else { continue };
            let used = format!("{} material {}", node.name, m.number);
            let faces_use_it = match &file.chunks[node.chunk].body {
                Body::PolH(p) => p.faces.iter().any(|f| !f.is_hole() && f.material == m.number),
                _ => false,
            };
            if faces_use_it {
                assert!(textured.contains(&used.as_str()), "{name}: {used} names {:?}, which is present, but is not textured; textured: {textured:?}", String::from_utf8_lossy(&t.path));
                checked += 1;
            }
        }
    }
    checked
}

fn glb_json(glb: &[u8]) -> Value {
    let len = u32::from_le_bytes(glb[12..16].try_into().unwrap()) as usize;
    serde_json::from_slice(&glb[20..20 + len]).expect("GLB JSON")
}

#[test]
fn every_material_naming_a_present_texture_comes_out_textured() {
    let textures = DirectoryResolver::new(corpus().join("assimp").join("textures"));
    let mut checked = 0;
    for name in corpus_files() {
        checked += assert_present_textures_used(name, &read(name), &textures);
    }
    assert!(checked >= 4, "the dwarf's materials in both flavours were checked ({checked})");

    // The fixtures' texture, as trueSpace users keep it: upper case, 8-bit palettised, beside the model.
    let dir = std::env::temp_dir().join(format!("cobweb-fidelity-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let bmp = ts5::palettised_bmp(8, 8, &[[200, 30, 20], [240, 220, 40]], |x, y| ((x / 2 + y / 2) % 2) as u8);
    std::fs::write(dir.join("TECH01.BMP"), bmp).expect("write");
    let beside = DirectoryResolver::new(&dir);
    for (name, bytes) in fixtures() {
        let file = cobweb_codec::read(&bytes).expect("reads").file;
        assert_eq!(assert_present_textures_used(&name, &file, &beside), 1, "{name}: the panel's material was checked");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// `uses_uvs`, which the CLI asks before it reads a big mesh's UVs, says what the conversion
/// does: a mesh's glTF has TEXCOORD_0 exactly when it says yes, over the corpus and fixtures.
#[test]
fn uses_uvs_says_whether_the_glb_gives_a_mesh_its_uvs() {
    let mut seen = [0usize; 2];
    let files = corpus_files().map(|n| (n.to_string(), read(n))).chain(fixtures().into_iter().map(|(n, b)| {
        let d = cobweb_codec::read(&b).unwrap_or_else(|e| panic!("{n}: {e}"));
        (n, d.file)
    }));
    for (name, file) in files {
        let json = glb_json(&to_glb(&file, &cobweb_gltf::NoTextures).unwrap_or_else(|e| panic!("{name}: {e}")).bytes);
        let mut warnings = Vec::new();
        let sc = scene::build(&file, &mut warnings);
        for node in sc.nodes.iter().filter(|n| file.chunks[n.chunk].header.kind == ChunkType::POLH) {
            // The mesh hangs on the object's node, or on a child of it named for it.
            let names = [node.name.clone(), format!("{} mesh", node.name)];
            let nodes = json["nodes"].as_array().expect("nodes");
            let Some(mesh) = nodes.iter().filter(|n| names.iter().any(|w| n["name"] == w.as_str())).find_map(|n| n["mesh"].as_u64()) else { continue };
            let has_uvs = json["meshes"][mesh as usize]["primitives"].as_array().expect("primitives").iter().any(|p| !p["attributes"]["TEXCOORD_0"].is_null());
            assert_eq!(cobweb_gltf::uses_uvs(&file, node.chunk), has_uvs, "{name}: {}", node.name);
            seen[usize::from(has_uvs)] += 1;
        }
    }
    assert!(seen[0] > 0 && seen[1] > 0, "meshes without and with UVs: {seen:?}");
}

/// The binary dwarf with every mesh and material made a version we do not know (PolH and Mat1
/// V0.09), each with bytes after its fields, as a later trueSpace might write: read as V0.08,
/// and converted to the same GLB as the file trueSpace wrote.
#[test]
fn meshes_and_materials_of_a_later_version_convert_as_the_version_before_it() {
    let clean = cobweb_testkit::corpus_file("assimp/dwarf.cob");
    let mut later = clean[..32].to_vec();
    let mut at = 32;
    let mut changed = 0;
    while at + 20 <= clean.len() {
        let size = u32::from_le_bytes(clean[at + 16..at + 20].try_into().unwrap()) as usize;
        let mut chunk = clean[at..at + 20 + size].to_vec();
        if matches!(&chunk[..4], b"PolH" | b"Mat1") {
            chunk[6..8].copy_from_slice(&9u16.to_le_bytes());
            chunk.extend_from_slice(&[0x5a; 12]);
            chunk[16..20].copy_from_slice(&((size + 12) as u32).to_le_bytes());
            changed += 1;
        }
        later.extend_from_slice(&chunk);
        at += 20 + size;
    }
    assert_eq!(at, clean.len(), "the walk reached the end");
    assert!(changed >= 3, "{changed} chunks changed");
    let d = cobweb_codec::read(&later).unwrap();
    assert_eq!(d.warnings.iter().filter(|w| w.code == cobweb_codec::WarningCode::UnknownVersion).count(), changed, "{:?}", d.warnings);
    assert_eq!(cobweb_codec::binary::write(&d.file).unwrap().bytes, later, "written back as it came");
    let textures = DirectoryResolver::new(corpus().join("assimp").join("textures"));
    let want = to_glb(&cobweb_codec::read(&clean).unwrap().file, &textures).unwrap();
    let got = to_glb(&d.file, &textures).unwrap();
    assert_eq!(glb_json(&got.bytes)["meshes"], glb_json(&want.bytes)["meshes"]);
    assert_eq!(glb_json(&got.bytes)["materials"], glb_json(&want.bytes)["materials"]);
    assert!(got.bytes == want.bytes, "the same GLB");
}
