//! Steady harmonic response of the linearised time-domain equations to the loads that turn with
//! the rotor (`hydrogenerator harmonic`), on every machine the time domain runs.
//!
//! About the static operating point z₀ = (q₀, y₀) ([`super::operating`]: the rotor-angle mean of
//! the residual R of the stepper set to zero) the residual still depends on the reference angle
//! τ through the loads that turn relative to the equations' frame (unbalance in the stator frame,
//! rotor and stator shapes, the N-pad pattern of tilting pads, static eccentricity on the rim's
//! hub axes). Its harmonics at z₀, sampled at N ≥ 2K + 1 angles of a revolution,
//!
//! R̂₀ = (1/N) Σ R(τ_j; z₀) = 0,  R̂_k = (2/N) Σ R(τ_j; z₀) e^{−ikτ_j},
//!
//! are the forcing of the linearised equations ([`super::linear::LinearSystem`]), answered
//! harmonic by harmonic by the dynamic stiffness of the rotor-angle-mean tangent,
//!
//! [K − (kω)²M + ikωC, F + ikωE] Ẑ_k = −R̂_k,  z(τ) = z₀ + Re Σ_{k≥1} Ẑ_k e^{ikτ}
//!
//! (the first step of the harmonic balance of [`super::periodic`] from the static point: the
//! classical harmonic solution [G2, eqs. 3.12–3.14] with every law of the time domain linearised
//! about z₀). A rotor lead without synchronising torque is held, as in the harmonic balance.
//! The response is reported as the time domain reports it: the machine's outputs (rotor centre
//! x, y and tilt θx, θy in the stator frame, [`crate::sim::Outputs`]) along z(τ) at the N
//! angles, and their Fourier coefficients of orders 0…K in the reference angle — on the rim,
//! whose hub axes turn with the rotor, a hub harmonic k appears at the stator-frame orders
//! k ± 1, so the equations' harmonics are solved up to K + 1.
//!
//! Exact for linear laws (then z(τ) is the settled time-domain orbit); for nonlinear laws (the
//! films of tilting pads, the Maxwell stress) the error is of higher order in the amplitude of
//! the motion about z₀ (the films' forces about a centred journal are odd in the displacement:
//! a cubic error, a relative difference of second order, docs/analysis.md), with the coupling
//! of that motion with the Θ-dependence of the tangent (the periodic part of the Jacobian,
//! which the harmonic balance and Floquet analysis keep). `nonlinear_residual` measures it.

use super::linear::{AnalysisError, LinearSystem};
use super::operating::{About, Linearised, Prepared};
use super::periodic::{residual_harmonics, state_at_phase};
use crate::limits;
use crate::solver::stepper::State;
use nalgebra::DVector;
use num_complex::Complex64;
use std::f64::consts::PI;

/// One order of the stator-frame response.
#[derive(Clone, Debug, PartialEq)]
pub struct OrderResponse {
    /// Order k: frequency k·ω.
    pub order: u32,
    /// Fourier coefficients of (x, y, θx, θy) [m, rad]: Re(ẑ e^{ikτ}), the mean for k = 0.
    pub response: [Complex64; 4],
}

/// The linearised harmonic response.
#[derive(Clone, Debug)]
pub struct HarmonicResponse {
    /// Reference speed ω [rad/s] (stator field or the rig's drive).
    pub omega: f64,
    pub samples: usize,
    /// Orders 0…K of the outputs.
    pub orders: Vec<OrderResponse>,
    /// Harmonics Ẑ_k of the equations' unknowns (q, then y), k = 0 the operating point.
    pub unknowns: Vec<DVector<Complex64>>,
    /// The states z(τ_j) at the N angles τ_j = 2πj/N after the operating point's.
    pub states: Vec<State>,
    /// How far the response is from solving the nonlinear equations: the residual's harmonics
    /// k ≥ 1 along z(τ) relative to those of the forcing at z₀, ‖R̂(z)‖ / ‖R̂(z₀)‖ (0 for linear
    /// laws up to round-off, and when the forcing is round-off: below 1e-9 of the static load
    /// ‖K̄ q₀‖). Of the order of the response's error: a large value says the orbit is the
    /// harmonic balance's (`orbit`), not the linearisation's.
    pub nonlinear_residual: f64,
}

