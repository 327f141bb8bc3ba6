//! Real trueSpace 5 ASCII files (PolH/Mat1 V0.06, ShBx V0.03, often touched by hand): every
//! quirk of ../shared/FORMAT-NOTES.md "What real trueSpace 5 ASCII files do", and mutations of
//! them. None of those files can be shared, so the fixture below is written in their style.
//! Each test says which fields must come through; every variant must write back byte-identical
//! as ASCII, and as binary with a warning saying what was normalised.

use crate::common;

use cobweb_codec::*;
use common::ts5::{assemble, ts5_chunks, with};

fn of(d: &Decoded, kind: ChunkType) -> &Chunk {
    d.file.chunks.iter().find(|c| c.header.kind == kind).expect("chunk")
}

fn material(d: &Decoded) -> &Material {
    match &of(d, ChunkType::MAT1).body {
        Body::Material(m) => m,
        other => panic!("Mat1 not interpreted: {other:?}\n{:?}", d.warnings),
    }
}

fn shader_file_name(d: &Decoded) -> Vec<u8> {
    let Body::ShaderBox(b) = &of(d, ChunkType::SHBX).body else { panic!("ShBx not interpreted: {:?}", d.warnings) };
    match b.records[0].params.iter().find(|p| p.name == b"file name").map(|p| &p.value) {
        Some(ShaderValue::String(s)) => s.clone(),
        other => panic!("no file name: {other:?}"),
    }
}

/// Nothing of an interpreted type left as text; the colour and texture came through; ASCII
/// writes the file back byte for byte; binary writes the fields read, saying what it normalised.
fn assert_recovered(bytes: &[u8], texture: &[u8]) -> Decoded {
    let d = ascii::read(bytes).expect("the file opens");
    for c in &d.file.chunks {
        assert!(!matches!(c.body, Body::Raw(_)), "{} id {} kept as text only: {:?}", c.header.kind, c.header.id, d.warnings);
    }
    let m = material(&d);
    assert_eq!(m.color, [0.784314, 0.117647, 0.0784314], "the colour");
    assert_eq!((m.shader, m.facet, m.auto_angle), (Shader::Phong, Facet::Auto, 32));
    assert_eq!((m.alpha, m.ks), (1.0, 0.5));
    let t = m.texture.as_ref().expect("the texture");
    assert_eq!(t.path, texture, "texture path {:?}", String::from_utf8_lossy(&t.path));
    assert_eq!((t.offset, t.repeat, t.flags), ([0.0, 0.0], [1.0, 1.0], 2));
    let Body::Thumbnail(th) = &of(&d, ChunkType::BITM).body else { panic!("BitM") };
    let rgb = thumbnail::decode(th).expect("the thumbnail decodes");
    assert_eq!(&rgb.pixels[..3], &[200, 30, 20]);
    let (_, orphans) = tree::parents(&d.file);
    assert!(orphans.is_empty(), "{orphans:?}");

    let again = ascii::write(&d.file).expect("written");
    assert!(again.bytes == bytes, "ASCII is not written back byte for byte");
    let bin = binary::write(&d.file).expect("binary");
    let back = binary::read(&bin.bytes).expect("binary reads");
    assert_eq!(material(&back), m, "binary keeps the fields read");
    for c in d.file.chunks.iter().filter(|c| c.original.is_some()) {
        assert!(
            bin.warnings.iter().any(|w| w.code == "normalised-chunk" && w.place.chunk == Some((c.header.kind, c.header.id))),
            "no normalised-chunk warning for {} id {}: {:?}",
            c.header.kind,
            c.header.id,
            bin.warnings
        );
    }
    d
}

const TECH01: &[u8] = b"D:\\Source\\T3dcodeII\\tech01.bmp";

