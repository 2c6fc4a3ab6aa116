//! Every library effect in another language gives what its GLSL original gives: the WGSL twins
//! in `effects/wgsl/` (written by hand) compile to the same bundle, modulo the sources' hash,
//! the entry points' names and the clip-space depth convention, and render the same frames in
//! every demo scene that uses them.

use std::path::{Path, PathBuf};

use effectc_compiler::{Bundle, Options, compile_effect};
use effectc_runtime::{Scene, scene};

use crate::common::at_root;
use crate::render::{flip_frames, gpu};

/// The WGSL twins, by effect name.
fn wgsl_twins() -> Vec<String> {
    let dir = at_root().join("effects/wgsl");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("effects/wgsl")
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let n = e.file_name().to_string_lossy().into_owned();
            n.strip_suffix(".ron").map(str::to_string)
        })
        .collect();
    names.sort();
    names
}

fn bundle(path: &Path, features: &[&str]) -> Bundle {
    let options = Options {
        features: features.iter().map(|f| f.to_string()).collect(),
        ..Options::default()
    };
    match compile_effect(path, &options) {
        Ok(out) => {
            assert!(
                out.warnings.is_empty(),
                "{}: warnings {:?}",
                path.display(),
                out.warnings
                    .iter()
                    .map(|d| format!("{} {}", d.code, d.message))
                    .collect::<Vec<_>>()
            );
            out.bundle
        }
        Err(f) => panic!(
            "{}: {}",
            path.display(),
            f.sources.render(&f.diagnostics, false)
        ),
    }
}

/// The bundle with what may differ between languages made equal: the hash of the sources, the
/// entry points' names and the clip-space depth convention (GL's for a GLSL vertex stage,
/// WebGPU's for WGSL).
fn comparable(mut b: Bundle, like: &Bundle) -> String {
    b.content_hash.clear();
    for s in &mut b.shaders {
        s.entry_point.clear();
    }
    b.clip_depth = like.clip_depth;
    b.to_ron()
}

#[test]
fn wgsl_twins_give_the_glsl_bundles() {
    let root = at_root();
    let twins = wgsl_twins();
    assert!(
        twins.len() >= 12,
        "a twin for every library effect: {twins:?}"
    );
    for name in twins {
        let glsl_path = root.join(format!("effects/{name}.ron"));
        let wgsl_path = root.join(format!("effects/wgsl/{name}.ron"));
        let effect = effectc_compiler::effect::parse(
            &std::fs::read_to_string(&glsl_path).expect("effect"),
            0,
        )
        .expect("the GLSL effect parses");
        // Every variant: none, and each feature alone.
        let mut variants: Vec<Vec<&str>> = vec![Vec::new()];
        variants.extend(effect.features.keys().map(|f| vec![f.as_str()]));
        for features in variants {
            let mut g = bundle(&glsl_path, &features);
            let mut w = bundle(&wgsl_path, &features);
            if !features.is_empty() {
                // A uniform a feature removes leaves the GLSL block (its `#ifdef` drops the
                // declaration) but not the WGSL struct, whose layout is fixed: the blocks agree
                // on what the variant's uniforms are, not on their offsets.
                let members = |b: &Bundle| -> Vec<String> {
                    let block = b.uniform_block.as_ref();
                    let mut v: Vec<String> = block
                        .into_iter()
                        .flat_map(|u| &u.members)
                        .filter(|m| {
                            effect.uniforms.get(&m.name).is_none_or(|d| {
                                effectc_compiler::effect::feature_active(
                                    &d.feature,
                                    &features.iter().map(|f| f.to_string()).collect(),
                                )
                            })
                        })
                        .map(|m| format!("{} {} {:?} {:?}", m.name, m.ty, m.semantic, m.default))
                        .collect();
                    v.sort();
                    v
                };
                assert_eq!(members(&g), members(&w), "{name} {features:?}: uniforms");
                g.uniform_block = None;
                w.uniform_block = None;
            }
            let (gt, wt) = (comparable(g.clone(), &g), comparable(w, &g));
            assert!(
                gt == wt,
                "{name} {features:?}: the WGSL twin's bundle differs:\n{}",
                first_difference(&gt, &wt)
            );
        }
    }
}

fn first_difference(a: &str, b: &str) -> String {
    for (i, (x, y)) in a.lines().zip(b.lines()).enumerate() {
        if x != y {
            return format!("line {}: GLSL `{x}`, WGSL `{y}`", i + 1);
        }
    }
    format!(
        "lengths {} and {} lines",
        a.lines().count(),
        b.lines().count()
    )
}

/// A demo scene with each effect that has a twin replaced by it.
fn with_twins(scene: &Path, twins: &[String]) -> Option<scene::SceneFile> {
    let mut file = scene::SceneFile::read(scene).expect("scene");
    let mut replaced = false;
    let mut swap = |effect: &mut String| {
        let name = Path::new(effect.as_str())
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if effect.starts_with("../") && twins.contains(&name) {
            *effect = format!("../wgsl/{name}.ron");
            replaced = true;
        }
    };
    for o in &mut file.objects {
        swap(&mut o.effect);
    }
    if let Some(sky) = &mut file.skybox {
        swap(&mut sky.effect);
    }
    replaced.then_some(file)
}

#[test]
fn wgsl_twins_render_the_glsl_frames() {
    let Some(gpu) = gpu() else { return };
    let root = at_root();
    let twins = wgsl_twins();
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(root.join("effects/scenes"))
        .expect("scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    scenes.sort();
    let mut compared = 0;
    for path in scenes {
        let Some(twinned) = with_twins(&path, &twins) else {
            continue;
        };
        let options = scene::Options::default();
        let glsl = Scene::load(gpu, &path, &options)
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let wgsl = Scene::from_file(gpu, twinned, &path, &options)
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{} with WGSL twins: {e}", path.display()));
        let (mean, p99) = flip_frames(&glsl, &wgsl);
        // The same math in the same order: the frames agree to rounding (measured on lavapipe:
        // see the README's test list).
        assert!(
            mean <= TWIN_FLIP_MEAN && p99 <= TWIN_FLIP_P99,
            "{}: the WGSL twins' frame differs from the GLSL one: FLIP mean {mean}, p99 {p99}",
            path.display()
        );
        compared += 1;
    }
    assert!(compared >= 12, "scenes compared: {compared}");
}

/// FLIP bounds between a GLSL effect's frame and its twin's.
const TWIN_FLIP_MEAN: f32 = 0.002;
const TWIN_FLIP_P99: f32 = 0.05;
