//! What the analyses of the linearised equations ([`crate::analysis::linear`]) ask of a
//! machine simulation: the very equations the one stepper integrates ([`Dynamics`]: the
//! residual R(t, Θ, q, v, a, y, ẏ) at a point), the state, what the unknowns are, and the
//! machine's layout for naming modes. Every [`super::MachineSim`] hands itself out through
//! [`super::MachineSim::equations`], so that `modes`, `campbell`, `frf`, `orbit` and `harmonic`
//! linearise exactly the laws a time-domain run uses (tilting-pad films, Maxwell stress,
//! shapes, speed states, first-order states such as an electrical machine's flux linkages),
//! and a machine `simulate` refuses is refused by them with the same reason (they build and
//! initialise it through [`super::build`] and [`super::MachineSim::initialize`]).

use super::{Inputs, SimError};
use crate::mechanics::rigid4dof::Rigid4DofParams;
use crate::mechanics::rim::RimModel;
use crate::mechanics::tilting_pad_rig::RigParams;
use crate::solver::stepper::{Dynamics, State};

/// One unknown of the equations: a second-order DOF or a first-order state.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Unknown {
    /// Name as in the outputs where one exists (`shaft.x`, `journal_upper.x`, `rotor.lead` …).
    pub name: String,
    /// SI unit of the unknown.
    pub unit: &'static str,
    /// Size over which its laws are nonlinear (a clearance, an air gap, a pole pitch …): the
    /// finite-difference steps of the linearisation are a small fraction of it.
    pub scale: f64,
}

/// The unknowns of a machine: its second-order DOFs q (rates v, accelerations a) in the
/// stepper's order, then its first-order states y.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct Unknowns {
    pub dofs: Vec<Unknown>,
    pub states: Vec<Unknown>,
}

/// The first-order states of the salient-pole model (`crate::electrical::model`: E'_q, ψ_kd,
/// ψ''_q, per unit; its laws are nonlinear on the scale of 1 p.u.), in the order of the
/// stepper's first-order state, or none under the `paper_b` law.
pub fn electrical_states(salient_pole: bool) -> Vec<Unknown> {
    if !salient_pole {
        return Vec::new();
    }
    [
        "electrical.E_q_transient",
        "electrical.psi_kd",
        "electrical.psi_q_subtransient",
    ]
    .iter()
    .map(|n| Unknown {
        name: (*n).to_string(),
        unit: "1",
        scale: 1.0,
    })
    .collect()
}

/// Where the rotor speed comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpeedSource {
    /// Synchronous with the stator field, Ω = 4π f_grid / n (`n` poles): a speed is set
    /// through the input `f_grid`.
    Grid { poles: u32 },
    /// Imposed (the test rig's drive): a speed is set by [`Equations::impose_speed`].
    Imposed,
}

/// The machine behind the equations, for naming modes.
#[derive(Clone, Copy, Debug)]
pub enum Layout<'a> {
    /// The rigid 4-DOF machine: rotor (x, y, θx, θy) at DOFs 0–3; with `journals` the journal
    /// centres of bearings a and b at DOFs 4–7; `slot`: the rotor lead ψ (speed state).
    Rigid {
        p: &'a Rigid4DofParams,
        journals: bool,
        slot: Option<usize>,
    },
    /// The Paper A rig: rotor (x, y, θx, θy), housings of bearings a and b.
    Rig { p: &'a RigParams },
    /// The flexible rim on the hub frame of `mechanics::rim::speed` (slot 2: the lead ψ).
    Rim { model: &'a RimModel },
}

/// A reduced model's account of what it keeps (e.g. a modal reduction of the rim), reported
/// with every analysis of it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Reduction {
    /// What the reduction is (e.g. "rim: 24 kept modes of the ring below 400 Hz").
    pub description: String,
    /// Number of kept modes (or reduced DOFs).
    pub kept: usize,
}

/// The equations of a machine simulation and its state, for the analyses.
pub trait Equations: Dynamics {
    /// The state the stepper advances.
    fn state_now(&self) -> std::borrow::Cow<'_, State>;
    /// Replace the state (t, Θ, q, v, y) at the current inputs; the rates (a, ẏ) are made
    /// consistent.
    fn replace_state(&mut self, s: State) -> Result<(), SimError>;
    /// The inputs in force (those of the last initialisation or step).
    fn inputs_now(&self) -> Inputs;
    /// Names, units and nonlinearity scales of the unknowns.
    fn unknowns(&self) -> Unknowns;
    /// The machine, for naming modes.
    fn layout(&self) -> Layout<'_>;
    /// Where the speed comes from.
    fn speed_source(&self) -> SpeedSource;
    /// Radial clearances [m] of the upper and lower guide bearing (tilting pads; 0 for linear
    /// bearings), from the force laws' own ε = |e|/c_b.
    fn bearing_clearances(&self) -> [f64; 2] {
        [0.0; 2]
    }
    /// The model's reduction, when its equations are a reduced form of the full model (the
    /// analyses report it beside their results); `None`: the full model.
    fn reduction(&self) -> Option<Reduction> {
        None
    }
    /// The clauses of the stepper's Newton convergence test
    /// ([`crate::solver::stepper::NewtonStop`]); an analysis that takes finite differences of
    /// trajectories asks for [`NewtonStop::Correction`](crate::solver::stepper::NewtonStop).
    fn set_newton_stop(&mut self, stop: crate::solver::stepper::NewtonStop);
    /// Impose the rotor speed [rad/s] of a machine whose speed is not a state
    /// ([`SpeedSource::Imposed`]); the others refuse (their speed follows `f_grid`).
    fn impose_speed(&mut self, omega: f64) -> Result<(), SimError> {
        let _ = omega;
        Err(SimError::Input(
            "this machine's speed follows the grid frequency f_grid (4*pi*f_grid/n)".into(),
        ))
    }
}

/// [`Equations::replace_state`] for a simulation whose state is its [`super::Integration`]'s:
/// set the state, then the consistent rates ([`super::Integrated::make_consistent`]).
pub fn replace_integrated<T: super::Integrated>(sim: &mut T, s: State) -> Result<(), SimError> {
    let t = s.t;
    let now = &sim.integration().state;
    if s.x.q.len() != now.x.q.len() || s.x.v.len() != now.x.v.len() || s.y.len() != now.y.len() {
        return Err(SimError::State(crate::bytes::BytesError::Length));
    }
    sim.integration().state = s;
    sim.integration().stepper.invalidate();
    sim.make_consistent()
        .map_err(|reason| SimError::Discard { time: t, reason })
}

/// Radial clearance of a journal force law [m], from its own ε = |e|/c_b at a tiny e (0 when
/// the law has no clearance).
pub fn clearance_of(law: &dyn crate::bearing::force::JournalForce, omega: f64) -> f64 {
    let eps = law.evaluate([1e-9, 0.0], [0.0, 0.0], omega.max(1.0)).eps;
    if eps.is_finite() && eps > 0.0 {
        1e-9 / eps
    } else {
        0.0
    }
}
