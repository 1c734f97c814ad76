use tumble::recovery::{RecoveryOptions, draw_case, observe};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let idx: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let opts = RecoveryOptions { seed, ..Default::default() };
    let c = draw_case(&opts, idx);
    let data = observe(&c).unwrap().fit_data().unwrap();
    let f1: f64 = args[3].parse().unwrap();
    let f2: f64 = args[4].parse().unwrap();
    for order in 2..=6 {
        let fit = tumble::fitting::fit(&data, &[f1, f2], order, true).unwrap();
        let sub = tumble::fitting::supported_lattice(&data, &fit);
        println!("order {order}: f=({:.5},{:.5}) bic {:.1} chi2r {:.3} supported {:?}", fit.freqs_cpd[0], fit.freqs_cpd[1], fit.bic, fit.reduced_chi2, sub);
        let mut ts: Vec<_> = fit.terms.iter().collect();
        ts.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));
        for t in ts.iter().take(10) { print!(" ({},{}):{:.3}/{:.1}", t.term.j, t.term.k, t.amplitude_mag, t.snr); }
        println!();
    }
}
