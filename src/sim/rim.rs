//! Time-domain simulation of the flexible-rim machine with the rotor speed and angle as states.
//!
//! The equations are those of [`crate::mechanics::rim::speed`]: written in the frame turning
//! with the hub, whose angle Θ and speed Ω are states; the rotor equation sits in the slot of
//! the former hub twist, so the state is the same ring-arrow vector (3 + 3N DOFs). Inputs:
//! f_grid (stator field speed ω_s = 4π f_grid/n), excitation, T_hyd and the breaker.
//!
//! # Integration
//! The one stepper ([`crate::solver::stepper`], generalized-α [CH93]) on the nonlinear
//! residual R(q, v, a) = 0 at the intermediate point (q, v at 1 − α_f, a at 1 − α_m, Θ at
//! 1 − α_f), with a frozen tangent: the effective matrix c_a M + c_v C + c_q K of
//! [`SpeedModel::tangent`], a ring-arrow matrix factorised by the bordered banded LU. Each
//! iteration is a few O(n) products and one O(n) solve, so the cost per step stays linear in
//! the number of poles. The refactorisation policy is the stepper's
//! [`Refactorisation::across_steps`]: modified Newton over sub-steps and communication steps,
//! the tangent refactorised when Ω has moved by 2 % of the larger of Ω and the reference speed
//! since the last factorisation, when the kept tangent slows the iteration down, and when the
//! matrices (excitation) or the breaker change; its point is saved with the state, so that a
//! restored run refactorises there and continues bit for bit. At constant speed and with the
//! linear law the residual is linear in the acceleration and a fresh tangent's first iteration
//! exact. The stepper integrates Θ with the Newmark update of ψ:
//! Θ₁ = Θ₀ + ω_s h + ψ₁ − ψ₀ (ω_s piecewise constant). A sub-step that closes an air gap or
//! leaves a bearing's coefficient map is discarded.
//!
//! Input changes at a communication point: Ω is continuous, so a step of f_grid changes the
//! slip q̇₂ = Ω − ω_s by −Δω_s; T_hyd and the breaker change forces only; an excitation change
//! rebuilds the matrices and restarts the acceleration consistently.
//!
//! # Start-up (`init.steady_state`)
//! Breaker closed on a synchronising torque: the synchronous operating point (rim at
//! equilibrium, lead ψ with T_el = T_hyd, [`SpeedModel::synchronous_point`]) plus the periodic
//! response to the shape loads of the linearised equations — static and harmonic solves, not
//! a transient. Breaker open (or no synchronising torque): the quasi-static state at
//! `init.speed` (standstill by default; breaker closed without synchronising torque: ω_s),
//! accelerating at Ω̇ = T_hyd/J ([`SpeedModel::accelerating_point`]).
//!
//! # Nonlinear laws
//! Tilting-pad bearings on the hub and the Maxwell pole law are state forces R(q, q̇, Θ, Ω)
//! ([`RimNonlinear::speed_force`]): the Newton iteration solves R_speed − R = 0, the tangent
//! gains −c_q ∂R/∂q − c_v ∂R/∂q̇ wherever it is factorised (the cost stays O(n)), the start is
//! Newton about the linear start ([`RimNonlinear::speed_start`]), the journal is kept inside
//! the bearings' coefficient map (a step beyond it is discarded with the reason), the bearing
//! outputs are the film's. Module doc of `sim::rim_nonlinear` for the physics.
//!
//! # The salient-pole model (`electrical.model = salient_pole`)
//! The torque of the electrical model acts on the poles and its three states are first-order
//! states of the same stepper; the radial pull scales with the model's air-gap flux. Forces,
//! tangent and its bordered factorisation: `sim::rim::electrical`. The start puts the rim in
//! equilibrium under the start's torque, with δ̄ at the electrical operating point
//! (T_el = T_hyd), and the electrical states at their steady values.
//!
//! # Energy ledger
//! The sim integrates the powers of [`Powers`] by the trapezoidal rule over every sub-step, so
//! that E(t) − E(0) = ∫(P_hyd − P_el + P_def − P_diss) dt + W_field can be checked to
//! integration accuracy ([`RimSim::energy`], [`RimSim::ledger`]); with the nonlinear laws
//! P_diss includes the film's and E the Maxwell remainder's potential. With the salient-pole
//! model P_el = T_el Ω is the air-gap power (terminal power plus stator loss), E includes the
//! radial law's potential at the current pull factor, (s − e²)V₁(u), and W_field = ∫ṡ V₁ dt
//! is the work of the changing field on the radial deformation.

mod electrical;
mod reduced;

use super::electrical::{ElectricalSide, GridPhase, InputPath, PathAt};
use super::*;
use crate::bytes::{Reader, Writer};
use crate::mechanics::electromech::wrap_lead;
use crate::mechanics::rim::speed::{Drive, OperatingPointError, Powers, SpeedModel, SpeedWork, SLOT};
use crate::mechanics::rim::{dof, magnetic, static_instability, RimMatrices, RimModel, RimParams};
use crate::sim::rim_nonlinear::RimNonlinear;
use crate::solver::augmented::AugmentedLu;
use crate::solver::bordered_banded::{BorderedLu, RingArrow};
use crate::solver::genalpha::Kinematics;
use crate::solver::stepper::NewtonStop;
use crate::solver::stepper::{Coefficients, Point, PointInputs, Refactorisation};
use nalgebra::DVector;
use num_complex::Complex64;
use std::borrow::Cow;

pub use crate::analysis::rim_modes::max_growth_rate;

/// Work integrals [J] since the start: ∫ of each power of [`Powers`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ledger {
    pub hydraulic: f64,
    pub electrical: f64,
    pub deformation: f64,
    pub dissipated: f64,
    /// ∫ṡ V₁ dt: the work of a changing pull factor on the radial deformation (salient-pole
    /// model; 0 otherwise).
    pub field: f64,
}

impl Ledger {
    fn add(&mut self, h: f64, p0: &Powers, p1: &Powers) {
        self.hydraulic += 0.5 * h * (p0.hydraulic + p1.hydraulic);
        self.electrical += 0.5 * h * (p0.electrical + p1.electrical);
        self.deformation += 0.5 * h * (p0.deformation + p1.deformation);
        self.dissipated += 0.5 * h * (p0.dissipated + p1.dissipated);
    }

    /// Net work into the rotor, ∫(P_hyd − P_el + P_def − P_diss) dt + W_field.
    pub fn net(&self) -> f64 {
        self.hydraulic - self.electrical + self.deformation - self.dissipated + self.field
    }
}

/// The factorised tangent: the ring-arrow matrix alone, or bordered by the electrical states.
#[derive(Clone, Debug)]
enum Factor {
    Ring(BorderedLu<f64>),
    Bordered(AugmentedLu),
}

