//! Modes about the running orbit by Floquet theory (`hydrogenerator modes --floquet`).
//!
//! A machine that runs on a large periodic orbit (the Paper A rig with its unbalance at
//! ε ≈ 0.7 in the tilting pads) has film coefficients that vary over the revolution: its
//! small motions about the orbit obey the variational equation
//!
//! M(t) δq̈ + C(t) δq̇ + K(t) δq + E(t) δẏ + F(t) δy = 0,  coefficients T-periodic,
//!
//! whose solutions are not e^{λt}·constant but e^{λt}·p(t) with p T-periodic (Floquet's
//! theorem [Floquet83], [NB95]). T = 2π/ω is the period of the reference angle
//! (the stator field's, or the rig's imposed speed, [`crate::solver::stepper::Dynamics::reference_speed`]).
//! Neither the static point's tangent nor the orbit-mean tangent ([`super::periodic::orbit_tangent`])
//! gives these λ when the coefficients vary much; the monodromy matrix does:
//!
//! 1. **The orbit.** The harmonic balance ([`super::periodic`], `--orbit-harmonics H`) gives the
//!    start x₀ = (q, q̇, y) of a period; shooting [NB95] closes it on the time domain itself:
//!    x₀ ← x₀ − (Φ − I)⁺ (x(T; x₀) − x₀), where x(T; x₀) is one period of the one stepper
//!    ([`crate::sim::MachineSim::step`], N sub-steps of T/N) from x₀ and (·)⁺ the pseudo-inverse
//!    (singular values below 1e-10 of the largest dropped: a neutral direction such as a free
//!    rotor lead is left alone), in the unknowns' nonlinearity scales; at most
//!    [`limits::FLOQUET_SHOOTING_MAX_ITERATIONS`] iterations, closed when every component of
//!    x(T) − x₀ is below [`CLOSURE_TOL`] of its scale.
//! 2. **The monodromy matrix** Φ(T) = ∂x(T)/∂x₀, column by column by central differences of
//!    two periods of the time domain from x₀ ± δ e_i (δ = [`FD_STEP`] of the unknown's scale):
//!    the variational equation integrated by the stepper's own scheme.
//! 3. **Multipliers and exponents.** μ = eig Φ(T); λ = ln μ / T. The imaginary part is known
//!    only modulo ω (μ is unchanged by λ → λ + ikω; the solution e^{λt}p(t) is the same with
//!    p(t) → p(t)e^{−ikωt}): its motion has lines at Im λ₀ + kω for every k, λ₀ the principal
//!    logarithm's exponent. The **branch** taken is the dominant line: the harmonic k of
//!    p₀(t) = Φ(t, 0) v e^{−λ₀t} (v the eigenvector, Φ(t, 0) v by central differences of two
//!    recorded periods from x₀ ± δ Re v and two from x₀ ± δ Im v, once per conjugate pair: the
//!    conjugate's branch is −k) with the largest share of
//!    its scaled displacements and first-order states ([`dominant_harmonic`]), λ = λ₀ + ikω —
//!    the frequency at which a probe sees the mode's largest line, and, for a machine whose
//!    equations do not depend on the orbit (p₀(t) = v e^{ik_true ωt}), exactly the static
//!    mode's branch. Beside it the branch by continuity with the orbit-mean tangent's modes is
//!    reported (`orbit_mean_branch`: each Floquet eigenvector paired one to one, greedily in
//!    descending MAC in the scaled coordinates, with an orbit-mean eigenvector, k making
//!    Im λ nearest to that mode's); the two agree when the periodic factor is close to the
//!    mean mode, and may not on a large orbit (the Paper A rig: `docs/analysis.md`). The
//!    damping ratio ζ = −Re λ/|λ| uses the chosen branch's |λ| (the decay rate
//!    Re λ = ln|μ|/T is branch-free). Unresolved multipliers ([`RESOLUTION`]) keep the
//!    principal branch and are not listed.
//! 4. **Names.** The modes are named from their eigenvector at the orbit's phase 0 by the same
//!    rules as the static modes ([`super::modal`]).
//!
//! Discretisation: with ρ∞ = 1 the stepper is the trapezoidal rule, whose multiplier of a
//! constant-coefficient mode over N steps is ((1 + λh/2)/(1 − λh/2))^N: the exponent error is
//! ≈ (|λ|h)²/12 relative, reported per mode as `step_error`. The analysis runs with ρ∞ = 1
//! whatever the machine's `solver.rho_inf` (the generalized-α scheme with ρ∞ < 1 damps
//! high frequencies numerically, which would be reported as damping of the modes). The
//! default N resolves, with [`STEPS_PER_MODE_PERIOD`] steps per period (and at least that
//! many per revolution, as the time-domain checks of the static modes do,
//! `tests/analysis_time_domain.rs`), every oscillating mode of the orbit-mean tangent whose
//! multiplier e^{Re λ T} Φ(T) can resolve ([`RESOLUTION`] of the largest).
//!
//! Resolution: a mode that decays by many orders within a revolution (the rig's 5 kHz housing
//! modes, e^{−228} per revolution) has a multiplier far below the accuracy of the computed
//! Φ(T); multipliers below [`RESOLUTION`] of the spectral radius are counted
//! (`unresolved_multipliers`), not listed as modes.

