//! The blind analysis (`tumble::analysis::analyze`, default options) of synthetic 2000-point
//! campaigns: the speed target is a median under 2 s and a 95th percentile under 5 s on
//! this 2-core machine. Three tumblers (LAM, SAM, relative photometry) and a principal-axis
//! control, rendered by the harness's own observing code.

use criterion::{Criterion, criterion_group, criterion_main};
use tumble::analysis::{AnalysisOptions, analyze};
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::fitting::FitData;
use tumble::progress::NoProgress;
use tumble::recovery::{Case, LawKind, Pattern, Photometry, observe};

/// 50 nights of 8 h at 12 min with 10% lost: about 2000 points.
fn campaign(mode: Option<Mode>, periods: [f64; 2], photometry: Photometry) -> FitData {
    let body = Body::from_semi_axes_km([1.0, 0.7, 0.5]).expect("ellipsoid");
    let (x, energy, p) = match mode {
        Some(m) => {
            let st = SpinState::from_periods_l(&body, m, periods[0], periods[1]).expect("state");
            let p = st.periods();
            (
                st.x(),
                st.energy_km2_per_day2(),
                [p.phi_l_days, p.phi_s_days, p.psi_days],
            )
        }
        None => (0.0, f64::NAN, [periods[0], f64::NAN, f64::NAN]),
    };
    let case = Case {
        index: 0,
        pattern: Pattern::Campaign,
        photometry,
        mode,
        x,
        b_over_a: 0.7,
        c_over_a: 0.5,
        aspect_deg: 55.0,
        phase_deg: 20.0,
        sun_position_angle_deg: 30.0,
        law: LawKind::Lambert,
        noise_mag: 0.02,
        p_phi_l_days: p[0],
        p_phi_s_days: p[1],
        p_psi_days: p[2],
        energy_km2_per_day2: energy,
        phi0_rad: 0.3,
        t_offset_days: 0.0,
        windows_days: (0..50).map(|k| (k as f64, k as f64 + 8.0 / 24.0)).collect(),
        cadence_days: 12.0 / 1440.0,
        observing_seed: 17,
    };
    observe(&case)
        .expect("observation")
        .fit_data()
        .expect("data")
}

fn bench(c: &mut Criterion) {
    let cases = [
        ("lam", Some(Mode::Lam), [0.31, 0.47], Photometry::Calibrated),
        ("sam", Some(Mode::Sam), [0.42, 1.3], Photometry::Calibrated),
        (
            "lam_relative",
            Some(Mode::Lam),
            [0.31, 0.47],
            Photometry::Relative,
        ),
        (
            "principal_axis",
            None,
            [0.29, f64::NAN],
            Photometry::Calibrated,
        ),
    ];
    let mut g = c.benchmark_group("blind_analysis_2000_points");
    g.sample_size(10);
    for (name, mode, periods, phot) in cases {
        let data = campaign(mode, periods, phot);
        eprintln!("{name}: {} points", data.len());
        g.bench_function(name, |b| {
            b.iter(|| analyze(&data, &AnalysisOptions::default(), &NoProgress).expect("analysis"))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
