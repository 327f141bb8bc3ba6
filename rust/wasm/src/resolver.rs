//! Textures for the viewer: the images the user dropped together with the model.

use cobweb_gltf::{Image, TextureResolver};

pub struct DroppedImages<'a>(pub &'a [Image]);

impl TextureResolver for DroppedImages<'_> {
    fn find(&self, path: &[u8]) -> Option<Image> {
        // trueSpace stores full (often Windows) paths; the user drops bare files.
        let text = String::from_utf8_lossy(path);
        let base = text.rsplit(['/', '\\', ':']).next().unwrap_or(&text).to_lowercase();
        self.0.iter().find(|img| img.name.to_lowercase() == base).cloned()
    }
}
