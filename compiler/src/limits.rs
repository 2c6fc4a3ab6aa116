//! Limits that keep hostile or broken input from exhausting time or memory. Each error that one
//! of them triggers names the limit.

/// Largest shader source file, in bytes.
pub const MAX_SOURCE_BYTES: usize = 1 << 20;
/// Largest effect file, in bytes.
pub const MAX_EFFECT_BYTES: usize = 256 << 10;
/// Tokens after preprocessing (macro bombs stop here).
pub const MAX_TOKENS: usize = 500_000;
/// `#include` expansions per stage (include cycles stop here).
pub const MAX_INCLUDES: usize = 32;
/// Bracket nesting depth.
pub const MAX_NESTING: usize = 256;
/// Operators in one statement: `a + a + ... + a` nests as deeply as brackets do, without any.
pub const MAX_STATEMENT_OPERATORS: usize = 2048;
/// Texture units a stage may use: WebGPU's maxSampledTexturesPerShaderStage.
pub const MAX_UNITS: u32 = 16;
/// Loose uniforms in an effect's shared block (an array or a struct counts as one). GL drivers
/// give a stage about 1024 uniform vectors; effectc refuses more names than that, before the
/// block is laid out.
pub const MAX_UNIFORMS: usize = 1024;
/// Stack for the compiling thread: deeply nested expressions recurse in parsers.
#[cfg(not(target_family = "wasm"))]
pub const STACK_BYTES: usize = 256 << 20;
/// In wasm the stack is taken from the heap, which never shrinks: 256 MiB there would be the
/// page's memory for good, and its first compile would wait for it. wasm keeps only the locals
/// whose address is taken on this stack (the engine keeps the rest), so far less goes as far.
#[cfg(target_family = "wasm")]
pub const STACK_BYTES: usize = 32 << 20;
/// Size of the uniform block: WebGPU's default maxUniformBufferBindingSize.
pub const MAX_UNIFORM_BYTES: u32 = 65536;