/// The harmonic response of the machine `prep` up to order `kmax` with `samples` angles per
/// revolution (module doc), with the linearisation it was computed on.
pub fn harmonic_response(
    prep: &mut Prepared,
    kmax: u32,
    samples: usize,
) -> Result<(Linearised, HarmonicResponse), AnalysisError> {
    let need = 2 * kmax as usize + 1;
    if samples < need {
        return Err(AnalysisError::Input(format!(
            "need at least 2K+1 = {need} samples per revolution, got {samples}"
        )));
    }
    if kmax as usize > limits::HARMONIC_BALANCE_MAX_ORDER {
        return Err(AnalysisError::Input(format!(
            "{kmax} harmonics: at most {} (limits::HARMONIC_BALANCE_MAX_ORDER)",
            limits::HARMONIC_BALANCE_MAX_ORDER
        )));
    }
    let l = prep.linearise(About::Static)?;
    let lin: &LinearSystem = &l.lin;
    let (n, m) = (lin.n, lin.m);
    let point = &l.point.state;
    let sys = prep.equations();
    let omega = sys.reference_speed();
    if !(omega.is_finite() && omega > 0.0) {
        return Err(AnalysisError::Input(format!(
            "the harmonic response needs a turning rotor (reference speed {omega} rad/s)"
        )));
    }
    let slot = sys.rotor_slot();
    // the equations' harmonics: one more than the outputs' on the rim's turning hub axes,
    // within what the samples resolve
    let order = (kmax as usize + 1).min((samples - 1) / 2);
    let mut x = vec![DVector::<Complex64>::zeros(n + m); order + 1];
    for i in 0..n {
        x[0][i] = Complex64::new(point.x.q[i], 0.0);
    }
    for i in 0..m {
        x[0][n + i] = Complex64::new(point.y[i], 0.0);
    }
    let phases: Vec<f64> = (0..samples).map(|j| 2.0 * PI * j as f64 / samples as f64).collect();
    let at_point: Vec<State> = phases
        .iter()
        .map(|&ph| state_at_phase(point, &x[..1], n, omega, ph, slot))
        .collect();
    let rh = residual_harmonics(sys, &at_point, order)?;
    let held: Option<usize> = if l.point.free_rotor { slot } else { None };
    for k in 1..=order {
        let mut z = lin.dynamic_stiffness(k as f64 * omega);
        let mut rhs = -&rh[k];
        if let Some(h) = held {
            z.row_mut(h).fill(Complex64::new(0.0, 0.0));
            z.column_mut(h).fill(Complex64::new(0.0, 0.0));
            z[(h, h)] = Complex64::new(1.0, 0.0);
            rhs[h] = Complex64::new(0.0, 0.0);
        }
        x[k] = z
            .lu()
            .solve(&rhs)
            .filter(|d| d.iter().all(|z| z.re.is_finite() && z.im.is_finite()))
            .ok_or_else(|| {
                AnalysisError::Singular(format!(
                    "the dynamic stiffness of harmonic {k} ({:.5} Hz) is singular (an undamped resonance or a free rigid-body motion)",
                    k as f64 * omega / (2.0 * PI)
                ))
            })?;
    }
    let states: Vec<State> = phases
        .iter()
        .map(|&ph| state_at_phase(point, &x, n, omega, ph, slot))
        .collect();
    let along = residual_harmonics(sys, &states, order)?;
    let size = |r: &[DVector<Complex64>]| r[1..].iter().map(|v| v.norm_squared()).sum::<f64>().sqrt();
    let (forcing, left) = (size(&rh), size(&along));
    let static_load = (&lin.stiffness * &point.x.q).norm();
    let nonlinear_residual = if forcing > 1e-9 * static_load && forcing > 0.0 {
        left / forcing
    } else {
        0.0
    };
    // the outputs along the response, and their Fourier coefficients in τ
    let mut orders: Vec<OrderResponse> = (0..=kmax)
        .map(|k| OrderResponse {
            order: k,
            response: [Complex64::new(0.0, 0.0); 4],
        })
        .collect();
    for (j, s) in states.iter().enumerate() {
        let o = prep.outputs_at(s)?;
        let v = [o.shaft_x, o.shaft_y, o.shaft_theta_x, o.shaft_theta_y];
        for h in orders.iter_mut() {
            let w = if h.order == 0 { 1.0 } else { 2.0 } / samples as f64;
            let e = Complex64::from_polar(w, -(h.order as f64) * phases[j]);
            for (c, x) in h.response.iter_mut().zip(v) {
                *c += e * x;
            }
        }
    }
    Ok((
        l,
        HarmonicResponse {
            omega,
            samples,
            orders,
            unknowns: x,
            states,
            nonlinear_residual,
        },
    ))
}

impl HarmonicResponse {
    /// The forward and backward synchronous whirl of the rotor centre, the coefficients of
    /// e^{±iτ} in x + iy: (X̂₁ ± iŶ₁)/2 … as (forward, backward) [m].
    pub fn synchronous_whirl(&self) -> (Complex64, Complex64) {
        let Some(h) = self.orders.get(1) else {
            return (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        };
        let i = Complex64::new(0.0, 1.0);
        let (x, y) = (h.response[0], h.response[1]);
        ((x + i * y) * 0.5, (x - i * y).conj() * 0.5)
    }

    /// The rotor centre (x, y) at reference angle τ after the operating point's [m].
    pub fn centre_at(&self, tau: f64) -> (f64, f64) {
        let (mut x, mut y) = (0.0, 0.0);
        for h in &self.orders {
            let e = Complex64::from_polar(1.0, h.order as f64 * tau);
            x += (h.response[0] * e).re;
            y += (h.response[1] * e).re;
        }
        (x, y)
    }
}
