//! Shapes: tessellated triaxial ellipsoids and polyhedral shape models, with the mass
//! properties that tie a shape to its rotation.
//!
//! A [`Mesh`] is a closed, consistently outward-oriented triangle mesh in km. It is built from
//! vertex and facet lists ([`Mesh::new`]), from semi-axes ([`Mesh::ellipsoid`]), or read from
//! Wavefront OBJ ([`Mesh::from_obj`]) or the DAMIT shape format ([`Mesh::from_damit`]); every
//! route validates the mesh (indices in range, no degenerate facet, closed, consistently
//! oriented, positive volume per connected surface) and errors name the facet and file line.
//! Inward meshes are rejected, not flipped: that is a file error and the message says how to fix
//! it.
//!
//! # Ellipsoid tessellation
//! A subdivided octahedron projected radially onto the sphere and scaled by the semi-axes
//! (`8 n^2` facets at resolution `n`). All vertices lie on the surface, so the mesh is inscribed:
//! area and volume converge from below, at second order in `1/n` (the facet-to-surface gap is
//! `O(h^2)` for edge length `h ~ 1/n`). Measured with semi-axes (6, 5, 3) km
//! (`tests/shapes_geometry.rs`), relative errors at n = 8, 16, 32, 64 (512 to 32768 facets):
//!
//! | n  | area     | volume   | each principal moment |
//! |----|----------|----------|-----------------------|
//! | 8  | -1.26e-2 | -2.33e-2 | -1.56e-2              |
//! | 16 | -3.19e-3 | -5.92e-3 | -3.95e-3              |
//! | 32 | -7.99e-4 | -1.49e-3 | -9.90e-4              |
//! | 64 | -2.00e-4 | -3.72e-4 | -2.48e-4              |
//!
//! Observed orders log2(e_n / e_2n): 1.98, 1.995, 1.999 for all five quantities. The mesh is an
//! affine image of one sphere mesh with octahedral symmetry, so the relative volume and moment
//! errors do not depend on the semi-axes, and the three moments share one relative error.
//! The exact area ([`ellipsoid_area_km2`]) uses Legendre's form with the incomplete elliptic
//! integrals of [`crate::elliptic`].
//!
//! # Mass properties
//! For uniform density the solid is the signed sum of tetrahedra (p0, a, b, c) over the facets,
//! with p0 the bounding-box centre. With `r` measured from p0 and `V = a.(b x c)/6`:
//! `integral dV = V`, `integral r dV = V (a+b+c)/4`,
//! `integral r r^T dV = V/20 (a a^T + b b^T + c c^T + s s^T)` with `s = a+b+c`. These are exact
//! for the polyhedron. The inertia per unit mass about the centre of mass `m` is
//! `I = tr(C) 1 - C`, `C = integral r r^T dV / V - m m^T`; its eigenvalues (ascending) are the
//! moments `I_l <= I_i <= I_s` that [`crate::dynamics::Body::from_moments_km2`] takes, and
//! [`Mesh::to_principal_frame`] moves the mesh so that x, y, z are l, i, s.
//!
//! # Non-convex shapes: what is and is not modelled
//! Any closed oriented mesh is accepted, and its volume and inertia are exact whether or not it
//! is convex ([`Mesh::is_convex`] says which it is). The renderer, however, does not model
//! self-shadowing or self-occlusion: a facet counts as lit when its normal faces the Sun and as
//! visible when its normal faces the observer. For a convex body that is exact. For a non-convex
//! one (a concavity, a contact binary's neck) a facet can be counted lit while another part of the
//! body shadows it, or visible while another part hides it, so the flux is overestimated near such
//! features, most at large phase angles. Multiple scattering between facets is not modelled either.
//!
//! ```
//! use tumble::shapes::Mesh;
//! use tumble::dynamics::Body;
//!
//! let [a, b, c] = [6.0, 5.0, 3.0];
//! let mesh = Mesh::ellipsoid([a, b, c], 32).unwrap();
//! let exact_volume = 4.0 / 3.0 * std::f64::consts::PI * a * b * c;
//! // Inscribed: slightly less than the ellipsoid, second order in 1/n (1.5e-3 at n = 32).
//! assert!(mesh.volume_km3() < exact_volume);
//! assert!(mesh.volume_km3() > exact_volume * (1.0 - 3e-3));
//!
//! // Rotate and shift it; the principal frame undoes the motion and the moments are unchanged.
//! let (s, co) = (0.3f64.sin(), 0.3f64.cos());
//! let moved = mesh.transformed([[co, -s, 0.0], [s, co, 0.0], [0.0, 0.0, 1.0]], [1.0, 2.0, 3.0]);
//! let (aligned, frame) = moved.to_principal_frame();
//! assert!((frame.centre_of_mass_km[0] - 1.0).abs() < 1e-12);
//! let mp = aligned.mass_properties();
//! assert!(mp.centre_of_mass_km.iter().all(|x| x.abs() < 1e-12));
//! let body = Body::from_moments_km2(frame.moments_km2).unwrap();
//! assert!((body.moments_km2()[0] - (b * b + c * c) / 5.0).abs() < 1.5e-3 * (b * b + c * c) / 5.0);
//! ```

mod ellipsoid;
mod error;
mod io;
mod mesh;

pub(crate) use ellipsoid::check_semi_axes;
pub use ellipsoid::{
    MAX_ELLIPSOID_RESOLUTION, ellipsoid_area_km2, ellipsoid_moments_km2, ellipsoid_volume_km3,
};
pub use error::{ShapeError, Site};
pub use mesh::{MassProperties, Mesh, PrincipalFrame};

use crate::tolerances::EPS;

/// A facet is degenerate when its area is below this times the squared bounding-box diagonal
/// `D^2`. Its normal comes from a cross product whose rounding is ~`EPS D^2`, so at this area the
/// normal's direction is good to ~1e-6 rad; smaller facets have normals that are mostly noise.
/// (At a 10 km body this is a facet ~15 cm across.)
pub(crate) const DEGENERATE_AREA_REL: f64 = 1e6 * EPS;

/// A closed surface encloses no volume when its signed volume is below this times the sum of
/// the absolute tetrahedron volumes: that sum bounds the cancellation, whose rounding is at
/// most ~`n EPS` of it for `n` facets (1.8e-9 at 8 million facets), so a smaller volume is a flat
/// sheet or noise.
pub(crate) const ZERO_VOLUME_REL: f64 = 1e-8;

/// Convexity tolerance, relative to the bounding-box diagonal `D`: a vertex up to `1e-9 D` in
/// front of a facet plane still counts as behind it. Plane distances of well-shaped facets round
/// at ~10 `EPS D`, and a real dent this shallow is photometrically invisible.
pub(crate) const CONVEX_REL: f64 = 1e-9;
