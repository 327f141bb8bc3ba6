use super::*;
use cobweb_codec::{Corner, FaceEntry, LocalAxes, Name, NodePrefix};

/// A PolH as trueSpace writes it: polygons given counter-clockwise seen from outside are
/// stored reversed (clockwise), like every corpus mesh. UV index = vertex index.
pub fn polh(vertices: Vec<[f32; 3]>, polygons: &[(bool, u16, Vec<i32>)]) -> PolyMesh {
    let mut faces = Vec::new();
    let mut corners = Vec::new();
    for (hole, mat, vs) in polygons {
        faces.push(FaceEntry {
            flags: if *hole { FaceEntry::HOLE } else { 0 },
            material: *mat,
            first_corner: corners.len() as u32,
            corner_count: vs.len() as u16,
        });
        corners.extend(vs.iter().rev().map(|&v| Corner { vertex: v, uv: v }));
    }
    let uvs = vertices.iter().map(|p| [p[0], p[1]]).collect();
    PolyMesh {
        node: NodePrefix {
            name: Name { text: "Test".into(), dupecount: 0 },
            axes: LocalAxes::default(),
            transform: [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
        },
        vertices,
        uvs,
        faces,
        corners,
        draw_flags: None,
        radiosity_quality: None,
    }
}

/// A unit cube around the origin, faces counter-clockwise seen from outside.
pub fn cube() -> PolyMesh {
    let v = (0..8).map(|i| [if i & 1 == 0 { -1.0 } else { 1.0 }, if i & 2 == 0 { -1.0 } else { 1.0 }, if i & 4 == 0 { -1.0 } else { 1.0 }]).collect();
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    polh(v, &quads.iter().map(|q| (false, 0, q.to_vec())).collect::<Vec<_>>())
}

/// The PolH of the generated UV sphere.
fn sphere_mesh(segments: u32, rings: u32) -> PolyMesh {
    cobweb_scenes::synth::uv_sphere(segments, rings)
        .chunks
        .into_iter()
        .find_map(|c| match c.body {
            cobweb_codec::Body::PolH(p) => Some(p),
            _ => None,
        })
        .expect("the sphere has a PolH")
}

/// `extra`'s vertices, UVs and faces added after `m`'s, its indices shifted to match.
fn append(m: &mut PolyMesh, extra: PolyMesh) {
    let (base, first_corner) = (m.vertices.len() as i32, m.corners.len() as u32);
    m.vertices.extend(extra.vertices);
    m.uvs.extend(extra.uvs);
    m.corners.extend(extra.corners.iter().map(|c| cobweb_codec::Corner { vertex: c.vertex + base, uv: c.uv + base }));
    m.faces.extend(extra.faces.iter().map(|f| FaceEntry { first_corner: f.first_corner + first_corner, ..*f }));
}

fn shading(mode: NormalMode) -> impl Fn(u16) -> FaceShading {
    move |_| FaceShading { mode, class: 0 }
}

fn geometric(b: &Built, t: &[u32]) -> [f32; 3] {
    let p = |i: u32| b.positions[i as usize];
    let (a, c, d) = (p(t[0]), p(t[1]), p(t[2]));
    let e1 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let e2 = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
    [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[test]
fn faceted_cube_faces_outward_with_flat_normals() {
    let b = build(&cube(), &shading(NormalMode::Faceted), false, false, None);
    let indices = &b.groups[0].indices;
    assert_eq!(indices.len(), 36, "12 triangles");
    assert_eq!(b.positions.len(), 24, "each corner split per face");
    for t in indices.chunks(3) {
        let g = geometric(&b, t);
        let centre: Vec<f32> = (0..3).map(|k| t.iter().map(|&i| b.positions[i as usize][k]).sum::<f32>() / 3.0).collect();
        assert!(dot(g, [centre[0], centre[1], centre[2]]) > 0.0, "counter-clockwise front faces outward");
        for &i in t {
            let n = b.normals[i as usize];
            assert!(dot(n, g) / dot(g, g).sqrt() > 0.999, "flat normal = face normal");
        }
    }
}

#[test]
fn smooth_cube_shares_corners_with_diagonal_normals() {
    let b = build(&cube(), &shading(NormalMode::Smooth), false, false, None);
    assert_eq!(b.positions.len(), 8);
    for (p, n) in b.positions.iter().zip(&b.normals) {
        let s = 1.0 / 3.0f32.sqrt();
        assert!((dot(*p, *n) / 3.0f32.sqrt() - 1.0).abs() < 1e-5, "normal {n:?} at {p:?} points along the diagonal ({s})");
    }
}

#[test]
fn auto_facet_creases_edges_beyond_its_angle() {
    let sharp = build(&cube(), &shading(NormalMode::Auto(40.0)), false, false, None);
    assert_eq!(sharp.positions.len(), 24, "90° edges are creases at auto40");
    let soft = build(&cube(), &shading(NormalMode::Auto(100.0)), false, false, None);
    assert_eq!(soft.positions.len(), 8, "90° edges are smooth at auto100");
}

#[test]
fn uvs_split_vertices_and_v_is_flipped() {
    let mut m = cube();
    m.uvs = vec![[0.25, 0.25]; 8];
    m.uvs[0] = [0.5, 0.1];
    let b = build(&m, &shading(NormalMode::Smooth), true, false, None);
    assert_eq!(b.positions.len(), 8, "one UV per vertex: still shared");
    let uvs = b.uvs.expect("uvs");
    let at0 = b.positions.iter().position(|p| *p == [-1.0, -1.0, -1.0]).expect("vertex 0");
    assert!((uvs[at0][1] - 0.9).abs() < 1e-6, "V flipped");
}

#[test]
fn each_material_gets_its_own_triangle_list() {
    let mut m = cube();
    for (i, f) in m.faces.iter_mut().enumerate() {
        f.material = (i % 2) as u16 * 3;
    }
    let b = build(&m, &shading(NormalMode::Faceted), false, false, None);
    let mats: Vec<(u16, usize)> = b.groups.iter().map(|g| (g.material, g.indices.len())).collect();
    assert_eq!(mats, vec![(0, 18), (3, 18)]);
}

#[test]
fn faces_pointing_outside_the_lists_are_dropped_and_counted() {
    let mut m = cube();
    m.corners[0].vertex = 99;
    m.faces[5].corner_count = 60000;
    let b = build(&m, &shading(NormalMode::Faceted), false, false, None);
    assert_eq!(b.bad_corners, 2);
    assert_eq!(b.groups[0].indices.len(), 4 * 6);
}

#[test]
fn degenerate_faces_are_counted_and_skipped() {
    let m = polh(vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0, 0.0]], &[(false, 0, vec![0, 1, 2]), (false, 0, vec![0, 1, 3])]);
    let b = build(&m, &shading(NormalMode::Faceted), false, false, None);
    assert_eq!(b.degenerate, 1);
    assert_eq!(b.groups[0].indices.len(), 3);
}

#[test]
fn a_face_with_a_hole_keeps_the_hole_open() {
    let v = vec![[-2.0, -2.0, 0.0], [2.0, -2.0, 0.0], [2.0, 2.0, 0.0], [-2.0, 2.0, 0.0], [-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]];
    let m = polh(v, &[(false, 0, vec![0, 1, 2, 3]), (true, 0, vec![7, 6, 5, 4])]);
    let b = build(&m, &shading(NormalMode::Faceted), false, false, None);
    let idx = &b.groups[0].indices;
    assert_eq!(idx.len(), 8 * 3);
    for t in idx.chunks(3) {
        let c: Vec<f32> = (0..2).map(|k| t.iter().map(|&i| b.positions[i as usize][k]).sum::<f32>() / 3.0).collect();
        assert!(!(c[0].abs() < 1.0 && c[1].abs() < 1.0), "centroid {c:?} inside the hole");
        assert!(geometric(&b, t)[2] > 0.0, "faces +Z as listed counter-clockwise from +Z");
    }
}

/// Per-face work split over threads must give the one-thread GLB byte for byte (the sphere
/// is big enough for the normal sums' halves and pass 2's split).
#[cfg(feature = "parallel")]
#[test]
fn threaded_face_pass_gives_the_serial_glb() {
    let file = cobweb_scenes::synth::uv_sphere(256, 160);
    assert!(256 * 160 >= normals::HALVES_AT.get() && 256 * 160 >= emit::SPLIT_AT.get());
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool").install(|| crate::to_glb(&file, &crate::NoTextures).expect("convert").bytes)
    };
    let serial = on(1);
    assert!(serial == on(2), "two threads changed the GLB");
}

