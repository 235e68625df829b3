//! Eigenvalues and eigenvectors of a real state matrix, with a bound on the work and honest
//! labels.
//!
//! The dense nonsymmetric eigendecomposition is faer's (Hessenberg reduction, multishift QR
//! with aggressive early deflation; nalgebra 0.35 gives no eigenvectors of nonsymmetric
//! matrices). Its QR sweeps are bounded by faer itself (30·max(10, n) iterations, then an
//! error); what it cannot survive are non-finite entries (its deflation loops compare with
//! NaN and never finish: `modes` on a rim without plates, pole masses and bearing once ran
//! for minutes). So the matrix is refused, with the reason, when it is not finite or larger
//! than [`limits::EIGEN_MAX_DIMENSION`], and a failure of faer is an error, never a hang.
//!
//! # Labels
//! For λ = σ + iω_d: natural frequency |λ|/2π, damped frequency ω_d/2π, damping ratio
//! ζ = −σ/|λ| (conventions as ROSS). With s = max|λ| over the spectrum:
//! - |λ| ≤ [`ZERO_EIGENVALUE`]·s: numerically zero — a rigid-body or neutral motion (a free
//!   rotor angle, a free hub twist); a double zero eigenvalue of a rigid-body pair is computed
//!   only to ≈ √ε·s, hence the size of the bound;
//! - |σ| ≤ [`NEUTRAL_RATIO`]·|λ|: neutral (undamped), neither stable nor unstable;
//! - σ > [`NEUTRAL_RATIO`]·|λ|: unstable;
//! - |ω_d| ≤ [`NEUTRAL_RATIO`]·s: a real eigenvalue (overdamped), reported with ω_d = 0.

use super::linear::AnalysisError;
use crate::limits;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Eigenvalues below this fraction of the largest are numerically zero.
pub const ZERO_EIGENVALUE: f64 = 1e-7;

/// |Re λ| below this fraction of |λ| is neutral; Im λ below it (of the largest |λ|) is real.
pub const NEUTRAL_RATIO: f64 = 1e-9;

/// Eigenvalues and right eigenvectors (columns, unit norm).
#[derive(Clone, Debug)]
pub struct Eigen {
    pub values: Vec<Complex64>,
    pub vectors: DMatrix<Complex64>,
}

/// The eigendecomposition of `a`, refused when `a` is not finite, not square or larger than
/// [`limits::EIGEN_MAX_DIMENSION`].
pub fn eigen(a: &DMatrix<f64>) -> Result<Eigen, AnalysisError> {
    let n = a.nrows();
    if a.ncols() != n {
        return Err(AnalysisError::Eigen(format!(
            "the state matrix is {}×{}, not square",
            n,
            a.ncols()
        )));
    }
    if n > limits::EIGEN_MAX_DIMENSION {
        return Err(AnalysisError::Eigen(format!(
            "the state matrix has {n} rows, more than the {} of a dense eigenanalysis (limits::EIGEN_MAX_DIMENSION)",
            limits::EIGEN_MAX_DIMENSION
        )));
    }
    if let Some(((i, j), x)) = a
        .iter()
        .enumerate()
        .map(|(k, x)| ((k % n, k / n), x))
        .find(|(_, x)| !x.is_finite())
    {
        return Err(AnalysisError::Eigen(format!(
            "the state matrix is not finite (entry ({i}, {j}) = {x}): the machine has a DOF without mass or stiffness, or a singular operating point"
        )));
    }
    if n == 0 {
        return Ok(Eigen {
            values: Vec::new(),
            vectors: DMatrix::zeros(0, 0),
        });
    }
    let fa = faer::Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
    let evd = fa
        .eigen()
        .map_err(|e| AnalysisError::Eigen(format!("the eigenvalue solver did not converge ({e:?})")))?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let values: Vec<Complex64> = (0..n).map(|i| Complex64::new(s[i].re, s[i].im)).collect();
    let mut vectors = DMatrix::from_fn(n, n, |i, j| {
        let z = u[(i, j)];
        Complex64::new(z.re, z.im)
    });
    if values.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(AnalysisError::Eigen(
            "the eigenvalue solver returned non-finite eigenvalues".into(),
        ));
    }
    for mut c in vectors.column_iter_mut() {
        let nm = c.norm();
        if nm > 0.0 {
            c /= Complex64::new(nm, 0.0);
        }
    }
    Ok(Eigen { values, vectors })
}

/// How an eigenvalue is labelled (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Character {
    pub zero: bool,
    pub overdamped: bool,
    pub neutral: bool,
    pub unstable: bool,
}

/// The labels of λ in a spectrum whose largest |λ| is `scale`.
pub fn character(lambda: Complex64, scale: f64) -> Character {
    let mag = lambda.norm();
    let zero = mag <= ZERO_EIGENVALUE * scale;
    let neutral = zero || lambda.re.abs() <= NEUTRAL_RATIO * mag;
    Character {
        zero,
        overdamped: !zero && lambda.im.abs() <= NEUTRAL_RATIO * scale,
        neutral,
        unstable: !neutral && lambda.re > 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn non_finite_matrix_is_refused_not_hung() {
        let mut a = DMatrix::from_element(6, 6, 1.0);
        a[(3, 2)] = f64::NAN;
        let e = eigen(&a).unwrap_err().to_string();
        assert!(e.contains("not finite") && e.contains("(3, 2)"), "{e}");
        a[(3, 2)] = f64::INFINITY;
        assert!(eigen(&a).is_err());
    }

    #[test]
    fn labels_are_relative_to_the_mode() {
        // a neutral oscillator: Re λ of round-off size relative to |λ| is neutral, not unstable
        let c = character(Complex64::new(1e-12, 100.0), 1e3);
        assert!(c.neutral && !c.unstable && !c.zero);
        let c = character(Complex64::new(1e-3, 100.0), 1e3);
        assert!(c.unstable);
        // a numerically zero eigenvalue (rigid-body pair) is neutral
        let c = character(Complex64::new(2e-6, 1e-6), 1e3);
        assert!(c.zero && c.neutral && !c.unstable);
        // a slow, real, decaying eigenvalue is overdamped and stable
        let c = character(Complex64::new(-0.5, 0.0), 1e3);
        assert!(c.overdamped && !c.unstable && !c.neutral);
    }

    #[test]
    fn eigenvalues_of_a_damped_oscillator() {
        // ẍ + 2ζω ẋ + ω² x = 0 as a first-order system
        let (w, z) = (10.0, 0.05);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let e = eigen(&a).unwrap();
        let l = e.values.iter().find(|l| l.im > 0.0).unwrap();
        assert!((l.norm() - w).abs() < 1e-12 * w && (-l.re / l.norm() - z).abs() < 1e-12);
    }
}
