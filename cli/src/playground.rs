//! `effectc playground -o DIR`: the playground's static files. The page (playground/www), the
//! player (`effectc web`'s), the compiler built for wasm32 (the package `bash
//! playground/build.sh` makes), and `library.json`: every library effect's files as the
//! compiler reads them, each with a preset taken from the demo scene that uses it (the textures
//! on its units, its uniforms and features), the meshes to choose from, and the scene the page
//! fills in.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

use effectc_compiler::effect::StageSource;
use effectc_compiler::{Options, compile_effect};
use effectc_runtime::scene::{Object, SceneFile, TextureSource};
use serde_json::{Value, json};

const PAGE: &str = include_str!("../../playground/www/index.html");
const SCRIPT: &str = include_str!("../../playground/www/playground.js");
/// The wasm-bindgen package's files.
const PACKAGE: [&str; 2] = ["effectc_playground.js", "effectc_playground_bg.wasm"];

#[derive(clap::Args)]
pub struct PlaygroundArgs {
    /// Output folder.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The effect library: its effects are the playground's, its scenes/ their presets.
    #[arg(long, default_value = "effects")]
    pub library: PathBuf,
    /// The compiler's wasm package, as `bash playground/build.sh` writes it.
    #[arg(long, default_value = "target/playground-pkg")]
    pub wasm: PathBuf,
}

pub fn run(args: &PlaygroundArgs, out: &mut dyn Write, err: &mut dyn Write) -> u8 {
    match write(args) {
        Ok(summary) => {
            let _ = writeln!(out, "{summary}");
            0
        }
        Err(e) => {
            let _ = writeln!(err, "error: {e}");
            1
        }
    }
}

fn write(args: &PlaygroundArgs) -> Result<String, String> {
    let mut files: Vec<(String, Vec<u8>)> = vec![
        ("index.html".into(), PAGE.as_bytes().to_vec()),
        ("playground.js".into(), SCRIPT.as_bytes().to_vec()),
        (
            "effectc-web.js".into(),
            effectc_runtime::web::SCRIPT.as_bytes().to_vec(),
        ),
    ];
    for name in PACKAGE {
        let path = args.wasm.join(name);
        let bytes = std::fs::read(&path).map_err(|e| {
            format!(
                "cannot read {} ({e}): build the compiler for the browser first, with `bash playground/build.sh`",
                path.display()
            )
        })?;
        files.push((format!("pkg/{name}"), bytes));
    }
    let library = library(&args.library)?;
    let count = library["effects"].as_object().map_or(0, |e| e.len());
    files.push(("library.json".into(), library.to_string().into_bytes()));
    effectc_compiler::bundle::write_atomically(
        &args.output,
        &files,
        effectc_compiler::bundle::Durability::Atomic,
    )
    .map_err(|e| format!("cannot write {}: {e}", args.output.display()))?;
    Ok(format!(
        "wrote the playground to {} ({count} effects)\nview it: cd {} && python3 -m http.server, then open http://localhost:8000/",
        args.output.display(),
        args.output.display()
    ))
}

/// The meshes to choose from, with the turn that shows each best.
const MESHES: [(&str, &str, &str); 4] = [
    (
        "sphere",
        "Sphere(radius: 1.0, segments: 64, rings: 32)",
        "()",
    ),
    ("cube", "Cube(size: 1.4)", "(rotation: (25.0, 35.0, 0.0))"),
    ("plane", "Plane(size: 2.2, repeat: 1.0)", "()"),
    (
        "torus",
        "Torus(major: 0.9, minor: 0.35, segments: 64, sides: 32)",
        "(rotation: (60.0, 0.0, 0.0))",
    ),
];

/// The playground's scene: the library's sky box and one object, its mesh, effect, textures and
/// preset fields filled in by the page.
const SCENE: &str = r#"Scene(
    description: "effectc playground",
    output: (width: 480, height: 360),
    clear: (0.1, 0.1, 0.12, 1.0),
    camera: (position: (0.0, 0.9, 3.4), target: (0.0, 0.0, 0.0), fov_y: 50.0),
    lights: [
        (position: (3.0, 4.0, 3.0), color: (1.0, 1.0, 1.0)),
        (position: (-3.0, 1.0, -2.0), color: (0.35, 0.4, 0.5)),
    ],
    skybox: (effect: "skybox.ron", texture: Procedural(Sky(size: 256))),
    objects: [
        (
            name: "object",
            mesh: {MESH},
            effect: "{EFFECT}",
            textures: { {TEXTURES} },
            transform: {TRANSFORM},
            {FIELDS}
        ),
    ],
)"#;

