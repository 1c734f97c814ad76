//! Minimal double-double arithmetic (value = `hi + lo`, |lo| <= ulp(hi)/2).
//!
//! Used only where an extra ~50 bits matter: the quarter period K and the Landen scale factors at
//! construction time, and the argument reduction u - qK per call. Products use Dekker's splitting
//! rather than `mul_add`, because without a `+fma` target feature `mul_add` is a library call.

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

/// Exact sum: a + b = s + e.
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Exact sum when |a| >= |b| (or a == 0).
#[inline(always)]
pub(crate) fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Veltkamp split of a into two 26-bit halves.
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    // 2^27 + 1; inputs here are far below the overflow threshold of the split.
    const SPLITTER: f64 = 134_217_729.0;
    let t = SPLITTER * a;
    let hi = t - (t - a);
    (hi, a - hi)
}

/// Exact product: a * b = p + e (Dekker).
#[inline(always)]
pub(crate) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

impl Dd {
    pub const fn new(hi: f64, lo: f64) -> Dd {
        Dd { hi, lo }
    }
    pub const fn from_f64(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }
    #[inline(always)]
    pub fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
    #[inline(always)]
    pub fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
    #[inline(always)]
    pub fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    #[inline(always)]
    pub fn mul(self, o: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, o.hi);
        let e = e + (self.hi * o.lo + self.lo * o.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
    #[inline(always)]
    pub fn mul_f64(self, b: f64) -> Dd {
        let (p, e) = two_prod(self.hi, b);
        let e = e + self.lo * b;
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
    pub fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self.sub(o.mul_f64(q1));
        let q2 = r.hi / o.hi;
        let r = r.sub(o.mul_f64(q2));
        let q3 = r.hi / o.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Dd { hi, lo }.add(Dd::from_f64(q3))
    }
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::from_f64(0.0);
        }
        let s = self.hi.sqrt();
        // One Newton step in double-double: s + (x - s^2) / (2 s).
        let (p, e) = two_prod(s, s);
        let r = self.sub(Dd::new(p, e));
        let (hi, lo) = quick_two_sum(s, r.hi / (2.0 * s));
        Dd { hi, lo }
    }
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

/// pi/2 in double-double.
pub(crate) const FRAC_PI_2_DD: Dd = Dd::new(std::f64::consts::FRAC_PI_2, 6.123_233_995_736_766e-17);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sqrt_and_div_are_double_double_accurate() {
        let two = Dd::from_f64(2.0);
        let r = two.sqrt();
        // r^2 - 2 must vanish to ~1e-31.
        let e = r.mul(r).sub(two);
        assert!(e.to_f64().abs() < 1e-30, "{e:?}");
        let third = Dd::from_f64(1.0).div(Dd::from_f64(3.0));
        let back = third.mul_f64(3.0).sub(Dd::from_f64(1.0));
        assert!(back.to_f64().abs() < 1e-31, "{back:?}");
    }

    #[test]
    fn half_pi_low_part() {
        // cos(hi) = sin(pi/2 - hi) = lo to within lo^3/6: an independent check of the constant.
        let hi = FRAC_PI_2_DD.hi;
        assert!((hi.cos() - FRAC_PI_2_DD.lo).abs() < 1e-32);
    }
}
