//! Ready-made texture resolvers: match a path as stored in the model (often a Windows path like
//! `D:\WINXPP Program Files\tS\textures\Wood.bmp`) by its base name, case-insensitively.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::{Image, TextureResolver};

/// The last component of a path, lower-cased, for matching: a stored path's bytes or a file
/// name's UTF-8 alike. Bytes that are not UTF-8 are taken as Latin-1 (trueSpace wrote paths in
/// the Windows code page), so a stored `\xC9corce.bmp` meets the file `Écorce.bmp` on disk.
pub fn base_name(path: &[u8]) -> String {
    let path = stored_name(path);
    let start = path.iter().rposition(|&b| b == b'\\' || b == b'/' || b == b':').map_or(0, |i| i + 1);
    // Quotes a hand edit left around a name are no part of it.
    cobweb_codec::serde_text::to_text(&path[start..]).to_lowercase().trim().trim_matches(['"', '\'']).trim().to_string()
}

/// A stored name up to its first NUL: a C program that wrote its whole fixed buffer (`wood.bmp`,
/// a NUL, then whatever the buffer held) or counted the terminator in the length. The bytes
/// after it are kept in the model; they are no part of the file's name.
pub fn stored_name(path: &[u8]) -> &[u8] {
    path.iter().position(|&b| b == 0).map_or(path, |i| &path[..i])
}

/// The folder part of a name such as `models/textures/Tech01.BMP` (`/` or `\\`), lower-cased.
fn folder_of(name: &str) -> String {
    let name = name.replace('\\', "/");
    name.rfind('/').map_or(String::new(), |i| name[..i].to_ascii_lowercase())
}

/// Candidates for each base name, best first: `(rank, order)` sorts them, so that a file beside
/// the model beats one in a subfolder, and the first dropped or listed wins among equals.
fn ranked<T>(mut items: Vec<(String, u8, T)>) -> HashMap<String, Vec<T>> {
    let mut order: Vec<usize> = (0..items.len()).collect();
    order.sort_by_key(|&i| items[i].1);
    let mut slots: Vec<Option<(String, u8, T)>> = items.drain(..).map(Some).collect();
    let mut by_name: HashMap<String, Vec<T>> = HashMap::new();
    for i in order {
        if let Some((key, _, item)) = slots[i].take() {
            by_name.entry(key).or_default().push(item);
        }
    }
    by_name
}

fn choice_note(path: &[u8], names: &[String], how: Option<&str>) -> Option<String> {
    let (used, others) = names.split_first()?;
    let shown = String::from_utf8_lossy(stored_name(path));
    match how {
        Some(how) => Some(format!("texture \"{shown}\": no file of that name; used {used} ({how})")),
        None => (!others.is_empty()).then(|| format!("texture \"{shown}\": {} files match; used {used} (also found: {})", names.len(), others.join(", "))),
    }
}

/// The image formats a texture may have been converted to: what [`crate::texture`] reads.
const IMAGE_EXTENSIONS: &[&str] = &["bmp", "tga", "jpg", "jpeg", "png"];

/// The candidates for a stored texture name among `by_name` (keyed by [`base_name`]), and how
/// they were found when not by the name itself: the same name in another image format
/// (archives often converted BMPs to JPEG and left the models as they were), or for a DOS
/// short name (`WOODGR~1.BMP`, as Windows 95 gave long names to 16-bit programs and to
/// files copied through them) the long name it stands for: its first letters, spaces and
/// dots left out, the extension's first three, and the `~N`th such name in order.
fn lookup<'a, T>(by_name: &'a HashMap<String, Vec<T>>, path: &[u8]) -> Option<(&'a [T], Option<&'static str>)> {
    let wanted = base_name(path);
    if let Some(found) = by_name.get(&wanted) {
        return Some((found, None));
    }
    let (stem, ext) = wanted.rsplit_once('.').unwrap_or((&wanted, ""));
    for other in IMAGE_EXTENSIONS.iter().filter(|e| **e != ext) {
        if let Some(found) = by_name.get(&format!("{stem}.{other}")) {
            return Some((found, Some("the same name in another image format")));
        }
    }
    let (prefix, n) = stem.split_once('~')?;
    let n: usize = n.parse().ok().filter(|&n| n > 0)?;
    if prefix.is_empty() || prefix.len() > 6 || ext.len() > 3 {
        return None;
    }
    let mut longer: Vec<&String> = by_name
        .keys()
        .filter(|key| {
            let (s, e) = key.rsplit_once('.').unwrap_or((key, ""));
            let squeezed: String = s.chars().filter(|c| *c != ' ' && *c != '.').collect();
            squeezed.len() > prefix.len() && squeezed.starts_with(prefix) && e.get(..e.len().min(3)) == Some(ext)
        })
        .collect();
    longer.sort();
    let key = longer.get(n - 1).or(longer.first())?;
    Some((by_name.get(*key)?, Some("the long name this DOS short name stands for")))
}

