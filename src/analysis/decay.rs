//! The time-domain check of a mode: a free decay of the time-domain model about the
//! operating point, fitted.
//!
//! Two runs of the machine's own time stepping (`MachineSim::step`) from the same operating
//! point, one of them displaced along the mode, x₀ + ε Re(φ) with the rates Re(λφ) (ε small
//! against the unknowns' nonlinearity scales): their difference δx(t) removes whatever the
//! operating point does by itself (the unbalance orbit, the shape loads), leaving the free
//! motion about it. Its modal coordinate η(t) = wᵀδx(t), w the left eigenvector of the
//! linearisation for λ (inverse iteration on Aᵀ), is e^{λt} exactly for a linear time-invariant
//! model; the fit is the least-squares line through ln|η| and the unwrapped arg η over the
//! record, which gives the time domain's Re λ and Im λ along that mode. Its residual (the rms
//! deviation of ln η from the line) measures how far the time domain is from one exponential
//! (other modes, nonlinearity, periodic coefficients).
//!
//! The integration error of the stepper is part of the result: with ρ∞ = 1 the scheme is the
//! trapezoidal rule, whose eigenvalue error is ≈ (|λ|h)²/12 relative; the caller chooses the
//! step.

use super::linear::{AnalysisError, LinearSystem};
use super::modal::Mode;
use super::operating::Prepared;
use crate::solver::stepper::State;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// The fit of one free decay.
#[derive(Clone, Debug, serde::Serialize)]
pub struct DecayFit {
    /// Fitted λ (Re, Im) [1/s].
    pub eigenvalue_re: f64,
    pub eigenvalue_im: f64,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
    /// RMS deviation of ln η from the fitted line [1].
    pub residual: f64,
    pub samples: usize,
}

/// Left eigenvector w of A for λ (wᵀA = λwᵀ) by inverse iteration on Aᵀ − λ(1 + 1e-10)I.
pub fn left_eigenvector(a: &DMatrix<f64>, lambda: Complex64) -> Result<DVector<Complex64>, AnalysisError> {
    let n = a.nrows();
    let shift = lambda * Complex64::new(1.0 + 1e-10, 0.0) + Complex64::new(1e-12 * (1.0 + lambda.norm()), 0.0);
    let b = DMatrix::from_fn(n, n, |i, j| {
        Complex64::new(a[(j, i)], 0.0) - if i == j { shift } else { 0.0.into() }
    });
    let lu = b.lu();
    let mut w = DVector::from_fn(n, |i, _| {
        Complex64::new(1.0 + 0.1 * (i as f64).sin(), 0.3 * (i as f64).cos())
    });
    for _ in 0..4 {
        w = lu
            .solve(&w)
            .ok_or_else(|| AnalysisError::Singular("left eigenvector: singular shifted matrix".into()))?;
        let nm = w.norm();
        if !(nm.is_finite() && nm > 0.0) {
            return Err(AnalysisError::Singular("left eigenvector: the iteration failed".into()));
        }
        w /= Complex64::new(nm, 0.0);
    }
    Ok(w)
}

/// The state-space vector (q, q̇, y) of a state relative to the operating point.
fn relative(s: &State, p: &State) -> DVector<f64> {
    let (n, m) = (s.x.q.len(), s.y.len());
    DVector::from_fn(2 * n + m, |i, _| {
        if i < n {
            s.x.q[i] - p.x.q[i]
        } else if i < 2 * n {
            s.x.v[i - n] - p.x.v[i - n]
        } else {
            s.y[i - 2 * n] - p.y[i - 2 * n]
        }
    })
}

