//! Shared helpers for the integration tests and the dynamics benchmark. Each target uses a subset,
//! hence the dead-code allowance.
#![allow(dead_code)]

pub mod ode;
