use effectc_compiler::{Options, compile_shader};
fn main() {
    let p = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or("bench/vulkan.frag".into()),
    );
    let mut o = Options::default();
    o.targets.spirv = false;
    let mut ts = vec![];
    for _ in 0..300 {
        let s = std::time::Instant::now();
        let r = compile_shader(&p, None, &o);
        ts.push(s.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(r).ok();
    }
    ts.sort_by(f64::total_cmp);
    println!("median {:.3} ms", ts[150]);
}
