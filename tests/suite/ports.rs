//! Classic shaders keep OpenGL's meaning when they are rendered: each test writes an effect the
//! way a ported program would, renders it on the runtime (lavapipe in CI) to an RGBA32F frame and
//! checks the numbers that show the intended result.

use std::path::Path;

use effectc_runtime::{ColorFormat, Frame, Scene, scene};

use crate::common::{at_root, effectc};
use crate::render::gpu;

const VERTEX: &str = "#version 150
in vec3 position;
in vec2 texcoord;
uniform mat4 viewProjection;
uniform mat4 model;
out vec2 uv;
void main() {
    uv = texcoord;
    gl_Position = viewProjection * model * vec4(position, 1.0);
}
";

fn write(dir: &Path, files: &[(&str, &str)]) {
    for (name, text) in files {
        std::fs::write(dir.join(name), text).expect("write");
    }
}

/// A unit plane facing a camera 3 units away (fov 60°), on a black background.
fn plane_scene(textures: &str, segments: u32) -> String {
    format!(
        r#"Scene(
    output: (width: 64, height: 64),
    camera: (position: (0.0, 0.0, 3.0), target: (0.0, 0.0, 0.0), fov_y: 60.0),
    objects: [(
        name: "plane",
        mesh: Plane(size: 1.0, repeat: 1.0, segments: {segments}),
        effect: "effect.ron",
        textures: {{ {textures} }},
    )],
)"#
    )
}

/// Writes an effect `name` over [`VERTEX`] with this fragment stage, its `textures` and extra
/// `uniforms` (RON), and a [`plane_scene`] of one segment binding `scene_textures`.
fn plane_effect(
    dir: &Path,
    name: &str,
    fragment: &str,
    textures: &str,
    uniforms: &str,
    scene_textures: &str,
) {
    let effect = format!(
        r#"Effect(
    name: "{name}",
    vertex: File("effect.vert"),
    fragment: File("effect.frag"),
    textures: {textures},
    uniforms: {{
        "viewProjection": (semantic: WorldToClip),
        "model": (semantic: ModelToWorld),
        {uniforms}
    }},
    attributes: {{ "position": Position, "texcoord": TexCoord }},
)"#
    );
    write(
        dir,
        &[
            ("effect.vert", VERTEX),
            ("effect.frag", fragment),
            ("effect.ron", &effect),
            ("scene.ron", &plane_scene(scene_textures, 1)),
        ],
    );
}

fn render(dir: &Path) -> Frame {
    render_scene(dir, "scene.ron")
}

fn pixel(frame: &Frame, x: u32, y: u32) -> [f32; 4] {
    frame.linear(x, y).expect("inside the frame")
}

#[test]
fn global_initializers_reach_the_frame() {
    // `vec3 halfTint = tint * 0.5;` and `vec2 h = uv;` at global scope: desktop GLSL runs them
    // before main; naga's frontend alone would drop them and read zeros.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    plane_effect(
        dir.path(),
        "globals",
        "#version 150
in vec2 uv;
out vec4 color;
uniform vec3 tint;
vec3 halfTint = tint * 0.5;
vec2 h = uv;
void main() {
    color = vec4(halfTint.r, h, 1.0);
}
",
        "{}",
        r#""tint": (default: Vec3((0.8, 0.2, 0.2)))"#,
        "",
    );
    let frame = render(dir.path());
    let [r, g, b, _] = pixel(&frame, 32, 32);
    assert!((r - 0.4).abs() < 1e-3, "tint * 0.5 arrives: r = {r}");
    // The plane's centre has texture coordinates (0.5, 0.5), give or take half a pixel.
    assert!(
        (g - 0.5).abs() < 0.03 && (b - 0.5).abs() < 0.03,
        "uv arrives: ({g}, {b})"
    );
    let [r, _, _, _] = pixel(&frame, 2, 2);
    assert_eq!(r, 0.0, "the background stays clear");

    // The scene sits beside its effect: the CLI counts that one effect, not the scene.
    let png = dir.path().join("frame.png");
    let scene = dir.path().join("scene.ron");
    let (code, out, err) = effectc(&[
        "render",
        &scene.to_string_lossy(),
        "-o",
        &png.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("1 of 1 effects loaded: globals"), "{out}");
}

