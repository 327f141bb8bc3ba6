//! The integration tests, one file per subject, built as one binary: a binary per file cost a
//! cold `npm test` a link and a copy of the dependencies' generic code each.
mod common;
mod cob_in;
mod fixtures;
mod obj_stl_out;
mod round_trip;
