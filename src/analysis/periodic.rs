//! The steady periodic orbit of a machine by harmonic balance on the time-domain equations.
//!
//! At constant reference speed ω (the stator field's, or the rig's imposed speed) the loads
//! that turn relative to the equations' frame — the unbalance in the stator frame, the shapes,
//! the static eccentricity on the rim's hub axes, the N-pad pattern of the films — are periodic
//! in the reference angle τ = Θ − ψ. The orbit is expanded in the harmonics of τ,
//!
//! q(τ) = Re Σ_{k=0}^{K} Q̂_k e^{ik(τ−τ₀)},  q̇ = Re Σ ikω Q̂_k e^{ik(τ−τ₀)},  q̈ = Re Σ −(kω)² Q̂_k e^{ik(τ−τ₀)}
//!
//! (likewise the first-order states y, ẏ; Q̂₀ real), and the residual R of the stepper
//! ([`crate::sim::equations::Equations`]) is sampled at N ≥ 2K + 1 angles of a revolution
//! (Θ = τ + ψ(τ) with the lead of the rotor slot) and transformed: R̂₀ = (1/N) Σ R_j,
//! R̂_k = (2/N) Σ R_j e^{−ikφ_j} (the alternating frequency–time method). The harmonics are
//! found by the iteration Z_k δQ̂_k = −R̂_k, Z_k = K − (kω)²M + ikωC (+ F + ikωE) the dynamic
//! stiffness of the rotor-angle-mean tangent ([`LinearSystem::harmonic`]), from the static
//! operating point ([`super::operating`]): exact in one iteration for linear laws (the
//! classical harmonic solution of the unbalance and shape response), a linearly converging
//! one for the nonlinear laws, whose tangent is taken again as the mean along the current
//! orbit whenever the iteration contracts slowly. Bounded by
//! [`limits::HARMONIC_BALANCE_MAX_ITERATIONS`]; the orbit is accepted when every harmonic's
//! correction is below 1e-10 of its unknown's nonlinearity scale.
//!
//! The truncation: harmonics above K are left out (the time domain keeps them all); the
//! default K (`orbit --harmonics`) keeps the pole-passing orders of the shape loads of the
//! presets. A rotor without synchronising torque whose speed changes (Ω̇ ≠ 0) has no periodic
//! orbit and is refused; with Ω̇ = 0 its free lead is held.

use super::linear::{jacobian, AnalysisError, LinearSystem};
use crate::limits;
use crate::sim::equations::Equations;
use crate::solver::stepper::{Point, State};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use std::f64::consts::PI;

/// A periodic orbit: its harmonics and its samples over one revolution of the reference angle.
#[derive(Clone, Debug)]
pub struct PeriodicOrbit {
    /// Reference speed ω [rad/s].
    pub omega: f64,
    /// Q̂_k (q, then y) for k = 0…K.
    pub harmonics: Vec<DVector<Complex64>>,
    /// The states at φ_j = 2πj/N after the reference angle of the operating point.
    pub samples: Vec<State>,
    pub iterations: usize,
    /// Largest scaled correction of the last iteration.
    pub correction: f64,
}

/// Evaluate the harmonics at phase φ into a state (base: the operating point's t, Θ, slip, Ω̇).
pub fn state_at_phase(
    base: &State,
    x: &[DVector<Complex64>],
    n: usize,
    omega: f64,
    phi: f64,
    slot: Option<usize>,
) -> State {
    let m = x[0].len() - n;
    let mut s = base.clone();
    s.x.q.fill(0.0);
    for (i, v) in s.x.v.iter_mut().enumerate() {
        *v = if Some(i) == slot { base.x.v[i] } else { 0.0 };
    }
    for (i, a) in s.x.a.iter_mut().enumerate() {
        *a = if Some(i) == slot { base.x.a[i] } else { 0.0 };
    }
    s.y.fill(0.0);
    s.yd.fill(0.0);
    for (k, xk) in x.iter().enumerate() {
        let w = k as f64 * omega;
        let e = Complex64::from_polar(1.0, k as f64 * phi);
        let de = e * Complex64::new(0.0, w);
        let dde = e * Complex64::new(-w * w, 0.0);
        for i in 0..n {
            s.x.q[i] += (xk[i] * e).re;
            s.x.v[i] += (xk[i] * de).re;
            s.x.a[i] += (xk[i] * dde).re;
        }
        for i in 0..m {
            s.y[i] += (xk[n + i] * e).re;
            s.yd[i] += (xk[n + i] * de).re;
        }
    }
    let psi0 = slot.map_or(0.0, |k| base.x.q[k]);
    let psi = slot.map_or(0.0, |k| s.x.q[k]);
    s.theta = base.theta + phi + (psi - psi0);
    if omega > 0.0 {
        s.t = base.t + phi / omega;
    }
    s
}

