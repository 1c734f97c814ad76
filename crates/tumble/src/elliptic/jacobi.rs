//! Jacobi elliptic functions for one fixed parameter m, by descending Landen transformations.

use super::carlson::{TINY_SQ, rd_sq, rf_sq, rj_sq};
use super::dd::{Dd, FRAC_PI_2_DD, two_prod, two_sum};
use super::{EllipticError, SnCnDn, check_m, check_mc, complete_e_mc, complete_pi_mc};

/// Upper bound on the number of Landen steps. Each step roughly squares the complementary modulus
/// on the way down from m near 1 (k'_{i+1} = 2 sqrt(k'_i)/(1 + k'_i)) and then squares m/16 once m
/// is small, so even the smallest positive mc (4.9e-324) needs only 13 steps.
const MAX_LEVELS: usize = 16;
/// Landen levels with k_i below this carry delta = 1 - dn instead of dn (see `ascend`).
/// Chosen by measurement against the tables: 0.1..0.5 all give max errors within 10-15 % of
/// each other, larger values let the cancellation in 1 - delta in.
const DELTA_K: f64 = 0.3;

/// Largest quarter-period count handled by the double-double reduction (Dekker's product is exact
/// for it, and q K is far from overflow).
const MAX_QUARTERS: f64 = 1_125_899_906_842_624.0; // 2^50

/// The descent stops once m_N <= this; the first-order small-m formulas (DLMF 22.10.1-3) then have
/// a truncation error O(m_N^2) <= 2^-60, below the rounding error.
const BOTTOM_M: f64 = 9.313_225_746_154_785e-10; // 2^-30

/// Precomputed data for one parameter `m = k^2` (the parameter, never the modulus k).
///
/// Construction runs the descending Landen (Gauss) sequence k_{i+1} = (1 - k'_i)/(1 + k'_i) in
/// double-double, carrying the complementary moduli k'_i directly so nothing cancels as m -> 1,
/// and computes K(m) = (pi/2) prod(1 + k_i) (1 + m_N/4 + 9 m_N^2/64) in double-double for the
/// argument reduction. See the module documentation for the algorithm and its accuracy.
///
/// ```
/// use tumble::elliptic::Jacobi;
///
/// let jac = Jacobi::new(0.5).unwrap();
/// let k = jac.quarter_period();
/// assert!((k - 1.854_074_677_301_372).abs() < 1e-15);
/// let f = jac.sn_cn_dn(0.3);
/// assert!((f.sn * f.sn + f.cn * f.cn - 1.0).abs() < 1e-15);
/// assert!((f.dn * f.dn + 0.5 * f.sn * f.sn - 1.0).abs() < 1e-15);
/// // sn(K) = 1 and cn(K) = 0, dn(K) = sqrt(1 - m)
/// let at_k = jac.sn_cn_dn(k);
/// assert!((at_k.sn - 1.0).abs() < 1e-15 && at_k.cn.abs() < 1e-15);
/// // the amplitude is continuous: am(u + 2K) = am(u) + pi
/// assert!((jac.am(0.3 + 2.0 * k) - jac.am(0.3) - std::f64::consts::PI).abs() < 1e-14);
/// ```
#[derive(Debug, Clone)]
pub struct Jacobi {
    m: f64,
    mc: f64,
    /// Number of Landen steps N.
    levels: usize,
    /// k_i for i = 1..=N (index i-1).
    k: [f64; MAX_LEVELS],
    /// 1 + k_i rounded.
    opk: [f64; MAX_LEVELS],
    /// 1 - k_i, computed as 2 k'_{i-1}/(1 + k'_{i-1}) without cancellation.
    omk: [f64; MAX_LEVELS],
    /// Parameter m_N at the bottom of the descent.
    m_bottom: f64,
    /// Complementary modulus k'_N at the bottom.
    kc_bottom: f64,
    /// 1 - k'_N = m_N/(1 + k'_N).
    omkc_bottom: f64,
    /// 1 / prod(1 + k_i): maps u to the bottom argument.
    inv_scale: Dd,
    /// K(m) in double-double.
    quarter: Dd,
    /// 1/K(m) rounded, for the quotient estimate.
    inv_quarter: f64,
    /// E(m).
    e: f64,
}

