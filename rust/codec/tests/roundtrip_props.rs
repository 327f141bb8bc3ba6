//! Property tests: any model the ASCII writer accepts reads back equal; odd float bit patterns
//! survive; and mutated ASCII never panics the reader.

use cobweb_codec::*;
use proptest::collection::vec;
use proptest::prelude::*;

fn f() -> BoxedStrategy<f32> {
    prop_oneof![
        any::<u32>().prop_map(f32::from_bits).prop_filter("NaN is not equal to itself", |v| !v.is_nan()),
        (-1000i32..1000).prop_map(|i| i as f32),
        Just(-0.0f32),
        Just(f32::INFINITY),
        Just(f32::NEG_INFINITY),
        (-1.0f32..1.0),
    ]
    .boxed()
}

fn v3() -> BoxedStrategy<Vec3> {
    [f(), f(), f()]
    .boxed()
}

fn bytes_no_newline(max: usize) -> BoxedStrategy<Vec<u8>> {
    vec(any::<u8>().prop_filter("no line breaks", |b| *b != b'\n' && *b != b'\r'), 0..max)
    .boxed()
}

fn name() -> BoxedStrategy<Name> {
    let text = prop_oneof![
        vec(any::<u8>(), 0..12).prop_map(|b| b.into_iter().map(char::from).collect::<String>()),
        Just("NoName".to_string()),
        Just("Sphere,3".to_string()),
        Just("\"quoted\",2".to_string()),
        "[a-zA-Z ]{0,10}",
    ];
    (text, any::<i16>()).prop_map(|(text, dupecount)| Name { text, dupecount })
    .boxed()
}

fn node() -> BoxedStrategy<NodePrefix> {
    (name(), [v3(), v3(), v3(), v3()], [[f(), f(), f(), f()], [f(), f(), f(), f()], [f(), f(), f(), f()], [f(), f(), f(), f()]])
        .prop_map(|(name, a, transform)| NodePrefix { name, axes: LocalAxes { center: a[0], x: a[1], y: a[2], z: a[3] }, transform })
    .boxed()
}

fn mesh(minor: u16) -> BoxedStrategy<PolyMesh> {
    let faces = vec((any::<u8>(), any::<u16>(), vec((any::<i32>(), any::<i32>()), 0..6), any::<bool>()), 0..6);
    (node(), vec(v3(), 0..8), vec([f(), f()], 0..5), faces, any::<u32>(), any::<i16>()).prop_map(move |(node, vertices, uvs, fs, df, rq)| {
        // A face is a hole when its drawn bool says so, whatever its random flags say.
        let entries = fs.into_iter().map(|(flags, material, cs, hole)| (if hole { flags | FaceEntry::HOLE } else { flags & !FaceEntry::HOLE }, material, cs)).collect();
        cobweb_testkit::mesh_of(minor, node, vertices, uvs, entries, df, rq)
    })
    .boxed()
}

fn tex() -> BoxedStrategy<TextureMap> {
    (any::<u8>(), bytes_no_newline(40), [f(), f()], [f(), f()]).prop_map(|(flags, path, offset, repeat)| TextureMap { flags, path, offset, repeat })
    .boxed()
}

fn rgba() -> BoxedStrategy<Rgba> {
    [f(), f(), f(), f()]
    .boxed()
}

fn procedural() -> BoxedStrategy<Procedural> {
    prop_oneof![
        (any::<u8>(), [rgba(), rgba(), rgba(), rgba()], [f(), f(), f(), f()], f(), v3(), any::<i16>())
            .prop_map(|(reserved, colors, amounts, sharpness, scale, seed)| Procedural::Granite(Granite { reserved, colors, amounts, sharpness, scale, seed })),
        (any::<u8>(), rgba(), rgba(), f(), v3(), any::<i16>(), any::<i16>(), any::<i16>()).prop_map(|(reserved, stone, vein, sharpness, scale, turbulence, grain, seed)| {
            Procedural::Marble(Marble { reserved, stone, vein, sharpness, scale, turbulence, grain, seed })
        }),
        (any::<u8>(), rgba(), rgba(), [f(), f(), f(), f()], v3(), v3(), any::<i16>(), any::<i16>()).prop_map(|(reserved, spring, summer, r, center, scale, grain, seed)| {
            Procedural::Wood(Wood {
                reserved,
                spring,
                summer,
                ratio: r[0],
                ring_density: r[1],
                ring_width_variation: r[2],
                ring_shape_variation: r[3],
                center,
                scale,
                grain,
                seed,
            })
        }),
    ]
    .boxed()
}

