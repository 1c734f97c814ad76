//! Observing geometry: where the Sun and the observer are, seen from the body, in the inertial
//! frame of the dynamics (Z along the angular momentum M).
//!
//! Two forms:
//! - [`Geometry::Fixed`]: constant unit vectors (from the body towards the observer and the Sun),
//!   given directly or built from angles by [`Geometry::from_angles`];
//! - [`Geometry::Ephemeris`]: heliocentric or barycentric position tables of the body, the observer
//!   and the Sun (e.g. JPL Horizons VECTORS output, ecliptic J2000, AU, TDB), interpolated in time,
//!   with light-time correction, and the direction of M in ecliptic coordinates, so real apparitions
//!   can be modelled.
//!
//! Times: the lightcurve's time t (days) is the observer's; with an ephemeris the body is seen as it
//! was at `t - tau(t)`, `tau = |r_obs(t) - r_body(t - tau)|/c`, and the rotation state is evaluated
//! there ([`Geometry::at`] returns that emission time).

use std::f64::consts::PI;

use crate::vec3::{self, cross, dot, norm};

/// How far before a table's first epoch an emission time may fall (light time up to ~170 AU).
pub(crate) const LIGHT_TIME_MARGIN_DAYS: f64 = 1.0;

/// Speed of light in AU/day (IAU 2012: c = 299792.458 km/s, 1 AU = 149597870.700 km).
pub const C_AU_PER_DAY: f64 = 299_792.458 * 86_400.0 / 149_597_870.700;

/// Errors of the geometry.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeometryError {
    /// A direction is zero, not finite, or otherwise unusable.
    #[error("{name} direction ({x}, {y}, {z}) must be a finite non-zero vector")]
    InvalidDirection {
        name: &'static str,
        x: f64,
        y: f64,
        z: f64,
    },
    /// An angle is out of range.
    #[error("{name} = {value_deg} deg is out of range: {reason}")]
    InvalidAngle {
        name: &'static str,
        value_deg: f64,
        reason: &'static str,
    },
    /// An ephemeris table cannot be used.
    #[error("ephemeris {name}: {reason}")]
    Ephemeris { name: String, reason: String },
    /// A parse error in an ephemeris file.
    #[error("{file}:{line}: {reason}")]
    Parse {
        file: String,
        line: usize,
        reason: String,
    },
    /// A time outside the ephemeris tables.
    #[error("time {jd} (JD) is outside the ephemeris {name}, which covers [{first}, {last}]")]
    OutOfRange {
        name: String,
        jd: f64,
        first: f64,
        last: f64,
    },
}

fn unit(name: &'static str, v: [f64; 3]) -> Result<[f64; 3], GeometryError> {
    let n = norm(v);
    if !(n.is_finite() && n > 0.0) {
        return Err(GeometryError::InvalidDirection {
            name,
            x: v[0],
            y: v[1],
            z: v[2],
        });
    }
    Ok(vec3::div(v, n))
}

/// The geometry at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Directions {
    /// Unit vector from the body to the observer, inertial frame.
    pub observer: [f64; 3],
    /// Unit vector from the body to the Sun, inertial frame.
    pub sun: [f64; 3],
    /// Phase angle (Sun-body-observer), rad.
    pub phase_rad: f64,
    /// Time at which the light left the body (days, the lightcurve's time axis); equals the
    /// observation time for a fixed geometry.
    pub emission_time_days: f64,
    /// Body-observer and body-Sun distances in AU (1 for a fixed geometry).
    pub observer_distance_au: f64,
    pub sun_distance_au: f64,
}

/// Position table of one body: times (JD, TDB) and positions (AU), ascending in time. Built only
/// through [`PositionTable::new`] or [`PositionTable::from_horizons`], which validate it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PositionTable {
    pub name: String,
    pub jd: Vec<f64>,
    pub position_au: Vec<[f64; 3]>,
}