/// Functions of the reduced argument r = u - 2K j with |r| <= K (so cn r >= 0), and j.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Reduced {
    pub j: f64,
    pub sn: f64,
    pub cn: f64,
    pub dn: f64,
}

impl Jacobi {
    /// Data for parameter `m = k^2`, `0 <= m < 1`.
    pub fn new(m: f64) -> Result<Jacobi, EllipticError> {
        check_m(m)?;
        // 1 - m is exact in double-double.
        let (h, l) = two_sum(1.0, -m);
        Ok(Self::build(m, Dd::from_f64(m), Dd::new(h, l)))
    }

    /// Data for the complementary parameter `mc = 1 - m`, `0 < mc <= 1`. The value mc is used
    /// exactly; `m()` returns the rounded `1 - mc`.
    pub fn from_mc(mc: f64) -> Result<Jacobi, EllipticError> {
        check_mc(mc)?;
        let (h, l) = two_sum(1.0, -mc);
        Ok(Self::build(h + l, Dd::new(h, l), Dd::from_f64(mc)))
    }

    fn build(m: f64, m_dd: Dd, mc_dd: Dd) -> Jacobi {
        let one = Dd::from_f64(1.0);
        let mut k = [0.0; MAX_LEVELS];
        let mut omk = [0.0; MAX_LEVELS];
        let mut opk = [0.0; MAX_LEVELS];
        let mut scale = one;
        let mut mi = m_dd;
        let mut kci = mc_dd.sqrt();
        let mut levels = 0;
        while mi.hi > BOTTOM_M && levels < MAX_LEVELS {
            let opkc = one.add(kci);
            // k_{i+1} = (1 - k'_i)/(1 + k'_i) = m_i/(1 + k'_i)^2: no cancellation for small m_i.
            let knext = mi.div(opkc.mul(opkc));
            let omk_next = kci.mul_f64(2.0).div(opkc);
            let kc_next = kci.sqrt().mul_f64(2.0).div(opkc);
            k[levels] = knext.to_f64();
            omk[levels] = omk_next.to_f64();
            opk[levels] = one.add(knext).to_f64();
            scale = scale.mul(one.add(knext));
            mi = knext.mul(knext);
            kci = kc_next;
            levels += 1;
        }
        let mb = mi.to_f64();
        // K(m_N) = (pi/2)(1 + m/4 + 9 m^2/64 + 25 m^3/256 + ...), the m^4 term is below 2^-120.
        // The linear term must use m_N in double-double: m_N/4 rounded to a double would be
        // off by ~2^-86 relative, which the reduction near a zero of sn or cn would expose.
        let series = one
            .add(mi.mul_f64(0.25))
            .add(Dd::from_f64(mb * mb * (9.0 / 64.0 + mb * (25.0 / 256.0))));
        let k_bottom = FRAC_PI_2_DD.mul(series);
        let quarter = k_bottom.mul(scale);
        let mc = mc_dd.to_f64();
        Jacobi {
            m,
            mc,
            levels,
            k,
            opk,
            omk,
            m_bottom: mb,
            kc_bottom: kci.to_f64(),
            omkc_bottom: mb / (1.0 + kci.hi),
            inv_scale: one.div(scale),
            quarter,
            inv_quarter: 1.0 / quarter.hi,
            e: complete_e_mc(m, mc),
        }
    }

    /// The parameter m = k^2.
    pub fn m(&self) -> f64 {
        self.m
    }

    /// The complementary parameter mc = 1 - m.
    pub fn mc(&self) -> f64 {
        self.mc
    }

    /// The quarter period K(m) (rounded from the double-double value used for reduction).
    pub fn quarter_period(&self) -> f64 {
        self.quarter.to_f64()
    }

    /// The complete integral of the second kind E(m).
    pub fn complete_e(&self) -> f64 {
        self.e
    }

