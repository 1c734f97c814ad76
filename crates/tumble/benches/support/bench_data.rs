//! The benchmark series of `../shared/bench-data/` (`t_days,mag,err`), for the spectra benches.

use tumble::timeseries::TimeSeries;

/// Load `name` (`small`, `large`, `ideal`); `with_errors` keeps the `err` column as weights.
/// `None` when the shared folder is absent (the benches then skip with a message).
pub fn load(name: &str, with_errors: bool) -> Option<TimeSeries> {
    let path = format!(
        "{}/../../../shared/bench-data/{name}.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).ok()?;
    let (mut t, mut m, mut e) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines().skip(1) {
        let mut f = line
            .split(',')
            .map(|x| x.trim().parse::<f64>().expect("numeric CSV"));
        t.push(f.next()?);
        m.push(f.next()?);
        e.push(f.next()?);
    }
    TimeSeries::new(t, m, with_errors.then_some(e)).ok()
}