impl PositionTable {
    /// Validate: at least two epochs, strictly increasing, finite.
    pub fn new(
        name: &str,
        jd: Vec<f64>,
        position_au: Vec<[f64; 3]>,
    ) -> Result<PositionTable, GeometryError> {
        let err = |reason: &str| GeometryError::Ephemeris {
            name: name.to_string(),
            reason: reason.to_string(),
        };
        if jd.len() != position_au.len() {
            return Err(err("times and positions differ in number"));
        }
        if jd.len() < 2 {
            return Err(err("needs at least two epochs to interpolate"));
        }
        if jd.windows(2).any(|w| w[1] <= w[0]) {
            return Err(err("epochs must be strictly increasing"));
        }
        if jd.iter().any(|v| !v.is_finite()) || position_au.iter().flatten().any(|v| !v.is_finite())
        {
            return Err(err("non-finite value"));
        }
        Ok(PositionTable {
            name: name.to_string(),
            jd,
            position_au,
        })
    }

    /// Parse JPL Horizons VECTORS text output: the records between `$$SOE` and `$$EOE`, in the
    /// text layout (a line with the JD, then a line with X Y Z or `X = .. Y = .. Z = ..`, then
    /// optional `VX`/`LT` lines, which are skipped) or the CSV layout (`JD, date, X, Y, Z, ...` on
    /// one line). Positions in km (`Output units : KM...`) are converted to AU. A header whose
    /// `Coordinate systm` is not ecliptic (an equatorial table) is refused.
    pub fn from_horizons(name: &str, text: &str) -> Result<PositionTable, GeometryError> {
        let perr = |line: usize, reason: String| GeometryError::Parse {
            file: name.to_string(),
            line,
            reason,
        };
        let km = text.lines().any(|l| {
            let l = l.trim_start();
            l.starts_with("Output units")
                && l.split(':')
                    .nth(1)
                    .is_some_and(|u| u.trim_start().to_ascii_uppercase().starts_with("KM"))
        });
        let unit = if km { 1.0 / 149_597_870.700 } else { 1.0 };
        // The geometry is ecliptic J2000: an equatorial table would be read without complaint
        // and turn every pole by the obliquity, so a header that names another system is refused.
        for (idx, raw) in text.lines().enumerate() {
            let l = raw.trim_start();
            if l.starts_with("$$SOE") {
                break;
            }
            if l.starts_with("Coordinate systm")
                && let Some(system) = l.split_once(':').map(|(_, v)| v.trim())
                && !system.to_ascii_lowercase().contains("ecliptic")
            {
                return Err(perr(
                    idx + 1,
                    format!(
                        "the coordinate system is {system:?}: tumble reads ecliptic J2000 \
                         vectors (Horizons: Reference plane ECLIPTIC)"
                    ),
                ));
            }
        }
        let numbers = |s: &str| -> Vec<f64> {
            s.replace(['=', ','], " ")
                .split_whitespace()
                .filter_map(|tok| tok.parse::<f64>().ok())
                .collect()
        };
        let mut inside = false;
        let mut jd = Vec::new();
        let mut pos = Vec::new();
        let mut pending: Option<(usize, f64)> = None;
        for (idx, raw) in text.lines().enumerate() {
            let line = raw.trim();
            let lineno = idx + 1;
            if line.starts_with("$$SOE") {
                inside = true;
                continue;
            }
            if line.starts_with("$$EOE") {
                break;
            }
            if !inside || line.is_empty() {
                continue;
            }
            if line.contains(',') {
                // CSV layout: JD, calendar date, X, Y, Z[, VX, ...].
                let fields: Vec<&str> = line.split(',').map(str::trim).collect();
                let t: f64 = fields[0].parse().map_err(|_| {
                    perr(
                        lineno,
                        format!("expected a Julian date, found {:?}", fields[0]),
                    )
                })?;
                let xyz: Vec<f64> = fields
                    .iter()
                    .skip(2)
                    .take(3)
                    .filter_map(|f| f.parse::<f64>().ok())
                    .collect();
                if xyz.len() < 3 {
                    return Err(perr(
                        lineno,
                        "expected JD, date, X, Y, Z in a CSV record".into(),
                    ));
                }
                jd.push(t);
                pos.push([xyz[0] * unit, xyz[1] * unit, xyz[2] * unit]);
                continue;
            }
            match pending {
                None => {
                    // Velocity and light-time lines of VEC_TABLE >= 2 follow the positions:
                    // labelled (`VX= ..`, `LT= ..`) or, with VEC_LABELS = NO, bare numbers. An epoch
                    // line holds one number (the JD; its calendar date does not parse as one).
                    if line.starts_with(|c: char| c.is_ascii_alphabetic()) && !line.starts_with('X')
                    {
                        continue;
                    }
                    if numbers(line).len() >= 2 {
                        continue;
                    }
                    let first = line
                        .split(|c: char| c.is_whitespace() || c == '=')
                        .next()
                        .unwrap_or("");
                    match first.parse::<f64>() {
                        Ok(t) => pending = Some((lineno, t)),
                        Err(_) => {
                            return Err(perr(
                                lineno,
                                format!("expected a Julian date, found {first:?}"),
                            ));
                        }
                    }
                }
                Some((_, t)) => {
                    let nums = numbers(line);
                    if nums.len() < 3 {
                        return Err(perr(lineno, "expected three coordinates X Y Z".into()));
                    }
                    jd.push(t);
                    pos.push([nums[0] * unit, nums[1] * unit, nums[2] * unit]);
                    pending = None;
                }
            }
        }
        if let Some((line, _)) = pending {
            return Err(perr(line, "epoch without coordinates".into()));
        }
        if !inside {
            return Err(perr(
                1,
                "no $$SOE marker: not a Horizons VECTORS table".into(),
            ));
        }
        PositionTable::new(name, jd, pos)
    }

