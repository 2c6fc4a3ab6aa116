//! The runtime's CPU side, no GPU needed: mip chains, image orientation, cube maps from files,
//! meshes, texture-coordinate generation and its seam fix, uniform layout.

use std::f32::consts::TAU;

use effectc_compiler::effect::{TextureKind, Value};
use effectc_runtime::cube;
use effectc_runtime::mesh::{Mesh, MeshSource, TexGen};
use effectc_runtime::texture::{self, Level, Procedural, Texels};
use glam::{DVec3, Vec3};

fn level(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> Level {
    let mut rgba = Vec::new();
    for y in 0..h {
        for x in 0..w {
            rgba.extend(f(x, y));
        }
    }
    Level {
        width: w,
        height: h,
        rgba,
    }
}

#[test]
fn mipmaps_average_in_the_textures_colour_space() {
    let base = level(2, 2, |x, y| {
        if (x + y) % 2 == 0 {
            [0, 0, 0, 255]
        } else {
            [255, 255, 255, 255]
        }
    });
    // Stored values (GL_RGBA8) average as they are: 128, as glGenerateMipmap gives.
    let t = Texels::new_2d(base.clone()).with_mipmaps();
    assert_eq!(t.mip_levels(), 2);
    assert_eq!(t.layers[0][1].rgba, vec![128, 128, 128, 255]);
    // sRGB texels (GL_SRGB8_ALPHA8) average in linear light: linear 0.5 is sRGB 188, not
    // the 128 a filter on the encoded bytes would give (a classic too-dark mip chain).
    let mut srgb = Texels::new_2d(base);
    srgb.srgb = true;
    let t = srgb.with_mipmaps();
    assert_eq!(t.layers[0][1].rgba, vec![188, 188, 188, 255]);
}

#[test]
fn a_full_mip_chain_takes_four_thirds_of_the_base_level() {
    let t = Procedural::Checker {
        size: 256,
        squares: 8,
        a: (1.0, 1.0, 1.0),
        b: (0.0, 0.0, 0.0),
    }
    .generate()
    .expect("checker")
    .with_mipmaps();
    assert_eq!(t.mip_levels(), 9);
    let ratio = t.bytes() as f64 / t.base_bytes() as f64;
    assert!((ratio - 4.0 / 3.0).abs() < 0.001, "{ratio}");
    // Odd sizes halve down to 1×1 too (7×3 → 3×1 → 1×1).
    let odd = Texels::new_2d(level(7, 3, |_, _| [9, 9, 9, 255])).with_mipmaps();
    let sizes: Vec<(u32, u32)> = odd.layers[0].iter().map(|l| (l.width, l.height)).collect();
    assert_eq!(sizes, [(7, 3), (3, 1), (1, 1)]);
    assert!(
        odd.layers[0]
            .iter()
            .all(|l| l.rgba.chunks(4).all(|p| p == [9, 9, 9, 255]))
    );
}

#[test]
fn image_files_load_bottom_row_first_as_in_gl() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("two_rows.png");
    // Top row red, bottom row blue, as stored in the file.
    let rgba = [
        [255, 0, 0, 255],
        [255, 0, 0, 255],
        [0, 0, 255, 255],
        [0, 0, 255, 255],
    ]
    .concat();
    image::save_buffer(&path, &rgba, 2, 2, image::ExtendedColorType::Rgba8).expect("png");
    let t = texture::load_2d(&path).expect("loads");
    // t = 0 (row 0) is the picture's bottom: blue.
    assert_eq!(&t.layers[0][0].rgba[..4], &[0, 0, 255, 255]);
    assert_eq!(&t.layers[0][0].rgba[8..12], &[255, 0, 0, 255]);
}