#[test]
fn a_truespace5_file_as_written_keeps_its_material_texture_axes_and_thumbnail() {
    let d = assert_recovered(&assemble(&ts5_chunks()), TECH01);
    assert_eq!(shader_file_name(&d), TECH01);
    // The blank after the counted path and the Transform-style Axes are what trueSpace 5 writes:
    // no warning, but the text is kept so that it goes back exactly.
    assert!(d.warnings.is_empty(), "{:?}", d.warnings);
    assert!(of(&d, ChunkType::MAT1).original.is_some());
    let Body::Axes(a) = of(&d, ChunkType::AXES).body else { panic!("Axes") };
    assert_eq!((a.center, a.x, a.y, a.z), ([2.0, 3.0, 4.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]));
    // The Unit under the Axes belongs to it.
    let (parents, _) = tree::parents(&d.file);
    let axes = d.file.chunks.iter().position(|c| c.header.kind == ChunkType::AXES).unwrap();
    let unit = d.file.chunks.iter().position(|c| c.header.id == 1004).unwrap();
    assert_eq!(parents[unit], Some(axes));
}

#[test]
fn a_count_made_stale_by_a_hand_edit_takes_the_rest_of_the_line_and_says_so() {
    let bytes = with("Mat1", |b| b.replace("30D:\\Source\\T3dcodeII\\tech01.bmp ", "30textures/Tech01.BMP"));
    let d = assert_recovered(&bytes, b"textures/Tech01.BMP");
    let w = d.warnings.iter().find(|w| w.code == "stale-path-count").expect("a stale-path-count warning");
    assert_eq!(w.place.line, 49, "{w}");
    assert!(w.message.contains("30") && w.message.contains("textures/Tech01.BMP"), "{w}");
}

#[test]
fn extra_blanks_anywhere_in_the_material_lose_nothing() {
    let bytes = with("Mat1", |b| b.replace("rgb ", "rgb   ").replace("  ka", "    ka").replace("flags 2\n", "flags 2   \n").replace(" \n", "    \n"));
    assert_recovered(&bytes, TECH01);
}

#[test]
fn an_unexpected_line_in_a_material_is_skipped_and_every_field_around_it_is_read() {
    let bytes = with("Mat1", |b| b.replace("alpha", "; texture fixed by hand, see readme\nalpha"));
    let d = assert_recovered(&bytes, TECH01);
    let w = d.warnings.iter().find(|w| w.code == "skipped-text").expect("a skipped-text warning");
    assert!(w.message.contains("texture fixed by hand"), "{w}");
    assert_eq!(w.place.line, 48, "{w}");
}

#[test]
fn a_stray_line_holding_words_that_are_labels_elsewhere_is_passed_over_whole() {
    let bytes = with("Mat1", |b| b.replace("alpha", "fixed the texture: path and the rgb by hand\nalpha"));
    let d = assert_recovered(&bytes, TECH01);
    assert_eq!(d.warnings.iter().filter(|w| w.code == "skipped-text").count(), 1, "{:?}", d.warnings);
}

#[test]
fn a_value_that_does_not_read_takes_a_default_with_a_warning_and_the_rest_is_read() {
    let bytes = with("Mat1", |b| b.replace("ks 0.5", "ks 0.5  exp high").replace("exp 0  ior", "ior"));
    let d = ascii::read(&bytes).unwrap();
    let m = material(&d);
    assert_eq!(m.color, [0.784314, 0.117647, 0.0784314]);
    assert_eq!(m.texture.as_ref().unwrap().path, TECH01);
    assert_eq!(m.exp, Material::plain(0, Shader::Phong, Facet::Auto, [0.0; 3]).exp);
    let w = d.warnings.iter().find(|w| w.code == "salvaged-field").expect("a salvaged-field warning");
    assert!(w.message.contains("highlight size") && w.message.contains("assumed"), "{w}");
    assert_eq!((w.place.line, w.place.column), (48, 30), "{w}");
    assert!(ascii::write(&d.file).unwrap().bytes == bytes);
}

#[test]
fn a_colour_or_placement_separated_by_blanks_or_semicolons_is_read_and_said() {
    // `rgb 0.78 0.11 0.07` as other writers and hand edits leave it: the colour was lost to
    // the default grey before, which lost the material's look to one line.
    for (rgb, offset) in [("0.784314 0.117647 0.0784314", "0 0"), ("0.784314;0.117647;0.0784314", "0;0"), ("0.784314 ,0.117647, 0.0784314", "0, 0")] {
        let bytes = with("Mat1", |b| b.replace("rgb 0.784314,0.117647,0.0784314", &format!("rgb {rgb}")).replace("offset 0,0", &format!("offset {offset}")));
        let d = assert_recovered(&bytes, TECH01);
        let said: Vec<&Warning> = d.warnings.iter().filter(|w| w.code == "salvaged-field" && w.message.contains("not separated by commas")).collect();
        let irregular = usize::from(!rgb.contains(',')) + usize::from(!offset.contains(','));
        assert_eq!(said.len(), irregular, "{rgb:?}: {:?}", d.warnings);
        if let Some(w) = said.first() {
            assert_eq!(w.place.line, 47, "{w}");
        }
    }
}

