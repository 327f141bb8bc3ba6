//! Why a model cannot become glTF: the converter's own causes, and the codec's error where the
//! cause is in the file (a thumbnail that does not decode).

use cobweb_codec::Place;

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Error {
    /// The codec refused part of the file the conversion needed.
    Codec(cobweb_codec::Error),
    /// The GLB would be `bytes` long; its length field holds at most `max`.
    TooLarge { bytes: u64, max: u64 },
    /// `what` (the glTF JSON, the thumbnail PNG) could not be encoded, for `reason`.
    Encoding { what: &'static str, reason: String },
    /// The thumbnail's pixel count does not match its width and height.
    BadThumbnail { width: u32, height: u32, bytes: usize },
}

impl Error {
    pub fn encoding(what: &'static str, reason: impl std::fmt::Display) -> Error {
        Error::Encoding { what, reason: reason.to_string() }
    }

    /// The stable code: the codec's for its errors, `cannot-write` for the converter's own (as
    /// before this type existed: the UI and scripts branch on it).
    pub fn code(&self) -> &'static str {
        match self {
            Error::Codec(e) => e.code(),
            _ => "cannot-write",
        }
    }

    /// Where in the file, for the codec's errors; the converter's own are about the whole model.
    pub fn place(&self) -> Place {
        match self {
            Error::Codec(e) => e.place,
            _ => Place::default(),
        }
    }
}

impl From<cobweb_codec::Error> for Error {
    fn from(e: cobweb_codec::Error) -> Error {
        Error::Codec(e)
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Codec(e) => write!(f, "{e}"),
            Error::TooLarge { bytes, .. } => write!(f, "the GLB would be {bytes} bytes, more than GLB's 4 GiB limit"),
            Error::Encoding { what, reason } => write!(f, "{what}: {reason}"),
            Error::BadThumbnail { .. } => f.write_str("the thumbnail's pixel count does not match its size"),
        }
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Codec(e) => Some(e),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converter_errors_keep_the_code_and_sentence_they_had_as_codec_errors() {
        let e = Error::TooLarge { bytes: 5_000_000_000, max: u32::MAX.into() };
        assert_eq!((e.code(), e.to_string()), ("cannot-write", "the GLB would be 5000000000 bytes, more than GLB's 4 GiB limit".to_string()));
        assert_eq!(e.place(), Place::default());
        let codec = cobweb_codec::Error::new(cobweb_codec::ErrorKind::BadBody, Place { offset: 9, ..Place::default() }, "bad");
        let e = Error::from(codec.clone());
        assert_eq!((e.code(), e.place(), e.to_string()), ("bad-body", codec.place, codec.to_string()));
    }
}
