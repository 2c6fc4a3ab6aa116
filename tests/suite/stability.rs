//! Hard cases that must stay numerically stable (every test name contains `stability`):
//! frames rendered to RGBA32F with no NaN or infinity, continuity where the geometry is
//! continuous, and agreement with the CPU reference; and property tests of the CPU math.

use std::path::PathBuf;

use effectc_runtime::mesh::{Mesh, MeshSource, TexGen, texgen_uv};
use effectc_runtime::scene::{Camera, SceneFile};
use effectc_runtime::{Frame, Scene, cube, reference, scene};
use glam::{DVec3, Vec3};
use proptest::prelude::*;

use crate::accuracy::{assert_finite, float_options};
use crate::common::at_root;
use crate::render::{flip_frames, gpu};

fn scene_path(name: &str) -> PathBuf {
    at_root().join(format!("effects/scenes/{name}.ron"))
}

fn read(name: &str) -> SceneFile {
    SceneFile::read(&scene_path(name)).expect("scene")
}

/// The GPU frame (RGBA32F) and the reference frame of a scene file.
fn both(name: &str, file: &SceneFile, size: u32) -> Option<(Frame, Frame)> {
    both_against(name, file, file, size)
}

/// The GPU frame of `file` and the reference frame of `truth` (the same scene with an effect
/// the reference models).
fn both_against(
    name: &str,
    file: &SceneFile,
    truth: &SceneFile,
    size: u32,
) -> Option<(Frame, Frame)> {
    let gpu = gpu()?;
    let path = scene_path(name);
    let frame = Scene::from_file(gpu, file.clone(), &path, &float_options(size, size))
        .and_then(|mut s| s.render(gpu))
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let truth = reference::render(
        truth,
        &path,
        &reference::Options {
            samples: 8,
            width: Some(size),
            height: Some(size),
            allow_outside: true,
            // The hard cases are judged against the ideal, not the tessellated scene.
            ideal_shapes: true,
        },
    )
    .unwrap_or_else(|e| panic!("{name}: {e}"));
    Some((frame, truth))
}

fn look(position: DVec3, dir: DVec3, up: Vec3) -> Camera {
    let p = position.as_vec3();
    let d = dir.as_vec3();
    Camera {
        position: (p.x, p.y, p.z),
        target: (0.0, 0.0, 0.0),
        direction: Some((d.x, d.y, d.z)),
        up: (up.x, up.y, up.z),
        fov_y: 60.0,
        near: 0.05,
        far: 100.0,
    }
}

/// An up vector not parallel to `d`.
fn up_for(d: DVec3) -> Vec3 {
    if d.normalize().y.abs() > 0.9 {
        Vec3::Z
    } else {
        Vec3::Y
    }
}

const AXES: [DVec3; 6] = [
    DVec3::X,
    DVec3::NEG_X,
    DVec3::Y,
    DVec3::NEG_Y,
    DVec3::Z,
    DVec3::NEG_Z,
];

fn edges_and_corners() -> Vec<DVec3> {
    let mut v = Vec::new();
    for a in [-1.0, 1.0] {
        for b in [-1.0, 1.0] {
            v.push(DVec3::new(a, b, 0.0));
            v.push(DVec3::new(a, 0.0, b));
            v.push(DVec3::new(0.0, a, b));
            for c in [-1.0, 1.0] {
                v.push(DVec3::new(a, b, c));
            }
        }
    }
    v
}

/// The skybox looked at along `dirs`: finite, and within the agreement bound of the reference.
fn skybox_along(dirs: &[DVec3]) {
    let mut file = read("skybox");
    for &d in dirs {
        file.camera = look(DVec3::new(3.0, -2.0, 1.0), d, up_for(d));
        let Some((frame, truth)) = both("skybox", &file, 96) else {
            return;
        };
        assert_finite(&frame, &format!("skybox along {d}"));
        let (mean, _) = flip_frames(&truth, &frame);
        // Measured 0.004–0.013 along the axes and most edges and corners, 0.022 along (0, 1, −1)
        // and 0.026 along (1, 1, 0), where two faces' white labels meet at the frame's centre
        // (frames store the shaders' output: the faces' darker colours are no longer lifted by
        // an sRGB encode, so a label edge a pixel off weighs more in FLIP).
        assert!(
            mean < 0.035,
            "skybox along {d}: FLIP {mean} against the reference"
        );
    }
}

