//! In-process compile time of each library effect, whole and split into its phases:
//! parse (effect RON + both GLSL stages with the preprocessor), legalize (analyze, plan,
//! rewrite, print), naga (naga's GLSL frontend), validate (naga's validator), emit (WGSL with
//! its re-parse and re-validation, SPIR-V, the bundle).
//!
//! `cargo bench -p effectc-compiler --bench compile` (criterion; results in target/criterion).

#![allow(clippy::panic, clippy::unwrap_used, clippy::expect_used)] // a benchmark, not library code

use std::collections::BTreeSet;
use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use effectc_compiler::diag::Sources;
use effectc_compiler::effect::{self, Effect, Locator, StageSource};
use effectc_compiler::glsl::{analyze, parse, rewrite};
use effectc_compiler::{Options, ReadBack, Stage, Targets, backend, compile_effect, plan};

fn effects() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../effects");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|e| e == "ron"));
    v.sort();
    v
}

struct Loaded {
    effect: Effect,
    locator: Locator,
    dir: PathBuf,
}

fn load(path: &Path) -> Loaded {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let mut sources = Sources::new();
    let file = sources.add("e", text.clone());
    let effect = effect::parse(&text, file).unwrap_or_else(|_| panic!("{} parses", path.display()));
    Loaded {
        locator: Locator::new(&text, file),
        effect,
        dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
    }
}

fn stage_file(l: &Loaded, stage: Stage) -> PathBuf {
    let src = match stage {
        Stage::Vertex => &l.effect.vertex,
        Stage::Fragment => &l.effect.fragment,
    };
    match src {
        StageSource::File(f) => l.dir.join(f),
        _ => panic!("the library uses files"),
    }
}

fn parse_stages(l: &Loaded, sources: &mut Sources) -> Vec<(Stage, parse::Parsed)> {
    [Stage::Vertex, Stage::Fragment]
        .into_iter()
        .map(|s| {
            let p = stage_file(l, s);
            (
                s,
                parse::parse(parse::Input::File(&p), &[], sources, None)
                    .unwrap_or_else(|_| panic!("parses")),
            )
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    for path in effects() {
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let l = load(&path);
        let mut group = c.benchmark_group(name.clone());

        group.bench_function("total", |b| {
            b.iter(|| black_box(compile_effect(&path, &Options::default()).is_ok()))
        });
        group.bench_function("parse", |b| {
            b.iter(|| {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                let e = effect::parse(&text, 0).is_ok();
                let mut sources = Sources::new();
                black_box((e, parse_stages(&l, &mut sources).len()))
            })
        });
        group.bench_function("legalize", |b| {
            b.iter_batched(
                || {
                    let mut sources = Sources::new();
                    parse_stages(&l, &mut sources)
                },
                |stages| {
                    let infos: Vec<analyze::StageInfo> = stages
                        .iter()
                        .filter_map(|(s, p)| analyze::analyze(p, *s).ok())
                        .collect();
                    let refs: Vec<&analyze::StageInfo> = infos.iter().collect();
                    let mut diags = Vec::new();
                    let plan = plan::link(
                        Some((&l.effect, &l.locator)),
                        &refs,
                        &BTreeSet::new(),
                        &mut diags,
                    );
                    for ((_, p), info) in stages.into_iter().zip(&infos) {
                        black_box(rewrite::rewrite(p, info, &plan).is_ok());
                    }
                },
                BatchSize::SmallInput,
            )
        });

        // The legalized text of each stage, for the naga phases.
        let out = compile_effect(&path, &Options::default()).unwrap_or_else(|_| panic!("compiles"));
        let legalized = out.legalized.clone();
        group.bench_function("naga", |b| {
            b.iter(|| {
                for (stage, text) in &legalized {
                    let mut fe = naga::front::glsl::Frontend::default();
                    black_box(
                        fe.parse(&naga::front::glsl::Options::from(stage.naga()), text)
                            .is_ok(),
                    );
                }
            })
        });
        let modules: Vec<(Stage, naga::Module)> = legalized
            .iter()
            .filter_map(|(s, t)| {
                naga::front::glsl::Frontend::default()
                    .parse(&naga::front::glsl::Options::from(s.naga()), t)
                    .ok()
                    .map(|m| (*s, m))
            })
            .collect();
        group.bench_function("validate", |b| {
            b.iter(|| {
                for (_, m) in &modules {
                    black_box(backend::validate(m, None, 0).is_ok());
                }
            })
        });
        group.bench_function("emit", |b| {
            b.iter_batched(
                || {
                    modules
                        .iter()
                        .filter_map(|(s, m)| {
                            backend::validate(m, None, 0)
                                .ok()
                                .map(|i| (*s, m.clone(), i))
                        })
                        .collect::<Vec<_>>()
                },
                |mods| {
                    for (s, m, i) in mods {
                        black_box(
                            backend::emit(m, i, s, Targets::default(), ReadBack::Always).is_ok(),
                        );
                    }
                    black_box(out.bundle.to_ron().map(|t| t.len()).ok());
                },
                BatchSize::SmallInput,
            )
        });
        group.finish();
    }
}

/// A fragment shader of `n` blocks, each a divergent branch, a loop and a helper call around
/// texture samples: what the uniformity analysis walks, growing linearly with `n`.
fn uniformity_module(n: usize) -> naga::Module {
    let mut body = String::new();
    for i in 0..n {
        body.push_str(&format!(
            "    if (uv.x > {k}) {{ c += texture(sampler2D(t, s), uv * {k}); }}\n    for (int j = 0; j < 4; j++) {{ c += f(uv.y + float(j)); }}\n",
            k = 0.01 * i as f32
        ));
    }
    let text = format!(
        "#version 450\nlayout(location = 0) in vec2 uv;\nlayout(location = 0) out vec4 o;\nlayout(set = 1, binding = 0) uniform texture2D t;\nlayout(set = 1, binding = 1) uniform sampler s;\nvec4 f(float v) {{ if (v > 0.5) {{ return texture(sampler2D(t, s), vec2(v)); }} return vec4(0.0); }}\nvoid main() {{\n    vec4 c = vec4(0.0);\n{body}    o = c;\n}}\n"
    );
    naga::front::glsl::Frontend::default()
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Fragment),
            &text,
        )
        .unwrap()
}

/// The uniformity analysis over modules of 50 to 800 blocks: the time per block should stay
/// flat (linear in the IR's size).
fn uniformity(c: &mut Criterion) {
    let mut group = c.benchmark_group("uniformity");
    for n in [50, 100, 200, 400, 800] {
        let module = uniformity_module(n);
        let statements: usize = module
            .entry_points
            .iter()
            .map(|e| e.function.expressions.len())
            .sum::<usize>()
            + module
                .functions
                .iter()
                .map(|(_, f)| f.expressions.len())
                .sum::<usize>();
        group.throughput(criterion::Throughput::Elements(statements as u64));
        group.bench_function(format!("{n}_blocks"), |b| {
            b.iter(|| black_box(effectc_compiler::uniformity::analyze(&module).len()))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench, uniformity
}
criterion_main!(benches);