fn material() -> BoxedStrategy<Material> {
    let shader = prop_oneof![Just(Shader::Flat), Just(Shader::Phong), Just(Shader::Metal), any::<u8>().prop_filter("unknown", |b| !b"fpm".contains(b)).prop_map(Shader::Other)];
    let facet = prop_oneof![Just(Facet::Faceted), Just(Facet::Auto), Just(Facet::Smooth), any::<u8>().prop_filter("unknown", |b| !b"fas".contains(b)).prop_map(Facet::Other)];
    let env = proptest::option::of((any::<u8>(), bytes_no_newline(30)).prop_map(|(flags, path)| EnvironmentMap { flags, path }));
    let bump = proptest::option::of((tex(), f()).prop_map(|(map, amplitude)| BumpMap { map, amplitude }));
    let look = (shader, facet, any::<u8>(), any::<u16>(), v3(), [f(), f(), f(), f(), f()], proptest::option::of(f()));
    let maps = (any::<bool>(), env, proptest::option::of(tex()), proptest::option::of(procedural()), bump);
    (look, maps).prop_map(|((shader, facet, auto_angle, number, color, k, kd), (proc_chunk, environment, texture, procedural, bump))| Material {
        is_procedural_chunk: proc_chunk,
        number,
        shader,
        facet,
        auto_angle,
        color,
        alpha: k[0],
        ka: k[1],
        ks: k[2],
        exp: k[3],
        ior: k[4],
        kd,
        environment,
        texture: if proc_chunk { None } else { texture },
        procedural: if proc_chunk { procedural } else { None },
        bump,
    })
    .boxed()
}

fn shader_value() -> BoxedStrategy<ShaderValue> {
    prop_oneof![
        f().prop_map(ShaderValue::Float),
        any::<i32>().prop_map(ShaderValue::Bool),
        prop_oneof![v3(), (0u32..256, 0u32..256, 0u32..256).prop_map(|(r, g, b)| [r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0])].prop_map(ShaderValue::Color),
        vec(any::<u8>(), 0..20).prop_map(ShaderValue::String),
        (any::<u32>(), vec(any::<u8>(), 0..8)).prop_map(|(type_code, data)| ShaderValue::Other { type_code, data }),
    ]
    .boxed()
}

fn shader_box() -> BoxedStrategy<ShaderBox> {
    let param = (vec(any::<u8>(), 0..16), shader_value()).prop_map(|(name, value)| ShaderParam { name, value });
    let short = prop_oneof![Just(b"plain".to_vec()), Just(b"caligari texture".to_vec()), vec(any::<u8>(), 0..12)];
    let record = (any::<u8>(), short, proptest::option::of(vec(any::<u8>(), 0..12)), vec(param, 0..4), proptest::option::of(any::<u16>()));
    vec(record, 0..5).prop_map(|rs| ShaderBox {
        records: rs
            .into_iter()
            .map(|(class, name, long, params, flags)| {
                // Canonical: the usual long name is stored as None (as binary files have it).
                let long_name = long.filter(|l| l.as_slice() != ascii::default_long_name(&name));
                ShaderRecord { class, name, long_name, params, flags }
            })
            .collect(),
    })
    .boxed()
}

fn channel() -> BoxedStrategy<Channel> {
    let kind = prop_oneof![Just(ChannelKind::Rotate), Just(ChannelKind::Move), Just(ChannelKind::Vertex)];
    (kind, vec(any::<u8>(), 0..12), any::<i32>(), any::<u16>(), vec((f(), f(), v3(), [f(), f(), f(), f()]), 0..5)).prop_map(|(kind, name, vertex, flags, ks)| {
        let keys = ks
            .into_iter()
            .map(|(time, acc, tcb, v)| Key {
                time,
                acc,
                tcb: (kind == ChannelKind::Move).then_some(tcb),
                value: if kind == ChannelKind::Rotate { v } else { [v[0], v[1], v[2], 0.0] },
            })
            .collect();
        let type_name = match kind {
            ChannelKind::Rotate => b"Rotate".to_vec(),
            ChannelKind::Move => b"Move".to_vec(),
            ChannelKind::Vertex => b"Vertex".to_vec(),
        };
        Channel { name, type_name, kind: Some(kind), vertex: (kind == ChannelKind::Vertex).then_some(vertex), flags, keys }
    })
    .boxed()
}

