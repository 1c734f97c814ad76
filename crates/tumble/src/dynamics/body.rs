//! Rigid bodies by their principal moments of inertia per unit mass.

use super::DynamicsError;

/// A rigid body given by its principal moments of inertia per unit mass (km^2), ordered
/// `I_l <= I_i <= I_s` (long, intermediate, short axis).
///
/// For a homogeneous triaxial ellipsoid with semi-axes `a >= b >= c` (km),
/// `I_l = (b^2 + c^2)/5`, `I_i = (a^2 + c^2)/5`, `I_s = (a^2 + b^2)/5` (the paper's (A27)-(A29) with
/// full axis lengths `L = 2a`).
///
/// ```
/// use tumble::dynamics::Body;
/// let body = Body::from_semi_axes_km([3.0, 6.0, 5.0]).unwrap();
/// // reordered: the long axis is input 1, the intermediate input 2, the short input 0
/// assert_eq!(body.axis_order(), [1, 2, 0]);
/// let [i_l, i_i, i_s] = body.moments_km2();
/// assert!((i_l - (25.0 + 9.0) / 5.0).abs() < 1e-12);
/// assert!(i_l < i_i && i_i < i_s);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    moments_km2: [f64; 3],
    axis_order: [usize; 3],
    semi_axes_km: Option<[f64; 3]>,
}

impl Body {
    /// A homogeneous ellipsoid from its three semi-axes in km, in any order.
    ///
    /// The axes are sorted; [`Body::axis_order`] reports which input became l, i and s.
    pub fn from_semi_axes_km(semi_axes_km: [f64; 3]) -> Result<Body, DynamicsError> {
        for (index, &value) in semi_axes_km.iter().enumerate() {
            if !(value.is_finite() && value > 0.0) {
                return Err(DynamicsError::InvalidSemiAxis { index, value });
            }
        }
        // long axis = largest semi-axis; stable sort keeps the input order among equal axes.
        let mut order = [0usize, 1, 2];
        order.sort_by(|&p, &q| semi_axes_km[q].total_cmp(&semi_axes_km[p]));
        let [a, b, c] = order.map(|k| semi_axes_km[k]);
        let (a2, b2, c2) = (a * a, b * b, c * c);
        let moments_km2 = [(b2 + c2) / 5.0, (a2 + c2) / 5.0, (a2 + b2) / 5.0];
        Ok(Body {
            moments_km2,
            axis_order: order,
            semi_axes_km: Some([a, b, c]),
        })
    }

    /// A body from its principal moments per unit mass (km^2), in any order.
    ///
    /// The moments are sorted ascending ([`Body::axis_order`] reports the mapping) and must satisfy
    /// the triangle inequality `I_l + I_i >= I_s` (up to rounding of the inputs).
    pub fn from_moments_km2(moments_km2: [f64; 3]) -> Result<Body, DynamicsError> {
        for (index, &value) in moments_km2.iter().enumerate() {
            if !(value.is_finite() && value > 0.0) {
                return Err(DynamicsError::InvalidMoment { index, value });
            }
        }
        let mut order = [0usize, 1, 2];
        order.sort_by(|&p, &q| moments_km2[p].total_cmp(&moments_km2[q]));
        let [i_l, i_i, i_s] = order.map(|k| moments_km2[k]);
        // A flat plate has I_l + I_i = I_s exactly; allow the rounding of three inputs.
        let excess = i_s - (i_l + i_i);
        if excess > crate::tolerances::MOMENT_TRIANGLE_SLACK * i_s {
            return Err(DynamicsError::TriangleInequality {
                i_l,
                i_i,
                i_s,
                excess,
            });
        }
        Ok(Body {
            moments_km2: [i_l, i_i, i_s],
            axis_order: order,
            semi_axes_km: None,
        })
    }

    /// `(I_l, I_i, I_s)` per unit mass, km^2, ascending.
    pub fn moments_km2(&self) -> [f64; 3] {
        self.moments_km2
    }

    /// Which input index became the long, intermediate and short axis.
    pub fn axis_order(&self) -> [usize; 3] {
        self.axis_order
    }

    /// The sorted semi-axes `a >= b >= c` (km) when the body was built from an ellipsoid.
    pub fn semi_axes_km(&self) -> Option<[f64; 3]> {
        self.semi_axes_km
    }

    /// True when all three moments are equal (a sphere, or a body with spherical inertia).
    pub fn is_spherical(&self) -> bool {
        let [i_l, _, i_s] = self.moments_km2;
        i_l == i_s
    }
}
