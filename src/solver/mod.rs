//! Time integration and steady-state solvers. Independent of the machines and of FMI.

pub mod augmented;
pub mod bordered_banded;
pub mod extrapolation;
pub mod genalpha;
pub mod harmonic;
pub mod quadrature;
pub mod ring_kernel;
pub mod small_lu;
pub mod stepper;
