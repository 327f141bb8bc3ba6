//! Property: any model the binary writer accepts reads back equal (write → read → same model,
//! and writing that again gives the same bytes).

use crate::common;

use cobweb_codec::*;
use proptest::collection::vec;
use proptest::prelude::*;

fn f() -> BoxedStrategy<f32> {
    prop_oneof![Just(0.0f32), Just(1.0f32), -1.0e6f32..1.0e6f32].boxed()
}
fn v2() -> BoxedStrategy<Vec2> {
    [f(), f()].boxed()
}
fn v3() -> BoxedStrategy<Vec3> {
    [f(), f(), f()].boxed()
}
fn rgba() -> BoxedStrategy<Rgba> {
    [f(), f(), f(), f()].boxed()
}
fn bytes(max: usize) -> impl Strategy<Value = Vec<u8>> {
    vec(any::<u8>(), 0..max)
}

fn name() -> BoxedStrategy<Name> {
    (bytes(12), any::<i16>()).prop_map(|(b, dupecount)| Name { text: b.into_iter().map(char::from).collect(), dupecount }).boxed()
}

fn node() -> BoxedStrategy<NodePrefix> {
    (name(), [v3(), v3(), v3(), v3()], [[f(), f(), f(), f()], [f(), f(), f(), f()], [f(), f(), f(), f()]]).prop_map(
        |(name, [center, x, y, z], [r0, r1, r2])| NodePrefix {
            name,
            axes: LocalAxes { center, x, y, z },
            transform: [r0, r1, r2, [0.0, 0.0, 0.0, 1.0]],
        },
    ).boxed()
}

fn mesh(minor: u16) -> BoxedStrategy<PolyMesh> {
    let face = (any::<u8>(), any::<u16>(), vec((any::<i32>(), any::<i32>()), 0..6));
    (node(), vec(v3(), 0..12), vec(v2(), 0..8), vec(face, 0..8), any::<u32>(), any::<i16>()).prop_map(
        move |(node, vertices, uvs, entries, draw, radiosity)| cobweb_testkit::mesh_of(minor, node, vertices, uvs, entries, draw, radiosity),
    ).boxed()
}

fn map() -> BoxedStrategy<TextureMap> {
    (any::<u8>(), bytes(20), v2(), v2()).prop_map(|(flags, path, offset, repeat)| TextureMap { flags, path, offset, repeat }).boxed()
}

fn procedural() -> BoxedStrategy<Procedural> {
    prop_oneof![
        (any::<u8>(), [rgba(), rgba(), rgba(), rgba()], [f(), f(), f(), f()], f(), v3(), any::<i16>()).prop_map(
            |(reserved, colors, amounts, sharpness, scale, seed)| Procedural::Granite(Granite { reserved, colors, amounts, sharpness, scale, seed })
        ),
        (any::<u8>(), rgba(), rgba(), f(), v3(), any::<i16>(), any::<i16>(), any::<i16>()).prop_map(
            |(reserved, stone, vein, sharpness, scale, turbulence, grain, seed)| {
                Procedural::Marble(Marble { reserved, stone, vein, sharpness, scale, turbulence, grain, seed })
            }
        ),
        (any::<u8>(), rgba(), rgba(), [f(), f(), f(), f()], v3(), v3(), any::<i16>(), any::<i16>()).prop_map(
            |(reserved, spring, summer, [ratio, ring_density, ring_width_variation, ring_shape_variation], center, scale, grain, seed)| {
                Procedural::Wood(Wood { reserved, spring, summer, ratio, ring_density, ring_width_variation, ring_shape_variation, center, scale, grain, seed })
            }
        ),
    ].boxed()
}

