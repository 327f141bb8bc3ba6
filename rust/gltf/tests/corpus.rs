//! Every corpus file converts; the molecule's hierarchy keeps sizes; the dwarf's textures.

use crate::common;

use cobweb_gltf::{to_glb, to_gltf, DirectoryResolver, NoTextures};
use common::*;
use serde_json::Value;

const FILES: [&str; 8] = TRUESPACE;

fn textures() -> DirectoryResolver {
    DirectoryResolver::new(corpus().join("assimp").join("textures"))
}

#[test]
fn every_corpus_file_converts_deterministically() {
    for name in FILES {
        let file = read(name);
        let a = to_glb(&file, &textures()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let b = to_glb(&file, &textures()).expect("second run");
        assert_eq!(a.bytes, b.bytes, "{name}: same input, same GLB");
        assert!(a.stats.triangles > 0 && a.stats.meshes > 0, "{name}: {:?}", a.stats);
        save(&name.replace(".cob", ".glb"), &a.bytes);
        let g = to_gltf(&file, &textures()).expect(".gltf");
        save(&name.replace(".cob", ".gltf"), &g.bytes);
        let doc: Value = serde_json::from_slice(&g.bytes).expect("JSON");
        let uri = doc["buffers"][0]["uri"].as_str().expect("embedded buffer");
        assert!(uri.starts_with("data:application/octet-stream;base64,"));
    }
}

fn node_named<'a>(doc: &'a Value, name: &str) -> (usize, &'a Value) {
    doc["nodes"].as_array().expect("nodes").iter().enumerate().find(|(_, n)| n["name"] == name).unwrap_or_else(|| panic!("no node {name}"))
}

fn scale_of(n: &Value) -> [f64; 3] {
    let s = &n["scale"];
    if s.is_null() {
        return [1.0; 3];
    }
    [0, 1, 2].map(|i| s[i].as_f64().expect("scale"))
}