#[test]
fn a_height_map_read_in_the_vertex_stage_displaces_the_plane() {
    // Terrain displacement: the vertex stage samples a 2×2 checker (0 and 1) and lifts each
    // vertex by half its height. The plane's top-left square (v > 0.5, u < 0.5) is white, so
    // the top edge rises by 0.5 on the left only.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    write(
        dir.path(),
        &[
            (
                "effect.vert",
                "#version 150
in vec3 position;
in vec2 texcoord;
uniform sampler2D heightMap;
uniform mat4 modelToClip;
out float height;
void main() {
    height = texture(heightMap, texcoord).r;
    gl_Position = modelToClip * vec4(position + vec3(0.0, 0.5 * height, 0.0), 1.0);
}
",
            ),
            (
                "effect.frag",
                "#version 150
in float height;
out vec4 color;
void main() {
    color = vec4(1.0, height, 0.0, 1.0);
}
",
            ),
            (
                "effect.ron",
                r#"Effect(
    name: "terrain",
    vertex: File("effect.vert"),
    fragment: File("effect.frag"),
    textures: { "heightMap": (unit: 0, mipmaps: false, sampler: (min: Nearest, mag: Nearest)) },
    uniforms: { "modelToClip": (semantic: ModelToClip) },
    attributes: { "position": Position, "texcoord": TexCoord },
    render: (cull: None),
)"#,
            ),
            (
                "scene.ron",
                &plane_scene(
                    "0: Procedural(Checker(size: 8, squares: 2, a: (0.0, 0.0, 0.0), b: (1.0, 1.0, 1.0)))",
                    32,
                ),
            ),
        ],
    );
    let frame = render(dir.path());
    // Heights by square: (u < ½, v < ½) 0, (u < ½, v > ½) 1, (u > ½, v < ½) 1, (u > ½, v > ½) 0.
    // The left column's upper square rises to y ∈ [0.5, 1.0]; the right column's lower square
    // rises over its upper one, leaving nothing below y = 0 on the right. With the camera 3
    // units away and a 60° field of view, row r of 64 is at y = (1 − (2r + 1)/64) · 1.732, and
    // columns 24 and 40 are at x = −0.41 and 0.46.
    let top_left = pixel(&frame, 24, 18); // y = 0.73
    let above = pixel(&frame, 24, 10); // y = 1.16
    let low_left = pixel(&frame, 24, 38); // y = −0.35
    let low_right = pixel(&frame, 40, 38);
    assert!(
        top_left[0] > 0.99 && top_left[1] > 0.99,
        "the raised square covers y = 0.73 on the left, with height 1: {top_left:?}"
    );
    assert_eq!(above[0], 0.0, "nothing rises above y = 1: {above:?}");
    assert!(
        low_left[0] > 0.99 && low_left[1] < 0.01,
        "the flat square stays at y = −0.35 on the left, with height 0: {low_left:?}"
    );
    assert_eq!(
        low_right[0], 0.0,
        "the lifted square left y = −0.35 on the right: {low_right:?}"
    );
}

/// An effect whose vertex stage writes clip space itself, with no matrix: GL's clip space keeps
/// −w ≤ z ≤ w, so half of what such a program draws has z < 0, which WebGPU would clip away.
fn clip_space_effect(dir: &Path, position: &str, color: &str, mesh: &str) {
    write(
        dir,
        &[
            (
                "effect.vert",
                &format!(
                    "#version 120
attribute vec3 position;
attribute vec3 normal;
varying vec3 n;
void main() {{
    n = normal;
    gl_Position = {position};
}}
"
                ),
            ),
            (
                "effect.frag",
                &format!(
                    "#version 120
varying vec3 n;
void main() {{
    gl_FragColor = {color};
}}
"
                ),
            ),
            (
                "effect.ron",
                r#"Effect(
    name: "clip",
    vertex: File("effect.vert"),
    fragment: File("effect.frag"),
    attributes: { "position": Position, "normal": Normal },
    render: (cull: None),
)"#,
            ),
            (
                "scene.ron",
                &format!(
                    r#"Scene(
    output: (width: 64, height: 64),
    camera: (position: (0.0, 0.0, 3.0), target: (0.0, 0.0, 0.0)),
    objects: [(name: "shape", mesh: {mesh}, effect: "effect.ron")],
)"#
                ),
            ),
        ],
    );
}

