//! Rendered textures (issue 14): dynamic cube maps drawn before the frame, in the order of what
//! they show, in bounces where mirrors see each other, and only when the frame needs them.

use std::path::{Path, PathBuf};

use effectc_runtime::{Frame, Gpu, Scene, Via, scene};

use crate::common::at_root;
use crate::render::gpu;

fn passes_scene(name: &str) -> PathBuf {
    at_root().join(format!("effects/scenes/passes/{name}.ron"))
}

fn load(gpu: &Gpu, path: &Path, options: &scene::Options) -> Scene {
    Scene::load(gpu, path, options).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `mirror_balls.ron` with `edit` applied, written where its effects still resolve.
fn variant(dir: &Path, edit: impl Fn(&str) -> String) -> PathBuf {
    let text = std::fs::read_to_string(passes_scene("mirror_balls")).expect("scene");
    let effects = at_root().join("effects");
    let text = edit(&text).replace("\"../../", &format!("\"{}/", effects.display()));
    write_scene(dir, "variant.ron", &text)
}

fn outside() -> scene::Options {
    scene::Options {
        allow_outside: true,
        ..Default::default()
    }
}

/// Writes a scene's text into `dir` as `name`; its path.
fn write_scene(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write");
    path
}

/// As [`outside`], into an RGBA32F frame, where a NaN would show.
fn float_outside() -> scene::Options {
    scene::Options {
        format: effectc_runtime::ColorFormat::Float32,
        ..outside()
    }
}

/// Pixels where any channel differs by more than `levels` (of 255).
fn differing_by(a: &Frame, b: &Frame, levels: u8) -> usize {
    a.to_rgba8()
        .chunks(4)
        .zip(b.to_rgba8().chunks(4))
        .filter(|(x, y)| x.iter().zip(*y).any(|(p, q)| p.abs_diff(*q) > levels))
        .count()
}

fn differing(a: &Frame, b: &Frame) -> usize {
    differing_by(a, b, 8)
}

#[test]
fn mirror_balls_draw_their_maps_in_bounces_and_keep_them_while_nothing_moves() {
    let Some(gpu) = gpu() else { return };
    let mut s = load(gpu, &passes_scene("mirror_balls"), &Default::default());
    assert_eq!(
        s.report.passes,
        ["left cube map 6 × 128²", "right cube map 6 × 128²"]
    );
    let first = s.render(gpu).expect("frame");
    // The balls see each other: at depth 1 each map is drawn twice, in turn.
    assert_eq!(
        s.passes_drawn(),
        [
            "left cube map 6 × 128²",
            "right cube map 6 × 128²",
            "left cube map 6 × 128²",
            "right cube map 6 × 128²"
        ]
    );
    // Nothing moved: the maps are kept, and the frame is the same.
    let second = s.render(gpu).expect("frame");
    assert!(s.passes_drawn().is_empty(), "{:?}", s.passes_drawn());
    assert_eq!(first.to_rgba8(), second.to_rgba8());
    // The camera is no input of a map rendered from an object.
    let mut camera = s.file.camera;
    camera.position = (0.5, 1.5, 4.5);
    s.set_camera(camera);
    s.render(gpu).expect("frame");
    assert!(s.passes_drawn().is_empty(), "{:?}", s.passes_drawn());
}

/// Frames at 0, 1 and 2 seconds, and how many passes each drew.
fn three_frames(gpu: &Gpu, s: &mut Scene) -> (Vec<usize>, Vec<Frame>) {
    let mut counts = Vec::new();
    let mut frames = Vec::new();
    for i in 0..3 {
        s.set_time(i as f32);
        frames.push(s.render(gpu).expect("frame"));
        counts.push(s.passes_drawn().len());
    }
    (counts, frames)
}

/// Over a sequence of frames, maps that show a moving object are drawn again every frame;
/// maps of a scene where nothing moves are drawn for the first frame only.
#[test]
fn moving_objects_redraw_the_maps_that_show_them_and_still_scenes_keep_theirs() {
    let Some(gpu) = gpu() else { return };
    let per_frame = |name: &str| {
        three_frames(
            gpu,
            &mut load(gpu, &passes_scene(name), &Default::default()),
        )
    };
    let (moving, frames) = per_frame("mirror_balls_moving");
    assert_eq!(moving, [4, 4, 4]);
    assert!(
        differing(&frames[0], &frames[1]) > 100,
        "the cube did not move"
    );
    let (still, frames) = per_frame("mirror_balls");
    assert_eq!(still, [4, 0, 0]);
    assert_eq!(frames[0].to_rgba8(), frames[2].to_rgba8());
}

#[test]
fn a_map_no_visible_object_samples_is_not_drawn() {
    let Some(gpu) = gpu() else { return };
    let mut s = load(gpu, &passes_scene("unseen_map"), &Default::default());
    assert_eq!(s.report.passes, ["ball cube map 6 × 64²"]);
    s.render(gpu).expect("frame");
    assert!(s.passes_drawn().is_empty(), "{:?}", s.passes_drawn());
    // Turned to face the ball, the frame needs its map.
    let mut camera = s.file.camera;
    camera.target = (0.0, 0.0, 8.0);
    camera.position = (0.0, 0.5, 3.0);
    s.set_camera(camera);
    s.render(gpu).expect("frame");
    assert_eq!(s.passes_drawn(), ["ball cube map 6 × 64²"]);
}

#[test]
fn a_dynamic_map_shows_the_other_objects_and_each_bounce_adds_a_reflection() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let frame = |edit: &dyn Fn(&str) -> String| {
        let path = variant(dir.path(), edit);
        load(gpu, &path, &outside()).render(gpu).expect("frame")
    };
    let dynamic = frame(&|t| t.to_string());
    // Static sky maps instead: the balls no longer show the box and each other.
    let sky = frame(&|t| {
        t.replace(
            "Rendered(CubeFrom(object: \"left\", size: 128, depth: 1))",
            "Procedural(Sky(size: 128))",
        )
        .replace(
            "Rendered(CubeFrom(object: \"right\", size: 128, depth: 1))",
            "Procedural(Sky(size: 128))",
        )
    });
    assert!(
        differing(&dynamic, &sky) > 200,
        "{} pixels differ",
        differing(&dynamic, &sky)
    );
    // Depth 0: the ball seen in the other one shows the clear colour, a disc of black.
    let depth0 = frame(&|t| t.replace("depth: 1", "depth: 0"));
    let d = differing(&dynamic, &depth0);
    assert!(d > 20, "depth 0 and 1 differ in {d} pixels");
    let depth2 = frame(&|t| t.replace("depth: 1", "depth: 2"));
    assert!(
        differing(&dynamic, &depth2) < d,
        "a third bounce changes less than the second"
    );
}

