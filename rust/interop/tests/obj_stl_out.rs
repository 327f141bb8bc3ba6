//! OBJ + MTL and STL out of the real corpus files, read back by assimp 5.2.5.

use crate::common;

use cobweb_gltf::DirectoryResolver;
use cobweb_interop::triangles::{self, Space};
use common::*;

/// What an OBJ reader must find: one mesh per (object, material). assimp's raw OBJ import
/// gives every face corner its own vertex, so a part has 3 vertices per triangle.
fn expected_parts(file: &cobweb_codec::File) -> Vec<(usize, usize)> {
    let mut warnings = Vec::new();
    let mut out = Vec::new();
    for o in triangles::objects(file, Space::YUpMetres, true, &mut warnings) {
        for p in &o.parts {
            out.push((p.indices.len(), p.indices.len() / 3));
        }
    }
    out
}

#[test]
fn assimp_reads_every_corpus_obj_with_our_meshes_vertices_and_faces() {
    for name in CORPUS {
        let file = read(name);
        let stem = name.trim_end_matches(".cob");
        let exported = cobweb_interop::obj_out::to_obj(&file, stem, &DirectoryResolver::new(corpus())).expect("OBJ");
        let dir = temp_dir();
        write_all(dir.path(), &exported.files);
        let got: Vec<(usize, usize)> = assimp_info_raw(&dir.path().join(format!("{stem}.obj"))).iter().map(|m| (m.vertices, m.faces)).collect();
        let mut want = expected_parts(&file);
        let mut got_sorted = got.clone();
        want.sort();
        got_sorted.sort();
        assert_eq!(got_sorted, want, "{name}: assimp's meshes (vertices, faces) differ from ours");
        assert_eq!(exported.counts.parts, want.len(), "{name}");
    }
}

#[test]
fn the_dwarf_obj_carries_its_textures_and_names_them_in_the_mtl() {
    let file = read("dwarf.cob");
    let exported = cobweb_interop::obj_out::to_obj(&file, "dwarf", &DirectoryResolver::new(corpus())).expect("OBJ");
    let names: Vec<&str> = exported.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(&names[..2], ["dwarf.obj", "dwarf.mtl"]);
    let mtl = String::from_utf8(exported.files[1].bytes.clone()).expect("UTF-8");
    for image in &exported.files[2..] {
        assert!(mtl.contains(&format!("map_Kd {}", image.name)), "{} is not named in the .mtl:\n{mtl}", image.name);
        assert!(!image.bytes.is_empty());
    }
    assert!(exported.files.len() >= 3, "the dwarf's textures are in corpus/assimp/textures: {names:?}");
    assert!(mtl.contains("\nKd ") && mtl.contains("\nNs ") && mtl.contains("\nd "), "{mtl}");
}

#[test]
fn a_tiled_texture_keeps_its_repeat_and_offset_in_the_mtl_and_assimp_still_finds_the_file() {
    // The ASCII dwarf with its textures' placement edited as trueSpace's shader panel writes
    // it: repeated 4 × 2 and shifted by half in V (each `ShBx` now two bytes over its Size,
    // which the reader takes with a warning).
    let text = std::fs::read_to_string(corpus().join("dwarf_ascii.cob")).expect("dwarf_ascii.cob")
        .replace("S repeat: float 1\n", "S repeat: float 4\n")
        .replace("T repeat: float 1\n", "T repeat: float 2\n")
        .replace("T offset: float 0\n", "T offset: float 0.5\n");
    let file = cobweb_codec::read(text.as_bytes()).expect("reads").file;
    let exported = cobweb_interop::obj_out::to_obj(&file, "dwarf", &DirectoryResolver::new(corpus())).expect("OBJ");
    let mtl = String::from_utf8(exported.files[1].bytes.clone()).expect("UTF-8");
    let maps: Vec<&str> = mtl.lines().filter(|l| l.starts_with("map_Kd")).collect();
    assert_eq!(maps, ["map_Kd -o 0 0.5 0 -s 4 2 1 axe.jpg", "map_Kd -o 0 0.5 0 -s 4 2 1 dwarf.jpg"]);
    // assimp skips the options and finds the same images: its own export names them alone.
    let dir = temp_dir();
    write_all(dir.path(), &exported.files);
    assimp_export(&dir.path().join("dwarf.obj"), &dir.path().join("back.obj"));
    let back = std::fs::read_to_string(dir.path().join("back.mtl")).expect("assimp's .mtl");
    let mut names: Vec<&str> = back.lines().filter_map(|l| l.trim().strip_prefix("map_Kd ")).collect();
    names.sort();
    assert_eq!(names, ["axe.jpg", "dwarf.jpg"], "{back}");
    // The untouched dwarf needs no options.
    let plain = cobweb_interop::obj_out::to_obj(&read("dwarf.cob"), "dwarf", &DirectoryResolver::new(corpus())).expect("OBJ");
    assert!(!String::from_utf8_lossy(&plain.files[1].bytes).contains(" -s "));
}

