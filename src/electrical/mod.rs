//! The electrical machine: the standard two-axis salient-pole model with one field circuit and
//! damper circuits (model 2.1 of [IEEE1110], the model PSS/E and PowerWorld call GENSAL) [Kundur,
//! ch. 3–5], [SP98, ch. 3], [PSSE], on a step-up transformer to a grid voltage; its start,
//! Jacobians, outputs and small-signal analysis. Physics only: no FMI, no time stepper — the
//! machines' stepper integrates the three electrical states monolithically with the rotor's
//! angle and speed (`docs/electrical.md`, "Phase 2").
//!
//! - [`spec`]: the parameters (`electrical.*`, `init.V_t`, `grid.use_angle`) and the
//!   `electrical.model` selector (`paper_b` | `salient_pole`);
//! - [`params`]: rating and per-unit bases, the validated model data;
//! - [`saturation`]: the quadratic GENSAL saturation through S(1.0), S(1.2);
//! - [`model`]: state derivative, torque, air-gap flux (equations in its module doc);
//! - [`network`]: stator currents through x_grid, with derivatives;
//! - [`jacobian`]: exact partial derivatives for a Newton iteration;
//! - [`outputs`]: P, Q, V_t, I_t, E_fd, E_q, field current, angles, torque in N m, powers;
//! - [`steady`]: steady synchronous start by the phasor diagram, open circuit;
//! - [`linear`]: the machine on an infinite bus, linearised: swing frequency and damping;
//! - [`machine`]: the model as the electrical side of a rotor (SI torque and its derivatives,
//!   the pull factor, the start, the linearisation about an operating point).
//!
//! # Meanings shared with the rest of the product
//! - `excitation` stays the relative field input: E_fd = excitation · E_fd,0 ([`field_voltage`]).
//! - `excitation` = 0 is the unmagnetised machine (the validations use it): the stator is
//!   treated as open and every magnetic force vanishes, whatever the electrical states
//!   ([`stator_for`], [`pull_factor`]).
//! - `f_grid` = 0 is standstill with the stator open — no electrical torque, not a DC bus.
//! - The radial magnetic pull, whose strength `magnetic.flux_density` gives at 1 pu
//!   open-circuit voltage, scales with |ψ_ag|² ([`pull_factor`]).

pub mod jacobian;
pub mod linear;
pub mod machine;
pub mod model;
pub mod network;
pub mod outputs;
pub mod params;
pub mod saturation;
pub mod spec;
pub mod steady;

pub use jacobian::Jacobian;
pub use linear::SwingAnalysis;
pub use machine::{Coupling, ElectricalMachine, Forces, Linearisation, Terminal};
pub use model::{Drive, Eval, SalientPole, State, Stator};
pub use outputs::{ElectricalOutputs, Powers};
pub use params::{Bases, SalientPoleParams};
pub use spec::ElectricalModel;
pub use steady::{OperatingPoint, StartError};

use crate::params::{ParamError, ParamValues};

/// The model and its bases from parameter values (`pole_count` from the machine).
pub fn from_values(v: &ParamValues, pole_count: usize) -> Result<(SalientPole, Bases), ParamError> {
    Ok((
        SalientPole::new(SalientPoleParams::from_values(v)?)?,
        Bases::from_values(v, pole_count)?,
    ))
}

/// The stator connection for the machine's inputs: open with the breaker open, at standstill
/// (f_grid = 0) and for the unmagnetised machine (excitation = 0).
pub fn stator_for(breaker: bool, f_grid: f64, excitation: f64, v_grid: f64) -> Stator {
    if !breaker || f_grid == 0.0 || excitation == 0.0 {
        Stator::Open
    } else {
        Stator::Grid { v_grid }
    }
}

/// Field voltage E_fd = excitation · E_fd,0 [pu].
pub fn field_voltage(excitation: f64, efd0: f64) -> f64 {
    excitation * efd0
}

/// The factor on the radial magnetic pull of `magnetic.flux_density` (defined at 1 pu
/// open-circuit voltage): |ψ_ag|², and exactly 0 for the unmagnetised machine.
pub fn pull_factor(excitation: f64, flux_sq: f64) -> f64 {
    if excitation == 0.0 {
        0.0
    } else {
        flux_sq
    }
}