#[test]
fn depth_written_in_gl_clip_space_lands_where_gl_puts_it() {
    // A plane whose clip-space z runs from −1 (left) to +1 (right): GL's window depth is
    // (z + 1) / 2, so each pixel's gl_FragCoord.z is its column's (c + ½) / 64.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    clip_space_effect(
        dir.path(),
        "vec4(position.xy, position.x, 1.0)",
        "vec4(gl_FragCoord.z, 0.0, 0.0, 1.0)",
        "Plane(size: 2.0, repeat: 1.0)",
    );
    let frame = render(dir.path());
    for column in [0, 5, 16, 31, 32, 48, 63] {
        let depth = pixel(&frame, column, 32)[0];
        let expected = (column as f32 + 0.5) / 64.0;
        assert!(
            (depth - expected).abs() < 1e-4,
            "column {column}: depth {depth}, GL puts it at {expected}"
        );
    }
}

#[test]
fn a_cube_written_straight_to_clip_space_keeps_its_near_half() {
    // A unit cube with no projection: its near face (z = −0.5, normal −z) is in GL's clip
    // volume and in front of the far face (z = +0.5). Coloured by normal, the centre shows the
    // near face: blue 0, not the far face's blue 1.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    clip_space_effect(
        dir.path(),
        "vec4(position, 1.0)",
        "vec4(n * 0.5 + 0.5, 1.0)",
        "Cube(size: 1.0)",
    );
    let frame = render(dir.path());
    let centre = pixel(&frame, 32, 32);
    assert!(
        (centre[0] - 0.5).abs() < 1e-3 && (centre[1] - 0.5).abs() < 1e-3 && centre[2] < 1e-3,
        "the near face is drawn in front: {centre:?}"
    );
}

/// Renders `dir/scene` to RGBA32F.
fn render_scene(dir: &Path, scene: &str) -> Frame {
    let gpu = gpu().expect("checked by the caller");
    let options = scene::Options {
        format: ColorFormat::Float32,
        ..Default::default()
    };
    let mut s = Scene::load(gpu, &dir.join(scene), &options)
        .unwrap_or_else(|e| panic!("{scene} loads: {e}"));
    let frame = s.render(gpu).expect("renders");
    // Every port is drawn by OpenGL too, from its original GLSL: the frames agree but for
    // rounding (llvmpipe and lavapipe share their rasterizer).
    crate::oracle::agrees_with_opengl(&dir.join(scene), &frame, 0.002);
    frame
}

