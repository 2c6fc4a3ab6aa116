//! The OpenGL oracle: every demo scene drawn by effectc (wgpu on lavapipe, the compiled WGSL)
//! and by OpenGL itself (Mesa's llvmpipe, the effects' original GLSL through a 4.5
//! compatibility context), and the frames held to each other. Neither side is effectc's model
//! of the other: OpenGL compiles the shaders the effect author wrote, with every default GL
//! has.
//!
//! The bounds, measured on lavapipe and llvmpipe of Mesa 22.3.6 (LLVM 15), which share their
//! rasterizer and texture sampler: the frames differ where the two APIs' rules differ by less
//! than a quantisation step (GL's and WebGPU's clip-depth transforms, the mip chains made by
//! `glGenerateMipmap` against the runtime's CPU box filter, edge coverage of MSAA resolves).
//! Reasons for each bound are next to it.

use effectc_runtime::{Frame, Scene, scene};

use crate::common::{adapter_required, at_root};
use crate::render::gpu;

/// A GL context, or the reason a local run skips (CI fails instead).
pub(crate) fn gl_available() -> bool {
    match effectc_gl::context::Context::new() {
        Ok(_) => true,
        Err(e) if !adapter_required() => {
            eprintln!("skipped: {e}");
            false
        }
        Err(e) => panic!("no OpenGL context in CI: {e}"),
    }
}

/// How two frames differ: the largest channel difference (of 255), the share of channels that
/// differ by more than two levels, and the FLIP mean.
pub(crate) struct Difference {
    pub(crate) max: u8,
    pub(crate) over_two: f64,
    pub(crate) flip: f64,
}

pub(crate) fn difference(a: &Frame, b: &Frame) -> Difference {
    let (pa, pb) = (a.to_rgba8(), b.to_rgba8());
    assert_eq!(pa.len(), pb.len(), "frames of different sizes");
    let mut max = 0u8;
    let mut over = 0usize;
    let mut channels = 0usize;
    for (p, q) in pa.chunks_exact(4).zip(pb.chunks_exact(4)) {
        for c in 0..3 {
            let d = p[c].abs_diff(q[c]);
            max = max.max(d);
            over += usize::from(d > 2);
            channels += 1;
        }
    }
    let (flip, _, _) = effectc_runtime::accuracy::compare(a, b);
    Difference {
        max,
        over_two: over as f64 / channels.max(1) as f64,
        flip,
    }
}

/// Scenes the oracle does not draw, and why. Every other demo scene is compared.
const NOT_DRAWN: &[(&str, &str)] = &[];

/// (share of channels more than two levels apart, FLIP mean) a scene may reach.
///
/// Measured (Mesa 22.3.6): 11 of the 16 scenes have no channel more than two levels from
/// OpenGL's, and every FLIP mean is at most 0.0074 (steep_wall, whose grazing floor is all
/// minification). The default bound is 0.2 % of channels, twice texgen_spherical's 0.11 % (its
/// pole, where the generated coordinates turn fastest), and FLIP 0.01.
fn bound(scene: &str) -> (f64, f64) {
    match scene {
        // Mirrors reflecting the sky's hard-edged sun disc: a difference in the last bit of an
        // interpolated reflection vector moves the disc's edge by a pixel. Measured 0.31 %
        // (sphere_envmap, the sun's highlights on the torus) and 0.34 % (showcase, the same on
        // the ball, with MSAA).
        "sphere_envmap" | "showcase" => (0.005, 0.01),
        _ => (0.002, 0.01),
    }
}