/// Images the caller already holds (the viewer: the files the user dropped, named by their path
/// inside the dropped folder when there is one).
pub struct TextureSet {
    by_name: HashMap<String, Vec<Image>>,
}

impl TextureSet {
    pub fn new(images: Vec<Image>) -> TextureSet {
        TextureSet::beside(images, "")
    }

    /// Images named by their path in the drop; `model_folder` is the model's folder in the same
    /// drop. Of two images with one base name, the one beside the model wins, then the one in a
    /// folder below it, then the first dropped.
    pub fn beside(images: Vec<Image>, model_folder: &str) -> TextureSet {
        let home = folder_of(&format!("{model_folder}/x"));
        let items = images
            .into_iter()
            .map(|image| {
                let folder = folder_of(&image.name);
                let rank = if folder == home {
                    0
                } else if home.is_empty() || folder.starts_with(&format!("{home}/")) {
                    1
                } else {
                    2
                };
                (base_name(image.name.as_bytes()), rank, image)
            })
            .collect();
        TextureSet { by_name: ranked(items) }
    }
}

impl TextureResolver for TextureSet {
    fn find(&self, path: &[u8]) -> Option<Image> {
        let image = lookup(&self.by_name, path)?.0.first()?;
        // The path in the drop only ranks same-named files: the glTF names the image by its file
        // name, as the CLI's DirectoryResolver does, so both give the same bytes.
        let name = image.name.rsplit(['/', '\\']).next().unwrap_or(&image.name).to_string();
        Some(Image { name, bytes: image.bytes.clone() })
    }

    fn choice(&self, path: &[u8]) -> Option<String> {
        let (found, how) = lookup(&self.by_name, path)?;
        let names: Vec<String> = found.iter().map(|i| i.name.clone()).collect();
        choice_note(path, &names, how)
    }
}

/// Folders below the input's where trueSpace users keep textures.
const TEXTURE_FOLDERS: &[&str] = &["textures", "texture", "maps", "images"];

/// Files beside the input file (the CLI), in its texture subfolders (`textures`, `maps`,
/// `images`, any case), where trueSpace projects and the corpus keep them, and in its parent's
/// (a `models/` folder beside `textures/`), in that order of preference. Read when asked for.
pub struct DirectoryResolver {
    by_name: HashMap<String, Vec<PathBuf>>,
    /// The input's folder and its parent: where a stored path's folders are followed from.
    roots: Vec<PathBuf>,
}

