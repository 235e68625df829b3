//! The one time stepper of every machine: generalized-α for the second-order DOFs [CH93] and
//! for first-order states [JWH00], one Newton iteration (one convergence test, one
//! refactorisation policy), sub-step splitting with a bound, admissibility checks after each
//! sub-step and Discard with the last good time.
//!
//! # The system
//! A machine ([`Dynamics`]) has second-order DOFs q (rates v, accelerations a) and first-order
//! states y (rates ẏ), and a residual R(t, Θ, q, v, a, y, ẏ) = 0: its equations of motion
//! (rows of q) and its first-order equations (rows of y). Θ is the rotor angle: the stepper
//! integrates Θ̇ = ω_ref + ψ̇, ω_ref the machine's reference speed (the stator field's, or an
//! imposed speed) and ψ the DOF in the machine's rotor slot (none: Θ̇ = ω_ref).
//!
//! # The scheme
//! From the spectral radius at infinity ρ∞ ∈ [0, 1] ([`GenAlpha`], [CH93]):
//! α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ − α_m + α_f, β = ¼(1 − α_m + α_f)²;
//! q₁ = q₀ + h v₀ + h²[(½ − β) a₀ + β a₁], v₁ = v₀ + h[(1 − γ) a₀ + γ a₁].
//! First-order states [JWH00]: α_m′ = ½(3 − ρ∞)/(1 + ρ∞), α_f′ = 1/(1 + ρ∞),
//! γ′ = ½ + α_m′ − α_f′; y₁ = y₀ + h[(1 − γ′) ẏ₀ + γ′ ẏ₁] (their weights are on the new value:
//! y_{α_f′} = y₀ + α_f′(y₁ − y₀)). The residual is evaluated at one intermediate point,
//!
//! t_f = t₀ + (1 − α_f)h, q_f = (1 − α_f)q₁ + α_f q₀, v_f likewise, a_m = (1 − α_m)a₁ + α_m a₀,
//! y_f = y₀ + α_f′(y₁ − y₀), ẏ_m = ẏ₀ + α_m′(ẏ₁ − ẏ₀), Θ_f = Θ₀ + (1 − α_f)ω_ref h + ψ_f − ψ₀,
//!
//! which is one time for both families because 1 − α_f = 1/(1 + ρ∞) = α_f′: a machine that
//! couples first-order states (e.g. the flux linkages of an electrical machine) to its rotor
//! solves them in the same Newton iteration. Both parts are second-order accurate and
//! unconditionally stable for linear systems, with the high-frequency (stiff) components
//! damped to the amplification ρ∞; at ρ∞ = 1 the second-order part conserves the energy of a
//! linear undamped system exactly and the first-order part is the trapezoidal rule
//! (tests: `tests/stepper.rs`, against exact solutions).
//!
//! # Newton
//! The unknowns are x = (a₁, ẏ₁), started from (a₀, ẏ₀). The tangent ∂R/∂x is
//! c_a ∂R/∂a + c_v ∂R/∂v + c_q ∂R/∂q on the columns of a₁ and c_ẏ ∂R/∂ẏ + c_y ∂R/∂y on those
//! of ẏ₁ ([`Coefficients`]: c_a = 1 − α_m, c_v = (1 − α_f)γh, c_q = (1 − α_f)βh²,
//! c_ẏ = α_m′, c_y = α_f′γ′h; the rotor slot also moves Θ_f by c_q per unit of its
//! acceleration). Each machine assembles and factorises it in its own structure (dense LU,
//! bordered banded …); the stepper decides when ([`Refactorisation`]) and iterates
//! x ← x − J⁻¹R(x) until the one convergence test passes, within
//! [`limits::NEWTON_MAX_ITERATIONS`].
//!
//! # The convergence test
//! Corrections are measured in the norm of the tolerance: ‖dx‖ = max over the groups of
//! unknowns g (structure, rotor slot, first-order states, whose scales differ by orders) of
//! max|dx_g| / (RTOL·max|x_g| + ATOL), with [`limits::NEWTON_RTOL`] and
//! [`limits::NEWTON_ATOL`]. Iteration k is accepted when its correction is within the
//! tolerance, ‖dx_k‖ ≤ 1 ([`converged`]), or — from the second iteration on — when the error
//! it leaves, predicted from the observed contraction, is [HW96, §IV.8]:
//!
//! θ_k = ‖dx_k‖/‖dx_{k−1}‖ < 1,  η_k = θ_k/(1 − θ_k),  η_k‖dx_k‖ ≤ 1 ([`predicted_converged`]).
//!
//! If the corrections contract by θ_k from here on, the error of x_k is at most
//! Σ_{j>k}‖dx_j‖ ≤ η_k‖dx_k‖: the second clause bounds the error of the accepted unknowns by
//! the tolerance, as the first one does while θ_k ≤ ½ (η_k ≤ 1) — that one only confirms it
//! by one more iteration. A fresh tangent converges quadratically, so that θ_k overestimates
//! the next contraction and the estimate errs on the safe side. A correction
//! that does not contract (θ_k ≥ 1) leaves the first test, the stagnation clause
//! ([`limits::NEWTON_STAGNATION`]) and the refactorisation policy as they were. The first
//! iteration has no contraction of its own: it is accepted by the first test only (HW96 carry
//! a θ over from the previous step; measured here, a carried rate is not safe: a sub-step
//! accepted on it measures none, so the rate ages, and one taken on a fresh tangent
//! understates the contraction of a kept one by orders).
//!
//! The second clause makes the number of iterations, and so the error left within the
//! tolerance, jump between neighbouring trajectories. An analysis that differentiates
//! trajectories with respect to their start by finite differences (the Floquet monodromy,
//! `analysis::floquet`) needs them smooth far below the tolerance, and takes the first clause
//! alone ([`NewtonStop::Correction`]; [`Stepper::stop`]): its one confirming iteration of a
//! quadratically converging Newton leaves an error of the order of the tolerance squared.
//!
//! # Sub-steps and admissibility
//! A communication step h is split into n = ⌈h/h_max⌉ equal sub-steps, refused before any
//! work when n exceeds [`limits::MAX_SUBSTEPS_PER_STEP`]. After each sub-step the machine
//! checks that the new state is one its model is valid for ([`Dynamics::admissible`]: the
//! air gap open, the journal inside a bearing map …). Any failure leaves the state at the last
//! completed sub-step and reports its time ([`Failure`]), which the FMU returns as Discard with
//! that last successful time.

