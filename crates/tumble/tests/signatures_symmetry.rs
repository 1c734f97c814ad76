//! The ellipsoid's selection rule (module docs of `tumble::signatures`), checked on ideal rendered
//! lightcurves: LAM shows no odd `m_L`, SAM no odd `m_S`; a principal-axis rotator shows only even
//! harmonics of its rotation frequency. A control with a tilted mesh shows the check can fail.

use std::f64::consts::PI;

use tumble::dynamics::{Body, Mode, SpinState};
use tumble::geometry::Geometry;
use tumble::progress::NoProgress;
use tumble::rendering::{RenderPath, Scene, even_times, render};
use tumble::scattering::{HapkeParams, ScatteringLaw};
use tumble::shapes::Mesh;
use tumble::signatures::{BaseFrequencies, Label, ellipsoid_forbids};
use tumble::spectra::{FftOptions, Taper, fft_power_spectrum};
use tumble::timeseries::TimeSeries;

/// Long enough that the closest forbidden/allowed pair of Table 1 is far out in the window's
/// sidelobes: in LAM 6x5x3 the forbidden (0, 3) lies `|f_phi_L - 3 f_psi| = 0.236` c/d from the
/// strongest line A, 14 bins at 60 d.
const SPAN_DAYS: f64 = 60.0;
/// The paper's ideal curves are continuous; 5 min puts Nyquist (144 c/d) far above |n|,|m| <= 4.
const STEP_DAYS: f64 = 5.0 / 1440.0;
/// The selection rule is exact; what is left is window leakage and rounding. Data tapered by Hann
/// before the FFT's own Hann taper have a sin^4 window, whose power sidelobes fall like k^-10
/// (Hann alone: k^-6, ~1e-7 at 14 bins, which would hide the rule). At >= 14 bins the leakage
/// of a unit line is < 1e-11; 1e-8 leaves room for the many lines and the mesh's faceting.
const FORBIDDEN_MAX_REL_POWER: f64 = 1e-8;
/// Allowed signatures must stand clearly above the forbidden level (two decades).
const ALLOWED_MIN_REL_POWER: f64 = 1e-6;
/// Main-lobe half-width of the sin^4 window, 3/T: a line's power is the maximum within +-3 bins.
const LOBE_HALF_WIDTH_BINS: i64 = 3;
/// A broken symmetry must show: the tilted-mesh control must exceed this at some forbidden line.
const BROKEN_MIN_REL_POWER: f64 = 1e-5;

struct Case {
    name: &'static str,
    mode: Mode,
    semi_axes_km: [f64; 3],
    p_phi_l_days: f64,
    p_psi_days: f64,
}

/// Table 1 of the paper (L-convention periods).
const CASES: [Case; 4] = [
    Case {
        name: "LAM 6x5x3",
        mode: Mode::Lam,
        semi_axes_km: [6.0, 5.0, 3.0],
        p_phi_l_days: 0.171,
        p_psi_days: 0.493,
    },
    Case {
        name: "LAM 6x3.5x3",
        mode: Mode::Lam,
        semi_axes_km: [6.0, 3.5, 3.0],
        p_phi_l_days: 0.317,
        p_psi_days: 0.377,
    },
    Case {
        name: "SAM 6x5x3",
        mode: Mode::Sam,
        semi_axes_km: [6.0, 5.0, 3.0],
        p_phi_l_days: 0.317,
        p_psi_days: 0.692,
    },
    Case {
        name: "SAM 6x3.5x3",
        mode: Mode::Sam,
        semi_axes_km: [6.0, 3.5, 3.0],
        p_phi_l_days: 0.171,
        p_psi_days: 0.613,
    },
];

fn laws() -> [ScatteringLaw; 2] {
    [
        ScatteringLaw::Hapke(HapkeParams::c_type()),
        ScatteringLaw::Lambert { albedo: 0.5 },
    ]
}

