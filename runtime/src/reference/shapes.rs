//! Ray intersections with the built-in shapes, in model space and f64: the sphere, the cube and
//! the barrel as convex solids, the one-sided plane, the cylinder with its caps, and the torus by
//! sphere tracing its distance function. Each hit carries the mesh's own texture coordinates.

use glam::{DVec2, DVec3};

use super::Hit;
use crate::mesh::MeshSource;

/// The nearest hit of a ray (model space, `d` not necessarily unit) with a built-in shape.
pub(super) fn intersect(shape: &MeshSource, o: DVec3, d: DVec3) -> Option<Hit> {
    match *shape {
        MeshSource::Sphere { radius, .. } => sphere(o, d, f64::from(radius)),
        MeshSource::Cube { size } => cube_hit(o, d, f64::from(size) * 0.5),
        MeshSource::Plane { size, repeat, .. } => {
            let h = f64::from(size) * 0.5;
            // One-sided, as the culled mesh is: seen from +z only.
            if d.z >= 0.0 || o.z <= 0.0 {
                return None;
            }
            let t = -o.z / d.z;
            let p = o + d * t;
            if p.x.abs() > h || p.y.abs() > h {
                return None;
            }
            let uv = DVec2::new((p.x / h + 1.0) * 0.5, (p.y / h + 1.0) * 0.5) * f64::from(repeat);
            Some(Hit {
                t,
                p,
                n: DVec3::Z,
                uv,
                tangent: Some(DVec3::X),
                per_vertex: None,
            })
        }
        MeshSource::Cylinder {
            radius,
            height,
            caps,
            ..
        } => cylinder(o, d, f64::from(radius), f64::from(height), caps),
        MeshSource::Barrel { radius, height } => barrel(o, d, f64::from(radius), f64::from(height)),
        MeshSource::Torus { major, minor, .. } => torus(o, d, f64::from(major), f64::from(minor)),
        MeshSource::Obj(_) => None,
    }
}

fn sphere(o: DVec3, d: DVec3, r: f64) -> Option<Hit> {
    let a = d.dot(d);
    let b = o.dot(d);
    let c = o.dot(o) - r * r;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let t = (-b - disc.sqrt()) / a;
    if t <= 0.0 {
        return None;
    }
    let p = o + d * t;
    let n = p / r;
    use std::f64::consts::{PI, TAU};
    let uv = DVec2::new(
        n.y.atan2(n.x) / TAU + 0.5,
        n.z.clamp(-1.0, 1.0).asin() / PI + 0.5,
    );
    Some(Hit {
        t,
        p,
        n,
        uv,
        tangent: None,
        per_vertex: None,
    })
}

/// Entry into a convex solid bounded by planes n·p ≤ k (outward normals).
fn convex(o: DVec3, d: DVec3, planes: &[(DVec3, f64)]) -> Option<(f64, DVec3)> {
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    let mut normal = DVec3::ZERO;
    for &(n, k) in planes {
        let denom = n.dot(d);
        let dist = k - n.dot(o);
        if denom.abs() < 1e-300 {
            if dist < 0.0 {
                return None;
            }
            continue;
        }
        let t = dist / denom;
        if denom < 0.0 {
            if t > t0 {
                t0 = t;
                normal = n;
            }
        } else if t < t1 {
            t1 = t;
        }
        if t0 > t1 {
            return None;
        }
    }
    (t0 > 0.0 && normal != DVec3::ZERO).then_some((t0, normal))
}

fn cube_hit(o: DVec3, d: DVec3, h: f64) -> Option<Hit> {
    let planes = [
        (DVec3::X, h),
        (DVec3::NEG_X, h),
        (DVec3::Y, h),
        (DVec3::NEG_Y, h),
        (DVec3::Z, h),
        (DVec3::NEG_Z, h),
    ];
    let (t, n) = convex(o, d, &planes)?;
    let p = o + d * t;
    // The mesh's (u axis, v axis) per face normal.
    let (u, v) = if n == DVec3::X {
        (DVec3::NEG_Z, DVec3::Y)
    } else if n == DVec3::NEG_X {
        (DVec3::Z, DVec3::Y)
    } else if n == DVec3::Y {
        (DVec3::X, DVec3::NEG_Z)
    } else if n == DVec3::NEG_Y {
        (DVec3::X, DVec3::Z)
    } else if n == DVec3::Z {
        (DVec3::X, DVec3::Y)
    } else {
        (DVec3::NEG_X, DVec3::Y)
    };
    let uv = DVec2::new((p.dot(u) / h + 1.0) * 0.5, (p.dot(v) / h + 1.0) * 0.5);
    Some(Hit {
        t,
        p,
        n,
        uv,
        tangent: Some(u),
        per_vertex: None,
    })
}

