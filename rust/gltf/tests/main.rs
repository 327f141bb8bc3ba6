//! The integration tests, one file per subject, built as one binary: a binary per file cost a
//! cold `npm test` a link and a copy of the dependencies' generic code each.
mod common;
mod corpus;
mod fidelity;
mod fixtures;
mod glb_pieces;