#[test]
fn fixed_function_built_ins_render_like_loose_uniforms() {
    // The same per-pixel Phong model twice: once in GLSL 1.20 with the compatibility profile's
    // gl_Vertex, gl_Normal, gl_NormalMatrix, ftransform(), gl_LightSource[0] and the light and
    // material products, with no entry in the effect file; once with loose uniforms the effect
    // file gives semantics and the scene gives the material. The frames must agree.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let material = "(ambient: (0.3, 0.1, 0.1, 1.0), diffuse: (0.8, 0.4, 0.2, 1.0), specular: (0.6, 0.6, 0.6, 1.0), emission: (0.05, 0.0, 0.0, 1.0), shininess: 24.0)";
    let loose_material = r#""materialAmbient": Vec4((0.3, 0.1, 0.1, 1.0)), "materialDiffuse": Vec4((0.8, 0.4, 0.2, 1.0)), "materialSpecular": Vec4((0.6, 0.6, 0.6, 1.0)), "materialEmission": Vec4((0.05, 0.0, 0.0, 1.0)), "shininess": Float(24.0)"#;
    let scene = |effect: &str, extra: &str| {
        format!(
            r#"Scene(
    output: (width: 48, height: 48),
    camera: (position: (0.0, 0.5, 3.0), target: (0.0, 0.0, 0.0), fov_y: 45.0),
    lights: [(position: (2.0, 3.0, 2.5), color: (1.0, 0.95, 0.9))],
    objects: [(name: "ball", mesh: Sphere(radius: 1.0, segments: 48, rings: 24), effect: "{effect}", {extra})],
)"#
        )
    };
    let shade = "    vec3 n = normalize(normal);
    vec3 v = normalize(-eyePos);
    vec3 r = reflect(-l, n);
    float d = max(dot(n, l), 0.0);
    float s = d > 0.0 ? pow(max(dot(r, v), 0.0), SHININESS) : 0.0;";
    write(
        dir.path(),
        &[
            (
                "compat.vert",
                "#version 120
varying vec3 normal;
varying vec3 eyePos;
void main()
{
    normal = gl_NormalMatrix * gl_Normal;
    eyePos = vec3(gl_ModelViewMatrix * gl_Vertex);
    gl_Position = ftransform();
}
",
            ),
            (
                "compat.frag",
                &format!(
                    "#version 120
varying vec3 normal;
varying vec3 eyePos;
void main()
{{
    vec3 l = normalize(gl_LightSource[0].position.xyz - eyePos);
{}
    vec4 c = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient
        + gl_FrontLightProduct[0].diffuse * d + gl_FrontLightProduct[0].specular * s;
    gl_FragColor = vec4(c.rgb, 1.0);
}}
",
                    shade.replace("SHININESS", "gl_FrontMaterial.shininess")
                ),
            ),
            (
                "compat.ron",
                r#"Effect(name: "compat", vertex: File("compat.vert"), fragment: File("compat.frag"))"#,
            ),
            (
                "loose.vert",
                "#version 120
attribute vec3 position;
attribute vec3 normalIn;
uniform mat4 modelView;
uniform mat4 modelViewProjection;
uniform mat3 normalMatrix;
varying vec3 normal;
varying vec3 eyePos;
void main()
{
    normal = normalMatrix * normalIn;
    eyePos = vec3(modelView * vec4(position, 1.0));
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
",
            ),
            (
                "loose.frag",
                &format!(
                    "#version 120
uniform mat4 worldToView;
uniform vec3 lightPosition;
uniform vec3 lightColor;
uniform vec4 materialAmbient;
uniform vec4 materialDiffuse;
uniform vec4 materialSpecular;
uniform vec4 materialEmission;
uniform float shininess;
varying vec3 normal;
varying vec3 eyePos;
void main()
{{
    vec3 l = normalize(vec3(worldToView * vec4(lightPosition, 1.0)) - eyePos);
{}
    vec4 light = vec4(lightColor, 1.0);
    vec4 c = materialEmission + materialAmbient * vec4(0.2, 0.2, 0.2, 1.0)
        + materialAmbient * vec4(0.0, 0.0, 0.0, 1.0)
        + materialDiffuse * light * d + materialSpecular * light * s;
    gl_FragColor = vec4(c.rgb, 1.0);
}}
",
                    shade.replace("SHININESS", "shininess")
                ),
            ),
            (
                "loose.ron",
                r#"Effect(
    name: "loose",
    vertex: File("loose.vert"),
    fragment: File("loose.frag"),
    uniforms: {
        "modelView": (semantic: ModelToView),
        "modelViewProjection": (semantic: ModelToClip),
        "normalMatrix": (semantic: ViewNormalMatrix),
        "worldToView": (semantic: WorldToView),
        "lightPosition": (semantic: LightPosition(0)),
        "lightColor": (semantic: LightColor(0)),
    },
    attributes: { "position": Position, "normalIn": Normal },
)"#,
            ),
            (
                "compat_scene.ron",
                &scene("compat.ron", &format!("material: {material}")),
            ),
            (
                "loose_scene.ron",
                &scene("loose.ron", &format!("uniforms: {{ {loose_material} }}")),
            ),
        ],
    );
    let compat = render_scene(dir.path(), "compat_scene.ron");
    let loose = render_scene(dir.path(), "loose_scene.ron");
    let mut lit = 0;
    let mut worst = 0f32;
    for y in 0..48 {
        for x in 0..48 {
            let (a, b) = (pixel(&compat, x, y), pixel(&loose, x, y));
            worst = (0..3).map(|i| (a[i] - b[i]).abs()).fold(worst, f32::max);
            if a[0] > 0.1 {
                lit += 1;
            }
        }
    }
    assert!(lit > 400, "the ball is drawn and lit ({lit} pixels)");
    assert!(worst < 1e-3, "the frames differ by up to {worst}");
}

