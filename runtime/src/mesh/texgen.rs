//! Texture-coordinate generation: the texgen mappings (planar, cylindrical, spherical) in f64,
//! and their application to a mesh on the CPU with the seam fix.
//!
//! Consumes a [`TexGen`] and a [`Mesh`]'s positions; produces its texture coordinates. The
//! reference renderer evaluates the same [`texgen_uv`] at its ray hits, so the GPU frame and the
//! ground truth share one definition of each mapping.

use std::collections::HashMap;

use glam::{DVec2, DVec3, DVec4, Vec2, Vec3};
use serde::{Deserialize, Serialize};

use super::Mesh;

/// Texture-coordinate generation on the CPU.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum TexGen {
    /// `u = dot(s, (p, 1))`, `v = dot(t, (p, 1))` (GL_OBJECT_LINEAR).
    Planar {
        s: (f32, f32, f32, f32),
        t: (f32, f32, f32, f32),
    },
    /// `u = atan(y, x) / 2π + 0.5`, `v = z / height + 0.5`.
    Cylindrical { height: f32 },
    /// `u = atan(y, x) / 2π + 0.5`, `v = asin(z / |p|) / π + 0.5`.
    Spherical,
}

/// The texgen mappings in f64, as the texgen effects compute them (the asin argument clamped;
/// atan(0, 0) = 0): the one definition that [`Mesh::generate_texcoords`] and the reference
/// renderer both evaluate.
pub fn texgen_uv(g: TexGen, p: DVec3) -> DVec2 {
    use std::f64::consts::{PI, TAU};
    match g {
        TexGen::Planar { s, t } => {
            let p4 = p.extend(1.0);
            let v = |x: (f32, f32, f32, f32)| {
                DVec4::new(
                    f64::from(x.0),
                    f64::from(x.1),
                    f64::from(x.2),
                    f64::from(x.3),
                )
            };
            DVec2::new(p4.dot(v(s)), p4.dot(v(t)))
        }
        TexGen::Cylindrical { height } => {
            DVec2::new(p.y.atan2(p.x) / TAU + 0.5, p.z / f64::from(height) + 0.5)
        }
        TexGen::Spherical => {
            let r = p.length();
            let z = if r > 0.0 {
                (p.z / r).clamp(-1.0, 1.0)
            } else {
                0.0
            };
            DVec2::new(p.y.atan2(p.x) / TAU + 0.5, z.asin() / PI + 0.5)
        }
    }
}

impl Mesh {
    /// Replaces the texture coordinates by generated ones. With `seam_fix`, a triangle that
    /// straddles the wrap of `atan` (its u values spanning more than half a turn) gets copies
    /// of its low-u vertices with u + 1, and a vertex on the axis (where atan(0, 0) gives no
    /// meaningful u) gets a copy per triangle with the mean u of the triangle's other corners.
    /// Without it, those triangles sweep the whole texture backwards: the visible seam.
    pub fn generate_texcoords(&mut self, texgen: TexGen, seam_fix: bool) {
        let around_axis = !matches!(texgen, TexGen::Planar { .. });
        // One definition of the mappings (the reference renderer's too), evaluated in f64.
        let uv_of = |p: Vec3| texgen_uv(texgen, p.as_dvec3()).as_vec2();
        let mut uvs: Vec<Vec2> = self.positions.iter().map(|&p| uv_of(p)).collect();
        if around_axis && seam_fix {
            let on_axis = |p: Vec3| {
                let scale = p.abs().max_element().max(f32::MIN_POSITIVE);
                p.x.hypot(p.y) <= scale * 1e-5
            };
            let mut shifted: HashMap<u32, u32> = Default::default();
            let mut indices = std::mem::take(&mut self.indices);
            for t in indices.chunks_exact_mut(3) {
                let axis: Vec<bool> = t
                    .iter()
                    .map(|&i| on_axis(self.positions[i as usize]))
                    .collect();
                let us: Vec<f32> = t
                    .iter()
                    .zip(&axis)
                    .filter(|(_, a)| !**a)
                    .map(|(&i, _)| uvs[i as usize].x)
                    .collect();
                let (lo, hi) = us
                    .iter()
                    .fold((f32::MAX, f32::MIN), |(l, h), &u| (l.min(u), h.max(u)));
                let wraps = hi - lo > 0.5;
                let mut corner_u = [0f32; 3];
                for k in 0..3 {
                    let i = t[k];
                    let u = uvs[i as usize].x;
                    if axis[k] {
                        continue;
                    }
                    if wraps && u < 0.5 {
                        let v = uvs[i as usize].y;
                        let copy = match shifted.get(&i) {
                            Some(&c) => c,
                            None => {
                                let c = self.duplicate_vertex(i, &mut uvs, Vec2::new(u + 1.0, v));
                                shifted.insert(i, c);
                                c
                            }
                        };
                        t[k] = copy;
                        corner_u[k] = u + 1.0;
                    } else {
                        corner_u[k] = u;
                    }
                }
                let off: Vec<f32> = (0..3).filter(|&k| !axis[k]).map(|k| corner_u[k]).collect();
                if !off.is_empty() && off.len() < 3 {
                    let mean = off.iter().sum::<f32>() / off.len() as f32;
                    for k in 0..3 {
                        if axis[k] {
                            let i = t[k];
                            let v = uvs[i as usize].y;
                            t[k] = self.duplicate_vertex(i, &mut uvs, Vec2::new(mean, v));
                        }
                    }
                }
            }
            self.indices = indices;
        }
        self.texcoords = Some(uvs);
        if self.normals.is_some() {
            self.compute_tangents();
        }
    }
}
