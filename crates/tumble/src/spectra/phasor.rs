//! `(sin, cos)` of `2 pi x` for `x` in turns (cycles), for every phasor the spectra seed: the
//! direct sums' steps and re-seeds, the Lomb-Scargle sums' and the NUFFT's deconvolution
//! phases. One routine, so that every path rounds its phases alike.
//!
//! It needs no libm call: the direct sums re-seed ~N Nf / `SEED_EVERY` phasors, and libm's `sin`
//! plus `cos` cost as much as the sums there.

/// The nearest integer to `x` (ties either way). `f64::round` is a libm call on baseline x86-64
/// (no SSE4.1); adding and subtracting 1.5 * 2^52 rounds exactly in the FPU for |x| < 2^51.
#[inline(always)]
pub(crate) fn round_fast(x: f64) -> f64 {
    const MAGIC: f64 = 6755399441055744.0; // 1.5 * 2^52
    if x.abs() < 2251799813685248.0 {
        (x + MAGIC) - MAGIC
    } else {
        x.round()
    }
}

/// `(sin, cos)` of `2 pi x` for x in cycles, to ~1 ulp, without a libm call (the direct sums
/// re-seed ~N Nf / SEED_EVERY phasors; libm's `sin` + `cos` cost as much as the sums there).
///
/// The whole cycles and then the quarter cycles `q` are removed exactly (`x - round(x)` and
/// `r - q/4` are exact in binary), leaving `|2 pi r'| <= pi/4`, where the Taylor series of sin to
/// `x^17` and of cos to `x^16` are truncated below 6e-17 relative ((pi/4)^18/18!, (pi/4)^16/17!).
#[inline]
pub(crate) fn sin_cos_turns(x: f64) -> (f64, f64) {
    let r = x - round_fast(x);
    let q = round_fast(4.0 * r);
    let a = std::f64::consts::TAU * (r - 0.25 * q);
    let z = a * a;
    // Nested Taylor forms: sin a = a (1 - z/(2 3) (1 - z/(4 5) (...))), likewise cos.
    let mut sp = 1.0 - z * (1.0 / 272.0);
    for d in [210.0, 156.0, 110.0, 72.0, 42.0, 20.0, 6.0] {
        sp = 1.0 - z / d * sp;
    }
    let sn = a * sp;
    let mut cp = 1.0 - z * (1.0 / 240.0);
    for d in [182.0, 132.0, 90.0, 56.0, 30.0, 12.0] {
        cp = 1.0 - z / d * cp;
    }
    let cs = 1.0 - 0.5 * z * cp;
    match (q as i64).rem_euclid(4) {
        0 => (sn, cs),
        1 => (cs, -sn),
        2 => (-sn, -cs),
        _ => (-cs, sn),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_turns_matches_libm() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
        let mut worst = 0.0f64;
        for k in 0..200_000 {
            // Cycles up to 1e4 (f t of the benchmarks is <= 2400), plus exact quarter cycles.
            let x = if k < 64 {
                k as f64 * 0.125
            } else {
                (rng.random::<f64>() - 0.5) * 2e4
            };
            let (s, c) = sin_cos_turns(x);
            let (s0, c0) = (std::f64::consts::TAU * (x - x.round())).sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        // Both are ~1 ulp of values <= 1 from the same reduced argument: 3 ulp of 1 covers both.
        assert!(worst <= 3.0 * f64::EPSILON, "{worst:e}");
    }
}
