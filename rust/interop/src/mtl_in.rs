//! Wavefront MTL → the materials `tobj` assigns to an OBJ's faces, read line by line the way a
//! forgiving human would: what a line gives is taken, what it leaves out is assumed and said.
//!
//! tobj's own MTL reader panics on a colour of fewer than three numbers (`Kd 0.5`, which the
//! MTL document allows: g and b then equal r) and drops the whole library over one line it
//! cannot read; texture lines with options (`map_Kd -s 2 2 1 wood.png`) give it the options
//! as part of the file name. This one hands tobj the same [`tobj::Material`]s.

use std::collections::HashMap;

use tobj::Material;

use crate::import::Placement;

/// The materials of `bytes` and where each name is (the last of a name wins, as in tobj),
/// and a warning per line not read as written. `file` names the library in warnings. A
/// `map_Kd` placed otherwise than once over the UVs (`-s`, `-o`) puts its placement in
/// `placements` under the material's name: tobj's Material has no place for it.
pub fn read(bytes: &[u8], file: &str, warnings: &mut Vec<String>, placements: &mut HashMap<String, Placement>) -> (Vec<Material>, HashMap<String, usize>) {
    let (text, latin1) = crate::text_in::decode(bytes);
    if latin1 {
        warnings.push(crate::text_in::latin1_warning(file));
    }
    let mut materials: Vec<Material> = Vec::new();
    let mut before_any = 0usize;
    for (n, raw) in text.lines().enumerate() {
        let line = raw.trim();
        let (key, rest) = line.split_once(char::is_whitespace).map_or((line, ""), |(k, r)| (k, r.trim()));
        if key.is_empty() || key.starts_with('#') {
            continue;
        }
        let at = || format!("{file} line {}", n + 1);
        // Keys as any case: exporters write `map_Kd`, `map_kd` and `MAP_KD` alike.
        let lower = key.to_ascii_lowercase();
        if lower == "newmtl" {
            let name = if rest.is_empty() { format!("material{}", materials.len() + 1) } else { rest.to_string() };
            if rest.is_empty() {
                warnings.push(format!("{}: `newmtl` without a name; called {name}", at()));
            }
            materials.push(Material { name, ..Material::default() });
            continue;
        }
        let Some(m) = materials.last_mut() else {
            before_any += 1;
            continue;
        };
        let mut bad: Option<&str> = None;
        match lower.as_str() {
            "ka" | "kd" | "ks" | "ke" => match colour(rest) {
                Colour::Rgb(c, assumed) => {
                    if assumed {
                        warnings.push(format!("{}: `{}` gives two of three colour components; blue taken equal to green", at(), show(line)));
                    }
                    *match lower.as_str() {
                        "ka" => &mut m.ambient,
                        "kd" => &mut m.diffuse,
                        "ks" => &mut m.specular,
                        _ => &mut m.emissive,
                    } = Some(c);
                }
                Colour::Other => bad = Some("is a spectral or CIE XYZ colour, which is not read"),
                Colour::Bad => bad = Some("is not a colour"),
            },
            "ns" | "ni" | "d" | "tr" => match number(rest) {
                Some(v) => match lower.as_str() {
                    "ns" => m.shininess = Some(v),
                    "ni" => m.optical_density = Some(v),
                    "d" => m.dissolve = Some(v),
                    // Transparency, the complement of `d`, which wins where both are given.
                    _ => m.dissolve = m.dissolve.or(Some(1.0 - v)),
                },
                None => bad = Some("is not a number"),
            },
            "illum" => match rest.split_whitespace().next().and_then(|w| w.parse::<u8>().ok()) {
                Some(v) => m.illumination_model = Some(v),
                None => bad = Some("is not an illumination model"),
            },
            "map_ka" | "map_kd" | "map_ks" | "map_bump" | "bump" | "map_ns" | "map_d" => match texture_name(rest) {
                Some(name) => {
                    if lower == "map_kd" {
                        match placement(rest) {
                            Some(p) => placements.insert(m.name.clone(), p),
                            None => placements.remove(&m.name),
                        };
                    }
                    *match lower.as_str() {
                        "map_ka" => &mut m.ambient_texture,
                        "map_kd" => &mut m.diffuse_texture,
                        "map_ks" => &mut m.specular_texture,
                        "map_ns" => &mut m.shininess_texture,
                        "map_d" => &mut m.dissolve_texture,
                        _ => &mut m.normal_texture,
                    } = Some(name.to_string());
                }
                None => bad = Some("names no file"),
            },
            _ => {
                m.unknown_param.insert(key.to_string(), rest.to_string());
            }
        }
        if let Some(what) = bad {
            warnings.push(format!("{}: `{}` {what}; the line is ignored", at(), show(line)));
        }
    }
    if before_any > 0 {
        warnings.push(format!("{file}: {before_any} lines come before the first `newmtl` and belong to no material; ignored"));
    }
    let names = materials.iter().enumerate().map(|(i, m)| (m.name.clone(), i)).collect();
    (materials, names)
}