/// Work vectors of a step (never part of the state: their contents do not outlive a call),
/// so that a step allocates nothing.
#[derive(Clone, Debug, Default)]
struct RimWork {
    speed: SpeedWork,
    /// The bordered system's right-hand side and solution (the stepper's n + m unknowns and
    /// the auxiliary one).
    rr: DVector<f64>,
    /// The poles' directions of the gap check ([`magnetic::pole_directions`], once per machine).
    poles: Vec<magnetic::PoleDirection>,
    /// The nonlinear laws' state force ([`RimNonlinear::speed_force_into`]).
    nl: DVector<f64>,
}

/// A steady periodic start: the static state (q, q̇) and the harmonics (order s, Ûₛ, frequency sΩ).
type Periodic = (DVector<f64>, DVector<f64>, Vec<(f64, DVector<Complex64>, f64)>);

#[derive(Clone)]
pub struct RimSim {
    pub model: RimModel,
    settings: SolverSettings,
    /// Time, hub angle Θ [rad] (unwrapped), the hub-frame state (slot 2: lead ψ, slip, Ω̇).
    int: Integration,
    inputs: Inputs,
    speed: SpeedModel,
    /// The factorised tangent of the stepper.
    lu: Option<Factor>,
    ledger: Ledger,
    powers: Powers,
    /// (s, V₁) at the last accepted state (the field's work, [`Ledger::field`]).
    pull: (f64, f64),
    /// The salient-pole model (`None`: the `paper_b` law of the speed model).
    elec: Option<ElectricalSide>,
    /// The grid voltage angle against the frame (`sim::electrical`).
    phase: GridPhase,
    /// The inputs over the current (last) step.
    path: InputPath,
    /// The field the speed model's radial law is built at: the excitation (`paper_b`), or √s of
    /// the start (salient pole; 0 unmagnetised).
    field_base: f64,
    /// Tilting-pad bearings and the Maxwell law (`sim::rim_nonlinear`); inactive: all linear.
    nonlinear: Option<RimNonlinear>,
    /// The steady periodic start (static state, harmonics Ûₛ and their frequencies sΩ), when
    /// the start was one.
    periodic: Option<Periodic>,
    work: RimWork,
    /// The modal reduction of the rim (`rim.reduction = modal`, `sim::rim::reduced`).
    reduction: Option<Box<reduced::Reduction>>,
}

/// The rim's refactorisation policy: [`Refactorisation::across_steps`], with a kept tangent
/// found stale only after a sub-step that needed 4 Newton iterations (not 3). Why: one
/// factorisation of the bordered tangent costs about as much as ten iterations on a kept one
/// (its assembly, the band LU and, with the salient-pole model, four border solves; measured
/// with callgrind on the default machine), while under inputs that move at every step
/// (torque, field, grid voltage and frequency with their rates) a kept tangent converges in
/// 3 iterations where a fresh one needs 2: refreshing it then would cost a factorisation to
/// save one iteration.
fn rim_policy() -> Refactorisation {
    Refactorisation {
        after_iterations: 4,
        ..Refactorisation::across_steps()
    }
}

/// The flexible rim's Newton convergence test: the correction clause alone
/// ([`NewtonStop::Correction`]). Its kept tangent contracts by ~1e-6 an iteration and steps at
/// 1.0 iterations per sub-step, so the predicted-error clause saved nothing on the rim presets
/// (measured with callgrind: identical iteration counts; only the reduced rim on tilting pads
/// took 1.89 instead of 2.09 iterations per sub-step, 7 % of its instructions); where a
/// transient takes a second iteration it made the trajectory follow the iteration count at the
/// tolerance's level: the Linux and Windows builds of the default machine with an unbalance
/// then agreed to 3e-12 instead of to round-off (tools/win64.sh).
const RIM_NEWTON_STOP: NewtonStop = NewtonStop::Correction;

fn sim_err(time: f64, e: impl std::fmt::Display) -> SimError {
    SimError::Discard {
        time,
        reason: e.to_string(),
    }
}

fn pole_pairs_of(poles: &usize) -> f64 {
    *poles as f64 / 2.0
}

/// Reference speed of the geometric split ([`SpeedModel::new`]): the grid speed, or 50 Hz's
/// when f_grid is below [`crate::limits::SPLIT_MIN_GRID_FREQUENCY`] (0 included: near standstill the
/// split's difference quotient (K_g(Ω_ref) − K_g(0))/Ω_ref² would lose its digits, and at a
/// subnormal f_grid Ω_ref² underflows to 0 and the quotient is not finite).
fn reference_speed(p: &RimParams, f_grid: f64) -> f64 {
    if f_grid >= crate::limits::SPLIT_MIN_GRID_FREQUENCY {
        p.speed(f_grid)
    } else {
        p.speed(50.0)
    }
}

impl RimSim {
    /// Build the machine (its matrices at the default inputs; rebuilt at initialisation).
    /// Fails when the static problem is singular (e.g. nothing holds the rim to the hub).
    pub fn new(p: RimParams, settings: SolverSettings) -> Result<Self, SimError> {
        let model = RimModel::new(p);
        let n = model.ndof();
        let model_p_poles = model.p.pole_count;
        let poles = magnetic::pole_directions(&model.p);
        let inputs = Inputs::default();
        let speed = SpeedModel::new(&model, inputs.excitation, reference_speed(&model.p, inputs.f_grid))
            .map_err(|e| sim_err(0.0, e))?;
        Ok(RimSim {
            int: {
                let mut int = Integration::new(&settings, rim_policy(), State::zeros(n, 0));
                int.stepper.stop = RIM_NEWTON_STOP;
                int
            },
            model,
            settings,
            inputs,
            speed,
            lu: None,
            ledger: Ledger::default(),
            powers: Powers::default(),
            pull: (1.0, 0.0),
            // the Maxwell law needs no more than the parameters; bearings come by with_nonlinear
            nonlinear: Some(RimNonlinear::new(Vec::new())),
            periodic: None,
            reduction: None,
            elec: None,
            phase: GridPhase {
                use_angle: false,
                rated_frequency: 50.0,
                pole_pairs: pole_pairs_of(&model_p_poles),
                offset: 0.0,
                phi: 0.0,
            },
            path: InputPath::held(inputs, 0.0, 0.0),
            field_base: inputs.excitation,
            work: RimWork {
                poles,
                ..RimWork::default()
            },
        })
    }

    /// Drive the rotor by the salient-pole model (`Some`) instead of the `paper_b` law, with
    /// the grid angle settings `phase`.
    pub fn with_electrical(mut self, elec: Option<ElectricalSide>, phase: GridPhase) -> Self {
        self.elec = elec;
        self.phase = phase;
        self.int.state = State::zeros(self.model.ndof(), self.m());
        self
    }

