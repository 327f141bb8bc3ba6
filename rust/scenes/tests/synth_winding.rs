//! The generated benchmark sphere must wind its faces the way trueSpace does (clockwise seen
//! from outside, so its signed volume as listed is negative, as in every corpus mesh): the glTF
//! converter reverses that, and a sphere wound the other way would come out inside-out.

use cobweb_codec::Body;
use cobweb_scenes::synth;

fn signed_volume(mesh: &cobweb_codec::PolyMesh) -> f64 {
    let mut volume = 0.0;
    for face in &mesh.faces {
        let cs = mesh.corners_of(face);
        let p = |i: usize| mesh.vertices[cs[i].vertex as usize].map(f64::from);
        for i in 1..cs.len() - 1 {
            let (a, b, c) = (p(0), p(i), p(i + 1));
            volume += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
        }
    }
    volume / 6.0
}

#[test]
fn synth_sphere_winds_clockwise_seen_from_outside_like_truespace() {
    let file = synth::uv_sphere(24, 12);
    let Some(Body::PolH(mesh)) = file.chunks.iter().map(|c| &c.body).find(|b| matches!(b, Body::PolH(_))) else {
        panic!("no PolH in the synth sphere");
    };
    let v = signed_volume(mesh);
    assert!(v < -4.0, "signed volume {v} should be about -4.19 (a unit sphere wound clockwise)");
}

#[test]
fn corpus_meshes_wind_clockwise_seen_from_outside() {
    let corpus = std::env::var("COBWEB_CORPUS").unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/corpus").into());
    let bytes = std::fs::read(format!("{corpus}/assimp/molecule.cob")).expect("corpus molecule.cob");
    let file = cobweb_codec::read(&bytes).unwrap().file;
    for chunk in &file.chunks {
        if let Body::PolH(mesh) = &chunk.body {
            assert!(signed_volume(mesh) < 0.0, "molecule mesh {} winds counter-clockwise", mesh.node.name.text);
        }
    }
}