/// With nothing but the sky around it, a ball's dynamic map is the sky box seen from its centre:
/// the frame is the one a static map of the same sky gives (faces in GL's orientations, the
/// right way up: a flipped or rotated face shows the ground in the sky).
#[test]
fn a_dynamic_map_of_the_sky_alone_gives_the_static_maps_frame() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let effects = at_root().join("effects");
    let frame = |texture: &str| {
        let text = format!(
            r#"Scene(
                output: (width: 128, height: 128),
                camera: (position: (0.0, 0.6, 3.0), target: (0.0, 0.0, 0.0)),
                skybox: (effect: "{e}/skybox.ron", texture: Procedural(Sky(size: 128))),
                objects: [(name: "ball", mesh: Sphere(radius: 1.0, segments: 48, rings: 24),
                           effect: "{e}/cube_envmap_perpixel.ron", textures: {{ 0: {texture} }})],
            )"#,
            e = effects.display()
        );
        let path = write_scene(dir.path(), "sky.ron", &text);
        load(gpu, &path, &outside()).render(gpu).expect("frame")
    };
    let dynamic = frame("Rendered(CubeFrom(object: \"ball\", size: 128))");
    let fixed = frame("Procedural(Sky(size: 128))");
    // The map is the sky box resampled into the faces, with a mip chain made on the GPU as the
    // static map's is made on the CPU: a few levels of difference at most (eprintln'd below).
    // Without the chain, 863 pixels differed by more than 8 levels; with a face flipped, 3481
    // by more than 48.
    eprintln!(
        "dynamic against static sky map: {} pixels differ by more than 8 levels, {} by more than 48",
        differing(&dynamic, &fixed),
        differing_by(&dynamic, &fixed, 48)
    );
    assert!(
        differing(&dynamic, &fixed) < 128 * 128 / 100,
        "{} pixels differ by more than 8 levels",
        differing(&dynamic, &fixed)
    );
    let d = differing_by(&dynamic, &fixed, 48);
    assert!(
        d < 128 * 128 / 100,
        "{d} of {} pixels differ by more than 48 levels",
        128 * 128
    );
}

