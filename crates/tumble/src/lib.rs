//! # tumble
//!
//! Exact torque-free rotation of triaxial small bodies in non-principal-axis ("tumbling") rotation,
//! following Samarasinha & Mueller, *Component periods of non-principal-axis rotation and their
//! manifestations in the lightcurves of asteroids and bare cometary nuclei*.
//!
//! Conventions (frames, the L- and S-conventions for Euler angles, units) are fixed in
//! `docs/CONVENTIONS.md`; the short version:
//! - quantities are per unit mass (`I/mu`, `E/mu`, `M/mu`), lengths in km, time in days, angles in
//!   radians;
//! - the elliptic parameter is always **m = k^2**, never the modulus k;
//! - body axes are (l, i, s) with `I_l <= I_i <= I_s`, the inertial Z axis is along the angular
//!   momentum.
//!
//! Modules follow the pipeline: [`elliptic`] (Jacobi functions and elliptic integrals),
//! [`dynamics`] (bodies, spin states, Euler angles, component periods, the inverse problem),
//! [`timeseries`] (validated time series), [`spectra`] (FFT, dirty spectrum, spectral window, CLEAN,
//! Lomb-Scargle, peaks).

pub mod alcdef;
pub mod analysis;
pub mod batch;
pub mod benchmark;
pub mod content;
pub mod dynamics;
pub mod elliptic;
pub mod fitting;
pub mod geometry;
pub mod interpretation;
pub mod inversion;
pub mod lattice;
pub mod ls_ellipsoid;
pub mod observing;
pub mod paper;
pub mod progress;
pub mod recovery;
pub mod rendering;
pub mod scattering;
#[cfg(feature = "scenario")]
pub mod scenario;
pub mod shapes;
pub mod signatures;
pub mod simd;
pub mod spectra;
pub mod timeseries;
pub mod tolerances;
pub mod vec3;
pub mod view;