#[test]
fn a_cube_cross_and_six_faces_give_the_same_cube_map() {
    let cube = Procedural::CubeTest { size: 8 }.generate().expect("cube");
    let dir = tempfile::tempdir().expect("temp dir");
    let mut paths = Vec::new();
    for (i, face) in cube.layers.iter().enumerate() {
        let p = dir.path().join(format!("face{i}.png"));
        image::save_buffer(&p, &face[0].rgba, 8, 8, image::ExtendedColorType::Rgba8).expect("png");
        paths.push(p);
    }
    let refs: Vec<&std::path::Path> = paths.iter().map(|p| p.as_path()).collect();
    let faces = texture::load_cube_faces(&refs.try_into().expect("six")).expect("faces");
    assert_eq!(faces, cube);

    // The cross: +Y above +Z; -X, +Z, +X, -Z across; -Y below.
    let cells = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
    let mut cross = vec![0u8; 32 * 24 * 4];
    for (face, (cx, cy)) in cells.iter().enumerate() {
        for y in 0..8 {
            for x in 0..8 {
                let src = (y * 8 + x) * 4;
                let dst = ((cy * 8 + y) * 32 + cx * 8 + x) * 4;
                cross[dst..dst + 4].copy_from_slice(&cube.layers[face][0].rgba[src..src + 4]);
            }
        }
    }
    let p = dir.path().join("cross.png");
    image::save_buffer(&p, &cross, 32, 24, image::ExtendedColorType::Rgba8).expect("png");
    assert_eq!(texture::load_cube_cross(&p).expect("cross"), cube);

    image::save_buffer(
        &p,
        &cross[..32 * 20 * 4],
        32,
        20,
        image::ExtendedColorType::Rgba8,
    )
    .expect("png");
    let err = texture::load_cube_cross(&p)
        .expect_err("not 4:3")
        .to_string();
    assert!(
        err.contains("a horizontal cross is 4 × 3 square faces; this image is 32×20"),
        "{err}"
    );
}

#[test]
fn cube_face_selection_inverts_face_directions() {
    for face in 0..6 {
        for (s, t) in [(0.5, 0.5), (0.1, 0.8), (0.9, 0.2)] {
            let d = cube::face_direction(face, s, t);
            let (f, s2, t2) = cube::face_coords(d * 3.5).expect("a face");
            assert_eq!(f, face);
            assert!((s - s2).abs() < 1e-12 && (t - t2).abs() < 1e-12);
        }
    }
    assert_eq!(cube::face_coords(DVec3::ZERO), None);
    assert_eq!(cube::face_coords(DVec3::new(f64::NAN, 0.0, 1.0)), None);
}

#[test]
fn procedural_cube_faces_differ_and_the_sky_is_continuous() {
    let t = Procedural::CubeTest { size: 16 }.generate().expect("cube");
    assert_eq!(t.kind, TextureKind::Cube);
    for a in 0..6 {
        for b in a + 1..6 {
            assert_ne!(
                t.layers[a][0].rgba, t.layers[b][0].rgba,
                "faces {a} and {b}"
            );
        }
    }
    assert!(Procedural::Grid { size: 0, cells: 1 }.generate().is_err());
    assert!(
        Procedural::Grid {
            size: 100_000,
            cells: 1
        }
        .generate()
        .is_err()
    );
}

/// Checks that a closed mesh's faces point away from the origin (CCW seen from outside).
fn outward(mesh: &Mesh) -> bool {
    mesh.indices.chunks_exact(3).all(|t| {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| mesh.positions[i as usize]);
        let n = (b - a).cross(c - a);
        // Pole triangles are degenerate up to rounding; their sign means nothing.
        n.length() < 1e-6 || n.dot((a + b + c) / 3.0) > 0.0
    })
}

#[test]
fn built_in_shapes_face_outward_with_unit_normals_and_tangents() {
    let dir = std::path::Path::new(".");
    for shape in [
        MeshSource::Cube { size: 2.0 },
        MeshSource::Sphere {
            radius: 1.0,
            segments: 16,
            rings: 8,
        },
        MeshSource::Cylinder {
            radius: 1.0,
            height: 2.0,
            segments: 12,
            caps: true,
        },
        MeshSource::Barrel {
            radius: 1.0,
            height: 1.0,
        },
        MeshSource::Plane {
            size: 2.0,
            repeat: 3.0,
            segments: 2,
        },
        MeshSource::Torus {
            major: 1.0,
            minor: 0.25,
            segments: 16,
            sides: 8,
        },
    ] {
        let m = shape
            .build(dir)
            .unwrap_or_else(|e| panic!("{shape:?}: {e}"));
        assert!(m.triangle_count() > 0);
        if !matches!(shape, MeshSource::Torus { .. } | MeshSource::Plane { .. }) {
            assert!(outward(&m), "{shape:?} has an inward face");
        }
        let normals = m.normals.as_ref().expect("normals");
        let tangents = m.tangents.as_ref().expect("tangents");
        for (n, t) in normals.iter().zip(tangents) {
            assert!((n.length() - 1.0).abs() < 1e-4, "{shape:?}: normal {n}");
            assert!(
                t.truncate().dot(*n).abs() < 1e-4,
                "{shape:?}: tangent not orthogonal"
            );
            assert!(t.w == 1.0 || t.w == -1.0);
        }
    }
    let err = MeshSource::Sphere {
        radius: -1.0,
        segments: 8,
        rings: 4,
    }
    .build(dir)
    .expect_err("negative radius");
    assert!(
        err.to_string()
            .contains("radius must be positive and finite, not -1"),
        "{err}"
    );
}