/// A view's texture maps like a 2D image (v = 0 at the bottom): a monitor facing the camera,
/// showing a view that looks along the horizon, has the sky at its top and the ground at its
/// bottom. Turned away from the monitor, the frame draws no pass.
#[test]
fn a_view_is_drawn_the_right_way_up_and_only_while_seen() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let effects = at_root().join("effects");
    let text = format!(
        r#"Scene(
            output: (width: 64, height: 64),
            camera: (position: (0.0, 0.0, 2.5), target: (0.0, 0.0, 0.0)),
            skybox: (effect: "{e}/skybox.ron", texture: Procedural(Sky(size: 64))),
            objects: [(name: "monitor", mesh: Plane(size: 2.0, repeat: 1.0), effect: "{e}/texture.ron",
                       textures: {{ 0: Rendered(View(camera: (position: (0.0, 1.0, 10.0), target: (0.0, 1.0, 0.0)),
                                                     size: (64, 64))) }})],
        )"#,
        e = effects.display()
    );
    let path = write_scene(dir.path(), "monitor.ron", &text);
    let mut s = load(gpu, &path, &outside());
    let frame = s.render(gpu).expect("frame");
    assert_eq!(s.passes_drawn(), ["view 64×64"]);
    s.render(gpu).expect("frame");
    assert!(s.passes_drawn().is_empty(), "kept: {:?}", s.passes_drawn());
    let at = |x: u32, y: u32| frame.linear(x, y).expect("pixel");
    let (top, bottom) = (at(32, 16), at(32, 48));
    assert!(
        top[2] > top[0] && top[2] > top[1],
        "the monitor's top is not sky: {top:?}"
    );
    assert!(
        bottom[2] < bottom[1],
        "the monitor's bottom is not ground: {bottom:?}"
    );
    let mut camera = s.file.camera;
    camera.target = (0.0, 0.0, 10.0);
    s.set_camera(camera);
    s.render(gpu).expect("frame");
    assert!(s.passes_drawn().is_empty(), "{:?}", s.passes_drawn());
}

#[test]
fn dynamic_maps_give_the_same_frame_via_wgsl_and_spirv() {
    let Some(gpu) = gpu() else { return };
    let path = passes_scene("mirror_balls");
    let wgsl = load(gpu, &path, &Default::default())
        .render(gpu)
        .expect("frame");
    let spirv_options = scene::Options {
        via: Via::Spirv,
        ..Default::default()
    };
    let spirv = load(gpu, &path, &spirv_options).render(gpu).expect("frame");
    assert_eq!(differing(&wgsl, &spirv), 0);
}

#[test]
fn a_cube_map_of_an_unknown_object_or_of_itself_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let refused = |edit: &dyn Fn(&str) -> String| -> String {
        let path = variant(dir.path(), edit);
        match scene::SceneFile::read(&path) {
            Ok(_) => panic!("accepted"),
            Err(e) => e.to_string(),
        }
    };
    let e = refused(&|t| t.replace("CubeFrom(object: \"left\"", "CubeFrom(object: \"nobody\""));
    assert!(e.contains("`nobody`, which the scene does not have"), "{e}");
    let e = refused(&|t| {
        t.replace(
            "size: 128, depth: 1))",
            "size: 128, depth: 1, exclude_self: false))",
        )
    });
    assert!(e.contains("set `exclude_self: true`"), "{e}");
    let e = refused(&|t| t.replace("size: 128, depth: 1", "size: 0, depth: 1"));
    assert!(e.contains("sizes are 1 to 4096"), "{e}");
}