/// Pass 2 in two halves, merged, must give exactly the one-pass result (the CLI splits, the
/// viewer's WASM does not, and their GLBs are compared byte for byte). Here on a sphere whose
/// faces mix three materials: smooth, faceted, and auto-facet with a baked class (so classes
/// are tracked), with UVs (a few of them missing or not finite, on both sides of the split:
/// the second half does not keep its UVs, and the merge works them out again), plus faces with
/// holes, n-gons and a degenerate face, so that every kind of key crosses the split.
#[test]
fn pass_two_in_halves_gives_the_one_pass_mesh() {
    let mut m = sphere_mesh(40, 30);
    for (i, f) in m.faces.iter_mut().enumerate() {
        f.material = (i % 7 % 3) as u16;
    }
    let (nc, nu) = (m.corners.len(), m.uvs.len());
    for c in [nc / 4, nc / 2 + 5, nc - 9] {
        m.corners[c].uv = nu as i32 + 7;
    }
    for u in [nu / 3, nu * 3 / 4] {
        m.uvs[u] = [f32::NAN, 0.25];
    }
    // A square with a hole, a concave hexagon and a zero-area triangle, after the sphere.
    let extra = polh(
        vec![[3.0, -2.0, 0.0], [7.0, -2.0, 0.0], [7.0, 2.0, 0.0], [3.0, 2.0, 0.0], [4.0, -1.0, 0.0], [6.0, -1.0, 0.0], [6.0, 1.0, 0.0], [4.0, 1.0, 0.0], [5.0, 0.0, 3.0]],
        &[(false, 1, vec![0, 1, 2, 3]), (true, 1, vec![7, 6, 5, 4]), (false, 0, vec![0, 1, 8, 2, 3, 4]), (false, 2, vec![0, 0, 1])],
    );
    append(&mut m, extra);
    let shading = |n: u16| match n {
        0 => FaceShading { mode: NormalMode::Smooth, class: 0 },
        1 => FaceShading { mode: NormalMode::Faceted, class: 0 },
        _ => FaceShading { mode: NormalMode::Auto(30.0), class: 3 },
    };
    for with_uvs in [false, true] {
        let one = build_split(&m, &shading, with_uvs, false, None, Some(false));
        let halves = build_split(&m, &shading, with_uvs, false, None, Some(true));
        assert!(one.degenerate > 0 && !one.source.is_empty(), "the fixture exercises degenerate faces and tracked classes");
        assert!(!with_uvs || one.bad_uvs > 3, "and bad UVs");
        assert_eq!(format!("{one:?}"), format!("{halves:?}"), "with_uvs = {with_uvs}");
    }
}