/// Free decay of `mode` about the operating point of `lin` over `duration` seconds in steps of
/// `h`, starting at the scaled amplitude `amplitude` (fraction of the unknowns' nonlinearity
/// scales); `prep` is the machine (its solver settings are those of the run).
pub fn free_decay(
    prep: &mut Prepared,
    lin: &LinearSystem,
    mode: &Mode,
    amplitude: f64,
    h: f64,
    duration: f64,
) -> Result<DecayFit, AnalysisError> {
    let (n, m) = (lin.n, lin.m);
    let a = lin.state_matrix()?;
    let lam = mode.eigenvalue();
    // the full right eigenvector (q, q̇ = λq, y) from the stored shape (q, y)
    let mut x = DVector::from_fn(2 * n + m, |i, _| {
        if i < n {
            mode.shape[i]
        } else if i < 2 * n {
            lam * mode.shape[i - n]
        } else {
            mode.shape[n + (i - 2 * n)]
        }
    });
    let u = &lin.unknowns;
    let sc = |s: f64| if s.is_finite() && s > 0.0 { s } else { 1.0 };
    let size = (0..n)
        .map(|i| x[i].norm() / sc(u.dofs[i].scale))
        .chain((0..m).map(|i| x[2 * n + i].norm() / sc(u.states[i].scale)))
        .fold(0.0, f64::max)
        .max(1e-300);
    x *= Complex64::new(amplitude / size, 0.0);
    let w = left_eigenvector(&a, lam)?;
    let p0 = lin.point.clone();
    let mut start = p0.clone();
    for i in 0..n {
        start.x.q[i] += x[i].re;
        start.x.v[i] += x[n + i].re;
        if Some(i) == lin.slot {
            start.theta += x[i].re;
        }
    }
    for i in 0..m {
        start.y[i] += x[2 * n + i].re;
    }
    let inputs = prep.inputs;
    let mut reference = prep.sim.clone_box();
    let run = |sim: &mut dyn crate::sim::MachineSim, s: &State| -> Result<(), AnalysisError> {
        sim.equations()
            .replace_state(s.clone())
            .map_err(|e| AnalysisError::Residual(e.to_string()))
    };
    run(reference.as_mut(), &p0)?;
    run(prep.sim.as_mut(), &start)?;
    let steps = (duration / h).round().max(4.0) as usize;
    let (mut ts, mut ln_abs, mut arg) = (Vec::new(), Vec::new(), Vec::new());
    let mut push = |t: f64, eta: Complex64, arg_prev: Option<f64>| -> f64 {
        let mut ph = eta.arg();
        if let Some(prev) = arg_prev {
            while ph - prev > std::f64::consts::PI {
                ph -= 2.0 * std::f64::consts::PI;
            }
            while ph - prev < -std::f64::consts::PI {
                ph += 2.0 * std::f64::consts::PI;
            }
        }
        ts.push(t);
        ln_abs.push(eta.norm().ln());
        arg.push(ph);
        ph
    };
    let eta_of = |s: &State, r: &State| -> Complex64 {
        let d = relative(s, r);
        w.iter().zip(d.iter()).map(|(wi, di)| wi * di).sum()
    };
    let mut prev = Some(push(0.0, eta_of(&start, &p0), None));
    for k in 1..=steps {
        reference
            .step(h, &inputs)
            .map_err(|e| AnalysisError::Residual(format!("free decay, reference run: {e}")))?;
        prep.sim
            .step(h, &inputs)
            .map_err(|e| AnalysisError::Residual(format!("free decay: {e}")))?;
        let eta = eta_of(&prep.sim.equations().state_now(), &reference.equations().state_now());
        if eta.norm() == 0.0 || !eta.norm().is_finite() {
            break;
        }
        prev = Some(push(k as f64 * h, eta, prev));
    }
    let fit = |y: &[f64]| line_fit(&ts, y);
    if ts.len() < 4 {
        return Err(AnalysisError::Residual("free decay: too few samples".into()));
    }
    let (re, r1) = fit(&ln_abs);
    let (im, r2) = fit(&arg);
    let l = Complex64::new(re, im.abs());
    Ok(DecayFit {
        eigenvalue_re: re,
        eigenvalue_im: im.abs(),
        frequency_hz: im.abs() / (2.0 * std::f64::consts::PI),
        damping_ratio: -re / l.norm(),
        residual: r1.hypot(r2),
        samples: ts.len(),
    })
}

/// Least-squares line through (t_k, y_k): its slope and the rms deviation from it.
fn line_fit(ts: &[f64], y: &[f64]) -> (f64, f64) {
    let nn = ts.len() as f64;
    let (mt, my) = (ts.iter().sum::<f64>() / nn, y.iter().sum::<f64>() / nn);
    let sxy: f64 = ts.iter().zip(y).map(|(t, y)| (t - mt) * (y - my)).sum();
    let sxx: f64 = ts.iter().map(|t| (t - mt).powi(2)).sum();
    let slope = sxy / sxx;
    let rms = (ts
        .iter()
        .zip(y)
        .map(|(t, y)| (y - my - slope * (t - mt)).powi(2))
        .sum::<f64>()
        / nn)
        .sqrt();
    (slope, rms)
}