/// World-space bounds straight from the model: each PolH's vertices through its own
/// object-to-world matrix, Z up turned to Y up, units to metres. Independent of the mesh code.
fn model_bounds_y_up(file: &cobweb_codec::File) -> ([f64; 3], [f64; 3]) {
    const METRES: [f64; 8] = [0.001, 0.01, 1.0, 1000.0, 0.0254, 0.3048, 0.9144, 1609.344];
    let unit = file.chunks.iter().find_map(|c| match &c.body {
        cobweb_codec::Body::Unit(u) => Some(METRES[u.units as usize]),
        _ => None,
    });
    let s = unit.unwrap_or(1.0);
    let mut lo = [f64::MAX; 3];
    let mut hi = [f64::MIN; 3];
    for c in &file.chunks {
        let cobweb_codec::Body::PolH(m) = &c.body else { continue };
        let t = m.node.transform;
        for v in &m.vertices {
            let w: Vec<f64> = (0..3).map(|r| (0..3).map(|k| t[r][k] as f64 * v[k] as f64).sum::<f64>() + t[r][3] as f64).collect();
            let y_up = [w[0] * s, w[2] * s, -w[1] * s];
            for k in 0..3 {
                lo[k] = lo[k].min(y_up[k]);
                hi[k] = hi[k].max(y_up[k]);
            }
        }
    }
    (lo, hi)
}