use super::genalpha::{GenAlpha, Kinematics};
use crate::bytes::{BytesError, Reader, Writer};
use crate::limits;
use nalgebra::DVector;

/// First-order generalized-α coefficients [JWH00], weights on the new value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FirstOrderAlpha {
    /// α_m′ = ½(3 − ρ∞)/(1 + ρ∞): ẏ_m = ẏ₀ + α_m′(ẏ₁ − ẏ₀).
    pub alpha_m: f64,
    /// α_f′ = 1/(1 + ρ∞): y_f = y₀ + α_f′(y₁ − y₀).
    pub alpha_f: f64,
    /// γ′ = ½ + α_m′ − α_f′: y₁ = y₀ + h[(1 − γ′)ẏ₀ + γ′ẏ₁].
    pub gamma: f64,
}

impl FirstOrderAlpha {
    pub fn new(rho_inf: f64) -> Self {
        let r = rho_inf.clamp(0.0, 1.0);
        let alpha_m = 0.5 * (3.0 - r) / (1.0 + r);
        let alpha_f = 1.0 / (1.0 + r);
        FirstOrderAlpha {
            alpha_m,
            alpha_f,
            gamma: 0.5 + alpha_m - alpha_f,
        }
    }
}

/// The integration scheme: both families from one ρ∞.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scheme {
    pub second: GenAlpha,
    pub first: FirstOrderAlpha,
}

impl Default for Scheme {
    /// ρ∞ = 0.9, the default of `solver.rho_inf`.
    fn default() -> Self {
        Scheme::new(0.9)
    }
}

impl Scheme {
    pub fn new(rho_inf: f64) -> Self {
        Scheme {
            second: GenAlpha::new(rho_inf),
            first: FirstOrderAlpha::new(rho_inf),
        }
    }

    /// Derivatives of the intermediate point with respect to the unknowns for a sub-step h.
    pub fn coefficients(&self, h: f64) -> Coefficients {
        let (g, f) = (self.second, self.first);
        Coefficients {
            a: 1.0 - g.alpha_m,
            v: (1.0 - g.alpha_f) * g.gamma * h,
            q: (1.0 - g.alpha_f) * g.beta * h * h,
            yd: f.alpha_m,
            y: f.alpha_f * f.gamma * h,
        }
    }
}

/// Derivatives of the intermediate point with respect to the unknowns (a₁, ẏ₁): the tangent
/// is `a` ∂R/∂a + `v` ∂R/∂v + `q` ∂R/∂q on the columns of a₁ and `yd` ∂R/∂ẏ + `y` ∂R/∂y on
/// those of ẏ₁. With (a, v, q, yd, y) = (1, 0, 0, 1, 0) it is the matrix of the consistent
/// start ([`Stepper::consistent_rates`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    pub a: f64,
    pub v: f64,
    pub q: f64,
    pub yd: f64,
    pub y: f64,
}

/// State of a machine in time.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct State {
    pub t: f64,
    /// Rotor angle Θ [rad], unwrapped.
    pub theta: f64,
    /// Second-order DOFs q, v, a.
    pub x: Kinematics,
    /// First-order states y and their rates ẏ.
    pub y: DVector<f64>,
    pub yd: DVector<f64>,
}

impl State {
    /// At rest at t = 0, Θ = 0, with `n` second-order DOFs and `m` first-order states.
    pub fn zeros(n: usize, m: usize) -> Self {
        State {
            t: 0.0,
            theta: 0.0,
            x: Kinematics {
                q: DVector::zeros(n),
                v: DVector::zeros(n),
                a: DVector::zeros(n),
            },
            y: DVector::zeros(m),
            yd: DVector::zeros(m),
        }
    }

    /// Exchange the contents of `self` and `o` field by field (the vectors' buffers, not
    /// their elements: no allocation, no copy of the values).
    fn swap(&mut self, o: &mut State) {
        std::mem::swap(&mut self.t, &mut o.t);
        std::mem::swap(&mut self.theta, &mut o.theta);
        std::mem::swap(&mut self.x.q, &mut o.x.q);
        std::mem::swap(&mut self.x.v, &mut o.x.v);
        std::mem::swap(&mut self.x.a, &mut o.x.a);
        std::mem::swap(&mut self.y, &mut o.y);
        std::mem::swap(&mut self.yd, &mut o.yd);
    }

    /// Write t, Θ, q, v, a, y, ẏ (fixed-endian; part of a simulation's serialized state).
    pub fn save(&self, w: &mut Writer) {
        w.f64(self.t);
        w.f64(self.theta);
        self.x.save(w);
        w.f64s(self.y.as_slice());
        w.f64s(self.yd.as_slice());
    }

    /// Read what [`State::save`] wrote, refusing other sizes than (n, m) and non-finite values.
    pub fn load(r: &mut Reader, n: usize, m: usize) -> Result<State, BytesError> {
        let t = r.f64()?;
        let theta = r.f64()?;
        let x = Kinematics::load(r, n)?;
        let (y, yd) = (r.f64s()?, r.f64s()?);
        if y.len() != m || yd.len() != m {
            return Err(BytesError::Length);
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if ![t, theta].iter().all(|x| x.is_finite())
            || !finite(x.q.as_slice())
            || !finite(x.v.as_slice())
            || !finite(x.a.as_slice())
            || !finite(&y)
            || !finite(&yd)
        {
            return Err(BytesError::Length);
        }
        Ok(State {
            t,
            theta,
            x,
            y: DVector::from_vec(y),
            yd: DVector::from_vec(yd),
        })
    }
}

/// The point at which the residual is evaluated (a sub-step's intermediate point, or the
/// state itself for the consistent start).
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    pub t: f64,
    pub theta: f64,
    /// The machine's reference speed ω_ref over the sub-step ([`Dynamics::reference_speed`]):
    /// a machine whose equations depend on it takes it from here, so that a tangent is a
    /// function of its point alone (and can be refactorised exactly after a restore).
    pub omega_ref: f64,
    /// The machine's inputs at the point's time ([`Dynamics::inputs_at`]: e.g. the turbine
    /// torque, field and grid voltage along the communication step's input path), so that the
    /// residual and the tangent are functions of the point alone: a tangent kept across
    /// communication steps ([`Reuse::AcrossSteps`]) is refactorised after a restore under the
    /// inputs it was taken at, not under those of the step that follows the restore.
    pub u: PointInputs,
    pub q: DVector<f64>,
    pub v: DVector<f64>,
    pub a: DVector<f64>,
    pub y: DVector<f64>,
    pub yd: DVector<f64>,
}