    /// Position at `jd` by Lagrange interpolation on the (up to) four nearest epochs (cubic; with
    /// three epochs, quadratic, as the tables of Mashchenko's code intend).
    pub fn position_at(&self, jd: f64) -> Result<[f64; 3], GeometryError> {
        let (Some(&first), Some(&last)) = (self.jd.first(), self.jd.last()) else {
            return Err(GeometryError::Ephemeris {
                name: self.name.clone(),
                reason: "empty table".into(),
            });
        };
        // Emission times precede the observation by the light time: allow up to
        // LIGHT_TIME_MARGIN_DAYS before the table, and nothing after it.
        if !(jd >= first - LIGHT_TIME_MARGIN_DAYS && jd <= last) {
            return Err(GeometryError::OutOfRange {
                name: self.name.clone(),
                jd,
                first,
                last,
            });
        }
        let n = self.jd.len();
        let order = n.min(4);
        let k = self.jd.partition_point(|&t| t < jd);
        let start = k.saturating_sub(order / 2).min(n - order);
        let idx = start..start + order;
        let mut out = [0.0; 3];
        for i in idx.clone() {
            let mut w = 1.0;
            for j in idx.clone() {
                if j != i {
                    w *= (jd - self.jd[j]) / (self.jd[i] - self.jd[j]);
                }
            }
            for (o, p) in out.iter_mut().zip(&self.position_au[i]) {
                *o += w * p;
            }
        }
        Ok(out)
    }
}

/// Rows of the matrix taking ecliptic vectors to the inertial frame of the dynamics for an
/// angular momentum M at ecliptic longitude `lambda_rad` and latitude `beta_rad`: Z along M,
/// `Y = unit(ecliptic pole x M)` (the node of the plane perpendicular to M on the ecliptic) and
/// `X = Y x Z`; for M at an ecliptic pole, Y is the ecliptic y axis.
pub fn ecliptic_to_inertial(lambda_rad: f64, beta_rad: f64) -> [[f64; 3]; 3] {
    let (sl, cl) = lambda_rad.sin_cos();
    let (sb, cb) = beta_rad.sin_cos();
    let z = [cb * cl, cb * sl, sb];
    let y = cross([0.0, 0.0, 1.0], z);
    let ny = norm(y);
    let y = if ny > 1e-12 {
        [y[0] / ny, y[1] / ny, y[2] / ny]
    } else {
        [0.0, 1.0, 0.0]
    };
    let x = cross(y, z);
    [x, y, z]
}