#[test]
fn a_colour_typed_in_0_to_255_is_scaled_and_said_and_one_just_past_1_is_not() {
    let bytes = with("Mat1", |b| b.replace("rgb 0.784314,0.117647,0.0784314", "rgb 200,30,20"));
    let d = ascii::read(&bytes).expect("opens");
    let m = material(&d);
    assert_eq!(m.color, [200.0 / 255.0, 30.0 / 255.0, 20.0 / 255.0]);
    let w = d.warnings.iter().find(|w| w.code == "salvaged-field" && w.message.contains("0–255")).expect("said");
    assert_eq!(w.place.line, 47, "{w}");
    assert!(ascii::write(&d.file).unwrap().bytes == bytes, "written back as typed");
    // Over-bright by hand, not another scale: kept as it is.
    let bright = with("Mat1", |b| b.replace("rgb 0.784314,0.117647,0.0784314", "rgb 1.5,0.5,0.5"));
    assert_eq!(material(&ascii::read(&bright).unwrap()).color, [1.5, 0.5, 0.5]);
    let white = with("Mat1", |b| b.replace("rgb 0.784314,0.117647,0.0784314", "rgb 1,1,1"));
    assert_eq!(material(&ascii::read(&white).unwrap()).color, [1.0, 1.0, 1.0]);
    // Typed with a point, whole numbers past 1 are an over-bright colour, not 0–255.
    let pointed = with("Mat1", |b| b.replace("rgb 0.784314,0.117647,0.0784314", "rgb 2.0,0,0"));
    assert_eq!(material(&ascii::read(&pointed).unwrap()).color, [2.0, 0.0, 0.0]);
}

/// Found by the round-trip property: a model's over-bright colour of whole numbers (here from a
/// binary file or an import) was written `rgb -0,2,-0` and read back as 0–255.
#[test]
fn an_over_bright_whole_colour_is_written_so_that_it_reads_back_as_itself() {
    let bytes = with("Mat1", |b| b.replace("rgb 0.784314,0.117647,0.0784314", "rgb 1,1,1"));
    let mut d = ascii::read(&bytes).expect("opens");
    for c in &mut d.file.chunks {
        if let Body::Material(m) = &mut c.body {
            m.color = [-0.0, 2.0, 255.0];
            c.original = None;
        }
    }
    let written = ascii::write(&d.file).unwrap().bytes;
    let back = ascii::read(&written).expect("opens");
    assert_eq!(material(&back).color, [-0.0, 2.0, 255.0]);
    assert!(!back.warnings.iter().any(|w| w.message.contains("0–255")), "{:?}", back.warnings);
}

#[test]
fn a_shader_and_facet_in_capitals_are_read_as_written() {
    // `Metal` was taken as the default Phong with a warning: a chrome part came out plastic.
    let bytes = with("Mat1", |b| b.replace("shader: phong  facet: auto32", "shader: Metal  facet: AUTO45"));
    let d = ascii::read(&bytes).expect("opens");
    let m = material(&d);
    assert_eq!((m.shader, m.facet, m.auto_angle), (Shader::Metal, Facet::Auto, 45));
    assert_eq!(m.color, [0.784314, 0.117647, 0.0784314]);
    assert!(!d.warnings.iter().any(|w| w.code == "salvaged-field"), "{:?}", d.warnings);
    assert!(ascii::write(&d.file).unwrap().bytes == bytes, "written back as it was");
    let smooth = with("Mat1", |b| b.replace("facet: auto32", "facet: Smooth"));
    assert_eq!(material(&ascii::read(&smooth).unwrap()).facet, Facet::Smooth);
}

