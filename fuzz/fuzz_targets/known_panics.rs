//! Panics already found, reported and caught by effectc (E0901), which must not stop the
//! fuzzer from looking for new ones. Any other panic aborts, as libFuzzer expects.

/// glsl-lang-pp 0.8.1 `processor/fs.rs:425` unwraps `None` on some unterminated inputs
/// (tests/bad/fuzz_preprocessor_panic).
const KNOWN: &[(&str, u32)] = &[("glsl-lang-pp-0.8.1/src/processor/fs.rs", 425)];

pub fn install() {
    std::panic::set_hook(Box::new(|info| {
        let known = info
            .location()
            .is_some_and(|l| KNOWN.iter().any(|(f, line)| l.file().ends_with(f) && l.line() == *line));
        if !known {
            eprintln!("{info}");
            std::process::abort();
        }
    }));
}