#[test]
fn skybox_stability_camera_exactly_along_each_axis() {
    skybox_along(&AXES);
}

#[test]
fn skybox_stability_along_cube_edges_and_corners() {
    // Where two or three faces meet at the frame centre, face selection ties; the frame must
    // still be continuous there, as the reference is.
    skybox_along(&edges_and_corners());
}

#[test]
fn cube_envmap_stability_camera_along_axes_edges_and_corners() {
    let mut file = read("cube_envmap_perpixel");
    let mut dirs = AXES.to_vec();
    dirs.extend(edges_and_corners());
    for d in dirs {
        let eye = d.normalize() * 3.2;
        file.camera = look(eye, -eye, up_for(d));
        let Some((frame, truth)) = both("cube_envmap_perpixel", &file, 48) else {
            return;
        };
        assert_finite(&frame, &format!("cube_envmap from {d}"));
        let (mean, _) = flip_frames(&truth, &frame);
        assert!(
            mean < 0.06,
            "cube_envmap from {d}: FLIP {mean} against the reference"
        );
    }
}

#[test]
fn sphere_map_stability_at_the_singular_direction_and_the_rim() {
    // r = (0, 0, -1), reflected straight away from the viewer: m = 0 in uv = r.xy / m + 0.5.
    let uv = reference::sphere_map_uv(DVec3::new(0.0, 0.0, -1.0));
    assert!(uv.is_finite() && (0.0..=1.0).contains(&uv.x) && (0.0..=1.0).contains(&uv.y));
    for e in [1e-3, 1e-6, 1e-9, 1e-12, 1e-15] {
        let uv = reference::sphere_map_uv(DVec3::new(e, -e, -1.0).normalize());
        assert!(
            uv.is_finite() && (uv - glam::DVec2::splat(0.5)).length() <= 0.5 + 1e-9,
            "{e}: {uv}"
        );
    }
    // On the GPU: a ball filling the view has grazing silhouettes all round, where the
    // reflection approaches the singular direction; the effect clamps m.
    let mut file = read("sphere_envmap");
    file.objects[0].mesh = MeshSource::Sphere {
        radius: 1.0,
        segments: 96,
        rings: 48,
    };
    file.objects[0].transform = Default::default();
    file.camera = look(DVec3::new(0.0, 0.0, 2.2), DVec3::NEG_Z, Vec3::Y);
    let Some((frame, truth)) = both("sphere_envmap", &file, 64) else {
        return;
    };
    assert_finite(&frame, "sphere map at the rim");
    let (mean, _) = flip_frames(&truth, &frame);
    assert!(mean < 0.06, "sphere map: FLIP {mean} against the reference");
}

