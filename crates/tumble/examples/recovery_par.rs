use std::time::Instant;
use tumble::recovery::{RecoveryOptions, run, summarize};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let cases: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let opts = RecoveryOptions {
        cases,
        seed,
        ..Default::default()
    };
    let t0 = Instant::now();
    let res = run(&opts, &tumble::progress::NoProgress).unwrap();
    eprintln!("{} cases in {:.1} s", cases, t0.elapsed().as_secs_f64());
    for r in &res {
        let c = &r.case;
        println!(
            "{:3} {:8} {:10} {:?} x={:.2} b={:.2} c={:.2} asp={:5.1} ph={:4.1} {:?} n={:.3} Pl={:.4} Ps={:.4} N={} snr={:.1} rej={} dB={:.1} lat={:?}/{:?} rank={:?} nr={} ind={} err={:?}",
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
            r.indistinguishable_readings,
            r.error
        );
    }
    let s = summarize(&res);
    let a = &s.all;
    let f = |r: &tumble::recovery::Rate| {
        format!(
            "{}/{} = {:.2} [{:.2},{:.2}]",
            r.k, r.n, r.fraction, r.lo, r.hi
        )
    };
    println!(
        "ALL tumblers {} controls {} strong {}",
        a.tumblers, a.controls, a.strong_tumblers
    );
    println!(" single rejected {}", f(&a.single_rejected));
    println!(
        " lattice fit {}  terms {}",
        f(&a.lattice_from_fit),
        f(&a.lattice_from_terms)
    );
    println!(
        " first {}  top3 {}  listed {}",
        f(&a.reading_first),
        f(&a.reading_top3),
        f(&a.reading_listed)
    );
    println!(
        " controls called tumblers {}",
        f(&a.controls_called_tumblers)
    );
    for p in &s.by_pattern {
        println!(
            " {} {}: tumblers {} strong {} rej {} lat {} first {} top3 {} ctrl {}",
            p.pattern,
            p.photometry,
            p.tumblers,
            p.strong_tumblers,
            f(&p.single_rejected),
            f(&p.lattice_from_fit),
            f(&p.reading_first),
            f(&p.reading_top3),
            f(&p.controls_called_tumblers)
        );
    }
}
