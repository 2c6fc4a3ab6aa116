//! In-process compile time of every effect in a folder: for each, the median of N calls of
//! `compile_effect` (after one warm-up call), in milliseconds, one line per effect.
//!
//! `cargo run --release -p effectc-compiler --example compile_times -- effects 200`; used by
//! `bench/compile-ab.py` to compare two builds interleaved.

use std::path::PathBuf;
use std::time::Instant;

use effectc_compiler::{Options, compile_effect};

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "effects".into()));
    let reps: usize = args.next().and_then(|n| n.parse().ok()).unwrap_or(100);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    paths.retain(|p| p.extension().is_some_and(|e| e == "ron"));
    paths.sort();
    let options = Options::default();
    for path in paths {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if compile_effect(&path, &options).is_err() {
            println!("{name} failed");
            continue;
        }
        let mut times: Vec<f64> = (0..reps)
            .map(|_| {
                let start = Instant::now();
                let out = compile_effect(&path, &options);
                let t = start.elapsed().as_secs_f64() * 1e3;
                std::hint::black_box(out).ok();
                t
            })
            .collect();
        times.sort_by(f64::total_cmp);
        println!("{name} {:.4}", times[times.len() / 2]);
    }
}
