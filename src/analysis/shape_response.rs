//! Steady response of the rigid 4-DOF machine to the magnetic loads of its shape deviations,
//! by the state-vector method ([G2, ch. 2.3 and 3.2, eqs. 2.35–2.37, 3.10–3.14]).
//!
//! 1. The load of the shapes on the centred rotor, Q(Θ) at N rotor positions over one
//!    revolution (the active magnetic model; [`RigidMagnetics::force`] at q = 0).
//! 2. Its DFT: Q(Θ) = Re Σ_{k=0}^{K} Q̂_k e^{ikΘ}, Q̂_0 = (1/N) Σ Q_j,
//!    Q̂_k = (2/N) Σ Q_j e^{−ikΘ_j} ([G2, eq. 2.35]); [G2] keeps K = 36. Only multiples of the
//!    speed occur because the load is periodic in Θ ([G2, eqs. 2.36–2.37]).
//! 3. One complex solve per harmonic: (K − e²K_m − (kω)²M + ikω(C + ωG)) Q̂_r,k = Q̂_k
//!    ([G2, eqs. 3.12–3.13] in complex form; `solver::harmonic`), q(t) = Re Σ Q̂_r,k e^{ikωt} ([G2, eq. 3.14]).
//!
//! Linear model: exact (the shape load does not depend on q). Maxwell model: the load at
//! q = 0 with the tangent e²K_m for the motion — the coupling of the motion with the shapes
//! (second order in Δ/δ₀ times q/δ₀) is neglected, which the time-domain comparison measures.

use crate::magnetics::maxwell::GapClosed;
use crate::mechanics::rigid4dof::magnetic::RigidMagnetics;
use crate::mechanics::rigid4dof::Rigid4DofParams;
use crate::solver::harmonic;
use nalgebra::{DMatrix, DVector, Vector4};
use num_complex::Complex64;
use std::f64::consts::PI;

/// One harmonic of the shape load and of the response.
#[derive(Clone, Debug, PartialEq)]
pub struct Harmonic {
    /// Order k: frequency k·ω.
    pub order: u32,
    /// Q̂_k (F_x, F_y, M_x, M_y) [N, N m].
    pub force: [Complex64; 4],
    /// Q̂_r,k (x, y, θx, θy) [m, rad].
    pub response: [Complex64; 4],
}

/// The harmonic steady state.
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeResponse {
    pub omega: f64,
    pub samples: usize,
    pub harmonics: Vec<Harmonic>,
}

/// Why the harmonic solution failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShapeResponseError {
    #[error(transparent)]
    GapClosed(#[from] GapClosed),
    #[error("dynamic stiffness singular at harmonic {0} (undamped resonance)")]
    Singular(u32),
    #[error("need at least 2K+1 = {need} samples per revolution, got {got}")]
    TooFewSamples { need: usize, got: usize },
}

/// The load on the centred rotor at N equally spaced rotor angles Θ_j = 2πj/N.
pub fn load_history(mag: &RigidMagnetics, excitation: f64, samples: usize) -> Result<Vec<Vector4<f64>>, GapClosed> {
    let z = Vector4::zeros();
    (0..samples)
        .map(|j| mag.force(&z, 2.0 * PI * j as f64 / samples as f64, excitation))
        .collect()
}

/// DFT coefficients Q̂_0 … Q̂_K of a history sampled over one revolution.
pub fn dft(history: &[Vector4<f64>], kmax: u32) -> Vec<[Complex64; 4]> {
    let n = history.len();
    (0..=kmax)
        .map(|k| {
            let mut c = [Complex64::new(0.0, 0.0); 4];
            for (j, f) in history.iter().enumerate() {
                let e = Complex64::from_polar(1.0, -2.0 * PI * (k as usize * j % n) as f64 / n as f64);
                for i in 0..4 {
                    c[i] += e * f[i];
                }
            }
            let s = if k == 0 { 1.0 / n as f64 } else { 2.0 / n as f64 };
            c.map(|z| z * s)
        })
        .collect()
}

fn dm(m: &nalgebra::Matrix4<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(4, 4, |i, j| m[(i, j)])
}

/// Harmonic steady state of the shape loads up to order `kmax` with `samples` rotor
/// positions per revolution, at speed ω and excitation e.
pub fn shape_response(
    p: &Rigid4DofParams,
    mag: &RigidMagnetics,
    omega: f64,
    excitation: f64,
    kmax: u32,
    samples: usize,
) -> Result<ShapeResponse, ShapeResponseError> {
    let need = 2 * kmax as usize + 1;
    if samples < need {
        return Err(ShapeResponseError::TooFewSamples { need, got: samples });
    }
    let hist = load_history(mag, excitation, samples)?;
    let coeffs = dft(&hist, kmax);
    let mt = p.matrices(omega, excitation);
    let (m, c, k) = (dm(&mt.m), dm(&mt.c), dm(&mt.k));
    let mut harmonics = Vec::with_capacity(coeffs.len());
    for (order, f) in coeffs.into_iter().enumerate() {
        let order = order as u32;
        let fv = DVector::from_row_slice(&f);
        let r = if f.iter().all(|z| z.norm() == 0.0) {
            DVector::from_element(4, Complex64::new(0.0, 0.0))
        } else {
            harmonic::harmonic_response(&m, &c, &k, order as f64 * omega, &fv)
                .ok_or(ShapeResponseError::Singular(order))?
        };
        harmonics.push(Harmonic {
            order,
            force: f,
            response: [r[0], r[1], r[2], r[3]],
        });
    }
    Ok(ShapeResponse {
        omega,
        samples,
        harmonics,
    })
}

impl ShapeResponse {
    /// Response q and velocity q̇ at rotor angle Θ (= ωt).
    pub fn state_at(&self, theta: f64) -> (Vector4<f64>, Vector4<f64>) {
        let mut q = Vector4::zeros();
        let mut v = Vector4::zeros();
        for h in &self.harmonics {
            let e = Complex64::from_polar(1.0, h.order as f64 * theta);
            let iw = Complex64::new(0.0, h.order as f64 * self.omega);
            for i in 0..4 {
                q[i] += (h.response[i] * e).re;
                v[i] += (h.response[i] * e * iw).re;
            }
        }
        (q, v)
    }

    /// Load reconstructed from the harmonics at rotor angle Θ ([G2, eq. 2.37]).
    pub fn load_at(&self, theta: f64) -> Vector4<f64> {
        let mut f = Vector4::zeros();
        for h in &self.harmonics {
            let e = Complex64::from_polar(1.0, h.order as f64 * theta);
            for i in 0..4 {
                f[i] += (h.force[i] * e).re;
            }
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dft_recovers_a_known_trigonometric_load() {
        let n = 64;
        let hist: Vec<Vector4<f64>> = (0..n)
            .map(|j| {
                let t = 2.0 * PI * j as f64 / n as f64;
                Vector4::new(2.0 + 3.0 * t.cos(), 0.5 * (3.0 * t).sin(), 0.0, (5.0 * t - 0.3).cos())
            })
            .collect();
        let c = dft(&hist, 8);
        assert!((c[0][0].re - 2.0).abs() < 1e-13);
        assert!((c[1][0] - Complex64::new(3.0, 0.0)).norm() < 1e-13);
        assert!((c[3][1] - Complex64::new(0.0, -0.5)).norm() < 1e-13);
        assert!((c[5][3] - Complex64::from_polar(1.0, -0.3)).norm() < 1e-13);
        assert!(c[2].iter().chain(c[4].iter()).all(|z| z.norm() < 1e-13));
    }
}