/// With one material and plain faces the two halves of pass 2 write their indices into one
/// buffer, each in a stretch sized for three per triangle its faces' corners promise (`k − 2`),
/// and the second's are remapped where they lie. The result must be the one pass's in every
/// case: both halves within their stretch with no gap between what the first wrote and the
/// second's stretch; a gap (a degenerate face in the first half writes nothing); and a
/// self-crossing heptagon, which the triangulator cuts into six triangles instead of five, in
/// the first half, the second, or both (that half moves to a list of its own).
#[test]
fn halves_sharing_one_index_buffer_give_the_one_pass_mesh() {
    // Found by search: the even-odd inside of this outline is six of its Delaunay triangles
    // (listed backwards, since `polh` lists corners clockwise).
    let crossing = polh(
        vec![[1.47, 3.5, 0.0], [4.81, 1.78, 0.0], [8.42, 5.25, 0.0], [0.97, 9.39, 0.0], [3.96, 5.76, 0.0], [3.2, 6.97, 0.0], [3.35, 0.3, 0.0]],
        &[(false, 0, (0..7).rev().collect())],
    );
    let mut out = Vec::new();
    let points: Vec<[f32; 3]> = crossing.corners.iter().map(|c| crossing.vertices[c.vertex as usize]).collect();
    crate::triangulate::Triangulator::new().face(&points, &[7], &mut out);
    assert!(out.len() > 5, "the heptagon makes more triangles than its corners promise");
    let flat = polh(vec![[0.0, 0.0, 5.0], [1.0, 0.0, 5.0]], &[(false, 0, vec![0, 0, 1])]);
    // Moves the last face entry (appended) to the front, into the first half.
    let to_front = |m: &mut PolyMesh| {
        let f = m.faces.pop().expect("a face");
        m.faces.insert(0, f);
    };
    let cases: [(&str, &dyn Fn(&mut PolyMesh)); 5] = [
        ("clean", &|_| {}),
        ("gap", &|m| {
            append(m, flat.clone());
            to_front(m);
        }),
        ("first spills", &|m| {
            append(m, crossing.clone());
            to_front(m);
        }),
        ("second spills", &|m| append(m, crossing.clone())),
        ("both spill", &|m| {
            append(m, crossing.clone());
            to_front(m);
            append(m, crossing.clone());
        }),
    ];
    for (case, change) in cases {
        let mut m = sphere_mesh(40, 30);
        change(&mut m);
        for mode in [NormalMode::Smooth, NormalMode::Faceted] {
            for with_uvs in [false, true] {
                let one = build_split(&m, &shading(mode), with_uvs, false, None, Some(false));
                let halves = build_split(&m, &shading(mode), with_uvs, false, None, Some(true));
                assert_eq!(one.groups.len(), 1, "{case}: one material");
                assert_eq!(format!("{one:?}"), format!("{halves:?}"), "{case}, {mode:?}, with_uvs = {with_uvs}");
            }
        }
    }
}