#[test]
fn a_shadow_sampler_compares_against_a_depth_texture() {
    // A depth texture made from a 2×2 checker (depths 0.8 and 0.2) and sampled with
    // `sampler2DShadow` at depth 0.5, GL's LessEqual comparison: lit (1) where the stored depth
    // is farther, shadowed (0) where it is nearer. The squares at (0, 0) and (1, 1) hold `a`.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    plane_effect(
        dir.path(),
        "shadow",
        "#version 120
uniform sampler2DShadow shadowMap;
varying vec2 uv;
void main() {
    float lit = shadow2D(shadowMap, vec3(uv, 0.5)).r;
    gl_FragColor = vec4(lit, 0.0, 0.0, 1.0);
}
",
        r#"{ "shadowMap": (unit: 0, kind: Depth2D, mipmaps: false,
        sampler: (min: Nearest, mag: Nearest, wrap: (s: ClampToEdge, t: ClampToEdge, r: ClampToEdge))) }"#,
        "",
        "0: Depth(Procedural(Checker(size: 8, squares: 2, a: (0.8, 0.8, 0.8), b: (0.2, 0.2, 0.2))))",
    );
    let frame = render(dir.path());
    // Columns 24 and 40, rows 24 and 40: the plane's four squares (v = 0 at the bottom).
    let lit = |x, y| pixel(&frame, x, y)[0];
    assert_eq!(lit(24, 40), 1.0, "square (0, 0): depth 0.8 ≥ 0.5, lit");
    assert_eq!(lit(40, 24), 1.0, "square (1, 1): lit");
    assert_eq!(
        lit(40, 40),
        0.0,
        "square (1, 0): depth 0.2 < 0.5, in shadow"
    );
    assert_eq!(lit(24, 24), 0.0, "square (0, 1): in shadow");
}

#[test]
fn an_array_texture_rounds_its_layer_as_gl_does() {
    // Three layers, red, green and blue; layer coordinate 0.6 is layer 1 in GL (rounded), where
    // truncating it would read layer 0.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    let layer = |c: &str| format!("Procedural(Checker(size: 4, squares: 1, a: {c}, b: {c}))");
    plane_effect(
        dir.path(),
        "layers",
        "#version 330 core
uniform sampler2DArray layers;
uniform float layer;
in vec2 uv;
out vec4 color;
void main() {
    color = texture(layers, vec3(uv, layer));
}
",
        r#"{ "layers": (unit: 0, kind: Tex2DArray) }"#,
        r#""layer": (default: Float(0.6))"#,
        &format!(
            "0: Layers([{}, {}, {}])",
            layer("(1.0, 0.0, 0.0)"),
            layer("(0.0, 1.0, 0.0)"),
            layer("(0.0, 0.0, 1.0)")
        ),
    );
    let [r, g, b, _] = pixel(&render(dir.path()), 32, 32);
    assert!(
        g > 0.99 && r < 0.01 && b < 0.01,
        "layer 0.6 reads layer 1 (green): ({r}, {g}, {b})"
    );
}

/// Counts the frame's pixels that look like the lab's rock (grey) and grass (green), below `from`.
fn rock_and_grass(frame: &Frame, from: u32) -> (u32, u32) {
    let (mut rock, mut grass) = (0, 0);
    for y in from..frame.height {
        for x in 0..frame.width {
            let [r, g, b, _] = pixel(frame, x, y);
            if (r - g).abs() < 0.04 && (g - b).abs() < 0.04 && r > 0.05 {
                rock += 1;
            } else if g > 1.3 * r && g > 1.3 * b {
                grass += 1;
            }
        }
    }
    (rock, grass)
}