use super::eigen::{eigen, Eigen};
use super::linear::{AnalysisError, LinearSystem};
use super::modal::{modes_of_partial_spectrum, modes_of_spectrum, Mode};
use super::operating::{About, Linearised, Prepared};
use crate::limits;
use crate::sim::{Inputs, MachineSim};
use crate::solver::stepper::{NewtonStop, State};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Relative finite-difference step of the monodromy's columns (of each unknown's nonlinearity
/// scale): large against the stepper's Newton tolerance on a period (≈ 1e-12 of the scale),
/// small against the nonlinearity (the central difference's error is ≈ FD_STEP² relative).
pub const FD_STEP: f64 = 1e-5;

/// The orbit is closed when x(T) − x₀ is below this fraction of every unknown's scale.
pub const CLOSURE_TOL: f64 = 1e-9;

/// Sub-steps per period of the least-damped mode (and at least per revolution) by default.
pub const STEPS_PER_MODE_PERIOD: usize = 400;

/// Multipliers below this fraction of the spectral radius are not resolved by Φ(T): the
/// eigenvalues of the finite-difference monodromy are accurate to about this much of its norm
/// (the columns' relative error, ≈ [`FD_STEP`]² truncation plus the stepper's Newton
/// tolerance over a period against δ). Such modes decay by more than 1e6 relative to the
/// dominant one within a revolution; they are counted, not listed.
pub const RESOLUTION: f64 = 1e-6;

/// Settings of a Floquet analysis.
#[derive(Clone, Copy, Debug)]
pub struct FloquetOptions {
    /// Harmonics of the harmonic-balance start of the orbit.
    pub harmonics: usize,
    /// Sub-steps per period (`None`: automatic, module doc).
    pub steps_per_period: Option<usize>,
}

/// How the branch of an exponent was chosen: the dominant harmonic of its periodic factor, or
/// (an unresolved multiplier) the principal logarithm.
pub const BRANCH_DOMINANT: &str = "dominant_harmonic";
pub const BRANCH_PRINCIPAL: &str = "smallest_imaginary_part";

/// Harmonics searched for the dominant one beyond the highest resolved mode's f_n·T.
pub const HARMONIC_MARGIN: usize = 4;

/// The Floquet data of one mode (beside its [`Mode`]).
#[derive(Clone, Debug, serde::Serialize)]
pub struct FloquetMode {
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// μ = e^{λT}.
    pub multiplier_re: f64,
    pub multiplier_im: f64,
    pub multiplier_abs: f64,
    /// k of λ = ln μ/T + ikω (ln the principal logarithm).
    pub branch: i64,
    /// [`BRANCH_DOMINANT`] (or [`BRANCH_PRINCIPAL`]).
    pub branch_rule: &'static str,
    /// The dominant harmonic's share of the periodic factor p(t) (1 for a constant-coefficient
    /// machine).
    pub dominant_share: f64,
    /// MAC with the orbit-mean mode it was paired with, and the branch continuity with that
    /// mode gives (equal to `branch` when the two rules agree).
    pub mac: f64,
    pub orbit_mean_branch: i64,
    /// That orbit-mean mode's frequency [Hz] and damping ratio.
    pub orbit_mean_frequency_hz: f64,
    pub orbit_mean_damping_ratio: f64,
    /// The trapezoidal rule's relative exponent error (|λ|h)²/12 at the sub-step h.
    pub step_error: f64,
}

