//! In-process compile time of one shader to WGSL (no SPIR-V), the median of 300 calls of
//! `compile_shader`: the work of one `effectc compile --target wgsl` without the process around
//! it, for profiling (`perf record` of this binary gave the shares in the README's Benchmarks).
//!
//! `cargo run --release -p effectc-compiler --example shader_times -- [SHADER]` (default
//! `bench/vulkan.frag`, the shader `bench/vs-naga.py` times against the naga CLI).

use std::path::PathBuf;
use std::time::Instant;

use effectc_compiler::{Options, compile_shader};

const CALLS: usize = 300;

fn main() {
    let path = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "bench/vulkan.frag".into()),
    );
    let mut options = Options::default();
    options.targets.spirv = false;
    let mut times: Vec<f64> = (0..CALLS)
        .map(|_| {
            let start = Instant::now();
            let out = compile_shader(&path, None, &options);
            let t = start.elapsed().as_secs_f64() * 1e3;
            std::hint::black_box(out).ok();
            t
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!("{} median {:.3} ms", path.display(), times[CALLS / 2]);
}