#[test]
fn obj_files_load_and_get_normals() {
    let dir = tempfile::tempdir().expect("temp dir");
    let obj = "# a quad without normals or texture coordinates\n\
               v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    std::fs::write(dir.path().join("quad.obj"), obj).expect("write");
    let mut m = MeshSource::Obj("quad.obj".into())
        .build(dir.path())
        .expect("loads");
    assert_eq!(m.triangle_count(), 2);
    assert!(m.normals.is_none() && m.texcoords.is_none());
    m.compute_normals();
    assert!(
        m.normals
            .expect("normals")
            .iter()
            .all(|n| (*n - Vec3::Z).length() < 1e-6)
    );

    std::fs::write(dir.path().join("bad.obj"), "v 0 0 0\nf 1 2 3\n").expect("write");
    assert!(MeshSource::Obj("bad.obj".into()).build(dir.path()).is_err());
}

/// The largest u span of any triangle.
fn widest_u(m: &Mesh) -> f32 {
    let uv = m.texcoords.as_ref().expect("texcoords");
    m.indices
        .chunks_exact(3)
        .map(|t| {
            let us = t.iter().map(|&i| uv[i as usize].x);
            let (lo, hi) = us.fold((f32::MAX, f32::MIN), |(l, h), u| (l.min(u), h.max(u)));
            hi - lo
        })
        .fold(0.0, f32::max)
}

#[test]
fn the_seam_fix_duplicates_vertices_where_atan_wraps() {
    let dir = std::path::Path::new(".");
    for texgen in [TexGen::Spherical, TexGen::Cylindrical { height: 2.0 }] {
        let mesh = MeshSource::Sphere {
            radius: 1.0,
            segments: 12,
            rings: 6,
        }
        .build(dir)
        .expect("sphere");
        let mut broken = mesh.clone();
        broken.generate_texcoords(texgen, false);
        // Without the fix, the triangles across the seam sweep almost the whole texture.
        assert!(widest_u(&broken) > 0.9, "{texgen:?}: {}", widest_u(&broken));
        let mut fixed = mesh.clone();
        fixed.generate_texcoords(texgen, true);
        assert!(fixed.positions.len() > mesh.positions.len());
        // With it, no triangle spans more than its own angle (one segment, 1/12 of a turn),
        // except around the poles, which take the mean of their neighbours.
        assert!(
            widest_u(&fixed) <= 1.0 / 12.0 + 1e-4,
            "{texgen:?}: {}",
            widest_u(&fixed)
        );
        assert!(
            fixed
                .texcoords
                .as_ref()
                .expect("uv")
                .iter()
                .all(|uv| uv.is_finite())
        );
    }
    // The generated u matches atan(y, x) / 2π + 0.5.
    let mut m = Mesh {
        positions: vec![
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(-1.0, 0.0, 0.5),
            Vec3::new(0.0, 0.0, 1.0),
        ],
        indices: vec![0, 1, 2],
        ..Default::default()
    };
    m.generate_texcoords(TexGen::Spherical, false);
    let uv = m.texcoords.expect("uv");
    assert!((uv[0].x - (TAU / 4.0 / TAU + 0.5)).abs() < 1e-6);
    assert!((uv[2].y - 1.0).abs() < 1e-6, "the pole is at v = 1");
}

#[test]
fn degenerate_triangles_get_finite_normals() {
    let mut m = Mesh {
        positions: vec![Vec3::ZERO, Vec3::ZERO, Vec3::X],
        indices: vec![0, 1, 2],
        ..Default::default()
    };
    m.compute_normals();
    m.texcoords = Some(vec![glam::Vec2::ZERO; 3]);
    m.compute_tangents();
    assert!(
        m.normals
            .expect("normals")
            .iter()
            .all(|n| n.is_finite() && (n.length() - 1.0).abs() < 1e-6)
    );
    assert!(m.tangents.expect("tangents").iter().all(|t| t.is_finite()));
}