/// Hard case: two mirrors facing each other exactly, at every depth up to the limit. Each
/// frame stays finite (an RGBA32F frame, where a NaN would show), the passes drawn are bounded
/// by the depth (two maps, depth + 1 bounces), and the bounces converge: each adds less than
/// the one before, and the last adds next to nothing.
#[test]
fn stability_facing_mirrors_converge_and_stay_finite_at_every_depth() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let float = float_outside();
    let mut frames = Vec::new();
    for depth in 0..=effectc_runtime::scene::MAX_DEPTH {
        let path = variant(dir.path(), |t| {
            t.replace("depth: 1", &format!("depth: {depth}"))
        });
        let mut s = load(gpu, &path, &float);
        let frame = s.render(gpu).expect("frame");
        assert_eq!(
            s.passes_drawn().len() as u32,
            2 * (depth + 1),
            "depth {depth}"
        );
        let effectc_runtime::Pixels::Rgba32F(p) = &frame.pixels else {
            panic!("a float frame")
        };
        assert!(
            p.iter().all(|v| v.is_finite()),
            "depth {depth}: a pixel is not finite"
        );
        frames.push(frame);
    }
    let change: Vec<usize> = frames
        .windows(2)
        .map(|w| differing_by(&w[0], &w[1], 2))
        .collect();
    eprintln!("pixels each bounce changes (depth 0→1, 1→2, …): {change:?}");
    assert!(change[0] > 0, "the first bounce changes nothing");
    assert!(
        change.windows(2).all(|w| w[1] <= w[0]),
        "a bounce changes more than the one before: {change:?}"
    );
    assert!(
        change[change.len() - 1] <= 2,
        "the last bounce still changes: {change:?}"
    );
}

/// Hard case: an object exactly on the edge and on the corner of a dynamic cube map's faces
/// (the directions (1, 1, 0) and (1, 1, 1) from its centre) is drawn into each face it
/// touches: the ball's reflection has no hole of the clear colour at the seams, and no seam
/// between faces shows the clear colour either.
#[test]
fn stability_an_object_on_a_cube_face_edge_and_corner_leaves_no_hole() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let effects = at_root().join("effects");
    for at in ["(1.2, 1.2, 0.0)", "(1.0, 1.0, 1.0)"] {
        let text = format!(
            r#"Scene(
                output: (width: 128, height: 128),
                clear: (1.0, 0.0, 1.0, 1.0),
                camera: (position: (1.5, 1.5, 3.0), target: (0.0, 0.0, 0.0)),
                skybox: (effect: "{e}/skybox.ron", texture: Procedural(Sky(size: 64))),
                objects: [
                    (name: "ball", mesh: Sphere(radius: 0.8, segments: 48, rings: 24),
                     effect: "{e}/cube_envmap_perpixel.ron",
                     textures: {{ 0: Rendered(CubeFrom(object: "ball", size: 64)) }}),
                    (name: "box", mesh: Cube(size: 0.5), effect: "{e}/texture.ron",
                     textures: {{ 0: Procedural(UvTest(size: 64, cells: 4)) }},
                     transform: (translation: {at})),
                ],
            )"#,
            e = effects.display()
        );
        let path = write_scene(dir.path(), "edge.ron", &text);
        let frame = load(gpu, &path, &outside()).render(gpu).expect("frame");
        // The clear colour is magenta, which neither the sky nor the box has.
        let holes = frame
            .to_rgba8()
            .chunks(4)
            .filter(|p| p[0] > 200 && p[1] < 40 && p[2] > 200)
            .count();
        assert_eq!(
            holes, 0,
            "the box at {at}: {holes} pixels show the clear colour"
        );
    }
}