/// A Floquet analysis of the running orbit.
#[derive(Clone, Debug)]
pub struct Floquet {
    /// Period T [s], reference speed ω [rad/s], sub-steps per period and the sub-step [s].
    pub period: f64,
    pub omega: f64,
    pub steps_per_period: usize,
    pub substep: f64,
    /// The closed orbit's state at phase 0.
    pub start: State,
    pub shooting_iterations: usize,
    /// Largest scaled component of x(T) − x₀ at `start`.
    pub closure: f64,
    pub monodromy: DMatrix<f64>,
    pub multipliers: Vec<Complex64>,
    /// Exponents on their chosen branches, and the right eigenvectors of Φ (columns, (q, q̇, y)).
    pub exponents: Vec<Complex64>,
    pub vectors: DMatrix<Complex64>,
    pub branches: Vec<i64>,
    pub rules: Vec<&'static str>,
    pub macs: Vec<f64>,
    /// The branch continuity with the paired orbit-mean mode would give, and the dominant
    /// harmonic's share of p(t).
    pub mean_branches: Vec<i64>,
    pub shares: Vec<f64>,
    /// The dominant harmonic's coefficient vector P_k of each resolved mode's periodic factor
    /// ((q, q̇, y) components), from which the mode is named ([`Floquet::modes`]).
    pub harmonic_vectors: Vec<Option<DVector<Complex64>>>,
    /// The orbit-mean mode (eigenvalue) each was paired with.
    pub paired: Vec<Complex64>,
    /// Whether Φ(T) resolves each multiplier ([`RESOLUTION`]).
    pub resolved: Vec<bool>,
    /// Scales of the state-space components (q, q̇, y).
    pub scales: Vec<f64>,
    /// The harmonic-balance orbit and its mean tangent.
    pub mean: Linearised,
}

/// The state-space vector (q, q̇, y) of a state.
pub fn state_vector(s: &State) -> DVector<f64> {
    let (n, m) = (s.x.q.len(), s.y.len());
    DVector::from_fn(2 * n + m, |i, _| {
        if i < n {
            s.x.q[i]
        } else if i < 2 * n {
            s.x.v[i - n]
        } else {
            s.y[i - 2 * n]
        }
    })
}

/// `base` displaced by `dx` in (q, q̇, y) (the rotor slot's lead moves Θ with it).
pub fn displaced(base: &State, dx: &DVector<f64>, slot: Option<usize>) -> State {
    let (n, m) = (base.x.q.len(), base.y.len());
    let mut s = base.clone();
    for i in 0..n {
        s.x.q[i] += dx[i];
        s.x.v[i] += dx[n + i];
        if Some(i) == slot {
            s.theta += dx[i];
        }
    }
    for i in 0..m {
        s.y[i] += dx[2 * n + i];
    }
    s
}

/// `steps` sub-steps of `h` of a copy of `sim` from `start`.
pub fn run_from(
    sim: &dyn MachineSim,
    start: &State,
    inputs: &Inputs,
    h: f64,
    steps: usize,
) -> Result<State, AnalysisError> {
    let mut run = sim.clone_box();
    // the monodromy's finite differences need trajectories smooth in their start
    run.equations().set_newton_stop(NewtonStop::Correction);
    run.equations()
        .replace_state(start.clone())
        .map_err(|e| AnalysisError::Residual(format!("Floquet analysis, start of a period: {e}")))?;
    for _ in 0..steps {
        run.step(h, inputs)
            .map_err(|e| AnalysisError::Residual(format!("Floquet analysis, one period of the time domain: {e}")))?;
    }
    Ok(run.equations().state_now().into_owned())
}

/// `steps` sub-steps of `h` of a copy of `sim` from `start`, the states (q, q̇, y) at every
/// sub-step (steps + 1 vectors, the start first).
pub fn record_from(
    sim: &dyn MachineSim,
    start: &State,
    inputs: &Inputs,
    h: f64,
    steps: usize,
) -> Result<Vec<DVector<f64>>, AnalysisError> {
    let mut run = sim.clone_box();
    // the monodromy's finite differences need trajectories smooth in their start
    run.equations().set_newton_stop(NewtonStop::Correction);
    run.equations()
        .replace_state(start.clone())
        .map_err(|e| AnalysisError::Residual(format!("Floquet analysis, start of a period: {e}")))?;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(state_vector(start));
    for _ in 0..steps {
        run.step(h, inputs)
            .map_err(|e| AnalysisError::Residual(format!("Floquet analysis, one period of the time domain: {e}")))?;
        out.push(state_vector(&run.equations().state_now()));
    }
    Ok(out)
}