/// Random meshes of one material (faces of 3 to 12 corners on random points, so that some are
/// degenerate, concave or self-crossing, and vertices shared at random) must come out of pass 2
/// in halves exactly as from one pass, whatever gaps the faces that make fewer triangles than
/// their corners promise leave in the shared index buffer (a half making more than its
/// stretch holds needs nearly every face exact, as in the test above), and, built over their
/// source vertices, as the chains build them but for the vertices' order.
#[test]
fn random_one_material_meshes_in_halves_give_the_one_pass_mesh() {
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    for round in 0..50 {
        let nv = 8 + (next() % 200) as usize;
        // Mostly flat; every third mesh bent.
        let depth = if round % 3 == 0 { 3 } else { 1 };
        let vertices: Vec<[f32; 3]> = (0..nv).map(|_| [(next() % 64) as f32, (next() % 64) as f32, (next() % depth) as f32]).collect();
        let polygons: Vec<(bool, u16, Vec<i32>)> =
            (0..20 + next() % 200).map(|_| (false, 0, (0..3 + next() % 10).map(|_| (next() % nv as u64) as i32).collect())).collect();
        let m = polh(vertices, &polygons);
        for mode in [NormalMode::Smooth, NormalMode::Faceted, NormalMode::Auto(40.0)] {
            for with_uvs in [false, true] {
                let one = build_split(&m, &shading(mode), with_uvs, false, None, Some(false));
                let halves = build_split(&m, &shading(mode), with_uvs, false, None, Some(true));
                assert_eq!(format!("{one:?}"), format!("{halves:?}"), "round {round}, {mode:?}, with_uvs = {with_uvs}");
                // Built over the source vertices where it can be: the chains' mesh but for the
                // vertices' order.
                let chained = build_with(&m, &shading(mode), with_uvs, false, None, Some(true), false);
                assert_eq!((resolved(&chained), chained.positions.len()), (resolved(&halves), halves.positions.len()), "round {round}, {mode:?}, with_uvs = {with_uvs}: chained");
            }
        }
    }
}