/// Free decay of a perturbation of a periodic orbit (the time-domain check of the dominant
/// Floquet mode, [`super::floquet`]): two runs of the machine's time stepping, one from the
/// orbit's state `start` at phase 0, one from `start` displaced by Re(x) (`x` a state-space
/// vector (q, q̇, y), scaled so that its largest q or y component is `amplitude` of its
/// unknown's scale in `scales`), over `periods` periods of `steps` sub-steps; their
/// difference δx(t), projected on `w`, η(t) = wᵀδx(t).
///
/// A mode of a large orbit may decay by orders of magnitude within one revolution (the Paper
/// A rig at ε ≈ 0.7: 1e-5 per revolution), below the noise of the difference of two runs
/// after a few revolutions. So at the end of every period the perturbation is rescaled to
/// `amplitude` (the perturbed run restarted at the reference state plus c·δx, c > 0, its
/// direction and the phase of η kept; ln c added back to the record) — the renormalised
/// separation of two trajectories that measures Lyapunov exponents [BGGS80]. The periods
/// single out the slowest-decaying Floquet solution e^{λt}p(t) (p periodic) from any start:
/// the others shrink relative to it by their multipliers' ratio per period. Its record at
/// the whole periods t = kT (k = `skip`…`periods`, where p repeats) is fitted by lines in
/// ln|η| (slope Re λ) and arg η (each period's increment the principal angle: slope Im λ₀,
/// known modulo ω = 2π/T); the residual is the rms deviation of those samples from the lines.
/// The line of the motion: δx(t)e^{−λ₀t} over the last period, its dominant harmonic k among
/// |k| ≤ `max_k` ([`super::floquet::dominant_harmonic`]), gives Im λ = Im λ₀ + kω — the
/// frequency of the largest line of the decaying motion.
///
/// A real perturbation of an oscillating mode carries the solution and its conjugate, whose
/// multipliers μ, μ̄ have the same modulus: the repeated periods do not separate them. A
/// projection `w` orthogonal to the conjugate (the left eigenvector of the monodromy) sees one
/// exponential ([`OrbitDecay::single`]); any other projection sees both, and the stroboscopic
/// record obeys the real two-term recurrence η_{k+2} = 2 Re μ η_{k+1} − |μ|² η_k, fitted by
/// least squares ([`OrbitDecay::pair`], Prony's method for one pair).
#[allow(clippy::too_many_arguments)]
pub fn orbit_decay(
    prep: &mut Prepared,
    start: &State,
    x: &DVector<Complex64>,
    w: &DVector<Complex64>,
    scales: &[f64],
    amplitude: f64,
    period: f64,
    steps: usize,
    periods: usize,
    skip: usize,
    max_k: usize,
) -> Result<OrbitDecay, AnalysisError> {
    let (n, m) = (start.x.q.len(), start.y.len());
    let size_of = |v: &DVector<f64>| -> f64 {
        (0..n)
            .chain(2 * n..2 * n + m)
            .map(|i| v[i].abs() / scales[i])
            .fold(0.0, f64::max)
    };
    let mut dx = DVector::from_fn(2 * n + m, |i, _| x[i].re);
    dx *= amplitude / size_of(&dx).max(1e-300);
    let slot = prep.sim.equations().rotor_slot();
    let inputs = prep.inputs;
    let mut reference = prep.sim.clone_box();
    let mut run = prep.sim.clone_box();
    let set = |sim: &mut dyn crate::sim::MachineSim, s: &State| -> Result<(), AnalysisError> {
        sim.equations()
            .replace_state(s.clone())
            .map_err(|e| AnalysisError::Residual(format!("orbit decay: {e}")))
    };
    set(reference.as_mut(), start)?;
    set(run.as_mut(), &super::floquet::displaced(start, &dx, slot))?;
    let eta_of = |d: &DVector<f64>| -> Complex64 { w.iter().zip(d.iter()).map(|(wi, di)| wi * di).sum() };
    let h = period / steps as f64;
    let mut e_prev = eta_of(&dx);
    if e_prev.norm() == 0.0 {
        return Err(AnalysisError::Residual(
            "orbit decay: the start has no component along the projection".into(),
        ));
    }
    // ln|η| of the record without the rescalings, and the stroboscopic phase
    let (mut ln_scale, mut phase) = (0.0, e_prev.arg());
    let (mut ts, mut ln_abs, mut arg) = (Vec::new(), Vec::new(), Vec::new());
    if skip == 0 {
        ts.push(0.0);
        ln_abs.push(e_prev.norm().ln());
        arg.push(phase);
    }
    let mut last: Vec<DVector<f64>> = Vec::with_capacity(steps);
    let mut ratios: Vec<Complex64> = Vec::with_capacity(periods);
    for k in 1..=periods {
        last.clear();
        for _ in 0..steps {
            last.push(relative(
                &run.equations().state_now(),
                &reference.equations().state_now(),
            ));
            reference
                .step(h, &inputs)
                .map_err(|e| AnalysisError::Residual(format!("orbit decay, reference run: {e}")))?;
            run.step(h, &inputs)
                .map_err(|e| AnalysisError::Residual(format!("orbit decay: {e}")))?;
        }
        let r = reference.equations().state_now().into_owned();
        let d = relative(&run.equations().state_now(), &r);
        let eta = eta_of(&d);
        if eta.norm() == 0.0 || !eta.norm().is_finite() {
            return Err(AnalysisError::Residual(format!(
                "orbit decay: the perturbation vanished in period {k}"
            )));
        }
        phase += (eta / e_prev).arg();
        if k >= skip {
            ratios.push(eta / e_prev);
            ts.push(k as f64 * period);
            ln_abs.push(eta.norm().ln() + ln_scale);
            arg.push(phase);
        }
        // rescale the perturbation to the amplitude (direction and phase kept)
        let c = amplitude / size_of(&d).max(1e-300);
        ln_scale -= c.ln();
        e_prev = eta * c;
        if k < periods {
            set(run.as_mut(), &super::floquet::displaced(&r, &(d * c), slot))?;
        }
    }
    if ts.len() < 3 {
        return Err(AnalysisError::Residual(
            "orbit decay: fewer than three periods to fit".into(),
        ));
    }
    let (re, r1) = line_fit(&ts, &ln_abs);
    let (im0, r2) = line_fit(&ts, &arg);
    let omega = 2.0 * std::f64::consts::PI / period;
    // the line of the motion: the dominant harmonic of δx(t)e^{−λ₀t} over the last period
    let branch = |l0: Complex64| -> i64 {
        let traj: Vec<DVector<Complex64>> = last
            .iter()
            .enumerate()
            .map(|(s, v)| {
                let f = (-l0 * (s as f64 * h)).exp();
                v.map(|x| f * x)
            })
            .collect();
        super::floquet::dominant_harmonic(&traj, n, scales, max_k).0
    };
    let fit_of = |re: f64, im0: f64, residual: f64, samples: usize| -> DecayFit {
        let im = im0 + branch(Complex64::new(re, im0)) as f64 * omega;
        let l = Complex64::new(re, im.abs());
        DecayFit {
            eigenvalue_re: re,
            eigenvalue_im: im.abs(),
            frequency_hz: im.abs() / (2.0 * std::f64::consts::PI),
            damping_ratio: -re / l.norm(),
            residual,
            samples,
        }
    };
    let single = fit_of(re, im0, r1.hypot(r2), ts.len());
    // the conjugate pair: η_{k+2} = p η_{k+1} − q η_k (p = 2 Re μ, q = |μ|², real), i.e.
    // ρ_{k+1}ρ_{k+2} = p ρ_{k+1} − q in the ratios ρ_k = η_k/η_{k−1}, by least squares in
    // units of the mean |ρ|
    let sc = ratios.iter().map(|r| r.norm()).sum::<f64>() / ratios.len() as f64;
    let rr: Vec<Complex64> = ratios.iter().map(|r| r / sc).collect();
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let rows: Vec<([f64; 2], f64)> = rr
        .windows(2)
        .flat_map(|w| {
            let rhs = w[0] * w[1];
            [([w[0].re, -1.0], rhs.re), ([w[0].im, 0.0], rhs.im)]
        })
        .collect();
    for (a, b) in &rows {
        a11 += a[0] * a[0];
        a12 += a[0] * a[1];
        a22 += a[1] * a[1];
        b1 += a[0] * b;
        b2 += a[1] * b;
    }
    let det = a11 * a22 - a12 * a12;
    if !(det.abs() > 1e-300) || rows.len() < 4 {
        return Err(AnalysisError::Residual("orbit decay: the pair fit is singular".into()));
    }
    let (pp, qq) = ((b1 * a22 - b2 * a12) / det, (a11 * b2 - a12 * b1) / det);
    let pres = (rows
        .iter()
        .map(|(a, b)| (a[0] * pp + a[1] * qq - b).powi(2))
        .sum::<f64>()
        / rows.len() as f64)
        .sqrt();
    let disc = qq - 0.25 * pp * pp;
    let mu = if disc > 0.0 {
        Complex64::new(0.5 * pp, disc.sqrt())
    } else {
        Complex64::new(0.5 * pp + 0.5 * pp.signum() * (-4.0 * disc).sqrt(), 0.0)
    } * sc;
    let l0 = mu.ln() / period;
    let pair = fit_of(l0.re, l0.im, pres, ratios.len());
    Ok(OrbitDecay { single, pair })
}

/// The fits of [`orbit_decay`].
#[derive(Clone, Debug, serde::Serialize)]
pub struct OrbitDecay {
    /// One exponential: lines through ln|η| and arg η at the whole periods (exact when `w` is
    /// the mode's left eigenvector of the monodromy, orthogonal to the conjugate solution).
    pub single: DecayFit,
    /// A conjugate pair μ, μ̄: the real recurrence of the stroboscopic record (any projection
    /// `w`; the real perturbation carries both solutions of the pair).
    pub pair: DecayFit,
}