/// The harmonics R̂_k of the residual sampled along the orbit.
pub fn residual_harmonics(
    sys: &mut dyn Equations,
    samples: &[State],
    order: usize,
) -> Result<Vec<DVector<Complex64>>, AnalysisError> {
    let nsamp = samples.len();
    let rows = samples[0].x.q.len() + samples[0].y.len();
    let mut out = vec![DVector::<Complex64>::zeros(rows); order + 1];
    for (j, s) in samples.iter().enumerate() {
        let p = Point {
            t: s.t,
            theta: s.theta,
            omega_ref: sys.reference_speed(),
            u: sys.inputs_at(s.t),
            q: s.x.q.clone(),
            v: s.x.v.clone(),
            a: s.x.a.clone(),
            y: s.y.clone(),
            yd: s.yd.clone(),
        };
        let r = sys.residual(&p).map_err(AnalysisError::Residual)?;
        let phi = 2.0 * PI * j as f64 / nsamp as f64;
        for (k, o) in out.iter_mut().enumerate() {
            let w = if k == 0 { 1.0 } else { 2.0 } / nsamp as f64;
            let e = Complex64::from_polar(w, -(k as f64) * phi);
            for i in 0..rows {
                o[i] += e * r[i];
            }
        }
    }
    // the mean is real
    for z in out[0].iter_mut() {
        z.im = 0.0;
    }
    Ok(out)
}

/// The mean tangent along the samples (the Jacobian averaged over the orbit), as a linear system.
pub fn orbit_tangent(sys: &mut dyn Equations, samples: &[State], base: &State) -> Result<LinearSystem, AnalysisError> {
    let mut lin = LinearSystem::at(sys, base)?;
    let (n, m) = (lin.n, lin.m);
    let rows = n + m;
    let mut j = DMatrix::zeros(rows, 3 * n + 2 * m);
    for s in samples {
        j += jacobian(sys, s)?.0 / samples.len() as f64;
    }
    lin.stiffness = j.view((0, 0), (rows, n)).into_owned();
    lin.damping = j.view((0, n), (rows, n)).into_owned();
    lin.mass = j.view((0, 2 * n), (rows, n)).into_owned();
    lin.f = j.view((0, 3 * n), (rows, m)).into_owned();
    lin.e = j.view((0, 3 * n + m), (rows, m)).into_owned();
    lin.angle_averaged = true;
    Ok(lin)
}

/// The harmonics k = 0…`order` of a revolution sampled at N equal phases (q, then y).
pub fn harmonics_of(samples: &[State], order: usize) -> Vec<DVector<Complex64>> {
    let nsamp = samples.len();
    let (n, m) = (samples[0].x.q.len(), samples[0].y.len());
    let mut out = vec![DVector::<Complex64>::zeros(n + m); order + 1];
    for (j, s) in samples.iter().enumerate() {
        let phi = 2.0 * PI * j as f64 / nsamp as f64;
        for (k, o) in out.iter_mut().enumerate() {
            let w = if k == 0 { 1.0 } else { 2.0 } / nsamp as f64;
            let e = Complex64::from_polar(w, -(k as f64) * phi);
            for i in 0..n {
                o[i] += e * s.x.q[i];
            }
            for i in 0..m {
                o[n + i] += e * s.y[i];
            }
        }
    }
    for z in out[0].iter_mut() {
        z.im = 0.0;
    }
    out
}

