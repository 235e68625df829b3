//! Steady-state response to harmonic forcing (state-vector method, [G2, eqs. 3.10–3.14]).
//!
//! For M q̈ + C q̇ + K q = Re(F̂ e^{iΩt}) the periodic particular solution is
//! q(t) = Re(Q̂ e^{iΩt}) with (K − Ω²M + iΩC) Q̂ = F̂ — one complex linear solve per
//! harmonic. This is the same solution the thesis writes in real form as
//! q = a sin Ωt + b cos Ωt ([G2, eqs. 3.11–3.13]).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Dynamic stiffness Z(Ω) = K − Ω²M + iΩC.
pub fn dynamic_stiffness(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>, omega: f64) -> DMatrix<Complex64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| {
        Complex64::new(k[(i, j)] - omega * omega * m[(i, j)], omega * c[(i, j)])
    })
}

/// Complex amplitude Q̂ of the response to Re(F̂ e^{iΩt}); `None` if Z(Ω) is singular
/// (undamped resonance).
pub fn harmonic_response(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    omega: f64,
    f: &DVector<Complex64>,
) -> Option<DVector<Complex64>> {
    dynamic_stiffness(m, c, k, omega).lu().solve(f)
}

/// Evaluate Re(Q̂ e^{iφ}) and its time derivative Re(iΩ Q̂ e^{iφ}).
pub fn evaluate(qhat: &DVector<Complex64>, omega: f64, phase: f64) -> (DVector<f64>, DVector<f64>) {
    let e = Complex64::from_polar(1.0, phase);
    let q = qhat.map(|z| (z * e).re);
    let v = qhat.map(|z| (z * e * Complex64::new(0.0, omega)).re);
    (q, v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sdof_closed_form() {
        // m x'' + c x' + k x = F cos Ωt: |X| = F/√((k−mΩ²)² + (cΩ)²), phase −atan2(cΩ, k−mΩ²)
        let (m, c, k, w, f) = (3.0, 0.7, 120.0, 5.0, 2.0);
        let q = harmonic_response(
            &DMatrix::from_element(1, 1, m),
            &DMatrix::from_element(1, 1, c),
            &DMatrix::from_element(1, 1, k),
            w,
            &DVector::from_element(1, Complex64::new(f, 0.0)),
        )
        .unwrap();
        let amp = f / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
        assert!((q[0].norm() - amp).abs() < 1e-14);
        assert!((q[0].arg() + (c * w).atan2(k - m * w * w)).abs() < 1e-14);
    }
}