/// An apparition: position tables and the direction of M in ecliptic coordinates.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EphemerisGeometry {
    pub body: PositionTable,
    pub observer: PositionTable,
    pub sun: PositionTable,
    /// JD (TDB) of the lightcurve's t = 0.
    pub epoch_jd: f64,
    /// Ecliptic longitude and latitude of the angular momentum M, rad.
    pub m_lambda_rad: f64,
    pub m_beta_rad: f64,
    /// Whether to correct for light time.
    pub light_time: bool,
}

impl EphemerisGeometry {
    /// Rows of the matrix taking ecliptic vectors to the inertial frame of the dynamics
    /// ([`ecliptic_to_inertial`] at this geometry's M).
    pub fn ecliptic_to_inertial(&self) -> [[f64; 3]; 3] {
        ecliptic_to_inertial(self.m_lambda_rad, self.m_beta_rad)
    }

    /// The directions at observation time `t_days` in ecliptic coordinates (not turned to M):
    /// what a fit of the pole needs once, whatever pole it tries.
    pub fn ecliptic_directions_at(&self, t_days: f64) -> Result<Directions, GeometryError> {
        self.directions_in(t_days, None)
    }

    fn directions_at(&self, t_days: f64) -> Result<Directions, GeometryError> {
        self.directions_in(t_days, Some(self.ecliptic_to_inertial()))
    }

    fn directions_in(
        &self,
        t_days: f64,
        rot: Option<[[f64; 3]; 3]>,
    ) -> Result<Directions, GeometryError> {
        let to_inertial = |v: [f64; 3]| match rot {
            Some(rot) => [dot(rot[0], v), dot(rot[1], v), dot(rot[2], v)],
            None => v,
        };
        let jd_obs = self.epoch_jd + t_days;
        // The observation time itself must lie inside every table (no extrapolation).
        for table in [&self.observer, &self.body, &self.sun] {
            let (first, last) = (table.jd[0], table.jd[table.jd.len() - 1]);
            if !(jd_obs >= first && jd_obs <= last) {
                return Err(GeometryError::OutOfRange {
                    name: table.name.clone(),
                    jd: jd_obs,
                    first,
                    last,
                });
            }
        }
        let r_obs = self.observer.position_at(jd_obs)?;
        // Light time by fixed-point iteration (converges geometrically, ratio v/c ~ 1e-4).
        let mut jd_emit = jd_obs;
        if self.light_time {
            for _ in 0..4 {
                let r_body = self.body.position_at(jd_emit)?;
                let d = norm([
                    r_obs[0] - r_body[0],
                    r_obs[1] - r_body[1],
                    r_obs[2] - r_body[2],
                ]);
                jd_emit = jd_obs - d / C_AU_PER_DAY;
            }
        }
        let r_body = self.body.position_at(jd_emit)?;
        let r_sun = self.sun.position_at(jd_emit)?;
        let to_obs = [
            r_obs[0] - r_body[0],
            r_obs[1] - r_body[1],
            r_obs[2] - r_body[2],
        ];
        let to_sun = [
            r_sun[0] - r_body[0],
            r_sun[1] - r_body[1],
            r_sun[2] - r_body[2],
        ];
        let observer = unit("observer", to_inertial(to_obs))?;
        let sun = unit("sun", to_inertial(to_sun))?;
        Ok(Directions {
            observer,
            sun,
            phase_rad: dot(observer, sun).clamp(-1.0, 1.0).acos(),
            emission_time_days: jd_emit - self.epoch_jd,
            observer_distance_au: norm(to_obs),
            sun_distance_au: norm(to_sun),
        })
    }
}

/// Where the observer and the Sun are. Build the fixed form with [`Geometry::fixed`] or
/// [`Geometry::from_angles`], which normalise and check the vectors.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Geometry {
    /// Constant unit vectors (body to observer, body to Sun) in the inertial frame, Z along M.
    Fixed { observer: [f64; 3], sun: [f64; 3] },
    /// Time-varying from position tables, with light time.
    Ephemeris(Box<EphemerisGeometry>),
}

impl Geometry {
    /// A fixed geometry from two vectors (normalised here).
    pub fn fixed(observer: [f64; 3], sun: [f64; 3]) -> Result<Geometry, GeometryError> {
        Ok(Geometry::Fixed {
            observer: unit("observer", observer)?,
            sun: unit("sun", sun)?,
        })
    }