/// Scaled size of a set of harmonics of the residual (each row by its largest harmonic over the
/// start's, so that rows of different units weigh alike).
fn residual_size(rh: &[DVector<Complex64>], weights: &[f64]) -> f64 {
    rh.iter()
        .map(|r| r.iter().zip(weights).map(|(z, w)| z.norm_sqr() * w * w).sum::<f64>())
        .sum::<f64>()
        .sqrt()
}

/// The periodic orbit about the static operating point `point` (with its linearisation `lin`)
/// in `order` harmonics and `nsamp` samples per revolution (module doc), from the harmonics
/// `guess` (e.g. of a revolution of the time domain; `None`: the static point).
#[allow(clippy::too_many_arguments)]
pub fn periodic_orbit(
    sys: &mut dyn Equations,
    point: &State,
    lin: &LinearSystem,
    order: usize,
    nsamp: usize,
    free_rotor: bool,
    guess: Option<Vec<DVector<Complex64>>>,
) -> Result<PeriodicOrbit, AnalysisError> {
    let (n, m) = (lin.n, lin.m);
    let omega = sys.reference_speed();
    let slot = sys.rotor_slot();
    if order > limits::HARMONIC_BALANCE_MAX_ORDER {
        return Err(AnalysisError::Input(format!(
            "{order} harmonics: at most {} (limits::HARMONIC_BALANCE_MAX_ORDER)",
            limits::HARMONIC_BALANCE_MAX_ORDER
        )));
    }
    if nsamp < 2 * order + 1 {
        return Err(AnalysisError::Input(format!(
            "{nsamp} samples per revolution cannot resolve {order} harmonics (need at least {})",
            2 * order + 1
        )));
    }
    if free_rotor {
        if let Some(k) = slot {
            if point.x.a[k].abs() > 0.0 {
                return Err(AnalysisError::OperatingPoint(format!(
                    "no periodic orbit: without synchronising torque the rotor accelerates (dOmega/dt = {:.4e} rad/s^2 at {:.4} rad/s)",
                    point.x.a[k],
                    lin.omega
                )));
            }
        }
    }
    let mut x: Vec<DVector<Complex64>> = match guess {
        Some(g) if g.len() == order + 1 && g.iter().all(|v| v.len() == n + m) => g,
        _ => {
            let mut x = vec![DVector::zeros(n + m); order + 1];
            for (xi, qi) in x[0].iter_mut().zip(point.x.q.iter()) {
                *xi = Complex64::new(*qi, 0.0);
            }
            for i in 0..m {
                x[0][n + i] = Complex64::new(point.y[i], 0.0);
            }
            x
        }
    };
    let u = sys.unknowns();
    let sc = |s: f64| if s.is_finite() && s > 0.0 { s } else { 1.0 };
    let scale: Vec<f64> = u
        .dofs
        .iter()
        .map(|d| sc(d.scale))
        .chain(u.states.iter().map(|d| sc(d.scale)))
        .collect();
    // held unknowns: a free rotor's lead
    let held: Vec<usize> = if free_rotor {
        slot.into_iter().collect()
    } else {
        Vec::new()
    };
    let phases: Vec<f64> = (0..nsamp).map(|j| 2.0 * PI * j as f64 / nsamp as f64).collect();
    let sample = |x: &[DVector<Complex64>]| -> Vec<State> {
        phases
            .iter()
            .map(|&ph| state_at_phase(point, x, n, omega, ph, slot))
            .collect()
    };
    // residual harmonics of an orbit, or None when a sample is outside the model's validity
    let evaluate = |sys: &mut dyn Equations, x: &[DVector<Complex64>]| -> Option<Vec<DVector<Complex64>>> {
        let ss = sample(x);
        let _ = sys.admissible(&ss[0]);
        let rh = residual_harmonics(sys, &ss, order).ok()?;
        ss.iter().all(|s| sys.admissible(s).is_ok()).then_some(rh)
    };
    // row weights: 1 / (the row's stiffness scale × its unknown's scale)
    let weights: Vec<f64> = (0..n + m)
        .map(|i| {
            let row = lin
                .stiffness
                .row(i)
                .amax()
                .max(lin.mass.row(i).amax() * omega * omega)
                .max(1e-300);
            1.0 / (row * scale[i.min(scale.len() - 1)])
        })
        .collect();
    let mut rh = evaluate(sys, &x).ok_or_else(|| {
        AnalysisError::OperatingPoint(
            "periodic orbit: the starting orbit leaves the model's validity (bearing map, air gap)".into(),
        )
    })?;
    let mut tangent = lin.clone();
    let mut factors: Vec<Option<nalgebra::LU<Complex64, nalgebra::Dyn, nalgebra::Dyn>>> = vec![None; order + 1];
    let mut last = f64::INFINITY;
    let mut retangent_at = 0usize;
    for it in 1..=limits::HARMONIC_BALANCE_MAX_ITERATIONS {
        let mut dx = Vec::with_capacity(order + 1);
        let mut size: f64 = 0.0;
        for k in 0..=order {
            if factors[k].is_none() {
                let mut z = tangent.dynamic_stiffness(k as f64 * omega);
                for &h in &held {
                    z.row_mut(h).fill(Complex64::new(0.0, 0.0));
                    z.column_mut(h).fill(Complex64::new(0.0, 0.0));
                    z[(h, h)] = Complex64::new(1.0, 0.0);
                }
                factors[k] = Some(z.lu());
            }
            let mut rhs = -&rh[k];
            for &h in &held {
                rhs[h] = Complex64::new(0.0, 0.0);
            }
            let mut d = factors[k]
                .as_ref()
                .and_then(|lu| lu.solve(&rhs))
                .filter(|d| d.iter().all(|z| z.re.is_finite() && z.im.is_finite()))
                .ok_or_else(|| {
                    AnalysisError::Singular(format!(
                        "periodic orbit: the dynamic stiffness of harmonic {k} ({:.5} Hz) is singular (an undamped resonance or a free rigid-body motion)",
                        k as f64 * omega / (2.0 * PI)
                    ))
                })?;
            if k == 0 {
                for z in d.iter_mut() {
                    z.im = 0.0;
                }
            }
            for i in 0..n + m {
                size = size.max(d[i].norm() / scale[i]);
            }
            dx.push(d);
        }
        if std::env::var("HB_DEBUG").is_ok() {
            eprintln!(
                "HB it {it} size {size:.3e} residual {:.3e}",
                residual_size(&rh, &weights)
            );
        }
        if size <= 1e-10 {
            return Ok(PeriodicOrbit {
                omega,
                samples: sample(&x),
                harmonics: x,
                iterations: it,
                correction: size,
            });
        }
        // damped step: halved while an orbit sample leaves the model's validity or the
        // residual grows
        let r0 = residual_size(&rh, &weights);
        let mut step = 1.0;
        let mut taken = None;
        for _ in 0..=limits::LINE_SEARCH_HALVINGS {
            let trial: Vec<DVector<Complex64>> = x
                .iter()
                .zip(&dx)
                .map(|(a, d)| a + d * Complex64::new(step, 0.0))
                .collect();
            if let Some(r) = evaluate(sys, &trial) {
                if residual_size(&r, &weights) <= r0 || size * step <= 1e-8 {
                    taken = Some((trial, r));
                    break;
                }
            }
            step *= 0.5;
        }
        let Some((xt, rt)) = taken else {
            return Err(AnalysisError::OperatingPoint(format!(
                "no periodic orbit: no step of the harmonic balance stays inside the model's validity (bearing map, air gap) and reduces the residual (iteration {it})"
            )));
        };
        x = xt;
        rh = rt;
        let taken_size = size * step;
        // slow contraction or a damped step: the mean tangent along the current orbit
        if (step < 1.0 || taken_size > 0.25 * last) && it > retangent_at {
            tangent = orbit_tangent(sys, &sample(&x), point)?;
            factors.iter_mut().for_each(|f| *f = None);
            retangent_at = it;
        }
        last = taken_size;
    }
    Err(AnalysisError::OperatingPoint(format!(
        "no periodic orbit within {} harmonic-balance iterations (limits::HARMONIC_BALANCE_MAX_ITERATIONS): last scaled correction {last:.3e}",
        limits::HARMONIC_BALANCE_MAX_ITERATIONS
    )))
}