#[test]
fn a_texture_path_in_quotes_without_its_length_is_the_path_inside() {
    // `texture: "tech01.bmp"` kept its quotes in the path, so no file matched it.
    let bytes = with("Mat1", |b| b.replace("texture: 30D:\\Source\\T3dcodeII\\tech01.bmp ", "texture: \"D:\\Source\\T3dcodeII\\tech01.bmp\""));
    let d = assert_recovered(&bytes, TECH01);
    let w = d.warnings.iter().find(|w| w.message.contains("in quotes")).expect("said");
    assert_eq!(w.place.line, 49, "{w}");
}

#[test]
fn shader_parameters_typed_in_other_case_spelling_or_words_keep_their_values() {
    // Each of these lines was skipped, so the texture (`file name`) was lost with it.
    let bytes = with("ShBx", |b| {
        b.replace("file name: string \"D:\\Source\\T3dcodeII\\tech01.bmp\"", "file name: String 'D:\\Source\\T3dcodeII\\tech01.bmp'")
            .replace("S repeat: float 1", "S repeat: Float 1")
            .replace("animate: bool 0", "animate: bool false")
            .replace("filter: bool 0", "filter: boolean 0")
    });
    let d = ascii::read(&bytes).expect("opens");
    assert_eq!(shader_file_name(&d), TECH01);
    let Body::ShaderBox(b) = &of(&d, ChunkType::SHBX).body else { panic!("ShBx") };
    let value = |name: &[u8]| b.records[0].params.iter().find(|p| p.name == name).map(|p| p.value.clone());
    assert_eq!(value(b"S repeat"), Some(ShaderValue::Float(1.0)));
    assert_eq!(value(b"animate"), Some(ShaderValue::Bool(0)));
    assert_eq!(value(b"filter"), Some(ShaderValue::Bool(0)));
    assert_eq!(b.records[0].params.len(), 7);
    let said = d.warnings.iter().filter(|w| w.code == "salvaged-field").count();
    assert_eq!(said, 4, "{:?}", d.warnings);
    assert!(!d.warnings.iter().any(|w| w.code == "skipped-text"), "{:?}", d.warnings);
    assert!(ascii::write(&d.file).unwrap().bytes == bytes, "written back as it was");
}

#[test]
fn a_shader_string_without_quotes_is_the_rest_of_the_line() {
    let bytes = with("ShBx", |b| b.replace("string \"D:\\Source\\T3dcodeII\\tech01.bmp\"", "string assets/tech01.bmp"));
    let d = assert_recovered(&bytes, TECH01);
    assert_eq!(shader_file_name(&d), b"assets/tech01.bmp");
    let w = d.warnings.iter().find(|w| w.code == "salvaged-field").expect("a warning");
    assert!(w.message.contains("file name") && w.message.contains("no quotes"), "{w}");
    let Body::ShaderBox(b) = &of(&d, ChunkType::SHBX).body else { panic!() };
    assert_eq!(b.records.len(), 4, "every record after the odd line is read");
    assert_eq!(b.records[2].params.len(), 2);
}

#[test]
fn a_stale_parameter_count_reads_every_parameter_line() {
    let bytes = with("ShBx", |b| b.replacen("Number of parameters: 7", "Number of parameters: 5", 1));
    let d = assert_recovered(&bytes, TECH01);
    let Body::ShaderBox(b) = &of(&d, ChunkType::SHBX).body else { panic!() };
    assert_eq!(b.records[0].params.len(), 7);
    assert_eq!(b.records[0].flags, Some(3));
    assert!(d.warnings.iter().any(|w| w.code == "salvaged-field" && w.message.contains("7 parameter lines")), "{:?}", d.warnings);
}

#[test]
fn a_hex_dump_wrapped_by_an_editor_even_inside_a_byte_reads_as_one() {
    for width in [2048, 100, 7, 1] {
        let bytes = with("BitM", |b| {
            let mut out = String::new();
            for line in b.lines() {
                if let Some(hex) = line.strip_prefix("ZippedThumbnail:") {
                    out.push_str("ZippedThumbnail:");
                    let chars: Vec<char> = hex.chars().collect();
                    for (i, piece) in chars.chunks(width).enumerate() {
                        if i > 0 {
                            out.push('\n');
                        }
                        out.extend(piece);
                    }
                    out.push('\n');
                } else {
                    out.push_str(line);
                    out.push('\n');
                }
            }
            out
        });
        let d = assert_recovered(&bytes, TECH01);
        assert!(d.warnings.is_empty(), "width {width}: {:?}", d.warnings);
    }
}

