//! Time-domain simulation of a machine: its equations, start and outputs, advanced by the one
//! time stepper of [`crate::solver::stepper`].
//!
//! A [`MachineSim`] advances one machine by a communication step with zero-order-hold
//! inputs. Each simulation keeps only its physics — the residual and tangent of its equations
//! ([`Dynamics`]), the checks of a completed sub-step, the start, the outputs — and an
//! [`Integration`] (the stepper and the state) that [`Integrated::advance`] hands to the
//! stepper; the stepper does the generalized-α sub-steps, the Newton iteration and its
//! refactorisation policy, the sub-step bound and the Discard with the last good time. It
//! knows nothing about FMI: the FMU adapter (`crate::fmu`) and the CLI drive it the same way.
//!
//! To add a machine: implement [`Dynamics`] (residual at the intermediate point, tangent
//! factorisation and solve in its own structure, admissibility), [`Integrated`] (where its
//! [`Integration`] is, its largest sub-step) and [`MachineSim`] (start, inputs, outputs,
//! save/load through [`Integration::save`]).

pub mod arrays;
pub mod electrical;
pub mod equations;
pub mod outputs;
pub mod rig;
pub mod rigid;
pub mod rigid_tp;
pub mod rim;
pub mod rim_nonlinear;

pub use arrays::{ArrayId, ArrayOutput, ARRAY_OUTPUTS};
pub use electrical::InputRates;
pub use outputs::{Outputs, OUTPUTS};

use crate::bearing::map_cache::MapContext;
use crate::bytes::{BytesError, Reader, Writer};
use crate::machine::{Machine, ModelKind};
use crate::params::{ParamError, ParamSpec, ParamValues};
use crate::solver::stepper::{Dynamics, Refactorisation, State, Stepper};

/// Inputs at a communication point (held over the step unless rates are given,
/// [`InputRates`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Grid frequency [Hz].
    pub f_grid: f64,
    /// Relative field excitation [1]: `paper_b`, magnetic forces scale with its square;
    /// `salient_pole`, the field voltage is excitation · E_fd,0 (1 = the start's field).
    pub excitation: f64,
    /// Turbine (hydraulic) torque on the hub [N m], driving the rotor when positive.
    pub t_hyd: f64,
    /// Generator breaker: closed (true) connects the stator to the grid, so that the stator
    /// field turns at 4π f_grid / n and the tangential magnetic forces act; open: no
    /// electrical torque (the excitation's radial pull stays).
    pub breaker: bool,
    /// Grid voltage magnitude [pu] behind `electrical.x_grid` (`salient_pole`).
    pub v_grid: f64,
    /// Grid voltage angle [rad el.] in the frame turning at `electrical.rated_frequency`
    /// (used with `grid.use_angle`, `sim::electrical`).
    pub grid_angle: f64,
}

impl Inputs {
    /// The defaults (50 Hz, excitation 1, no torque, breaker closed, 1 pu, angle 0).
    pub const DEFAULT: Inputs = Inputs {
        f_grid: 50.0,
        excitation: 1.0,
        t_hyd: 0.0,
        breaker: true,
        v_grid: 1.0,
        grid_angle: 0.0,
    };

    /// Write the inputs (part of a simulation's serialized state).
    pub fn save(&self, w: &mut Writer) {
        w.f64(self.f_grid);
        w.f64(self.excitation);
        w.f64(self.t_hyd);
        w.bool(self.breaker);
        w.f64(self.v_grid);
        w.f64(self.grid_angle);
    }

    /// Read what [`Inputs::save`] wrote; refuses non-finite values and a negative grid
    /// frequency or excitation.
    pub fn load(r: &mut Reader) -> Result<Inputs, BytesError> {
        let i = Inputs {
            f_grid: r.f64()?,
            excitation: r.f64()?,
            t_hyd: r.f64()?,
            breaker: r.bool()?,
            v_grid: r.f64()?,
            grid_angle: r.f64()?,
        };
        if ![i.f_grid, i.excitation, i.t_hyd, i.v_grid, i.grid_angle]
            .iter()
            .all(|x| x.is_finite())
            || i.f_grid < 0.0
            || i.excitation < 0.0
            || i.v_grid < 0.0
        {
            return Err(BytesError::Length);
        }
        Ok(i)
    }
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs::DEFAULT
    }
}

/// Solver and start-up settings (common to all machines; declared in [`crate::specs`]).
pub mod spec {
    pub use crate::specs::{EXTRAPOLATE_INPUTS, INIT_SPEED, MAX_STEP, RHO_INF, STEADY_START};
    pub const ALL: &[crate::params::ParamSpec] = crate::specs::SOLVER;
}

