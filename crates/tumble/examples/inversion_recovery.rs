//! Injection and recovery of the physical-model inversion through the harness's campaigns:
//! `cargo run --release --example inversion_recovery -- CASES SEED [relative|calibrated]
//! [lattice] [K] [ONLY]` (`ONLY`, a comma-separated list of case indices, runs those alone; `lattice` adds [`tumble::inversion::lattice_seeds`] to the ranked readings, `K`
//! the best K readings of each alternative lattice, [`tumble::inversion::alternative_seeds`]). Each case is a
//! harness campaign (tumbler or principal-axis control, rendered by the facet render with
//! Lommel-Seeliger scattering, 0.02 mag noise); the blind analysis seeds the inversion (phase
//! angle known) and the best solution is scored against the truth: mode, both periods within
//! 3 sigma, axis ratios within 0.05, the pole within 10 deg of the truth or one of its
//! fixed-geometry equivalents, and a tumbler preferred by the BIC by more than
//! `MODEL_CHOICE_DELTA_BIC` (10); controls must come out principal-axis (or undecided, where the
//! simpler principal-axis model stands). Each line also shows the rank of the true reading in the analysis
//! (the inversion starts from the readings) and the fit started from the truth, for comparison.
use std::time::Instant;
use tumble::analysis::{AnalysisOptions, analyze};
use tumble::inversion::{
    InversionData, InversionOptions, ModelParams, ModelVerdict, RotationModel, invert,
    pole_separation_deg, seeds_from_report,
};
use tumble::progress::NoProgress;
use tumble::recovery::{LawKind, Pattern, Photometry, RecoveryOptions, draw_case, observe};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let cases: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(10);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let relative = args.get(3).is_some_and(|s| s == "relative");
    let with_lattice = args.get(4).is_some_and(|s| s == "lattice");
    // Ranked readings per alternative lattice (`alternative_seeds`), 0 for none.
    let per_alternative: usize = args.get(5).and_then(|s| s.parse().ok()).unwrap_or(0);
    let only: Option<Vec<usize>> = args
        .get(6)
        .map(|s| s.split(',').filter_map(|x| x.trim().parse().ok()).collect());
    let opts = RecoveryOptions {
        seed,
        patterns: vec![Pattern::Campaign],
        noise_mag: [0.02, 0.02],
        ..RecoveryOptions::default()
    };
    let (mut ok, mut n, mut ctrl_ok, mut ctrl_n) = (0, 0, 0, 0);
    let mut times = Vec::new();
    for i in 0..cases {
        if only.as_ref().is_some_and(|o| !o.contains(&i)) {
            continue;
        }
        let mut c = draw_case(&opts, i);
        c.law = LawKind::LommelSeeliger;
        c.photometry = if relative {
            Photometry::Relative
        } else {
            Photometry::Calibrated
        };
        let Ok(obs) = observe(&c) else { continue };
        let fd = obs.fit_data().unwrap();
        let t = Instant::now();
        let rep = analyze(&fd, &AnalysisOptions::default(), &NoProgress).unwrap();
        let mut seeds = seeds_from_report(&rep, 200);
        if with_lattice {
            seeds.extend(tumble::inversion::lattice_seeds(&rep, fd.span_days()));
        }
        seeds.extend(
            tumble::inversion::alternative_seeds(
                &fd,
                &rep,
                &AnalysisOptions::default(),
                per_alternative,
                &NoProgress,
            )
            .unwrap(),
        );
        let true_rank = rep.readings_ranked.iter().position(|r| {
            Some(r.reading.mode) == c.mode
                && (r.reading.p_phi_l_days / c.p_phi_l_days - 1.0).abs() < 0.01
                && (r.reading.p_psi_days / c.p_psi_days - 1.0).abs() < 0.01
        });
        let seeded = c.mode.is_none()
            || seeds.iter().any(|s| {
                s.model == RotationModel::Tumbler(c.mode.unwrap())
                    && (s.p_phi_l_days / c.p_phi_l_days - 1.0).abs() < 0.01
                    && (s.p_psi_days / c.p_psi_days - 1.0).abs() < 0.01
            });
        let n_seeds = seeds.len();
        let data = InversionData::from_fit_data(&fd).unwrap();
        let iopts = InversionOptions {
            phase_deg: Some(c.phase_deg),
            ..InversionOptions::default()
        };
        let inv = invert(&data, &seeds, &iopts, &NoProgress);
        let secs = t.elapsed().as_secs_f64();
        times.push(secs);
        let Ok(inv) = inv else {
            println!("{i}: error {:?}", inv.err());
            continue;
        };
        let b = &inv.solutions[0];
        let truth = ModelParams {
            model: c
                .mode
                .map_or(RotationModel::PrincipalAxis, RotationModel::Tumbler),
            p_phi_l_days: c.p_phi_l_days,
            p_psi_days: c.p_psi_days,
            b_over_a: c.b_over_a,
            c_over_a: c.c_over_a,
            phi0_rad: 0.0,
            t0_days: 0.0,
            aspect_deg: c.aspect_deg,
            phase_deg: c.phase_deg,
            sun_position_angle_deg: c.sun_position_angle_deg,
            lambda_deg: f64::NAN,
            beta_deg: f64::NAN,
        };
        // The truth's own minimum (started at the true pole and shape), for comparison.
        let tseed = tumble::inversion::Seed {
            model: truth.model,
            p_phi_l_days: truth.p_phi_l_days,
            p_psi_days: truth.p_psi_days,
            b_over_a: truth.b_over_a,
            c_over_a: truth.c_over_a,
            aspect_deg: truth.aspect_deg,
            sun_position_angle_deg: truth.sun_position_angle_deg,
        };
        let tinv = invert(&data, &[tseed], &iopts, &NoProgress).ok();
        let t_chi2 = tinv
            .as_ref()
            .map_or(f64::NAN, |t| t.solutions[0].chi2 - b.chi2);
        let t_pole = tinv
            .as_ref()
            .and_then(|t| pole_separation_deg(&t.solutions[0].params, &truth))
            .map_or(f64::NAN, |x| x.0);
        let kept_pole = inv
            .solutions
            .iter()
            .filter_map(|s| pole_separation_deg(&s.params, &truth))
            .map(|(_, m)| m)
            .fold(f64::INFINITY, f64::min);
        let (d, m) = pole_separation_deg(&b.params, &truth).unwrap_or((f64::NAN, f64::NAN));
        let z = |x: f64, y: f64, s: Option<f64>| (x - y).abs() / s.unwrap_or(f64::NAN);
        let z_phi = z(b.params.p_phi_l_days, c.p_phi_l_days, b.sigma_p_phi_l_days);
        let z_psi = z(b.params.p_psi_days, c.p_psi_days, b.sigma_p_psi_days);
        let db = (b.params.b_over_a - c.b_over_a).abs();
        let dc = (b.params.c_over_a - c.c_over_a).abs();
        // The model kind is chosen by the BIC (a tumbler always fits at least as well by
        // chi^2): a tumbler only when its BIC is lower by more than MODEL_CHOICE_DELTA_BIC; within
        // it the simpler principal-axis model stands.
        let verdict = inv.verdict();
        let pa_preferred = matches!(
            verdict,
            ModelVerdict::PrincipalAxis | ModelVerdict::Undecided
        );
        let good = if c.mode.is_none() {
            ctrl_n += 1;
            let g = pa_preferred;
            ctrl_ok += usize::from(g);
            g
        } else {
            n += 1;
            let g = b.params.model == truth.model
                && verdict == ModelVerdict::Tumbler
                && z_phi <= 3.0
                && z_psi <= 3.0
                && db <= 0.05
                && dc <= 0.05
                && m <= 10.0;
            ok += usize::from(g);
            g
        };
        println!(
            "{i:3} {} N={} T={:.0} truth {} x={:.2} P=({:.4},{:.4}) b={:.2} c={:.2} asp={:.0} pa={:.0} ph={:.0} | fit {:.0}/{:.0} {} P=({:.4},{:.4}) z=({:.1},{:.1}) db={:.3} dc={:.3} pole {:.1}/{:.1} (sigma aspect {:.1}, Sun PA {:.1}) chi2r {:.2} sols {} dBIC(T-PA) {:?} {:.1}s rank {:?} truth-start dchi2 {:.1} pole {:.1}; kept best pole {:.1} seeds {} seeded {} {}",
            c.photometry.name(),
            fd.len(),
            fd.span_days(),
            truth.model.name(),
            c.x,
            c.p_phi_l_days,
            c.p_psi_days,
            c.b_over_a,
            c.c_over_a,
            c.aspect_deg,
            c.sun_position_angle_deg,
            c.phase_deg,
            b.params.aspect_deg,
            b.params.sun_position_angle_deg,
            b.params.model.name(),
            b.params.p_phi_l_days,
            b.params.p_psi_days,
            z_phi,
            z_psi,
            db,
            dc,
            d,
            m,
            b.sigma_aspect_deg.unwrap_or(f64::NAN),
            b.sigma_sun_position_angle_deg.unwrap_or(f64::NAN),
            b.reduced_chi2,
            inv.solutions.len(),
            inv.tumbler_minus_principal_axis_bic.map(|x| x.round()),
            secs,
            true_rank.map(|r| r + 1),
            t_chi2,
            t_pole,
            kept_pole,
            n_seeds,
            seeded,
            if good { "OK" } else { "MISS" }
        );
    }
    times.sort_by(f64::total_cmp);
    println!(
        "tumblers recovered {ok}/{n}; controls principal-axis {ctrl_ok}/{ctrl_n}; median {:.1} s, max {:.1} s",
        times.get(times.len() / 2).copied().unwrap_or(f64::NAN),
        times.last().copied().unwrap_or(f64::NAN)
    );
}
