//! Ready-made texture resolvers: match a path as stored in the model (often a Windows path like
//! `D:\WINXPP Program Files\tS\textures\Wood.bmp`) by its base name, case-insensitively.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::{Image, TextureResolver};

/// The last component of a stored path, lower-cased, for matching. Bytes are taken as
/// Latin-1 (trueSpace wrote paths in the Windows code page) so no byte is lost.
pub fn base_name(path: &[u8]) -> String {
    let start = path.iter().rposition(|&b| b == b'\\' || b == b'/' || b == b':').map_or(0, |i| i + 1);
    path[start..].iter().map(|&b| char::from(b).to_ascii_lowercase()).collect::<String>().trim().to_string()
}

/// Images the caller already holds (the viewer: the files the user dropped).
pub struct TextureSet {
    by_name: HashMap<String, Image>,
}

impl TextureSet {
    pub fn new(images: Vec<Image>) -> TextureSet {
        let mut by_name = HashMap::new();
        for image in images {
            // The first of two same-named files wins, as a user would expect of a drop.
            by_name.entry(base_name(image.name.as_bytes())).or_insert(image);
        }
        TextureSet { by_name }
    }
}

impl TextureResolver for TextureSet {
    fn find(&self, path: &[u8]) -> Option<Image> {
        self.by_name.get(&base_name(path)).cloned()
    }
}

/// Files in a directory (the CLI: the folder of the input file), and in its `textures`
/// subfolder, where trueSpace projects and the corpus keep them. Read when asked for.
pub struct DirectoryResolver {
    by_name: HashMap<String, PathBuf>,
}

impl DirectoryResolver {
    pub fn new(dir: impl AsRef<Path>) -> DirectoryResolver {
        let dir = dir.as_ref();
        let mut by_name = HashMap::new();
        for d in [dir.to_path_buf(), dir.join("textures"), dir.join("Textures")] {
            let Ok(entries) = std::fs::read_dir(&d) else { continue };
            let mut files: Vec<PathBuf> = entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.is_file()).collect();
            // Sorted so that which of two case-variant names wins does not depend on the OS.
            files.sort();
            for p in files {
                if let Some(name) = p.file_name() {
                    by_name.entry(base_name(name.to_string_lossy().as_bytes())).or_insert(p);
                }
            }
        }
        DirectoryResolver { by_name }
    }
}

impl TextureResolver for DirectoryResolver {
    fn find(&self, path: &[u8]) -> Option<Image> {
        let p = self.by_name.get(&base_name(path))?;
        let bytes = std::fs::read(p).ok()?;
        Some(Image { name: p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default(), bytes })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_paths_match_by_base_name_ignoring_case() {
        let set = TextureSet::new(vec![Image { name: "wood.BMP".into(), bytes: vec![1] }]);
        assert!(set.find(b"D:\\WINXPP Program Files\\tS\\Textures\\Wood.bmp").is_some());
        assert!(set.find(b"/home/x/WOOD.bmp").is_some());
        assert!(set.find(b"C:wood.bmp").is_some());
        assert!(set.find(b"D:\\other\\stone.bmp").is_none());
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
}