/// Solver settings resolved from the parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverSettings {
    pub max_step: f64,
    pub rho_inf: f64,
    pub steady_start: bool,
    /// Initial speed with the breaker open [rad/s].
    pub init_speed: f64,
}

impl SolverSettings {
    pub fn from_values(v: &ParamValues) -> Result<Self, ParamError> {
        Ok(SolverSettings {
            max_step: v.get(&spec::MAX_STEP)?,
            rho_inf: v.get(&spec::RHO_INF)?,
            steady_start: v.get_bool(&spec::STEADY_START)?,
            init_speed: v.get(&spec::INIT_SPEED)?,
        })
    }
}

/// The stepper of a machine simulation and the state it advances.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Integration {
    pub stepper: Stepper,
    pub state: State,
}

impl Integration {
    pub fn new(settings: &SolverSettings, policy: Refactorisation, state: State) -> Self {
        Integration {
            stepper: Stepper::new(settings.rho_inf, policy),
            state,
        }
    }

    /// Write the state and the stepper's (part of a simulation's serialized state).
    pub fn save(&self, w: &mut Writer) {
        self.state.save(w);
        self.stepper.save(w);
    }

    /// Read what [`Integration::save`] wrote for `n` second-order DOFs and `m` first-order
    /// states.
    pub fn load(&mut self, r: &mut Reader, n: usize, m: usize) -> Result<(), BytesError> {
        let state = State::load(r, n, m)?;
        let mut stepper = self.stepper.clone();
        stepper.load(r)?;
        *self = Integration { stepper, state };
        Ok(())
    }
}

/// A machine simulation whose equations ([`Dynamics`]) the one stepper advances: the
/// simulation keeps its [`Integration`] apart, so that the stepper can borrow the equations
/// while it advances the state.
pub trait Integrated: Dynamics + Sized {
    fn integration(&mut self) -> &mut Integration;

    /// [`Dynamics::admissible`] of the current state ([`MachineSim::check_state`] of every
    /// integrated machine: a restored state is refused when the model is not valid there).
    fn admissible_now(&mut self) -> Result<(), String> {
        let s = self.integration().state.clone();
        self.admissible(&s)
    }
    /// Largest sub-step [s].
    fn max_substep(&self) -> f64;

    /// Advance by `h`; on failure the state is at the last completed sub-step (Discard with
    /// its time).
    fn advance(&mut self, h: f64) -> Result<(), SimError> {
        let max = self.max_substep();
        let mut int = std::mem::take(self.integration());
        let r = int.stepper.advance(self, &mut int.state, h, max);
        *self.integration() = int;
        r.map_err(|f| SimError::Discard {
            time: f.time,
            reason: f.reason,
        })
    }

    /// Refuse a step of `h` whose sub-step count exceeds the bound, before anything changes.
    fn check_step(&self, h: f64) -> Result<(), SimError> {
        crate::solver::stepper::substeps(h, self.max_substep())
            .map(|_| ())
            .map_err(SimError::Input)
    }

    /// Make the rates consistent with the state ([`Stepper::consistent_rates`]).
    fn make_consistent(&mut self) -> Result<(), String> {
        let mut int = std::mem::take(self.integration());
        let r = int.stepper.consistent_rates(self, &mut int.state);
        *self.integration() = int;
        r
    }
}

/// Why a simulation call failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError {
    /// The step could not be completed; the state is consistent at `time`.
    #[error("{reason} (state kept at t = {time} s)")]
    Discard { time: f64, reason: String },
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error("invalid input: {0}")]
    Input(String),
    #[error("corrupted state: {0}")]
    State(#[from] BytesError),
}

/// A message the simulation wants the host to see (forwarded to the FMI logger).
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    pub warning: bool,
    pub text: String,
}