/// Capacity of [`Point::u`]: the inputs a machine's equations take at a point.
pub const POINT_INPUTS: usize = 8;

/// The inputs of a machine at a point ([`Point::u`]), in the machine's own order.
pub type PointInputs = [f64; POINT_INPUTS];

impl Point {
    /// A point of `n` second-order DOFs and `m` first-order states, all zero.
    pub fn zeros(n: usize, m: usize) -> Self {
        Point {
            t: 0.0,
            theta: 0.0,
            omega_ref: 0.0,
            u: [0.0; POINT_INPUTS],
            q: DVector::zeros(n),
            v: DVector::zeros(n),
            a: DVector::zeros(n),
            y: DVector::zeros(m),
            yd: DVector::zeros(m),
        }
    }

    /// The point of the state `s` at rotor angle `theta` for `sys`: its reference speed and
    /// its inputs at `s.t` (the point of an analysis of the equations, or of the consistent
    /// start with the rates of `s`).
    pub fn of_state(sys: &dyn Dynamics, s: &State, theta: f64) -> Self {
        Point {
            t: s.t,
            theta,
            omega_ref: sys.reference_speed(),
            u: sys.inputs_at(s.t),
            q: s.x.q.clone(),
            v: s.x.v.clone(),
            a: s.x.a.clone(),
            y: s.y.clone(),
            yd: s.yd.clone(),
        }
    }

    /// Copy `o` into `self` (of the same sizes) without allocating.
    pub fn assign(&mut self, o: &Point) {
        self.t = o.t;
        self.theta = o.theta;
        self.omega_ref = o.omega_ref;
        self.u = o.u;
        self.q.copy_from(&o.q);
        self.v.copy_from(&o.v);
        self.a.copy_from(&o.a);
        self.y.copy_from(&o.y);
        self.yd.copy_from(&o.yd);
    }

    fn save(&self, w: &mut Writer) {
        w.f64(self.t);
        w.f64(self.theta);
        w.f64(self.omega_ref);
        w.f64s(&self.u);
        for v in [&self.q, &self.v, &self.a, &self.y, &self.yd] {
            w.f64s(v.as_slice());
        }
    }

    fn load(r: &mut Reader) -> Result<Self, BytesError> {
        let (t, theta, omega_ref) = (r.f64()?, r.f64()?, r.f64()?);
        let u: PointInputs = r.f64s()?.try_into().map_err(|_| BytesError::Length)?;
        let mut v = Vec::with_capacity(5);
        for _ in 0..5 {
            v.push(DVector::from_vec(r.f64s()?));
        }
        let n = v[0].len();
        let m = v[3].len();
        if v[1].len() != n || v[2].len() != n || v[4].len() != m {
            return Err(BytesError::Length);
        }
        if ![t, theta, omega_ref]
            .iter()
            .chain(&u)
            .chain(v.iter().flat_map(|x| x.iter()))
            .all(|x| x.is_finite())
        {
            return Err(BytesError::Length);
        }
        let mut it = v.into_iter();
        let mut next = || it.next().expect("five vectors");
        Ok(Point {
            t,
            theta,
            omega_ref,
            u,
            q: next(),
            v: next(),
            a: next(),
            y: next(),
            yd: next(),
        })
    }
}

/// What a machine gives the stepper. Errors are reasons (a sentence), reported with the
/// last good time.
pub trait Dynamics {
    /// The second-order DOF holding the rotor's lead ψ (its rate the slip, its acceleration
    /// Ω̇), when the rotor angle is a state; Θ then moves with it.
    fn rotor_slot(&self) -> Option<usize> {
        None
    }

    /// Speed ω_ref [rad/s] of the reference angle over the step: Θ̇ = ω_ref + ψ̇.
    fn reference_speed(&self) -> f64 {
        0.0
    }

    /// The machine's inputs at time `t` of the current communication step ([`Point::u`]): the
    /// stepper stores them in every point it evaluates, and the machine's residual and
    /// tangent read them from there. Machines whose equations take no time-varying input
    /// leave them zero.
    fn inputs_at(&self, _t: f64) -> PointInputs {
        [0.0; POINT_INPUTS]
    }

    /// The residual at `p`: the equations of the second-order DOFs, then the first-order
    /// ones (length n + m).
    fn residual(&mut self, p: &Point) -> Result<DVector<f64>, String>;

    /// Assemble and factorise the tangent at `p` with the coefficients `c` (see
    /// [`Coefficients`]); [`Dynamics::solve`] uses the last factorisation.
    fn factorise(&mut self, p: &Point, c: &Coefficients) -> Result<(), String>;

    /// Solve J dx = r with the last factorisation.
    fn solve(&mut self, r: &DVector<f64>) -> Result<DVector<f64>, String>;

    /// [`Dynamics::residual`] into `out` (of length n + m). The stepper calls this one; a
    /// machine whose step must not allocate implements it without allocation.
    fn residual_into(&mut self, p: &Point, out: &mut DVector<f64>) -> Result<(), String> {
        *out = self.residual(p)?;
        Ok(())
    }

    /// [`Dynamics::solve`] in place: `r` becomes J⁻¹r.
    fn solve_in_place(&mut self, r: &mut DVector<f64>) -> Result<(), String> {
        *r = self.solve(r)?;
        Ok(())
    }

    /// [`Dynamics::factorise`] and [`Dynamics::residual_into`] at the same point, in one pass
    /// where the machine can share the work (e.g. one evaluation of a nonlinear law for its
    /// value and its tangent).
    fn factorise_residual(&mut self, p: &Point, c: &Coefficients, out: &mut DVector<f64>) -> Result<(), String> {
        self.factorise(p, c)?;
        self.residual_into(p, out)
    }