/// The dominant harmonic of a periodic vector function sampled at N equal steps of a period
/// (`p[s]` at t = sT/N, s = 0…N−1): the k ∈ [−K, K] whose Fourier coefficient
/// c_k = (1/N) Σ_s p_s e^{−2πiks/N} has the largest Σ_i |c_k,i/scale_i|² over the displacement
/// and first-order components (i < n, i ≥ 2n of the state space (q, q̇, y)), and that
/// harmonic's share of Σ_k.
pub fn dominant_harmonic(p: &[DVector<Complex64>], n: usize, scales: &[f64], max_k: usize) -> (i64, f64) {
    let big_n = p.len();
    let d = scales.len();
    let comps: Vec<usize> = (0..n).chain(2 * n..d).collect();
    let (mut best, mut best_e, mut total) = (0i64, -1.0, 0.0);
    let kmax = max_k.min(big_n.saturating_sub(1) / 2) as i64;
    for k in -kmax..=kmax {
        let mut e = 0.0;
        for &i in &comps {
            let mut c = Complex64::new(0.0, 0.0);
            for (sidx, ps) in p.iter().enumerate() {
                c += ps[i] * Complex64::from_polar(1.0, -2.0 * PI * k as f64 * sidx as f64 / big_n as f64);
            }
            e += (c / (big_n as f64 * scales[i])).norm_sqr();
        }
        total += e;
        // ties (a real mode's ±k) go to the positive harmonic
        if e > best_e * (1.0 + 1e-9) || ((e - best_e).abs() <= 1e-9 * e && k > best) {
            best = k;
            best_e = e;
        }
    }
    (best, if total > 0.0 { best_e / total } else { 0.0 })
}

/// The coefficient P_k = (1/N) Σ_s p_s e^{−2πiks/N} of harmonic k of a periodic record over
/// one period, every component.
pub fn harmonic_coefficients(p: &[DVector<Complex64>], k: i64) -> DVector<Complex64> {
    let big_n = p.len();
    let mut c = DVector::from_element(p.first().map_or(0, |v| v.len()), Complex64::new(0.0, 0.0));
    for (sidx, ps) in p.iter().enumerate() {
        let e = Complex64::from_polar(1.0 / big_n as f64, -2.0 * PI * k as f64 * sidx as f64 / big_n as f64);
        c += ps * e;
    }
    c
}

/// MAC of two vectors in the scaled coordinates.
fn mac(a: &DVector<Complex64>, b: &DVector<Complex64>, scales: &[f64]) -> f64 {
    let (mut ab, mut aa, mut bb) = (Complex64::new(0.0, 0.0), 0.0, 0.0);
    for i in 0..a.len() {
        let (x, y) = (a[i] / scales[i], b[i] / scales[i]);
        ab += x.conj() * y;
        aa += x.norm_sqr();
        bb += y.norm_sqr();
    }
    if aa > 0.0 && bb > 0.0 {
        ab.norm_sqr() / (aa * bb)
    } else {
        0.0
    }
}

/// The highest natural frequency [Hz] of the oscillating modes of `ms` whose multiplier over
/// `period`, e^{Re λ T}, is within [`RESOLUTION`] of the largest (those Φ(T) resolves).
fn resolved_frequency(ms: &[Mode], period: f64) -> Option<f64> {
    let top = ms.iter().map(|m| m.eigenvalue_re).fold(f64::NEG_INFINITY, f64::max);
    let floor = top + RESOLUTION.ln() / period;
    ms.iter()
        .filter(|m| !m.overdamped && m.frequency_hz > 1e-3 && m.kind != "rigid_body" && m.eigenvalue_re >= floor)
        .map(|m| m.natural_frequency_hz)
        .reduce(f64::max)
}