/// Hard case: an object nearer a dynamic map's centre than the map's near plane (the scene
/// camera's `near`) is clipped in the map, not drawn wrong: the frame renders, finite, and
/// equals the frame without that object (all of it is inside the near plane).
#[test]
fn stability_an_object_inside_a_maps_near_plane_is_clipped() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let effects = at_root().join("effects");
    let frame = |extra: &str| {
        let text = format!(
            r#"Scene(
                output: (width: 96, height: 96),
                camera: (position: (0.0, 0.5, 3.0), target: (0.0, 0.0, 0.0), near: 0.1),
                skybox: (effect: "{e}/skybox.ron", texture: Procedural(Sky(size: 64))),
                objects: [
                    (name: "ball", mesh: Sphere(radius: 0.8, segments: 32, rings: 16),
                     effect: "{e}/cube_envmap_perpixel.ron",
                     textures: {{ 0: Rendered(CubeFrom(object: "ball", size: 64)) }}),
                    {extra}
                ],
            )"#,
            e = effects.display()
        );
        let path = write_scene(dir.path(), "near.ron", &text);
        load(gpu, &path, &float_outside())
            .render(gpu)
            .expect("frame")
    };
    // A box of 0.04 around the centre: inside the ball (hidden in the frame) and inside the
    // map's near plane at 0.1 (clipped out of every face).
    let with = frame(&format!(
        r#"(name: "speck", mesh: Cube(size: 0.04), effect: "{}/texture.ron",
            textures: {{ 0: Procedural(UvTest(size: 16, cells: 2)) }})"#,
        effects.display()
    ));
    let without = frame("");
    let effectc_runtime::Pixels::Rgba32F(p) = &with.pixels else {
        panic!("a float frame")
    };
    assert!(p.iter().all(|v| v.is_finite()));
    assert_eq!(differing_by(&with, &without, 0), 0);
}

/// `shadowed_plane.ron` with the ground's and the box's unit 1 replaced by `unit1`, and the
/// light at `light`, written where its effects still resolve.
fn shadow_variant(dir: &Path, unit1: &str, light: &str, box_too: bool) -> PathBuf {
    let text = std::fs::read_to_string(passes_scene("shadowed_plane")).expect("scene");
    let here = at_root().join("effects/scenes/passes");
    let mut text = text
        .replace(
            "Rendered(DepthFrom(light: 0, size: 1024, fov_y: 80.0))",
            unit1,
        )
        .replace("(position: (2.5, 5.0, 1.5))", light)
        .replace(
            "\"effects/shadowed.ron\"",
            &format!("\"{}/effects/shadowed.ron\"", here.display()),
        );
    if !box_too {
        let start = text
            .find("        (\n            name: \"box\"")
            .expect("the box");
        let end = text[start..].find("        ),\n").expect("its end") + start + 11;
        text.replace_range(start..end, "");
    }
    write_scene(dir, "shadow.ron", &text)
}

/// A depth texture at the far plane everywhere: nothing in shadow.
const NO_SHADOW: &str =
    "Depth(Procedural(Checker(size: 4, squares: 1, a: (1.0, 1.0, 1.0), b: (1.0, 1.0, 1.0))))";

#[test]
fn a_shadow_map_darkens_the_ground_behind_the_box_and_is_drawn_once() {
    let Some(gpu) = gpu() else { return };
    let mut s = load(gpu, &passes_scene("shadowed_plane"), &Default::default());
    assert_eq!(s.report.passes, ["shadow map 1024²"]);
    let shadowed = s.render(gpu).expect("frame");
    assert_eq!(s.passes_drawn(), ["shadow map 1024²"]);
    s.render(gpu).expect("frame");
    assert!(s.passes_drawn().is_empty(), "{:?}", s.passes_drawn());
    let dir = tempfile::tempdir().expect("temp dir");
    let light = "(position: (2.5, 5.0, 1.5))";
    let unshadowed = load(
        gpu,
        &shadow_variant(dir.path(), NO_SHADOW, light, true),
        &outside(),
    )
    .render(gpu)
    .expect("frame");
    // The shadow: ground pixels darker than without the map, and none lighter.
    let (a, b) = (shadowed.to_rgba8(), unshadowed.to_rgba8());
    let darker = a
        .chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| u16::from(x[1]) + 30 < u16::from(y[1]))
        .count();
    let lighter = a
        .chunks(4)
        .zip(b.chunks(4))
        .filter(|(x, y)| u16::from(x[1]) > u16::from(y[1]) + 2)
        .count();
    assert!(darker > 150, "{darker} pixels in shadow");
    assert_eq!(lighter, 0, "{lighter} pixels lighter with the shadow map");
}

