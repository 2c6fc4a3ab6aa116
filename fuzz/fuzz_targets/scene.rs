//! Scene loading on the CPU side: parse a scene file, build every mesh (with texgen and the
//! seam fix), generate every procedural texture with its mip chain. (The GPU side needs an
//! adapter; a fuzzer has to be fast.)
#![no_main]

use effectc_compiler::confine::{Access, Folder};
use effectc_runtime::scene::{SceneFile, TextureSource, confine_object};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    thread_local! {
        static DIR: std::path::PathBuf = {
            let d = std::env::temp_dir().join(format!("effectc-fuzz-scene-{}", std::process::id()));
            let _ = std::fs::create_dir_all(&d);
            d
        };
    }
    let path = DIR.with(|d| d.join("scene.ron"));
    if std::fs::write(&path, data).is_err() {
        return;
    }
    let Ok(file) = SceneFile::read(&path) else { return };
    let dir = path.parent().unwrap_or(std::path::Path::new("."));
    let folder = Folder::of_file(&path, &Access::Confined);
    for o in file.objects.iter().take(8) {
        // Paths are checked as the loader checks them; an object naming files outside the
        // scene's folder is not built (the fuzzer must not read the machine's files).
        if confine_object(&folder, o).is_err() {
            continue;
        }
        if let Ok(mut mesh) = o.mesh.build(dir) {
            if mesh.positions.len() > 200_000 {
                continue;
            }
            if let Some(g) = o.texgen {
                mesh.generate_texcoords(g, o.seam_fix);
            }
            if o.reduce_texcoords {
                mesh.reduce_texcoords();
            }
            mesh.compute_normals();
            mesh.compute_tangents();
        }
        for t in o.textures.values() {
            if let TextureSource::Procedural(p) = t
                && let Ok(texels) = p.generate()
                && texels.bytes() < 4 << 20
            {
                std::hint::black_box(texels.with_mipmaps());
            }
        }
    }
});