/// (aspect, Sun position angle) in degrees, at 2 deg phase: near the pole (geo 1), near the
/// equator (geo 2), two arbitrary ones.
const GEOMETRIES_DEG: [(f64, f64); 4] = [(4.0, 30.0), (87.0, 60.0), (50.0, 110.0), (123.0, 250.0)];

fn geometry(aspect_deg: f64, pa_deg: f64) -> Geometry {
    Geometry::from_angles(
        aspect_deg.to_radians(),
        2f64.to_radians(),
        pa_deg.to_radians(),
    )
    .unwrap()
}

/// Power spectrum (sin^4 window) of the ideal magnitudes; the power is relative to its maximum.
struct Spectrum {
    df_cpd: f64,
    rel_power: Vec<f64>,
}

impl Spectrum {
    fn of(mesh: &Mesh, state: &SpinState, geometry: &Geometry, law: &ScatteringLaw) -> Spectrum {
        let times = even_times(0.0, SPAN_DAYS, STEP_DAYS);
        let scene = Scene {
            mesh,
            state,
            geometry,
            law,
        };
        let lc = render(&scene, &times, RenderPath::Fast, &NoProgress).unwrap();
        let n = lc.mag.len();
        let mean = lc.mag.iter().sum::<f64>() / n as f64;
        let tapered: Vec<f64> = lc
            .mag
            .iter()
            .enumerate()
            .map(|(j, m)| (PI * j as f64 / (n - 1) as f64).sin().powi(2) * (m - mean))
            .collect();
        let series = TimeSeries::new(lc.time_days, tapered, None).unwrap();
        let opts = FftOptions {
            taper: Taper::Hann,
            ..FftOptions::default()
        };
        let sp = fft_power_spectrum(&series, &opts).unwrap();
        let max = sp.values.iter().copied().fold(0.0, f64::max);
        Spectrum {
            df_cpd: sp.grid.df_cpd(),
            rel_power: sp.values.iter().map(|p| p / max).collect(),
        }
    }

    /// Relative power of a line at `freq_cpd` (maximum over its main lobe).
    fn at(&self, freq_cpd: f64) -> f64 {
        let k = (freq_cpd.abs() / self.df_cpd).round() as i64;
        (k - LOBE_HALF_WIDTH_BINS..=k + LOBE_HALF_WIDTH_BINS)
            .filter_map(|j| usize::try_from(j).ok())
            .filter_map(|j| self.rel_power.get(j).copied())
            .fold(0.0, f64::max)
    }

    fn argmax_cpd(&self) -> f64 {
        let k = (0..self.rel_power.len())
            .max_by(|&a, &b| self.rel_power[a].total_cmp(&self.rel_power[b]))
            .unwrap();
        k as f64 * self.df_cpd
    }
}

/// Combinations `|n|, |m| <= 4` with `f > 0` (one of each `+-` pair).
fn combos(base: &BaseFrequencies) -> Vec<(i32, i32, f64)> {
    let mut v = Vec::new();
    for n in -4..=4 {
        for m in -4..=4 {
            let f = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
            if f > 0.0 {
                v.push((n, m, f));
            }
        }
    }
    v
}

/// The worst forbidden line `(n, m, rel_power)`.
fn worst_forbidden(sp: &Spectrum, mode: Mode, base: &BaseFrequencies) -> (i32, i32, f64) {
    combos(base)
        .into_iter()
        .filter(|&(n, m, _)| ellipsoid_forbids(mode, n, m))
        .map(|(n, m, f)| (n, m, sp.at(f)))
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .unwrap()
}

