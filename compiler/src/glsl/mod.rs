//! Classic OpenGL GLSL in, naga-ready GLSL 450 out: [`parse`] (preprocessor + glsl-lang),
//! [`compat`] (the compatibility profile's built-ins as ordinary declarations), [`analyze`] (what
//! the stage declares), [`rewrite`] (the legalizer's rules) and [`show`] (printing with a line
//! map back to the user's source).

pub mod analyze;
pub mod compat;
pub mod layout;
pub mod parse;
pub mod rewrite;
pub mod show;
