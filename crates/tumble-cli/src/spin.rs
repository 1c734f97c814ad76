//! `tumble spin` and `tumble table1`: spin states from flags, printed as a table or as the
//! library's reports ([`tumble::dynamics::report`]).

use anyhow::{Context, Result, bail};
use clap::Args;
use tumble::dynamics::report::{PrincipalAxisRotation, SpinReport};
use tumble::dynamics::{Body, Mode, PeriodSolutions, SpinState, solve_periods_l, solve_periods_s};
use tumble::paper::Table1Report;

use crate::output::pretty_json;

#[derive(Args)]
pub struct SpinArgs {
    /// Ellipsoid semi-axes a,b,c in km (any order).
    #[arg(long, value_name = "A,B,C", value_parser = parse_triple, conflicts_with = "moments_km2")]
    semi_axes_km: Option<[f64; 3]>,
    /// Principal moments of inertia per unit mass in km^2 (any order).
    #[arg(long, value_name = "IL,II,IS", value_parser = parse_triple)]
    moments_km2: Option<[f64; 3]>,
    /// Rotation mode for a state given by periods: lam or sam.
    #[arg(long)]
    mode: Option<String>,
    /// L-convention precession period P_phi_L (days); needs --p-psi-days.
    #[arg(long)]
    p_phi_l_days: Option<f64>,
    /// S-convention precession period P_phi_S (days); needs --p-psi-days.
    #[arg(long)]
    p_phi_s_days: Option<f64>,
    /// P_psi (days), the same in both conventions (eq 9); with --p-phi-l-days or
    /// --p-phi-s-days (`--p-psi-l-days` is the same flag, kept for old scripts).
    #[arg(long, alias = "p-psi-l-days")]
    p_psi_days: Option<f64>,
    /// Body angular velocity at t = 0, W_l,W_i,W_s in rad/day.
    #[arg(long, value_name = "WL,WI,WS", value_parser = parse_triple, allow_hyphen_values = true)]
    omega_rad_per_day: Option<[f64; 3]>,
    /// Rotational energy per unit mass E/mu (km^2/day^2); with --momentum-km2-per-day or --m2e-km2.
    #[arg(long)]
    energy_km2_per_day2: Option<f64>,
    /// Angular momentum per unit mass M/mu (km^2/day).
    #[arg(long)]
    momentum_km2_per_day: Option<f64>,
    /// M^2/(2E) per unit mass (km^2).
    #[arg(long)]
    m2e_km2: Option<f64>,
    /// For a state given by periods, also solve the other mode and report it.
    #[arg(long)]
    both: bool,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn parse_triple(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "expected three comma-separated numbers, got {} in {s:?}",
            parts.len()
        ));
    }
    let mut out = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        out[k] = p
            .parse::<f64>()
            .map_err(|e| format!("value {} ({p:?}) is not a number: {e}", k + 1))?;
    }
    Ok(out)
}

fn body_from(args: &SpinArgs) -> Result<Body> {
    match (args.semi_axes_km, args.moments_km2) {
        (Some(a), None) => Body::from_semi_axes_km(a).context("--semi-axes-km"),
        (None, Some(m)) => Body::from_moments_km2(m).context("--moments-km2"),
        _ => bail!("give the shape: --semi-axes-km A,B,C or --moments-km2 IL,II,IS"),
    }
}