fn physics() -> BoxedStrategy<Physics> {
    vec((v3(), any::<i32>(), any::<i16>()), PHYSICS_V07_LAYOUT.len()).prop_map(|vals| Physics {
        fields: PHYSICS_V07_LAYOUT
            .iter()
            .zip(vals)
            .map(|(&(label, kind), (v, i, s))| {
                let value = match kind {
                    PhysicsKind::F32 => PhysicsValue::F32(v[0]),
                    PhysicsKind::Vec3 => PhysicsValue::Vec3(v),
                    PhysicsKind::I32 => PhysicsValue::I32(i),
                    PhysicsKind::I16 => PhysicsValue::I16(s),
                };
                (label, value)
            })
            .collect(),
    })
    .boxed()
}

fn text_lines() -> BoxedStrategy<Vec<u8>> {
    vec("[a-z][a-z0-9 ,.]{0,20}\n", 0..4).prop_map(|ls| ls.concat().into_bytes())
    .boxed()
}

fn light() -> BoxedStrategy<Light> {
    let kind = prop_oneof![Just(LightKind::Infinite), Just(LightKind::Local), Just(LightKind::Spot), any::<i16>().prop_filter("unknown", |k| ![1, 2, 4].contains(k)).prop_map(LightKind::Other)];
    let opt = || proptest::option::of(any::<i16>());
    (node(), kind, any::<i16>(), opt(), opt(), opt(), v3(), f(), f(), any::<i16>()).prop_map(|(node, kind, shadows, t, r, s, color, angle, hotspot, falloff)| Light {
        node,
        kind,
        shadows,
        shadow_type: t,
        shadow_resolution: r,
        shadow_sharpness: s,
        color,
        angle,
        hotspot,
        falloff,
    })
    .boxed()
}

fn body() -> BoxedStrategy<(&'static [u8; 4], u16, Body)> {
    prop_oneof![
        node().prop_map(|node| (b"Grou", 1, Body::Group(Group { node }))),
        (2u16..=8).prop_flat_map(|minor| mesh(minor).prop_map(move |m| (b"PolH", minor, Body::PolH(m)))),
        material().prop_map(|m| if m.is_procedural_chunk { (b"PrTx", 1, Body::Material(m)) } else { (b"Mat1", 8, Body::Material(m)) }),
        any::<i16>().prop_map(|units| (b"Unit", 1, Body::Unit(Unit { units }))),
        (any::<i16>(), any::<i16>(), any::<i16>()).prop_map(|(a, b, c)| (b"OLay", 1, Body::Layer(Layer { layer_index: a, show_notebook: b, object_mode_off: c }))),
        [any::<i16>(), any::<i16>(), any::<i16>(), any::<i16>()]
            .prop_map(|v| (b"ObRQ", 1, Body::RadiosityQuality(RadiosityQuality { quality: v[0], max_area: v[1], min_area: v[2], mesh_accuracy: v[3] }))),
        [v3(), v3(), v3(), v3()].prop_map(|a| (b"Axes", 1, Body::Axes(LocalAxes { center: a[0], x: a[1], y: a[2], z: a[3] }))),
        (2u16..=4).prop_flat_map(|minor| shader_box().prop_map(move |s| (b"ShBx", minor, Body::ShaderBox(s)))),
        (vec(any::<u8>(), 0..48), any::<u32>(), vec(any::<u8>(), 0..64)).prop_map(|(header, raw_size, zipped)| (b"BitM", 1, Body::Thumbnail(Thumbnail { header, raw_size, zipped }))),
        channel().prop_map(|c| (b"Chan", 12, Body::Channel(c))),
        physics().prop_map(|p| (b"PhAn", 7, Body::Physics(p))),
        (any::<u32>(), vec(any::<u8>(), 0..64)).prop_map(|(version, data)| (b"RSOb", 1, Body::Stream(Stream { version, data }))),
        light().prop_map(|l| (b"Lght", 4, Body::Light(l))),
        (node(), prop_oneof![vec(any::<u8>(), 0..16).prop_map(|b| (b, Flavour::Binary)), text_lines().prop_map(|t| (t, Flavour::Ascii))])
            .prop_map(|(node, (rest, rest_flavour))| (b"Came", 1, Body::Camera(Camera { node, rest, rest_flavour }))),
        (node(), vec(any::<u8>(), 0..16)).prop_map(|(node, rest)| (b"Bone", 1, Body::Bone(Bone { node, rest, rest_flavour: Flavour::Binary }))),
        text_lines().prop_map(|data| (b"Zzzz", 3, Body::Raw(Raw { flavour: Flavour::Ascii, data }))),
    ]
    .boxed()
}

