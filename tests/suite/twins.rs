//! Every library effect in another language gives what its GLSL original gives: the WGSL twins
//! in `effects/wgsl/` (written by hand) and the SPIR-V twins (compiled here from the GLSL by
//! glslangValidator) compile to the same bundle, modulo the sources' hash, the entry points'
//! names and the clip-space depth convention, and render the same frames in every demo scene
//! that uses them.

use std::path::{Path, PathBuf};

use effectc_compiler::{Bundle, Options, compile_effect};
use effectc_runtime::{Scene, scene};

use crate::common::at_root;
use crate::render::{flip_frames, gpu};

/// The WGSL twins' effect files.
pub fn wgsl_twin_paths() -> Vec<PathBuf> {
    let dir = at_root().join("effects/wgsl");
    wgsl_twins()
        .into_iter()
        .map(|n| dir.join(format!("{n}.ron")))
        .collect()
}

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
    b.to_ron().expect("RON")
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
        let effect = glsl_effect(&glsl_path);
        for features in variants(&effect) {
            let mut g = bundle(&glsl_path, &features);
            let mut w = bundle(&wgsl_path, &features);
            agree_on_uniforms(&effect, &features, &mut g, &mut w, &name);
            let (gt, wt) = (comparable(g.clone(), &g), comparable(w, &g));
            assert!(
                gt == wt,
                "{name} {features:?}: the WGSL twin's bundle differs:\n{}",
                first_difference(&gt, &wt)
            );
        }
    }
}

/// Where the variant leaves out a uniform of a feature, the GLSL block loses it (its `#ifdef`
/// drops the declaration) but the WGSL struct, whose layout is fixed, does not: the blocks then
/// agree on what the variant's uniforms are, not on their offsets. Checks that, and takes the
/// blocks out of the bundles compared after.
fn agree_on_uniforms(
    effect: &effectc_compiler::effect::Effect,
    features: &[&str],
    g: &mut Bundle,
    w: &mut Bundle,
    name: &str,
) {
    let enabled = features.iter().map(|f| f.to_string()).collect();
    let active = |d: &effectc_compiler::effect::UniformDecl| {
        effectc_compiler::effect::feature_active(&d.feature, &enabled)
    };
    if effect.uniforms.values().all(active) {
        return;
    }
    let members = |b: &Bundle| -> Vec<String> {
        let mut v: Vec<String> = b
            .uniform_block
            .iter()
            .flat_map(|u| &u.members)
            .filter(|m| effect.uniforms.get(&m.name).is_none_or(active))
            .map(|m| format!("{} {} {:?} {:?}", m.name, m.ty, m.semantic, m.default))
            .collect();
        v.sort();
        v
    };
    assert_eq!(members(g), members(w), "{name} {features:?}: uniforms");
    g.uniform_block = None;
    w.uniform_block = None;
}

/// A library effect file, parsed.
fn glsl_effect(path: &Path) -> effectc_compiler::effect::Effect {
    effectc_compiler::effect::parse(&std::fs::read_to_string(path).expect("effect"), 0)
        .expect("the GLSL effect parses")
}

