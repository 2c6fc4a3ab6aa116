//! effectc's integration tests, in one binary so linking stays cheap.
//!
//! Snapshots (insta) fail when an output changes; accept intended changes with
//! `INSTA_UPDATE=always cargo test` (or `cargo insta review`) and commit the `.snap` files.

mod acceptance;
mod accuracy;
mod architecture;
mod bad;
mod browser;
mod buildrs;
mod cache;
mod cli;
mod common;
mod confine;
mod effects;
mod ewa;
mod hostile;
mod legalizer;
mod oracle;
mod oracle_corpus;
mod packing;
mod passes;
mod playground;
mod ports;
mod property;
mod render;
mod runtime;
mod spirv;
mod stability;
mod twins;
mod uniformity;
mod web;