/// The Floquet analysis of the running orbit of a prepared machine (module doc). The machine's
/// integration is run with ρ∞ = 1 (module doc): a copy is built and initialised for it when
/// `solver.rho_inf` differs.
pub fn floquet(prep: &mut Prepared, opts: FloquetOptions) -> Result<Floquet, AnalysisError> {
    if prep.values.0.get("solver.rho_inf").copied() != Some(1.0) {
        let mut v = prep.values.clone();
        v.set("solver.rho_inf", 1.0);
        let mut own = Prepared::new(&prep.machine, &v, &prep.inputs)?;
        return floquet(&mut own, opts);
    }
    let mean = prep.linearise(About::Orbit {
        harmonics: opts.harmonics,
    })?;
    let orbit = mean.orbit.as_ref().expect("linearised about the orbit");
    let omega = prep.sim.equations().reference_speed();
    if !(omega.is_finite() && omega > 0.0) {
        return Err(AnalysisError::Input(format!(
            "a Floquet analysis needs a rotating machine (reference speed {omega} rad/s): without rotation the orbit is the static point — use modes"
        )));
    }
    let lin: &LinearSystem = &mean.lin;
    let d = lin.dim();
    if d > limits::FLOQUET_MAX_DIMENSION {
        return Err(AnalysisError::Input(format!(
            "the state space has {d} dimensions, more than the {} of a Floquet analysis (limits::FLOQUET_MAX_DIMENSION: its monodromy costs 2d + 1 periods of the time domain)",
            limits::FLOQUET_MAX_DIMENSION
        )));
    }
    let period = 2.0 * PI / omega;
    let layout = prep.sim.equations().layout();
    let mean_spectrum = eigen(&lin.state_matrix()?)?;
    let mean_modes = modes_of_spectrum(lin, &mean_spectrum, &layout)?;
    let f_c = resolved_frequency(&mean_modes, period).unwrap_or(0.0);
    let steps = match opts.steps_per_period {
        Some(s) => s,
        None => STEPS_PER_MODE_PERIOD.max((STEPS_PER_MODE_PERIOD as f64 * f_c * period).ceil() as usize),
    };
    if steps == 0 || steps > limits::FLOQUET_MAX_STEPS_PER_PERIOD {
        return Err(AnalysisError::Input(format!(
            "{steps} sub-steps per period: between 1 and {} (limits::FLOQUET_MAX_STEPS_PER_PERIOD){}",
            limits::FLOQUET_MAX_STEPS_PER_PERIOD,
            if opts.steps_per_period.is_none() {
                format!(
                    "; the automatic choice resolves the modes up to {f_c:.1} Hz with {STEPS_PER_MODE_PERIOD} sub-steps per their period over a {period:.4} s revolution — give fewer sub-steps per period (modes --floquet-steps N; the exponent error is then (|lambda| h)^2/12, reported per mode)"
                )
            } else {
                String::new()
            }
        )));
    }
    let h = period / steps as f64;
    let n = lin.n;
    let wc = omega.max(2.0 * PI * f_c).max(1.0);
    let sc = |s: f64| if s.is_finite() && s > 0.0 { s } else { 1.0 };
    let u = &lin.unknowns;
    let scales: Vec<f64> = (0..d)
        .map(|i| {
            if i < n {
                sc(u.dofs[i].scale)
            } else if i < 2 * n {
                sc(u.dofs[i - n].scale) * wc
            } else {
                sc(u.states[i - 2 * n].scale)
            }
        })
        .collect();
    let slot = lin.slot;
    let inputs = prep.inputs;
    let sim: &dyn MachineSim = prep.sim.as_ref();
    let mut x0 = orbit.samples[0].clone();
    let mut iterations = 0;
    let (phi, closure) = loop {
        iterations += 1;
        let end = run_from(sim, &x0, &inputs, h, steps)?;
        let r = state_vector(&end) - state_vector(&x0);
        let closure = (0..d).map(|i| r[i].abs() / scales[i]).fold(0.0, f64::max);
        let mut phi = DMatrix::zeros(d, d);
        for i in 0..d {
            let del = FD_STEP * scales[i];
            let mut e = DVector::zeros(d);
            e[i] = del;
            let xp = run_from(sim, &displaced(&x0, &e, slot), &inputs, h, steps)?;
            let xm = run_from(sim, &displaced(&x0, &(-&e), slot), &inputs, h, steps)?;
            phi.set_column(i, &((state_vector(&xp) - state_vector(&xm)) / (2.0 * del)));
        }
        if closure <= CLOSURE_TOL {
            break (phi, closure);
        }
        if iterations >= limits::FLOQUET_SHOOTING_MAX_ITERATIONS {
            return Err(AnalysisError::OperatingPoint(format!(
                "the periodic orbit does not close within {} shooting iterations (limits::FLOQUET_SHOOTING_MAX_ITERATIONS): x(T) - x(0) is {closure:.3e} of the unknowns' scales",
                limits::FLOQUET_SHOOTING_MAX_ITERATIONS
            )));
        }
        // (Φ − I) δx₀ = −r in scaled coordinates, pseudo-inverse
        let a = DMatrix::from_fn(d, d, |i, j| {
            (phi[(i, j)] - if i == j { 1.0 } else { 0.0 }) * scales[j] / scales[i]
        });
        let b = DVector::from_fn(d, |i, _| -r[i] / scales[i]);
        let svd = a.svd(true, true);
        let smax = svd.singular_values.max();
        let z = svd
            .solve(&b, 1e-10 * smax)
            .map_err(|e| AnalysisError::Singular(format!("Floquet shooting: {e}")))?;
        let dx = DVector::from_fn(d, |i, _| z[i] * scales[i]);
        if !dx.iter().all(|v| v.is_finite()) {
            return Err(AnalysisError::Singular(
                "Floquet shooting: the correction is not finite".into(),
            ));
        }
        x0 = displaced(&x0, &dx, slot);
    };
    // multipliers and exponents on their branches
    let e = eigen(&phi)?;
    let principal: Vec<Complex64> = e
        .values
        .iter()
        .map(|mu| {
            if mu.norm() > 0.0 {
                Ok(mu.ln() / period)
            } else {
                Err(AnalysisError::Singular("a Floquet multiplier is zero".into()))
            }
        })
        .collect::<Result<_, _>>()?;
    let radius = e.values.iter().map(|m| m.norm()).fold(0.0, f64::max);
    let resolved: Vec<bool> = e.values.iter().map(|m| m.norm() >= RESOLUTION * radius).collect();
    // continuity with the orbit-mean modes: one-to-one pairing in descending MAC
    let mut pairs = Vec::with_capacity(d * d);
    for j in 0..d {
        let vj = e.vectors.column(j).into_owned();
        for a in 0..d {
            let ua = mean_spectrum.vectors.column(a).into_owned();
            pairs.push((mac(&vj, &ua, &scales), j, a));
        }
    }
    pairs.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let (mut used_j, mut used_a) = (vec![false; d], vec![false; d]);
    let mut pair_of = vec![(0usize, 0.0f64); d];
    for (mc, j, a) in pairs {
        if !used_j[j] && !used_a[a] {
            used_j[j] = true;
            used_a[a] = true;
            pair_of[j] = (a, mc);
        }
    }
    // the branch: the dominant harmonic of p(t) = Φ(t, 0) v e^{−λ₀t} over a period
    let max_k = (f_c * period).ceil() as usize + HARMONIC_MARGIN;
    let (mut exponents, mut branches, mut rules, mut macs, mut paired, mut mean_branches, mut shares) = (
        Vec::with_capacity(d),
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::new(),
    );
    // the upper half-plane first; a conjugate partner takes −k (its p(t) is the conjugate)
    let mut order: Vec<usize> = (0..d).collect();
    order.sort_by_key(|&j| e.values[j].im < 0.0);
    let mut found: Vec<Option<(i64, f64)>> = vec![None; d];
    // the dominant harmonic's coefficients P_k of p(t) (the labels' shape)
    let mut harmonic_vectors: Vec<Option<DVector<Complex64>>> = vec![None; d];
    for &j in &order {
        if !resolved[j] {
            continue;
        }
        let mu = e.values[j];
        let partner = (mu.im < 0.0)
            .then(|| {
                (0..d).find(|&q| {
                    e.values[q].im > 0.0 && (e.values[q] - mu.conj()).norm() <= 1e-12 * mu.norm() && found[q].is_some()
                })
            })
            .flatten();
        found[j] = Some(match partner {
            Some(q) => {
                let (k, share) = found[q].expect("computed");
                harmonic_vectors[j] = harmonic_vectors[q].as_ref().map(|v| v.map(|z| z.conj()));
                (-k, share)
            }
            None => {
                let v = e.vectors.column(j).into_owned();
                let size = (0..d).map(|i| v[i].norm() / scales[i]).fold(0.0, f64::max).max(1e-300);
                let del = FD_STEP / size;
                let part = |re: bool| -> Result<Vec<DVector<f64>>, AnalysisError> {
                    let dir = DVector::from_fn(d, |i, _| if re { v[i].re } else { v[i].im } * del);
                    let p = record_from(sim, &displaced(&x0, &dir, slot), &inputs, h, steps)?;
                    let m = record_from(sim, &displaced(&x0, &(-&dir), slot), &inputs, h, steps)?;
                    Ok(p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * del)).collect())
                };
                let re = part(true)?;
                let im = if v.iter().any(|z| z.im != 0.0) {
                    Some(part(false)?)
                } else {
                    None
                };
                let traj: Vec<DVector<Complex64>> = (0..steps)
                    .map(|s_| {
                        let decay = (-principal[j] * (s_ as f64 * h)).exp();
                        DVector::from_fn(d, |i, _| {
                            Complex64::new(re[s_][i], im.as_ref().map_or(0.0, |im| im[s_][i])) * decay
                        })
                    })
                    .collect();
                let (k, share) = dominant_harmonic(&traj, n, &scales, max_k);
                harmonic_vectors[j] = Some(harmonic_coefficients(&traj, k));
                (k, share)
            }
        });
    }
    for j in 0..d {
        let (a, mc) = pair_of[j];
        let target = mean_spectrum.values[a];
        let k_mean = ((target.im - principal[j].im) / omega).round() as i64;
        let (k, share, rule) = match found[j] {
            Some((k, share)) => (k, share, BRANCH_DOMINANT),
            None => (0, 0.0, BRANCH_PRINCIPAL),
        };
        exponents.push(principal[j] + Complex64::new(0.0, k as f64 * omega));
        branches.push(k);
        rules.push(rule);
        macs.push(mc);
        paired.push(target);
        mean_branches.push(k_mean);
        shares.push(share);
    }
    Ok(Floquet {
        mean_branches,
        shares,
        harmonic_vectors,
        resolved,
        period,
        omega,
        steps_per_period: steps,
        substep: h,
        start: x0,
        shooting_iterations: iterations,
        closure,
        monodromy: phi,
        multipliers: e.values,
        exponents,
        vectors: e.vectors,
        branches,
        rules,
        macs,
        paired,
        scales,
        mean,
    })
}

