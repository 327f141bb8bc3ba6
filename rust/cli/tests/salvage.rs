//! `cobweb convert` on a trueSpace 5 ASCII file as users keep them: the texture it names, in
//! another case, beside it (and a second copy in its textures folder); the material comes out
//! textured, the copy used is named, and converting to binary says what was normalised.

use crate::common;
#[path = "../../codec/tests/common/ts5.rs"]
mod ts5;

use common::*;

#[test]
fn a_truespace5_file_converts_textured_with_the_texture_beside_it_and_names_the_copy_used() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("panel.cob");
    std::fs::write(&model, ts5::assemble(&ts5::ts5_chunks())).unwrap();
    let bmp = ts5::palettised_bmp(4, 4, &[[200, 30, 20], [40, 40, 40]], |x, _| (x % 2) as u8);
    std::fs::write(dir.path().join("TECH01.BMP"), &bmp).unwrap();
    std::fs::create_dir(dir.path().join("Textures")).unwrap();
    std::fs::write(dir.path().join("Textures").join("tech01.bmp"), &bmp).unwrap();

    let glb = dir.path().join("panel.glb");
    let run = cobweb(&["convert", &model.display().to_string(), &glb.display().to_string()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json = glb_json(&std::fs::read(&glb).unwrap());
    let material = &json["materials"][0];
    assert!(!material["pbrMetallicRoughness"]["baseColorTexture"].is_null(), "{material}");
    assert!(run.stderr.contains("texture-choice") || run.stderr.contains("2 files match"), "{}", run.stderr);
    assert!(run.stderr.contains("TECH01.BMP (also found"), "the copy beside the model is used: {}", run.stderr);

    let bin = dir.path().join("panel-binary.cob");
    let run = cobweb(&["convert", "--flavour", "binary", &model.display().to_string(), &bin.display().to_string()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run.stderr.contains("normalised"), "{}", run.stderr);
    let back = dir.path().join("panel-again.cob");
    let run = cobweb(&["convert", "--flavour", "ascii", &model.display().to_string(), &back.display().to_string()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(std::fs::read(&back).unwrap() == std::fs::read(&model).unwrap(), "ASCII to ASCII is byte for byte");
}
