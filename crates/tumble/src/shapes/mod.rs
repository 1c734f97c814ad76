//! Shapes: triaxial ellipsoids and polyhedral models (work in progress).