    /// The complete integral of the third kind Pi(n | m), n < 1.
    pub fn complete_pi(&self, n: f64) -> Result<f64, EllipticError> {
        complete_pi_mc(n, self.m, self.mc, self.quarter_period())
    }

    /// sn, cn, dn at parameter m for any finite u (reduction modulo 4K in double-double).
    ///
    /// A non-finite u gives NaN components (never a panic).
    #[inline]
    pub fn sn_cn_dn(&self, u: f64) -> SnCnDn {
        let r = self.reduce(u);
        // sn(r + 2Kj) = (-1)^j sn r, cn likewise, dn is 2K-periodic.
        let odd = (r.j * 0.5).fract() != 0.0;
        let sign = if odd { -1.0 } else { 1.0 };
        SnCnDn {
            sn: sign * r.sn,
            cn: sign * r.cn,
            dn: r.dn,
        }
    }

    /// The continuous amplitude am(u): odd, increasing, am(u + 2K) = am(u) + pi.
    ///
    /// A non-finite u gives NaN.
    #[inline]
    pub fn am(&self, u: f64) -> f64 {
        let r = self.reduce(u);
        // |r| <= K so cn r >= 0 and atan2 lies in [-pi/2, pi/2].
        r.j * std::f64::consts::PI + r.sn.atan2(r.cn)
    }

    /// Pi(n; am u | m) with continuous amplitude: for u = 2Kj + r, |r| <= K, this is
    /// 2 j Pi(n|m) + Pi(n; am r | m). `complete_pi` must be `self.complete_pi(n)`.
    ///
    /// Valid for n < 1; for n >= 1 or a non-finite u the result is NaN or infinite.
    #[inline]
    pub fn pi_am(&self, n: f64, complete_pi: f64, u: f64) -> f64 {
        let r = self.reduce(u);
        let base = if r.j == 0.0 {
            0.0
        } else {
            2.0 * r.j * complete_pi
        };
        base + pi_from_scd(n, self.m, self.mc, r.sn, r.cn, r.dn)
    }

    /// E(am u | m) with continuous amplitude: 2 j E(m) + E(am r | m).
    ///
    /// A non-finite u gives NaN.
    #[inline]
    pub fn e_am(&self, u: f64) -> f64 {
        let r = self.reduce(u);
        let base = if r.j == 0.0 { 0.0 } else { 2.0 * r.j * self.e };
        base + e_from_scd(self.m, self.mc, r.sn, r.cn, r.dn)
    }

    /// Reduce u = 2K j + r with |r| <= K and return j with sn, cn, dn of r.
    #[inline]
    pub(crate) fn reduce(&self, u: f64) -> Reduced {
        // Quarter-period count q (nearest integer) and remainder u - qK in double-double.
        let q = (u * self.inv_quarter).round();
        if q.is_nan() || q.abs() > MAX_QUARTERS {
            return self.reduce_huge(u);
        }
        let (p, e) = two_prod(q, self.quarter.hi);
        let (s, f) = two_sum(u, -p);
        let rem = Dd::new(s, f - e - q * self.quarter.lo);
        // Bottom argument t = (u - qK) / prod(1 + k_i), |t| <~ K_N/2 ~ pi/4.
        // Keep t in double-double: its rounding alone would cost |t f'/f| ~ K/2 ulp as m -> 1.
        let t_dd = rem.mul(self.inv_scale);
        let t = t_dd.hi;
        let (sn, cn, delta) = self.bottom(t, t_dd.lo);
        // Whether q is odd, and which way to round it to an even number of quarters 2j.
        let half = q * 0.5;
        let q_odd = half.fract() != 0.0;
        let (j, s0, c0, delta0) = if !q_odd {
            (half, sn, cn, delta)
        } else {
            // r = K + tP (t <= 0) or -K + tP (t > 0); shift by +-K at the bottom:
            // sn -> +-cn/dn, cn -> -+k' sn/dn, dn -> k'/dn, so 1 - dn -> ((1 - k') - delta)/dn.
            let kc = self.kc_bottom;
            let inv_d = 1.0 / (1.0 - delta);
            let delta_shift = (self.omkc_bottom - delta) * inv_d;
            if t <= 0.0 {
                (half - 0.5, cn * inv_d, -kc * sn * inv_d, delta_shift)
            } else {
                (half + 0.5, -cn * inv_d, kc * sn * inv_d, delta_shift)
            }
        };
        let (s, mut c, mut d) = self.ascend(s0, c0, delta0);
        if s * s < 0.25 {
            // Away from the zeros of cn and dn (|r| well inside K) the ladder's products carry
            // ~1 eps per level into cn and dn, while sn is accurate to ~2 eps; cn = sqrt(1 - sn^2)
            // (>= 0 since |r| <= K) and dn = sqrt(1 - m sn^2) (>= sqrt(3)/2, no cancellation)
            // then lose only sn^2/(1 - sn^2) times the error of sn, under 1/3 of it here.
            c = ((1.0 - s) * (1.0 + s)).sqrt();
            d = (1.0 - self.m * s * s).sqrt();
        } else if self.mc < 0.5 && c * c > self.mc {
            // Near m = 1 and where cn^2 dominates mc, dn^2 = mc + m cn^2 (two positive terms)
            // carries cn's error alone, which is smaller than the ladder's accumulated error in dn.
            d = (self.mc + self.m * c * c).sqrt();
        }
        Reduced {
            j,
            sn: s,
            cn: c,
            dn: d,
        }
    }

