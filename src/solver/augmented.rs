//! A ring-arrow matrix with a few more unknowns: the bordered system
//!
//! ⎡ A  B ⎤ ⎡x⎤   ⎡r₁⎤
//! ⎣ C  D ⎦ ⎣z⎦ = ⎣r₂⎦,
//!
//! A the ring-arrow matrix of [`super::bordered_banded`] (n unknowns), B (n × k) dense columns,
//! C (k × n) dense rows, D (k × k), k small (the flexible rim's electrical states and the
//! mean pole position, k = 4). Block elimination with the Schur complement
//! S = D − C A⁻¹B [Golub & Van Loan, *Matrix Computations*, §3.2 (block LU)]:
//!
//! Y = A⁻¹B (k solves with the factorised A), S = D − CY (LU with partial pivoting),
//! z = S⁻¹(r₂ − C A⁻¹r₁), x = A⁻¹r₁ − Yz.
//!
//! Cost: the factorisation of A plus k solves and k² dot products; per solve one solve with A,
//! the k rows of C (those with few entries by their entries alone) and k vector updates —
//! linear in the number of poles like A's own solve. Stability:
//! A is solved as before; S is small and pivoted. A (numerically) singular S is reported as
//! [`SingularError`].

use super::bordered_banded::{BorderedLu, RingArrow, SingularError};
use nalgebra::{DMatrix, DVector, DVectorView, DVectorViewMut, Dyn, LU};

/// A row of C: dense, or its few nonzero entries (index, value) in index order.
#[derive(Clone, Debug)]
enum BorderRow {
    Dense(DVector<f64>),
    Sparse(Vec<(usize, f64)>),
}

impl BorderRow {
    /// Sparse when at most a quarter of the entries are nonzero (e.g. a row with the rotor
    /// slot's entry alone).
    fn new(c: DVector<f64>) -> Self {
        let nonzero = c.iter().filter(|v| **v != 0.0).count();
        if 4 * nonzero <= c.len() {
            BorderRow::Sparse(
                c.iter()
                    .enumerate()
                    .filter(|(_, v)| **v != 0.0)
                    .map(|(i, v)| (i, *v))
                    .collect(),
            )
        } else {
            BorderRow::Dense(c)
        }
    }

    /// cᵀx (sparse: the nonzero terms in index order, which for a single entry is the dense
    /// sum bit for bit).
    fn dot(&self, x: &[f64]) -> f64 {
        match self {
            BorderRow::Dense(c) => c.dot(&DVectorView::from_slice(x, x.len())),
            BorderRow::Sparse(e) => e.iter().fold(0.0, |s, &(i, v)| s + v * x[i]),
        }
    }
}

/// The factorised bordered system.
#[derive(Clone, Debug)]
pub struct AugmentedLu {
    a: BorderedLu<f64>,
    /// Y = A⁻¹B, one column per extra unknown.
    y: Vec<DVector<f64>>,
    /// The rows of C.
    c: Vec<BorderRow>,
    s: LU<f64, Dyn, Dyn>,
    n: usize,
}

impl AugmentedLu {
    /// The largest border [`AugmentedLu::solve_in_place`] takes (its right-hand side's border
    /// part lives on the stack).
    pub const MAX_BORDER: usize = 8;

    /// Factorise [A B; C D] with B given by its columns and C by its rows (each of A's size).
    pub fn new(
        a: &RingArrow<f64>,
        b: Vec<DVector<f64>>,
        c: Vec<DVector<f64>>,
        d: DMatrix<f64>,
    ) -> Result<Self, SingularError> {
        let k = b.len();
        let n = a.dim();
        assert!(
            c.len() == k && d.nrows() == k && d.ncols() == k,
            "a bordered system needs k columns, k rows and a k × k corner"
        );
        assert!(b.iter().chain(&c).all(|v| v.len() == n), "border vectors of A's size");
        let a = BorderedLu::new(a)?;
        let y: Vec<DVector<f64>> = b.iter().map(|col| a.solve(col)).collect();
        let mut s = d;
        for i in 0..k {
            for j in 0..k {
                s[(i, j)] -= c[i].dot(&y[j]);
            }
        }
        let scale = s.amax().max(f64::MIN_POSITIVE);
        let lu = s.lu();
        let u = lu.u();
        if let Some(row) =
            (0..k).find(|&i| u[(i, i)].abs().partial_cmp(&(1e-14 * scale)) != Some(std::cmp::Ordering::Greater))
        {
            return Err(SingularError {
                row: n + row,
                pivot: u[(row, row)],
            });
        }
        let c = c.into_iter().map(BorderRow::new).collect();
        Ok(AugmentedLu { a, y, c, s: lu, n })
    }

