//! 3-vectors as `[f64; 3]` and 3x3 matrices as rows `[[f64; 3]; 3]`: the one set of helpers
//! the library uses.
//!
//! Each helper is written out component by component, in a fixed order of operations and without
//! `mul_add`, so that every caller gets the bits it had when it wrote the formula inline: e.g.
//! `dot` is `(a0 b0 + a1 b1) + a2 b2`, and `norm` is `sqrt(dot(v, v))`. Where two callers
//! normalise differently, both ways are kept under their own names: [`unit()`] divides each
//! component by the norm, [`unit_by_reciprocal`] multiplies by `1/norm` (one division instead of
//! three; the two can differ in the last bit).

/// A 3-vector.
pub type V3 = [f64; 3];

/// `a + b`.
#[inline]
pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a - b`.
#[inline]
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `s a`.
#[inline]
pub fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `a / s`, component by component.
#[inline]
pub fn div(a: V3, s: f64) -> V3 {
    [a[0] / s, a[1] / s, a[2] / s]
}

/// `a . b`, summed in index order.
#[inline]
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a x b`.
#[inline]
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a|` as `sqrt(a . a)` (no scaling against overflow: callers hold lengths far from 1e154).
#[inline]
pub fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// `a / |a|`, each component divided by the norm. Not checked: a zero vector gives NaN.
#[inline]
pub fn unit(a: V3) -> V3 {
    div(a, norm(a))
}

/// `a (1/|a|)`: one division, then three products (the dynamics' fast path). Not checked.
#[inline]
pub fn unit_by_reciprocal(a: V3) -> V3 {
    scale(a, 1.0 / norm(a))
}

/// `M v` for `M` given by rows.
#[inline]
pub fn mat_vec(m: &[[f64; 3]; 3], v: V3) -> V3 {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

/// `M^T v` for `M` given by rows (a rotation's inverse).
#[inline]
pub fn mat_t_vec(m: &[[f64; 3]; 3], v: V3) -> V3 {
    [0, 1, 2].map(|j| m[0][j] * v[0] + m[1][j] * v[1] + m[2][j] * v[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    // Exact small integers: every product and sum below is exact in f64, so the checks are
    // equalities against values worked by hand.
    #[test]
    fn products_by_hand() {
        let a = [1.0, 2.0, 3.0];
        let b = [4.0, -5.0, 6.0];
        assert_eq!(dot(a, b), 12.0);
        assert_eq!(cross(a, b), [27.0, 6.0, -13.0]);
        assert_eq!(add(a, b), [5.0, -3.0, 9.0]);
        assert_eq!(sub(a, b), [-3.0, 7.0, -3.0]);
        assert_eq!(scale(a, 2.0), [2.0, 4.0, 6.0]);
        assert_eq!(div(b, 2.0), [2.0, -2.5, 3.0]);
        assert_eq!(norm([2.0, 3.0, 6.0]), 7.0);
        assert_eq!(unit([0.0, 3.0, 4.0]), [0.0, 0.6, 0.8]);
        let m = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]];
        assert_eq!(mat_vec(&m, [1.0, 0.0, -1.0]), [-2.0, -2.0, -3.0]);
        assert_eq!(mat_t_vec(&m, [1.0, 0.0, -1.0]), [-6.0, -6.0, -7.0]);
    }

    // The two normalisations are distinct formulas: (4, 4, 7) has norm exactly 9, and
    // 7 / 9 and 7 (1/9) round to neighbouring doubles, so merging them would change bits.
    #[test]
    fn the_two_normalisations_are_the_formulas_they_name() {
        let v = [4.0, 4.0, 7.0];
        assert_eq!(unit(v), [4.0 / 9.0, 4.0 / 9.0, 7.0 / 9.0]);
        let r = 1.0 / 9.0;
        assert_eq!(unit_by_reciprocal(v), [4.0 * r, 4.0 * r, 7.0 * r]);
        assert_ne!(unit(v)[2], unit_by_reciprocal(v)[2]);
    }
}