/// Each triangle's corners as bits of position and normal, per material, in order: the mesh
/// whatever the order of its vertices.
fn resolved(b: &Built) -> Vec<(u16, Vec<[[u32; 6]; 3]>)> {
    let corner = |i: u32| {
        let (p, n) = (b.positions[i as usize], b.normals[i as usize]);
        [p[0], p[1], p[2], n[0], n[1], n[2]].map(f32::to_bits)
    };
    b.groups.iter().map(|g| (g.material, g.indices.chunks(3).map(|t| [corner(t[0]), corner(t[1]), corner(t[2])]).collect())).collect()
}

/// A smooth mesh without UVs is built over its source vertices (mesh_by_source.rs: no chains,
/// the vertices in the source's order) and must be the mesh the chains make but for the order
/// of its vertices: the same triangles in the same order, each corner with the same position
/// and normal, and as many vertices. Here a sphere, in one pass and in halves; the sphere with
/// a vertex no face uses (left out, the rest renumbered); and the sphere with a double-sided
/// square beside it, whose two faces' normals cancel at its corners, so they take flat normals
/// by value (that pass gives up and the chains build it; without that, they would get the zero
/// sum as their normal).
#[test]
fn smooth_meshes_without_uvs_built_over_their_source_vertices_match_the_chained_build() {
    let sphere = sphere_mesh(40, 30);
    let mut sheet = sphere.clone();
    let square = polh(vec![[3.0, -1.0, 0.0], [5.0, -1.0, 0.0], [5.0, 1.0, 0.0], [3.0, 1.0, 0.0]], &[(false, 0, vec![0, 1, 2, 3]), (false, 0, vec![3, 2, 1, 0])]);
    append(&mut sheet, square);
    let mut unused = sphere.clone();
    unused.vertices.insert(0, [9.0, 9.0, 9.0]);
    unused.uvs.insert(0, [0.0, 0.0]);
    for c in &mut unused.corners {
        c.vertex += 1;
        c.uv += 1;
    }
    for mode in [NormalMode::Smooth, NormalMode::Auto(30.0)] {
        for (m, count, case) in [(&sphere, sphere.vertices.len(), "sphere"), (&unused, sphere.vertices.len(), "unused vertex"), (&sheet, sphere.vertices.len() + 8, "sheet")] {
            for split in [false, true] {
                let chained = build_with(m, &shading(mode), false, false, None, Some(split), false);
                let direct = build_with(m, &shading(mode), false, false, None, Some(split), true);
                assert_eq!(chained.positions.len(), count, "{case}, {mode:?}: the square's corners are split by face");
                assert_eq!(direct.positions.len(), count, "{case}, {mode:?}, split = {split}");
                assert_eq!(resolved(&chained), resolved(&direct), "{case}, {mode:?}, split = {split}");
                assert_eq!((chained.degenerate, chained.fallback), (direct.degenerate, direct.fallback));
            }
        }
        // Over the source vertices, they are the source's positions in the source's order.
        let direct = build_with(&unused, &shading(mode), false, false, None, Some(true), true);
        assert_eq!(direct.positions, sphere.vertices, "{mode:?}: the unused vertex is left out");
    }
}

