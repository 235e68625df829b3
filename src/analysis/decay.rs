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
        let eta = eta_of(prep.sim.equations().state_now(), reference.equations().state_now());
        if eta.norm() == 0.0 || !eta.norm().is_finite() {
            break;
        }
        prev = Some(push(k as f64 * h, eta, prev));
    }
    let fit = |y: &[f64]| -> (f64, f64) {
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
    };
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
