//! `tumble identify PEAKS.json`: name spectral peaks as n/P_phi + m/P_psi in both conventions.

use std::path::PathBuf;

use anyhow::{Context, Result, anyhow, bail};
use clap::Args;
use serde_json::Value;
use tumble::dynamics::Mode;
use tumble::signatures::{
    BaseFrequencies, Identification, IdentifyOptions, ellipsoid_forbids, identify_flagged,
    peak_reports,
};
use tumble::spectra::{Alias, AliasKind};

use crate::output::pretty_json;

#[derive(Args)]
pub struct IdentifyArgs {
    /// Peaks: a JSON list of objects with `freq_cpd` and `power` (e.g. `peaks.json` of `tumble spectrum`).
    pub peaks: PathBuf,
    /// L-convention precession period (days); with --p-psi-days.
    #[arg(long, conflicts_with = "p_phi_s_days")]
    pub p_phi_l_days: Option<f64>,
    /// S-convention precession period (days); with --p-psi-days (1/P_phi_L = 1/P_phi_S - 1/P_psi, eq 10).
    #[arg(long)]
    pub p_phi_s_days: Option<f64>,
    /// P_psi (days), the same in both conventions.
    #[arg(long)]
    pub p_psi_days: f64,
    /// Spectral resolution (c/d), normally 1/T; default: from `summary.json` beside the peaks file.
    #[arg(long)]
    pub resolution_cpd: Option<f64>,
    /// Rotation mode (lam or sam): combinations a triaxial ellipsoid cannot produce in it are
    /// marked as forbidden.
    #[arg(long)]
    pub mode: Option<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn positive(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        bail!("{name} must be a positive number of days, got {v}")
    }
}

pub fn run_identify(args: &IdentifyArgs) -> Result<()> {
    let text = std::fs::read_to_string(&args.peaks)
        .with_context(|| format!("cannot read {}", args.peaks.display()))?;
    let v: Value = serde_json::from_str(&text)
        .map_err(|e| anyhow!("{}: not JSON: {e}", args.peaks.display()))?;
    let list = v
        .as_array()
        .ok_or_else(|| anyhow!("{}: expected a JSON list of peaks", args.peaks.display()))?;
    let mut peaks = Vec::with_capacity(list.len());
    for (k, p) in list.iter().enumerate() {
        let get = |key: &str| -> Result<f64> {
            p.get(key)
                .and_then(Value::as_f64)
                .ok_or_else(|| anyhow!("{}: peak {k} has no number {key:?}", args.peaks.display()))
        };
        // The peak finder's alias flag (`tumble spectrum` writes both keys): an alias is not
        // named as a combination.
        let alias = match (p.get("alias_of"), p.get("alias_kind")) {
            (None, _) | (Some(Value::Null), _) => None,
            (Some(_), kind) => {
                let parent = get("alias_of")?;
                let kind: AliasKind = kind
                    .and_then(|k| serde_json::from_value(k.clone()).ok())
                    .ok_or_else(|| {
                        anyhow!(
                            "{}: peak {k} has alias_of but no valid alias_kind (e.g. \
                             {{\"Daily\": {{\"cycles_per_day\": 1}}}})",
                            args.peaks.display()
                        )
                    })?;
                Some(Alias {
                    parent_freq_cpd: parent,
                    kind,
                })
            }
        };
        peaks.push((get("freq_cpd")?, get("power")?, alias));
    }
    let mode = args
        .mode
        .as_deref()
        .map(|m| m.parse::<Mode>().context("--mode"))
        .transpose()?;
    let p_psi = positive("--p-psi-days", args.p_psi_days)?;
    let f_phi_l = match (args.p_phi_l_days, args.p_phi_s_days) {
        (Some(p), None) => 1.0 / positive("--p-phi-l-days", p)?,
        (None, Some(p)) => 1.0 / positive("--p-phi-s-days", p)? - 1.0 / p_psi,
        _ => bail!("give --p-phi-l-days or --p-phi-s-days (with --p-psi-days)"),
    };
    let base = BaseFrequencies::new(f_phi_l, 1.0 / p_psi)?;
    let resolution = match args.resolution_cpd {
        Some(r) => r,
        None => {
            let summary = args.peaks.with_file_name("summary.json");
            let s: Value = std::fs::read_to_string(&summary)
                .ok()
                .and_then(|t| serde_json::from_str(&t).ok())
                .ok_or_else(|| {
                    anyhow!(
                        "give --resolution-cpd (no readable {} beside the peaks)",
                        summary.display()
                    )
                })?;
            s["resolution_cpd"]
                .as_f64()
                .ok_or_else(|| anyhow!("{}: no resolution_cpd", summary.display()))?
        }
    };
    if !(resolution.is_finite() && resolution > 0.0) {
        bail!("--resolution-cpd must be positive, got {resolution}");
    }
    let ids = identify_flagged(&peaks, &base, &IdentifyOptions::for_resolution(resolution))?;
    if args.json {
        outln!("{}", pretty_json(&peak_reports(&ids, mode))?);
        return Ok(());
    }
    outln!(
        "base: 1/P_phi_L = {:.6} c/d, 1/P_psi = {:.6} c/d, 1/P_phi_S = {:.6} c/d; tolerance from resolution {:.5} c/d",
        base.f_phi_l_cpd,
        base.f_psi_cpd,
        base.f_phi_s_cpd(),
        resolution
    );
    outln!(
        "{:>11} {:>9}  {:<5} {:<40} {:<28}",
        "freq [c/d]",
        "rel.power",
        "label",
        "L-convention",
        "S-convention"
    );
    for p in &ids {
        let (label, l, s) = match &p.identification {
            Identification::Named(c) => (
                c.label.map(|l| format!("{l:?}")).unwrap_or_default(),
                match (mode.map(|m| ellipsoid_forbids(m, c.n_l, c.m_l)), mode) {
                    (Some(true), Some(m)) => format!("{} (forbidden in {m})", c.description_l),
                    _ => c.description_l.clone(),
                },
                c.description_s.clone(),
            ),
            Identification::Ambiguous(cs) => (
                "?".into(),
                format!(
                    "ambiguous: {}",
                    cs.iter()
                        .map(|c| c.description_l.clone())
                        .collect::<Vec<_>>()
                        .join(" | ")
                ),
                String::new(),
            ),
            Identification::Unexplained => (String::new(), "unexplained".into(), String::new()),
            Identification::Alias(a) => (
                String::new(),
                match a.kind {
                    AliasKind::Daily { cycles_per_day } => {
                        format!("alias of {:.5} ({cycles_per_day:+} c/d)", a.parent_freq_cpd)
                    }
                    AliasKind::WindowSidelobe { offset_cpd } => format!(
                        "alias of {:.5} (window {offset_cpd:+.3} c/d)",
                        a.parent_freq_cpd
                    ),
                    AliasKind::Leakage { offset_cpd } => format!(
                        "sidelobe of {:.5} (leakage {offset_cpd:+.4} c/d)",
                        a.parent_freq_cpd
                    ),
                },
                String::new(),
            ),
        };
        outln!(
            "{:>11.5} {:>9.4}  {:<5} {:<40} {:<28}",
            p.freq_cpd,
            p.relative_power,
            label,
            l,
            s
        );
    }
    Ok(())
}