enum Colour {
    /// The colour, and whether a missing component was assumed beyond what MTL allows.
    Rgb([f32; 3], bool),
    /// `spectral file.rfl` or `xyz x y z`.
    Other,
    Bad,
}

/// `r [g [b]]`: as the MTL document says, g and b equal r when left out. Two numbers are not
/// in the document; b is then taken equal to g (and said so).
fn colour(rest: &str) -> Colour {
    let first = rest.split_whitespace().next().unwrap_or("");
    if first.eq_ignore_ascii_case("spectral") || first.eq_ignore_ascii_case("xyz") {
        return Colour::Other;
    }
    let values: Vec<f32> = rest.split_whitespace().take(3).map_while(|w| w.parse::<f32>().ok()).collect();
    match values[..] {
        [r] => Colour::Rgb([r; 3], false),
        [r, g] => Colour::Rgb([r, g, g], true),
        [r, g, b] => Colour::Rgb([r, g, b], false),
        _ => Colour::Bad,
    }
}

fn number(rest: &str) -> Option<f32> {
    rest.split_whitespace().next()?.parse().ok()
}

/// The file name after a texture statement's options (`-s 2 2 1`, `-clamp on`, `-bm 0.5`),
/// spaces included.
fn texture_name(rest: &str) -> Option<&str> {
    let name = options(rest).1.trim();
    (!name.is_empty()).then_some(name)
}

/// A texture statement's options, each with its arguments (the numbers and on/off words after
/// it), and what follows them.
fn options(rest: &str) -> (Vec<(&str, Vec<&str>)>, &str) {
    let mut found = Vec::new();
    let mut s = rest.trim_start();
    while s.starts_with('-') && s[1..].starts_with(|c: char| c.is_ascii_alphabetic()) {
        let option = s.split_whitespace().next().unwrap_or("");
        s = after_word(s);
        let mut arguments = Vec::new();
        loop {
            let word = s.split_whitespace().next().unwrap_or("");
            if word.is_empty() || !(word.parse::<f32>().is_ok() || word == "on" || word == "off" || (word.len() == 1 && "rgbmlz".contains(word))) {
                break;
            }
            arguments.push(word);
            s = after_word(s);
        }
        found.push((option, arguments));
    }
    (found, s)
}

/// The `-s u [v [w]]` (scale, v and w default 1) and `-o u [v [w]]` (offset, default 0)
/// among a texture statement's options, when either is there and not the default.
fn placement(rest: &str) -> Option<Placement> {
    let mut p = Placement::default();
    for (option, arguments) in options(rest).0 {
        let (target, default) = match option {
            "-s" => (&mut p.repeat, 1.0),
            "-o" => (&mut p.offset, 0.0),
            _ => continue,
        };
        let number = |k: usize| arguments.get(k).and_then(|w| w.parse::<f32>().ok()).filter(|v| v.is_finite());
        if let Some(u) = number(0) {
            *target = [u, number(1).unwrap_or(default)];
        }
    }
    (p != Placement::default()).then_some(p)
}

fn after_word(s: &str) -> &str {
    let s = s.trim_start();
    s.find(char::is_whitespace).map_or("", |i| s[i..].trim_start())
}