impl Floquet {
    /// The named modes (one per conjugate pair, Im λ ≥ 0, sorted by natural frequency) and
    /// their Floquet data, in the same order.
    pub fn modes(&self, prep: &mut Prepared) -> Result<(Vec<Mode>, Vec<FloquetMode>), AnalysisError> {
        let layout = prep.sim.equations().layout();
        let keep: Vec<usize> = (0..self.exponents.len()).filter(|&j| self.resolved[j]).collect();
        let spectrum = Eigen {
            values: keep.iter().map(|&j| self.exponents[j]).collect(),
            vectors: DMatrix::from_fn(self.vectors.nrows(), keep.len(), |i, k| self.vectors[(i, keep[k])]),
        };
        // participation from the left eigenvectors of the whole monodromy basis
        let named = modes_of_partial_spectrum(&self.mean.lin, &spectrum, &layout, &self.vectors, &keep)?;
        // the labels from each mode's own periodic factor: the dominant harmonic's coefficients
        // P_k (the motion's strongest line e^{(λ₀ + ikω)t} P_k), not the monodromy's eigenvector
        // (the state at phase 0, real for a real multiplier: no whirl to read from it)
        let by_harmonic = Eigen {
            values: spectrum.values.clone(),
            vectors: DMatrix::from_fn(self.vectors.nrows(), keep.len(), |i, k| {
                self.harmonic_vectors[keep[k]]
                    .as_ref()
                    .map_or(self.vectors[(i, keep[k])], |v| v[i])
            }),
        };
        let relabel = modes_of_spectrum(&self.mean.lin, &by_harmonic, &layout)?;
        let ms: Vec<Mode> = named
            .into_iter()
            .zip(relabel)
            .map(|(md, h)| relabelled(md, h))
            .collect();
        let data = ms
            .iter()
            .map(|md| {
                let j = self.index_of(md);
                // reported for the listed representative (Im λ ≥ 0) of the pair
                let l = md.eigenvalue();
                let flip = (self.exponents[j] - l).norm() > (self.exponents[j].conj() - l).norm();
                let sign = if flip { -1 } else { 1 };
                let mu = if flip {
                    self.multipliers[j].conj()
                } else {
                    self.multipliers[j]
                };
                let target = self.paired[j];
                let tn = target.norm();
                FloquetMode {
                    frequency_hz: md.frequency_hz,
                    damping_ratio: md.damping_ratio,
                    multiplier_re: mu.re,
                    multiplier_im: mu.im,
                    multiplier_abs: mu.norm(),
                    branch: sign * self.branches[j],
                    branch_rule: self.rules[j],
                    dominant_share: self.shares[j],
                    mac: self.macs[j],
                    orbit_mean_branch: sign * self.mean_branches[j],
                    orbit_mean_frequency_hz: target.im.abs() / (2.0 * PI),
                    orbit_mean_damping_ratio: if tn > 0.0 { -target.re / tn } else { 0.0 },
                    step_error: (self.exponents[j].norm() * self.substep).powi(2) / 12.0,
                }
            })
            .collect();
        Ok((ms, data))
    }