/// Hard case: shadow bias at a grazing light. A light 0.6 above a flat ground, six away: the
/// ground alone casts into its own map at a grazing angle, and the bias keeps it from shadowing
/// itself (acne): the frame is the one without any shadow, to within a few pixels at the far
/// edge of the map.
#[test]
fn stability_a_grazing_light_gives_no_shadow_acne() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    let light = "(position: (5.0, 1.2, 0.0))";
    let map = "Rendered(DepthFrom(light: 0, size: 1024, fov_y: 80.0))";
    let with_map = load(
        gpu,
        &shadow_variant(dir.path(), map, light, false),
        &outside(),
    )
    .render(gpu)
    .expect("frame");
    let without = load(
        gpu,
        &shadow_variant(dir.path(), NO_SHADOW, light, false),
        &outside(),
    )
    .render(gpu)
    .expect("frame");
    let acne = differing_by(&with_map, &without, 12);
    assert!(
        acne < 256 * 192 / 200,
        "{acne} pixels of the ground shadow themselves at a grazing light"
    );
}

#[test]
fn light_maps_are_baked_once_and_hold_the_lamps_light() {
    let Some(gpu) = gpu() else { return };
    let mut s = load(gpu, &passes_scene("light_room"), &Default::default());
    assert_eq!(
        s.report.passes,
        [
            "floor light map 128²",
            "back wall light map 128²",
            "left wall light map 128²",
            "right wall light map 128²",
            "box light map 192²"
        ]
    );
    let (counts, frames) = three_frames(gpu, &mut s);
    // Nothing moves: baked on the first frame, kept after.
    assert_eq!(counts, [5, 0, 0]);
    assert_eq!(frames[0].to_rgba8(), frames[2].to_rgba8());

    // The lamps' light is in the maps: moved, the room is lit differently; and every map
    // gets its own light (a white map would show the base textures as they are).
    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(passes_scene("light_room")).expect("scene");
    let effects = at_root().join("effects");
    let frame = |edit: &dyn Fn(&str) -> String| {
        let text = edit(&text).replace("\"../../", &format!("\"{}/", effects.display()));
        let path = write_scene(dir.path(), "room.ron", &text);
        load(gpu, &path, &outside()).render(gpu).expect("frame")
    };
    let moved = frame(&|t| t.replace("(position: (-1.2, 2.4, 0.8)", "(position: (1.2, 2.4, 0.8)"));
    assert!(
        differing(&frames[0], &moved) > 2000,
        "{} pixels differ",
        differing(&frames[0], &moved)
    );
    let white = frame(&|t| {
        let mut out = String::new();
        for line in t.lines() {
            if line.trim_start().starts_with("1: Rendered(LightMap(") {
                out.push_str("                1: Procedural(Checker(size: 4, squares: 1, a: (1.0, 1.0, 1.0), b: (1.0, 1.0, 1.0))),\n");
            } else {
                out.push_str(line);
                out.push('\n');
            }
        }
        out
    });
    assert!(differing(&frames[0], &white) > 10_000);
}

#[test]
fn gloss_maps_shadow_variant_darkens_behind_the_casters_and_nowhere_lightens() {
    let Some(gpu) = gpu() else { return };
    let mut s = load(gpu, &passes_scene("shadowed_gloss"), &Default::default());
    assert_eq!(s.report.passes, ["shadow map 1024²"]);
    let shadowed = s.render(gpu).expect("frame");
    // Without the shadow map on unit 2 the variant is gloss_map's plain one.
    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(passes_scene("shadowed_gloss")).expect("scene");
    let effects = at_root().join("effects");
    let plain: String = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("2: Rendered(DepthFrom("))
        .map(|l| format!("{l}\n"))
        .collect::<String>()
        .replace("\"../../", &format!("\"{}/", effects.display()));
    let path = write_scene(dir.path(), "plain.ron", &plain);
    let mut p = load(gpu, &path, &outside());
    assert!(p.report.passes.is_empty(), "{:?}", p.report.passes);
    let unshadowed = p.render(gpu).expect("frame");
    assert!(
        differing(&shadowed, &unshadowed) > 300,
        "{} pixels differ",
        differing(&shadowed, &unshadowed)
    );
    let (a, b) = (shadowed.to_rgba8(), unshadowed.to_rgba8());
    let lighter = a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .filter(|(x, y)| (0..3).any(|c| x[c] > y[c].saturating_add(2)))
        .count();
    assert_eq!(lighter, 0, "a shadow never adds light");
}
