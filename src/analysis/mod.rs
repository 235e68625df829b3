//! Analyses of the linearised equations of motion: eigenvalues (modes), forced and periodic
//! response, Campbell diagrams and critical speeds.
//!
//! One linearisation serves them all ([`linear`]): the time stepper's own residual,
//! differentiated about the static operating point ([`operating`]) or the running orbit
//! ([`periodic`]), of a machine built and initialised as the time domain builds it.

pub mod campbell;
pub mod critical;
pub mod decay;
pub mod eigen;
pub mod floquet;
pub mod harmonic;
pub mod linear;
pub mod modal;
pub mod modes;
pub mod operating;
pub mod periodic;
pub mod report;
pub mod rigid4dof;
pub mod rim_frf;
pub mod rim_modes;
pub mod rim_orbit;
pub mod shape_response;
