//! LU factorisation with partial (row) pivoting of a small square matrix of fixed size N, on
//! the stack: P A = L U by Gaussian elimination, at step i the row of the largest |a_ji|
//! (j ≥ i, the first of equal ones) swapped up, the multipliers l_ji = a_ji · (1/a_ii), the
//! trailing block updated by a_jk −= l_ji u_ik; solves by the permutation, forward substitution
//! with the unit lower triangle and back substitution with U ([GVL, §3.2, §3.4]).
//!
//! It performs the operations of nalgebra's `LU` (`nalgebra::linalg::LU`: the same pivot
//! choice, the reciprocal of the pivot, each entry's updates in the same order), so its
//! factors and solutions are those of `LU` to the last bit (tested below), at a fraction of
//! the instructions for the 8 × 8 and 9 × 9 Newton tangents of the rig and the rigid machine
//! on tilting pads (plain loops over a row-major array instead of generic matrix views).

use nalgebra::SMatrix;

/// The factors of P A = L U (L unit lower, U upper, stored in one array) and the row swaps.
#[derive(Clone, Debug, PartialEq)]
pub struct SmallLu<const N: usize> {
    /// Row-major: `lu[j][k]`, L below the diagonal, U on and above it.
    lu: [[f64; N]; N],
    /// Step i swapped rows i and `swaps[i]` (≥ i).
    swaps: [usize; N],
}

impl<const N: usize> SmallLu<N> {
    /// Factorise `a`; `None` when a pivot is exactly zero (the matrix is singular).
    pub fn new(a: &SMatrix<f64, N, N>) -> Option<Self> {
        Self::from_rows(std::array::from_fn(|j| std::array::from_fn(|k| a[(j, k)])))
    }

    /// Factorise the matrix of rows `lu[j][k]` ([`SmallLu::new`] without the copy).
    #[inline]
    pub fn from_rows(mut lu: [[f64; N]; N]) -> Option<Self> {
        let mut swaps = [0; N];
        let mut singular = false;
        for i in 0..N {
            let mut piv = i;
            let mut best = lu[i][i].abs();
            for (j, row) in lu.iter().enumerate().skip(i + 1) {
                if row[i].abs() > best {
                    best = row[i].abs();
                    piv = j;
                }
            }
            swaps[i] = piv;
            let diag = lu[piv][i];
            if diag == 0.0 {
                // no nonzero entry in this column: singular (nalgebra skips the step too)
                singular = true;
                continue;
            }
            lu.swap(i, piv);
            let inv = 1.0 / diag;
            let (top, below) = lu.split_at_mut(i + 1);
            let pivot_row = &top[i];
            for row in below.iter_mut() {
                let l = row[i] * inv;
                row[i] = l;
                for k in i + 1..N {
                    row[k] -= pivot_row[k] * l;
                }
            }
        }
        (!singular).then_some(SmallLu { lu, swaps })
    }

    /// Solve A x = b in place (`b` becomes x).
    #[inline]
    pub fn solve_in_place(&self, b: &mut [f64; N]) {
        for (i, &p) in self.swaps.iter().enumerate() {
            b.swap(i, p);
        }
        // L y = P b (unit diagonal), column by column as nalgebra does
        for i in 0..N {
            let c = b[i];
            for j in i + 1..N {
                b[j] -= c * self.lu[j][i];
            }
        }
        // U x = y
        for i in (0..N).rev() {
            let c = b[i] / self.lu[i][i];
            b[i] = c;
            for j in 0..i {
                b[j] -= c * self.lu[j][i];
            }
        }
    }
}

/// A reproducible sequence of uniform numbers in [−½, ½) for the tests' random matrices
/// (xorshift64 from `seed`, 53 bits per number).
#[cfg(test)]
pub(crate) fn test_uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    /// 200 random N × N matrices with entries over many orders (as mass, damping and stiffness
    /// terms of a tangent), every third with a pivot swap forced at the first step: the factors
    /// and the solution are nalgebra's `LU`'s to the last bit.
    fn equals_nalgebra_lu<const N: usize>(seed: u64)
    where
        nalgebra::Const<N>: nalgebra::DimMin<nalgebra::Const<N>, Output = nalgebra::Const<N>>,
    {
        let mut next = test_uniform(seed);
        for case in 0..200 {
            let mut a = SMatrix::<f64, N, N>::from_fn(|_, _| next() * 10f64.powi((8.0 * next()) as i32));
            if case % 3 == 0 {
                a[(0, 0)] = 0.0; // a pivot swap forced at the first step
            }
            let b = SVector::<f64, N>::from_fn(|_, _| next());
            let mine = SmallLu::new(&a).expect("regular");
            let theirs = a.lu();
            assert!(theirs.is_invertible());
            let mut x = [0.0; N];
            x.copy_from_slice(b.as_slice());
            mine.solve_in_place(&mut x);
            let mut y = b;
            assert!(theirs.solve_mut(&mut y));
            for i in 0..N {
                assert_eq!(
                    x[i].to_bits(),
                    y[i].to_bits(),
                    "N = {N}, case {case}, x[{i}]: {} vs {}",
                    x[i],
                    y[i]
                );
            }
            let (l, u) = (theirs.l(), theirs.u());
            for j in 0..N {
                for k in 0..N {
                    let want = if k < j { l[(j, k)] } else { u[(j, k)] };
                    assert_eq!(
                        mine.lu[j][k].to_bits(),
                        want.to_bits(),
                        "N = {N}, case {case}, lu[{j}][{k}]"
                    );
                }
            }
        }
    }

    #[test]
    fn factors_and_solutions_equal_nalgebra_lu_to_the_last_bit() {
        equals_nalgebra_lu::<8>(0x9e3779b97f4a7c15);
    }

    #[test]
    fn a_4x4_equals_nalgebra_lu_to_the_last_bit() {
        equals_nalgebra_lu::<4>(0x853c49e6748fea9b);
    }

    #[test]
    fn a_singular_matrix_is_refused() {
        let mut a = SMatrix::<f64, 3, 3>::identity();
        a[(1, 1)] = 0.0;
        assert!(SmallLu::new(&a).is_none());
        // the identity's factors are itself, with no swaps
        let identity = SmallLu {
            lu: std::array::from_fn(|j| std::array::from_fn(|k| if j == k { 1.0 } else { 0.0 })),
            swaps: [0, 1, 2],
        };
        assert_eq!(SmallLu::new(&SMatrix::<f64, 3, 3>::identity()), Some(identity));
        let x = SmallLu::new(&(SMatrix::<f64, 3, 3>::identity() * 2.0)).expect("regular");
        let mut b = [2.0, 4.0, 6.0];
        x.solve_in_place(&mut b);
        assert_eq!(b, [1.0, 2.0, 3.0]);
    }
}