    /// |u| > 2^50 K (or non-finite u): the spacing of doubles there is comparable to K, so only a
    /// finite, consistent answer is possible. Reduce by an exact fmod modulo 4K first.
    #[cold]
    fn reduce_huge(&self, u: f64) -> Reduced {
        if !u.is_finite() {
            return Reduced {
                j: f64::NAN,
                sn: f64::NAN,
                cn: f64::NAN,
                dn: f64::NAN,
            };
        }
        let period = 4.0 * self.quarter.hi;
        let r = u % period;
        let mut red = self.reduce(r);
        // u - r is an exact multiple of the (rounded) period: two half-periods 2K per period.
        red.j += 2.0 * ((u - r) / period).round();
        red
    }

    /// sn, cn and 1 - dn at the bottom parameter m_N <= 2^-30 (DLMF 22.10.1-22.10.3), for the
    /// argument t + t_lo.
    #[inline(always)]
    fn bottom(&self, t: f64, t_lo: f64) -> (f64, f64, f64) {
        let (s0, c0) = t.sin_cos();
        // First-order correction for the low part of t.
        let s = s0 + t_lo * c0;
        let c = c0 - t_lo * s0;
        let mq = 0.25 * self.m_bottom;
        let w = mq * (t - s * c);
        (s - w * c, c + w * s, 2.0 * mq * s * s)
    }

    /// Climb the Landen ladder from level N to level 0 (DLMF 22.7.2-22.7.3) starting from sn, cn
    /// and delta = 1 - dn at the bottom; returns sn, cn, dn at level 0.
    #[inline(always)]
    fn ascend(&self, mut s: f64, mut c: f64, mut delta: f64) -> (f64, f64, f64) {
        let mut i = self.levels;
        // Lower levels (small k): dn is within k of 1, so carry delta = 1 - dn, which has full
        // relative accuracy; 1 - dn_i = 2 k s^2/(1 + k s^2) on the exact trajectory. Storing dn
        // itself there injects an off-trajectory error of eps/2 per level that the upper (k ~ 1)
        // levels amplify about twofold each; this roughly halves the worst cn, dn errors as m -> 1.
        while i > 0 && self.k[i - 1] < DELTA_K {
            i -= 1;
            let k = self.k[i];
            let inv = 1.0 / (1.0 + k * s * s);
            let s_new = self.opk[i] * s * inv;
            c = (c - c * delta) * inv;
            delta = 2.0 * k * s * s * inv;
            s = s_new;
        }
        let mut d = 1.0 - delta;
        // Upper levels: 1 - k sn^2 is written as (1 - k) + k cn^2 so dn keeps relative accuracy
        // near its minimum sqrt(mc).
        while i > 0 {
            i -= 1;
            let k = self.k[i];
            let inv = 1.0 / (1.0 + k * s * s);
            let s_new = self.opk[i] * s * inv;
            let c_new = c * d * inv;
            let d_new = (self.omk[i] + k * c * c) * inv;
            s = s_new;
            c = c_new;
            d = d_new;
        }
        (s, c, d)
    }
}

