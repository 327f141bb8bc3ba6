//! glTF / GLB / OBJ into trueSpace files, read back by assimp 5.2.5 and by our own reader.

use crate::common;

use cobweb_codec::Flavour;
use cobweb_interop::{to_cob, NoFiles, Source};
use common::*;

/// (vertices, faces) per glTF primitive, as assimp's raw COB import must give them: one mesh
/// per object and material, one vertex per face corner.
fn primitives_of(glb: &[u8]) -> Vec<(usize, usize)> {
    let g = gltf::Gltf::from_slice(glb).expect("our GLB is valid");
    let blob = g.blob.clone().unwrap_or_default();
    let mut out = Vec::new();
    for m in g.document.meshes() {
        for p in m.primitives() {
            let r = p.reader(|_| Some(&blob[..]));
            let n = r.read_indices().map(|i| i.into_u32().count()).unwrap_or_else(|| r.read_positions().map_or(0, |p| p.count()));
            out.push((n, n / 3));
        }
    }
    out.sort();
    out
}

fn assimp_parts(path: &std::path::Path) -> Vec<(usize, usize)> {
    let mut got: Vec<(usize, usize)> = assimp_info_raw(path).iter().map(|m| (m.vertices, m.faces)).collect();
    got.sort();
    got
}

#[test]
fn assimp_reads_every_cob_we_write_from_a_corpus_glb_in_both_flavours() {
    for name in CORPUS {
        let file = read(name);
        let glb = cobweb_gltf::to_glb(&file, &cobweb_gltf::DirectoryResolver::new(corpus())).expect("GLB").bytes;
        let want = primitives_of(&glb);
        for flavour in [Flavour::Binary, Flavour::Ascii] {
            let imported = to_cob(&glb, Source::Gltf, "out", &NoFiles, flavour).unwrap_or_else(|e| panic!("{name}: {e}"));
            let dir = temp_dir();
            write_all(dir.path(), &imported.files);
            let cob = dir.path().join(&imported.files[0].name);
            assert_eq!(assimp_parts(&cob), want, "{name} via GLB, {flavour:?}: assimp's (vertices, faces) per mesh");
            // Our own strict reader takes it without a warning.
            let decoded = cobweb_codec::read(&imported.files[0].bytes).expect("our reader reads it");
            assert!(decoded.warnings.is_empty(), "{name} {flavour:?}: {:?}", decoded.warnings);
            assert!(matches!(decoded.file.chunks.last().map(|c| &c.body), Some(cobweb_codec::Body::End)), "END last");
        }
    }
}

#[test]
fn every_chunk_we_write_has_its_own_id_except_end() {
    let glb = cobweb_gltf::to_glb(&read("molecule.cob"), &NoTexturesResolver).expect("GLB").bytes;
    let imported = to_cob(&glb, Source::Gltf, "m", &NoFiles, Flavour::Binary).expect("COB");
    let file = cobweb_codec::read(&imported.files[0].bytes).expect("read").file;
    let mut ids: Vec<u32> = file.chunks.iter().filter(|c| c.header.kind != cobweb_codec::ChunkType::END).map(|c| c.header.id).collect();
    let n = ids.len();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), n);
    assert_eq!(file.chunks.last().map(|c| (c.header.id, c.header.parent)), Some((0, 0)));
    assert_eq!(&imported.files[0].bytes[..32], b"Caligari V00.01BLH             \n");
}

use cobweb_gltf::NoTextures as NoTexturesResolver;

/// A small OBJ with two groups, two materials, UVs and normals, and its .mtl.
const CUBE_OBJ: &str = "mtllib cube.mtl
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
vn 0 0 -1
g front
usemtl red
f 1/1/1 2/2/1 3/3/1 4/4/1
usemtl blue
f 6/1/2 5/2/2 8/3/2 7/4/2
g sides
usemtl red
f 2/1 6/2 7/3 3/4
f 5/1 1/2 4/3 8/4
";

const CUBE_MTL: &str = "newmtl red\nKd 1 0 0\nNs 50\nd 1\nmap_Kd red.bmp\nnewmtl blue\nKd 0 0 1\nd 0.5\n";

