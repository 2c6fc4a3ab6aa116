//! The effect file parser (RON with spans and duplicate-key detection): any bytes give an
//! effect or a diagnostic, never a panic or a hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let mut sources = effectc_compiler::Sources::new();
    let file = sources.add("effect.ron", text.to_string());
    if let Ok(effect) = effectc_compiler::effect::parse(text, file) {
        let _ = effectc_compiler::effect::Locator::new(text, file);
        std::hint::black_box(effect);
    }
});