    /// The electrical side, when the salient-pole model drives the rotor.
    pub fn electrical(&self) -> Option<&ElectricalSide> {
        self.elec.as_ref()
    }

    /// Add the nonlinear loads (tilting-pad bearings on the hub, Maxwell law).
    pub fn with_nonlinear(mut self, n: RimNonlinear) -> Self {
        self.nonlinear = Some(n);
        self
    }

    /// The nonlinear laws when any is active for this machine.
    pub fn active_nonlinear(&self) -> Option<&RimNonlinear> {
        self.nonlinear.as_ref().filter(|n| n.active(&self.model.p))
    }

    /// The generalised state force of the nonlinear laws at (q, q̇, Θ) (zero when none is
    /// active), its tangent added into `tangent` as [`RimNonlinear::speed_force`] does.
    fn state_force(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        d: &Drive,
        tangent: Option<(&mut RingArrow<f64>, f64, f64, bool)>,
    ) -> Result<Option<DVector<f64>>, String> {
        let mut out = DVector::zeros(0);
        Ok(self.state_force_into(q, v, theta, d, tangent, &mut out)?.then_some(out))
    }

    /// [`RimSim::state_force`] into `out` (`false`, `out` untouched, when no law is active),
    /// without allocating once `out` has the length of q.
    fn state_force_into(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        theta: f64,
        d: &Drive,
        tangent: Option<(&mut RingArrow<f64>, f64, f64, bool)>,
        out: &mut DVector<f64>,
    ) -> Result<bool, String> {
        match self.active_nonlinear() {
            None => Ok(false),
            Some(nl) => nl
                .speed_force_into(
                    &self.model.p,
                    q,
                    v,
                    theta,
                    d.omega_s + v[SLOT],
                    self.field_of(d),
                    tangent,
                    true,
                    out,
                )
                .map(|()| true),
        }
    }

    /// The powers of the energy balance, the film's with the dissipation: P_diss gains
    /// −R_B·(ḣ + ΩSh), so that it is the structural damping plus −ΣF·ė of the film less the
    /// rate of the centre-spring energy ½k_B|h|² (which V holds).
    fn powers_at(&mut self, q: &DVector<f64>, v: &DVector<f64>, theta: f64, d: &Drive) -> Powers {
        let mut pw = self.speed.powers_with(q, v, d, &mut self.work.speed);
        if let Some(nl) = self.active_nonlinear() {
            pw.dissipated -= nl.film_power(&self.model.p, q, v, theta, d.omega_s + v[SLOT]);
        }
        pw
    }

    /// The outputs at the current state (the active bearing law's forces, the electrical
    /// model's quantities).
    pub fn outputs_now(&self) -> Outputs {
        if let Some(o) = self.reduced_outputs_now() {
            return o;
        }
        let st = &self.int.state;
        match self.physical_qv() {
            // the reduced rim: the physical (q, q̇) reconstructed at the communication point
            Some((q, v)) => self.outputs_at_state(&q, &v, &st.y, st.theta, st.t),
            None => self.outputs_at_state(&st.x.q, &st.x.v, &st.y, st.theta, st.t),
        }
    }

    /// The outputs at the hub-frame state (q, q̇) and hub angle Θ, at the current inputs (the
    /// electrical states of the current state).
    pub fn outputs_at(&self, q: &DVector<f64>, v: &DVector<f64>, theta: f64) -> Outputs {
        let st = &self.int.state;
        self.outputs_at_state(q, v, &st.y, theta, st.t)
    }

    fn outputs_at_state(&self, q: &DVector<f64>, v: &DVector<f64>, y: &DVector<f64>, theta: f64, t: f64) -> Outputs {
        let (d, c) = self.drive_at(q, v, y, t);
        let mut o = rim_outputs(self, q, v, theta, &d, self.field_of(&d));
        if let Some(nl) = self.active_nonlinear() {
            nl.patch_outputs(q, v, theta, o.speed, &mut o);
        }
        if let (Some(el), Some(c)) = (&self.elec, &c) {
            o.set_electrical(&el.machine.outputs(&[y[0], y[1], y[2]], c));
        }
        o
    }

    /// The periodic state of the start at hub angle Θ, (q, q̇): the static state plus
    /// Re Σ Ûₛ e^{isΘ} ([`SpeedModel::periodic_response`]). Quasi-steady when the start
    /// accelerates (no synchronising torque: Ω̇ = `state().a[SLOT]` after initialisation, the
    /// response at the instantaneous speed); `None` when the start was not a steady or
    /// quasi-steady state (`init.steady_state` off, standstill, or a start left at rest).
    pub fn periodic_state(&self, theta: f64) -> Option<(DVector<f64>, DVector<f64>)> {
        let (q0, v0, harmonics) = self.periodic.as_ref()?;
        let (mut q, mut v) = (q0.clone(), v0.clone());
        for (s, uh, w) in harmonics {
            let e = Complex64::from_polar(1.0, s * theta);
            for i in 0..uh.len() {
                let z = uh[i] * e;
                q[i] += z.re;
                v[i] += (z * Complex64::new(0.0, *w)).re;
            }
        }
        Some((q, v))
    }

    /// The stepper's work counters (sub-steps, Newton iterations, factorisations).
    pub fn stepper_stats(&self) -> crate::solver::stepper::Stats {
        self.int.stepper.stats()
    }

    /// The integrated state (hub-frame displacements; slot 2: lead ψ, slip Ω − ω_s, Ω̇): of
    /// the reduced rim its reduced coordinates z (hub and slot as physical), of which
    /// [`RimSim::physical_state`] is the physical state.
    pub fn state(&self) -> &Kinematics {
        &self.int.state.x
    }

    pub fn speed_model(&self) -> &SpeedModel {
        &self.speed
    }

    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// The drive at the current state.
    fn drive_now(&self) -> Drive {
        let st = &self.int.state;
        let u = self.path.at_time(st.t);
        self.drive_from(self.mean_face_now(), st.x.q[SLOT], st.x.v[SLOT], &st.y, &u)
            .0
    }

    /// Rotor speed Ω [rad/s].
    pub fn omega(&self) -> f64 {
        self.model.p.speed(self.inputs.f_grid) + self.int.state.x.v[SLOT]
    }

    /// Hub angle Θ [rad].
    pub fn angle(&self) -> f64 {
        self.int.state.theta
    }

    /// Stator field angle Θ_s = Θ − ψ [rad].
    pub fn field_angle(&self) -> f64 {
        self.int.state.theta - self.int.state.x.q[SLOT]
    }