fn check_rule(geometries: &[(f64, f64)], resolution: usize) {
    for case in &CASES {
        let body = Body::from_semi_axes_km(case.semi_axes_km).unwrap();
        let state = SpinState::from_periods_l(&body, case.mode, case.p_phi_l_days, case.p_psi_days)
            .unwrap();
        let base = BaseFrequencies::from_periods(&state.periods());
        let mesh = Mesh::ellipsoid(case.semi_axes_km, resolution).unwrap();
        for law in laws() {
            for &(aspect, pa) in geometries {
                let sp = Spectrum::of(&mesh, &state, &geometry(aspect, pa), &law);
                let law_name = if matches!(law, ScatteringLaw::Lambert { .. }) {
                    "Lambert"
                } else {
                    "Hapke C"
                };
                let what = format!("{} {law_name} aspect {aspect} pa {pa}", case.name);
                let (n, m, worst) = worst_forbidden(&sp, case.mode, &base);
                eprintln!("{what}: worst forbidden ({n}, {m}) {worst:.1e}");
                assert!(
                    worst < FORBIDDEN_MAX_REL_POWER,
                    "{what}: forbidden ({n}, {m}) has relative power {worst:e}"
                );
                // The strongest line is a combination, and an allowed one.
                let f_max = sp.argmax_cpd();
                let (n, m, _) = combos(&base)
                    .into_iter()
                    .min_by(|a, b| (a.2 - f_max).abs().total_cmp(&(b.2 - f_max).abs()))
                    .unwrap();
                let f_nm = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
                assert!(
                    (f_nm - f_max).abs() <= 1.5 * sp.df_cpd,
                    "{what}: maximum {f_max}"
                );
                assert!(!ellipsoid_forbids(case.mode, n, m), "{what}: ({n}, {m})");
            }
        }
    }
}

/// Geometry 3 of the list (generic): every allowed Table-2 label is present, every forbidden
/// combination absent, for both scattering laws.
#[test]
fn ellipsoid_selection_rule_generic_geometry() {
    check_rule(&GEOMETRIES_DEG[2..3], 24);
    // Allowed labels appear (in the generic geometry).
    for case in &CASES {
        let body = Body::from_semi_axes_km(case.semi_axes_km).unwrap();
        let state = SpinState::from_periods_l(&body, case.mode, case.p_phi_l_days, case.p_psi_days)
            .unwrap();
        let base = BaseFrequencies::from_periods(&state.periods());
        let mesh = Mesh::ellipsoid(case.semi_axes_km, 24).unwrap();
        let (aspect, pa) = GEOMETRIES_DEG[2];
        for law in laws() {
            let sp = Spectrum::of(&mesh, &state, &geometry(aspect, pa), &law);
            for (label, n, m) in Label::ALL {
                let f = n as f64 * base.f_phi_l_cpd + m as f64 * base.f_psi_cpd;
                let p = sp.at(f);
                if ellipsoid_forbids(case.mode, n, m) {
                    assert!(p < FORBIDDEN_MAX_REL_POWER, "{} {label}: {p:e}", case.name);
                } else {
                    assert!(p > ALLOWED_MIN_REL_POWER, "{} {label}: {p:e}", case.name);
                }
            }
        }
    }
}

/// The paper's Table 2 never lists D among the LAMs, nor A or F among the SAMs: the rule says why.
#[test]
fn selection_rule_matches_table_2_gaps() {
    let forbidden = |mode| {
        Label::ALL
            .iter()
            .filter(|&&(_, n, m)| ellipsoid_forbids(mode, n, m))
            .map(|&(l, _, _)| l)
            .collect::<Vec<_>>()
    };
    assert_eq!(forbidden(Mode::Lam), vec![Label::D]);
    assert_eq!(forbidden(Mode::Sam), vec![Label::A, Label::F]);
    // Folding (n, m) -> (-n, -m) keeps the parity, so the rule is well defined on peaks.
    for n in -5..=5 {
        for m in -5..=5 {
            for mode in [Mode::Lam, Mode::Sam] {
                assert_eq!(
                    ellipsoid_forbids(mode, n, m),
                    ellipsoid_forbids(mode, -n, -m)
                );
            }
        }
    }
}

/// All four geometries (pole-on, equator-on, two arbitrary) at a finer mesh.
#[test]
#[ignore = "heavy: 32 lightcurves at mesh resolution 32 (~10 s at opt-level 2)"]
fn ellipsoid_selection_rule_all_geometries() {
    check_rule(&GEOMETRIES_DEG, 32);
}