fn material(procedural_chunk: bool, minor: u16) -> BoxedStrategy<Material> {
    let base = (any::<u16>(), any::<u8>(), any::<u8>(), any::<u8>(), v3(), [f(), f(), f(), f(), f()], f());
    let sections = (
        proptest::option::of((any::<u8>(), bytes(20))),
        proptest::option::of(map()),
        proptest::option::of(procedural()),
        proptest::option::of((map(), f())),
        any::<bool>(),
    );
    (base, sections).prop_map(move |((number, s, fa, angle, color, [alpha, ka, ks, exp, ior], kd), (env, tex, proc_, bump, has_kd))| {
        let shader = match s % 4 { 0 => Shader::Flat, 1 => Shader::Phong, 2 => Shader::Metal, _ => Shader::Other(b'x') };
        let facet = match fa % 4 { 0 => Facet::Faceted, 1 => Facet::Auto, 2 => Facet::Smooth, _ => Facet::Other(b'q') };
        Material {
            is_procedural_chunk: procedural_chunk,
            number,
            shader,
            facet,
            auto_angle: angle,
            color,
            alpha,
            ka,
            ks,
            exp,
            ior,
            kd: (minor == 8 && has_kd).then_some(kd),
            environment: env.map(|(flags, path)| EnvironmentMap { flags, path }),
            texture: if procedural_chunk { None } else { tex },
            procedural: if procedural_chunk { proc_ } else { None },
            bump: bump.map(|(map, amplitude)| BumpMap { map, amplitude }),
        }
    }).boxed()
}

fn shader_box(minor: u16) -> BoxedStrategy<ShaderBox> {
    let value = prop_oneof![
        f().prop_map(ShaderValue::Float),
        any::<i32>().prop_map(ShaderValue::Bool),
        v3().prop_map(ShaderValue::Color),
        bytes(12).prop_map(ShaderValue::String),
    ];
    let record = (any::<u8>(), bytes(16), vec((bytes(12), value), 0..4), any::<u16>());
    vec(record, 0..5).prop_map(move |records| ShaderBox {
        records: records
            .into_iter()
            .map(|(class, name, params, flags)| ShaderRecord {
                class,
                name,
                long_name: None,
                params: params.into_iter().map(|(name, value)| ShaderParam { name, value }).collect(),
                flags: (minor >= 3).then_some(flags),
            })
            .collect(),
    }).boxed()
}

fn channel() -> BoxedStrategy<Channel> {
    (bytes(14), 0..3u8, any::<i32>(), any::<u16>(), vec((f(), f(), v3(), rgba()), 0..6)).prop_map(|(name, k, vertex, flags, keys)| {
        let (kind, type_name) = match k {
            0 => (ChannelKind::Rotate, b"Rotate".to_vec()),
            1 => (ChannelKind::Move, b"Move".to_vec()),
            _ => (ChannelKind::Vertex, b"Vertex".to_vec()),
        };
        Channel {
            name,
            type_name,
            kind: Some(kind),
            vertex: (kind == ChannelKind::Vertex).then_some(vertex),
            flags,
            keys: keys
                .into_iter()
                .map(|(time, acc, tcb, v)| Key {
                    time,
                    acc,
                    tcb: (kind == ChannelKind::Move).then_some(tcb),
                    value: if kind == ChannelKind::Rotate { v } else { [v[0], v[1], v[2], 0.0] },
                })
                .collect(),
        }
    }).boxed()
}

fn physics() -> BoxedStrategy<Physics> {
    (vec(v3(), 7), vec(f(), 7), vec(any::<i32>(), 3)).prop_map(|(vs, fs, is)| {
        let (mut vs, mut fs, mut is) = (vs.into_iter(), fs.into_iter(), is.into_iter());
        Physics {
            fields: PHYSICS_V07_LAYOUT
                .iter()
                .map(|&(label, kind)| {
                    let v = match kind {
                        PhysicsKind::Vec3 => PhysicsValue::Vec3(vs.next().unwrap_or_default()),
                        PhysicsKind::F32 => PhysicsValue::F32(fs.next().unwrap_or_default()),
                        PhysicsKind::I32 => PhysicsValue::I32(is.next().unwrap_or_default()),
                        PhysicsKind::I16 => PhysicsValue::I16(0),
                    };
                    (label, v)
                })
                .collect(),
        }
    }).boxed()
}

fn light(minor: u16) -> BoxedStrategy<Light> {
    (node(), any::<i16>(), any::<bool>(), prop_oneof![Just(1i16), Just(2), Just(4)], any::<i16>(), any::<i16>(), v3(), f(), f(), any::<i16>())
        .prop_map(move |(node, kind, shadows, st, res, sharp, color, angle, hotspot, falloff)| Light {
            node,
            kind: match kind { 1 => LightKind::Infinite, 2 => LightKind::Local, 4 => LightKind::Spot, o => LightKind::Other(o) },
            shadows: i16::from(shadows),
            shadow_type: shadows.then_some(st),
            shadow_resolution: (shadows && (st == 2 || st == 4)).then_some(res),
            shadow_sharpness: (shadows && minor > 3).then_some(sharp),
            color,
            angle,
            hotspot,
            falloff,
        }).boxed()
}