    /// Whether a completed sub-step ended in a state the model is valid for (air gap open,
    /// journal inside the bearing map, …); `Err(reason)` discards the sub-step.
    fn admissible(&mut self, _s: &State) -> Result<(), String> {
        Ok(())
    }

    /// The quantity whose drift since the last factorisation makes the tangent stale under
    /// [`Reuse::WithinStep`], with the scale it is measured against: `(value, scale)` at
    /// (q, v), e.g. the speed Ω and max(|Ω|, ω_ref). `None`: no drift measure.
    fn drift(&self, _q: &DVector<f64>, _v: &DVector<f64>) -> Option<(f64, f64)> {
        None
    }

    /// Called with each accepted sub-step of length `h` (energy ledgers and the like).
    fn accepted(&mut self, _h: f64, _from: &State, _to: &State) {}
}

/// How long a factorisation of the tangent lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reuse {
    /// A fresh tangent at the first iterate of every sub-step (full Newton on the first
    /// iteration, modified Newton after it).
    EverySubstep,
    /// A fresh tangent at the start of every communication step, kept over its sub-steps until
    /// the drift measure ([`Dynamics::drift`]) has moved by more than
    /// [`Refactorisation::drift`] of its scale.
    WithinStep,
    /// Modified Newton across sub-steps and communication steps: the tangent is kept until
    /// the sub-step length changes, the drift measure has moved by more than
    /// [`Refactorisation::drift`] of its scale, the machine forgets it
    /// ([`Stepper::invalidate`]: new matrices, an input its tangent depends on), or the
    /// convergence-rate test finds it stale: a sub-step on a kept tangent that needed
    /// [`Refactorisation::after_iterations`] iterations or more, or whose corrections shrank
    /// by less than [`Refactorisation::slow_contraction`], has the next sub-step start with a
    /// fresh tangent (and within the sub-step the rule of [`Refactorisation`] applies). The
    /// tangent's point is part of the saved state ([`Stepper::save`]), so that a restored run
    /// refactorises there and continues bit for bit.
    AcrossSteps,
}

/// The one refactorisation policy of the stepper: when the machine's tangent is
/// factorised. [`Reuse::EverySubstep`] and [`Reuse::WithinStep`] forget the factorisation at
/// every communication step, so that the trajectory is a function of the state at the
/// communication point alone; [`Reuse::AcrossSteps`] keeps it, and saves where it was taken
/// with the state (bit-exact after an FMU state restore either way). Within a sub-step the
/// tangent is refactorised at the current iterate when iteration
/// [`Refactorisation::after_iterations`] has not converged and either the tangent is older
/// than this sub-step or the last correction contracted by less than
/// [`Refactorisation::slow_contraction`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refactorisation {
    pub reuse: Reuse,
    /// Iteration after which a slow or old tangent is refactorised (once per sub-step).
    pub after_iterations: usize,
    /// Ratio of successive corrections above which the contraction is slow.
    pub slow_contraction: f64,
    /// [`Reuse::WithinStep`]: relative drift of the machine's measure that makes the tangent
    /// stale.
    pub drift: f64,
}

impl Default for Refactorisation {
    /// A fresh tangent every sub-step; refactorised after 3 slow iterations.
    fn default() -> Self {
        Refactorisation {
            reuse: Reuse::EverySubstep,
            after_iterations: 3,
            slow_contraction: 0.5,
            drift: 0.02,
        }
    }
}

impl Refactorisation {
    /// The flexible rim's setting: the tangent (a bordered banded factorisation, the larger
    /// part of a sub-step's cost) kept over the sub-steps of a communication step until the
    /// speed drifts by 2 %.
    pub fn within_step() -> Self {
        Refactorisation {
            reuse: Reuse::WithinStep,
            ..Self::default()
        }
    }

    /// The machines' setting: modified Newton across sub-steps and communication steps
    /// ([`Reuse::AcrossSteps`]), the tangent refreshed when the speed drifts by 2 %, after a
    /// sub-step that needed 3 iterations on a kept tangent or contracted by less than ½.
    pub fn across_steps() -> Self {
        Refactorisation {
            reuse: Reuse::AcrossSteps,
            ..Self::default()
        }
    }

    /// Whether the tangent must be factorised at the start of a sub-step of length h.
    fn stale(&self, lin: &Linearisation, h: f64, drift: Option<(f64, f64)>) -> bool {
        if !lin.valid || lin.h != h {
            return true;
        }
        let drifted = match drift {
            Some((x, scale)) => (x - lin.drift).abs() > self.drift * scale,
            None => false,
        };
        match self.reuse {
            Reuse::EverySubstep => true,
            Reuse::WithinStep => drifted,
            Reuse::AcrossSteps => drifted || lin.slow,
        }
    }

    /// Whether to refactorise within a sub-step after iteration `it` (not converged), whose
    /// correction shrank by `ratio`, `fresh`: the tangent was taken in this sub-step.
    fn refactor_now(&self, it: usize, ratio: f64, fresh: bool) -> bool {
        it == self.after_iterations && (!fresh || ratio > self.slow_contraction)
    }
}

/// Where the current factorisation was taken (the policy's state).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Linearisation {
    /// A factorisation exists.
    pub valid: bool,
    /// Its sub-step length.
    pub h: f64,
    /// The drift measure's value there.
    pub drift: f64,
    /// [`Reuse::AcrossSteps`]: the convergence-rate test found the kept tangent stale in the
    /// last sub-step (the next one refactorises).
    pub slow: bool,
    /// [`Reuse::AcrossSteps`]: the point the tangent was factorised at (`None` for the other
    /// settings, which never keep a tangent past a communication point).
    pub point: Option<Point>,
}

/// Work counters of a stepper (part of its state, so that a restored run counts on).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Newton iterations of the last sub-step.
    pub last_iterations: usize,
    /// Sub-steps, Newton iterations and factorisations since the start.
    pub substeps: u64,
    pub iterations: u64,
    pub factorisations: u64,
}

/// A step that could not be completed: the state is consistent at `time` (the last completed
/// sub-step).
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub time: f64,
    pub reason: String,
}

