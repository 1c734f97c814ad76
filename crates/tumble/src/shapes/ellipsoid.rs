//! Tessellated triaxial ellipsoids and the exact ellipsoid surface area.

use std::collections::HashMap;
use std::f64::consts::PI;

use super::error::ShapeError;
use super::mesh::Mesh;
use crate::vec3::{dot, norm, scale};

/// Largest accepted [`Mesh::ellipsoid`] resolution: `8 n^2` = 8.4 million facets, about 0.6 GB of
/// mesh; beyond it the discretisation error (~1e-7 relative in area) is far below anything a
/// lightcurve resolves.
pub const MAX_ELLIPSOID_RESOLUTION: usize = 1024;

/// Every semi-axis must be finite and positive.
pub(crate) fn check_semi_axes(semi_axes_km: [f64; 3]) -> Result<(), ShapeError> {
    for (index, &value) in semi_axes_km.iter().enumerate() {
        if !(value.is_finite() && value > 0.0) {
            return Err(ShapeError::InvalidSemiAxis { index, value });
        }
    }
    Ok(())
}

impl Mesh {
    /// A triaxial ellipsoid `(x/a)^2 + (y/b)^2 + (z/c)^2 = 1` with `semi_axes_km = [a, b, c]`
    /// along x, y, z, tessellated from a subdivided octahedron.
    ///
    /// Each octant face of the octahedron `|x|+|y|+|z| = 1` is cut into `resolution^2` triangles
    /// on the lattice `(i, j, k)/n`, `i+j+k = n`; lattice points are projected radially onto the
    /// unit sphere and scaled by the semi-axes. So every vertex lies on the ellipsoid,
    /// `4 n^2 + 2` vertices and `8 n^2` facets, the mesh has the ellipsoid's three mirror
    /// symmetries exactly, and (being inscribed and convex) its area and volume converge from
    /// below at second order in `1/n` (measured in `tests/shapes_geometry.rs`).
    pub fn ellipsoid(semi_axes_km: [f64; 3], resolution: usize) -> Result<Mesh, ShapeError> {
        check_semi_axes(semi_axes_km)?;
        let n = resolution;
        if !(1..=MAX_ELLIPSOID_RESOLUTION).contains(&n) {
            return Err(ShapeError::InvalidResolution {
                resolution,
                max: MAX_ELLIPSOID_RESOLUTION,
            });
        }
        let ni = n as i64;
        // Integer lattice keys make the vertices shared between octants exactly (no float match).
        let mut index: HashMap<[i64; 3], usize> = HashMap::with_capacity(4 * n * n + 2);
        let mut vertices: Vec<[f64; 3]> = Vec::with_capacity(4 * n * n + 2);
        let mut vertex = |key: [i64; 3]| -> usize {
            *index.entry(key).or_insert_with(|| {
                let p = key.map(|x| x as f64);
                let u = scale(p, 1.0 / norm(p));
                vertices.push([
                    semi_axes_km[0] * u[0],
                    semi_axes_km[1] * u[1],
                    semi_axes_km[2] * u[2],
                ]);
                vertices.len() - 1
            })
        };
        let mut facets: Vec<[usize; 3]> = Vec::with_capacity(8 * n * n);
        for octant in 0..8 {
            let sign = [0, 1, 2].map(|d| if octant >> d & 1 == 1 { -1 } else { 1 });
            // (1,0,-1) x (0,1,-1) = (1,1,1) is outward in the +++ octant; each reflection flips.
            let flip = sign[0] * sign[1] * sign[2] < 0;
            let key = |i: i64, j: i64| [sign[0] * i, sign[1] * j, sign[2] * (ni - i - j)];
            let mut push = |p: [i64; 3], q: [i64; 3], r: [i64; 3]| {
                let (p, q, r) = (vertex(p), vertex(q), vertex(r));
                facets.push(if flip { [p, r, q] } else { [p, q, r] });
            };
            for i in 0..ni {
                for j in 0..ni - i {
                    push(key(i, j), key(i + 1, j), key(i, j + 1));
                    if i + j + 2 <= ni {
                        push(key(i + 1, j), key(i + 1, j + 1), key(i, j + 1));
                    }
                }
            }
        }
        let mesh = Mesh::new(vertices, facets)?;
        debug_assert!(
            mesh.centroids_km()
                .iter()
                .zip(mesh.normals())
                .all(|(&c, &nrm)| dot(c, nrm) > 0.0)
        );
        Ok(mesh)
    }
}

