//! The ascii flavour: reader and writer. (Being written.)

use crate::{Decoded, Error, ErrorKind, File, Place, Written};

pub fn read(_bytes: &[u8]) -> Result<Decoded, Error> {
    Err(Error::new(ErrorKind::Unsupported, Place::default(), "the ascii reader is not written yet"))
}

pub fn write(_file: &File) -> Result<Written, Error> {
    Err(Error::new(ErrorKind::CannotWrite, Place::default(), "the ascii writer is not written yet"))
}
