//! Ray intersections with a mesh's own triangles, in model space and f64, through a bounding
//! volume hierarchy: the triangles the GPU draws, which the reference traces unless it renders
//! the ideal shapes. What the mesh gives or the effect evaluates at vertices (normals,
//! coordinates, GL's texgen, a per-vertex reflection) is interpolated over them as the
//! rasterizer does (barycentrics on the triangle itself are the perspective-correct
//! interpolation).
//!
//! Consumes a [`Mesh`]; produces [`Hit`]s with the interpolated normal, coordinates, tangent
//! and per-vertex value.

use glam::{DVec2, DVec3};

use super::Hit;
use crate::mesh::Mesh;

/// Triangles per leaf of the hierarchy.
const LEAF: usize = 4;

pub(super) struct Triangles {
    positions: Vec<DVec3>,
    normals: Vec<DVec3>,
    uvs: Vec<DVec2>,
    tangents: Option<Vec<DVec3>>,
    /// Per vertex, a direction the effect computes at vertices (the reflection vector),
    /// interpolated into [`Hit::per_vertex`].
    per_vertex: Option<Vec<DVec3>>,
    tris: Vec<[usize; 3]>,
    nodes: Vec<Node>,
}

/// A box of the hierarchy: a leaf holds `count` triangles from `first`; an inner node's
/// children are `first` and `first + 1` (`count` 0).
struct Node {
    min: DVec3,
    max: DVec3,
    first: usize,
    count: usize,
}