fn cube_files() -> cobweb_interop::FileSet {
    let mut bmp = std::io::Cursor::new(Vec::new());
    image::RgbImage::from_pixel(2, 2, image::Rgb([255, 0, 0])).write_to(&mut bmp, image::ImageFormat::Bmp).expect("BMP");
    cobweb_interop::FileSet(vec![("cube.mtl".into(), CUBE_MTL.as_bytes().to_vec()), ("red.bmp".into(), bmp.into_inner())])
}

#[test]
fn assimp_reads_the_cob_we_write_from_an_obj_with_its_meshes_vertices_and_faces() {
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let imported = to_cob(CUBE_OBJ.as_bytes(), Source::Obj, "cube", &cube_files(), flavour).expect("COB");
        assert!(imported.warnings.is_empty(), "{:?}", imported.warnings);
        let names: Vec<&str> = imported.files.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["cube.cob", "red.bmp"]);
        let dir = temp_dir();
        write_all(dir.path(), &imported.files);
        // front: red (2 triangles), blue (2); sides: red (4). One vertex per corner.
        assert_eq!(assimp_parts(&dir.path().join("cube.cob")), vec![(6, 2), (6, 2), (12, 4)], "{flavour:?}");
        let file = cobweb_codec::read(&imported.files[0].bytes).expect("read").file;
        let mats: Vec<&cobweb_codec::Material> = file.chunks.iter().filter_map(|c| match &c.body {
            cobweb_codec::Body::Material(m) => Some(m),
            _ => None,
        }).collect();
        assert_eq!(mats.len(), 3);
        let red = if flavour == Flavour::Binary { [1.0, 0.0, 0.0] } else { [0.9999, 0.0001, 0.0001] };
        assert_eq!(mats[0].color, red, "exact in binary; off 0 and 1 in ASCII, where assimp cannot read integers");
        assert_eq!(mats[0].texture.as_ref().map(|t| t.path.as_slice()), Some(&b"red.bmp"[..]));
        assert_eq!(mats[1].alpha, 0.5);
        // The normals are the face normals: faceted.
        assert_eq!(mats[0].facet, cobweb_codec::Facet::Faceted);
    }
}

#[test]
fn a_png_texture_is_written_beside_the_cob_as_bmp() {
    let mut png = std::io::Cursor::new(Vec::new());
    image::RgbaImage::from_pixel(2, 2, image::Rgba([0, 255, 0, 255])).write_to(&mut png, image::ImageFormat::Png).expect("PNG");
    let mtl = "newmtl g\nKd 1 1 1\nmap_Kd leaf.png\n";
    let obj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl g\nf 1/1 2/2 3/3\n";
    let files = cobweb_interop::FileSet(vec![("a.mtl".into(), mtl.into()), ("leaf.png".into(), png.into_inner())]);
    let imported = to_cob(obj.as_bytes(), Source::Obj, "a", &files, Flavour::Binary).expect("COB");
    assert_eq!(imported.files[1].name, "leaf.bmp");
    assert_eq!(image::guess_format(&imported.files[1].bytes).ok(), Some(image::ImageFormat::Bmp));
    let file = cobweb_codec::read(&imported.files[0].bytes).expect("read").file;
    let shbx = file.chunks.iter().find_map(|c| match &c.body {
        cobweb_codec::Body::ShaderBox(s) => Some(s),
        _ => None,
    }).expect("a ShBx");
    assert_eq!(shbx.records[0].params[0].value, cobweb_codec::ShaderValue::String(b"leaf.bmp".to_vec()));
}