#[test]
fn the_course_lab_renders_as_the_course_intends() {
    // tests/ports/lab: a course's lab shaders (GLSL 1.20 and 1.50 with projMatrix, camMatrix
    // and mdlMatrix, a sky box, a terrain displaced by a height map in the vertex shader,
    // grass and rock blended by height, light 0 through gl_LightSource), unmodified, with only
    // the RON files written for effectc.
    let Some(gpu) = gpu() else { return };
    let scene = at_root().join("tests/ports/lab/lab.ron");
    let options = scene::Options {
        format: ColorFormat::Float32,
        ..Default::default()
    };
    let mut s = Scene::load(gpu, &scene, &options).unwrap_or_else(|e| panic!("{e}"));
    let frame = s.render(gpu).expect("renders");
    crate::oracle::agrees_with_opengl(&scene, &frame, 0.002);
    let [r, g, b, _] = pixel(&frame, frame.width / 2, 2);
    assert!(b > g && g > r, "the sky box fills the top: ({r}, {g}, {b})");
    let (rock, grass) = rock_and_grass(&frame, frame.height / 2);
    let half = frame.width * frame.height / 2;
    assert!(
        rock > half / 20,
        "the hills' tops are rock ({rock} of {half} pixels)"
    );
    assert!(
        grass > half / 5,
        "the valleys are grass ({grass} of {half} pixels)"
    );

    // With the height scale at 0 the vertex stage lifts nothing: a flat, all-grass plain.
    let flat = std::fs::read_to_string(&scene)
        .expect("the lab scene")
        .replace(
            "transform:",
            "uniforms: { \"heightScale\": Float(0.0) },\n            transform:",
        );
    let dir = tempfile::tempdir().expect("temp dir");
    for f in [
        "skybox.vert",
        "skybox.frag",
        "terrain.vert",
        "terrain.frag",
        "skybox.ron",
        "terrain.ron",
    ] {
        std::fs::copy(
            at_root().join("tests/ports/lab").join(f),
            dir.path().join(f),
        )
        .expect("copy");
    }
    std::fs::write(dir.path().join("flat.ron"), flat).expect("write");
    let mut s =
        Scene::load(gpu, &dir.path().join("flat.ron"), &options).unwrap_or_else(|e| panic!("{e}"));
    let (rock, grass) = rock_and_grass(&s.render(gpu).expect("renders"), frame.height / 2);
    assert_eq!(rock, 0, "no rock on a flat plain");
    assert!(
        grass > half / 2,
        "grass all over ({grass} of {half} pixels)"
    );
}

#[test]
fn isnan_and_isinf_see_the_bits() {
    // naga cannot write isnan/isinf to WGSL; effectc's polyfills test the bits, so a NaN made on
    // the GPU (0/0) and an infinity (1/0) are told from each other and from a finite value,
    // even where a compiler may assume no NaN appears.
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    plane_effect(
        dir.path(),
        "nan",
        "#version 330 core
uniform float zero;
uniform float one;
in vec2 uv;
out vec4 color;
void main() {
    float nan = zero / zero;
    float inf = one / zero;
    color = vec4(
        isnan(nan) && !isinf(nan) ? 1.0 : 0.0,
        isinf(inf) && !isnan(inf) ? 1.0 : 0.0,
        isnan(one) || isinf(one) ? 0.0 : 1.0,
        any(isnan(vec3(one, nan, one))) ? 1.0 : 0.0);
}
",
        "{}",
        r#""zero": (default: Float(0.0)),
        "one": (default: Float(1.0))"#,
        "",
    );
    assert_eq!(pixel(&render(dir.path()), 32, 32), [1.0, 1.0, 1.0, 1.0]);
}

#[test]
fn window_y_runs_up_for_gl_fragcoord_and_dfdy() {
    // GL's window origin is the bottom left: gl_FragCoord.y counts rows from the bottom, and
    // dFdy is the change from a pixel to the one above it. WebGPU counts from the top; effectc
    // gives the shader GL's reading (found by the OpenGL oracle: both were upside down).
    let Some(_) = gpu() else { return };
    at_root();
    let dir = tempfile::tempdir().expect("temp dir");
    plane_effect(
        dir.path(),
        "window_y",
        "#version 150
in vec2 uv;
out vec4 color;
void main() {
    color = vec4(gl_FragCoord.y / 64.0, gl_FragCoord.x / 64.0, 0.5 + 20.0 * dFdy(uv.y), 1.0);
}
",
        "{}",
        "",
        "",
    );
    // render() holds the frame to OpenGL's too.
    let frame = render(dir.path());
    let centre = frame.height / 2;
    let [low_r, _, low_b, _] = pixel(&frame, frame.width / 2, centre + 8);
    let [high_r, _, high_b, _] = pixel(&frame, frame.width / 2, centre - 8);
    assert!(
        high_r > low_r,
        "gl_FragCoord.y grows upwards: {high_r} above, {low_r} below"
    );
    // v grows upwards on the plane, so dFdy(v) > 0 in GL.
    assert!(
        high_b > 0.5 && low_b > 0.5,
        "dFdy(v) is positive: {high_b}, {low_b}"
    );
}