    /// (kinetic, potential) energy [J]; the potential includes the Maxwell remainder's
    /// ([`RimNonlinear::maxwell_energy`]).
    pub fn energy(&self) -> (f64, f64) {
        let ws = self.model.p.speed(self.inputs.f_grid);
        let st = &*self.physical_state();
        let d = self.drive_now();
        let maxwell = match self.active_nonlinear() {
            Some(_) => RimNonlinear::maxwell_energy(&self.model.p, &st.x.q, st.theta, self.field_of(&d)),
            None => 0.0,
        };
        // the radial law at the current pull factor: (s − e²)V₁ beyond the model's own
        let field = self
            .speed
            .pull_change(&d)
            .map_or(0.0, |ds| ds * self.speed.pull_potential(&st.x.q, st.theta));
        (
            self.speed.kinetic_energy(&st.x.q, &st.x.v, ws),
            self.speed.potential_energy(&st.x.q, st.theta) + maxwell + field,
        )
    }

    pub fn angular_momentum(&self) -> f64 {
        let st = self.physical_state();
        self.speed
            .angular_momentum(&st.x.q, &st.x.v, self.model.p.speed(self.inputs.f_grid))
    }

    /// Work integrals since initialisation.
    pub fn ledger(&self) -> Ledger {
        self.ledger
    }

    /// Replace the state at the current time and inputs (hub-frame q, v as [`RimSim::state`]);
    /// the acceleration is made consistent.
    pub fn set_state(&mut self, q: DVector<f64>, v: DVector<f64>) -> Result<(), SimError> {
        let n = self.model.ndof();
        if q.len() != n || v.len() != n {
            return Err(SimError::State(crate::bytes::BytesError::Length));
        }
        let mut st = self.physical_state().into_owned();
        st.x.q = q;
        st.x.v = v;
        self.set_physical_state(st);
        self.set_acceleration()?;
        self.reset_powers();
        Ok(())
    }

    /// The state in the coordinates of the constant-speed model (frame of the stator field,
    /// slot 2 the hub twist φ_R = ψ relative to it), to first order in ψ: v + Rψ, ψ_j + ψ,
    /// hub rotated by ψ.
    pub fn to_field_frame(&self, x: &DVector<f64>) -> DVector<f64> {
        let psi = x[SLOT];
        let mut out = x.clone();
        let (s, c) = psi.sin_cos();
        out[dof::XI] = c * x[dof::XI] - s * x[dof::ETA];
        out[dof::ETA] = s * x[dof::XI] + c * x[dof::ETA];
        for i in 0..self.model.nr {
            out[dof::v(i)] += self.model.p.rim_radius * psi;
            out[dof::psi(i)] += psi;
        }
        out
    }

    /// Matrices of the constant-speed model at the inputs' field speed (modes, stability).
    pub fn matrices(&self, inputs: &Inputs) -> Result<RimMatrices, SimError> {
        self.model
            .matrices(self.model.p.speed(inputs.f_grid), inputs.excitation)
            .map_err(|e| sim_err(self.int.state.t, e))
    }

    /// Build the speed model with its radial law at the field `field` (the excitation, or √s of
    /// the salient-pole start).
    fn rebuild(&mut self, field: f64, f_grid: f64) -> Result<(), SimError> {
        let omega_ref = reference_speed(&self.model.p, f_grid);
        self.speed = SpeedModel::new(&self.model, field, omega_ref).map_err(|e| sim_err(self.int.state.t, e))?;
        self.field_base = field;
        self.lu = None;
        self.int.stepper.invalidate();
        Ok(())
    }

    /// The powers and the pull state at the current state (the ledger's start values).
    fn reset_powers(&mut self) {
        let (pw, pull) = self.powers_now();
        self.powers = pw;
        if let Some(pull) = pull {
            self.pull = pull;
        }
    }

    /// Add an accepted sub-step of length h, ending at the powers `p1` and the pull state
    /// `pull1`, to the ledger (trapezoidal rule; the field's work by ½(V₁₀ + V₁₁)(s₁ − s₀),
    /// the same rule in s).
    pub(super) fn account(&mut self, h: f64, p1: Powers, pull1: (f64, f64)) {
        self.ledger.add(h, &self.powers, &p1);
        self.powers = p1;
        if self.elec.is_some() {
            self.ledger.field += 0.5 * (self.pull.1 + pull1.1) * (pull1.0 - self.pull.0);
            self.pull = pull1;
        }
    }

    /// The acceleration consistent with (q, q̇): M a = −R(q, q̇, 0) + state force
    /// ([`crate::solver::stepper::Stepper::consistent_rates`]).
    fn set_acceleration(&mut self) -> Result<(), SimError> {
        let t = self.int.state.t;
        self.make_consistent().map_err(|e| sim_err(t, e))
    }

    /// The steady periodic state of the constant-speed model at rotor angle Θ for `mats`
    /// (its coordinates: see [`RimSim::to_field_frame`]).
    pub fn steady_state(mats: &RimMatrices, angle: f64) -> Result<(DVector<f64>, DVector<f64>), SimError> {
        let mut u = mats.u_static.clone();
        let mut v = DVector::zeros(u.len());
        for (s, f) in &mats.harmonics {
            let uh = mats.harmonic_response(*s, f).map_err(|e| sim_err(0.0, e))?;
            let w = *s as f64 * mats.omega;
            let e = Complex64::from_polar(1.0, *s as f64 * angle);
            for i in 0..u.len() {
                let z = uh[i] * e;
                u[i] += z.re;
                v[i] += (z * Complex64::new(0.0, w)).re;
            }
        }
        Ok((u, v))
    }

    /// The periodic response to the shape loads about the current (static or quasi-static)
    /// state, kept for [`RimSim::periodic_state`], and with `add` added to the state at hub
    /// angle 0 (`extra`: the mean tangent of the nonlinear laws there).
    fn periodic(
        &mut self,
        d: &Drive,
        extra: Option<(&RingArrow<f64>, &RingArrow<f64>)>,
        add: bool,
    ) -> Result<(), SimError> {
        let resp = self
            .speed
            .periodic_response_with(&self.int.state.x.q, &self.int.state.x.v, &self.int.state.x.a, d, extra)
            .map_err(|e| sim_err(self.int.state.t, e))?;
        let orders = self.speed.harmonics.iter().map(|(k, _)| *k as f64);
        self.periodic = Some((
            self.int.state.x.q.clone(),
            self.int.state.x.v.clone(),
            orders
                .zip(resp.iter().cloned())
                .map(|(k, (uh, w))| (k, uh, w))
                .collect(),
        ));
        if add {
            for (uh, w) in resp {
                for i in 0..uh.len() {
                    self.int.state.x.q[i] += uh[i].re;
                    self.int.state.x.v[i] += (uh[i] * Complex64::new(0.0, w)).re;
                }
            }
        }
        Ok(())
    }
}

impl Dynamics for RimSim {
    fn rotor_slot(&self) -> Option<usize> {
        Some(SLOT)
    }