/// Buffers of a sub-step, kept between sub-steps so that a step allocates nothing (their
/// contents never outlive a sub-step: they are not part of the state, and two steppers equal
/// in scheme, policy, policy state and counters are equal whatever their buffers hold).
#[derive(Clone, Debug, Default)]
struct Work {
    qf0: DVector<f64>,
    vf0: DVector<f64>,
    yf0: DVector<f64>,
    ydm0: DVector<f64>,
    am0: DVector<f64>,
    /// The unknowns (a₁, ẏ₁) and the residual, then the correction.
    x: DVector<f64>,
    r: DVector<f64>,
    p: Option<Point>,
    next: State,
}

impl PartialEq for Work {
    fn eq(&self, _: &Work) -> bool {
        true
    }
}

impl Work {
    /// Size every buffer, the spare state `next` included.
    fn size(&mut self, n: usize, m: usize) {
        self.size_buffers(n, m);
        if self.next.x.q.len() != n || self.next.y.len() != m {
            self.next = State::zeros(n, m);
        }
    }

    /// Size the buffers of a sub-step (not `next`, which [`Stepper::advance`] holds while
    /// its sub-steps run).
    fn size_buffers(&mut self, n: usize, m: usize) {
        let fit = |v: &mut DVector<f64>, k: usize| {
            if v.len() != k {
                *v = DVector::zeros(k);
            }
        };
        fit(&mut self.qf0, n);
        fit(&mut self.vf0, n);
        fit(&mut self.am0, n);
        fit(&mut self.yf0, m);
        fit(&mut self.ydm0, m);
        fit(&mut self.x, n + m);
        fit(&mut self.r, n + m);
        if self.p.as_ref().is_none_or(|p| p.q.len() != n || p.y.len() != m) {
            self.p = Some(Point::zeros(n, m));
        }
    }
}

/// The time stepper: scheme, policy and the policy's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stepper {
    pub scheme: Scheme,
    pub policy: Refactorisation,
    lin: Linearisation,
    stats: Stats,
    /// A restored [`Reuse::AcrossSteps`] tangent not yet factorised in the machine.
    restore_pending: bool,
    work: Work,
    /// The clauses of the convergence test ([`NewtonStop`]).
    pub stop: NewtonStop,
}

/// Number and length of equal sub-steps no longer than `max_step` covering `h`, refused
/// (with the reason) when h or max_step is not a positive finite number or more than
/// [`limits::MAX_SUBSTEPS_PER_STEP`] sub-steps would be needed.
pub fn substeps(h: f64, max_step: f64) -> Result<(usize, f64), String> {
    if !(h.is_finite() && h > 0.0) {
        return Err(format!("the step size {h} s must be a positive finite number"));
    }
    if !(max_step.is_finite() && max_step > 0.0) {
        return Err(format!(
            "the largest sub-step {max_step} s must be a positive finite number"
        ));
    }
    let n = (h / max_step * (1.0 - 1e-12)).ceil().max(1.0);
    // h/max_step may overflow to +∞, never NaN (both are positive and finite)
    if n > limits::MAX_SUBSTEPS_PER_STEP as f64 {
        return Err(format!(
            "a step of {h} s needs {n:.4e} sub-steps of at most {max_step:.4e} s, more than the {} one step may take (limits::MAX_SUBSTEPS_PER_STEP): use shorter communication steps or a larger solver.max_step",
            limits::MAX_SUBSTEPS_PER_STEP
        ));
    }
    Ok((n as usize, h / n))
}

/// The first clause of the Newton iteration's convergence test (see the module's
/// documentation), on the correction `dx` of the unknowns `x` (after the update), both of
/// length n + m: each group — the second-order DOFs but the rotor slot, the rotor slot, the
/// first-order states — passes when its largest correction is below [`limits::NEWTON_RTOL`]
/// of its largest unknown plus [`limits::NEWTON_ATOL`]. The groups are measured apart because
/// their scales differ by orders (a rotor's Ω̇ against the rim's accelerations).
pub fn converged(dx: &DVector<f64>, x: &DVector<f64>, n: usize, slot: Option<usize>) -> bool {
    // largest correction and unknown per group: structure, rotor slot, first-order states
    let (dx, x) = (dx.as_slice(), x.as_slice());
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    let pass = |d: f64, s: f64| d <= limits::NEWTON_RTOL * s + limits::NEWTON_ATOL;
    let (dq, xq) = (&dx[..n], &x[..n]);
    let structure = match slot {
        Some(k) if k < n => {
            let d = amax(&dq[..k]).max(amax(&dq[k + 1..]));
            let s = amax(&xq[..k]).max(amax(&xq[k + 1..]));
            pass(d, s) && pass(dq[k].abs(), xq[k].abs())
        }
        _ => pass(amax(dq), amax(xq)),
    };
    structure && pass(amax(&dx[n..]), amax(&x[n..]))
}

/// Which clauses of the convergence test end a Newton iteration (module doc, "The
/// convergence test"). Not part of the saved state: a setting of the simulation's owner.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NewtonStop {
    /// The correction within the tolerance ([`converged`]) or the predicted error within it
    /// ([`predicted_converged`]): the time domain's setting.
    #[default]
    Predicted,
    /// The correction within the tolerance alone: trajectories smooth in their start far
    /// below the tolerance, for finite differences of trajectories.
    Correction,
}

/// The second clause of the Newton iteration's convergence test [HW96, §IV.8]: with
/// `correction` = ‖dx_k‖ and `previous` = ‖dx_{k−1}‖ in the norm of the tolerance (‖dx‖ ≤ 1
/// is [`converged`]), the contraction θ = ‖dx_k‖/‖dx_{k−1}‖ predicts the error left in the
/// unknowns, η‖dx_k‖ with η = θ/(1 − θ), and the iteration is converged when that is within
/// the tolerance. False when the corrections do not contract (θ ≥ 1) or there is no
/// previous correction (`previous` infinite: the first iteration).
pub fn predicted_converged(correction: f64, previous: f64) -> bool {
    let theta = correction / previous;
    previous.is_finite() && theta < 1.0 && theta / (1.0 - theta) * correction <= 1.0
}

/// The largest correction and unknown of each group of [`converged`] (structure, rotor slot,
/// first-order states), taken while the correction is applied.
struct GroupMax {
    d: [f64; 3],
    x: [f64; 3],
    finite: bool,
}