    /// The index of the exponent a named mode was made from (its eigenvalue, up to the labels'
    /// rounding of zero and real eigenvalues).
    pub fn index_of(&self, md: &Mode) -> usize {
        let l = md.eigenvalue();
        (0..self.exponents.len())
            .filter(|&j| self.resolved[j])
            .min_by(|&a, &b| {
                // the exponent itself before its conjugate (a pair's two members both match)
                let dist = |x: Complex64| (x - l).norm().min((x.conj() - l).norm() + 1e-9 * l.norm());
                dist(self.exponents[a]).total_cmp(&dist(self.exponents[b]))
            })
            .unwrap_or(0)
    }

    /// Largest |μ| (the orbit is asymptotically stable when below 1 but for neutral directions).
    pub fn spectral_radius(&self) -> f64 {
        self.multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max)
    }
}

/// The mode `md` (named from the monodromy's eigenvector) with the labels of `h`, the same
/// exponent named from its dominant harmonic: class, whirl, wave number and energy shares; a
/// mode of the windings keeps its name by participation (which needs the true eigenvector and
/// its left partner).
fn relabelled(md: Mode, h: Mode) -> Mode {
    if ["field_winding", "d_damper", "q_damper", "electromechanical"].contains(&md.kind.as_str()) {
        let whirl = if md.kind == "electromechanical" {
            h.whirl
        } else {
            md.whirl.clone()
        };
        return Mode { whirl, ..md };
    }
    Mode {
        kind: h.kind,
        whirl: h.whirl,
        wave_number: h.wave_number,
        direction_rotor: h.direction_rotor,
        fixed_frame_frequency_hz: h.fixed_frame_frequency_hz,
        membrane_fraction: h.membrane_fraction,
        energy_shares: h.energy_shares,
        ..md
    }
}