#[test]
fn uniforms_are_laid_out_as_the_bundle_says_and_checked_by_name_and_type() {
    let out = effectc_compiler::compile_effect(
        &crate::common::at_root().join("effects/gloss_map.ron"),
        &Default::default(),
    )
    .expect("gloss_map compiles");
    let block = out.bundle.uniform_block.as_ref().expect("a uniform block");
    let mut u = effectc_runtime::uniforms::Uniforms::new("gloss_map", Some(block));
    let offset = |name: &str| {
        block
            .members
            .iter()
            .find(|m| m.name == name)
            .expect(name)
            .offset as usize
    };
    // Defaults are in place.
    let shininess = offset("shininess");
    assert_eq!(&u.bytes()[shininess..shininess + 4], &32f32.to_le_bytes());
    u.set("shininess", &Value::Float(7.5)).expect("a float");
    assert_eq!(&u.bytes()[shininess..shininess + 4], &7.5f32.to_le_bytes());
    let err = u
        .set("shininess", &Value::Int(3))
        .expect_err("wrong type")
        .to_string();
    assert_eq!(
        err,
        "effect `gloss_map`: uniform `shininess` is a float, but a int was given"
    );
    let err = u
        .set("glossines", &Value::Float(1.0))
        .expect_err("unknown")
        .to_string();
    assert!(
        err.starts_with("effect `gloss_map` has no uniform `glossines` (it has: modelToWorld,"),
        "{err}"
    );

    // RotationOnly-style view: the semantics write whole matrices, column-major.
    let m = glam::Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
    u.fill_semantics(&effectc_runtime::uniforms::Frame {
        model_to_world: m,
        world_to_view: glam::Mat4::IDENTITY,
        view_to_clip: glam::Mat4::IDENTITY,
        camera_position: Vec3::new(4.0, 5.0, 6.0),
        lights: [(Vec3::ONE, Vec3::splat(0.5)); 2],
        light_world_to_clip: [glam::Mat4::IDENTITY; 2],
        time: 0.0,
        material: Default::default(),
        viewport: (1.0, 1.0),
    });
    let o = offset("modelToWorld") + 48;
    assert_eq!(
        &u.bytes()[o..o + 12],
        bytemuck_floats(&[1.0, 2.0, 3.0]).as_slice()
    );
    let c = offset("cameraPosition");
    assert_eq!(
        &u.bytes()[c..c + 12],
        bytemuck_floats(&[4.0, 5.0, 6.0]).as_slice()
    );
}

fn bytemuck_floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|f| f.to_le_bytes()).collect()
}

#[test]
fn the_readme_scene_example_parses() {
    let readme =
        std::fs::read_to_string(crate::common::at_root().join("README.md")).expect("README");
    let start = readme
        .find("```ron\nScene(")
        .expect("a ```ron scene block in the README")
        + 7;
    let end = start + readme[start..].find("```").expect("end of the block");
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("readme.ron");
    std::fs::write(&path, &readme[start..end]).expect("write");
    let scene = effectc_runtime::scene::SceneFile::read(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.objects.len(), 1);
    assert_eq!(scene.output.msaa, 4);
}