impl DirectoryResolver {
    pub fn new(dir: impl AsRef<Path>) -> DirectoryResolver {
        let dir = dir.as_ref();
        let mut folders = vec![(dir.to_path_buf(), 0u8)];
        let texture_folders_in = |d: &Path, rank: u8, folders: &mut Vec<(PathBuf, u8)>| {
            let Ok(entries) = std::fs::read_dir(d) else { return };
            let mut subs: Vec<PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_dir()).collect();
            subs.sort();
            for p in subs {
                let name = p.file_name().map(|n| n.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
                if TEXTURE_FOLDERS.contains(&name.as_str()) && !folders.iter().any(|(f, _)| *f == p) {
                    folders.push((p, rank));
                }
            }
        };
        texture_folders_in(dir, 1, &mut folders);
        // Game mods and CDs keep models and textures side by side (`meshes/`, `textures/`).
        let absolute = std::fs::canonicalize(dir).unwrap_or_else(|_| dir.to_path_buf());
        let mut roots = vec![dir.to_path_buf()];
        if let Some(parent) = absolute.parent() {
            texture_folders_in(parent, 2, &mut folders);
            roots.push(parent.to_path_buf());
        }
        let mut items = Vec::new();
        for (d, rank) in folders {
            let Ok(entries) = std::fs::read_dir(&d) else { continue };
            let mut files: Vec<PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file()).collect();
            // Sorted so that which of two case-variant names wins does not depend on the OS.
            files.sort();
            for p in files {
                if let Some(name) = p.file_name() {
                    // The raw bytes: a name unzipped from an old archive may be Latin-1, not UTF-8.
                    items.push((base_name(name.as_encoded_bytes()), rank, p));
                }
            }
        }
        DirectoryResolver { by_name: ranked(items), roots }
    }

    /// A file the stored path's own folders lead to (`textures\\cars\\red.bmp`, `..\\maps\\a.bmp`),
    /// from the input's folder or its parent, each name matched in any case: for textures in
    /// folders deeper than the ones searched by name.
    fn along_path(&self, path: &[u8]) -> Option<PathBuf> {
        let text = cobweb_codec::serde_text::to_text(stored_name(path));
        let text = text.trim().trim_matches(['"', '\'']);
        let text = text.rsplit_once(':').map_or(text, |(_, rest)| rest);
        let parts: Vec<&str> = text.split(['\\', '/']).filter(|p| !p.is_empty() && *p != ".").collect();
        if parts.len() < 2 || parts.len() > 16 {
            return None;
        }
        for root in &self.roots {
            for start in 0..parts.len() - 1 {
                let rest = &parts[start..];
                if rest.contains(&"..") {
                    continue;
                }
                if let Some(found) = follow(root, rest) {
                    return Some(found);
                }
            }
        }
        None
    }
}

/// `root` / `parts`, each part matched in any case; the file, if that is one.
fn follow(root: &Path, parts: &[&str]) -> Option<PathBuf> {
    let mut at = root.to_path_buf();
    for part in parts {
        let want = base_name(part.as_bytes());
        let entry = std::fs::read_dir(&at).ok()?.filter_map(|e| e.ok()).find(|e| base_name(e.file_name().as_encoded_bytes()) == want)?;
        at = entry.path();
    }
    at.is_file().then_some(at)
}

impl TextureResolver for DirectoryResolver {
    fn find(&self, path: &[u8]) -> Option<Image> {
        let p = match lookup(&self.by_name, path) {
            Some((found, _)) => found.first()?.clone(),
            None => self.along_path(path)?,
        };
        let bytes = std::fs::read(&p).ok()?;
        Some(Image { name: p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(), bytes })
    }

