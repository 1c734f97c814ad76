//! Scattering laws (work in progress).
