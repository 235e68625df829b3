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
//! Decoupled diagonal blocks are solved separately: faer 0.24's aggressive early deflation
//! looped (in `schur_swap`) on the 321-row matrix of the rim at standstill with the stator open,
//! whose three field-circuit states are decoupled from the mechanics; each block alone solves.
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
    // Decoupled blocks (e.g. the field circuit of an open stator) are solved one by one: the
    // spectrum of a block-diagonal matrix is the union of the blocks', and faer's deflation was
    // seen to loop on a 321-row rim matrix with a decoupled 3-row block that it solves alone.
    let blocks = decoupled_blocks(a);
    let mut values = Vec::with_capacity(n);
    let mut vectors = DMatrix::from_element(n, n, Complex64::new(0.0, 0.0));
    for idx in &blocks {
        let m = idx.len();
        let fa = faer::Mat::<f64>::from_fn(m, m, |i, j| a[(idx[i], idx[j])]);
        let evd = fa
            .eigen()
            .map_err(|e| AnalysisError::Eigen(format!("the eigenvalue solver did not converge ({e:?})")))?;
        let s = evd.S().column_vector();
        let u = evd.U();
        for k in 0..m {
            let col = values.len();
            values.push(Complex64::new(s[k].re, s[k].im));
            for (r, &row) in idx.iter().enumerate() {
                let z = u[(r, k)];
                vectors[(row, col)] = Complex64::new(z.re, z.im);
            }
        }
    }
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

/// The index sets of the diagonal blocks of `a` (connected components of the graph whose
/// edges are the nonzero entries, in order of their smallest index; one block when `a` is
/// coupled throughout). Bounded: one pass over the entries and a union-find.
fn decoupled_blocks(a: &DMatrix<f64>) -> Vec<Vec<usize>> {
    let n = a.nrows();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for j in 0..n {
        for i in 0..n {
            if i != j && a[(i, j)] != 0.0 {
                let (ri, rj) = (root(&mut parent, i), root(&mut parent, j));
                if ri != rj {
                    parent[ri.max(rj)] = ri.min(rj);
                }
            }
        }
    }
    let mut blocks: Vec<Vec<usize>> = Vec::new();
    let mut slot = vec![usize::MAX; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = blocks.len();
            blocks.push(Vec::new());
        }
        blocks[slot[r]].push(i);
    }
    blocks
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

    /// A block-diagonal matrix (a coupled 3 × 3 block, a decoupled 2 × 2 block, an isolated
    /// state) is solved block by block: A v = λ v for every pair, the blocks' eigenvalues.
    #[test]
    fn decoupled_blocks_are_solved_one_by_one() {
        let mut a = DMatrix::<f64>::zeros(6, 6);
        // block {0, 2, 4}: a damped oscillator and a coupled decay
        a[(0, 2)] = 1.0;
        a[(2, 0)] = -4.0;
        a[(2, 2)] = -0.1;
        a[(4, 0)] = 0.3;
        a[(4, 4)] = -2.0;
        // block {1, 3}: the field circuit of an open stator
        a[(1, 1)] = -1.05;
        a[(1, 3)] = 0.85;
        a[(3, 1)] = 20.0;
        a[(3, 3)] = -20.0;
        // isolated state 5
        a[(5, 5)] = -10.0;
        assert_eq!(decoupled_blocks(&a), vec![vec![0, 2, 4], vec![1, 3], vec![5]]);
        let e = eigen(&a).unwrap();
        assert_eq!(e.values.len(), 6);
        let ac = a.map(|x| Complex64::new(x, 0.0));
        for (k, l) in e.values.iter().enumerate() {
            let v = e.vectors.column(k);
            assert!((&ac * v - v * *l).norm() < 1e-12, "pair {k}: {l}");
        }
        assert!(e.values.iter().any(|l| (l.re + 10.0).abs() < 1e-12 && l.im == 0.0));
    }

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