    /// A fixed geometry from angles:
    /// - `aspect_rad`: angle between M (+Z) and the line of sight to the observer, in [0, pi];
    ///   the observer is put in the X-Z plane, `o = (sin aspect, 0, cos aspect)`;
    /// - `phase_rad`: the phase angle (Sun-body-observer), in [0, pi);
    /// - `sun_position_angle_rad`: the Sun's position angle about the line of sight, measured from
    ///   the sky projection of M towards `o x M`; for M along the line of sight, where M has no
    ///   projection, from +X towards `o x X`: +Y at aspect 0, -Y at aspect 180 deg.
    pub fn from_angles(
        aspect_rad: f64,
        phase_rad: f64,
        sun_position_angle_rad: f64,
    ) -> Result<Geometry, GeometryError> {
        let deg = |r: f64| r.to_degrees();
        if !(aspect_rad.is_finite() && (0.0..=PI).contains(&aspect_rad)) {
            return Err(GeometryError::InvalidAngle {
                name: "aspect",
                value_deg: deg(aspect_rad),
                reason: "must be in [0, 180]",
            });
        }
        if !(phase_rad.is_finite() && (0.0..PI).contains(&phase_rad)) {
            return Err(GeometryError::InvalidAngle {
                name: "phase",
                value_deg: deg(phase_rad),
                reason: "must be in [0, 180)",
            });
        }
        if !sun_position_angle_rad.is_finite() {
            return Err(GeometryError::InvalidAngle {
                name: "sun_position_angle",
                value_deg: deg(sun_position_angle_rad),
                reason: "must be finite",
            });
        }
        let (sa, ca) = aspect_rad.sin_cos();
        let o = [sa, 0.0, ca];
        // Sky-plane basis at the observer: u = projection of M (Z) perpendicular to o, v = o x u.
        let zp = [-ca * sa, 0.0, 1.0 - ca * ca];
        let u = if norm(zp) > 1e-12 {
            unit("sky north", zp)?
        } else {
            [1.0, 0.0, 0.0]
        };
        let v = cross(o, u);
        let (sp, cp) = phase_rad.sin_cos();
        let (sq, cq) = sun_position_angle_rad.sin_cos();
        let s = [0, 1, 2].map(|k| cp * o[k] + sp * (cq * u[k] + sq * v[k]));
        Geometry::fixed(o, s)
    }

