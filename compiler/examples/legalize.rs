//! Prints the legalized GLSL of a shader or effect (a debugging aid): `cargo run --example legalize -- FILE`.
fn main() {
    let Some(path) = std::env::args().nth(1) else {
        return;
    };
    let p = std::path::Path::new(&path);
    let opts = effectc_compiler::Options::default();
    let r = if path.ends_with(".ron") {
        effectc_compiler::compile_effect(p, &opts)
    } else {
        effectc_compiler::compile_shader(p, None, &opts)
    };
    match r {
        Ok(o) => {
            for (s, t) in o.legalized {
                println!("// ---- {s:?}\n{t}");
            }
        }
        Err(f) => {
            eprint!("{}", f.sources.render(&f.diagnostics, false));
            for i in 0..8 {
                let n = f.sources.name(i);
                if n.contains("legalized") {
                    println!("{}", f.sources.text(i));
                }
            }
        }
    }
}