#[test]
fn molecule_spheres_keep_their_sizes_inside_the_scaled_group() {
    for name in ["molecule.cob", "molecule_ascii.cob"] {
        let out = to_glb(&read(name), &NoTextures).expect("converts");
        let doc = json_of(&out.bytes);
        // Nitrogen, four spheres, and a mesh node under each sphere.
        assert_eq!(doc["nodes"].as_array().expect("nodes").len(), 9, "{name}");
        assert_eq!(doc["scenes"][0]["nodes"].as_array().expect("roots").len(), 1, "{name}: one root");
        let (group_index, group) = node_named(&doc, "Nitrogen");
        let g = scale_of(group);
        assert!(g.iter().all(|s| (s - 2.707).abs() < 1e-3), "{name}: group scale {g:?}");
        let children: Vec<u64> = group["children"].as_array().expect("children").iter().map(|c| c.as_u64().expect("index")).collect();
        assert_eq!(children.len(), 4);
        // World sizes in the file: Sphere 2.707, the others 0.5414; local = world / 2.707.
        for (sphere, local) in [("Sphere", 1.0), ("Sphere.1", 0.2), ("Sphere.2", 0.2), ("Sphere.3", 0.2)] {
            let (i, n) = node_named(&doc, sphere);
            assert!(children.contains(&(i as u64)), "{name}: {sphere} is a child of Nitrogen ({group_index})");
            let s = scale_of(n);
            assert!(s.iter().all(|v| (v - local).abs() < 1e-3), "{name}: {sphere} local scale {s:?}, want {local}");
            let chunk = n["extras"]["cobweb"]["chunk"].as_u64().expect("chunk index");
            let mesh_node = &doc["nodes"][n["children"][0].as_u64().expect("mesh child") as usize];
            assert_eq!(mesh_node["extras"]["cobweb"]["chunk"].as_u64(), Some(chunk), "{name}: mesh node maps to the same chunk");
        }
        // Sphere.1 sits at x = 3.248 in trueSpace world → local x = 3.248 / 2.707 = 1.2.
        let t = &node_named(&doc, "Sphere.1").1["translation"];
        assert!((t[0].as_f64().expect("x") - 1.2).abs() < 1e-3, "{name}: {t}");
        // The group carries the Z-up → Y-up turn: a −90° rotation about X.
        let r = &group["rotation"];
        assert!((r[0].as_f64().expect("x") + std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-3, "{name}: {r}");
    }
}

#[test]
fn dwarf_with_its_textures_embeds_them() {
    for name in ["dwarf.cob", "dwarf_ascii.cob"] {
        let out = to_glb(&read(name), &textures()).expect("converts");
        let doc = json_of(&out.bytes);
        let images = doc["images"].as_array().expect("images");
        assert_eq!(images.len(), 2, "{name}: dwarf.jpg and axe.jpg");
        assert!(images.iter().all(|i| i["mimeType"] == "image/jpeg" && i["bufferView"].is_u64()));
        let textured = doc["materials"].as_array().expect("materials").iter().filter(|m| m["pbrMetallicRoughness"]["baseColorTexture"].is_object()).count();
        assert_eq!(textured, 2, "{name}");
        assert_eq!(out.stats.textures, 2);
        assert!(!out.warnings.iter().any(|w| w.code == "missing-texture"), "{name}: {:?}", out.warnings);
    }
}

#[test]
fn dwarf_without_textures_warns_keeps_its_uvs_and_still_converts() {
    let out = to_glb(&read("dwarf.cob"), &NoTextures).expect("converts anyway");
    let missing: Vec<&str> = out.warnings.iter().filter(|w| w.code == "missing-texture").map(|w| w.message.as_str()).collect();
    assert_eq!(missing.len(), 2, "{missing:?}");
    assert!(missing.iter().any(|m| m.contains("dwarf.jpg")) && missing.iter().any(|m| m.contains("axe.jpg")));
    let doc = json_of(&out.bytes);
    assert!(doc["images"].is_null());
    assert!(doc["materials"].as_array().expect("materials").iter().all(|m| m["pbrMetallicRoughness"]["baseColorTexture"].is_null()));
    // The images are lost, the mapping is not: the same positions and UVs as with the textures
    // found, so that a user who finds them again can apply them.
    let textured = to_glb(&read("dwarf.cob"), &textures()).expect("converts");
    type PositionsAndUvs = Vec<(Vec<[f32; 3]>, Vec<[f32; 2]>)>;
    let attributes = |bytes: &[u8]| -> PositionsAndUvs {
        let gltf = gltf::Gltf::from_slice(bytes).expect("parses");
        let blob = gltf.blob.as_deref().expect("BIN");
        let mut out = Vec::new();
        for mesh in gltf.meshes() {
            for p in mesh.primitives() {
                let reader = p.reader(|_| Some(blob));
                let uvs = reader.read_tex_coords(0).expect("TEXCOORD_0").into_f32().collect();
                out.push((reader.read_positions().expect("positions").collect(), uvs));
            }
        }
        out
    };
    let (without, with) = (attributes(&out.bytes), attributes(&textured.bytes));
    assert_eq!(without.len(), 2);
    assert!(without.iter().all(|(p, uv)| !p.is_empty() && uv.len() == p.len()));
    assert_eq!(without, with);
}

#[test]
fn corpus_meshes_face_outward() {
    // The molecule's unit spheres: every triangle's counter-clockwise normal points away from
    // the centre, in glTF's convention, after the winding reversal.
    let file = read("molecule.cob");
    let out = to_glb(&file, &NoTextures).expect("converts");
    let gltf = gltf::Gltf::from_slice(&out.bytes).expect("parses");
    let blob = gltf.blob.as_deref().expect("BIN");
    for mesh in gltf.meshes() {
        for p in mesh.primitives() {
            let reader = p.reader(|_| Some(blob));
            let pos: Vec<[f32; 3]> = reader.read_positions().expect("positions").collect();
            let idx: Vec<u32> = reader.read_indices().expect("indices").into_u32().collect();
            let mut outward = 0;
            for t in idx.chunks(3) {
                let [a, b, c] = [pos[t[0] as usize], pos[t[1] as usize], pos[t[2] as usize]];
                let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
                let centre = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0];
                if n[0] * centre[0] + n[1] * centre[1] + n[2] * centre[2] > 0.0 {
                    outward += 1;
                }
            }
            assert_eq!(outward, idx.len() / 3, "every triangle faces outward");
        }
    }
}

#[test]
fn dwarf_animation_becomes_node_channels_and_morph_targets() {
    let out = to_glb(&read("dwarf.cob"), &NoTextures).expect("converts");
    let doc = json_of(&out.bytes);
    let anims = doc["animations"].as_array().expect("animations");
    assert_eq!(anims.len(), 1, "one animation set");
    let paths: Vec<&str> = anims[0]["channels"].as_array().expect("channels").iter().map(|c| c["target"]["path"].as_str().expect("path")).collect();
    assert!(paths.contains(&"translation") && paths.contains(&"rotation") && paths.contains(&"weights"), "{paths:?}");
    // The 1479 per-vertex channels are morph targets, one per key time.
    let mesh = &doc["meshes"][0];
    let targets = mesh["primitives"][0]["targets"].as_array().expect("morph targets").len();
    assert!(targets >= 2, "{targets} targets");
    assert_eq!(mesh["weights"].as_array().expect("weights").len(), targets);
    assert!(!out.warnings.iter().any(|w| w.code == "vertex-animation-skipped"), "{:?}", out.warnings);
}

#[test]
fn the_thumbnail_comes_out_as_png() {
    let png = cobweb_gltf::thumbnail_png(&read("molecule.cob")).expect("decodes").expect("the molecule has a BitM");
    let img = image::load_from_memory_with_format(&png, image::ImageFormat::Png).expect("PNG");
    assert_eq!((img.width(), img.height()), (94, 94));
}
