//! The integration tests, one file per subject, built as one binary: a binary per file cost a
//! cold `npm test` a link and a copy of the dependencies' generic code each.
mod common;
mod address_space;
mod batch;
mod convert;
mod hostile;
mod info;
mod interop;
mod salvage;
mod stdio;
mod usage;
mod validate;