#[test]
fn a_thumbnail_whose_sizes_disagree_with_its_bytes_keeps_the_bytes() {
    let bytes = with("BitM", |b| b.replace("ThumbNailHdrSize 40", "ThumbNailHdrSize 44"));
    let d = assert_recovered(&bytes, TECH01);
    assert!(d.warnings.iter().any(|w| w.code == "salvaged-field" && w.message.contains("ThumbNailHdrSize says 44")), "{:?}", d.warnings);
}

#[test]
fn a_crlf_copy_of_a_truespace5_file_keeps_every_field() {
    let crlf: Vec<u8> = assemble(&ts5_chunks()).iter().flat_map(|&b| if b == b'\n' { vec![b'\r', b'\n'] } else { vec![b] }).collect();
    let d = ascii::read(&crlf).expect("opens");
    let m = material(&d);
    assert_eq!(m.color, [0.784314, 0.117647, 0.0784314]);
    assert_eq!(m.texture.as_ref().unwrap().path, TECH01);
    assert_eq!(shader_file_name(&d), TECH01);
    assert!(matches!(of(&d, ChunkType::AXES).body, Body::Axes(LocalAxes { center: [2.0, 3.0, 4.0], .. })));
    assert!(d.file.chunks.iter().all(|c| !matches!(c.body, Body::Raw(_))), "{:?}", d.warnings);
}

#[test]
fn every_mutation_together_still_gives_the_coloured_textured_material() {
    let mut chunks = ts5_chunks();
    for (h, body) in chunks.iter_mut() {
        if h.starts_with("Mat1") {
            *body = body.replace("30D:\\Source\\T3dcodeII\\tech01.bmp ", "12c:/maps/TECH01.bmp  ").replace("alpha", "junk here\nalpha");
        } else if h.starts_with("ShBx") {
            *body = body.replace("string \"D:\\Source\\T3dcodeII\\tech01.bmp\"", "string c:/maps/TECH01.bmp").replace("Flags: 3\nShader class: transparency", "Flags: 3 \nShader class: transparency ");
        }
    }
    let d = assert_recovered(&assemble(&chunks), b"c:/maps/TECH01.bmp");
    assert_eq!(shader_file_name(&d), b"c:/maps/TECH01.bmp");
}

#[test]
fn a_material_with_nothing_readable_is_kept_as_text_with_the_reason() {
    let bytes = with("Mat1", |_| "this is not a material\nat all\n".into());
    let d = ascii::read(&bytes).unwrap();
    assert!(matches!(of(&d, ChunkType::MAT1).body, Body::Raw(_)));
    assert!(d.warnings.iter().any(|w| w.code == "undecoded-chunk"), "{:?}", d.warnings);
    assert!(ascii::write(&d.file).unwrap().bytes == bytes);
}

#[test]
fn small_chunks_with_an_odd_line_keep_every_value() {
    let mut chunks = ts5_chunks();
    chunks.insert(2, ("OLay V0.01 Id 1001 Parent 0".into(), "Layer Index 3\nShow Notebook 1 (on)\nObject Mode Off 0\n".into()));
    chunks.insert(3, ("ObRQ V0.01 Id 1010 Parent 1001".into(), "Object Radiosity Quality: 2\n; set by hand\nObject Radiosity Max Area: 4\nObject Radiosity Min Area: 1\nObject Radiosity Mesh Accuracy: 8\n".into()));
    for (h, body) in chunks.iter_mut() {
        if h.starts_with("Unit V0.01 Id 1002") {
            *body = "Units 3 (feet)\n".into();
        }
    }
    let bytes = assemble(&chunks);
    let d = ascii::read(&bytes).unwrap();
    assert!(matches!(d.file.chunks[2].body, Body::Layer(Layer { layer_index: 3, show_notebook: 1, object_mode_off: 0 })), "{:?}", d.warnings);
    assert!(matches!(d.file.chunks[3].body, Body::RadiosityQuality(RadiosityQuality { quality: 2, max_area: 4, min_area: 1, mesh_accuracy: 8 })), "{:?}", d.warnings);
    let unit = d.file.chunks.iter().find(|c| c.header.id == 1002).unwrap();
    assert_eq!(unit.body, Body::Unit(Unit { units: 3 }));
    assert!(d.warnings.iter().any(|w| w.code == "skipped-text" && w.message.contains("(feet)")), "{:?}", d.warnings);
    assert!(d.warnings.iter().any(|w| w.code == "skipped-text" && w.message.contains("set by hand")), "{:?}", d.warnings);
    assert!(d.warnings.iter().any(|w| w.code == "skipped-text" && w.message.contains("(on)")), "{:?}", d.warnings);
    assert!(ascii::write(&d.file).unwrap().bytes == bytes);
}