    fn reference_speed(&self) -> f64 {
        self.model.p.speed(self.inputs.f_grid)
    }

    /// The inputs of the step's path at t ([`PathAt`]).
    fn inputs_at(&self, t: f64) -> PointInputs {
        self.path.at_time(t).encode()
    }

    fn residual(&mut self, at: &Point) -> Result<DVector<f64>, String> {
        let mut r = DVector::zeros(self.model.ndof() + self.m());
        self.residual_into(at, &mut r)?;
        Ok(r)
    }

    /// The residual without allocation (the nonlinear laws' state force aside): the speed
    /// model's equations with the work vectors of the simulation, the electrical rows.
    fn residual_into(&mut self, at: &Point, out: &mut DVector<f64>) -> Result<(), String> {
        let (d, c) = self.drive_forces_with(&at.q, &at.v, &at.y, &PathAt::decode(&at.u));
        let n = self.model.ndof();
        let r = &mut out.as_mut_slice()[..n];
        self.speed
            .residual_into(&at.q, &at.v, &at.a, at.theta, &d, true, r, &mut self.work.speed);
        let mut f = std::mem::take(&mut self.work.nl);
        let active = self.state_force_into(&at.q, &at.v, at.theta, &d, None, &mut f);
        if let Ok(true) = active {
            for i in 0..n {
                r[i] -= f[i];
            }
        }
        self.work.nl = f;
        active?;
        if let Some(c) = c {
            Self::electrical_rows(out, n, &at.yd, &c);
        }
        Ok(())
    }

    /// The tangent at the point with the inputs it carries: a function of the point and of the
    /// matrices (whose changes forget it).
    fn factorise(&mut self, at: &Point, c: &Coefficients) -> Result<(), String> {
        let (d, cp) = self.drive_with(&at.q, &at.v, &at.y, &PathAt::decode(&at.u));
        let mut eff = self.speed.effective(&at.q, &at.v, &at.a, &d, [c.a, c.v, c.q]);
        // the state force's tangent: −c_q ∂R/∂q − c_v ∂R/∂q̇, rotor columns included
        let mut f = std::mem::take(&mut self.work.nl);
        let active = self.state_force_into(&at.q, &at.v, at.theta, &d, Some((&mut eff, c.q, c.v, true)), &mut f);
        self.work.nl = f;
        active?;
        self.lu = Some(match cp {
            None => Factor::Ring(BorderedLu::new(&eff).map_err(|e| format!("effective matrix: {e}"))?),
            Some(cp) => Factor::Bordered(self.factorise_bordered(at, c, eff, &cp)?),
        });
        Ok(())
    }

    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String> {
        let mut x = r.clone();
        self.solve_in_place(&mut x)?;
        Ok(x)
    }

    fn solve_in_place(&mut self, r: &mut DVector<f64>) -> Result<(), String> {
        match self.lu.as_ref().ok_or("no factorised tangent")? {
            Factor::Ring(lu) => lu.solve_in_place(r.as_mut_slice()),
            Factor::Bordered(lu) => Self::solve_bordered(lu, r, &mut self.work.rr),
        }
        Ok(())
    }

    fn admissible(&mut self, s: &State) -> Result<(), String> {
        if let Some((g, a)) = magnetic::first_closed_gap(&self.model.p, &self.work.poles, s.x.q.as_slice(), s.theta) {
            return Err(format!(
                "rotor-stator contact: air gap {g:.4e} m at stator angle {a:.4} rad; the linear model is not valid"
            ));
        }
        match self.active_nonlinear() {
            Some(nl) => nl.check_range(&s.x.q, self.reference_speed() + s.x.v[SLOT]),
            None => Ok(()),
        }
    }

    /// The speed Ω, against the larger of |Ω| and the reference speed.
    fn drift(&self, _q: &DVector<f64>, v: &DVector<f64>) -> Option<(f64, f64)> {
        let omega = self.reference_speed() + v[SLOT];
        Some((omega, omega.abs().max(self.speed.omega_ref)))
    }

    /// The energy ledger: the powers at the new state, integrated by the trapezoidal rule
    /// (the field's work by ½(V₁₀ + V₁₁)(s₁ − s₀), the same rule in s).
    fn accepted(&mut self, h: f64, _from: &State, to: &State) {
        let (d, c) = self.drive_forces_at(&to.x.q, &to.x.v, &to.y, to.t);
        let p1 = self.powers_at(&to.x.q, &to.x.v, to.theta, &d);
        let pull1 = if self.elec.is_some() {
            self.pull_state_of(c.as_ref(), &to.x.q, to.theta)
        } else {
            self.pull
        };
        self.account(h, p1, pull1);
    }
}

impl Integrated for RimSim {
    fn integration(&mut self) -> &mut Integration {
        &mut self.int
    }

    fn max_substep(&self) -> f64 {
        self.settings.max_step
    }

    /// The stepper on the full equations, or on the reduced ones (`sim::rim::reduced`).
    fn advance(&mut self, h: f64) -> Result<(), SimError> {
        let max = self.max_substep();
        let r = match self.with_reduced(|st, sys, z| st.advance(sys, z, h, max)) {
            Some(r) => r,
            None => {
                let mut int = std::mem::take(&mut self.int);
                let r = int.stepper.advance(self, &mut int.state, h, max);
                self.int = int;
                r
            }
        };
        r.map_err(|f| SimError::Discard {
            time: f.time,
            reason: f.reason,
        })
    }

    /// The rates consistent with the state, of the reduced equations when the rim is reduced
    /// (a physical state is projected on T first: z = Pq).
    fn make_consistent(&mut self) -> Result<(), String> {
        match self.with_reduced(|st, sys, z| st.consistent_rates(sys, z)) {
            Some(r) => r,
            None => {
                let mut int = std::mem::take(&mut self.int);
                let r = int.stepper.consistent_rates(self, &mut int.state);
                self.int = int;
                r
            }
        }
    }
}

impl MachineSim for RimSim {
    fn kind(&self) -> ModelKind {
        ModelKind::FlexibleRim
    }

