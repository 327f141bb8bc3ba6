//! `cobweb convert` to OBJ and STL: single files and batches, what travels with an OBJ.

use crate::common;

use common::*;

#[test]
fn an_obj_output_comes_with_its_mtl_and_the_textures_it_names() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("dwarf.obj");
    let run = cobweb(&["convert", &corpus_file("dwarf.cob"), out.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let obj = std::fs::read_to_string(&out).unwrap();
    assert!(obj.contains("mtllib dwarf.mtl\n"), "{}", &obj[..200.min(obj.len())]);
    assert!(obj.lines().any(|l| l.starts_with("f ")));
    let mtl = std::fs::read_to_string(dir.path().join("dwarf.mtl")).unwrap();
    let maps: Vec<&str> = mtl.lines().filter_map(|l| l.strip_prefix("map_Kd ")).collect();
    assert!(!maps.is_empty(), "{mtl}");
    for map in maps {
        assert!(dir.path().join(map).is_file(), "{map} named in the .mtl is written beside it");
    }
}

#[test]
fn an_obj_export_writes_over_no_other_file_and_gives_each_models_own_texture_its_own_name() {
    // Two copies of the corpus dwarf in their own folders, each with its own `dwarf.jpg` (a's the
    // corpus's, b's the corpus's dwarf2.jpg under that name) and the same `axe.jpg`, converted
    // in one batch into one folder; then the dwarf alone into a folder where a user's own
    // `dwarf.jpg` is already.
    let dir = tempfile::tempdir().unwrap();
    let corpus_bytes = |name: &str| std::fs::read(corpus_file(name)).unwrap();
    for (folder, model, face) in [("a", "dwarf.cob", "textures/dwarf.jpg"), ("b", "hero.cob", "textures/dwarf2.jpg")] {
        let d = dir.path().join(folder);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join(model), corpus_bytes("dwarf.cob")).unwrap();
        std::fs::write(d.join("dwarf.jpg"), corpus_bytes(face)).unwrap();
        std::fs::write(d.join("axe.jpg"), corpus_bytes("textures/axe.jpg")).unwrap();
    }
    let (a, b) = (dir.path().join("a").join("dwarf.cob"), dir.path().join("b").join("hero.cob"));
    let out = dir.path().join("out");
    let run = cobweb(&["convert", "--to", "obj", "--out-dir", out.to_str().unwrap(), a.to_str().unwrap(), b.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let (axe, face_a, face_b) = (corpus_bytes("textures/axe.jpg"), corpus_bytes("textures/dwarf.jpg"), corpus_bytes("textures/dwarf2.jpg"));
    // Which picture each map a model's .mtl names shows, read from the folder.
    let shown = |folder: &std::path::Path, stem: &str| -> Vec<&str> {
        let mtl = std::fs::read_to_string(folder.join(format!("{stem}.mtl"))).unwrap();
        let mut maps: Vec<&str> = mtl.lines().filter_map(|l| l.strip_prefix("map_Kd ")).collect();
        maps.sort();
        maps.dedup();
        let mut pictures: Vec<&str> = maps
            .iter()
            .map(|m| match std::fs::read(folder.join(m)) {
                Ok(b) if b == axe => "the axe",
                Ok(b) if b == face_a => "a's face",
                Ok(b) if b == face_b => "b's face",
                Ok(_) => "another picture",
                Err(_) => "nothing",
            })
            .collect();
        pictures.sort();
        pictures
    };
    assert_eq!(shown(&out, "dwarf"), ["a's face", "the axe"], "a's dwarf shows a's textures");
    assert_eq!(shown(&out, "hero"), ["b's face", "the axe"], "b's hero shows b's own dwarf.jpg, not a's");
    let mut names: Vec<String> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["axe.jpg", "dwarf.jpg", "dwarf.mtl", "dwarf.obj", "dwarf~2.jpg", "hero.mtl", "hero.obj"], "the shared axe once");

    let mine = dir.path().join("mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::write(mine.join("dwarf.jpg"), b"the user's own picture").unwrap();
    let run = cobweb(&["convert", a.to_str().unwrap(), mine.join("dwarf.obj").to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(std::fs::read(mine.join("dwarf.jpg")).unwrap() == b"the user's own picture", "the user's dwarf.jpg is not written over");
    assert_eq!(shown(&mine, "dwarf"), ["a's face", "the axe"], "the dwarf's own face, under another name");
}

#[test]
fn an_import_writes_over_no_other_file_beside_the_cob_and_names_its_texture_as_written() {
    // Hand-made: a textured OBJ triangle whose MTL names `skin.jpg` (the corpus's axe.jpg under
    // that name), converted into a folder where a user's own `skin.jpg` is already.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.obj"), "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n").unwrap();
    std::fs::write(dir.path().join("t.mtl"), "newmtl a\nKd 1 1 1\nmap_Kd skin.jpg\n").unwrap();
    let skin = std::fs::read(corpus_file("textures/axe.jpg")).unwrap();
    std::fs::write(dir.path().join("skin.jpg"), &skin).unwrap();
    let out = dir.path().join("out");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("skin.jpg"), b"the user's own picture").unwrap();
    let run = cobweb(&["convert", dir.path().join("t.obj").to_str().unwrap(), out.join("t.cob").to_str().unwrap(), "--flavour", "ascii"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(std::fs::read(out.join("skin.jpg")).unwrap() == b"the user's own picture", "the user's skin.jpg is not written over");
    assert!(std::fs::read(out.join("skin~2.jpg")).is_ok_and(|b| b == skin), "the texture is written under another name");
    let cob = String::from_utf8_lossy(&std::fs::read(out.join("t.cob")).unwrap()).into_owned();
    assert!(cob.contains("skin~2.jpg") && !cob.contains("skin.jpg"), "the .cob names the file written");
    assert!(run.stderr.contains("skin~2.jpg"), "and says so: {}", run.stderr);
    // Again into the same folder: the same bytes are there now, so the same names.
    let again = cobweb(&["convert", dir.path().join("t.obj").to_str().unwrap(), out.join("t.cob").to_str().unwrap(), "--flavour", "ascii"]);
    assert_eq!(again.code, 0, "{}", again.stderr);
    assert!(!out.join("skin~3.jpg").exists());
}

#[test]
fn to_stl_writes_one_binary_solid() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("spider.bin");
    let run = cobweb(&["convert", "--to", "stl", &corpus_file("spider_6_6_ascii.cob"), out.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let bytes = std::fs::read(&out).unwrap();
    let count = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert!(count > 0);
    assert_eq!(bytes.len(), 84 + 50 * count);
}

#[test]
fn a_batch_to_obj_writes_one_obj_and_mtl_per_input() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let run = cobweb(&["convert", "--to", "obj", "--out-dir", out_dir.to_str().unwrap(), &corpus_file("molecule.cob"), &corpus_file("spider_4_3_ascii.cob")]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for stem in ["molecule", "spider_4_3_ascii"] {
        assert!(out_dir.join(format!("{stem}.obj")).is_file(), "{stem}.obj; {}", run.stderr);
        assert!(out_dir.join(format!("{stem}.mtl")).is_file(), "{stem}.mtl");
    }
}

#[test]
fn a_batch_to_stl_names_outputs_stl() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let run = cobweb(&["convert", "--to", "stl", "--out-dir", out_dir.to_str().unwrap(), &corpus_file("spider_4_3.cob")]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(out_dir.join("spider_4_3.stl").is_file());
}

#[test]
fn an_obj_to_standard_output_is_a_usage_error() {
    let run = cobweb(&["convert", "--to", "obj", &corpus_file("molecule.cob"), "-"]);
    assert_eq!(run.code, 2, "{}", run.stderr);
    assert!(run.stderr.contains(".mtl"), "{}", run.stderr);
}

#[test]
fn a_glb_converts_into_a_cob_of_either_flavour() {
    let dir = tempfile::tempdir().unwrap();
    let glb = dir.path().join("spider.glb");
    let run = cobweb(&["convert", &corpus_file("spider_4_3.cob"), glb.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for (flavour, letter) in [("ascii", b'A'), ("binary", b'B')] {
        let cob = dir.path().join(format!("spider_{flavour}.cob"));
        let run = cobweb(&["convert", glb.to_str().unwrap(), cob.to_str().unwrap(), "--flavour", flavour]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let bytes = std::fs::read(&cob).unwrap();
        assert_eq!(bytes[15], letter, "{flavour}");
        let run = cobweb(&["validate", cob.to_str().unwrap()]);
        assert_eq!(run.code, 0, "{}", run.stderr);
    }
}

#[test]
fn an_obj_converts_into_a_cob_with_its_textures_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    let obj = dir.path().join("dwarf.obj");
    let run = cobweb(&["convert", &corpus_file("dwarf.cob"), obj.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let out = dir.path().join("back");
    std::fs::create_dir(&out).unwrap();
    let cob = out.join("dwarf.cob");
    let run = cobweb(&["convert", obj.to_str().unwrap(), cob.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(out.join("dwarf.jpg").is_file() && out.join("axe.jpg").is_file(), "textures beside the .cob: {:?}", std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name()).collect::<Vec<_>>());
}

#[test]
fn a_gltf_with_a_missing_buffer_fails_naming_it_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let gltf = dir.path().join("broken.gltf");
    std::fs::write(&gltf, r#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":8,"uri":"gone.bin"}]}"#).unwrap();
    let cob = dir.path().join("broken.cob");
    let run = cobweb(&["convert", gltf.to_str().unwrap(), cob.to_str().unwrap()]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains(&format!("error: {}: buffers[0] (gone.bin): ", gltf.display())), "{}", run.stderr);
    assert!(!cob.exists());
}

#[test]
fn a_glb_cannot_become_an_stl() {
    let dir = tempfile::tempdir().unwrap();
    let glb = dir.path().join("m.glb");
    assert_eq!(cobweb(&["convert", &corpus_file("molecule.cob"), glb.to_str().unwrap()]).code, 0);
    let run = cobweb(&["convert", glb.to_str().unwrap(), dir.path().join("m.stl").to_str().unwrap()]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stderr.contains(".cob or .scn"), "{}", run.stderr);
}

#[test]
fn a_batch_of_glbs_becomes_cobs() {
    let dir = tempfile::tempdir().unwrap();
    let glb = dir.path().join("m.glb");
    assert_eq!(cobweb(&["convert", &corpus_file("molecule.cob"), glb.to_str().unwrap()]).code, 0);
    let out_dir = dir.path().join("out");
    let run = cobweb(&["convert", "--to", "ascii", "--out-dir", out_dir.to_str().unwrap(), glb.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(std::fs::read(out_dir.join("m.cob")).unwrap()[15], b'A');
}

#[test]
fn an_imports_notes_are_counted_past_ten_and_name_their_line_not_a_byte() {
    // An MTL of 25 colour lines that do not read (each skipped, with a note naming its line).
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.obj"), "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n").unwrap();
    let mtl: String = std::iter::once("newmtl a\n".to_string()).chain((0..25).map(|_| "Kd red green blue\n".to_string())).collect();
    std::fs::write(dir.path().join("t.mtl"), mtl).unwrap();
    let (obj, cob) = (dir.path().join("t.obj").display().to_string(), dir.path().join("t.cob").display().to_string());
    for args in [vec!["convert", obj.as_str(), cob.as_str()], vec!["convert", "--to", "binary", "--out-dir", dir.path().join("out").to_str().unwrap(), obj.as_str()]] {
        let run = cobweb(&args);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let notes: Vec<&str> = run.stderr.lines().filter(|l| l.starts_with("warning:")).collect();
        assert_eq!(notes.len(), 11, "{args:?}: {}", run.stderr);
        assert!(notes[0].contains("t.mtl") && notes[0].contains("line 2") && !notes[0].contains("at byte"), "{}", notes[0]);
        assert!(notes[10].contains("15 more `import` warnings not shown"), "{}", notes[10]);
    }
}
