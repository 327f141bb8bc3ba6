//! Corpus COB → GLB (our exporter) → COB (our importer): the same triangles in the same places
//! (within 1e-5 of the model's size), the same UVs, material colours and texture names.

use crate::common;

use cobweb_codec::Flavour;
use cobweb_gltf::resolve::base_name;
use cobweb_interop::triangles::{self, ObjectMesh, Space};
use cobweb_interop::{to_cob, NoFiles, Source};
use common::*;

fn objects(file: &cobweb_codec::File) -> Vec<ObjectMesh> {
    let mut warnings = Vec::new();
    triangles::objects(file, Space::YUpMetres, true, &mut warnings)
}

fn size_of(objects: &[ObjectMesh]) -> f32 {
    let mut lo = [f32::MAX; 3];
    let mut hi = [f32::MIN; 3];
    for p in objects.iter().flat_map(|o| &o.positions) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f32::max)
}

fn distance(a: [f32; 3], b: [f32; 3]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn corpus_cob_to_glb_to_cob_keeps_geometry_uvs_colours_and_texture_names() {
    for name in CORPUS {
        let file = read(name);
        let glb = cobweb_gltf::to_glb(&file, &cobweb_gltf::DirectoryResolver::new(corpus())).expect("GLB").bytes;
        for flavour in [Flavour::Binary, Flavour::Ascii] {
            let imported = to_cob(&glb, Source::Gltf, "back", &NoFiles, flavour).unwrap_or_else(|e| panic!("{name}: {e}"));
            let back = cobweb_codec::read(&imported.files[0].bytes).expect("read back").file;
            let (before, after) = (objects(&file), objects(&back));
            let tolerance = 1e-5 * size_of(&before);
            assert_eq!(before.len(), after.len(), "{name}: objects");
            for (a, b) in before.iter().zip(&after) {
                assert_eq!(a.parts.len(), b.parts.len(), "{name} {}: materials", a.name);
                // UVs travel only where a texture was found (the GLB has none otherwise).
                let textured = a.parts.iter().any(|p| p.material.as_ref().is_some_and(|m| m.spec.texture.is_some()));
                for (pa, pb) in a.parts.iter().zip(&b.parts) {
                    assert_eq!(pa.indices.len(), pb.indices.len(), "{name} {}: triangles of material {}", a.name, pa.number);
                    for (ta, tb) in pa.indices.chunks_exact(3).zip(pb.indices.chunks_exact(3)) {
                        // The same triangle, maybe starting at another corner.
                        let fits = (0..3).any(|r| {
                            (0..3).all(|k| {
                                let (ia, ib) = (ta[k] as usize, tb[(k + r) % 3] as usize);
                                let near = distance(a.positions[ia], b.positions[ib]) <= tolerance;
                                let same_uv = !textured || {
                                    let (ua, ub) = (a.uvs.as_ref().unwrap()[ia], b.uvs.as_ref().unwrap()[ib]);
                                    (ua[0] - ub[0]).abs() < 1e-6 && (ua[1] - ub[1]).abs() < 1e-6
                                };
                                near && same_uv
                            })
                        });
                        assert!(fits, "{name} {:?} {}: triangle {ta:?} moved: {:?} vs {:?}", flavour, a.name, ta.iter().map(|&i| a.positions[i as usize]).collect::<Vec<_>>(), tb.iter().map(|&i| b.positions[i as usize]).collect::<Vec<_>>());
                    }
                    let (ma, mb) = (pa.material.as_ref().expect("material"), pb.material.as_ref().expect("material"));
                    // Under a texture the glTF export writes a white factor (trueSpace shows the
                    // image, not the colour), so a textured colour comes back white.
                    let shown = if ma.spec.texture.is_some() { [1.0; 3] } else { ma.spec.base_color };
                    for k in 0..3 {
                        assert!((shown[k] - mb.spec.base_color[k]).abs() < 1e-3, "{name} {}: colour {:?} vs {:?}", a.name, shown, mb.spec.base_color);
                    }
                    assert!((ma.spec.alpha - mb.spec.alpha).abs() < 1e-3, "{name}: alpha");
                    let texture = |m: &triangles::Look| m.spec.texture.as_ref().map(|t| base_name(&t.path));
                    assert_eq!(texture(ma), texture(mb), "{name} {}: texture name", a.name);
                }
            }
        }
    }
}

#[test]
fn the_round_trip_keeps_the_dwarfs_texture_images() {
    let file = read("dwarf.cob");
    let glb = cobweb_gltf::to_glb(&file, &cobweb_gltf::DirectoryResolver::new(corpus())).expect("GLB").bytes;
    let imported = to_cob(&glb, Source::Gltf, "dwarf", &NoFiles, Flavour::Binary).expect("COB");
    let mut names: Vec<&str> = imported.files[1..].iter().map(|f| f.name.as_str()).collect();
    names.sort();
    assert_eq!(names, ["axe.jpg", "dwarf.jpg"]);
    for f in &imported.files[1..] {
        let original = std::fs::read(corpus().join("textures").join(&f.name)).expect("corpus texture");
        assert_eq!(f.bytes, original, "{}: the JPEG travels unchanged", f.name);
    }
}