/// Every variant of an effect: none, and each feature alone.
fn variants(effect: &effectc_compiler::effect::Effect) -> Vec<Vec<&str>> {
    let mut all: Vec<Vec<&str>> = vec![Vec::new()];
    all.extend(effect.features.keys().map(|f| vec![f.as_str()]));
    all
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

/// A demo scene with each effect that has a twin replaced by it (`twin`: effect name → path).
fn with_twins(
    scene: &Path,
    twins: &[String],
    twin: &impl Fn(&str) -> String,
) -> Option<scene::SceneFile> {
    let mut file = scene::SceneFile::read(scene).expect("scene");
    let mut replaced = false;
    let mut swap = |effect: &mut String| {
        let name = Path::new(effect.as_str())
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        if effect.starts_with("../") && twins.contains(&name) {
            *effect = twin(&name);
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
    at_root();
    let compared = compare_frames(
        gpu,
        &wgsl_twins(),
        |n| format!("../wgsl/{n}.ron"),
        "the WGSL twins",
    );
    assert!(compared >= 12, "scenes compared: {compared}");
}

/// Renders every demo scene that uses one of `twins` with the GLSL effects and again with the
/// twins (`twin`: effect name → its path, relative to the scene or absolute), and checks that the
/// frames agree; returns how many scenes it compared. The same math in the same order: the
/// frames agree to rounding (measured on lavapipe: see the README's test list).
fn compare_frames(
    gpu: &effectc_runtime::Gpu,
    twins: &[String],
    twin: impl Fn(&str) -> String,
    what: &str,
) -> usize {
    let options = scene::Options {
        allow_outside: true,
        ..Default::default()
    };
    let mut compared = 0;
    for path in demo_scenes() {
        let Some(twinned) = with_twins(&path, twins, &twin) else {
            continue;
        };
        let glsl = Scene::load(gpu, &path, &options)
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let other = Scene::from_file(gpu, twinned, &path, &options)
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{} with {what}: {e}", path.display()));
        let (mean, p99) = flip_frames(&glsl, &other);
        assert!(
            mean <= TWIN_FLIP_MEAN && p99 <= TWIN_FLIP_P99,
            "{}: the frame with {what} differs from the GLSL one: FLIP mean {mean}, p99 {p99}",
            path.display()
        );
        compared += 1;
    }
    compared
}

/// FLIP bounds between a GLSL effect's frame and its twin's.
const TWIN_FLIP_MEAN: f32 = 0.002;
const TWIN_FLIP_P99: f32 = 0.05;

/// Compiles the GLSL stages of library effect `name` to SPIR-V with glslangValidator, linked as
/// one program (`-l`: the loose uniforms of both stages form one default uniform block, laid
/// out alike in both, as a GL program has them; `-R` lets them into it; `--amb`/`--aml` number
/// bindings and locations), and writes `dir/NAME.ron`, the effect with those SPIR-V stages.
/// Returns the effect's path.
fn spirv_twin(dir: &Path, name: &str, features: &[&str]) -> PathBuf {
    let root = at_root();
    let mut cmd = std::process::Command::new("glslangValidator");
    cmd.current_dir(dir)
        .args(["-V", "-R", "--amb", "--aml", "-l"]);
    for f in features {
        cmd.arg(format!("-D{f}=1"));
    }
    for stage in ["vert", "frag"] {
        cmd.arg(root.join(format!("effects/{name}.{stage}")));
    }
    let run = cmd
        .output()
        .expect("glslangValidator runs (apt-get install glslang-tools)");
    assert!(
        run.status.success(),
        "glslangValidator {name}: {}",
        String::from_utf8_lossy(&run.stdout)
    );
    // With -l, glslangValidator writes vert.spv and frag.spv.
    for stage in ["vert", "frag"] {
        std::fs::rename(
            dir.join(format!("{stage}.spv")),
            dir.join(format!("{name}.{stage}.spv")),
        )
        .expect("glslangValidator wrote the stage");
    }
    let effect = std::fs::read_to_string(root.join(format!("effects/{name}.ron")))
        .expect("effect")
        .replace(
            &format!("File(\"{name}.vert\")"),
            &format!("Spirv(\"{name}.vert.spv\")"),
        )
        .replace(
            &format!("File(\"{name}.frag\")"),
            &format!("Spirv(\"{name}.frag.spv\")"),
        );
    let path = dir.join(format!("{name}.ron"));
    std::fs::write(&path, effect).expect("write the twin");
    path
}

#[test]
fn spirv_twins_give_the_glsl_bundles() {
    let root = at_root();
    let scratch = tempfile::tempdir().expect("scratch");
    let twins = wgsl_twins();
    for name in &twins {
        let glsl_path = root.join(format!("effects/{name}.ron"));
        let effect = glsl_effect(&glsl_path);
        for features in variants(&effect) {
            // A SPIR-V module is one variant: each is compiled from the GLSL with its defines.
            let dir = scratch
                .path()
                .join(format!("{name}-{}", features.join("-")));
            std::fs::create_dir_all(&dir).expect("dir");
            let spirv_path = spirv_twin(&dir, name, &features);
            let g = bundle(&glsl_path, &features);
            let s = bundle(&spirv_path, &features);
            let (gt, st) = (comparable(g.clone(), &g), comparable(s, &g));
            assert!(
                gt == st,
                "{name} {features:?}: the SPIR-V twin's bundle differs:\n{}",
                first_difference(&gt, &st)
            );
        }
    }
}

#[test]
fn spirv_twins_render_the_glsl_frames() {
    let Some(gpu) = gpu() else { return };
    at_root();
    let scratch = tempfile::tempdir().expect("scratch");
    // The default variant of each effect; a scene that selects a feature's variant (the gloss
    // map scene) would need another module, and is left to the WGSL twins.
    let twins: Vec<String> = wgsl_twins()
        .into_iter()
        .filter(|n| n != "gloss_map")
        .collect();
    for name in &twins {
        spirv_twin(scratch.path(), name, &[]);
    }
    let dir = scratch.path().to_path_buf();
    let compared = compare_frames(
        gpu,
        &twins,
        |n| dir.join(format!("{n}.ron")).display().to_string(),
        "the SPIR-V twins",
    );
    assert!(compared >= 10, "scenes compared: {compared}");
}

/// Every demo scene file.
fn demo_scenes() -> Vec<PathBuf> {
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(at_root().join("effects/scenes"))
        .expect("scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .collect();
    scenes.sort();
    scenes
}

/// The HLSL versions of the skybox, texture and cube-map effects (`effects/hlsl/`), compiled to
/// SPIR-V by glslangValidator's HLSL frontend with `effects/hlsl/build.sh`, give the GLSL
/// effects' bundles and frames.
#[test]
fn hlsl_effects_give_the_glsl_bundles_and_frames() {
    let root = at_root();
    let scratch = tempfile::tempdir().expect("scratch");
    let run = std::process::Command::new("bash")
        .arg(root.join("effects/hlsl/build.sh"))
        .env("OUT", scratch.path())
        .output()
        .expect("bash runs");
    assert!(
        run.status.success(),
        "effects/hlsl/build.sh: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut hlsl: Vec<String> = Vec::new();
    for entry in std::fs::read_dir(root.join("effects/hlsl")).expect("effects/hlsl") {
        let path = entry.expect("entry").path();
        let Some(name) = path
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".ron"))
        else {
            continue;
        };
        std::fs::copy(&path, scratch.path().join(format!("{name}.ron"))).expect("copy");
        hlsl.push(name.to_string());
    }
    hlsl.sort();
    assert!(
        ["cube_envmap", "skybox", "texture"]
            .iter()
            .all(|n| hlsl.contains(&n.to_string())),
        "the HLSL effects: {hlsl:?}"
    );
    for name in &hlsl {
        let g = bundle(&root.join(format!("effects/{name}.ron")), &[]);
        let h = bundle(&scratch.path().join(format!("{name}.ron")), &[]);
        let (gt, ht) = (comparable(g.clone(), &g), comparable(h, &g));
        assert!(
            gt == ht,
            "{name}: the HLSL effect's bundle differs:\n{}",
            first_difference(&gt, &ht)
        );
    }
    let Some(gpu) = gpu() else { return };
    let dir = scratch.path().to_path_buf();
    let compared = compare_frames(
        gpu,
        &hlsl,
        |n| dir.join(format!("{n}.ron")).display().to_string(),
        "the HLSL effects",
    );
    assert!(compared >= 3, "scenes compared: {compared}");
}

/// Mixed languages in one effect: each library effect with its GLSL vertex stage and its WGSL
/// twin's fragment stage, and the other way round, gives the GLSL effect's bundle (the stages
/// link across the languages: GLSL by name, WGSL by location, one uniform block).
#[test]
fn mixed_language_effects_give_the_glsl_bundles() {
    let root = at_root();
    let scratch = tempfile::tempdir().expect("scratch");
    for name in wgsl_twins() {
        let glsl_path = root.join(format!("effects/{name}.ron"));
        let text = std::fs::read_to_string(&glsl_path).expect("effect");
        let wgsl = root.join(format!("effects/wgsl/{name}.wgsl"));
        let g = bundle(&glsl_path, &[]);
        let effect = glsl_effect(&glsl_path);
        for (vertex, fragment) in [
            (root.join(format!("effects/{name}.vert")), wgsl.clone()),
            (wgsl.clone(), root.join(format!("effects/{name}.frag"))),
        ] {
            let mixed = text
                .replace(
                    &format!("File(\"{name}.vert\")"),
                    &format!("File({:?})", vertex.display().to_string()),
                )
                .replace(
                    &format!("File(\"{name}.frag\")"),
                    &format!("File({:?})", fragment.display().to_string()),
                );
            let path = scratch.path().join(format!("{name}.ron"));
            std::fs::write(&path, mixed).expect("write");
            let options = Options {
                access: effectc_compiler::confine::Access::allowing_outside(true),
                ..Options::default()
            };
            let out = compile_effect(&path, &options).unwrap_or_else(|f| {
                panic!(
                    "{name} ({} + {}): {}",
                    vertex.display(),
                    fragment.display(),
                    f.sources.render(&f.diagnostics, false)
                )
            });
            assert!(out.warnings.is_empty(), "{name}: warnings");
            let (mut g, mut m) = (g.clone(), out.bundle);
            agree_on_uniforms(&effect, &[], &mut g, &mut m, &name);
            let (gt, mt) = (comparable(g.clone(), &g), comparable(m, &g));
            assert!(
                gt == mt,
                "{name} ({} + {}): the mixed effect's bundle differs:\n{}",
                vertex.display(),
                fragment.display(),
                first_difference(&gt, &mt)
            );
        }
    }
}

/// A classic GLSL vertex stage (no locations) before a WGSL fragment stage links by name: each
/// varying goes to the location of the WGSL input of its name, whatever the declaration order,
/// since WebGPU matches the stages by location.
#[test]
fn a_glsl_vertex_stage_takes_the_wgsl_fragment_stages_locations() {
    let dir = tempfile::tempdir().expect("scratch");
    let write =
        |name: &str, text: &str| std::fs::write(dir.path().join(name), text).expect("write");
    write(
        "mixed.ron",
        r#"Effect(name: "mixed", vertex: File("v.vert"), fragment: File("f.wgsl"), attributes: { "position": Position })"#,
    );
    write(
        "v.vert",
        "#version 120\nattribute vec3 position;\nvarying vec2 uv;\nvarying vec3 tint;\nvoid main() { uv = position.xy; tint = position; gl_Position = vec4(position, 1.0); }\n",
    );
    write(
        "f.wgsl",
        "@fragment fn fs_main(@location(0) tint: vec3<f32>, @location(1) uv: vec2<f32>) -> @location(0) vec4<f32> { return vec4(tint, uv.x); }\n",
    );
    let out = compile_effect(&dir.path().join("mixed.ron"), &Options::default())
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    let at: Vec<(String, u32)> = out
        .bundle
        .varyings
        .iter()
        .map(|v| (v.name.clone(), v.location))
        .collect();
    assert_eq!(at, [("tint".to_string(), 0), ("uv".to_string(), 1)]);
    let vertex = &out.legalized[0].1;
    assert!(
        vertex.contains("layout(location = 1) out vec2 uv;"),
        "{vertex}"
    );

    // The same WGSL stage reading `uv` as a vec3 is the mismatch WebGPU would refuse.
    write(
        "f.wgsl",
        "@fragment fn fs_main(@location(0) tint: vec3<f32>, @location(1) uv: vec3<f32>) -> @location(0) vec4<f32> { return vec4(tint, uv.x); }\n",
    );
    let failure = compile_effect(&dir.path().join("mixed.ron"), &Options::default())
        .expect_err("a type mismatch");
    let codes: Vec<&str> = failure
        .diagnostics
        .iter()
        .map(|d| d.code.as_str())
        .collect();
    assert_eq!(
        codes,
        ["E0121"],
        "{}",
        failure.sources.render(&failure.diagnostics, false)
    );
}

/// `bindings: AsWritten` keeps a WGSL stage's own `@group`/`@binding`s: the bundle lists them,
/// the runtime builds its bind groups from them, and the frame is the one the binding model
/// gives.
#[test]
fn bindings_as_written_are_kept_and_render() {
    let root = at_root();
    let scratch = tempfile::tempdir().expect("scratch");
    let effect = std::fs::read_to_string(root.join("effects/wgsl/texture.ron"))
        .expect("effect")
        .replace(
            "File(\"texture.wgsl\")",
            &format!(
                "File({:?})",
                root.join("effects/wgsl/texture.wgsl").display().to_string()
            ),
        )
        .replace(
            "    features: {},",
            "    features: {},\n    bindings: AsWritten,",
        );
    assert!(effect.contains("bindings: AsWritten"));
    let path = scratch.path().join("texture.ron");
    std::fs::write(&path, effect).expect("write");
    let options = Options {
        access: effectc_compiler::confine::Access::allowing_outside(true),
        ..Options::default()
    };
    let out = compile_effect(&path, &options)
        .unwrap_or_else(|f| panic!("{}", f.sources.render(&f.diagnostics, false)));
    let slot = |s: &effectc_compiler::bundle::Slot| (s.group, s.binding);
    let block = out.bundle.uniform_block.as_ref().expect("a block");
    assert_eq!(slot(&block.slot), (0, 0));
    let t = &out.bundle.textures[0];
    assert_eq!((slot(&t.texture), slot(&t.sampler)), ((0, 1), (0, 2)));
    let wgsl = String::from_utf8_lossy(
        &out.files
            .iter()
            .find(|(n, _)| n.ends_with("frag.wgsl"))
            .expect("fragment WGSL")
            .1,
    )
    .into_owned();
    assert!(
        wgsl.contains("@group(0) @binding(1) \nvar diffuseMap_texture"),
        "{wgsl}"
    );

    let Some(gpu) = gpu() else { return };
    let dir = scratch.path().to_path_buf();
    let compared = compare_frames(
        gpu,
        &["texture".to_string()],
        |n| dir.join(format!("{n}.ron")).display().to_string(),
        "the WGSL twin at its own bindings",
    );
    assert!(compared >= 1);
}