    fn initialize(&mut self, t0: f64, inputs: &Inputs) -> Result<Vec<Notice>, SimError> {
        rigid::check_inputs(inputs)?;
        let mut notices = Vec::new();
        let (n, m) = (self.model.ndof(), self.m());
        // the start is set up physically; the reduced rim projects it at its consistent start
        self.set_physical_state(State::zeros(n, m));
        self.int.state.t = t0;
        self.int.state.theta = 0.0;
        self.inputs = *inputs;
        self.path = InputPath::held(*inputs, t0, 0.0);
        // the electrical start: states, E_fd,0, the load angle and the field of the pull
        let mut elec_start = None;
        let mut field = inputs.excitation;
        if let Some(e) = self.elec.as_mut() {
            let (st, why) = e.start(inputs);
            if let Some(why) = why {
                notices.push(Notice {
                    warning: true,
                    text: format!("no synchronous operating point ({why}); starting synchronised and accelerating"),
                });
            }
            self.int.state.y = DVector::from_column_slice(&st.x);
            let c = e.machine.couple(
                &st.x,
                &crate::electrical::Terminal {
                    delta: st.delta,
                    speed: self.model.p.speed(inputs.f_grid),
                    excitation: inputs.excitation,
                    v_grid: inputs.v_grid,
                    f_grid: inputs.f_grid,
                    breaker: inputs.breaker,
                },
            );
            field = c.pull.sqrt();
            elec_start = Some((st, c));
        }
        self.rebuild(field, inputs.f_grid)?;
        self.ledger = Ledger::default();
        let d = Drive::law(self.model.p.speed(inputs.f_grid), inputs.t_hyd, inputs.breaker);
        let omega0 = if inputs.breaker {
            d.omega_s
        } else {
            self.settings.init_speed
        };
        self.int.state.x.q = DVector::zeros(n);
        self.int.state.x.v = DVector::zeros(n);
        self.int.state.x.v[SLOT] = omega0 - d.omega_s;
        self.periodic = None;
        let mut warn = |text: String| notices.push(Notice { warning: true, text });
        let refuse = |m: String| SimError::Param(crate::params::ParamError::Inconsistent(m));
        let nl = self.active_nonlinear().cloned();
        let pads = nl.as_ref().is_some_and(|n| !n.bearings.is_empty());
        if self.settings.steady_start {
            let negative = static_instability(&self.model.matrices(omega0, field).map_err(|e| sim_err(t0, e))?);
            if negative > 0 && pads {
                return Err(refuse(format!(
                    "tilting-pad bearings: the machine is statically unstable at this operating point ({negative} negative stiffness directions with the bearings' centre stiffness {:.4e} N/m)",
                    self.model.p.bearing_k
                )));
            } else if negative > 0 {
                warn(format!(
                    "no steady periodic state: the machine is statically unstable at this operating point ({negative} negative stiffness directions); starting at rest"
                ));
            } else {
                // the salient-pole start: a linear per-pole law with the model's stiffness,
                // its lead shifted to δ̄ = δ₀ afterwards (sim::rim::electrical)
                let mut shift = 0.0;
                let mut speed = self.speed.clone();
                let synchronous = match &elec_start {
                    Some((st, c)) if st.synchronous => match self.electrical_synchronous_point(&d, st.delta, c) {
                        Ok((lin, sh)) => {
                            speed = lin;
                            shift = sh;
                            true
                        }
                        Err(e) => {
                            warn(format!(
                                "no synchronous operating point ({e}); starting synchronised and accelerating"
                            ));
                            false
                        }
                    },
                    Some(_) => false,
                    None => self.speed.synchronising(&d),
                };
                let start = if synchronous {
                    speed
                        .synchronous_point(&d)
                        .map(|q| (q, self.int.state.x.v.clone(), DVector::zeros(n)))
                } else {
                    if inputs.breaker && d.t_hyd != 0.0 && elec_start.is_none() {
                        warn(format!(
                            "{}; starting synchronised and accelerating",
                            OperatingPointError::NoSynchronisingTorque(d.t_hyd)
                        ));
                    }
                    speed.accelerating_point(&d, omega0).map(|[q, v, a]| (q, v, a))
                };
                match start {
                    Ok((q, v, a)) => {
                        let steady = a[SLOT] == 0.0;
                        // the nonlinear laws: Newton about the linear start (rim_nonlinear)
                        let (mut q, v, a, extra) = match &nl {
                            Some(nl) => {
                                let st = nl
                                    .speed_start(&self.model, &speed, &d, q, v, a, synchronous)
                                    .map_err(refuse)?;
                                (st.q, st.v, st.a, Some((st.k_extra, st.c_extra)))
                            }
                            None => (q, v, a, None),
                        };
                        q[SLOT] += shift;
                        self.int.state.x = Kinematics { q, v, a };
                        // accelerating: the quasi-steady response is kept for `orbit`, not added
                        if omega0 != 0.0 {
                            let dp = self.drive_now();
                            if let Err(e) = self.periodic(&dp, extra.as_ref().map(|(k, c)| (k, c)), steady) {
                                if steady {
                                    warn(format!(
                                        "no steady periodic state ({e}); starting from the static state"
                                    ));
                                }
                            }
                        }
                    }
                    Err(e) => warn(format!("no steady state ({e}); starting at rest")),
                }
            }
        }
        let (theta, psi) = (self.int.state.theta, self.int.state.x.q[SLOT]);
        self.phase.start(t0, theta, psi, inputs);
        self.path.phi0 = self.phase.phi;
        self.set_acceleration()?;
        self.reset_powers();
        let (o, p) = (self.outputs(), &self.model.p);
        crate::machine::initial_air_gap(o.airgap_min, o.airgap_min_angle, p.stator_radius - p.pole_face_radius)?;
        Ok(notices)
    }

    fn step_with_rates(&mut self, h: f64, inputs: &Inputs, rates: &InputRates) -> Result<(), SimError> {
        rigid::check_inputs(inputs)?;
        rates.check().map_err(SimError::Input)?;
        self.check_step(h)?;
        if inputs.f_grid != self.inputs.f_grid {
            // Ω is continuous: the slip takes the change of the field speed
            let p = &self.model.p;
            self.int.state.x.v[SLOT] += p.speed(self.inputs.f_grid) - p.speed(inputs.f_grid);
        }
        let excitation_changed = inputs.excitation != self.inputs.excitation;
        if inputs.breaker != self.inputs.breaker {
            // the tangential magnetic law (paper_b) or the stator's connection (salient_pole)
            // of the tangent switches with the breaker. The other inputs (grid angle, V_grid,
            // E_fd, f_grid along the step's path) enter the tangent through its point, which
            // carries them (`Dynamics::inputs_at`): a kept tangent is refactorised after a
            // restore under the inputs it was taken at, bit for bit.
            self.int.stepper.invalidate();
        }
        let was_magnetised = self.inputs.excitation != 0.0;
        self.inputs = *inputs;
        let (t, theta, psi) = (self.int.state.t, self.int.state.theta, self.int.state.x.q[SLOT]);
        let phi = self.phase.at_step(t, theta, psi, inputs);
        self.path = InputPath {
            start: *inputs,
            rates: *rates,
            t0: t,
            phi0: phi,
        };
        match &self.elec {
            None if excitation_changed => {
                self.rebuild(inputs.excitation, inputs.f_grid)?;
                self.set_acceleration()?;
            }
            None => {}
            Some(_) => {
                // the field changes E_fd only; the unmagnetised machine has no magnetic force
                // at all (the speed model's radial law rebuilt at 0, and back)
                if (inputs.excitation != 0.0) != was_magnetised {
                    let st = &*self.physical_state();
                    let s = self.coupling(&st.x.q, &st.x.v, &st.y, t).map_or(0.0, |c| c.pull);
                    self.rebuild(s.sqrt(), inputs.f_grid)?;
                    self.set_acceleration()?;
                }
                self.consistent_electrical_rates();
            }
        }
        self.reset_powers();
        let r = self.advance(h);
        self.phase.phi = self.path.phi(self.int.state.t);
        r
    }