#[test]
fn an_obj_places_every_vertex_in_world_space_y_up() {
    for name in ["molecule.cob", "spider_4_3.cob", "dwarf.cob"] {
        let file = read(name);
        let exported = cobweb_interop::obj_out::to_obj(&file, "m", &cobweb_gltf::NoTextures).expect("OBJ");
        let obj = String::from_utf8(exported.files[0].bytes.clone()).expect("UTF-8");
        let mut lo = [f64::MAX; 3];
        let mut hi = [f64::MIN; 3];
        for line in obj.lines().filter(|l| l.starts_with("v ")) {
            let v: Vec<f64> = line[2..].split(' ').map(|s| s.parse().expect("number")).collect();
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        let (want_lo, want_hi) = model_bounds_y_up(&file);
        let size = (0..3).map(|k| want_hi[k] - want_lo[k]).fold(0.0, f64::max);
        for k in 0..3 {
            assert!((want_lo[k] - lo[k]).abs() < 1e-5 * size && (want_hi[k] - hi[k]).abs() < 1e-5 * size, "{name} axis {k}: OBJ {lo:?}..{hi:?}, model {want_lo:?}..{want_hi:?}");
        }
    }
}

#[test]
fn assimp_reads_every_corpus_stl_as_one_mesh_with_all_triangles() {
    for name in CORPUS {
        let file = read(name);
        let exported = cobweb_interop::stl_out::to_stl(&file, "out").expect("STL");
        let bytes = &exported.files[0].bytes;
        let count = u32::from_le_bytes(bytes[80..84].try_into().expect("4 bytes")) as usize;
        assert_eq!(bytes.len(), 84 + 50 * count, "{name}: binary STL size");
        assert_eq!(count, exported.counts.triangles);
        let dir = temp_dir();
        write_all(dir.path(), &exported.files);
        let meshes = assimp_info(&dir.path().join("out.stl"));
        assert_eq!(meshes.len(), 1, "{name}: {meshes:?}");
        assert_eq!(meshes[0].faces, count, "{name}: assimp's triangle count");
    }
}

#[test]
fn stl_keeps_truespace_world_coordinates_as_stored() {
    // The spider stands in trueSpace's Z-up world; STL keeps Z up and the stored numbers.
    let file = read("spider_4_3.cob");
    let stl = cobweb_interop::stl_out::to_stl(&file, "s").expect("STL").files.remove(0).bytes;
    let mut warnings = Vec::new();
    let objects = triangles::objects(&file, Space::ZUpAsStored, false, &mut warnings);
    let first = objects[0].positions[objects[0].parts[0].indices[0] as usize];
    let at = |k: usize| f32::from_le_bytes(stl[84 + 12 + 4 * k..88 + 12 + 4 * k].try_into().expect("4 bytes"));
    assert_eq!([at(0), at(1), at(2)], first);
    let yup = triangles::objects(&file, Space::YUpMetres, false, &mut warnings);
    let p = yup[0].positions[yup[0].parts[0].indices[0] as usize];
    assert!((p[1] - first[2]).abs() < 1e-5 && (p[2] + first[1]).abs() < 1e-5, "Z up {first:?} vs Y up {p:?} (spider units are metres)");
}

/// An 8 × 8 image: a red disc, its outside clear (alpha 0) when `clear_outside`.
fn disc(format: image::ImageFormat, clear_outside: bool) -> Vec<u8> {
    let img = image::RgbaImage::from_fn(8, 8, |x, y| {
        let inside = (x as f32 - 3.5).powi(2) + (y as f32 - 3.5).powi(2) < 9.0;
        image::Rgba([220, 20, 20, if inside || !clear_outside { 255 } else { 0 }])
    });
    let mut out = std::io::Cursor::new(Vec::new());
    let img = if format == image::ImageFormat::Bmp { image::DynamicImage::ImageRgb8(image::DynamicImage::ImageRgba8(img).to_rgb8()) } else { image::DynamicImage::ImageRgba8(img) };
    img.write_to(&mut out, format).expect("encode");
    out.into_inner()
}

#[test]
fn a_cut_out_texture_gets_a_map_d_mask_and_an_overlay_its_composite_which_assimp_carries_through() {
    // Hand-made: three quads, each with a Mat1 `t:` texture (flags 2 = TXTR_USE, 3 adds
    // OVERLAY), colour (0.6, 0.4, 0.2). A leaf whose clear outside cuts the surface, a label
    // laid over the colour (the colour shows where it is clear), an opaque BMP.
    use cobweb_codec::{Body, ChunkType, Facet, Material, Shader, TextureMap};
    use cobweb_testkit::{chunk, end, file, mesh_of, node};
    let quad = |name: &str| mesh_of(8, node(name, 0), vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]], vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], vec![(0, 0, vec![(0, 0), (1, 1), (2, 2), (3, 3)])], 0, 0);
    let mut chunks = Vec::new();
    for (k, (object, image, flags)) in [("Leaf", "leaf.tga", 2u8), ("Label", "label.tga", 3), ("Wall", "wall.bmp", 2)].into_iter().enumerate() {
        let id = 10 * (k as u32 + 1);
        chunks.push(chunk(&ChunkType::POLH.0, 0, 8, id, 0, Body::PolH(quad(object))));
        let mut m = Material::plain(0, Shader::Phong, Facet::Faceted, [0.6, 0.4, 0.2]);
        m.texture = Some(TextureMap { flags, path: format!("C:\\maps\\{image}").into_bytes(), offset: [0.0, 0.0], repeat: [1.0, 1.0] });
        chunks.push(chunk(&ChunkType::MAT1.0, 0, 8, id + 1, id, Body::Material(m)));
    }
    chunks.push(end());
    use image::ImageFormat::{Bmp, Tga};
    let images = cobweb_gltf::TextureSet::new(vec![
        cobweb_gltf::Image { name: "leaf.tga".into(), bytes: disc(Tga, true) },
        cobweb_gltf::Image { name: "label.tga".into(), bytes: disc(Tga, true) },
        cobweb_gltf::Image { name: "wall.bmp".into(), bytes: disc(Bmp, false) },
    ]);
    let exported = cobweb_interop::obj_out::to_obj(&file(chunks), "maps", &images).expect("OBJ");
    let mtl = String::from_utf8(exported.files[1].bytes.clone()).expect("UTF-8");
    let maps: Vec<&str> = mtl.lines().filter(|l| l.starts_with("map_")).collect();
    // The leaf's TGA goes as a PNG (no browser shows a TGA), the BMP as it is.
    assert_eq!(maps, ["map_Kd leaf.png", "map_d leaf_alpha.png", "map_Kd label_over_996633.png", "map_Kd wall.bmp"], "{mtl}");
    let image = |name: &str| {
        let f = exported.files.iter().find(|f| f.name == name).unwrap_or_else(|| panic!("{name} is beside the .obj"));
        image::load_from_memory(&f.bytes).expect("decodes")
    };
    // The mask: grey and alpha both the leaf's alpha (three.js reads the green, Blender the alpha).
    let mask = image("leaf_alpha.png").to_rgba8();
    assert_eq!(mask.get_pixel(0, 0).0, [0, 0, 0, 0], "clear corner");
    assert_eq!(mask.get_pixel(4, 4).0, [255, 255, 255, 255], "opaque disc");
    // The overlay: opaque, the colour where the label is clear, the disc where it is not.
    let over = image("label_over_996633.png");
    assert!(!over.color().has_alpha());
    assert_eq!(over.to_rgb8().get_pixel(0, 0).0, [153, 102, 51]);
    assert_eq!(over.to_rgb8().get_pixel(4, 4).0, [220, 20, 20]);
    // The leaf's PNG: the TGA's pixels, alpha and all.
    let tga = image::load_from_memory_with_format(&disc(Tga, true), Tga).expect("TGA").to_rgba8();
    assert_eq!(image("leaf.png").to_rgba8(), tga);
    let wall = exported.files.iter().find(|f| f.name == "wall.bmp").expect("the BMP is beside the .obj");
    assert_eq!(wall.bytes, disc(Bmp, false), "kept byte for byte");
    // assimp takes map_d as the leaf's opacity texture: its own OBJ export writes it back.
    let dir = temp_dir();
    write_all(dir.path(), &exported.files);
    assimp_export(&dir.path().join("maps.obj"), &dir.path().join("back.obj"));
    let back = std::fs::read_to_string(dir.path().join("back.mtl")).expect("assimp's .mtl");
    let mut back_maps: Vec<&str> = back.lines().map(str::trim).filter(|l| l.starts_with("map_")).collect();
    back_maps.sort();
    assert_eq!(back_maps, ["map_Kd label_over_996633.png", "map_Kd leaf.png", "map_Kd wall.bmp", "map_d leaf_alpha.png"], "{back}");
}