impl GroupMax {
    /// x ← x − dx, group by group.
    fn update(x: &mut [f64], dx: &[f64], n: usize, slot: Option<usize>) -> Self {
        let len = x.len();
        let mut g = GroupMax {
            d: [0.0; 3],
            x: [0.0; 3],
            finite: true,
        };
        let mut apply = |group: usize, lo: usize, hi: usize| {
            let (mut dm, mut xm, mut finite) = (g.d[group], g.x[group], g.finite);
            for (xi, di) in x[lo..hi].iter_mut().zip(&dx[lo..hi]) {
                *xi -= di;
                // max(m, |v|) as a comparison (one vector instruction): the same value as
                // f64::max, NaN included (a NaN |v| leaves m, as f64::max does)
                let (da, xa) = (di.abs(), xi.abs());
                dm = if da > dm { da } else { dm };
                xm = if xa > xm { xa } else { xm };
                finite &= xi.is_finite();
            }
            g.d[group] = dm;
            g.x[group] = xm;
            g.finite = finite;
        };
        match slot {
            Some(k) if k < n => {
                apply(0, 0, k);
                apply(1, k, k + 1);
                apply(0, k + 1, n);
            }
            _ => apply(0, 0, n),
        }
        apply(2, n, len);
        g
    }

    /// The largest correction.
    fn size(&self) -> f64 {
        self.d[0].max(self.d[1]).max(self.d[2])
    }

    /// The largest unknown.
    fn unknown(&self) -> f64 {
        self.x[0].max(self.x[1]).max(self.x[2])
    }

    /// The correction in the norm of the tolerance: the largest over the groups of
    /// correction / (NEWTON_RTOL · unknown + NEWTON_ATOL) (≤ 1: [`converged`]).
    fn scaled(&self) -> f64 {
        let tol = |i: usize| limits::NEWTON_RTOL * self.x[i] + limits::NEWTON_ATOL;
        (0..3).fold(0.0f64, |m, i| m.max(self.d[i] / tol(i)))
    }

    /// The test of [`converged`] on these maxima.
    fn converged(&self) -> bool {
        let pass = |d: f64, s: f64| d <= limits::NEWTON_RTOL * s + limits::NEWTON_ATOL;
        (0..3).all(|i| pass(self.d[i], self.x[i]))
    }
}