fn model() -> BoxedStrategy<File> {
    vec((body(), any::<u32>(), any::<u32>()), 0..6).prop_map(|bs| {
        let mut chunks: Vec<Chunk> = bs
            .into_iter()
            .map(|((kind, minor, body), id, parent)| Chunk {
                header: ChunkHeader { kind: ChunkType(*kind), major: 0, minor, id, parent },
                span: Span::default(),
                body,
                original: None,
            })
            .collect();
        chunks.push(Chunk { header: ChunkHeader { kind: ChunkType::END, major: 1, minor: 0, id: 0, parent: 0 }, span: Span::default(), body: Body::End, original: None });
        File { flavour: Flavour::Ascii, chunks, extras: Default::default() }
    })
    .boxed()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn model_to_ascii_to_model_is_equal(file in model()) {
        let w = ascii::write(&file).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(w.warnings.is_empty(), "{:?}", w.warnings);
        let back = ascii::read(&w.bytes).map_err(|e| TestCaseError::fail(format!("{e}\n{}", String::from_utf8_lossy(&w.bytes))))?;
        let unexpected: Vec<_> = back.warnings.iter().filter(|x| x.code != "unknown-chunk").collect();
        prop_assert!(unexpected.is_empty(), "{:?}\n{}", unexpected, String::from_utf8_lossy(&w.bytes));
        prop_assert_eq!(&back.file, &file, "\n{}", String::from_utf8_lossy(&w.bytes));
        prop_assert_eq!(ascii::write(&back.file).unwrap().bytes, w.bytes);
    }

    #[test]
    fn every_f32_bit_pattern_survives_ascii_including_nan_payloads(bits in any::<u32>()) {
        let mut m = PolyMesh {
            node: NodePrefix { name: Name::default(), axes: LocalAxes::default(), transform: [[0.0; 4]; 4] },
            vertices: vec![[f32::from_bits(bits), 1.0, -0.0]],
            uvs: vec![],
            faces: vec![],
            corners: vec![],
            draw_flags: Some(0),
            radiosity_quality: None,
        };
        m.node.transform[3][3] = f32::from_bits(bits);
        let chunk = Chunk { header: ChunkHeader { kind: ChunkType::POLH, major: 0, minor: 8, id: 1, parent: 0 }, span: Span::default(), body: Body::PolH(m), original: None };
        let file = File { flavour: Flavour::Ascii, chunks: vec![chunk], extras: Default::default() };
        let back = ascii::read(&ascii::write(&file).unwrap().bytes).unwrap();
        let Body::PolH(m) = &back.file.chunks[0].body else { panic!() };
        prop_assert_eq!(m.vertices[0][0].to_bits(), bits);
        prop_assert_eq!(m.vertices[0][2].to_bits(), (-0.0f32).to_bits());
        prop_assert_eq!(m.node.transform[3][3].to_bits(), bits);
    }

    #[test]
    fn mutated_ascii_never_panics_and_what_is_accepted_round_trips(file in model(), edits in vec((any::<usize>(), any::<u8>(), 0u8..3), 1..8)) {
        let mut bytes = ascii::write(&file).unwrap().bytes;
        for (at, b, op) in edits {
            if bytes.is_empty() { break; }
            let at = at % bytes.len();
            match op {
                0 => bytes[at] = b,
                1 => bytes.truncate(at.max(33)),
                _ => { bytes.insert(at, b); }
            }
        }
        if let Ok(d) = ascii::read(&bytes) {
            if let Ok(w) = ascii::write(&d.file) {
                let again = ascii::read(&w.bytes).map_err(|e| TestCaseError::fail(e.to_string()))?;
                prop_assert_eq!(&again.file.chunks.len(), &d.file.chunks.len());
            }
        }
    }
}
