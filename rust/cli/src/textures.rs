//! Finds the texture images a model names, beside the input file.
//!
//! Paths in trueSpace files are usually absolute Windows paths from the author's machine
//! (`D:\WINXPP Program Files\...\dwarf.jpg`), so only the base name is meaningful. It is matched
//! case-insensitively against the files in the input's folder, then in its direct subfolders
//! (archives often keep images in `textures/`).
// TODO: replace with cobweb_gltf::DirectoryResolver once that lands.

use std::path::{Path, PathBuf};

use cobweb_gltf::{Image, TextureResolver};

pub struct BesideInput {
    /// Candidate image files, nearest folder first.
    files: Vec<PathBuf>,
}

impl BesideInput {
    pub fn new(dir: &Path) -> BesideInput {
        let mut files = Vec::new();
        let mut subdirs = Vec::new();
        for path in sorted_entries(dir) {
            if path.is_dir() {
                subdirs.push(path);
            } else {
                files.push(path);
            }
        }
        for sub in subdirs {
            files.extend(sorted_entries(&sub).into_iter().filter(|p| p.is_file()));
        }
        BesideInput { files }
    }
}

fn sorted_entries(dir: &Path) -> Vec<PathBuf> {
    let mut entries: Vec<PathBuf> = match std::fs::read_dir(dir) {
        Ok(read) => read.filter_map(|e| e.ok()).map(|e| e.path()).collect(),
        Err(_) => Vec::new(),
    };
    entries.sort();
    entries
}

/// The last component of a stored path, whichever separator its writer used.
pub fn base_name(path: &[u8]) -> &[u8] {
    let start = path.iter().rposition(|b| matches!(b, b'\\' | b'/' | b':')).map_or(0, |i| i + 1);
    &path[start..]
}

impl TextureResolver for BesideInput {
    fn find(&self, path: &[u8]) -> Option<Image> {
        let wanted = base_name(path);
        if wanted.is_empty() {
            return None;
        }
        let found = self.files.iter().find(|candidate| {
            candidate
                .file_name()
                .map(|n| n.as_encoded_bytes().eq_ignore_ascii_case(wanted))
                .unwrap_or(false)
        })?;
        let bytes = std::fs::read(found).ok()?;
        Some(Image { name: found.display().to_string(), bytes })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base_name_strips_windows_and_unix_folders() {
        assert_eq!(base_name(b"D:\\WINXPP Program Files\\tex\\Dwarf.JPG"), b"Dwarf.JPG");
        assert_eq!(base_name(b"textures/axe.jpg"), b"axe.jpg");
        assert_eq!(base_name(b"C:axe.jpg"), b"axe.jpg");
        assert_eq!(base_name(b"plain.png"), b"plain.png");
    }

    #[test]
    fn finds_images_in_a_subfolder_ignoring_case() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("textures")).unwrap();
        std::fs::write(dir.path().join("textures").join("dwarf.jpg"), b"jpeg").unwrap();
        let resolver = BesideInput::new(dir.path());
        let image = resolver.find(b"D:\\models\\DWARF.JPG").expect("found");
        assert_eq!(image.bytes, b"jpeg");
        assert!(resolver.find(b"missing.jpg").is_none());
    }
}
