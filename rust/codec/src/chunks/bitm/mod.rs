//! `BitM` V0.01, the file's thumbnail: its model, both flavours' readers and writers (`ascii`,
//! `binary`), and what its bytes mean as pixels (`image`, public as `cobweb_codec::thumbnail`).

pub(crate) mod ascii;
pub(crate) mod binary;
pub mod image;

use crate::model::serde_text;

/// `BitM` V0.01: the file's thumbnail (a zlib-compressed BITMAPINFOHEADER image).
#[derive(serde::Serialize, Clone, Debug, PartialEq)]
pub struct Thumbnail {
    /// The BITMAPINFOHEADER bytes (usually 40).
    #[serde(serialize_with = "serde_text::hex")]
    pub header: Vec<u8>,
    /// Size of the unpacked pixel buffer as declared.
    pub raw_size: u32,
    /// The zlib stream, kept as written so it round-trips byte for byte.
    #[serde(serialize_with = "serde_text::byte_count")]
    pub zipped: Vec<u8>,
}