impl Stepper {
    pub fn new(rho_inf: f64, policy: Refactorisation) -> Self {
        Stepper {
            scheme: Scheme::new(rho_inf),
            policy,
            lin: Linearisation::default(),
            stats: Stats::default(),
            restore_pending: false,
            work: Work::default(),
            stop: NewtonStop::default(),
        }
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    pub fn linearisation(&self) -> &Linearisation {
        &self.lin
    }

    /// Forget the factorisation (the machine's tangent changed: new matrices, an input the
    /// tangent depends on).
    pub fn invalidate(&mut self) {
        self.lin.valid = false;
        self.lin.point = None;
        self.restore_pending = false;
    }

    /// Write the policy's state (with [`Reuse::AcrossSteps`] the tangent's point) and the
    /// counters.
    pub fn save(&self, w: &mut Writer) {
        w.bool(self.lin.valid);
        w.f64(self.lin.h);
        w.f64(self.lin.drift);
        w.bool(self.lin.slow);
        w.bool(self.lin.point.is_some());
        if let Some(p) = &self.lin.point {
            p.save(w);
        }
        let s = &self.stats;
        w.u64(s.last_iterations as u64);
        w.u64(s.substeps);
        w.u64(s.iterations);
        w.u64(s.factorisations);
    }

    /// Read what [`Stepper::save`] wrote. A factorisation recorded as valid is not one the
    /// machine still holds after a restore: with [`Reuse::AcrossSteps`] the next sub-step
    /// first refactorises at the saved point (the factorisation of the straight run, to the
    /// bit: a machine's tangent is a function of its point), the other settings refactorise at
    /// every communication step anyway.
    pub fn load(&mut self, r: &mut Reader) -> Result<(), BytesError> {
        let (valid, h, drift, slow) = (r.bool()?, r.f64()?, r.f64()?, r.bool()?);
        let point = if r.bool()? { Some(Point::load(r)?) } else { None };
        if valid && !(h.is_finite() && h > 0.0 && drift.is_finite()) {
            return Err(BytesError::Length);
        }
        let lin = Linearisation {
            valid,
            h,
            drift,
            slow,
            point,
        };
        let last = r.u64()?;
        let stats = Stats {
            last_iterations: usize::try_from(last).map_err(|_| BytesError::Length)?,
            substeps: r.u64()?,
            iterations: r.u64()?,
            factorisations: r.u64()?,
        };
        self.restore_pending = lin.valid && lin.point.is_some();
        self.lin = lin;
        self.stats = stats;
        Ok(())
    }

    /// Set the rates (a, ẏ) consistent with (t, Θ, q, v, y): R(q, v, a, y, ẏ) = 0 solved for
    /// (a, ẏ) by one Newton step from zero with the tangent (1, 0, 0, 1, 0) — exact when R is
    /// linear in the rates, as the equations of motion M(q)a + … and first-order equations
    /// T ẏ + … are. The factorisation is not kept: a tangent kept across steps
    /// ([`Reuse::AcrossSteps`]) is refactorised at its saved point before the next sub-step.
    pub fn consistent_rates(&mut self, sys: &mut dyn Dynamics, s: &mut State) -> Result<(), String> {
        let (n, m) = (s.x.q.len(), s.y.len());
        let mut p = Point::of_state(sys, s, s.theta);
        p.a.fill(0.0);
        p.yd.fill(0.0);
        let c = Coefficients {
            a: 1.0,
            v: 0.0,
            q: 0.0,
            yd: 1.0,
            y: 0.0,
        };
        sys.factorise(&p, &c)?;
        if self.lin.valid && self.lin.point.is_some() {
            // the machine now holds the start's factorisation: a tangent kept across steps
            // is refactorised at its point before the next sub-step uses it (as after a
            // restore, and not counted again)
            self.restore_pending = true;
        } else {
            self.invalidate();
        }
        let r = sys.residual(&p)?;
        let x = -sys.solve(&r)?;
        if !x.iter().all(|v| v.is_finite()) {
            return Err("the consistent start is not finite (singular mass matrix)".into());
        }
        s.x.a = x.rows(0, n).into_owned();
        s.yd = x.rows(n, m).into_owned();
        Ok(())
    }

    /// Advance `s` by `h` in equal sub-steps no longer than `max_step`. On failure the state
    /// is that of the last completed sub-step, whose time the failure carries.
    pub fn advance(&mut self, sys: &mut dyn Dynamics, s: &mut State, h: f64, max_step: f64) -> Result<(), Failure> {
        let fail = |s: &State, reason: String| Failure { time: s.t, reason };
        let (n, hs) = substeps(h, max_step).map_err(|r| fail(s, r))?;
        if self.policy.reuse != Reuse::AcrossSteps {
            // a fresh tangent at every communication step
            self.lin.valid = false;
        }
        let t_end = s.t + h;
        self.work.size(s.x.q.len(), s.y.len());
        let mut next = std::mem::take(&mut self.work.next);
        // the sub-steps alternate between `s` and the spare state (no exchange per sub-step);
        // `in_s`: the last completed sub-step is in `s`, which holds it again on return
        let mut in_s = true;
        for i in 0..n {
            let (from, to) = if in_s {
                (&mut *s, &mut next)
            } else {
                (&mut next, &mut *s)
            };
            let mut done = self.substep_into(sys, from, hs, to);
            if done.is_ok() {
                done = sys.admissible(to);
            }
            if let Err(r) = done {
                if !in_s {
                    s.swap(&mut next);
                }
                self.work.next = next;
                return Err(fail(s, r));
            }
            to.t = if i + 1 == n { t_end } else { from.t + hs };
            sys.accepted(hs, from, to);
            in_s = !in_s;
        }
        if !in_s {
            s.swap(&mut next);
        }
        self.work.next = next;
        Ok(())
    }

    /// One sub-step of length h from `s`: the new state (time t + h), or the reason it failed.
    pub fn substep(&mut self, sys: &mut dyn Dynamics, s: &State, h: f64) -> Result<State, String> {
        self.work.size(s.x.q.len(), s.y.len());
        let mut next = State::zeros(s.x.q.len(), s.y.len());
        self.substep_into(sys, s, h, &mut next)?;
        Ok(next)
    }

    /// One sub-step of length h from `s` into `next` (sized like `s`), allocating nothing but
    /// what the machine allocates.
    fn substep_into(&mut self, sys: &mut dyn Dynamics, s: &State, h: f64, next: &mut State) -> Result<(), String> {
        let (n, m) = (s.x.q.len(), s.y.len());
        let (g, f) = (self.scheme.second, self.scheme.first);
        let c = self.scheme.coefficients(h);
        let slot = sys.rotor_slot();
        let w = sys.reference_speed();
        self.work.size_buffers(n, m);
        let Work {
            qf0,
            vf0,
            yf0,
            ydm0,
            am0,
            x,
            r,
            p,
            ..
        } = &mut self.work;
        let p = p.as_mut().expect("sized");
        // the parts of the intermediate point independent of the unknowns (predictors), and
        // the first iterate's point (unknowns a₁ = a₀: `set_point`'s values, in the same pass)
        let af = g.alpha_f;
        {
            // the loop-invariant factors, each the expression it was in the loop (the same
            // operations in the same order: bit for bit the same values)
            let (cq0, cv0) = (h * h * (0.5 - g.beta), h * (1.0 - g.gamma) * (1.0 - af));
            let (sq, sv, sa) = (&s.x.q.as_slice()[..n], &s.x.v.as_slice()[..n], &s.x.a.as_slice()[..n]);
            let (xs, xy) = x.as_mut_slice().split_at_mut(n);
            let (pq, pv, pa) = (
                &mut p.q.as_mut_slice()[..n],
                &mut p.v.as_mut_slice()[..n],
                &mut p.a.as_mut_slice()[..n],
            );
            let outs = qf0.as_mut_slice()[..n]
                .iter_mut()
                .zip(&mut vf0.as_mut_slice()[..n])
                .zip(&mut am0.as_mut_slice()[..n])
                .zip(xs.iter_mut())
                .zip(pq.iter_mut().zip(pv.iter_mut()).zip(pa.iter_mut()));
            let ins = sq.iter().zip(sv).zip(sa);
            for (((((qf, vf), am), xi), ((pqi, pvi), pai)), ((&q0, &v0), &a0)) in outs.zip(ins) {
                *qf = q0 + (v0 * h + a0 * cq0) * (1.0 - af);
                *vf = v0 + a0 * cv0;
                *am = a0 * g.alpha_m;
                *xi = a0;
                *pqi = *qf + a0 * c.q;
                *pvi = *vf + a0 * c.v;
                *pai = *am + a0 * c.a;
            }
            // (each first-order pass only when there are first-order states: a machine
            // without them skips the passes' set-up)
            if m > 0 {
                let (cy0, cyd0) = (f.alpha_f * h * (1.0 - f.gamma), 1.0 - f.alpha_m);
                let outs = yf0
                    .as_mut_slice()
                    .iter_mut()
                    .zip(ydm0.as_mut_slice())
                    .zip(xy.iter_mut());
                for (((yf, ydm), xi), (&y0, &yd0)) in outs.zip(s.y.as_slice().iter().zip(s.yd.as_slice())) {
                    *yf = y0 + yd0 * cy0;
                    *ydm = yd0 * cyd0;
                    *xi = yd0;
                }
            }
        }
        let tf = s.t + (1.0 - g.alpha_f) * h;
        let theta_f0 = s.theta + w * (1.0 - g.alpha_f) * h;
        let u = sys.inputs_at(tf);
        // the point at the unknowns x (`second`: its second-order part too, which the first
        // iterate has from the predictor pass)
        let set_point = |p: &mut Point, x: &DVector<f64>, second: bool| {
            p.t = tf;
            p.omega_ref = w;
            p.u = u;
            let (xs, xy) = x.as_slice().split_at(n);
            let (qf0, vf0, am0) = (&qf0.as_slice()[..n], &vf0.as_slice()[..n], &am0.as_slice()[..n]);
            if second {
                let (pq, pv, pa) = (
                    &mut p.q.as_mut_slice()[..n],
                    &mut p.v.as_mut_slice()[..n],
                    &mut p.a.as_mut_slice()[..n],
                );
                let outs = pq.iter_mut().zip(pv.iter_mut()).zip(pa.iter_mut());
                let ins = xs.iter().zip(qf0).zip(vf0).zip(am0);
                for (((pqi, pvi), pai), (((&a1, &qf), &vf), &am)) in outs.zip(ins) {
                    *pqi = qf + a1 * c.q;
                    *pvi = vf + a1 * c.v;
                    *pai = am + a1 * c.a;
                }
            }
            if m > 0 {
                let ins = xy.iter().zip(yf0.as_slice()).zip(ydm0.as_slice());
                for ((pyi, pydi), ((&yd1, &yf), &ydm)) in
                    p.y.as_mut_slice().iter_mut().zip(p.yd.as_mut_slice()).zip(ins)
                {
                    *pyi = yf + yd1 * c.y;
                    *pydi = ydm + yd1 * c.yd;
                }
            }
            p.theta = theta_f0 + slot.map_or(0.0, |k| p.q[k] - s.x.q[k]);
        };
        if self.restore_pending {
            // the straight run's tangent: refactorise at its saved point (not counted: the
            // straight run counted it when it was taken)
            self.restore_pending = false;
            if let Some(lp) = &self.lin.point {
                sys.factorise(lp, &self.scheme.coefficients(self.lin.h))?;
            }
        }
        let mut factorise = self.policy.stale(&self.lin, h, sys.drift(&s.x.q, &s.x.v));
        let mut fresh = false;
        let mut last = f64::INFINITY;
        let mut last_scaled = f64::INFINITY;
        let mut worst_ratio: f64 = 0.0;
        let mut done = false;
        let mut iterations = 0;
        for it in 1..=limits::NEWTON_MAX_ITERATIONS {
            set_point(p, x, it > 1);
            if factorise {
                sys.factorise_residual(p, &c, r)?;
                self.lin.valid = true;
                self.lin.h = h;
                self.lin.drift = sys.drift(&p.q, &p.v).map_or(0.0, |d| d.0);
                self.lin.slow = false;
                self.lin.point = match self.policy.reuse {
                    Reuse::AcrossSteps => match self.lin.point.take() {
                        Some(mut old) if old.q.len() == n && old.y.len() == m => {
                            old.assign(p);
                            Some(old)
                        }
                        _ => Some(p.clone()),
                    },
                    _ => None,
                };
                self.stats.factorisations += 1;
                factorise = false;
                fresh = true;
            } else {
                sys.residual_into(p, r)?;
            }
            sys.solve_in_place(r)?;
            let dx = &*r;
            // x ← x − dx with the largest correction and unknown of each group of the
            // convergence test ([`converged`]) in the same pass
            let groups = GroupMax::update(x.as_mut_slice(), dx.as_slice(), n, slot);
            let (size, xmax, finite) = (groups.size(), groups.unknown(), groups.finite);
            self.stats.iterations += 1;
            self.stats.last_iterations = it;
            iterations = it;
            if !finite {
                return Err("integration failed: the state became non-finite".into());
            }
            let stagnates =
                it > 1 && size > 0.5 * last && size <= limits::NEWTON_STAGNATION * xmax + 10.0 * limits::NEWTON_ATOL;
            // the convergence test: the correction within the tolerance, or (from the second
            // iteration on, on a contraction) the error it predicts
            let scaled = groups.scaled();
            let predicted = self.stop == NewtonStop::Predicted && predicted_converged(scaled, last_scaled);
            if groups.converged() || predicted || stagnates {
                done = true;
                break;
            }
            last_scaled = scaled;
            if it > 1 {
                worst_ratio = worst_ratio.max(size / last);
            }
            if self.policy.refactor_now(it, size / last, fresh) {
                factorise = true;
            }
            last = size;
        }
        if !done {
            return Err(format!(
                "integration failed: the Newton iteration did not converge in {} iterations (limits::NEWTON_MAX_ITERATIONS)",
                limits::NEWTON_MAX_ITERATIONS
            ));
        }
        if self.policy.reuse == Reuse::AcrossSteps && !fresh {
            // the convergence-rate test on a kept tangent
            self.lin.slow = iterations >= self.policy.after_iterations || worst_ratio > self.policy.slow_contraction;
        }
        self.stats.substeps += 1;
        // the Newmark and first-order updates into `next`
        next.t = s.t + h;
        {
            let (xs, xy) = x.as_slice().split_at(n);
            let (sq, sv, sa) = (&s.x.q.as_slice()[..n], &s.x.v.as_slice()[..n], &s.x.a.as_slice()[..n]);
            let (cq0, cq1, cv0) = (0.5 - g.beta, h * h, 1.0 - g.gamma);
            let Kinematics { q: nq, v: nv, a: na } = &mut next.x;
            let (nq, nv, na) = (
                &mut nq.as_mut_slice()[..n],
                &mut nv.as_mut_slice()[..n],
                &mut na.as_mut_slice()[..n],
            );
            let outs = nq.iter_mut().zip(nv.iter_mut()).zip(na.iter_mut());
            let ins = sq.iter().zip(sv).zip(sa).zip(xs);
            for (((nqi, nvi), nai), (((&q0, &v0), &a0), &a1)) in outs.zip(ins) {
                *nqi = q0 + v0 * h + (a0 * cq0 + a1 * g.beta) * cq1;
                *nvi = v0 + (a0 * cv0 + a1 * g.gamma) * h;
                *nai = a1;
            }
            if m > 0 {
                let cy0 = 1.0 - f.gamma;
                let ins = s.y.as_slice().iter().zip(s.yd.as_slice()).zip(xy);
                for ((nyi, nydi), ((&y0, &yd0), &yd1)) in
                    next.y.as_mut_slice().iter_mut().zip(next.yd.as_mut_slice()).zip(ins)
                {
                    *nyi = y0 + (yd0 * cy0 + yd1 * f.gamma) * h;
                    *nydi = yd1;
                }
            }
        }
        next.theta = s.theta + w * h + slot.map_or(0.0, |k| next.x.q[k] - s.x.q[k]);
        Ok(())
    }
}
