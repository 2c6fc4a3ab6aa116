//! A scene's objects as the runtime draws them, before anything is made on the GPU: the sky box
//! made an object, the paths each names checked against the scene's root, and the features its
//! bound units imply.
//!
//! Consumes a [`SceneFile`]; produces [`Object`]s.

use std::collections::BTreeMap;
use std::path::Path;

use effectc_compiler::confine::{Folder, read_file};

use super::file::{Object, SceneFile, Transform};
use crate::error::{Error, Result};
use crate::mesh::MeshSource;

/// Checks every path an object names (effect, texture files, OBJ mesh) against the scene's
/// root before anything is opened.
///
/// # Errors
/// The first path outside the root, with the rule it breaks.
pub fn confine_object(folder: &Folder, o: &Object) -> Result<()> {
    confine_files(folder, o.files())
}

/// Checks paths as written in a scene against its root.
///
/// # Errors
/// The first path outside the root, with the rule it breaks.
pub fn confine_files<'a>(folder: &Folder, names: impl IntoIterator<Item = &'a str>) -> Result<()> {
    for n in names {
        folder.resolve(n).map_err(Error::outside)?;
    }
    Ok(())
}

/// The objects a scene draws, in drawing order: its sky box first (a cube of size 2 with the
/// sky's effect and texture on unit 0), then its objects.
pub fn objects_of(file: &SceneFile) -> Vec<Object> {
    let mut objects = Vec::new();
    if let Some(sky) = &file.skybox {
        objects.push(Object {
            name: "skybox".into(),
            mesh: MeshSource::Cube { size: 2.0 },
            effect: sky.effect.clone(),
            features: vec![],
            textures: BTreeMap::from([(0, sky.texture.clone())]),
            uniforms: BTreeMap::new(),
            transform: Transform::default(),
            texgen: None,
            seam_fix: true,
            reduce_texcoords: false,
            material: Default::default(),
            motion: None,
        });
    }
    objects.extend(file.objects.iter().cloned());
    objects
}

/// The features an object's bindings call for: a texture bound to a unit that the effect
/// declares only with feature `F` enables `F` (binding a gloss map selects the `GLOSS`
/// variant). Read from the effect file; a bundle, compiled already, implies nothing.
pub(crate) fn implied_features(effect: &Path, o: &Object) -> Vec<String> {
    if crate::effect::is_bundle(effect) {
        return Vec::new();
    }
    let Some(text) = read_file(effect, effectc_compiler::limits::MAX_EFFECT_BYTES as u64)
        .ok()
        .and_then(|b| String::from_utf8(b).ok())
    else {
        return Vec::new();
    };
    let mut sources = effectc_compiler::Sources::new();
    let file = sources.add(effect.display().to_string(), text.clone());
    let Ok(decl) = effectc_compiler::effect::parse(&text, file) else {
        // The compile reports the problem, with its position.
        return Vec::new();
    };
    decl.textures
        .values()
        .filter(|t| o.textures.contains_key(&t.unit))
        .filter_map(|t| t.feature.clone())
        .filter(|f| !f.starts_with('!'))
        .collect()
}

impl Object {
    /// The variant the runtime draws: the object's features and those its bound units imply
    /// ([`implied_features`]), sorted, each once; `dir` is the scene's folder.
    pub fn variant_features(&self, dir: &Path) -> Vec<String> {
        let mut features = self.features.clone();
        features.extend(implied_features(&dir.join(&self.effect), self));
        features.sort();
        features.dedup();
        features
    }

    /// The mesh this object draws, as the runtime and the web export build it: its shape, its
    /// generated texture coordinates (with the seam fix) and their reduction.
    ///
    /// # Errors
    /// The mesh cannot be built (a bad OBJ file, a degenerate shape).
    pub fn build_mesh(&self, dir: &Path) -> Result<crate::mesh::Mesh> {
        let mut mesh = self.mesh.build(dir)?;
        if let Some(g) = self.texgen {
            mesh.generate_texcoords(g, self.seam_fix);
        }
        if self.reduce_texcoords {
            mesh.reduce_texcoords();
        }
        Ok(mesh)
    }

    /// What makes two objects' meshes the same mesh.
    pub fn mesh_key(&self) -> String {
        format!(
            "{:?} {:?} {} {}",
            self.mesh, self.texgen, self.seam_fix, self.reduce_texcoords
        )
    }
}