    /// The directions at observation time `t_days`.
    pub fn at(&self, t_days: f64) -> Result<Directions, GeometryError> {
        match self {
            Geometry::Fixed { observer, sun } => Ok(Directions {
                observer: *observer,
                sun: *sun,
                phase_rad: dot(*observer, *sun).clamp(-1.0, 1.0).acos(),
                emission_time_days: t_days,
                observer_distance_au: 1.0,
                sun_distance_au: 1.0,
            }),
            Geometry::Ephemeris(e) => e.directions_at(t_days),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_give_the_requested_geometry() {
        for (aspect, phase, pa) in [
            (0.3, 0.05, 1.0),
            (PI / 2.0, 0.4, -2.0),
            (0.0, 0.2, 0.5),
            (PI, 0.1, 0.0),
        ] {
            let g = Geometry::from_angles(aspect, phase, pa).unwrap();
            let d = g.at(0.0).unwrap();
            assert!((d.observer[2].acos() - aspect).abs() < 1e-12);
            assert!((d.phase_rad - phase).abs() < 1e-12);
            assert!((norm(d.sun) - 1.0).abs() < 1e-15);
        }
        // Position angle 0 puts the Sun towards the projection of M (its z grows for aspect 90 deg).
        let d = Geometry::from_angles(PI / 2.0, 0.3, 0.0)
            .unwrap()
            .at(0.0)
            .unwrap();
        assert!(d.sun[2] > 0.0 && d.sun[1].abs() < 1e-15);
        assert!(Geometry::from_angles(4.0, 0.1, 0.0).is_err());
        assert!(Geometry::from_angles(1.0, PI, 0.0).is_err());
        assert!(Geometry::fixed([0.0; 3], [1.0, 0.0, 0.0]).is_err());
    }

    #[test]
    fn horizons_layouts_agree() {
        let text = "Output units    : AU-D\n$$SOE\n2458051.500000000 = A.D. 2017-Oct-25 00:00:00.0000 TDB \n   1.2E+00  5.6E-01  1.9E-02\n VX= 1 VY= 2 VZ= 3\n LT= 0.1 RG= 1 RR= 2\n2458054.166666667 = A.D. 2017-Oct-27 16:00:00.0000 TDB \n   1.3E+00  5.7E-01  4.2E-02\n$$EOE\n";
        let a = PositionTable::from_horizons("text", text).unwrap();
        let csv = "$$SOE\n2458051.500000000, A.D. 2017-Oct-25 00:00:00.0000,  1.2E+00,  5.6E-01,  1.9E-02,\n2458054.166666667, A.D. 2017-Oct-27 16:00:00.0000,  1.3E+00,  5.7E-01,  4.2E-02,\n$$EOE\n";
        let b = PositionTable::from_horizons("csv", csv).unwrap();
        assert_eq!(a.jd, b.jd);
        assert_eq!(a.position_au, b.position_au);
        // VEC_LABELS = NO: the velocity and light-time lines are bare numbers too.
        let bare = "$$SOE\n2458051.500000000 = A.D. 2017-Oct-25 00:00:00.0000 TDB \n   1.2E+00  5.6E-01  1.9E-02\n  -1.0E-02  2.0E-03  3.0E-04\n   5.7E-03  9.9E-01 -2.1E-04\n2458054.166666667 = A.D. 2017-Oct-27 16:00:00.0000 TDB \n   1.3E+00  5.7E-01  4.2E-02\n  -1.1E-02  2.1E-03  3.1E-04\n   5.8E-03  9.8E-01 -2.2E-04\n$$EOE\n";
        let d = PositionTable::from_horizons("bare", bare).unwrap();
        assert_eq!(d.jd, b.jd);
        assert_eq!(d.position_au, b.position_au);
        let km = csv.replace("1.2E+00", "1.795174448E+08");
        let c =
            PositionTable::from_horizons("km", &format!("Output units    : KM-S\n{km}")).unwrap();
        assert!((c.position_au[0][0] - 1.2).abs() < 1e-9);
        // The header's coordinate system: ecliptic is read, equatorial refused at its line.
        let ecl = format!("Reference frame : ICRF\nCoordinate systm: Ecliptic of J2000.0\n{csv}");
        assert!(PositionTable::from_horizons("ecl", &ecl).is_ok());
        let eq = format!(
            "Reference frame : ICRF\nCoordinate systm: Earth Mean Equator and Equinox of Reference Epoch\n{csv}"
        );
        match PositionTable::from_horizons("eq", &eq) {
            Err(GeometryError::Parse { line, reason, .. }) => {
                assert_eq!(line, 2);
                assert!(reason.contains("Equator"), "{reason}");
            }
            other => panic!("an equatorial table was accepted: {other:?}"),
        }
    }

    #[test]
    fn lagrange_reproduces_polynomials() {
        let jd: Vec<f64> = (0..6).map(|k| 2458000.0 + 2.0 * k as f64).collect();
        let f = |t: f64| {
            let x = t - 2458000.0;
            [
                1.0 + 0.1 * x - 0.01 * x * x + 0.001 * x * x * x,
                2.0 - x,
                0.5 * x * x,
            ]
        };
        let tab =
            PositionTable::new("cubic", jd.clone(), jd.iter().map(|&t| f(t)).collect()).unwrap();
        for t in [2458000.3, 2458003.7, 2458009.9] {
            let p = tab.position_at(t).unwrap();
            let q = f(t);
            for c in 0..3 {
                assert!((p[c] - q[c]).abs() < 1e-12, "{t} {c}");
            }
        }
        assert!(tab.position_at(2458100.0).is_err());
        // Emission times may precede the table by the light-time margin, never follow it.
        assert!(tab.position_at(2458000.0 - 0.5).is_ok());
        assert!(tab.position_at(2458010.0 + 1e-6).is_err());
    }
}