#[test]
fn a_texture_no_browser_shows_goes_beside_the_obj_as_a_png_and_the_others_byte_for_byte() {
    // Hand-made: five quads, each with a Mat1 `t:` texture (flags 2 = TXTR_USE) of an opaque
    // 8 × 8 disc: a TGA (which Blender and assimp read and no browser does, so three.js's
    // loaders cannot), a TGA named in upper case, and the PNG, JPEG and BMP browsers show.
    use cobweb_codec::{Body, ChunkType, Facet, Material, Shader, TextureMap};
    use cobweb_testkit::{chunk, end, file, mesh_of, node};
    use image::ImageFormat::{Bmp, Jpeg, Png, Tga};
    let quad = |name: &str| mesh_of(8, node(name, 0), vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]], vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], vec![(0, 0, vec![(0, 0), (1, 1), (2, 2)])], 0, 0);
    let jpeg = {
        let mut out = std::io::Cursor::new(Vec::new());
        image::DynamicImage::ImageRgb8(image::load_from_memory_with_format(&disc(Png, false), Png).expect("PNG").to_rgb8()).write_to(&mut out, Jpeg).expect("JPEG");
        out.into_inner()
    };
    let textures = [("bark.tga", disc(Tga, false)), ("MOSS.TGA", disc(Tga, false)), ("stone.png", disc(Png, false)), ("sky.jpg", jpeg), ("wall.bmp", disc(Bmp, false))];
    let mut chunks = Vec::new();
    for (k, (name, _)) in textures.iter().enumerate() {
        let id = 10 * (k as u32 + 1);
        chunks.push(chunk(&ChunkType::POLH.0, 0, 8, id, 0, Body::PolH(quad(&format!("q{k}")))));
        let mut m = Material::plain(0, Shader::Phong, Facet::Faceted, [1.0, 1.0, 1.0]);
        m.texture = Some(TextureMap { flags: 2, path: format!("C:\\maps\\{name}").into_bytes(), offset: [0.0, 0.0], repeat: [1.0, 1.0] });
        chunks.push(chunk(&ChunkType::MAT1.0, 0, 8, id + 1, id, Body::Material(m)));
    }
    chunks.push(end());
    let images = cobweb_gltf::TextureSet::new(textures.iter().map(|(name, bytes)| cobweb_gltf::Image { name: name.to_string(), bytes: bytes.clone() }).collect());
    let exported = cobweb_interop::obj_out::to_obj(&file(chunks), "maps", &images).expect("OBJ");
    let mtl = String::from_utf8(exported.files[1].bytes.clone()).expect("UTF-8");
    let maps: Vec<&str> = mtl.lines().filter(|l| l.starts_with("map_")).collect();
    assert_eq!(maps, ["map_Kd bark.png", "map_Kd MOSS.png", "map_Kd stone.png", "map_Kd sky.jpg", "map_Kd wall.bmp"], "{mtl}");
    let beside = |name: &str| &exported.files.iter().find(|f| f.name == name).unwrap_or_else(|| panic!("{name} is beside the .obj")).bytes;
    let tga = image::load_from_memory_with_format(&textures[0].1, Tga).expect("TGA").to_rgba8();
    for png in ["bark.png", "MOSS.png"] {
        assert_eq!(image::guess_format(beside(png)).ok(), Some(Png));
        assert_eq!(image::load_from_memory(beside(png)).expect("decodes").to_rgba8(), tga, "{png}: the TGA's pixels");
    }
    for (name, bytes) in &textures[2..] {
        assert_eq!(beside(name), bytes, "{name} kept byte for byte");
    }
    assert_eq!(exported.files.len(), 2 + 5, "no TGA beside the .obj");
}