fn ron<T: serde::Serialize>(value: &T) -> Result<String, String> {
    ron::to_string(value).map_err(|e| format!("cannot write a preset: {e}"))
}

/// A texture the page can draw: a rendered texture (a pass) is not, so its unit gets the
/// library texture of its kind instead.
fn drawable(source: &TextureSource) -> bool {
    !matches!(source, TextureSource::Rendered(_))
}

fn library(dir: &Path) -> Result<Value, String> {
    let mut effects = serde_json::Map::new();
    let mut skybox = serde_json::Map::new();
    let presets = presets(dir);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot read the library {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    paths.sort();
    let folder = std::fs::canonicalize(dir).map_err(|e| e.to_string())?;
    for path in paths {
        let Ok(out) = compile_effect(&path, &Options::default()) else {
            continue;
        };
        let Some(name) = path.file_name().map(|n| n.to_string_lossy().into_owned()) else {
            continue;
        };
        let mut texts = serde_json::Map::new();
        for (p, bytes) in &out.read {
            let p = std::fs::canonicalize(p).unwrap_or_else(|_| p.clone());
            let relative = p.strip_prefix(&folder).unwrap_or(&p);
            texts.insert(
                relative.display().to_string(),
                Value::String(String::from_utf8_lossy(bytes).into_owned()),
            );
        }
        let text = texts
            .get(&name)
            .and_then(Value::as_str)
            .unwrap_or_default()
            .to_string();
        let mut sources = effectc_compiler::Sources::new();
        let file = sources.add(name.clone(), text.clone());
        let Ok(decl) = effectc_compiler::effect::parse(&text, file) else {
            continue;
        };
        let stage = |s: &StageSource| match s {
            StageSource::File(f) => Some(f.clone()),
            _ => None,
        };
        let (Some(vertex), Some(fragment)) = (stage(&decl.vertex), stage(&decl.fragment)) else {
            // The playground edits an effect's two stage files.
            continue;
        };
        let effect_name = out.bundle.name.clone();
        if effect_name == "skybox" {
            skybox = texts.clone();
        }
        let preset = match presets.get(&name) {
            Some(o) => {
                let mut textures = serde_json::Map::new();
                for (unit, source) in o.textures.iter().filter(|(_, s)| drawable(s)) {
                    textures.insert(unit.to_string(), Value::String(ron(source)?));
                }
                let fields = format!(
                    "uniforms: {}, features: {}, texgen: {}, seam_fix: {}, reduce_texcoords: {}, material: {},",
                    ron(&o.uniforms)?,
                    ron(&o.features)?,
                    ron(&o.texgen)?,
                    o.seam_fix,
                    o.reduce_texcoords,
                    ron(&o.material)?
                );
                json!({ "textures": textures, "fields": fields })
            }
            None => json!({ "textures": {}, "fields": "" }),
        };
        effects.insert(
            effect_name,
            json!({
                "effect": name,
                "vertex": vertex,
                "fragment": fragment,
                "files": texts,
                "preset": preset,
            }),
        );
    }
    if effects.is_empty() {
        return Err(format!("no effect in {}", dir.display()));
    }
    let meshes: BTreeMap<&str, &str> = MESHES.iter().map(|(n, m, _)| (*n, *m)).collect();
    let transforms: BTreeMap<&str, &str> = MESHES.iter().map(|(n, _, t)| (*n, *t)).collect();
    Ok(json!({
        "effects": effects,
        "skybox": skybox,
        "meshes": meshes,
        "transforms": transforms,
        "defaults": {
            "Tex2D": "Procedural(Checker(size: 256, squares: 8))",
            "Cube": "Procedural(Sky(size: 256))",
        },
        "scene": SCENE,
    }))
}

/// For each effect file of the library, an object of its demo scenes that uses it: from the
/// scene of the effect's own name where there is one, else from the first scene in name order.
fn presets(dir: &Path) -> BTreeMap<String, Object> {
    // A scene named for its effect wins over earlier ones; among the others the first counts.
    let mut out = BTreeMap::new();
    let scenes = dir.join("scenes");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&scenes)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    paths.sort();
    for path in paths {
        let Ok(file) = SceneFile::read(&path) else {
            continue;
        };
        for o in file.objects {
            let Some(effect) = Path::new(&o.effect).file_name() else {
                continue;
            };
            out.entry(effect.to_string_lossy().into_owned())
                .or_insert(o);
        }
    }
    out
}