#[test]
fn an_obj_texture_tiled_with_mtl_options_is_tiled_in_the_cob_its_glb_and_the_obj_out_again() {
    let mut bmp = std::io::Cursor::new(Vec::new());
    image::RgbImage::from_pixel(2, 2, image::Rgb([200, 100, 0])).write_to(&mut bmp, image::ImageFormat::Bmp).expect("BMP");
    let mtl = "newmtl floor\nKd 1 1 1\nmap_Kd -s 4 2 1 -o 0.25 0.5 0 tiles.bmp\n";
    let obj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl floor\nf 1/1 2/2 3/3\n";
    let files = cobweb_interop::FileSet(vec![("a.mtl".into(), mtl.into()), ("tiles.bmp".into(), bmp.into_inner())]);
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let imported = to_cob(obj.as_bytes(), Source::Obj, "a", &files, flavour).expect("COB");
        let file = cobweb_codec::read(&imported.files[0].bytes).expect("read").file;
        // trueSpace's own places for it: the Mat1 texture and the ShBx texture map's parameters.
        let texture = file.chunks.iter().find_map(|c| match &c.body {
            cobweb_codec::Body::Material(m) => m.texture.clone(),
            _ => None,
        }).expect("a textured Mat1");
        assert_eq!((texture.offset, texture.repeat), ([0.25, 0.5], [4.0, 2.0]), "{flavour:?}");
        let shbx = file.chunks.iter().find_map(|c| match &c.body {
            cobweb_codec::Body::ShaderBox(s) => Some(s.clone()),
            _ => None,
        }).expect("a ShBx");
        let float = |name: &str| shbx.records[0].params.iter().find(|p| p.name == name.as_bytes()).map(|p| p.value.clone());
        assert_eq!(float("S repeat"), Some(cobweb_codec::ShaderValue::Float(4.0)));
        assert_eq!(float("T offset"), Some(cobweb_codec::ShaderValue::Float(0.5)));
        // The GLB tiles it as KHR_texture_transform; the OBJ out writes the same options.
        let images = cobweb_gltf::TextureSet::new(vec![cobweb_gltf::Image { name: "tiles.bmp".into(), bytes: imported.files[1].bytes.clone() }]);
        let glb = cobweb_gltf::to_glb(&file, &images).expect("GLB");
        let doc = gltf::Gltf::from_slice(&glb.bytes).expect("parses");
        let transform = doc.materials().next().and_then(|m| m.pbr_metallic_roughness().base_color_texture()).and_then(|t| t.texture_transform()).expect("a texture transform");
        assert_eq!((transform.scale(), transform.offset()), ([4.0, 2.0], [0.25, 1.0 - 2.0 - 0.5]));
        let out = cobweb_interop::obj_out::to_obj(&file, "b", &images).expect("OBJ");
        assert!(String::from_utf8_lossy(&out.files[1].bytes).contains("map_Kd -o 0.25 0.5 0 -s 4 2 1 tiles.bmp\n"));
    }
}

#[test]
fn texture_names_are_stored_in_latin_1_and_one_truespace_cannot_store_is_renamed() {
    let bmp = || {
        let mut out = std::io::Cursor::new(Vec::new());
        image::RgbImage::from_pixel(2, 2, image::Rgb([90, 60, 30])).write_to(&mut out, image::ImageFormat::Bmp).expect("BMP");
        out.into_inner()
    };
    let mtl = "newmtl bark\nmap_Kd Écorce.bmp\nnewmtl moss\nmap_Kd мох.bmp\n";
    let obj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl bark\nf 1/1 2/2 3/3\nusemtl moss\nf 2/2 4/4 3/3\n";
    let files = cobweb_interop::FileSet(vec![("a.mtl".into(), mtl.into()), ("Écorce.bmp".into(), bmp()), ("мох.bmp".into(), bmp())]);
    for flavour in [Flavour::Binary, Flavour::Ascii] {
        let imported = to_cob(obj.as_bytes(), Source::Obj, "a", &files, flavour).expect("COB");
        let names: Vec<&str> = imported.files.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["a.cob", "Écorce.bmp", "texture1.bmp"], "{flavour:?}");
        assert!(imported.warnings.iter().any(|w| w.contains("`мох.bmp`") && w.contains("texture1.bmp")), "{:?}", imported.warnings);
        // One byte a character, as trueSpace on Western Windows wrote and reads them.
        let cob = &imported.files[0].bytes;
        assert!(cob.windows(10).any(|w| w == b"\xc9corce.bmp"), "{flavour:?}: Latin-1 in the file");
        assert!(!cob.windows(11).any(|w| w == "Écorce.bmp".as_bytes()), "{flavour:?}: not UTF-8");
        // Read back beside the images as written, both textures are found.
        let file = cobweb_codec::read(cob).expect("read").file;
        let images = cobweb_gltf::TextureSet::new(imported.files[1..].iter().map(|f| cobweb_gltf::Image { name: f.name.clone(), bytes: f.bytes.clone() }).collect());
        let glb = cobweb_gltf::to_glb(&file, &images).expect("GLB");
        assert!(!glb.warnings.iter().any(|w| w.code == "missing-texture"), "{:?}", glb.warnings);
        assert_eq!(glb.stats.textures, 2);
    }
}