fn cylinder(o: DVec3, d: DVec3, r: f64, height: f64, caps: bool) -> Option<Hit> {
    use std::f64::consts::TAU;
    let half = height * 0.5;
    let mut best: Option<Hit> = None;
    let a = d.x * d.x + d.y * d.y;
    if a > 0.0 {
        let b = o.x * d.x + o.y * d.y;
        let c = o.x * o.x + o.y * o.y - r * r;
        let disc = b * b - a * c;
        if disc >= 0.0 {
            for t in [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a] {
                let p = o + d * t;
                // The outside of the tube only (back faces are culled on the GPU too).
                let n = DVec3::new(p.x, p.y, 0.0) / r;
                if t > 0.0 && p.z.abs() <= half && n.dot(d) < 0.0 {
                    let uv = DVec2::new(p.y.atan2(p.x) / TAU + 0.5, p.z / height + 0.5);
                    best = Some(Hit {
                        t,
                        p,
                        n,
                        uv,
                        tangent: None,
                        per_vertex: None,
                    });
                    break;
                }
            }
        }
    }
    if caps {
        for (z, n) in [(-half, DVec3::NEG_Z), (half, DVec3::Z)] {
            if d.z.abs() > 0.0 && n.dot(d) < 0.0 {
                let t = (z - o.z) / d.z;
                let p = o + d * t;
                if t > 0.0
                    && p.x * p.x + p.y * p.y <= r * r
                    && best.as_ref().is_none_or(|b| t < b.t)
                {
                    let uv = DVec2::new(0.5 + 0.5 * p.x / r, 0.5 + 0.5 * p.y / r);
                    best = Some(Hit {
                        t,
                        p,
                        n,
                        uv,
                        tangent: None,
                        per_vertex: None,
                    });
                }
            }
        }
    }
    best
}

fn barrel(o: DVec3, d: DVec3, r: f64, height: f64) -> Option<Hit> {
    use std::f64::consts::{PI, TAU};
    let apothem = r * (PI / 6.0).cos();
    let mut planes: Vec<(DVec3, f64)> = (0..6)
        .map(|i| {
            // Side i spans u in [i/6, (i+1)/6], angle u·2π − π.
            let mid = (f64::from(i) + 0.5) / 6.0 * TAU - PI;
            (DVec3::new(mid.cos(), mid.sin(), 0.0), apothem)
        })
        .collect();
    planes.push((DVec3::Z, height * 0.5));
    planes.push((DVec3::NEG_Z, height * 0.5));
    let (t, n) = convex(o, d, &planes)?;
    let p = o + d * t;
    let uv = if n.z.abs() > 0.5 {
        DVec2::new(0.5 + 0.5 * p.x / r, 0.5 + 0.5 * p.y / r)
    } else {
        DVec2::new(p.y.atan2(p.x) / TAU + 0.5, p.z / height + 0.5)
    };
    Some(Hit {
        t,
        p,
        n,
        uv,
        tangent: None,
        per_vertex: None,
    })
}

/// Sphere tracing of the torus's distance function, refined until the step is below 1e-12.
fn torus(o: DVec3, d: DVec3, major: f64, minor: f64) -> Option<Hit> {
    use std::f64::consts::TAU;
    let len = d.length();
    let dn = d / len;
    let sdf = |p: DVec3| DVec2::new(p.x.hypot(p.y) - major, p.z).length() - minor;
    // Start where the ray enters the bounding sphere.
    let bound = major + minor;
    let b = o.dot(dn);
    let c = o.dot(o) - bound * bound;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let mut t = (-b - disc.sqrt()).max(0.0);
    let t_end = -b + disc.sqrt();
    for _ in 0..512 {
        let p = o + dn * t;
        let dist = sdf(p);
        if dist.abs() < 1e-12 {
            let ring = DVec3::new(p.x, p.y, 0.0).normalize_or_zero() * major;
            let n = (p - ring).normalize_or(DVec3::Z);
            let theta = (p.z).atan2(p.x.hypot(p.y) - major);
            let uv = DVec2::new(
                p.y.atan2(p.x) / TAU + 0.5,
                (-theta + std::f64::consts::PI) / TAU,
            );
            return Some(Hit {
                t: t / len,
                p,
                n,
                uv,
                tangent: None,
                per_vertex: None,
            });
        }
        t += dist;
        if t > t_end {
            return None;
        }
    }
    None
}