#[test]
fn two_different_images_of_one_name_are_both_kept_beside_the_obj() {
    // Three textures in different folders, "skin.bmp" twice and "SKIN.BMP" (one file to a
    // Windows or macOS folder): each after the first gets a numbered name.
    struct ByFolder;
    impl cobweb_gltf::TextureResolver for ByFolder {
        fn find(&self, path: &[u8]) -> Option<cobweb_gltf::Image> {
            let (red, name) = match path.get(3) {
                Some(b'a') => (200, "skin.bmp"),
                Some(b'b') => (90, "skin.bmp"),
                _ => (30, "SKIN.BMP"),
            };
            let mut out = std::io::Cursor::new(Vec::new());
            image::RgbImage::from_pixel(4, 4, image::Rgb([red, 60, 60])).write_to(&mut out, image::ImageFormat::Bmp).expect("BMP");
            Some(cobweb_gltf::Image { name: name.into(), bytes: out.into_inner() })
        }
    }
    use cobweb_codec::{Body, ChunkType, Facet, Material, Shader, TextureMap};
    use cobweb_testkit::{chunk, end, file, mesh_of, node};
    let quad = |name: &str| mesh_of(8, node(name, 0), vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]], vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], vec![(0, 0, vec![(0, 0), (1, 1), (2, 2)])], 0, 0);
    let mut chunks = Vec::new();
    for (k, folder) in ["a", "b", "c"].into_iter().enumerate() {
        let id = 10 * (k as u32 + 1);
        chunks.push(chunk(&ChunkType::POLH.0, 0, 8, id, 0, Body::PolH(quad(folder))));
        let mut m = Material::plain(0, Shader::Phong, Facet::Faceted, [1.0, 1.0, 1.0]);
        m.texture = Some(TextureMap { flags: 2, path: format!("C:\\{folder}\\skin.bmp").into_bytes(), offset: [0.0, 0.0], repeat: [1.0, 1.0] });
        chunks.push(chunk(&ChunkType::MAT1.0, 0, 8, id + 1, id, Body::Material(m)));
    }
    chunks.push(end());
    let exported = cobweb_interop::obj_out::to_obj(&file(chunks), "skins", &ByFolder).expect("OBJ");
    let mtl = String::from_utf8(exported.files[1].bytes.clone()).expect("UTF-8");
    let maps: Vec<&str> = mtl.lines().filter(|l| l.starts_with("map_")).collect();
    assert_eq!(maps, ["map_Kd skin.bmp", "map_Kd skin~2.bmp", "map_Kd SKIN~3.BMP"], "{mtl}");
    let names: Vec<&str> = exported.files[2..].iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["skin.bmp", "skin~2.bmp", "SKIN~3.BMP"]);
    assert_ne!(exported.files[2].bytes, exported.files[3].bytes);
}