#[test]
fn a_group_with_a_note_inside_keeps_its_name_axes_and_transform() {
    let mut chunks = ts5_chunks();
    let body = "Name Panels\ncenter 1 2 3\nx axis 1 0 0\n; moved by hand\ny axis 0 1 0\nz axis 0 0 1\nTransform\n1 0 0 1\n0 1 0 2\n0 0 1 three\n0 0 0 1\n";
    chunks.insert(1, ("Grou V0.01 Id 900 Parent 0".into(), body.into()));
    let bytes = assemble(&chunks);
    let d = ascii::read(&bytes).unwrap();
    let Body::Group(g) = &d.file.chunks[1].body else { panic!("{:?}", d.warnings) };
    assert_eq!((g.node.name.text.as_str(), g.node.axes.center), ("Panels", [1.0, 2.0, 3.0]));
    assert_eq!(g.node.transform[0], [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(g.node.transform[2], [0.0, 0.0, 1.0, 0.0], "the unreadable translation keeps the identity's 0");
    assert!(d.warnings.iter().any(|w| w.code == "skipped-text" && w.message.contains("moved by hand")), "{:?}", d.warnings);
    let w = d.warnings.iter().find(|w| w.code == "salvaged-field").expect("the bad number");
    assert!(w.message.contains("row 3 column 4"), "{w}");
    assert!(ascii::write(&d.file).unwrap().bytes == bytes);
}

#[test]
fn labels_a_zeroed_run_wiped_out_leave_each_list_where_it_is() {
    // The spider as trueSpace wrote it, with NULs (a sector read as zeros) from the middle of
    // its UV list to past its `Faces` line and first face; and with only its `Texture Vertices`
    // line wiped. The vertices are all read, the UVs before the damage are UVs, not vertices,
    // and the faces after it are faces.
    let good = cobweb_testkit::corpus_file("assimp/spider_4_3_ascii.cob");
    let clean = read(&good).unwrap();
    let mesh = |d: &Decoded| match &of(d, ChunkType::POLH).body {
        Body::PolH(m) => m.clone(),
        other => panic!("not a mesh: {other:?}"),
    };
    let whole = mesh(&clean);
    let text = String::from_utf8(good.clone()).unwrap();
    let t = text.find("Texture Vertices").unwrap();
    let f = text.find("\nFaces ").unwrap() + 1;
    let mid = t + text[t + (f - t) / 2..].find('\n').unwrap() + (f - t) / 2 + 1;
    let past = f + text[f..].match_indices('\n').nth(2).unwrap().0;
    let mut wiped = good.clone();
    wiped[mid..past].fill(0);
    let mut no_label = good.clone();
    let label_end = t + text[t..].find('\n').unwrap();
    no_label[t..label_end].fill(0);
    for (what, bytes, faces_lost) in [("a zeroed run", wiped, 1), ("the UV label wiped", no_label, 0)] {
        let d = read(&bytes).unwrap();
        let m = mesh(&d);
        assert_eq!(m.vertices, whole.vertices, "{what}");
        assert!(m.uvs.len() <= whole.uvs.len() && whole.uvs.starts_with(&m.uvs), "{what}: {} UVs", m.uvs.len());
        assert_eq!(m.faces.len(), whole.faces.len() - faces_lost, "{what}: {:?}", d.warnings);
        assert!(ascii::write(&d.file).unwrap().bytes == bytes, "{what}: back as it came");
    }
}