    /// Size of the whole system, n + k.
    pub fn dim(&self) -> usize {
        self.n + self.y.len()
    }

    /// Solve for (x, z) with the right-hand side (r₁, r₂) stacked.
    pub fn solve(&self, r: &DVector<f64>) -> DVector<f64> {
        let mut x = r.clone();
        self.solve_in_place(x.as_mut_slice());
        x
    }

    /// [`AugmentedLu::solve`] in place, allocation-free (k ≤ [`AugmentedLu::MAX_BORDER`]).
    pub fn solve_in_place(&self, r: &mut [f64]) {
        let (n, k) = (self.n, self.y.len());
        assert_eq!(r.len(), n + k, "right-hand side of the bordered system's size");
        assert!(
            k <= Self::MAX_BORDER,
            "a border of at most {} unknowns",
            Self::MAX_BORDER
        );
        let (x1, r2) = r.split_at_mut(n);
        self.a.solve_in_place(x1);
        let mut buf = [0.0; Self::MAX_BORDER];
        for i in 0..k {
            buf[i] = r2[i] - self.c[i].dot(x1);
        }
        let mut rhs = DVectorViewMut::from_slice(&mut buf[..k], k);
        if k > 0 && !self.s.solve_mut(&mut rhs) {
            rhs.fill(f64::NAN);
        }
        // x − Y z column by column (the axpy of each column, vectorised over x)
        for (j, yj) in self.y.iter().enumerate() {
            let zj = -rhs[j];
            for (xq, yq) in x1.iter_mut().zip(yj.as_slice()) {
                *xq += zj * yq;
            }
        }
        r2.copy_from_slice(&buf[..k]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_the_bordered_system_as_a_dense_one() {
        // a diagonally dominant ring-arrow matrix with three dense borders
        let nr = 6;
        let mut a = RingArrow::zeros(nr);
        let n = a.dim();
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for i in 0..n {
            a.add(i, i, 10.0);
        }
        for i in 0..nr {
            let m = nalgebra::SMatrix::<f64, 6, 6>::from_fn(|_, _| rnd());
            a.add_element(i, &m);
            for h in 0..3 {
                a.add(h, 3 + 3 * i, rnd());
                a.add(3 + 3 * i + 1, h, rnd());
            }
        }
        let k = 3;
        let b: Vec<DVector<f64>> = (0..k).map(|_| DVector::from_fn(n, |_, _| rnd())).collect();
        let c: Vec<DVector<f64>> = (0..k).map(|_| DVector::from_fn(n, |_, _| rnd())).collect();
        let d = DMatrix::from_fn(k, k, |i, j| if i == j { 5.0 } else { rnd() });
        let mut dense = DMatrix::zeros(n + k, n + k);
        dense.view_mut((0, 0), (n, n)).copy_from(&a.to_dense());
        for j in 0..k {
            for i in 0..n {
                dense[(i, n + j)] = b[j][i];
                dense[(n + j, i)] = c[j][i];
            }
            for i in 0..k {
                dense[(n + i, n + j)] = d[(i, j)];
            }
        }
        let r = DVector::from_fn(n + k, |_, _| rnd());
        let want = dense.lu().solve(&r).unwrap();
        let got = AugmentedLu::new(&a, b, c, d).unwrap().solve(&r);
        assert!(
            (got - &want).amax() < 1e-12 * want.amax(),
            "bordered and dense solutions differ"
        );
    }

    #[test]
    fn a_singular_corner_is_reported() {
        let mut a = RingArrow::zeros(3);
        for i in 0..a.dim() {
            a.add(i, i, 1.0);
        }
        let n = a.dim();
        let e = AugmentedLu::new(
            &a,
            vec![DVector::zeros(n)],
            vec![DVector::zeros(n)],
            DMatrix::zeros(1, 1),
        );
        assert!(e.is_err());
    }
}