#[test]
fn spherical_texgen_stability_at_the_poles() {
    // z / |p| is exactly ±1 at a pole, and may round to 1 + ε just beside it: asin would be
    // NaN without the clamp.
    let mut rounded_over = 0;
    for i in 1..2000 {
        let p = Vec3::new(i as f32 * 1e-7, 0.0, 1.0 - i as f32 * 3e-8);
        if p.z / p.length() > 1.0 {
            rounded_over += 1;
        }
        let mut m = Mesh {
            positions: vec![p, Vec3::X, Vec3::Y],
            indices: vec![0, 1, 2],
            ..Default::default()
        };
        m.generate_texcoords(TexGen::Spherical, true);
        assert!(
            m.texcoords
                .expect("uv")
                .iter()
                .all(|uv| uv.is_finite() && (0.0..=1.0).contains(&uv.y))
        );
    }
    for z in [1.0f32, -1.0] {
        let mut m = Mesh {
            positions: vec![
                Vec3::new(0.0, 0.0, z),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            indices: vec![0, 1, 2],
            ..Default::default()
        };
        m.generate_texcoords(TexGen::Spherical, true);
        let uv = m.texcoords.expect("uv");
        assert!(uv.iter().all(|t| t.is_finite()));
        assert_eq!(uv[0].y, if z > 0.0 { 1.0 } else { 0.0 });
    }
    eprintln!("{rounded_over} of 1999 points beside the pole have z / |p| > 1 in f32");
    // On the GPU, looking straight down at the pole of the texgen effect.
    let mut file = read("texgen_spherical");
    file.camera = look(DVec3::new(0.0, 0.0, 2.6), DVec3::NEG_Z, Vec3::Y);
    let Some((frame, truth)) = both("texgen_spherical", &file, 64) else {
        return;
    };
    assert_finite(&frame, "texgen at the pole");
    let (mean, _) = flip_frames(&truth, &frame);
    assert!(
        mean < 0.08,
        "texgen at the pole: FLIP {mean} against the reference"
    );
}

#[test]
fn texgen_stability_atan_of_zero_at_a_pole_vertex() {
    // A vertex exactly on the axis: atan(0, 0) gives u = 0.5 regardless of the triangle; the
    // seam fix gives it the mean u of the triangle's other corners instead, per triangle.
    let ring: Vec<Vec3> = (0..8)
        .map(|i| {
            let a = i as f32 / 8.0 * std::f32::consts::TAU - std::f32::consts::PI + 0.1;
            Vec3::new(a.cos(), a.sin(), 0.5)
        })
        .collect();
    let mut positions = vec![Vec3::new(0.0, 0.0, 1.0)];
    positions.extend(&ring);
    let indices: Vec<u32> = (0..8u32)
        .flat_map(|i| [0, 1 + i, 1 + (i + 1) % 8])
        .collect();
    let mut m = Mesh {
        positions,
        indices,
        ..Default::default()
    };
    m.generate_texcoords(TexGen::Spherical, true);
    let uv = m.texcoords.as_ref().expect("uv");
    for t in m.indices.chunks_exact(3) {
        let us: Vec<f32> = t.iter().map(|&i| uv[i as usize].x).collect();
        assert!(us.iter().all(|u| u.is_finite()));
        let span = us.iter().cloned().fold(f32::MIN, f32::max)
            - us.iter().cloned().fold(f32::MAX, f32::min);
        assert!(
            span <= 1.0 / 8.0 + 1e-5,
            "a pole triangle spans {span} of the texture"
        );
    }
}

/// Mean absolute difference (linear RGB) of each column of the frame against the reference.
fn column_errors(frame: &Frame, truth: &Frame) -> Vec<f32> {
    (0..frame.width)
        .map(|x| {
            let mut sum = 0.0;
            for y in 0..frame.height {
                let (a, b) = (
                    frame.linear(x, y).unwrap_or_default(),
                    truth.linear(x, y).unwrap_or_default(),
                );
                sum += (0..3).map(|c| (a[c] - b[c]).abs()).sum::<f32>();
            }
            sum / frame.height as f32
        })
        .collect()
}

/// How much worse than `fixed` the `broken` frame is against the same reference, summed over
/// the columns. Both frames share the GPU's filtering error (trilinear blurs thin lines the
/// reference keeps sharp), which the difference cancels; what remains is the artifact. (In a
/// column or two of the streak the broken frame can be closer by chance, so columns are
/// summed, not judged one by one.)
fn excess(broken: &[f32], fixed: &[f32]) -> f32 {
    broken.iter().zip(fixed).map(|(b, f)| b - f).sum()
}

#[test]
fn cylinder_seam_stability_with_and_without_vertex_duplication() {
    // The runtime's CPU texgen on a cylinder seen across its seam: without the duplication the
    // straddling triangles sweep the texture backwards (a streak); with it, nothing shows.
    let mut file = read("texgen_cylindrical");
    let o = &mut file.objects[0];
    o.effect = "../texture.ron".into();
    o.uniforms.clear();
    o.texgen = Some(TexGen::Cylindrical { height: 2.0 });
    let mut errors = Vec::new();
    let mut fixed_flip = 0.0;
    for fix in [false, true] {
        file.objects[0].seam_fix = fix;
        let Some((frame, truth)) = both("texgen_cylindrical", &file, 96) else {
            return;
        };
        assert_finite(&frame, "cylinder seam");
        errors.push(column_errors(&frame, &truth));
        fixed_flip = flip_frames(&truth, &frame).0;
    }
    let worse = excess(&errors[0], &errors[1]);
    eprintln!(
        "seam without duplication: {worse:.4} more error (column means, summed); with it FLIP {fixed_flip:.4}"
    );
    // Measured: 0.26 more error without; FLIP 0.045 with (at 96 × 96 edges weigh more than
    // in the 256 × 256 agreement test's 0.024).
    assert!(
        worse > 0.15,
        "the seam should show without the duplication: {worse}"
    );
    assert!(
        fixed_flip < 0.06,
        "with it the frame agrees with the reference: {fixed_flip}"
    );
}

#[test]
fn mip_spike_stability_along_the_seam() {
    // u computed per fragment jumps from 1 to 0 between neighbouring pixels at the seam; the
    // derivative is huge there and the GPU picks the coarsest mip level, drawing a line of the
    // texture's average colour (tests/data/seam_naive). The library's texgen_cylindrical
    // samples with explicit gradients of a u whose jump is elsewhere: no line.
    let fixed = read("texgen_cylindrical");
    let mut naive = fixed.clone();
    naive.objects[0].effect = at_root()
        .join("tests/data/seam_naive/effect.ron")
        .to_string_lossy()
        .into_owned();
    let mut errors = Vec::new();
    let mut fixed_flip = 0.0;
    for file in [&naive, &fixed] {
        let Some((frame, truth)) = both_against("texgen_cylindrical", file, &fixed, 96) else {
            return;
        };
        assert_finite(&frame, "seam");
        errors.push(column_errors(&frame, &truth));
        fixed_flip = flip_frames(&truth, &frame).0;
    }
    let worse = excess(&errors[0], &errors[1]);
    eprintln!(
        "per-fragment atan without gradients: {worse:.4} more error (column means, summed); with them FLIP {fixed_flip:.4}"
    );
    // Measured: 0.14 more error without; FLIP 0.043 with.
    assert!(
        worse > 0.08,
        "the mip spike should show without explicit gradients: {worse}"
    );
    assert!(
        fixed_flip < 0.06,
        "with them the frame agrees with the reference: {fixed_flip}"
    );
}

#[test]
fn degenerate_geometry_stability_zero_normals_and_degenerate_triangles() {
    let Some(gpu) = gpu() else { return };
    let dir = tempfile::tempdir().expect("temp dir");
    // Two real triangles, one with all three corners equal, one collinear; zero normals.
    std::fs::write(
        dir.path().join("bad.obj"),
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv 0 0 0\nv 2 2 0\n\
         vn 0 0 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
         f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\nf 5/1/1 5/1/1 5/1/1\nf 1/1/1 5/2/1 6/3/1\n",
    )
    .expect("obj");
    for effect in ["cube_envmap_perpixel", "gloss_map", "texture"] {
        let mut file = read("showcase");
        file.skybox = None;
        file.objects.truncate(1);
        let o = &mut file.objects[0];
        o.mesh = MeshSource::Obj(dir.path().join("bad.obj").to_string_lossy().into_owned());
        o.effect = format!("../{effect}.ron");
        o.transform = Default::default();
        if effect != "cube_envmap_perpixel" {
            o.textures.insert(
                0,
                scene::TextureSource::Procedural(effectc_runtime::texture::Procedural::Grid {
                    size: 32,
                    cells: 4,
                }),
            );
        }
        file.camera = look(DVec3::new(0.0, 0.0, 3.0), DVec3::NEG_Z, Vec3::Y);
        let frame = Scene::from_file(gpu, file, &scene_path("showcase"), &float_options(32, 32))
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{effect}: {e}"));
        assert_finite(&frame, effect);
    }
}

#[test]
fn texcoord_stability_at_ten_thousand_repeats() {
    // 10⁴ repeats of a 64-texel checker: at u ≈ 10⁴ an f32 keeps about 10 bits for the
    // position inside a repeat, and interpolated coordinates snap to a coarse lattice. Keeping
    // each cell's coordinates small (reduce_texcoords, after subdividing) restores it.
    let mut file = read("checker_horizon");
    let o = &mut file.objects[0];
    o.mesh = MeshSource::Plane {
        size: 2.0e4,
        repeat: 1.0e4,
        segments: 1,
    };
    o.transform = Default::default();
    o.textures.insert(
        0,
        scene::TextureSource::Procedural(effectc_runtime::texture::Procedural::Checker {
            size: 256,
            squares: 16,
            a: (0.9, 0.9, 0.9),
            b: (0.05, 0.05, 0.05),
        }),
    );
    // Looking straight down at the far corner, where u and v are near 10⁴.
    file.camera = look(DVec3::new(9999.3, 9999.3, 0.8), DVec3::NEG_Z, Vec3::Y);
    let mut errors = Vec::new();
    for (segments, reduce) in [(1, false), (200, true)] {
        file.objects[0].mesh = MeshSource::Plane {
            size: 2.0e4,
            repeat: 1.0e4,
            segments,
        };
        file.objects[0].reduce_texcoords = reduce;
        let Some((frame, truth)) = both("checker_horizon", &file, 64) else {
            return;
        };
        assert_finite(&frame, "10⁴ repeats");
        errors.push(flip_frames(&truth, &frame).0);
    }
    eprintln!(
        "FLIP at 10⁴ repeats: as is {:.4}, reduced {:.4}",
        errors[0], errors[1]
    );
    // Measured 0.062 against 0.023 since frames store the shaders' output (was over 3×).
    assert!(
        errors[0] > 2.5 * errors[1],
        "precision loss should show: {errors:?}"
    );
    assert!(
        errors[1] < 0.05,
        "reduced coordinates agree with the reference: {errors:?}"
    );
}

#[test]
fn skybox_stability_with_the_camera_a_million_units_away() {
    // RotationOnly: the translation is removed before the GPU sees it, so a camera at 10⁶
    // renders the same frame as one at the origin, bit for bit.
    let Some(gpu) = gpu() else { return };
    let mut frames = Vec::new();
    for eye in [
        DVec3::ZERO,
        DVec3::splat(1.0e6),
        DVec3::new(-1.0e6, 3.0e5, 7.0),
    ] {
        let mut file = read("skybox");
        file.camera = look(eye, DVec3::new(1.0, 0.3, -0.6), Vec3::Y);
        let frame = Scene::from_file(gpu, file, &scene_path("skybox"), &float_options(48, 48))
            .and_then(|mut s| s.render(gpu))
            .expect("renders");
        assert_finite(&frame, "skybox far away");
        frames.push(frame);
    }
    assert!(
        frames[0].pixels == frames[1].pixels && frames[0].pixels == frames[2].pixels,
        "the sky moved with the camera"
    );
}

#[test]
fn normal_matrix_stability_for_near_singular_models() {
    // A sphere squashed to 10⁻⁶ of its height: the normal matrix (inverse transpose) has
    // entries of 10⁶, and normalising brings them back; lighting stays finite.
    let Some(gpu) = gpu() else { return };
    for scale in [1.0e-3f32, 1.0e-6, 1.0e-9] {
        let mut file = read("gloss_map");
        for o in &mut file.objects {
            o.transform.scale = (1.0, 1.0, scale);
        }
        let frame = Scene::from_file(gpu, file, &scene_path("gloss_map"), &float_options(48, 32))
            .and_then(|mut s| s.render(gpu))
            .expect("renders");
        assert_finite(&frame, &format!("scale {scale}"));
    }
    let normal = glam::Mat3::from_mat4(glam::Mat4::from_scale(Vec3::new(1.0, 1.0, 1.0e-9)))
        .inverse()
        .transpose();
    assert!((normal * Vec3::new(0.3, 0.2, 0.9)).normalize().is_finite());
}

proptest! {
    #[test]
    fn texgen_stability_mappings_stay_in_range(x in -1e3f64..1e3, y in -1e3f64..1e3, z in -1e3f64..1e3) {
        let p = DVec3::new(x, y, z);
        prop_assume!(p.length() > 1e-6);
        let uv = texgen_uv(TexGen::Spherical, p);
        prop_assert!((0.0..=1.0).contains(&uv.x) && (0.0..=1.0).contains(&uv.y));
        // The f32 CPU texgen agrees with the f64 mapping (away from the seam, where u is 0 or 1).
        let mut m = Mesh { positions: vec![p.as_vec3(); 3], indices: vec![0, 1, 2], ..Default::default() };
        m.generate_texcoords(TexGen::Spherical, false);
        let got = m.texcoords.expect("uv")[0].as_dvec2();
        prop_assume!(uv.x > 1e-4 && uv.x < 1.0 - 1e-4);
        prop_assert!((got - uv).abs().max_element() < 1e-4, "{got} against {uv}");
    }

    #[test]
    fn cube_stability_face_selection_round_trips(face in 0usize..6, s in 0.001f64..0.999, t in 0.001f64..0.999, k in 1e-3f64..1e6) {
        let d = cube::face_direction(face, s, t) * k;
        let (f, s2, t2) = cube::face_coords(d).expect("a face");
        prop_assert_eq!(f, face);
        prop_assert!((s - s2).abs() < 1e-9 && (t - t2).abs() < 1e-9);
    }

    #[test]
    fn cube_stability_any_direction_lands_on_a_face(x in -1e9f64..1e9, y in -1e9f64..1e9, z in -1e9f64..1e9) {
        let d = DVec3::new(x, y, z);
        prop_assume!(d != DVec3::ZERO);
        let (_, s, t) = cube::face_coords(d).expect("a face");
        prop_assert!((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t));
    }

    #[test]
    fn reflection_stability_preserves_length_and_inverts(ix in -1f64..1.0, iy in -1f64..1.0, iz in -1f64..1.0, nx in -1f64..1.0, ny in -1f64..1.0, nz in -1f64..1.0) {
        let (i, n) = (DVec3::new(ix, iy, iz), DVec3::new(nx, ny, nz));
        prop_assume!(n.length() > 1e-3);
        let n = n.normalize();
        let r = reference::reflect(i, n);
        prop_assert!((r.length() - i.length()).abs() < 1e-12);
        prop_assert!((reference::reflect(r, n) - i).length() < 1e-12);
        prop_assert!((r.dot(n) + i.dot(n)).abs() < 1e-12);
    }

    #[test]
    fn rotation_only_stability_ignores_the_camera_position(ex in -1e6f32..1e6, ey in -1e6f32..1e6, ez in -1e6f32..1e6, dx in -1f32..1.0, dy in -1f32..1.0, dz in -1f32..1.0) {
        let d = Vec3::new(dx, dy, dz);
        prop_assume!(d.length() > 0.1 && d.normalize().y.abs() < 0.99);
        let eye = Vec3::new(ex, ey, ez);
        let camera = Camera {
            position: (eye.x, eye.y, eye.z),
            target: (0.0, 0.0, 0.0),
            direction: Some((d.x, d.y, d.z)),
            up: (0.0, 1.0, 0.0),
            fov_y: 60.0,
            near: 0.1,
            far: 10.0,
        };
        let mut view = camera.world_to_view();
        view.w_axis = glam::Vec4::W;
        let at_origin = glam::Mat4::look_at_rh(Vec3::ZERO, d, Vec3::Y);
        prop_assert!(view.abs_diff_eq(at_origin, 1e-5), "{view} against {at_origin}");
        // The rotation stays orthonormal.
        let r = glam::Mat3::from_mat4(view);
        prop_assert!((r * r.transpose()).abs_diff_eq(glam::Mat3::IDENTITY, 1e-5));
    }
}

#[test]
fn bump_stability_with_a_zero_length_tangent() {
    // A quad whose second triangle has all three texture coordinates equal: its tangent (from
    // the coordinates' derivatives) is zero, and Gram-Schmidt of it against the normal is
    // normalize(0). The effect falls back to a direction across the normal, so the frame stays
    // finite; the reference (which traces OBJ meshes with their tangents) does the same.
    let dir = tempfile::tempdir().expect("temp dir");
    let obj = dir.path().join("flat_uv.obj");
    std::fs::write(
        &obj,
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\n\
         vt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 0.5\n\
         f 1/1/1 2/2/1 3/3/1\nf 1/4/1 3/4/1 4/4/1\n",
    )
    .expect("obj");
    let mut file = read("bump_map");
    file.objects.truncate(1);
    let o = &mut file.objects[0];
    o.mesh = MeshSource::Obj(obj.to_string_lossy().into_owned());
    o.transform = Default::default();
    file.camera = look(
        DVec3::new(0.3, -0.4, 2.6),
        DVec3::new(-0.1, 0.15, -1.0),
        Vec3::Y,
    );
    let Some((frame, truth)) = both("bump_map", &file, 64) else {
        return;
    };
    assert_finite(&frame, "bump map, zero tangent");
    assert_finite(&truth, "bump map reference, zero tangent");
    let (mean, _) = flip_frames(&truth, &frame);
    eprintln!("zero tangent: FLIP {mean:.4} against the reference");
    // Measured 0.035 on lavapipe, nearly all of it the quad's edges (one sample per pixel at
    // 64², against the reference's 8 × 8); the degenerate triangle itself is flat in both.
    assert!(mean < 0.055, "the frame agrees with the reference: {mean}");
}

#[test]
fn gloss_stability_at_grazing_angles() {
    // A glossy floor seen and lit at grazing angles from opposite sides: the highlight sits
    // where L and V are mirror images about N, both almost in the plane; further along, the
    // light is straight behind the point as the camera sees it, L + V = 0, and the half vector
    // is normalize(0). Both must stay finite and agree.
    let mut file = read("gloss_map");
    file.objects.truncate(1);
    let o = &mut file.objects[0];
    o.mesh = MeshSource::Plane {
        size: 8.0,
        repeat: 4.0,
        segments: 8,
    };
    o.transform = Default::default();
    file.camera = look(
        DVec3::new(0.0, -4.0, 0.05),
        DVec3::new(0.0, 1.0, -0.02),
        Vec3::Z,
    );
    file.lights[0].position = (0.0, 4.0, 0.05);
    let Some((frame, truth)) = both("gloss_map", &file, 96) else {
        return;
    };
    assert_finite(&frame, "gloss at grazing angles");
    assert_finite(&truth, "gloss reference at grazing angles");
    let (mean, _) = flip_frames(&truth, &frame);
    eprintln!("grazing gloss: FLIP {mean:.4} against the reference");
    assert!(mean < 0.05, "the frame agrees with the reference: {mean}");
}

/// The GPU frame (RGBA32F) of a scene file with every 2D texture filtered by EWA of 16 probes.
fn ewa_frame(name: &str, file: &SceneFile, size: u32) -> Option<Frame> {
    use effectc_compiler::effect::{MagFilter, MinFilter};
    let gpu = gpu()?;
    let options = scene::Options {
        filter: Some((MinFilter::Ewa { samples: 16 }, MagFilter::Linear, 1)),
        ..float_options(size, size)
    };
    Some(
        Scene::from_file(gpu, file.clone(), &scene_path(name), &options)
            .and_then(|mut s| s.render(gpu))
            .unwrap_or_else(|e| panic!("{name}: {e}")),
    )
}

#[test]
fn ewa_stability_at_the_horizon() {
    // Towards the horizon the footprint's ellipse degenerates: its major axis grows without
    // bound while the minor stays near a texel, and a camera almost in the plane makes it a
    // line. The injected filter must stay finite, and agree with the reference where it can.
    let mut file = read("checker_horizon");
    let Some(frame) = ewa_frame("checker_horizon", &file, 96) else {
        return;
    };
    assert_finite(&frame, "EWA at the horizon");
    let Some((_, truth)) = both("checker_horizon", &file, 96) else {
        return;
    };
    let (mean, _) = flip_frames(&truth, &frame);
    eprintln!("EWA at the horizon: FLIP {mean:.4}");
    assert!(mean < 0.03, "EWA agrees with the reference: {mean}");
    // Edge-on: the eye 10⁻⁴ above the plane, looking along it.
    file.camera = look(DVec3::new(0.0, -3.0, 1e-4), DVec3::Y, Vec3::Z);
    let Some(edge_on) = ewa_frame("checker_horizon", &file, 96) else {
        return;
    };
    assert_finite(&edge_on, "EWA with the plane edge-on");
}

/// A one-triangle-pair OBJ whose every texture coordinate is (0.3, 0.3): derivatives of 0.
fn constant_uv_quad(dir: &std::path::Path) -> String {
    let obj = dir.join("constant_uv.obj");
    std::fs::write(
        &obj,
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvn 0 0 1\nvt 0.3 0.3\n\
         f 1/1/1 2/1/1 3/1/1\nf 1/1/1 3/1/1 4/1/1\n",
    )
    .expect("obj");
    obj.to_string_lossy().into_owned()
}

#[test]
fn ewa_stability_with_zero_derivatives() {
    // No footprint at all: both eigenvalues 0, no major axis, the level log2(0). The filter
    // falls back to a direction and the base level, and gives the texel there: what the
    // hardware's trilinear lookup gives.
    let dir = tempfile::tempdir().expect("temp dir");
    let mut file = read("checker_horizon");
    let o = &mut file.objects[0];
    o.mesh = MeshSource::Obj(constant_uv_quad(dir.path()));
    o.transform = Default::default();
    file.camera = look(DVec3::new(0.0, 0.0, 3.0), DVec3::NEG_Z, Vec3::Y);
    let Some(frame) = ewa_frame("checker_horizon", &file, 32) else {
        return;
    };
    assert_finite(&frame, "EWA with derivatives of 0");
    let Some((plain, _)) = both("checker_horizon", &file, 32) else {
        return;
    };
    let centre = |f: &Frame| f.linear(16, 16).unwrap_or_default();
    let (a, b) = (centre(&frame), centre(&plain));
    assert!(
        (0..3).all(|c| (a[c] - b[c]).abs() < 1e-3),
        "EWA {a:?} against trilinear {b:?}"
    );
}

#[test]
fn ewa_stability_with_derivatives_of_a_million() {
    // A checker repeated 10⁶ times across a 2-unit plane seen face-on: about 10⁶ texels per
    // pixel each way, squared in J Jᵀ (10¹³, well inside f32). The level clamps to the top of
    // the chain, so the frame is the checker's mean; nothing overflows.
    let mut file = read("checker_horizon");
    let o = &mut file.objects[0];
    o.mesh = MeshSource::Plane {
        size: 2.0,
        repeat: 1.0e6,
        segments: 1,
    };
    o.transform = Default::default();
    file.camera = look(DVec3::new(0.0, 0.0, 1.5), DVec3::NEG_Z, Vec3::Y);
    let Some(frame) = ewa_frame("checker_horizon", &file, 32) else {
        return;
    };
    assert_finite(&frame, "EWA with derivatives of 10⁶");
    let Some((plain, _)) = both("checker_horizon", &file, 32) else {
        return;
    };
    let centre = |f: &Frame| f.linear(16, 16).unwrap_or_default();
    let (a, b) = (centre(&frame), centre(&plain));
    eprintln!("10⁶ repeats: EWA {a:?}, trilinear {b:?}");
    assert!(
        (0..3).all(|c| (a[c] - b[c]).abs() < 0.02),
        "both read the chain's top level: EWA {a:?}, trilinear {b:?}"
    );
}