impl Triangles {
    /// The mesh's triangles; indices outside its vertices are left out. `per_vertex` maps each
    /// vertex's (position, unit normal) in model space to the value interpolated.
    pub(super) fn new(mesh: &Mesh, per_vertex: Option<&dyn Fn(DVec3, DVec3) -> DVec3>) -> Self {
        // Normals and tangents made where the mesh lacks them, as the GPU's streams are.
        let mesh = mesh.completed();
        let positions: Vec<DVec3> = mesh.positions.iter().map(|p| p.as_dvec3()).collect();
        let n = positions.len();
        let normals: Vec<DVec3> = match &mesh.normals {
            Some(v) if v.len() == n => v.iter().map(|v| v.as_dvec3().normalize_or_zero()).collect(),
            _ => vec![DVec3::ZERO; n],
        };
        let uvs = match &mesh.texcoords {
            Some(v) if v.len() == n => v.iter().map(|v| v.as_dvec2()).collect(),
            _ => vec![DVec2::ZERO; n],
        };
        let tangents = match &mesh.tangents {
            Some(v) if v.len() == n => Some(v.iter().map(|v| v.truncate().as_dvec3()).collect()),
            _ => None,
        };
        let per_vertex = per_vertex.map(|f| {
            positions
                .iter()
                .zip(&normals)
                .map(|(p, n)| f(*p, *n))
                .collect()
        });
        let tris: Vec<[usize; 3]> = mesh
            .indices
            .chunks_exact(3)
            .map(|t| [t[0] as usize, t[1] as usize, t[2] as usize])
            .filter(|t| t.iter().all(|i| *i < n))
            .collect();
        let mut built = Triangles {
            positions,
            normals,
            uvs,
            tangents,
            per_vertex,
            tris: Vec::new(),
            nodes: Vec::new(),
        };
        let mut order: Vec<usize> = (0..tris.len()).collect();
        let centroid = |t: &[usize; 3], p: &[DVec3]| (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0;
        // Nodes still to split, depth first: (node index, range of `order`).
        built.nodes.push(built.bounds(&tris, &order));
        let mut pending = vec![(0usize, 0usize, order.len())];
        while let Some((node, start, end)) = pending.pop() {
            if end - start <= LEAF {
                built.nodes[node].first = start;
                built.nodes[node].count = end - start;
                continue;
            }
            let extent = built.nodes[node].max - built.nodes[node].min;
            let axis = if extent.x >= extent.y && extent.x >= extent.z {
                0
            } else if extent.y >= extent.z {
                1
            } else {
                2
            };
            let slice = &mut order[start..end];
            slice.sort_by(|a, b| {
                let (ca, cb) = (
                    centroid(&tris[*a], &built.positions)[axis],
                    centroid(&tris[*b], &built.positions)[axis],
                );
                ca.total_cmp(&cb)
            });
            let mid = start + (end - start) / 2;
            let left = built.nodes.len();
            built.nodes.push(built.bounds(&tris, &order[start..mid]));
            built.nodes.push(built.bounds(&tris, &order[mid..end]));
            built.nodes[node].first = left;
            pending.push((left, start, mid));
            pending.push((left + 1, mid, end));
        }
        built.tris = order.iter().map(|i| tris[*i]).collect();
        built
    }

    fn bounds(&self, tris: &[[usize; 3]], which: &[usize]) -> Node {
        let mut min = DVec3::splat(f64::INFINITY);
        let mut max = DVec3::splat(f64::NEG_INFINITY);
        for t in which {
            for v in tris[*t] {
                min = min.min(self.positions[v]);
                max = max.max(self.positions[v]);
            }
        }
        Node {
            min,
            max,
            first: 0,
            count: 0,
        }
    }

    /// The nearest front-facing triangle (counter-clockwise, as GL's default front face) a ray
    /// from `o` along `d` hits, with `t` in units of `d`.
    pub(super) fn intersect(&self, o: DVec3, d: DVec3) -> Option<Hit> {
        let inv = d.recip();
        let mut best: Option<(f64, usize, f64, f64)> = None;
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let Some(node) = self.nodes.get(i) else {
                continue;
            };
            let limit = best.map_or(f64::INFINITY, |b| b.0);
            if !slab(o, inv, node.min, node.max, limit) {
                continue;
            }
            if node.count == 0 {
                stack.extend([node.first, node.first + 1]);
                continue;
            }
            for (k, t) in self.tris[node.first..node.first + node.count]
                .iter()
                .enumerate()
            {
                if let Some((dist, b1, b2)) = self.hit_triangle(t, o, d)
                    && dist < best.map_or(f64::INFINITY, |b| b.0)
                {
                    best = Some((dist, node.first + k, b1, b2));
                }
            }
        }
        let (t, index, b1, b2) = best?;
        let [i0, i1, i2] = self.tris[index];
        let b0 = 1.0 - b1 - b2;
        let mix3 = |v: &[DVec3]| v[i0] * b0 + v[i1] * b1 + v[i2] * b2;
        let p = o + d * t;
        let face = (self.positions[i1] - self.positions[i0])
            .cross(self.positions[i2] - self.positions[i0])
            .normalize_or_zero();
        let n = mix3(&self.normals).try_normalize().unwrap_or(face);
        Some(Hit {
            t,
            p,
            n,
            uv: self.uvs[i0] * b0 + self.uvs[i1] * b1 + self.uvs[i2] * b2,
            tangent: self.tangents.as_deref().map(mix3),
            per_vertex: self.per_vertex.as_deref().map(mix3),
        })
    }

    /// Möller–Trumbore: (t, b1, b2) where the ray meets the triangle's front.
    fn hit_triangle(&self, t: &[usize; 3], o: DVec3, d: DVec3) -> Option<(f64, f64, f64)> {
        let (a, b, c) = (
            self.positions[t[0]],
            self.positions[t[1]],
            self.positions[t[2]],
        );
        let (e1, e2) = (b - a, c - a);
        let p = d.cross(e2);
        let det = e1.dot(p);
        // det > 0: the ray meets the counter-clockwise side.
        if det <= 1e-300 {
            return None;
        }
        let s = o - a;
        let u = s.dot(p) / det;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let q = s.cross(e1);
        let v = d.dot(q) / det;
        if v < 0.0 || u + v > 1.0 {
            return None;
        }
        let dist = e2.dot(q) / det;
        (dist > 0.0).then_some((dist, u, v))
    }
}

/// Whether a ray (origin `o`, reciprocal direction `inv`) meets the box before `limit`.
fn slab(o: DVec3, inv: DVec3, min: DVec3, max: DVec3, limit: f64) -> bool {
    let a = (min - o) * inv;
    let b = (max - o) * inv;
    let near = a.min(b).max_element();
    let far = a.max(b).min_element();
    // NaN (a zero direction component on a box face) compares false: treated as a miss
    // only when both bounds agree it is.
    !(near > far || far < 0.0 || near > limit)
}