#[test]
fn every_demo_scene_draws_as_opengl_draws_it() {
    let Some(gpu) = gpu() else { return };
    if !gl_available() {
        return;
    }
    let scenes = crate::render::scenes();
    assert!(
        scenes.len() >= 20,
        "only {} demo scenes found",
        scenes.len()
    );
    let mut report = Vec::new();
    let mut failures = Vec::new();
    let mut skipped = Vec::new();
    for name in &scenes {
        let path = at_root().join(format!("effects/scenes/{name}.ron"));
        let gl = match effectc_gl::render(&path, &effectc_gl::Options::default()) {
            Ok(d) => d.frame,
            Err(e @ effectc_gl::Error::Unsupported { .. }) => {
                skipped.push((name.clone(), e.to_string()));
                continue;
            }
            Err(e) => {
                failures.push(format!("{name}: OpenGL: {e}"));
                continue;
            }
        };
        let mut s = Scene::load(gpu, &path, &scene::Options::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let ours = s.render(gpu).unwrap_or_else(|e| panic!("{name}: {e}"));
        let d = difference(&ours, &gl);
        let (over, flip) = bound(name);
        report.push(format!(
            "{name:28} max {:3}  >2 levels {:7.4}%  FLIP {:.5}",
            d.max,
            d.over_two * 100.0,
            d.flip
        ));
        if d.over_two > over || d.flip > flip {
            failures.push(format!(
                "{name}: {:.4}% of channels more than two levels from OpenGL's (bound {:.4}%), FLIP {:.5} (bound {flip}), largest {}",
                d.over_two * 100.0,
                over * 100.0,
                d.flip,
                d.max
            ));
        }
    }
    eprintln!("against OpenGL:\n{}", report.join("\n"));
    let skipped_names: Vec<&str> = skipped.iter().map(|(n, _)| n.as_str()).collect();
    let expected: Vec<&str> = NOT_DRAWN.iter().map(|(n, _)| *n).collect();
    assert_eq!(
        skipped_names, expected,
        "the scenes the oracle cannot draw changed: {skipped:#?}"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The centre pixel of a scene from `tests/oracle`, drawn by effectc and by OpenGL.
fn centre_pixels(scene: &str) -> Option<([u8; 4], [u8; 4])> {
    let (ours, gl) = frames(scene)?;
    let at = |f: &Frame| pixel(f, f.width / 2, f.height / 2);
    Some((at(&ours), at(&gl)))
}

/// effectc's frame and OpenGL's of the scene `tests/oracle/NAME`.
fn frames(scene: &str) -> Option<(Frame, Frame)> {
    let gpu = gpu()?;
    if !gl_available() {
        return None;
    }
    let path = at_root().join("tests/oracle").join(scene);
    let gl = effectc_gl::render(&path, &effectc_gl::Options::default())
        .unwrap_or_else(|e| panic!("{scene}: OpenGL: {e}"))
        .frame;
    let ours = Scene::load(gpu, &path, &scene::Options::default())
        .and_then(|mut s| s.render(gpu))
        .unwrap_or_else(|e| panic!("{scene}: {e}"));
    Some((ours, gl))
}

fn pixel(f: &Frame, x: u32, y: u32) -> [u8; 4] {
    let p = f.to_rgba8();
    let i = ((y * f.width + x) * 4) as usize;
    [p[i], p[i + 1], p[i + 2], p[i + 3]]
}

#[test]
fn an_effect_switches_the_frames_srgb_encoding_as_gl_framebuffer_srgb_does() {
    // Thirds of 0.5 drawn with the scene's setting, switched on and switched off by their
    // effects: 0.5 is stored as 128, and sRGB-encoded (0.7354) as 187. The second frame is
    // encoded by default and multisampled (the last pass resolves through the frame's view).
    for (scene, thirds) in [
        ("framebuffer_srgb_scene.ron", [128, 187, 128]),
        ("framebuffer_srgb_on_scene.ron", [187, 187, 128]),
    ] {
        let Some((ours, gl)) = frames(scene) else {
            return;
        };
        let red = |f: &Frame| [1, 6, 10].map(|x| pixel(f, x, 2)[0]);
        assert_eq!(red(&gl), thirds, "{scene}: OpenGL's own frame");
        assert_eq!(red(&ours), thirds, "{scene}: effectc's frame");
        assert_eq!(
            difference(&ours, &gl).max,
            0,
            "{scene}: effectc's frame against OpenGL's"
        );
    }
}

#[test]
fn a_texel_is_sampled_as_stored_and_a_normal_map_read_as_data() {
    // Half of a stored 128 is stored as 64, and (128, 128, 255) read as a tangent-space normal
    // is (0, 0, 1): OpenGL's rules, measured on Mesa's OpenGL itself.
    let Some((ours, gl)) = centre_pixels("half_texel_scene.ron") else {
        return;
    };
    assert_eq!(gl, [64, 0, 0, 255], "OpenGL's own frame");
    assert_eq!(ours, gl, "effectc's frame against OpenGL's");
}

#[test]
fn a_texture_declared_srgb_is_decoded_as_opengl_decodes_it() {
    // 128 decodes to 0.2158: half is 0.108, stored as 28; the normal (0.2158, 0.2158, 1) * 2 - 1
    // normalised has z = 0.78, stored as 199.
    let Some((ours, gl)) = centre_pixels("half_texel_srgb_scene.ron") else {
        return;
    };
    assert_eq!(gl, [28, 0, 0, 199], "OpenGL's own frame");
    assert_eq!(ours, gl, "effectc's frame against OpenGL's");
}

/// Draws the scene at `path` through OpenGL and holds `ours` (effectc's frame of it, RGBA8 or
/// RGBA32F) to it: at most `over_two` of the channels more than two levels apart. Used by the
/// ports, whose own checks read effectc's frame; this one asks OpenGL what the shaders mean.
pub fn agrees_with_opengl(path: &std::path::Path, ours: &Frame, over_two: f64) {
    if !gl_available() {
        return;
    }
    let options = effectc_gl::Options {
        width: Some(ours.width),
        height: Some(ours.height),
        ..Default::default()
    };
    let gl = effectc_gl::render(path, &options)
        .unwrap_or_else(|e| panic!("{}: OpenGL: {e}", path.display()))
        .frame;
    let d = difference(ours, &gl);
    assert!(
        d.over_two <= over_two,
        "{}: {:.4}% of channels more than two levels from OpenGL's frame (bound {:.4}%), largest {}, FLIP {:.5}",
        path.display(),
        d.over_two * 100.0,
        over_two * 100.0,
        d.max,
        d.flip
    );
}

/// A LearnOpenGL-style normal-mapping port: `#version 330 core` stages with `layout(location)`
/// inputs, a TBN basis built in the vertex stage (the bitangent as cross(N, T)), Blinn-Phong in
/// tangent space, a diffuse and a tangent-space normal map from JPEG files, units set as
/// `glUniform1i(…, 0)` and `(…, 1)` would.
const NORMAL_MAPPING_VS: &str = "#version 330 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec3 aNormal;
layout (location = 2) in vec2 aTexCoords;
layout (location = 3) in vec3 aTangent;

out VS_OUT {
    vec3 FragPos;
    vec2 TexCoords;
    vec3 TangentLightPos;
    vec3 TangentViewPos;
    vec3 TangentFragPos;
} vs_out;

uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;
uniform vec3 lightPos;
uniform vec3 viewPos;

void main()
{
    vs_out.FragPos = vec3(model * vec4(aPos, 1.0));
    vs_out.TexCoords = aTexCoords;
    mat3 normalMatrix = transpose(inverse(mat3(model)));
    vec3 T = normalize(normalMatrix * aTangent);
    vec3 N = normalize(normalMatrix * aNormal);
    T = normalize(T - dot(T, N) * N);
    vec3 B = cross(N, T);
    mat3 TBN = transpose(mat3(T, B, N));
    vs_out.TangentLightPos = TBN * lightPos;
    vs_out.TangentViewPos  = TBN * viewPos;
    vs_out.TangentFragPos  = TBN * vs_out.FragPos;
    gl_Position = projection * view * model * vec4(aPos, 1.0);
}
";

const NORMAL_MAPPING_FS: &str = "#version 330 core
out vec4 FragColor;

in VS_OUT {
    vec3 FragPos;
    vec2 TexCoords;
    vec3 TangentLightPos;
    vec3 TangentViewPos;
    vec3 TangentFragPos;
} fs_in;

uniform sampler2D diffuseMap;
uniform sampler2D normalMap;

void main()
{
    vec3 normal = texture(normalMap, fs_in.TexCoords).rgb;
    normal = normalize(normal * 2.0 - 1.0);
    vec3 color = texture(diffuseMap, fs_in.TexCoords).rgb;
    vec3 ambient = 0.1 * color;
    vec3 lightDir = normalize(fs_in.TangentLightPos - fs_in.TangentFragPos);
    float diff = max(dot(lightDir, normal), 0.0);
    vec3 diffuse = diff * color;
    vec3 viewDir = normalize(fs_in.TangentViewPos - fs_in.TangentFragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float spec = pow(max(dot(normal, halfwayDir), 0.0), 32.0);
    vec3 specular = vec3(0.2) * spec;
    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
";

const NORMAL_MAPPING_EFFECT: &str = r#"Effect(
    name: "normal_mapping",
    vertex: File("4.normal_mapping.vs"),
    fragment: File("4.normal_mapping.fs"),
    textures: {
        "diffuseMap": (unit: 0),
        "normalMap": (unit: 1),
    },
    uniforms: {
        "projection": (semantic: ViewToClip),
        "view": (semantic: WorldToView),
        "model": (semantic: ModelToWorld),
        "lightPos": (semantic: LightPosition(0)),
        "viewPos": (semantic: CameraPosition),
    },
    attributes: {
        "aPos": Position,
        "aNormal": Normal,
        "aTexCoords": TexCoord,
        "aTangent": Tangent,
    },
)"#;

/// A brick-like wall and its tangent-space normal map (mortar grooves), as JPEG files.
fn write_brickwall(dir: &std::path::Path) {
    let size = 128u32;
    let groove = |x: u32, y: u32| -> (f32, f32) {
        // Height falls off into the mortar lines every 32 texels; its slope along x and y.
        let d = |v: u32| {
            let m = (v % 32) as f32;
            if m < 3.0 {
                -1.0
            } else if m > 28.0 {
                1.0
            } else {
                0.0
            }
        };
        (d(x), d(y))
    };
    let diffuse = image::RgbImage::from_fn(size, size, |x, y| {
        let (gx, gy) = groove(x, y);
        if gx != 0.0 || gy != 0.0 {
            image::Rgb([150, 150, 140])
        } else {
            image::Rgb([170, 80 + (x % 7) as u8 * 3, 60])
        }
    });
    let normal = image::RgbImage::from_fn(size, size, |x, y| {
        let (gx, gy) = groove(x, y);
        let n = glam::Vec3::new(0.6 * gx, 0.6 * gy, 1.0).normalize();
        let e = |v: f32| ((v * 0.5 + 0.5) * 255.0).round() as u8;
        image::Rgb([e(n.x), e(n.y), e(n.z)])
    });
    for (name, img) in [("brickwall.jpg", diffuse), ("brickwall_normal.jpg", normal)] {
        let mut bytes = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 95)
            .encode_image(&img)
            .expect("encode a JPEG");
        std::fs::write(dir.join(name), bytes).expect("write a JPEG");
    }
}

#[test]
fn a_learnopengl_style_normal_map_port_draws_as_opengl_draws_it() {
    let Some(gpu) = gpu() else { return };
    if !gl_available() {
        return;
    }
    let dir = tempfile::tempdir().expect("temp dir");
    write_brickwall(dir.path());
    for (name, text) in [
        ("4.normal_mapping.vs", NORMAL_MAPPING_VS),
        ("4.normal_mapping.fs", NORMAL_MAPPING_FS),
        ("normal_mapping.ron", NORMAL_MAPPING_EFFECT),
    ] {
        std::fs::write(dir.path().join(name), text).expect("write");
    }
    let scene = |normal_map: &str| {
        format!(
            r#"Scene(
    output: (width: 128, height: 128),
    camera: (position: (0.0, 0.0, 3.0), target: (0.0, 0.0, 0.0), fov_y: 45.0),
    lights: [(position: (0.5, 1.0, 0.3), color: (1.0, 1.0, 1.0))],
    objects: [(
        name: "wall",
        mesh: Plane(size: 2.0, repeat: 1.0),
        effect: "normal_mapping.ron",
        textures: {{ 0: File("brickwall.jpg"), 1: {normal_map} }},
    )],
)"#
        )
    };
    let mean = |f: &Frame| {
        let p = f.to_rgba8();
        p.chunks_exact(4)
            .map(|c| f64::from(c[0]) + f64::from(c[1]) + f64::from(c[2]))
            .sum::<f64>()
            / (p.len() / 4 * 3) as f64
    };
    let draw = |file: &str, text: String| {
        let path = dir.path().join(file);
        std::fs::write(&path, text).expect("write the scene");
        let gl = effectc_gl::render(&path, &effectc_gl::Options::default())
            .unwrap_or_else(|e| panic!("OpenGL: {e}"))
            .frame;
        let ours = Scene::load(gpu, &path, &scene::Options::default())
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{e}"));
        (ours, gl)
    };
    // The normal map read as data, as OpenGL reads a GL_RGB8 texture.
    let (ours, gl) = draw("wall.ron", scene(r#"File("brickwall_normal.jpg")"#));
    let d = difference(&ours, &gl);
    assert!(
        d.over_two <= 0.002,
        "the port against OpenGL: {:.4}% of channels more than two levels apart, largest {}",
        d.over_two * 100.0,
        d.max
    );
    // Decoded as sRGB, the tangent-space normals lean away from the light: the wall darkens
    // (OpenGL agrees about that too).
    let (ours_decoded, gl_decoded) = draw(
        "wall_srgb.ron",
        scene(r#"Srgb(File("brickwall_normal.jpg"))"#),
    );
    assert!(difference(&ours_decoded, &gl_decoded).over_two <= 0.002);
    assert!(
        mean(&gl) > 1.3 * mean(&gl_decoded),
        "the wall lit by its normals ({:.1}) is brighter than by decoded ones ({:.1})",
        mean(&gl),
        mean(&gl_decoded)
    );
}