fn body_chunk() -> BoxedStrategy<(ChunkType, u16, u16, Body)> {
    let t = |k: &[u8; 4]| ChunkType(*k);
    prop_oneof![
        node().prop_map(move |n| (t(b"Grou"), 0, 1, Body::Group(Group { node: n }))),
        (2..=8u16).prop_flat_map(move |m| mesh(m).prop_map(move |p| (t(b"PolH"), 0, m, Body::PolH(p)))),
        (5..=8u16).prop_flat_map(move |m| material(false, m).prop_map(move |x| (t(b"Mat1"), 0, m, Body::Material(x)))),
        (1..=8u16).prop_flat_map(move |m| material(true, m).prop_map(move |x| (t(b"PrTx"), 0, m, Body::Material(x)))),
        any::<i16>().prop_map(move |units| (t(b"Unit"), 0, 1, Body::Unit(Unit { units }))),
        (any::<i16>(), any::<i16>(), any::<i16>()).prop_map(move |(a, b, c)| (t(b"OLay"), 0, 1, Body::Layer(Layer { layer_index: a, show_notebook: b, object_mode_off: c }))),
        [any::<i16>(), any::<i16>(), any::<i16>(), any::<i16>()].prop_map(move |[a, b, c, d]| (t(b"ObRQ"), 0, 1, Body::RadiosityQuality(RadiosityQuality { quality: a, max_area: b, min_area: c, mesh_accuracy: d }))),
        [v3(), v3(), v3(), v3()].prop_map(move |[center, x, y, z]| (t(b"Axes"), 0, 1, Body::Axes(LocalAxes { center, x, y, z }))),
        (2..=4u16).prop_flat_map(move |m| shader_box(m).prop_map(move |s| (t(b"ShBx"), 0, m, Body::ShaderBox(s)))),
        (bytes(44), any::<u32>(), bytes(40)).prop_map(move |(header, raw_size, zipped)| (t(b"BitM"), 0, 1, Body::Thumbnail(Thumbnail { header, raw_size, zipped }))),
        (11..=12u16).prop_flat_map(move |m| channel().prop_map(move |c| (t(b"Chan"), 0, m, Body::Channel(c)))),
        physics().prop_map(move |p| (t(b"PhAn"), 0, 7, Body::Physics(p))),
        (any::<u32>(), bytes(40)).prop_map(move |(version, data)| (t(b"RSOb"), 0, 1, Body::Stream(Stream { version, data }))),
        (1..=8u16).prop_flat_map(move |m| light(m).prop_map(move |l| (t(b"Lght"), 0, m, Body::Light(l)))),
        (node(), bytes(20)).prop_map(move |(node, rest)| (t(b"Came"), 0, 1, Body::Camera(Camera { node, rest, rest_flavour: Flavour::Binary }))),
        (node(), bytes(20)).prop_map(move |(node, rest)| (t(b"Bone"), 0, 1, Body::Bone(Bone { node, rest, rest_flavour: Flavour::Binary }))),
        ([b'a'..=b'z', b'A'..=b'Z', b'0'..=b'9'], any::<u16>(), bytes(30)).prop_map(move |([a, b, c], minor, data)| {
            (ChunkType([b'Z', a, b, c]), 0, minor, Body::Raw(Raw { flavour: Flavour::Binary, data }))
        }),
    ].boxed()
}

fn model() -> BoxedStrategy<File> {
    vec((body_chunk(), any::<u32>(), any::<u32>()), 0..8).prop_map(|chunks| {
        let mut chunks: Vec<Chunk> = chunks
            .into_iter()
            .map(|((kind, major, minor, body), id, parent)| Chunk {
                header: ChunkHeader { kind, major, minor, id, parent },
                span: Span::default(),
                body,
                original: None,
            })
            .collect();
        chunks.push(common::end());
        File { flavour: Flavour::Binary, chunks, extras: Default::default() }
    }).boxed()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn any_written_model_reads_back_equal(file in model()) {
        let written = binary::write(&file).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let back = binary::read(&written.bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(back.warnings.is_empty() || back.warnings.iter().all(|w| w.code == "unknown-chunk"), "{:?}", back.warnings);
        prop_assert_eq!(&back.file, &file);
        let again = binary::write(&back.file).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(again.bytes == written.bytes);
    }
}