/// A line as quoted in a warning: at most 60 characters.
fn show(line: &str) -> String {
    line.chars().take(60).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(mtl: &str) -> (Material, Vec<String>) {
        let mut warnings = Vec::new();
        let (mut m, names) = read(mtl.as_bytes(), "a.mtl", &mut warnings, &mut HashMap::new());
        assert_eq!(names.len(), m.len());
        (m.remove(0), warnings)
    }

    #[test]
    fn a_colour_of_one_number_is_grey_as_the_mtl_document_says() {
        let (m, warnings) = one("newmtl g\nKd 0.5\nKa 0.1 0.2 0.3\n");
        assert_eq!(m.diffuse, Some([0.5; 3]));
        assert_eq!(m.ambient, Some([0.1, 0.2, 0.3]));
        assert!(warnings.is_empty(), "{warnings:?}");
    }

    #[test]
    fn keys_are_read_in_any_case() {
        let (m, warnings) = one("NEWMTL g\nkd 1 0 0\nMAP_KD wood.png\nNS 20\n");
        assert_eq!((m.name.as_str(), m.diffuse, m.shininess), ("g", Some([1.0, 0.0, 0.0]), Some(20.0)));
        assert_eq!(m.diffuse_texture.as_deref(), Some("wood.png"));
        assert!(warnings.is_empty(), "{warnings:?}");
    }

    #[test]
    fn a_colour_of_two_numbers_is_read_with_a_warning_naming_its_line() {
        let (m, warnings) = one("newmtl g\n\nKd 0.08 0.2\n");
        assert_eq!(m.diffuse, Some([0.08, 0.2, 0.2]));
        assert_eq!(warnings.len(), 1);
        assert!(warnings[0].starts_with("a.mtl line 3: `Kd 0.08 0.2` gives two of three"), "{warnings:?}");
    }

    #[test]
    fn a_line_that_cannot_be_read_is_ignored_and_the_rest_of_the_material_kept() {
        let (m, warnings) = one("newmtl g\nKd red\nKs spectral ident.rfl 1\nNs 40\nd half\nmap_Kd wood.png\n");
        assert_eq!((m.diffuse, m.specular, m.shininess, m.dissolve), (None, None, Some(40.0), None));
        assert_eq!(m.diffuse_texture.as_deref(), Some("wood.png"));
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert!(warnings[0].contains("line 2") && warnings[1].contains("spectral") && warnings[2].contains("line 5"), "{warnings:?}");
    }

    #[test]
    fn a_diffuse_map_scaled_or_offset_gives_its_placement_with_mtl_defaults_for_what_is_left_out() {
        let placed = |mtl: &str| {
            let mut placements = HashMap::new();
            read(mtl.as_bytes(), "a.mtl", &mut Vec::new(), &mut placements);
            placements.get("m").copied()
        };
        assert_eq!(placed("newmtl m\nmap_Kd -s 4 2 1 -o 0.25 0.5 0 tiles.png\n"), Some(Placement { offset: [0.25, 0.5], repeat: [4.0, 2.0] }));
        assert_eq!(placed("newmtl m\nmap_Kd -blendu on -s 3 tiles.png\n"), Some(Placement { offset: [0.0, 0.0], repeat: [3.0, 1.0] }));
        assert_eq!(placed("newmtl m\nmap_Kd -o -0.5 tiles.png\n"), Some(Placement { offset: [-0.5, 0.0], repeat: [1.0, 1.0] }));
        // The default placement, other maps' options and a later plain map_Kd give none.
        assert_eq!(placed("newmtl m\nmap_Kd -s 1 1 1 tiles.png\n"), None);
        assert_eq!(placed("newmtl m\nmap_bump -s 4 4 1 bumps.png\nmap_Kd tiles.png\n"), None);
        assert_eq!(placed("newmtl m\nmap_Kd -s 4 4 1 tiles.png\nmap_Kd tiles.png\n"), None);
    }

    #[test]
    fn texture_options_are_not_part_of_the_file_name_and_spaces_in_it_are() {
        for (line, name) in [
            ("map_Kd -s 2 2 1 -o 0.5 0 wood grain.png", "wood grain.png"),
            ("map_Kd -clamp on -bm 0.5 -imfchan r bump.tga", "bump.tga"),
            ("map_Kd textures\\Skin.JPG", "textures\\Skin.JPG"),
            ("map_Kd -2.png", "-2.png"),
        ] {
            let (m, warnings) = one(&format!("newmtl g\n{line}\n"));
            assert_eq!(m.diffuse_texture.as_deref(), Some(name), "{line}");
            assert!(warnings.is_empty(), "{line}: {warnings:?}");
        }
        let (m, warnings) = one("newmtl g\nmap_Kd -s 1 1 1\n");
        assert_eq!(m.diffuse_texture, None);
        assert!(warnings[0].contains("names no file"), "{warnings:?}");
    }

    #[test]
    fn transparency_is_read_as_the_complement_of_dissolve_unless_dissolve_is_given() {
        assert_eq!(one("newmtl g\nTr 0.25\n").0.dissolve, Some(0.75));
        assert_eq!(one("newmtl g\nd 0.5\nTr 0.25\n").0.dissolve, Some(0.5));
    }

    #[test]
    fn lines_before_any_material_and_a_nameless_material_are_said() {
        let mut warnings = Vec::new();
        let (m, names) = read(b"Kd 1 0 0\nillum 2\nnewmtl\nKd 0 1 0\nnewmtl b\nnewmtl b\nKd 0 0 1\n", "x.mtl", &mut warnings, &mut HashMap::new());
        assert_eq!(m.len(), 3);
        assert_eq!((m[0].name.as_str(), m[0].diffuse), ("material1", Some([0.0, 1.0, 0.0])));
        // The later of two of one name is the one faces get, as in tobj.
        assert_eq!(names["b"], 2);
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(warnings[0].contains("x.mtl line 3") && warnings[1].contains("2 lines come before"), "{warnings:?}");
    }
}
