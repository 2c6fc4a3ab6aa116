//! Cube-map face geometry, exactly as the OpenGL specification tabulates it (§8.13, "Cube Map
//! Texture Selection"); Vulkan and WebGPU use the same table and the same memory layout, so
//! faces load without any flipping.
//!
//! Face order is GL's: +X −X +Y −Y +Z −Z (layers 0..6).

use glam::DVec3;

/// `+X` … `-Z`, in layer order.
pub const FACE_NAMES: [&str; 6] = ["+X", "-X", "+Y", "-Y", "+Z", "-Z"];

/// The face a direction selects and the (s, t) coordinate on it, both in [0, 1]; t = 0 is the
/// first row in memory. The largest-magnitude component picks the face; ties go to x, then y,
/// as most implementations resolve them. `None` for the zero vector and for non-finite input.
pub fn face_coords(d: DVec3) -> Option<(usize, f64, f64)> {
    if !d.is_finite() || d == DVec3::ZERO {
        return None;
    }
    let a = d.abs();
    let (face, sc, tc, ma) = if a.x >= a.y && a.x >= a.z {
        if d.x >= 0.0 {
            (0, -d.z, -d.y, a.x)
        } else {
            (1, d.z, -d.y, a.x)
        }
    } else if a.y >= a.z {
        if d.y >= 0.0 {
            (2, d.x, d.z, a.y)
        } else {
            (3, d.x, -d.z, a.y)
        }
    } else if d.z >= 0.0 {
        (4, d.x, -d.y, a.z)
    } else {
        (5, -d.x, -d.y, a.z)
    };
    Some((face, (sc / ma + 1.0) * 0.5, (tc / ma + 1.0) * 0.5))
}

/// The direction (not normalised) through (s, t) of `face`: the inverse of [`face_coords`].
pub fn face_direction(face: usize, s: f64, t: f64) -> DVec3 {
    let sc = 2.0 * s - 1.0;
    let tc = 2.0 * t - 1.0;
    match face {
        0 => DVec3::new(1.0, -tc, -sc),
        1 => DVec3::new(-1.0, -tc, sc),
        2 => DVec3::new(sc, 1.0, tc),
        3 => DVec3::new(sc, -1.0, -tc),
        4 => DVec3::new(sc, -tc, 1.0),
        _ => DVec3::new(-sc, -tc, -1.0),
    }
}