/// What `modes --floquet --json` adds beside the modes (key `floquet`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct FloquetReport {
    pub period_s: f64,
    pub rotation_frequency_hz: f64,
    pub steps_per_period: usize,
    pub substep_s: f64,
    pub harmonic_balance_harmonics: usize,
    pub shooting_iterations: usize,
    /// max_i |x_i(T) − x_i(0)| / scale_i at the closed orbit.
    pub closure: f64,
    pub spectral_radius: f64,
    /// Multipliers below `resolution` × the spectral radius: modes that decay by more than
    /// that within a revolution, not listed.
    pub unresolved_multipliers: usize,
    pub resolution: f64,
    /// One per entry of `modes`, same order.
    pub modes: Vec<FloquetMode>,
}

/// The modes report about the running orbit by Floquet theory, and its Floquet data.
pub fn floquet_report(
    prep: &mut Prepared,
    opts: FloquetOptions,
) -> Result<(super::report::ModesReport, FloquetReport), AnalysisError> {
    let f = floquet(prep, opts)?;
    let (modes, data) = f.modes(prep)?;
    let operating_point = super::report::summary(prep, &f.mean)?;
    let lin = &f.mean.lin;
    let rep = super::report::ModesReport {
        machine: prep.machine.name.clone(),
        model: prep.machine.model.id(),
        f_grid: prep.inputs.f_grid,
        excitation: prep.inputs.excitation,
        speed_rad_s: lin.omega,
        speed_rpm: lin.omega * 30.0 / PI,
        frame: super::report::frame_of(prep.machine.model),
        operating_point,
        dofs: lin.n,
        states: lin.m,
        reduction: prep.equations().reduction(),
        modes,
        notices: prep.notices.iter().map(|n| n.text.clone()).collect(),
    };
    let fr = FloquetReport {
        period_s: f.period,
        rotation_frequency_hz: f.omega / (2.0 * PI),
        steps_per_period: f.steps_per_period,
        substep_s: f.substep,
        harmonic_balance_harmonics: opts.harmonics,
        shooting_iterations: f.shooting_iterations,
        closure: f.closure,
        spectral_radius: f.spectral_radius(),
        unresolved_multipliers: f.resolved.iter().filter(|r| !**r).count(),
        resolution: RESOLUTION,
        modes: data,
    };
    Ok((rep, fr))
}
