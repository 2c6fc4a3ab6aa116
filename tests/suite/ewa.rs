//! Elliptical weighted average filtering: the injected WGSL (a snapshot, which the Chromium test
//! validates with every other `*_wgsl` snapshot), the sampler state and its errors, and the
//! ladder's claim that it beats the hardware's best anisotropic filtering.

use effectc_compiler::effect::{MagFilter, MinFilter};
use effectc_compiler::{Options, compile_effect};
use effectc_runtime::{Scene, reference, scene};

use crate::common::at_root;
use crate::render::{flip_frames, gpu};

/// The fragment stage's WGSL of a compile.
fn fragment_wgsl(out: &effectc_compiler::Output) -> String {
    out.files
        .iter()
        .find(|(f, _)| f.ends_with(".frag.wgsl"))
        .map(|(_, b)| String::from_utf8_lossy(b).into_owned())
        .expect("a fragment stage")
}

#[test]
fn ewa_injects_its_function_in_place_of_implicit_lookups() {
    let options = Options {
        ewa: Some(8),
        ..Default::default()
    };
    let out = compile_effect(&at_root().join("effects/texture.ron"), &options)
        .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    let wgsl = fragment_wgsl(&out);
    assert!(!wgsl.contains("textureSample("), "{wgsl}");
    insta::assert_snapshot!("ewa_texture_frag_wgsl", wgsl);
    // The SPIR-V carries it too: a loop of explicit-level samples, no implicit one.
    let spirv = out
        .files
        .iter()
        .find(|(f, _)| f.ends_with(".frag.spv"))
        .map(|(_, b)| b.clone())
        .expect("SPIR-V");
    let module = rspirv::dr::load_bytes(&spirv).expect("SPIR-V parses");
    let ops: Vec<rspirv::spirv::Op> = module.all_inst_iter().map(|i| i.class.opcode).collect();
    assert!(ops.contains(&rspirv::spirv::Op::ImageSampleExplicitLod));
    assert!(!ops.contains(&rspirv::spirv::Op::ImageSampleImplicitLod));
    // Without the option, the plain lookup.
    let plain = compile_effect(&at_root().join("effects/texture.ron"), &Options::default())
        .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    assert!(fragment_wgsl(&plain).contains("textureSample("));
}

/// `texture.ron` with its sampler's `min` (and `kind`, `anisotropy`) replaced, in a temporary
/// folder with its stages.
fn texture_effect_with(
    dir: &std::path::Path,
    min: &str,
    extra: &[(&str, &str)],
) -> std::path::PathBuf {
    for stage in ["texture.vert", "texture.frag"] {
        std::fs::copy(at_root().join("effects").join(stage), dir.join(stage)).expect("copy");
    }
    let mut text = std::fs::read_to_string(at_root().join("effects/texture.ron"))
        .expect("texture.ron")
        .replace("min: LinearMipmapLinear,", &format!("min: {min},"));
    for (from, to) in extra {
        text = text.replace(from, to);
    }
    let path = dir.join("texture_ewa.ron");
    std::fs::write(&path, text).expect("write");
    path
}

#[test]
fn ewa_sampler_state_filters_that_texture_and_is_checked() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = texture_effect_with(dir.path(), "Ewa(samples: 16)", &[]);
    let out = compile_effect(&path, &Options::default())
        .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    assert!(fragment_wgsl(&out).contains("effectc_ewa_16_probes("));
    let tex = &out.bundle.textures[0];
    assert_eq!(tex.sampler_state.min, MinFilter::Ewa { samples: 16 });
    for (min, extra, expected) in [
        (
            "Ewa(samples: 40)",
            vec![],
            "takes 40 probes, outside 2 to 32",
        ),
        (
            "Ewa(samples: 8)",
            vec![("anisotropy: 1,", "anisotropy: 4,")],
            "also asks for hardware anisotropy",
        ),
    ] {
        let path = texture_effect_with(dir.path(), min, &extra);
        let failure = compile_effect(&path, &Options::default()).expect_err(min);
        let text = format!("{:?}", failure.diagnostics);
        assert!(
            text.contains("E0111") || text.contains("EwaSampler"),
            "{text}"
        );
        assert!(text.contains(expected), "{text}");
    }
}

#[test]
fn ewa_beats_the_hardwares_best_anisotropy_against_the_reference() {
    // The ladder's claim, on its two minification scenes: ewa8 and ewa16 agree with the ideal
    // reference better than aniso16 does. Measured on lavapipe (FLIP means): checker_horizon
    // aniso16 0.0135, ewa8 0.0091, ewa16 0.0090; steep_wall 0.0267, 0.0225, 0.0209.
    let Some(gpu) = gpu() else { return };
    for (name, samples) in [("checker_horizon", 8), ("steep_wall", 16)] {
        let path = at_root().join(format!("effects/scenes/{name}.ron"));
        let file = scene::SceneFile::read(&path).expect("scene");
        let truth = reference::render(
            &file,
            &path,
            &reference::Options {
                samples,
                ideal_shapes: true,
                ..Default::default()
            },
        )
        .expect("reference");
        let flip = |min: MinFilter, anisotropy: u32| {
            let options = scene::Options {
                filter: Some((min, MagFilter::Linear, anisotropy)),
                ..Default::default()
            };
            let frame = Scene::load(gpu, &path, &options)
                .and_then(|mut s| s.render(gpu))
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            flip_frames(&truth, &frame).0
        };
        let aniso16 = flip(MinFilter::LinearMipmapLinear, 16);
        let ewa8 = flip(MinFilter::Ewa { samples: 8 }, 1);
        let ewa16 = flip(MinFilter::Ewa { samples: 16 }, 1);
        eprintln!("{name}: aniso16 {aniso16:.4}, ewa8 {ewa8:.4}, ewa16 {ewa16:.4}");
        assert!(
            ewa8 < aniso16 && ewa16 < aniso16,
            "{name}: EWA should beat aniso16: aniso16 {aniso16}, ewa8 {ewa8}, ewa16 {ewa16}"
        );
    }
}