type PeriodSolver = fn(&Body, f64, f64) -> PeriodSolutions;
/// Whether the form was given, its (P_phi, P_psi), the message when incomplete, its solver.
type PeriodForm = (bool, (Option<f64>, Option<f64>), &'static str, PeriodSolver);

/// The state and, for a period request, the solutions in both modes.
fn state_from(args: &SpinArgs, body: &Body) -> Result<(SpinState, Option<PeriodSolutions>)> {
    let mode = || -> Result<Mode> {
        let name = args
            .mode
            .as_deref()
            .context("a state given by periods needs --mode lam or --mode sam")?;
        name.parse::<Mode>().context("--mode")
    };
    // One P_psi for both conventions: the P_phi given says which.
    let l_pair = (args.p_phi_l_days, args.p_psi_days);
    let s_pair = (args.p_phi_s_days, args.p_psi_days);
    if args.p_phi_l_days.is_some() && args.p_phi_s_days.is_some() {
        bail!("give one of --p-phi-l-days and --p-phi-s-days (each with --p-psi-days)");
    }
    let forms = [
        l_pair.0.is_some() || (l_pair.1.is_some() && s_pair.0.is_none()),
        s_pair.0.is_some(),
        args.omega_rad_per_day.is_some(),
        args.energy_km2_per_day2.is_some()
            || args.momentum_km2_per_day.is_some()
            || args.m2e_km2.is_some(),
    ];
    if forms.iter().filter(|&&f| f).count() != 1 {
        bail!(
            "give exactly one state: --p-phi-l-days or --p-phi-s-days with --p-psi-days, \
             --omega-rad-per-day, or --energy-km2-per-day2 with --momentum-km2-per-day \
             or --m2e-km2"
        );
    }
    // Both period forms: the pair must be complete, then both modes are solved.
    let period_forms: [PeriodForm; 2] = [
        (
            forms[0],
            l_pair,
            "--p-psi-days needs --p-phi-l-days or --p-phi-s-days, and each of those needs \
             --p-psi-days",
            solve_periods_l,
        ),
        (
            forms[1],
            s_pair,
            "--p-phi-s-days needs --p-psi-days",
            solve_periods_s,
        ),
    ];
    for (given, pair, incomplete, solver) in period_forms {
        if !given {
            continue;
        }
        let (Some(p_phi), Some(p_psi)) = pair else {
            bail!("{incomplete}");
        };
        let mode = mode()?;
        let sols = solver(body, p_phi, p_psi);
        let state = sols
            .get(mode)
            .clone()
            .with_context(|| format!("no {mode} state has these periods"))?;
        return Ok((state, Some(sols)));
    }
    if args.mode.is_some() {
        bail!(
            "--mode applies to a state given by periods; the other forms determine the mode themselves"
        );
    }
    if let Some(w) = args.omega_rad_per_day {
        return Ok((
            SpinState::from_omega(body, w).context("--omega-rad-per-day")?,
            None,
        ));
    }
    let energy = args
        .energy_km2_per_day2
        .context("--momentum-km2-per-day and --m2e-km2 need --energy-km2-per-day2")?;
    let state = match (args.momentum_km2_per_day, args.m2e_km2) {
        (Some(m), None) => SpinState::from_energy_momentum(body, energy, m)?,
        (None, Some(m2e)) => SpinState::from_m2e(body, m2e, energy)?,
        _ => bail!("give one of --momentum-km2-per-day or --m2e-km2 with --energy-km2-per-day2"),
    };
    Ok((state, None))
}

pub fn run_spin(args: &SpinArgs) -> Result<()> {
    let body = body_from(args)?;
    let (state, sols) = state_from(args, &body)?;
    // Whatever form the state came in, say whether its periods are also met in the other mode.
    let sols = sols.unwrap_or_else(|| {
        let p = state.periods();
        solve_periods_l(&body, p.phi_l_days, p.psi_days)
    });
    let other = sols.get(state.mode().other());
    if args.json {
        outln!(
            "{}",
            pretty_json(&SpinReport::new(&state, other, args.both))?
        );
        return Ok(());
    }
    let pa = PrincipalAxisRotation::of(&state);
    if let Some(PrincipalAxisRotation { axis, period_days }) = pa {
        outln!(
            "principal-axis rotation about the {axis} axis (x = 0), period {period_days:.12} d: \
             not tumbling. The component periods below are the limit of the {} states next to \
             it (P_psi and P_phi_L there: the period of a small nutation and of the precession).\n",
            state.mode()
        );
    }
    print_state(&state);
    if pa.is_none() {
        match (other, args.both) {
            (Ok(o), true) => {
                outln!();
                outln!("The same periods are also met in {}:", o.mode());
                print_state(o);
            }
            (Ok(o), false) => outln!(
                "\nnote: the same periods are also met in {} (show it with --both)",
                o.mode()
            ),
            (Err(e), _) => outln!("\nnote: not admissible in {}: {e}", state.mode().other()),
        }
    }
    Ok(())
}

fn print_state(state: &SpinState) {
    let [l, i, s] = state.body().moments_km2();
    let p = state.periods();
    outln!("mode                {}", state.mode());
    outln!("I_l, I_i, I_s       {l:.9}, {i:.9}, {s:.9} km^2 (per unit mass)");
    outln!("M^2/2E              {:.12} km^2", state.m2e_km2());
    outln!(
        "k^2                 {:.15}  (1 - k^2 = {:.6e})",
        state.k2(),
        state.k2_complement()
    );
    outln!("x                   {:.12}", state.x());
    outln!(
        "E/mu                {:.12} km^2/day^2",
        state.energy_km2_per_day2()
    );
    outln!(
        "M/mu                {:.12} km^2/day",
        state.momentum_km2_per_day()
    );
    outln!();
    outln!(
        "{:<10} {:>20} {:>20}",
        "period",
        "L-convention [d]",
        "S-convention [d]"
    );
    outln!(
        "{:<10} {:>20.12} {:>20.12}",
        "P_psi",
        p.psi_days,
        p.psi_days
    );
    outln!(
        "{:<10} {:>20.12} {:>20.12}",
        "P_theta",
        p.theta_l_days,
        p.theta_s_days
    );
    outln!(
        "{:<10} {:>20.12} {:>20.12}",
        "P_phi",
        p.phi_l_days,
        p.phi_s_days
    );
}

pub fn run_table1(json_out: bool) -> Result<()> {
    let mut rows = Vec::new();
    for t in tumble::paper::table1_states() {
        let body = Body::from_semi_axes_km(t.semi_axes_km)?;
        let state = SpinState::from_periods_l(&body, t.mode, t.p_phi_l_days, t.p_psi_days)
            .with_context(|| format!("{}: solving the state", t.cases))?;
        rows.push((t, state));
    }
    if json_out {
        let list: Vec<Table1Report> = rows
            .iter()
            .map(|(row, st)| Table1Report::new(row, st))
            .collect();
        outln!("{}", pretty_json(&list)?);
        return Ok(());
    }
    outln!(
        "Table 1 of Samarasinha & Mueller: rotation states solved from the L-convention periods"
    );
    outln!(
        "{:<16} {:<12} {:>10} {:>10} {:>10} {:>10} {:>10} {:>14}",
        "cases",
        "semi-axes",
        "P_phi_L",
        "P_psi",
        "P_phi_S",
        "P_th_L",
        "P_th_S",
        "k^2"
    );
    for (row, st) in &rows {
        let p = st.periods();
        let axes = row.semi_axes_km;
        outln!(
            "{:<16} {:<12} {:>10.6} {:>10.6} {:>10.6} {:>10.6} {:>10.6} {:>14.10}",
            row.cases,
            format!("{}x{}x{}", axes[0], axes[1], axes[2]),
            p.phi_l_days,
            p.psi_days,
            p.phi_s_days,
            p.theta_l_days,
            p.theta_s_days,
            st.k2()
        );
    }
    outln!("(periods in days; P_psi is the same in both conventions, eq 9)");
    Ok(())
}