/// Pi(n; phi | m) for |phi| <= pi/2 given s = sin phi, c = cos phi >= 0, d = sqrt(1 - m s^2).
#[inline]
pub(crate) fn pi_from_scd(n: f64, m: f64, mc: f64, s: f64, c: f64, d: f64) -> f64 {
    if s == 0.0 {
        return s;
    }
    let s2 = s * s;
    if n > 0.0 {
        // 1 - n s^2 = (1 - n) + n c^2: both terms positive, no cancellation as n, s -> 1.
        let p = (1.0 - n) + n * c * c;
        s * rf_sq(c, d) + (n / 3.0) * s * s2 * rj_sq(c, d, p)
    } else if n == 0.0 {
        s * rf_sq(c, d)
    } else {
        pi_negative_n(n, m, mc, s, c, d)
    }
}

/// Pi(n; phi | m) for n < 0 without cancellation.
///
/// The direct form s R_F + (n/3) s^3 R_J subtracts when n < 0 (by a factor ~ sqrt|n|). The
/// incomplete form of A&S 17.7.17 maps n to N = (m - n)/(1 - n) in (m, 1), 1 - N = mc/(1 - n):
/// Pi(n; phi) = (-n/(m - n)) (mc/(1 - n)) Pi(N; phi) + (m/(m - n)) F(phi)
///              + (rho/(m - n)) atan(rho s c/d),  rho = sqrt(-n (m - n)/(1 - n)),
/// where every term has the sign of s (the elementary term was identified numerically against
/// mpmath and is checked by the tables), and Pi(N; phi) has all-positive Carlson terms.
#[inline]
fn pi_negative_n(n: f64, m: f64, mc: f64, s: f64, c: f64, d: f64) -> f64 {
    let omn = 1.0 - n;
    let mmn = m - n;
    let s2 = s * s;
    let rf = rf_sq(c, d);
    let f = s * rf;
    // rho computed as a product of square roots so that n ~ -1e300 does not overflow.
    let rho = (-n).sqrt() * (mmn / omn).sqrt();
    let mut val = (m / mmn) * f + (rho / mmn) * (rho * s * c / d).atan();
    let om_big_n = mc / omn;
    if om_big_n > 1e-300 {
        let big_n = mmn / omn;
        // 1 - N s^2 = (1 - N) + N c^2, both positive.
        let p = om_big_n + big_n * c * c;
        let pi_big = f + (big_n / 3.0) * s * s2 * rj_sq(c, d, p);
        val += (-n / mmn) * om_big_n * pi_big;
    }
    val
}

/// E(phi | m) for |phi| <= pi/2 given s, c >= 0, d, in the all-positive form
/// E = mc s R_F(c^2, d^2, 1) + (m mc/3) s^3 R_D(c^2, 1, d^2) + m s c/d (from DLMF 19.25.10),
/// which avoids the cancellation of R_F - (m/3) R_D when m -> 1 and phi -> pi/2.
#[inline]
pub(crate) fn e_from_scd(m: f64, mc: f64, s: f64, c: f64, d: f64) -> f64 {
    if s == 0.0 {
        return s;
    }
    let mut val = m * s * c / d;
    val += mc * s * rf_sq(c, d);
    if m != 0.0 {
        if c * c + d * d < TINY_SQ {
            // (mc/3) R_D(c^2, 1, d^2) -> mc/(d (c + d)), ordered so nothing underflows.
            val += m * s * s * s * ((mc / d) / (c + d));
        } else {
            val += (m * mc / 3.0) * s * s * s * rd_sq(c, d);
        }
    }
    val
}
