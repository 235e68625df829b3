//! Complex modes of M q̈ + C q̇ + K q = 0 from the first-order (state-space) form
//! ẏ = A y, y = (q, q̇), A = [0 I; −M⁻¹K −M⁻¹C] ([PaperB, eqs. 30–31], [G2, eqs. 3.2–3.9]).
//!
//! Conventions (as ROSS): for an eigenvalue λ = σ + iω_d, the natural frequency is |λ|, the
//! damped frequency ω_d, the damping ratio ζ = −σ/|λ|. Real eigenvalues are overdamped (or
//! rigid-body for λ = 0) and are reported, marked, with ω_d = 0.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

/// One eigenvalue with its mode shape (displacement part, normalised to unit norm).
#[derive(Clone, Debug, Serialize)]
pub struct Mode {
    /// Damped natural frequency ω_d/2π [Hz] (0 for real eigenvalues).
    pub frequency_hz: f64,
    /// Undamped-equivalent natural frequency |λ|/2π [Hz].
    pub natural_frequency_hz: f64,
    /// ζ = −Re λ / |λ| (1 for a real negative eigenvalue, negative when unstable).
    pub damping_ratio: f64,
    pub eigenvalue_re: f64,
    pub eigenvalue_im: f64,
    /// True for a real eigenvalue (no oscillation): overdamped or rigid-body.
    pub overdamped: bool,
    /// Re λ > 0 (beyond round-off).
    pub unstable: bool,
    #[serde(skip)]
    pub shape: DVector<Complex64>,
}

/// State-space matrix of the second-order system.
pub fn state_matrix(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = m.nrows();
    let lu = m.clone().lu();
    let mk = lu.solve(k)?;
    let mc = lu.solve(c)?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n)).copy_from(&(-mk));
    a.view_mut((n, n), (n, n)).copy_from(&(-mc));
    Some(a)
}

/// Null vector of (A − λI) by singular value decomposition.
fn eigenvector(a: &DMatrix<f64>, lambda: Complex64) -> DVector<Complex64> {
    let n = a.nrows();
    let shifted = DMatrix::from_fn(n, n, |i, j| {
        Complex64::new(a[(i, j)], 0.0) - if i == j { lambda } else { Complex64::new(0.0, 0.0) }
    });
    let svd = shifted.svd(false, true);
    let vt = svd.v_t.expect("requested V^T");
    // the null vector belongs to the smallest singular value (nalgebra's `svd` sorts them in
    // descending order; the search does not rely on it)
    let (imin, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .fold((0, f64::INFINITY), |acc, (i, s)| if *s < acc.1 { (i, *s) } else { acc });
    DVector::from_fn(n, |j, _| vt[(imin, j)].conj())
}

/// All modes, sorted by natural frequency; one entry per complex-conjugate pair (the one
/// with ω_d > 0) and one per real eigenvalue.
pub fn modes(m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>) -> Option<Vec<Mode>> {
    let n = m.nrows();
    let a = state_matrix(m, c, k)?;
    let eig = a.complex_eigenvalues();
    let scale = eig.iter().map(|z| z.norm()).fold(0.0, f64::max).max(1e-300);
    let mut out = Vec::new();
    for lam in eig.iter() {
        let lam = *lam;
        let tiny = 1e-9 * scale;
        if lam.im < -tiny {
            continue;
        }
        let overdamped = lam.im.abs() <= tiny;
        let lam = if overdamped { Complex64::new(lam.re, 0.0) } else { lam };
        let v = eigenvector(&a, lam);
        let mut shape = DVector::from_fn(n, |i, _| v[i]);
        let norm = shape.norm();
        if norm > 0.0 {
            shape /= Complex64::new(norm, 0.0);
        }
        let mag = lam.norm();
        out.push(Mode {
            frequency_hz: lam.im.max(0.0) / (2.0 * std::f64::consts::PI),
            natural_frequency_hz: mag / (2.0 * std::f64::consts::PI),
            damping_ratio: if mag > 0.0 { -lam.re / mag } else { 0.0 },
            eigenvalue_re: lam.re,
            eigenvalue_im: lam.im,
            overdamped,
            unstable: lam.re > 1e-9 * scale,
            shape,
        });
    }
    out.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    Some(out)
}

/// Whirl direction of a mode shape from pairs of orthogonal coordinates (u, w) — e.g.
/// (x, y) and (θy, −θx) — each with a weight. Returns (forward, backward) weighted squared
/// amplitudes of the circular components: u + i w = ½[(U + iW)e^{iωt} + conj(U − iW)e^{−iωt}].
pub fn whirl_components(shape: &DVector<Complex64>, pairs: &[(usize, usize, f64, f64)]) -> (f64, f64) {
    let i = Complex64::new(0.0, 1.0);
    let mut fw = 0.0;
    let mut bw = 0.0;
    for &(iu, iw, sign_w, weight) in pairs {
        let u = shape[iu];
        let w = shape[iw] * sign_w;
        fw += weight * (u + i * w).norm_sqr();
        bw += weight * (u - i * w).norm_sqr();
    }
    (fw, bw)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sdof_damped() {
        let (m, c, k) = (2.0, 3.0, 800.0);
        let ms = modes(
            &DMatrix::from_element(1, 1, m),
            &DMatrix::from_element(1, 1, c),
            &DMatrix::from_element(1, 1, k),
        )
        .unwrap();
        assert_eq!(ms.len(), 1);
        let wn = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        assert!((ms[0].natural_frequency_hz * 2.0 * std::f64::consts::PI - wn).abs() < 1e-9 * wn);
        assert!((ms[0].damping_ratio - zeta).abs() < 1e-9);
        assert!((ms[0].frequency_hz * 2.0 * std::f64::consts::PI - wn * (1.0 - zeta * zeta).sqrt()).abs() < 1e-9 * wn);
    }

    #[test]
    fn overdamped_marked() {
        let ms = modes(
            &DMatrix::from_element(1, 1, 1.0),
            &DMatrix::from_element(1, 1, 10.0),
            &DMatrix::from_element(1, 1, 1.0),
        )
        .unwrap();
        assert_eq!(ms.len(), 2);
        assert!(ms
            .iter()
            .all(|m| m.overdamped && m.frequency_hz == 0.0 && m.damping_ratio == 1.0));
        // roots of s² + 10 s + 1
        let r1 = -5.0 + 24f64.sqrt();
        assert!(ms.iter().any(|m| (m.eigenvalue_re - r1).abs() < 1e-9));
    }
}