    fn time(&self) -> f64 {
        self.int.state.t
    }

    fn start_field(&self) -> f64 {
        self.elec.map_or(0.0, |e| e.machine.efd0)
    }

    fn outputs(&self) -> Outputs {
        self.outputs_now()
    }

    fn array_output(&self, which: super::ArrayId, out: &mut Vec<f64>) {
        if let Some(i) = super::arrays::pad_bearing(which) {
            out.clear();
            if let Some(nl) = self.active_nonlinear() {
                // the hub coordinates: physical in either state
                let s = &self.int.state;
                nl.pad_forces(i, &s.x.q, s.theta, self.omega(), out);
            }
            return;
        }
        let d = self.drive_now();
        let st = self.physical_state();
        super::arrays::rim_array(
            which,
            &self.model,
            &self.speed,
            &st.x.q,
            &st.x.v,
            st.theta,
            &d,
            self.field_of(&d),
            out,
        );
    }

    fn save(&self, w: &mut Writer) {
        self.save_integration(w);
        self.inputs.save(w);
        w.f64(self.speed.omega_ref);
        let l = &self.ledger;
        w.f64s(&[l.hydraulic, l.electrical, l.deformation, l.dissipated, l.field]);
        self.path.save(w);
        self.phase.save(w);
        w.f64s(&[self.start_field(), self.field_base, self.pull.0, self.pull.1]);
    }

    fn load(&mut self, r: &mut Reader) -> Result<(), SimError> {
        let mut int = self.int.clone();
        // the reduced rim's state is in its reduced coordinates
        int.load(r, self.state_dofs(), self.m())?;
        let inputs = Inputs::load(r)?;
        let omega_ref = r.f64()?;
        let l = r.f64s()?;
        let path = InputPath::load(r)?;
        let mut phase = self.phase;
        phase.load(r)?;
        let e = r.f64s()?;
        let bad = || SimError::State(crate::bytes::BytesError::Length);
        if l.len() != 5
            || e.len() != 4
            || !e.iter().chain(&l).all(|x| x.is_finite())
            || omega_ref.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
        {
            return Err(bad());
        }
        self.speed = SpeedModel::new(&self.model, e[1], omega_ref).map_err(|er| sim_err(int.state.t, er))?;
        self.field_base = e[1];
        self.lu = None;
        self.periodic = None;
        self.int = int;
        self.inputs = inputs;
        self.path = path;
        self.phase = phase;
        if let Some(el) = self.elec.as_mut() {
            el.machine.efd0 = e[0];
        }
        self.ledger = Ledger {
            hydraulic: l[0],
            electrical: l[1],
            deformation: l[2],
            dissipated: l[3],
            field: l[4],
        };
        if let Some(red) = self.reduction.as_mut() {
            red.active = true;
        }
        self.powers = self.powers_now().0;
        self.pull = (e[2], e[3]);
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn MachineSim> {
        Box::new(self.clone())
    }

    fn check_state(&mut self) -> Result<(), String> {
        self.admissible_state()
    }

    fn laws_fingerprint(&self) -> u64 {
        super::bearings_fingerprint(self.nonlinear.iter().flat_map(|n| n.bearings.iter().map(|b| &**b)))
    }

    fn stepper_stats(&self) -> Option<crate::solver::stepper::Stats> {
        Some(RimSim::stepper_stats(self))
    }

    fn equations(&mut self) -> &mut dyn super::equations::Equations {
        self
    }
}

impl super::equations::Equations for RimSim {
    fn set_newton_stop(&mut self, stop: crate::solver::stepper::NewtonStop) {
        self.int.stepper.stop = stop;
    }
    /// The physical state (of the reduced rim reconstructed, T z).
    fn state_now(&self) -> Cow<'_, State> {
        self.physical_state()
    }

    /// The analyses give a physical state: the reduced rim projects it (z = Pq) and makes it
    /// consistent with its reduced equations.
    fn replace_state(&mut self, s: State) -> Result<(), SimError> {
        if self.reduction.is_some() {
            let (n, m) = (self.model.ndof(), self.m());
            if s.x.q.len() != n || s.x.v.len() != n || s.x.a.len() != n || s.y.len() != m {
                return Err(SimError::State(crate::bytes::BytesError::Length));
            }
            let t = s.t;
            self.set_physical_state(s);
            self.int.stepper.invalidate();
            self.make_consistent()
                .map_err(|reason| SimError::Discard { time: t, reason })?;
        } else {
            super::equations::replace_integrated(self, s)?;
        }
        self.reset_powers();
        Ok(())
    }

    fn inputs_now(&self) -> Inputs {
        self.inputs
    }

    /// Hub (ξ, η) on the hub axes, the lead ψ, and per ring node (u, v, ψ) relative to the
    /// hub: displacements nonlinear on the scale of the air gap (and of the bearing clearance
    /// on the hub with tilting pads), the lead over one pole pitch.
    fn unknowns(&self) -> super::equations::Unknowns {
        use super::equations::Unknown;
        let p = &self.model.p;
        let mut gap = p.air_gap();
        if let Some(nl) = self.active_nonlinear() {
            let omega = self.reference_speed().max(1.0);
            for b in &nl.bearings {
                let eps = b.evaluate([1e-9, 0.0], [0.0, 0.0], omega).eps;
                if eps.is_finite() && eps > 0.0 {
                    gap = gap.min(1e-9 / eps);
                }
            }
        }
        let u = |name: String, unit: &'static str, scale: f64| Unknown { name, unit, scale };
        let mut dofs = vec![
            u("hub.xi".into(), "m", gap),
            u("hub.eta".into(), "m", gap),
            u("rotor.lead".into(), "rad", 2.0 / p.pole_count as f64),
        ];
        for i in 0..self.model.nr {
            dofs.push(u(format!("rim[{i}].u"), "m", p.air_gap()));
            dofs.push(u(format!("rim[{i}].v"), "m", p.air_gap()));
            dofs.push(u(format!("rim[{i}].psi"), "rad", p.air_gap() / p.rim_depth));
        }
        super::equations::Unknowns {
            dofs,
            states: super::equations::electrical_states(self.elec.is_some()),
        }
    }