#[test]
fn smooth_normals_give_an_autofacet_angle() {
    // Two triangles folded 90° along a shared edge, with the edge normals averaged.
    let s = std::f32::consts::FRAC_1_SQRT_2;
    let obj = format!("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvn {s} 0 {s}\nvn 1 0 0\nf 1//2 2//1 3//2\nf 1//2 3//2 4//3\n");
    let imported = to_cob(obj.as_bytes(), Source::Obj, "fold", &NoFiles, Flavour::Binary).expect("COB");
    let file = cobweb_codec::read(&imported.files[0].bytes).expect("read").file;
    let m = file.chunks.iter().find_map(|c| match &c.body {
        cobweb_codec::Body::Material(m) => Some(m.clone()),
        _ => None,
    }).expect("Mat1");
    assert_eq!(m.facet, cobweb_codec::Facet::Auto);
    assert_eq!(m.auto_angle, 90, "twice the 45° between a smoothed normal and its face");
}

fn encode(img: image::DynamicImage, format: image::ImageFormat) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, format).expect("encode");
    out.into_inner()
}

/// Inside the disc of the 8 × 8 test images.
fn inside(x: u32, y: u32) -> bool {
    (x as f32 - 3.5).powi(2) + (y as f32 - 3.5).powi(2) < 9.0
}

#[test]
fn an_obj_map_d_makes_its_texture_see_through_in_the_cob_by_its_own_alpha_or_a_mask() {
    // Hand-made MTLs, one material each: a PNG with a clear outside that names itself as map_d
    // (as Blender writes it), a JPEG with a grey mask, the same PNG without map_d (its alpha
    // not meant, as before), a mask of another size (said; the texture's own alpha kept), and
    // a JPEG with a mask that has alpha (taken over its grey).
    let leaf = encode(image::DynamicImage::ImageRgba8(image::RgbaImage::from_fn(8, 8, |x, y| image::Rgba([40, 170, 30, if inside(x, y) { 255 } else { 0 }]))), image::ImageFormat::Png);
    let photo = encode(image::DynamicImage::ImageRgb8(image::RgbImage::from_pixel(8, 8, image::Rgb([200, 120, 40]))), image::ImageFormat::Jpeg);
    let mask = encode(image::DynamicImage::ImageLuma8(image::GrayImage::from_fn(8, 8, |x, y| image::Luma([if inside(x, y) { 255 } else { 0 }]))), image::ImageFormat::Png);
    // A mask with alpha whose grey is the opposite: its alpha counts, as in our own masks.
    let keyed = encode(image::DynamicImage::ImageLumaA8(image::GrayAlphaImage::from_fn(8, 8, |x, y| if inside(x, y) { image::LumaA([0, 255]) } else { image::LumaA([255, 0]) })), image::ImageFormat::Png);
    let small = encode(image::DynamicImage::ImageLuma8(image::GrayImage::from_pixel(4, 4, image::Luma([0]))), image::ImageFormat::Png);
    let cases = [
        ("newmtl leaf\nmap_Kd leaf.png\nmap_d leaf.png\n", "leaf.tga", Some([0, 255])),
        ("newmtl photo\nmap_Kd photo.jpg\nmap_d photo_alpha.png\n", "photo.tga", Some([0, 255])),
        ("newmtl plain\nmap_Kd leaf.png\n", "leaf.bmp", None),
        ("newmtl odd\nmap_Kd leaf.png\nmap_d small.png\n", "leaf.tga", Some([0, 255])),
        ("newmtl keyed\nmap_Kd photo.jpg\nmap_d keyed.png\n", "photo.tga", Some([0, 255])),
    ];
    let obj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
    for (mtl, want, alpha) in cases {
        let material = mtl.lines().next().and_then(|l| l.strip_prefix("newmtl ")).expect("a name");
        let files = cobweb_interop::FileSet(vec![
            ("a.mtl".into(), mtl.as_bytes().to_vec()),
            ("leaf.png".into(), leaf.clone()),
            ("photo.jpg".into(), photo.clone()),
            ("photo_alpha.png".into(), mask.clone()),
            ("small.png".into(), small.clone()),
            ("keyed.png".into(), keyed.clone()),
        ]);
        let imported = to_cob(obj.replace("usemtl m", &format!("usemtl {material}")).as_bytes(), Source::Obj, "a", &files, Flavour::Binary).expect("COB");
        let names: Vec<&str> = imported.files.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["a.cob", want], "{material}");
        let image = image::load_from_memory_with_format(&imported.files[1].bytes, if want.ends_with(".tga") { image::ImageFormat::Tga } else { image::ImageFormat::Bmp }).expect("decodes");
        match alpha {
            Some([corner, centre]) => {
                let rgba = image.to_rgba8();
                assert_eq!([rgba.get_pixel(0, 0)[3], rgba.get_pixel(4, 4)[3]], [corner, centre], "{material}: the alpha trueSpace shows");
            }
            None => assert!(!image.color().has_alpha(), "{material}: no map_d, no alpha"),
        }
        let said = imported.warnings.iter().any(|w| w.contains("small.png is 4×4"));
        assert_eq!(said, material == "odd", "{material}: {:?}", imported.warnings);
    }
}

