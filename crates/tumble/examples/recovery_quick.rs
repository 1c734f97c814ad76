use std::time::Instant;
use tumble::recovery::{RecoveryOptions, draw_case, observe, run_case, summarize, truth};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let cases: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let first: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0);
    let opts = RecoveryOptions {
        cases,
        seed,
        ..Default::default()
    };
    let t0 = Instant::now();
    let mut res = Vec::new();
    for i in first..first + cases {
        let c = draw_case(&opts, i);
        let t1 = Instant::now();
        let obs = observe(&c);
        let t_obs = t1.elapsed().as_secs_f64();
        let t2 = Instant::now();
        let _tr = obs.as_ref().ok().map(|o| truth(&c, o));
        let t_truth = t2.elapsed().as_secs_f64();
        let t3 = Instant::now();
        let r = run_case(&opts, c);
        let t_all = t3.elapsed().as_secs_f64();
        let c = &r.case;
        println!(
            "{:3} {:8} {:10} {:?} x={:.2} b={:.2} c={:.2} asp={:5.1} ph={:4.1} {:?} n={:.3} Pl={:.4} Ps={:.4} N={} snr={:.1} rej={} dB={:.1} lat={:?}/{:?} rank={:?} nr={} t=({:.2},{:.2},{:.2}) err={:?}",
            c.index,
            c.pattern.name(),
            c.photometry.name(),
            c.mode,
            c.x,
            c.b_over_a,
            c.c_over_a,
            c.aspect_deg,
            c.phase_deg,
            c.law,
            c.noise_mag,
            c.p_phi_l_days,
            c.p_psi_days,
            r.n_points,
            r.weakest_needed_snr,
            r.single_period_rejected,
            r.delta_bic.unwrap_or(f64::NAN),
            r.lattice_from_fit,
            r.lattice_from_terms,
            r.true_reading_rank,
            r.readings,
            t_obs,
            t_truth,
            t_all,
            r.error
        );
        res.push(r);
    }
    eprintln!("{} cases in {:.1} s", cases, t0.elapsed().as_secs_f64());
    let s = summarize(&res);
    println!("{}", serde_json::to_string_pretty(&s.all).unwrap());
}
