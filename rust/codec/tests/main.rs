//! The integration tests, one file per subject, built as one binary: a binary per file cost a
//! cold `npm test` a link and a copy of the dependencies' generic code each.
mod common;
mod ascii_corpus;
mod ascii_errors;
mod ascii_fixtures;
mod ascii_mutation;
mod ascii_salvage;
mod ascii_threaded;
mod batched_lists;
mod binary_corpus;
mod binary_errors;
mod binary_fixtures;
mod binary_mutation;
mod binary_proptest;
mod crossing;
mod deferred_layout;
mod error_causes;
mod extras_kept;
mod progress;
mod registry_versions;
mod regressions;
mod roundtrip_corpus;
mod roundtrip_props;
mod salvage_every_type;
mod salvage_mesh_and_scene;
mod tree_thumbnail;
mod warnings_folded;