/// One machine in the time domain.
pub trait MachineSim: Send {
    fn kind(&self) -> ModelKind;
    /// Set the initial state at `t0` for the given inputs (steady periodic state when the
    /// settings ask for it and one exists). Returns notices (e.g. why no steady state).
    fn initialize(&mut self, t0: f64, inputs: &Inputs) -> Result<Vec<Notice>, SimError>;
    /// Advance by `h` > 0 with inputs held constant.
    fn step(&mut self, h: f64, inputs: &Inputs) -> Result<(), SimError> {
        self.step_with_rates(h, inputs, &InputRates::ZERO)
    }
    /// Advance by `h` > 0 with the inputs u(t) = u_k + u̇ (t − t_k) over the step (`rates`);
    /// a model that cannot follow rates holds the inputs.
    fn step_with_rates(&mut self, h: f64, inputs: &Inputs, rates: &InputRates) -> Result<(), SimError>;
    fn time(&self) -> f64;
    fn outputs(&self) -> Outputs;
    /// Dynamic state only (parameters are rebuilt by the owner).
    fn save(&self, w: &mut Writer);
    fn load(&mut self, r: &mut Reader) -> Result<(), SimError>;
    fn clone_box(&self) -> Box<dyn MachineSim>;
    /// Fingerprint ([`crate::bytes::Fingerprint`]) of the data-defined laws the simulation
    /// was built with (the bearing coefficient curves of the pad solver's maps or of the
    /// user's tables); a serialized FMU state carries it so that a state restored with other
    /// laws is refused. 0: none (all laws follow from the parameters by code alone).
    fn laws_fingerprint(&self) -> u64 {
        0
    }
    /// Is the current state one the model is valid for ([`Dynamics::admissible`]: the air
    /// gap open, the journal inside its bearing map)? Checked on a restored state.
    fn check_state(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// Per-pole / per-pad array `which` ([`arrays`]) at the current time into `out`; left
    /// empty by models that do not compute it.
    fn array_output(&self, which: ArrayId, out: &mut Vec<f64>) {
        let _ = which;
        out.clear();
    }
    /// The equations the stepper integrates and the state, for the analyses of the
    /// linearised equations ([`equations`], `crate::analysis::linear`).
    fn equations(&mut self) -> &mut dyn equations::Equations;
    /// The field voltage E_fd,0 [pu] of the start (`init.E_fd`; 0 without the salient-pole
    /// model).
    fn start_field(&self) -> f64 {
        0.0
    }
    /// The stepper's work counters (sub-steps, Newton iterations, factorisations since the
    /// start), for benchmarks and profiles; `None` for a simulation without them.
    fn stepper_stats(&self) -> Option<crate::solver::stepper::Stats> {
        None
    }
}

/// [`MachineSim::laws_fingerprint`] of a list of bearing laws.
pub fn bearings_fingerprint<'a>(laws: impl IntoIterator<Item = &'a dyn crate::bearing::force::JournalForce>) -> u64 {
    let mut h = crate::bytes::Fingerprint::default();
    for l in laws {
        l.fingerprint(&mut h);
    }
    h.finish()
}

/// Parameters that apply to every machine (solver settings).
pub fn common_specs() -> &'static [ParamSpec] {
    spec::ALL
}

/// Build the simulation of `machine` with the effective parameter `values` (machine values
/// overridden by the user's); tilting-pad maps are shared in the process, else computed.
pub fn build(machine: &Machine, values: &ParamValues) -> Result<Box<dyn MachineSim>, SimError> {
    build_in(machine, values, &mut MapContext::none())
}

/// [`build`] with the tilting-pad coefficient maps read from `ctx.dir` when precomputed there
/// (the FMU's `resources/bearing-maps`), their provenance and progress sent to `ctx.log`.
pub fn build_in(
    machine: &Machine,
    values: &ParamValues,
    ctx: &mut MapContext,
) -> Result<Box<dyn MachineSim>, SimError> {
    let settings = SolverSettings::from_values(values)?;
    machine.validate(values)?;
    match machine.model {
        ModelKind::Rigid4Dof if values.get_int(&crate::mechanics::rigid4dof::spec::BEARING_MODEL)? == 1 => {
            let sim = rigid_tp::RigidTiltingPadSim::from_values_in(values, machine, settings, ctx)?;
            let mag =
                crate::mechanics::rigid4dof::magnetic::RigidMagnetics::from_values(values, &sim.p, &machine.shapes)?;
            Ok(Box::new(sim.with_magnetics(mag)))
        }
        ModelKind::Rigid4Dof => {
            let p = crate::mechanics::rigid4dof::Rigid4DofParams::from_values(values)?;
            let mag = crate::mechanics::rigid4dof::magnetic::RigidMagnetics::from_values(values, &p, &machine.shapes)?;
            let poles = p.pole_count as usize;
            let elec = electrical::ElectricalSide::from_values(values, poles)?;
            let phase = electrical::GridPhase::from_values(values, poles as f64)?;
            Ok(Box::new(
                rigid::RigidSim::new(p, settings)
                    .with_magnetics(mag)
                    .with_electrical(elec, phase),
            ))
        }
        ModelKind::TiltingPadRig => Ok(Box::new(rig::RigSim::from_values_in(values, machine, settings, ctx)?)),
        ModelKind::FlexibleRim => Ok(Box::new(rim::build_rim_in(machine, values, settings, ctx)?)),
    }
}