/// Whether every face has one material is checked in two halves on big meshes (and then the
/// per-face shade loop is skipped): a grid of 40,000 smooth quads in one material but for a
/// single faceted face (the first, one in the first row, the first of the second half, or the
/// last) must still give that face its own triangle list and its own flat corners, and with no
/// exception one list holds every triangle over shared corners.
#[test]
fn one_odd_material_anywhere_in_a_big_mesh_gets_its_own_list() {
    let (w, h) = (200usize, 200usize);
    assert!(w * h >= normals::HALVES_AT.get());
    let vertices: Vec<[f32; 3]> = (0..=h).flat_map(|y| (0..=w).map(move |x| [x as f32, y as f32, 0.0])).collect();
    let at = |x: usize, y: usize| (y * (w + 1) + x) as i32;
    for odd in [None, Some(0), Some(w + 1), Some(w * h / 2), Some(w * h - 1)] {
        let quads: Vec<_> = (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).enumerate().map(|(k, (x, y))| (false, u16::from(Some(k) == odd) * 3, vec![at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)])).collect();
        let shading = |m: u16| FaceShading { mode: if m == 3 { NormalMode::Faceted } else { NormalMode::Smooth }, class: 0 };
        let b = build(&polh(vertices.clone(), &quads), &shading, false, false, None);
        let lists: Vec<(u16, usize)> = b.groups.iter().map(|g| (g.material, g.indices.len() / 3)).collect();
        match odd {
            None => assert_eq!((lists, b.positions.len()), (vec![(0, 2 * w * h)], vertices.len())),
            // Its corners shared with smooth faces are split (all four but at the grid's corners).
            Some(k) => {
                let split = if k == 0 || k == w * h - 1 { 3 } else { 4 };
                assert_eq!((lists, b.positions.len()), (vec![(0, 2 * w * h - 2), (3, 2)], vertices.len() + split), "odd face {k}");
            }
        }
    }
}

/// The face loops run in batches (`cobweb_codec::batches`, for the WASM engine's tiers): a
/// grid of 131 × 101 quads (three batches and part of a fourth), in two materials switching
/// inside a batch, must come out as one loop would make it: every quad, in order, as its two
/// triangles over its own four corners, the corners shared across every batch boundary.
#[test]
fn a_mesh_over_many_batches_comes_out_whole_and_in_face_order() {
    use cobweb_codec::batches::BATCH;
    let (w, h) = (131usize, 101usize);
    assert!(w * h > 3 * BATCH && (w * h) % BATCH != 0);
    let vertices = (0..=h).flat_map(|y| (0..=w).map(move |x| [x as f32, y as f32, 0.0])).collect();
    let at = |x: usize, y: usize| (y * (w + 1) + x) as i32;
    let material = |k: usize| u16::from(k / 5000 % 2 == 1);
    let quads: Vec<_> = (0..h).flat_map(|y| (0..w).map(move |x| (x, y))).enumerate().map(|(k, (x, y))| (false, material(k), vec![at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)])).collect();
    let m = polh(vertices, &quads);
    for mode in [NormalMode::Smooth, NormalMode::Faceted] {
        let b = build(&m, &shading(mode), true, false, None);
        assert_eq!(b.positions.len(), (w + 1) * (h + 1), "{mode:?}: corners shared across batches");
        assert_eq!(b.groups.iter().map(|g| g.material).collect::<Vec<_>>(), [0, 1]);
        let mut next = [0usize; 2];
        for (k, (_, mat, q)) in quads.iter().enumerate() {
            let g = &b.groups[*mat as usize].indices;
            let t = &g[next[*mat as usize]..next[*mat as usize] + 6];
            next[*mat as usize] += 6;
            let mut used: Vec<[f32; 3]> = t.iter().map(|&i| b.positions[i as usize]).collect();
            used.sort_by(|a, b| a.partial_cmp(b).unwrap());
            used.dedup();
            let mut own: Vec<[f32; 3]> = q.iter().map(|&v| m.vertices[v as usize]).collect();
            own.sort_by(|a, b| a.partial_cmp(b).unwrap());
            assert_eq!(used, own, "{mode:?}: face {k}'s triangles are over its own corners");
            assert!(geometric(&b, &t[..3])[2] > 0.0 && geometric(&b, &t[3..])[2] > 0.0);
        }
        assert_eq!(next.iter().sum::<usize>(), 6 * w * h);
        assert!(b.normals.iter().all(|n| (n[2] - 1.0).abs() < 1e-6), "{mode:?}: normals +Z");
    }
}