#[test]
fn one_obj_texture_given_two_masks_by_two_materials_is_two_images_in_the_cob() {
    // Hand-made: one JPEG, two materials, each with its own grey mask (the disc and its
    // opposite): two TGAs beside the .cob, the second numbered, each with its own alpha.
    let photo = encode(image::DynamicImage::ImageRgb8(image::RgbImage::from_pixel(8, 8, image::Rgb([200, 120, 40]))), image::ImageFormat::Jpeg);
    let mask = |disc: u8| encode(image::DynamicImage::ImageLuma8(image::GrayImage::from_fn(8, 8, |x, y| image::Luma([if inside(x, y) { disc } else { 255 - disc }]))), image::ImageFormat::Png);
    let mtl = "newmtl a\nmap_Kd photo.jpg\nmap_d disc.png\nnewmtl b\nmap_Kd photo.jpg\nmap_d ring.png\nnewmtl c\nmap_Kd photo.jpg\nmap_d disc.png\n";
    let obj = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nusemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 2/2 4/4 3/3\nusemtl c\nf 1/1 4/4 3/3\n";
    let files = cobweb_interop::FileSet(vec![("a.mtl".into(), mtl.into()), ("photo.jpg".into(), photo), ("disc.png".into(), mask(255)), ("ring.png".into(), mask(0))]);
    let imported = to_cob(obj.as_bytes(), Source::Obj, "a", &files, Flavour::Binary).expect("COB");
    let names: Vec<&str> = imported.files.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["a.cob", "photo.tga", "photo~2.tga"], "the third material shares the first's image");
    let centre = |k: usize| image::load_from_memory_with_format(&imported.files[k].bytes, image::ImageFormat::Tga).expect("TGA").to_rgba8().get_pixel(4, 4)[3];
    assert_eq!([centre(1), centre(2)], [255, 0]);
    // Each material names its own.
    let file = cobweb_codec::read(&imported.files[0].bytes).expect("reads").file;
    let paths: Vec<String> = file.chunks.iter().filter_map(|c| match &c.body {
        cobweb_codec::Body::Material(m) => m.texture.as_ref().map(|t| String::from_utf8_lossy(&t.path).into_owned()),
        _ => None,
    }).collect();
    assert_eq!(paths, ["photo.tga", "photo~2.tga", "photo.tga"]);
}