/// Exact surface area of the ellipsoid with the given semi-axes (any order), km^2.
///
/// Legendre's form, for `a >= b >= c`: with `cos phi = c/a` and parameter
/// `m = a^2 (b^2 - c^2) / (b^2 (a^2 - c^2))`,
/// `S = 2 pi c^2 + 2 pi a b / sin(phi) (E(phi|m) sin^2 phi + F(phi|m) cos^2 phi)`.
/// The complementary parameter `mc = c^2 (a^2 - b^2) / (b^2 (a^2 - c^2))` is formed from the
/// gaps, without cancellation, and handed to [`crate::elliptic`]. The oblate spheroid (`mc = 0`,
/// outside the elliptic routines' domain) and the sphere use their closed forms.
pub fn ellipsoid_area_km2(semi_axes_km: [f64; 3]) -> Result<f64, ShapeError> {
    check_semi_axes(semi_axes_km)?;
    let mut s = semi_axes_km;
    s.sort_by(|p, q| q.total_cmp(p));
    let [a, b, c] = s;
    if a == c {
        return Ok(4.0 * PI * a * a);
    }
    let sin_phi = ((a - c) * (a + c)).sqrt() / a;
    let cos_phi = c / a;
    let phi = sin_phi.atan2(cos_phi);
    if a == b {
        // Oblate: S = 2 pi a^2 (1 + (1 - e^2)/e atanh e), e = sin(phi).
        let e = sin_phi;
        return Ok(2.0 * PI * a * a * (1.0 + cos_phi * cos_phi / e * e.atanh()));
    }
    let mc = c * c * (a - b) * (a + b) / (b * b * (a - c) * (a + c));
    // Inputs are validated, so the elliptic routines cannot fail; map defensively anyway.
    let elliptic = |r: Result<f64, crate::elliptic::EllipticError>| {
        r.map_err(|_| ShapeError::InvalidSemiAxis {
            index: 0,
            value: semi_axes_km[0],
        })
    };
    let f = elliptic(crate::elliptic::ellipf_inc_mc(phi, mc))?;
    let e = elliptic(crate::elliptic::ellipe_inc_mc(phi, mc))?;
    Ok(2.0 * PI * c * c
        + 2.0 * PI * a * b / sin_phi * (e * sin_phi * sin_phi + f * cos_phi * cos_phi))
}

/// Exact volume `4/3 pi a b c` of an ellipsoid, km^3.
pub fn ellipsoid_volume_km3(semi_axes_km: [f64; 3]) -> f64 {
    4.0 / 3.0 * PI * semi_axes_km[0] * semi_axes_km[1] * semi_axes_km[2]
}

/// Exact inertia per unit mass of a homogeneous ellipsoid about its axes x, y, z (in the order
/// given): `((b^2+c^2)/5, (a^2+c^2)/5, (a^2+b^2)/5)`, km^2.
pub fn ellipsoid_moments_km2(semi_axes_km: [f64; 3]) -> [f64; 3] {
    let [a, b, c] = semi_axes_km.map(|x| x * x);
    [(b + c) / 5.0, (a + c) / 5.0, (a + b) / 5.0]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_outward_normals() {
        for n in [1, 2, 5] {
            let mesh = Mesh::ellipsoid([3.0, 2.0, 1.0], n).unwrap();
            assert_eq!(mesh.len(), 8 * n * n);
            assert_eq!(mesh.vertices_km().len(), 4 * n * n + 2);
            for (&c, &nrm) in mesh.centroids_km().iter().zip(mesh.normals()) {
                assert!(dot(c, nrm) > 0.0);
            }
            assert!(mesh.is_convex());
        }
    }

    #[test]
    fn resolution_one_is_the_octahedron() {
        let mesh = Mesh::ellipsoid([1.0, 1.0, 1.0], 1).unwrap();
        // Regular octahedron of circumradius 1: volume 4/3, area 4 sqrt 3.
        assert!((mesh.volume_km3() - 4.0 / 3.0).abs() < 1e-15);
        assert!((mesh.total_area_km2() - 4.0 * 3f64.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn spheroid_limits_of_the_area() {
        // Sphere, and the general formula approaching the oblate and prolate closed forms.
        let sphere = ellipsoid_area_km2([2.0, 2.0, 2.0]).unwrap();
        assert!((sphere - 16.0 * PI).abs() < 1e-13);
        let oblate = ellipsoid_area_km2([3.0, 3.0, 1.0]).unwrap();
        let near = ellipsoid_area_km2([3.0, 3.0 - 1e-9, 1.0]).unwrap();
        // dS/db is O(a), so a 1e-9 km change moves S by ~1e-8 km^2.
        assert!((oblate - near).abs() < 1e-7, "{oblate} vs {near}");
        let prolate = ellipsoid_area_km2([3.0, 1.0, 1.0]).unwrap();
        let e = (1.0f64 - 1.0 / 9.0).sqrt();
        let closed = 2.0 * PI * (1.0 + 3.0 / e * e.asin());
        assert!((prolate - closed).abs() < 1e-12 * closed);
    }

    #[test]
    fn rejects_bad_parameters() {
        assert_eq!(
            Mesh::ellipsoid([1.0, -1.0, 1.0], 4),
            Err(ShapeError::InvalidSemiAxis {
                index: 1,
                value: -1.0
            })
        );
        assert!(matches!(
            Mesh::ellipsoid([1.0, 1.0, f64::NAN], 4),
            Err(ShapeError::InvalidSemiAxis { index: 2, .. })
        ));
        assert!(matches!(
            Mesh::ellipsoid([1.0, 1.0, 1.0], 0),
            Err(ShapeError::InvalidResolution { resolution: 0, .. })
        ));
        assert!(matches!(
            Mesh::ellipsoid([1.0, 1.0, 1.0], MAX_ELLIPSOID_RESOLUTION + 1),
            Err(ShapeError::InvalidResolution { .. })
        ));
    }
}