/// Control: tilting the mesh by 15 deg against the principal axes of the dynamics removes the
/// half-turn symmetry, and forbidden lines appear well above the threshold. Without this the
/// checks above could pass for a reason other than the symmetry (e.g. a wrong frequency grid).
#[test]
fn broken_symmetry_shows_forbidden_lines() {
    let (s, c) = 15f64.to_radians().sin_cos();
    // Rotation by 15 deg about (1, 1, 1)/sqrt 3 (Rodrigues).
    let u = [1.0 / 3f64.sqrt(); 3];
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let delta = if i == j { 1.0 } else { 0.0 };
            let cross = match (i, j) {
                (0, 1) => -u[2],
                (1, 0) => u[2],
                (0, 2) => u[1],
                (2, 0) => -u[1],
                (1, 2) => -u[0],
                (2, 1) => u[0],
                _ => 0.0,
            };
            *x = c * delta + s * cross + (1.0 - c) * u[i] * u[j];
        }
    }
    for case in [&CASES[0], &CASES[2]] {
        let body = Body::from_semi_axes_km(case.semi_axes_km).unwrap();
        let state = SpinState::from_periods_l(&body, case.mode, case.p_phi_l_days, case.p_psi_days)
            .unwrap();
        let base = BaseFrequencies::from_periods(&state.periods());
        let mesh = Mesh::ellipsoid(case.semi_axes_km, 24)
            .unwrap()
            .transformed(r, [0.0; 3]);
        let (aspect, pa) = GEOMETRIES_DEG[2];
        let law = ScatteringLaw::Lambert { albedo: 0.5 };
        let sp = Spectrum::of(&mesh, &state, &geometry(aspect, pa), &law);
        let (n, m, worst) = worst_forbidden(&sp, case.mode, &base);
        eprintln!(
            "{} tilted: strongest forbidden ({n}, {m}) {worst:.1e}",
            case.name
        );
        assert!(
            worst > BROKEN_MIN_REL_POWER,
            "{}: strongest 'forbidden' ({n}, {m}) only {worst:e}",
            case.name
        );
    }
}

/// Principal-axis rotation (x = 0) about the long (LAM) or short (SAM) axis: only even harmonics
/// of `f_rot = M / (2 pi I)`.
#[test]
fn principal_axis_limit_has_only_even_harmonics() {
    let axes = [6.0, 5.0, 3.0];
    let body = Body::from_semi_axes_km(axes).unwrap();
    let [i_l, _, i_s] = body.moments_km2();
    let mesh = Mesh::ellipsoid(axes, 24).unwrap();
    let energy_km2_per_day2 = 1000.0;
    for (moment_km2, mode) in [(i_l, Mode::Lam), (i_s, Mode::Sam)] {
        let state = SpinState::from_m2e(&body, moment_km2, energy_km2_per_day2).unwrap();
        assert_eq!(state.mode(), mode);
        assert!(state.is_principal_axis());
        let f_rot_cpd = state.momentum_km2_per_day() / (2.0 * PI * moment_km2);
        let (aspect, pa) = GEOMETRIES_DEG[2];
        for law in laws() {
            let sp = Spectrum::of(&mesh, &state, &geometry(aspect, pa), &law);
            for k in 1..=8 {
                let p = sp.at(k as f64 * f_rot_cpd);
                if k % 2 == 1 {
                    eprintln!("{mode} PA harmonic {k}: {p:.1e}");
                    assert!(p < FORBIDDEN_MAX_REL_POWER, "{mode} harmonic {k}: {p:e}");
                }
            }
            assert!(sp.at(2.0 * f_rot_cpd) > 0.1, "{mode}: second harmonic");
            assert!((sp.argmax_cpd() - 2.0 * f_rot_cpd).abs() <= 1.5 * sp.df_cpd);
        }
    }
}