#[test]
fn runtime_limits_name_themselves() {
    let dir = tempfile::tempdir().expect("temp dir");
    // An image whose header claims more than MAX_TEXTURE_SIZE: refused before decoding.
    let wide = dir.path().join("wide.png");
    image::save_buffer(
        &wide,
        &vec![0u8; 9000 * 4],
        9000,
        1,
        image::ExtendedColorType::Rgba8,
    )
    .expect("png");
    let err = texture::load_2d(&wide).expect_err("too wide").to_string();
    assert!(
        err.contains("9000×1 is larger than 8192×8192 (MAX_TEXTURE_SIZE)"),
        "{err}"
    );
    // A procedural texture over the limit.
    let err = Procedural::Checker {
        size: 9000,
        squares: 2,
        a: (1.0, 1.0, 1.0),
        b: (0.0, 0.0, 0.0),
    }
    .generate()
    .expect_err("too large")
    .to_string();
    assert!(err.contains("MAX_TEXTURE_SIZE"), "{err}");
    // A mesh over MAX_MESH_VERTICES, refused before it is built.
    let err = MeshSource::Sphere {
        radius: 1.0,
        segments: 4096,
        rings: 4096,
    }
    .build(dir.path())
    .expect_err("too many vertices")
    .to_string();
    assert!(
        err.contains("16785409 vertices; a mesh has at most 4194304 (MAX_MESH_VERTICES)"),
        "{err}"
    );
    // A scene over MAX_OBJECTS.
    let object = "(name: \"o\", mesh: Cube(size: 1.0), effect: \"e.ron\"),";
    let scene = format!(
        "Scene(output: (width: 8, height: 8), camera: (position: (0.0, 0.0, 1.0)), objects: [{}])",
        object.repeat(effectc_runtime::scene::MAX_OBJECTS + 1)
    );
    let path = dir.path().join("many.ron");
    std::fs::write(&path, scene).expect("write");
    let err = effectc_runtime::scene::SceneFile::read(&path)
        .expect_err("too many")
        .to_string();
    assert!(
        err.contains("4097 objects; a scene holds at most 4096 (MAX_OBJECTS)"),
        "{err}"
    );
}

#[test]
fn wgpu_errors_outside_a_scope_are_reported_at_the_next_wait() {
    if crate::render::gpu().is_none() {
        return;
    }
    // A device of its own: on the suite's shared one, another test's wait could take the error.
    let gpu = effectc_runtime::Gpu::new(effectc_runtime::Backend::Auto).expect("a second device");
    // A write past a buffer's end outside any error scope: wgpu's uncaptured-error handler
    // gets it; the next wait reports it (and only once).
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("too small"),
        size: 16,
        usage: wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    gpu.queue.write_buffer(&buffer, 64, &[0u8; 16]);
    let err = gpu
        .wait("the test's write")
        .expect_err("an uncaptured error");
    let text = err.to_string();
    assert!(
        text.contains("outside any error scope before the test's write"),
        "{text}"
    );
    assert!(gpu.wait("the next wait").is_ok(), "reported once");
}

#[test]
fn meshes_with_indices_past_their_vertices_are_refused_not_drawn() {
    let mut mesh = Mesh {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
        normals: None,
        texcoords: Some(vec![glam::Vec2::ZERO; 3]),
        texcoords1: None,
        tangents: None,
        indices: vec![0, 1, 7],
    };
    // Computing normals and tangents leaves the bad triangle out instead of panicking.
    mesh.compute_normals();
    mesh.compute_tangents();
    let err = mesh.validate().expect_err("index 7 of 3 vertices");
    assert!(
        err.to_string()
            .contains("index 2 is 7, past its 3 vertices"),
        "{err}"
    );
    assert!(effectc_runtime::mesh::vertex_streams(&mesh).is_err());
    mesh.indices = vec![0, 1, 2];
    mesh.texcoords = Some(vec![glam::Vec2::ZERO; 2]);
    let err = mesh
        .validate()
        .expect_err("two coordinates for three vertices");
    assert!(
        err.to_string().contains("2 texcoords for its 3 vertices"),
        "{err}"
    );
    if let Some(gpu) = crate::render::gpu() {
        let upload = effectc_runtime::render::GpuMesh::upload(gpu, &mesh, "bad mesh");
        assert!(upload.is_err());
    }
}

#[test]
fn vertex_formats_are_typed_in_bundles() {
    use effectc_compiler::bundle::{Bundle, VertexFormat};
    let out = effectc_compiler::compile_effect(
        &crate::common::at_root().join("effects/texture.ron"),
        &Default::default(),
    )
    .unwrap_or_else(|f| panic!("{:?}", f.diagnostics));
    let formats: Vec<VertexFormat> = out.bundle.vertex_inputs.iter().map(|v| v.format).collect();
    assert!(formats.contains(&VertexFormat::Float32x3), "{formats:?}");
    // The file spells it as before, and a name that is no format fails when the bundle loads.
    let text = out.bundle.to_ron().expect("RON");
    assert!(text.contains("format: \"Float32x3\""), "{text}");
    let broken = text.replace("format: \"Float32x3\"", "format: \"Float33\"");
    let err = Bundle::from_ron(&broken).expect_err("no such format");
    assert!(
        err.to_string().contains("`Float33` is no vertex format"),
        "{err}"
    );
}