    fn layout(&self) -> super::equations::Layout<'_> {
        super::equations::Layout::Rim { model: &self.model }
    }

    /// The reduced rim's basis (`rim.reduction = modal`): which ring modes and static
    /// corrections the time-domain model keeps (the analyses linearise the full equations).
    fn reduction(&self) -> Option<super::equations::Reduction> {
        self.reduction_basis().map(|b| super::equations::Reduction {
            description: b.describe(),
            kept: b.v.ncols(),
        })
    }

    fn bearing_clearances(&self) -> [f64; 2] {
        match self.active_nonlinear() {
            Some(nl) if nl.bearings.len() == 2 => {
                let w = self.reference_speed();
                [0, 1].map(|i| super::equations::clearance_of(nl.bearings[i].as_ref(), w))
            }
            _ => [0.0; 2],
        }
    }

    fn speed_source(&self) -> super::equations::SpeedSource {
        super::equations::SpeedSource::Grid {
            poles: self.model.p.pole_count as u32,
        }
    }
}

/// The flexible-rim machine of a machine file: parameters, shapes (`[shapes]`), and with
/// `bearing.model = 1` the tilting-pad bearings on the hub, whose centre linearisation at the
/// reference speed becomes the linear bearing of the matrices (the film's remainder is the
/// state force of `sim::rim_nonlinear`).
pub fn build_rim(
    machine: &crate::machine::Machine,
    values: &crate::params::ParamValues,
    settings: SolverSettings,
) -> Result<RimSim, SimError> {
    build_rim_in(
        machine,
        values,
        settings,
        &mut crate::bearing::map_cache::MapContext::none(),
    )
}

/// [`build_rim`] with the bearing maps shared in the process or read from `ctx.dir`.
pub fn build_rim_in(
    machine: &crate::machine::Machine,
    values: &crate::params::ParamValues,
    settings: SolverSettings,
    ctx: &mut crate::bearing::map_cache::MapContext,
) -> Result<RimSim, SimError> {
    let mut p = RimParams::from_values(values)?.with_shapes(&machine.shapes);
    let elec = ElectricalSide::from_values(values, p.pole_count)?;
    if elec.is_some() {
        // the salient-pole model replaces the paper_b tangential law (its parameters ignored)
        p.mag_k_tangential = 0.0;
        p.mag_c_tangential = 0.0;
    }
    let phase = GridPhase::from_values(values, p.pole_count as f64)?;
    let omega_ref = p.speed(Inputs::default().f_grid);
    let bearings = if p.tilting_pad {
        let b = super::rim_nonlinear::build_bearings_in(values, machine, omega_ref, ctx)?;
        let (k, c) = super::rim_nonlinear::centre_linearisation(&b, omega_ref);
        p.bearing_k = k;
        p.bearing_c = c;
        b
    } else {
        Vec::new()
    };
    use crate::mechanics::rim::spec::{MODES, REDUCTION};
    let modes = match values.get_int(&REDUCTION)? {
        1 => Some(values.get_int(&MODES)? as usize),
        _ => None,
    };
    RimSim::new(p, settings)?
        .with_nonlinear(RimNonlinear::new(bearings))
        .with_electrical(elec, phase)
        .with_reduction(modes)
}

/// Outputs of the flexible-rim machine for the hub-frame state (q, q̇) at hub angle Θ, with
/// the drive `d` (its tangential forces) and the field of the radial pull relative to
/// `magnetic.flux_density`.
fn rim_outputs(sim: &RimSim, u: &DVector<f64>, v: &DVector<f64>, angle: f64, d: &Drive, field: f64) -> Outputs {
    let (model, speed, poles) = (&sim.model, &sim.speed, &sim.work.poles[..]);
    let p = &model.p;
    let omega = d.omega_s + v[SLOT];
    let (c, s) = (angle.cos(), angle.sin());
    let rot = |a: f64, b: f64| (c * a - s * b, s * a + c * b);
    let (xb, yb) = rot(u[dof::XI], u[dof::ETA]);
    // stator-frame hub velocity R(Θ)(ḣ + Ω S h)
    let (vx, vy) = rot(v[dof::XI] - omega * u[dof::ETA], v[dof::ETA] + omega * u[dof::XI]);
    let tangential = speed.tangential_forces(u, v, d);
    // one pass over the poles: the pull's resultant and the smallest gap (pole directions
    // from the table computed once per machine: ê_r = (cos θ_j, sin θ_j), ê_t = (−sin, cos))
    let (mut fx, mut fy) = (0.0, 0.0);
    let (mut gmin, mut amin) = (f64::INFINITY, 0.0);
    let e = magnetic::rotating_eccentricity(p, angle);
    for j in 0..p.pole_count {
        let (gap, at) = magnetic::pole_gap(p, poles, j, e, u.as_slice(), angle);
        let er = poles[j].er;
        let et = [-er[1], er[0]];
        let fr = magnetic::radial_force(p, gap, field);
        fx += fr * er[0] + tangential[j] * et[0];
        fy += fr * er[1] + tangential[j] * et[1];
        if gap < gmin {
            (gmin, amin) = (gap, at);
        }
    }
    let (ux, uy) = rot(fx, fy);
    let nr = model.nr;
    let radial = (0..nr).map(|i| u[dof::u(i)]);
    let expansion = radial.clone().sum::<f64>() / nr as f64;
    let ov = radial
        .enumerate()
        .map(|(i, r)| Complex64::from_polar(r, -2.0 * 2.0 * std::f64::consts::PI * i as f64 / nr as f64))
        .sum::<Complex64>();
    let probe = p.pole_node(p.probe_pole);
    let lead = wrap_lead(u[SLOT], p.pole_count as f64 / 2.0);
    let t_el = -p.pole_face_radius * tangential.iter().sum::<f64>();
    Outputs {
        shaft_x: xb + p.eccentricity[0],
        shaft_y: yb + p.eccentricity[1],
        shaft_theta_x: 0.0,
        shaft_theta_y: 0.0,
        speed: omega,
        angle,
        load_angle: speed.load_angle(u),
        bearing_fx: -p.bearing_k * xb - p.bearing_c * vx,
        bearing_fy: -p.bearing_k * yb - p.bearing_c * vy,
        ump_fx: ux,
        ump_fy: uy,
        airgap_min: gmin,
        airgap_min_angle: amin,
        rim_expansion: expansion,
        rim_ovality: 2.0 * ov.norm() / nr as f64,
        pole_dr: u[dof::u(probe)],
        // relative to the stator field: hub-relative v plus the hub's lead R ψ (one pole pitch)
        pole_dalpha: u[dof::v(probe)] + p.rim_radius * lead,
        t_el,
        p_el: t_el * omega,
        // one lumped bearing: the per-bearing outputs stay 0 (bearing.Fx/Fy hold its reaction)
        ..Outputs::default()
    }
}