    fn choice(&self, path: &[u8]) -> Option<String> {
        let Some((found, how)) = lookup(&self.by_name, path) else {
            let p = self.along_path(path)?;
            return Some(format!("texture \"{}\": found at {}, following the folders the model names", String::from_utf8_lossy(path), p.display()));
        };
        let names: Vec<String> = found.iter().map(|p| p.display().to_string()).collect();
        choice_note(path, &names, how)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stored_name_ends_at_its_first_nul() {
        let set = TextureSet::new(vec![Image { name: "Wood.BMP".into(), bytes: vec![1] }]);
        // A fixed buffer written whole (MSVC's debug fill after the NUL), and a counted terminator.
        assert!(set.find(b"C:\\tS\\wood.bmp\0\xcd\xcd\xcd").is_some());
        assert!(set.find(b"wood.bmp\0").is_some());
        assert_eq!(base_name(b"maps\\wood.bmp\0maps\\old.bmp"), "wood.bmp");
    }

    #[test]
    fn windows_paths_match_by_base_name_ignoring_case() {
        let set = TextureSet::new(vec![Image { name: "wood.BMP".into(), bytes: vec![1] }]);
        assert!(set.find(b"D:\\WINXPP Program Files\\tS\\Textures\\Wood.bmp").is_some());
        assert!(set.find(b"/home/x/WOOD.bmp").is_some());
        assert!(set.find(b"C:wood.bmp").is_some());
        assert!(set.find(b"D:\\other\\stone.bmp").is_none());
        assert!(set.find(b"\"D:\\tS\\Wood.bmp\"").is_some(), "quotes are no part of a name");
        assert!(set.find(b"'wood.bmp' ").is_some());
    }

    #[test]
    fn a_texture_converted_to_another_format_or_named_by_its_dos_short_name_is_found_and_said() {
        let image = |name: &str, b: u8| Image { name: name.into(), bytes: vec![b] };
        let set = TextureSet::new(vec![image("Wood.jpg", 1), image("Wood Grain Dark.bmp", 2), image("wood grain light.bmp", 3), image("stone.TGA", 4)]);
        assert_eq!(set.find(b"D:\\tS\\Textures\\WOOD.BMP").unwrap().bytes, [1]);
        let note = set.choice(b"D:\\tS\\Textures\\WOOD.BMP").expect("a note");
        assert!(note.contains("no file of that name; used Wood.jpg (the same name in another image format)"), "{note}");
        // `WOODGR~1` and `~2`: the long names in order; a number past them takes the first.
        assert_eq!(set.find(b"C:\\TRUESP~1\\TEXTURES\\WOODGR~1.BMP").unwrap().bytes, [2]);
        assert_eq!(set.find(b"WOODGR~2.BMP").unwrap().bytes, [3]);
        assert_eq!(set.find(b"WOODGR~7.BMP").unwrap().bytes, [2]);
        assert!(set.choice(b"WOODGR~2.BMP").expect("a note").contains("used wood grain light.bmp (the long name this DOS short name stands for)"));
        // Both at once: a short name whose file became a JPEG is not guessed.
        assert!(set.find(b"WOODGR~1.JPG").is_none());
        assert!(set.find(b"STONE~1.TGA").is_none(), "stone is not longer than its short name");
        assert!(set.find(b"marble.bmp").is_none());
        // The name itself wins, without a note.
        assert_eq!(set.find(b"stone.tga").unwrap().bytes, [4]);
        assert!(set.choice(b"stone.tga").is_none());
    }

    #[test]
    fn an_accented_name_stored_in_latin_1_finds_its_utf_8_file() {
        let set = TextureSet::new(vec![Image { name: "textures/Écorce.BMP".into(), bytes: vec![1] }]);
        assert_eq!(set.find(b"D:\\Bois\\\xc9CORCE.bmp").map(|i| i.bytes), Some(vec![1]), "Latin-1, as trueSpace wrote it");
        assert_eq!(set.find("écorce.bmp".as_bytes()).map(|i| i.bytes), Some(vec![1]), "UTF-8, as other writers do");
        assert!(set.find(b"ecorce.bmp").is_none());
    }

    #[cfg(unix)]
    #[test]
    fn a_file_named_in_latin_1_on_disk_is_found_by_the_cli() {
        use std::os::unix::ffi::OsStrExt;
        // As `unzip` leaves a name from an archive made on Western Windows: one byte 0xE9.
        let dir = std::env::temp_dir().join(format!("cobweb-gltf-latin1-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        std::fs::write(dir.join(std::ffi::OsStr::from_bytes(b"\xe9corce.bmp")), b"bark").expect("write");
        let r = DirectoryResolver::new(&dir);
        assert_eq!(r.find(b"C:\\\xc9CORCE.BMP").map(|i| i.bytes), Some(b"bark".to_vec()));
        assert_eq!(r.find("écorce.bmp".as_bytes()).map(|i| i.bytes), Some(b"bark".to_vec()));
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn the_cli_finds_a_texture_in_a_textures_folder_beside_the_models_folder_last() {
        let dir = std::env::temp_dir().join(format!("cobweb-gltf-sibling-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("meshes")).expect("temp dir");
        std::fs::create_dir_all(dir.join("Textures")).expect("temp dir");
        std::fs::write(dir.join("Textures").join("bark.bmp"), b"sibling").expect("write");
        std::fs::write(dir.join("Textures").join("leaf.bmp"), b"sibling").expect("write");
        std::fs::write(dir.join("meshes").join("leaf.bmp"), b"beside").expect("write");
        let r = DirectoryResolver::new(dir.join("meshes"));
        assert_eq!(r.find(b"..\\textures\\BARK.BMP").map(|i| i.bytes), Some(b"sibling".to_vec()));
        assert_eq!(r.find(b"leaf.bmp").map(|i| i.bytes), Some(b"beside".to_vec()), "the file beside the model first");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn the_cli_follows_the_folders_a_stored_path_names_below_the_model_or_beside_it() {
        let dir = std::env::temp_dir().join(format!("cobweb-gltf-folders-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("mod").join("Models")).expect("temp dir");
        std::fs::create_dir_all(dir.join("mod").join("Models").join("Skins").join("Cars")).expect("temp dir");
        std::fs::create_dir_all(dir.join("mod").join("art").join("metal")).expect("temp dir");
        std::fs::write(dir.join("mod").join("Models").join("Skins").join("Cars").join("Red.BMP"), b"red").expect("write");
        std::fs::write(dir.join("mod").join("art").join("metal").join("steel.bmp"), b"steel").expect("write");
        let r = DirectoryResolver::new(dir.join("mod").join("Models"));
        assert_eq!(r.find(b"C:\\tS\\skins\\cars\\red.bmp").map(|i| i.bytes), Some(b"red".to_vec()));
        assert_eq!(r.find(b"..\\ART\\Metal\\steel.bmp").map(|i| i.bytes), Some(b"steel".to_vec()));
        assert!(r.choice(b"skins/cars/red.bmp").expect("a note").contains("following the folders"));
        assert!(r.find(b"red.bmp").is_none(), "a bare name is searched by name only");
        assert!(r.find(b"cars\\blue.bmp").is_none());
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn a_directory_resolver_finds_files_in_the_textures_subfolder() {
        let dir = std::env::temp_dir().join(format!("cobweb-gltf-resolve-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("textures")).expect("temp dir");
        std::fs::write(dir.join("textures").join("Skin.JPG"), b"jpeg").expect("write");
        let r = DirectoryResolver::new(&dir);
        let found = r.find(b"C:\\models\\skin.jpg").expect("found");
        assert_eq!(found.bytes, b"jpeg");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn of_several_files_with_one_name_the_one_beside_the_model_is_used_and_named() {
        let image = |name: &str, b: u8| Image { name: name.into(), bytes: vec![b] };
        let drop = vec![image("cd/other/TECH01.BMP", 1), image("cd/models/textures/tech01.bmp", 2), image("cd/models/Tech01.bmp", 3)];
        let set = TextureSet::beside(drop.clone(), "cd/models");
        assert_eq!(set.find(b"D:\\Source\\tech01.bmp").unwrap().bytes, [3]);
        let note = set.choice(b"tech01.bmp").expect("a note");
        assert!(note.contains("3 files match; used cd/models/Tech01.bmp"), "{note}");
        // Without the model's place, the first dropped wins.
        assert_eq!(TextureSet::new(drop).find(b"tech01.bmp").unwrap().bytes, [1]);
        let one = TextureSet::new(vec![image("a.bmp", 1)]);
        assert!(one.choice(b"a.bmp").is_none(), "one candidate is no choice");
    }

    #[test]
    fn a_dropped_image_is_named_by_its_file_name_as_the_cli_names_it() {
        let set = TextureSet::beside(vec![Image { name: "cd/models/textures/Tech01.BMP".into(), bytes: vec![1] }], "cd/models");
        assert_eq!(set.find(b"D:\\Source\\tech01.bmp").unwrap().name, "Tech01.BMP");
        let windows = TextureSet::new(vec![Image { name: "cd\\maps\\wood.bmp".into(), bytes: vec![2] }]);
        assert_eq!(windows.find(b"wood.bmp").unwrap().name, "wood.bmp");
    }

    #[test]
    fn the_cli_prefers_the_file_beside_the_model_over_its_texture_folders() {
        let dir = std::env::temp_dir().join(format!("cobweb-gltf-beside-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("MAPS")).expect("temp dir");
        std::fs::write(dir.join("MAPS").join("tech01.bmp"), b"sub").expect("write");
        std::fs::write(dir.join("TECH01.BMP"), b"beside").expect("write");
        let r = DirectoryResolver::new(&dir);
        assert_eq!(r.find(b"assets/Tech01.bmp").expect("found").bytes, b"beside");
        assert!(r.choice(b"tech01.bmp").expect("a note").contains("TECH01.BMP"));
        std::fs::remove_dir_all(&dir).ok();
    }
}