/// Pass 1 splits triangles and convex quads itself and pass 2 emits them from fixed slots; the
/// rest go through the triangulator in pass 2. Each face here — a triangle, a square (split
/// 0–2), a kite (split 1–3, its Delaunay diagonal), a dart (concave: the general path), a
/// quad with three points in a line, a flat triangle and a pentagon — must come out as the
/// triangulator splits it, in face order, with the flat triangle counted as degenerate.
#[test]
fn triangles_and_quads_split_in_pass_one_come_out_as_the_triangulator_splits_them() {
    let v = vec![
        [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], // triangle 0 1 2
        [2.0, 0.0, 0.0], [3.0, 0.0, 0.0], [3.0, 1.0, 0.0], [2.0, 1.0, 0.0], // square 3 4 5 6
        [4.0, 0.0, 0.0], [5.0, -0.3, 0.0], [6.0, 0.0, 0.0], [5.0, 0.3, 0.0], // kite 7 8 9 10
        [7.0, 0.0, 0.0], [9.0, 0.0, 0.0], [8.0, 0.5, 0.0], [8.0, 2.0, 0.0], // dart 11 12 13 14
        [10.0, 0.0, 0.0], [11.0, 0.0, 0.0], [12.0, 0.0, 0.0], [11.0, 1.0, 0.0], // 15 16 17 in a line, 18
        [13.0, 0.0, 0.0], [14.0, 0.0, 0.0], [15.0, 0.0, 0.0], // flat triangle 19 20 21
        [16.0, 0.0, 0.0], [17.0, 0.0, 0.0], [17.5, 1.0, 0.0], [16.5, 1.5, 0.0], [15.5, 1.0, 0.0], // pentagon
    ];
    let rings: [&[i32]; 7] = [&[0, 1, 2], &[3, 4, 5, 6], &[7, 8, 9, 10], &[11, 12, 13, 14], &[15, 16, 17, 18], &[19, 20, 21], &[22, 23, 24, 25, 26]];
    let m = polh(v, &rings.iter().map(|r| (false, 0, r.to_vec())).collect::<Vec<_>>());
    let b = build(&m, &shading(NormalMode::Faceted), false, false, None);
    assert_eq!(b.degenerate, 1, "the flat triangle");
    let mut expected = Vec::new();
    let mut tri = Triangulator::new();
    for e in &m.faces {
        let stored: Vec<[f32; 3]> = (e.first_corner..e.first_corner + e.corner_count as u32).map(|c| m.vertices[m.corners[c as usize].vertex as usize]).collect();
        let mut local = Vec::new();
        tri.face(&stored, &[stored.len()], &mut local);
        // Pass 2 reverses each triangle (the stored rings are clockwise).
        expected.extend(local.iter().map(|t| [stored[t[0] as usize], stored[t[2] as usize], stored[t[1] as usize]]));
    }
    let got: Vec<[[f32; 3]; 3]> = b.groups[0].indices.chunks(3).map(|t| [b.positions[t[0] as usize], b.positions[t[1] as usize], b.positions[t[2] as usize]]).collect();
    assert_eq!(got, expected);
    assert_eq!(got.len(), 1 + 2 + 2 + 2 + 2 + 3, "every face but the flat triangle");
    // The kite is split along its short diagonal (corners 8–10), not the long one.
    assert!(got[3..5].iter().all(|t| t.contains(&[5.0, -0.3, 0.0]) && t.contains(&[5.0, 0.3, 0.0])));
}
