//! Ring-arrow matrices and their bordered banded LU factorisation: a solve whose cost grows
//! linearly with the number of ring nodes.
//!
//! # Structure
//! The flexible-rim model has 3 hub DOFs and n_r ring nodes of 3 DOFs; ring elements couple
//! only neighbouring nodes (node n_r − 1 with node 0 closes the ring), and the hub couples to
//! every node. In the order (hub, node 0, …, node n_r−1) the matrix is an "arrow" whose shaft
//! is a cyclic block-tridiagonal matrix of 3×3 blocks: [`RingArrow`].
//!
//! # Factorisation
//! Moving node 0 into the border with the hub leaves nodes 1…n_r−1 block tridiagonal, a band
//! matrix of half-bandwidth 5 (A₁₁, size m = 3(n_r − 1)); the border has 6 DOFs (A₂₂). Block
//! elimination (Schur complement):
//!
//! A₁₁ = L U (band LU, no pivoting), Y = A₁₁⁻¹ A₁₂ (6 band solves), S = A₂₂ − A₂₁ Y (6×6, LU
//! with partial pivoting); x₂ = S⁻¹(b₂ − A₂₁ A₁₁⁻¹ b₁), x₁ = A₁₁⁻¹ b₁ − Y x₂.
//!
//! Cost: O(m·25) to factor, O(m·10 + 9m) per solve (the band substitutions, the hub rows of
//! A₂₁ z and Y x₂; node 0's rows of A₂₁ have six entries), i.e. linear in the number of poles.
//! Pivoting inside the band is omitted: the matrices solved here (effective matrices
//! (1−α_m)M + γ'C + β'K of the generalized-α method, and the static stiffness of a ring
//! clamped at node 0) have a positive definite symmetric part, for which Gaussian elimination
//! without pivoting is stable ([GVL, ch. 4], positive definite systems — the result holds for
//! nonsymmetric A with A + Aᵀ positive definite). A zero or
//! tiny pivot is reported as [`SingularError`].

use nalgebra::{ComplexField, DMatrix, DVector, Matrix3, SMatrix, SVector};

/// A square matrix on (hub: 3 DOFs, n_r ring nodes × 3 DOFs) with ring-neighbour coupling.
#[derive(Clone, Debug, PartialEq)]
pub struct RingArrow<T: ComplexField<RealField = f64> + Copy> {
    pub nr: usize,
    /// Hub rows, hub columns.
    pub hh: Matrix3<T>,
    /// Hub rows, node i columns.
    pub hr: Vec<Matrix3<T>>,
    /// Node i rows, hub columns.
    pub rh: Vec<Matrix3<T>>,
    /// Node i rows, node i columns.
    pub d: Vec<Matrix3<T>>,
    /// Node i rows, node i+1 (mod n_r) columns.
    pub up: Vec<Matrix3<T>>,
    /// Node i+1 (mod n_r) rows, node i columns.
    pub lo: Vec<Matrix3<T>>,
}

/// The factorisation met a zero (or numerically zero) pivot.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("matrix is singular (pivot {pivot:e} at row {row})")]
pub struct SingularError {
    pub row: usize,
    pub pivot: f64,
}

/// Where a global index sits: hub DOF or (node, DOF).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Loc {
    Hub(usize),
    Node(usize, usize),
}

impl<T: ComplexField<RealField = f64> + Copy> RingArrow<T> {
    pub fn zeros(nr: usize) -> Self {
        assert!(nr >= 3, "a ring needs at least 3 nodes");
        let z = Matrix3::zeros();
        RingArrow {
            nr,
            hh: z,
            hr: vec![z; nr],
            rh: vec![z; nr],
            d: vec![z; nr],
            up: vec![z; nr],
            lo: vec![z; nr],
        }
    }

    pub fn dim(&self) -> usize {
        3 + 3 * self.nr
    }

    fn loc(&self, i: usize) -> Loc {
        if i < 3 {
            Loc::Hub(i)
        } else {
            let k = i - 3;
            assert!(k / 3 < self.nr, "index {i} outside the matrix");
            Loc::Node(k / 3, k % 3)
        }
    }

    /// Mutable entry (row, col) in global numbering; panics outside the sparsity pattern.
    pub fn entry(&mut self, row: usize, col: usize) -> &mut T {
        let nr = self.nr;
        match (self.loc(row), self.loc(col)) {
            (Loc::Hub(a), Loc::Hub(b)) => &mut self.hh[(a, b)],
            (Loc::Hub(a), Loc::Node(j, b)) => &mut self.hr[j][(a, b)],
            (Loc::Node(i, a), Loc::Hub(b)) => &mut self.rh[i][(a, b)],
            (Loc::Node(i, a), Loc::Node(j, b)) => {
                if i == j {
                    &mut self.d[i][(a, b)]
                } else if j == (i + 1) % nr {
                    &mut self.up[i][(a, b)]
                } else if i == (j + 1) % nr {
                    &mut self.lo[j][(a, b)]
                } else {
                    panic!("entry ({row}, {col}) couples non-neighbouring ring nodes {i} and {j}")
                }
            }
        }
    }

    pub fn add(&mut self, row: usize, col: usize, v: T) {
        *self.entry(row, col) += v;
    }

    /// Add a 6×6 element matrix on the DOFs of node i and node i+1 (mod n_r).
    pub fn add_element(&mut self, i: usize, m: &SMatrix<T, 6, 6>) {
        let j = (i + 1) % self.nr;
        for a in 0..3 {
            for b in 0..3 {
                self.d[i][(a, b)] += m[(a, b)];
                self.up[i][(a, b)] += m[(a, b + 3)];
                self.lo[i][(a, b)] += m[(a + 3, b)];
                self.d[j][(a, b)] += m[(a + 3, b + 3)];
            }
        }
    }

    /// y = A x.
    pub fn mul(&self, x: &DVector<T>) -> DVector<T> {
        let mut y = DVector::zeros(self.dim());
        self.mul_into(x.as_slice(), y.as_mut_slice());
        y
    }

    /// y = A x into `y` (both of length [`RingArrow::dim`]), allocation-free: one pass over the
    /// nodes, y_i = R_i x_h + D_i x_i + U_i x_{i+1} + L_{i−1} x_{i−1} and the hub row
    /// accumulated in the same pass (the same sums in the same order as ever, so the same bits).
    pub fn mul_into(&self, x: &[T], y: &mut [T]) {
        let nr = self.nr;
        let n = self.dim();
        assert!(
            x.len() == n && y.len() == n,
            "RingArrow::mul_into: lengths {} and {}, dimension {n}",
            x.len(),
            y.len()
        );
        assert!(
            [self.hr.len(), self.rh.len(), self.d.len(), self.up.len(), self.lo.len()]
                .iter()
                .all(|&l| l == nr),
            "RingArrow::mul_into: blocks of another ring"
        );
        let v3 = |c: &[T]| SVector::<T, 3>::new(c[0], c[1], c[2]);
        let (xh, xs) = x.split_at(3);
        let (yh_out, ys) = y.split_at_mut(3);
        let xh = v3(xh);
        let mut yh = self.hh * xh;
        // the neighbours of node i walk along: x_{i−1}, x_i, x_{i+1} (cyclic)
        let mut prev = v3(&xs[3 * (nr - 1)..]);
        let mut cur = v3(&xs[..3]);
        let blocks = self.hr.iter().zip(&self.rh).zip(&self.d).zip(&self.up);
        for (i, ((((hr, rh), d), up), yi)) in blocks.zip(ys.chunks_exact_mut(3)).enumerate() {
            let next = if i + 1 == nr {
                v3(&xs[..3])
            } else {
                v3(&xs[3 * (i + 1)..])
            };
            let lo_prev = if i == 0 { &self.lo[nr - 1] } else { &self.lo[i - 1] };
            yh += hr * cur;
            let v = rh * xh + d * cur + up * next + lo_prev * prev;
            yi.copy_from_slice(v.as_slice());
            prev = cur;
            cur = next;
        }
        yh_out.copy_from_slice(yh.as_slice());
    }

    pub fn to_dense(&self) -> DMatrix<T> {
        let n = self.dim();
        let mut m = DMatrix::zeros(n, n);
        let nr = self.nr;
        let put = |m: &mut DMatrix<T>, r0: usize, c0: usize, b: &Matrix3<T>| {
            for a in 0..3 {
                for c in 0..3 {
                    m[(r0 + a, c0 + c)] += b[(a, c)];
                }
            }
        };
        put(&mut m, 0, 0, &self.hh);
        for i in 0..nr {
            let ri = 3 + 3 * i;
            let rj = 3 + 3 * ((i + 1) % nr);
            put(&mut m, 0, ri, &self.hr[i]);
            put(&mut m, ri, 0, &self.rh[i]);
            put(&mut m, ri, ri, &self.d[i]);
            put(&mut m, ri, rj, &self.up[i]);
            put(&mut m, rj, ri, &self.lo[i]);
        }
        m
    }

    /// Entry-wise map (e.g. real to complex).
    pub fn map<U: ComplexField<RealField = f64> + Copy>(&self, f: impl Fn(T) -> U + Copy) -> RingArrow<U> {
        let mm = |v: &Vec<Matrix3<T>>| v.iter().map(|b| b.map(f)).collect::<Vec<_>>();
        RingArrow {
            nr: self.nr,
            hh: self.hh.map(f),
            hr: mm(&self.hr),
            rh: mm(&self.rh),
            d: mm(&self.d),
            up: mm(&self.up),
            lo: mm(&self.lo),
        }
    }

    /// self += s · other.
    pub fn axpy(&mut self, s: T, other: &RingArrow<T>) {
        assert_eq!(self.nr, other.nr);
        self.hh += other.hh * s;
        for i in 0..self.nr {
            self.hr[i] += other.hr[i] * s;
            self.rh[i] += other.rh[i] * s;
            self.d[i] += other.d[i] * s;
            self.up[i] += other.up[i] * s;
            self.lo[i] += other.lo[i] * s;
        }
    }

    /// Σ sₖ Aₖ.
    pub fn combination(terms: &[(T, &RingArrow<T>)]) -> RingArrow<T> {
        let mut out = RingArrow::zeros(terms[0].1.nr);
        for (s, a) in terms {
            out.axpy(*s, a);
        }
        out
    }

    pub fn transpose(&self) -> RingArrow<T> {
        let nr = self.nr;
        RingArrow {
            nr,
            hh: self.hh.transpose(),
            hr: self.rh.iter().map(|b| b.transpose()).collect(),
            rh: self.hr.iter().map(|b| b.transpose()).collect(),
            d: self.d.iter().map(|b| b.transpose()).collect(),
            up: self.lo.iter().map(|b| b.transpose()).collect(),
            lo: self.up.iter().map(|b| b.transpose()).collect(),
        }
    }

    /// Largest entry modulus.
    pub fn max_abs(&self) -> f64 {
        let f = |b: &Matrix3<T>| b.iter().map(|v| v.modulus()).fold(0.0, f64::max);
        let mut m = f(&self.hh);
        for i in 0..self.nr {
            for b in [&self.hr[i], &self.rh[i], &self.d[i], &self.up[i], &self.lo[i]] {
                m = m.max(f(b));
            }
        }
        m
    }
}

const KL: usize = 5;
const BW: usize = 2 * KL + 1;

/// Bordered band LU of a [`RingArrow`] matrix.
#[derive(Clone, Debug)]
pub struct BorderedLu<T: ComplexField<RealField = f64> + Copy> {
    nr: usize,
    /// Band LU of A₁₁: row p holds columns p−5 … p+5.
    band: Vec<[T; BW]>,
    /// Y = A₁₁⁻¹ A₁₂ (m × 6).
    y: DMatrix<T>,
    /// A₂₁ (6 × m).
    a21: DMatrix<T>,
    /// LU of the Schur complement S (6 × 6).
    s_lu: nalgebra::LU<T, nalgebra::Const<6>, nalgebra::Const<6>>,
    /// Border DOFs whose value is pinned to zero.
    pins: Vec<usize>,
    /// Negative eigenvalues of the symmetric part of S (see [`BorderedLu::negative_inertia`]).
    s_sym_neg: usize,
}

/// Border index (0..6) of a global DOF in the border: hub 0..3, node 0 → 3..6.
fn border_index(global: usize) -> Option<usize> {
    (global < 6).then_some(global)
}

impl<T: ComplexField<RealField = f64> + Copy> BorderedLu<T> {
    pub fn new(a: &RingArrow<T>) -> Result<Self, SingularError> {
        Self::with_pins(a, &[])
    }

    /// Factorise with some border DOFs (hub DOFs 0..3 or node-0 DOFs 3..6) pinned to zero:
    /// their equations are replaced by x = 0 (e.g. the hub twist of a static problem without
    /// any torsional restraint).
    pub fn with_pins(a: &RingArrow<T>, pins: &[usize]) -> Result<Self, SingularError> {
        let nr = a.nr;
        let m = 3 * (nr - 1);
        let scale = a.max_abs().max(f64::MIN_POSITIVE);
        // A11 band: interior index p = 3(i−1)+k for node i ≥ 1.
        let mut band = vec![[T::zero(); BW]; m];
        let mut put = |r: usize, c: usize, v: T| {
            let k = c + KL - r;
            band[r][k] += v;
        };
        for i in 1..nr {
            let r0 = 3 * (i - 1);
            for p in 0..3 {
                for q in 0..3 {
                    put(r0 + p, r0 + q, a.d[i][(p, q)]);
                    if i + 1 < nr {
                        put(r0 + p, r0 + 3 + q, a.up[i][(p, q)]);
                        put(r0 + 3 + p, r0 + q, a.lo[i][(p, q)]);
                    }
                }
            }
        }
        // A12 (m×6) and A21 (6×m).
        let mut a12 = DMatrix::zeros(m, 6);
        let mut a21 = DMatrix::zeros(6, m);
        for i in 1..nr {
            let r0 = 3 * (i - 1);
            for p in 0..3 {
                for q in 0..3 {
                    a12[(r0 + p, q)] += a.rh[i][(p, q)];
                    a21[(q, r0 + p)] += a.hr[i][(q, p)];
                }
            }
        }
        for p in 0..3 {
            for q in 0..3 {
                // node 1 rows, node 0 cols: lo[0]; node nr−1 rows, node 0 cols: up[nr−1]
                a12[(p, 3 + q)] += a.lo[0][(p, q)];
                a12[(3 * (nr - 2) + p, 3 + q)] += a.up[nr - 1][(p, q)];
                // node 0 rows, node 1 cols: up[0]; node 0 rows, node nr−1 cols: lo[nr−1]
                a21[(3 + p, q)] += a.up[0][(p, q)];
                a21[(3 + p, 3 * (nr - 2) + q)] += a.lo[nr - 1][(p, q)];
            }
        }
        // Band LU without pivoting.
        let tiny = 1e-13 * scale;
        for k in 0..m {
            let piv = band[k][KL];
            if !(piv.modulus() > tiny) {
                return Err(SingularError {
                    row: 6 + k,
                    pivot: piv.modulus(),
                });
            }
            for i in (k + 1)..(k + KL + 1).min(m) {
                let l = band[i][k + KL - i] / piv;
                band[i][k + KL - i] = l;
                for j in (k + 1)..(k + KL + 1).min(m) {
                    let u = band[k][j + KL - k];
                    band[i][j + KL - i] -= l * u;
                }
            }
        }
        let mut lu = BorderedLu {
            nr,
            band,
            y: DMatrix::zeros(m, 6),
            a21,
            s_lu: SMatrix::<T, 6, 6>::identity().lu(),
            pins: pins.iter().filter_map(|&g| border_index(g)).collect(),
            s_sym_neg: 0,
        };
        let mut y = a12;
        for c in 0..6 {
            let mut col = y.column(c).clone_owned();
            lu.band_solve(col.as_mut_slice());
            y.set_column(c, &col);
        }
        let mut a22 = SMatrix::<T, 6, 6>::zeros();
        for p in 0..3 {
            for q in 0..3 {
                a22[(p, q)] = a.hh[(p, q)];
                a22[(p, 3 + q)] = a.hr[0][(p, q)];
                a22[(3 + p, q)] = a.rh[0][(p, q)];
                a22[(3 + p, 3 + q)] = a.d[0][(p, q)];
            }
        }
        let ay = &lu.a21 * &y;
        let mut s = a22;
        for p in 0..6 {
            for q in 0..6 {
                s[(p, q)] -= ay[(p, q)];
            }
        }
        let s_scale = s.iter().map(|v| v.modulus()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
        for &p in &lu.pins {
            for q in 0..6 {
                // row and column (the column multiplies x_p = 0): keeps a symmetric S symmetric
                s[(p, q)] = if p == q { T::from_real(s_scale) } else { T::zero() };
                if p != q {
                    s[(q, p)] = T::zero();
                }
            }
        }
        lu.s_sym_neg = {
            let sr = SMatrix::<f64, 6, 6>::from_fn(|i, j| 0.5 * (s[(i, j)].real() + s[(j, i)].real()));
            sr.symmetric_eigenvalues().iter().filter(|l| **l < 0.0).count()
        };
        let s_lu = s.lu();
        let u = s_lu.u();
        for k in 0..6 {
            let p = u[(k, k)].modulus();
            if !(p > 1e-13 * s_scale) {
                return Err(SingularError { row: k, pivot: p });
            }
        }
        lu.s_lu = s_lu;
        lu.y = y;
        Ok(lu)
    }

    /// Number of negative eigenvalues of A (pinned DOFs removed) when A is real symmetric:
    /// Sylvester's law of inertia on the band LDLᵀ (its pivots) plus Haynsworth's inertia
    /// additivity for the Schur complement, In(A) = In(A₁₁) + In(S). O(n).
    pub fn negative_inertia(&self) -> usize {
        self.band.iter().filter(|row| row[KL].real() < 0.0).count() + self.s_sym_neg
    }

    /// Forward and back substitution with the band LU, each row's terms in column order.
    /// A₁₁ is block tridiagonal in 3 × 3 blocks, and its LU without pivoting keeps the
    /// profile: row p of L is row p of A₁₁ less multiples of earlier rows of U, whose
    /// entries start no further left, so (by induction over p) L is zero left of A₁₁'s first
    /// entry in the row, and U likewise right of its last (the band argument of [GVL, §4.3]
    /// row by row). Row p = 3g + k (interior node g, DOF k) of L thus has its entries from
    /// the first column of node g − 1 (3 + k terms, not KL) and of U up to the last column of
    /// node g + 1 (5 − k terms); the substitutions leave the zeros out (fixed-length loops
    /// per DOF; the first and last node's rows in general loops).
    fn band_solve(&self, x: &mut [T]) {
        let m = self.band.len();
        assert_eq!(x.len(), m, "band_solve: length");
        assert_eq!(m % 3, 0, "band_solve: whole nodes");
        /// s − Σ_t row[F + t] w[t] over the N = KL − F window values w (column order).
        #[inline(always)]
        fn lower<T: ComplexField<RealField = f64> + Copy, const F: usize, const N: usize>(
            row: &[T; BW],
            w: &[T],
            mut s: T,
        ) -> T {
            let w: &[T; N] = w.try_into().expect("window");
            for t in 0..N {
                s -= row[F + t] * w[t];
            }
            s
        }
        /// s − Σ_t row[KL + 1 + t] w[t] over the N window values w (column order).
        #[inline(always)]
        fn upper<T: ComplexField<RealField = f64> + Copy, const N: usize>(row: &[T; BW], w: &[T], mut s: T) -> T {
            let w: &[T; N] = w.try_into().expect("window");
            for t in 0..N {
                s -= row[KL + 1 + t] * w[t];
            }
            s
        }
        let band = &self.band;
        // forward: node 0's rows over its own columns, then each node's from node g − 1's
        for p in 0..3.min(m) {
            let mut s = x[p];
            for k in 0..p {
                s -= band[p][k + KL - p] * x[k];
            }
            x[p] = s;
        }
        for p in (3..m).step_by(3) {
            x[p] = lower::<T, 2, 3>(&band[p], &x[p - 3..p], x[p]);
            x[p + 1] = lower::<T, 1, 4>(&band[p + 1], &x[p - 3..p + 1], x[p + 1]);
            x[p + 2] = lower::<T, 0, 5>(&band[p + 2], &x[p - 3..p + 2], x[p + 2]);
        }
        // back: the last node's rows over its own columns, then each node's to node g + 1's
        for p in (m.saturating_sub(3)..m).rev() {
            let mut s = x[p];
            for j in (p + 1)..m {
                s -= band[p][j + KL - p] * x[j];
            }
            x[p] = s / band[p][KL];
        }
        for p in (0..m.saturating_sub(3)).step_by(3).rev() {
            x[p + 2] = upper::<T, 3>(&band[p + 2], &x[p + 3..p + 6], x[p + 2]) / band[p + 2][KL];
            x[p + 1] = upper::<T, 4>(&band[p + 1], &x[p + 2..p + 6], x[p + 1]) / band[p + 1][KL];
            x[p] = upper::<T, 5>(&band[p], &x[p + 1..p + 6], x[p]) / band[p][KL];
        }
    }

    /// Solve A x = b (global numbering).
    pub fn solve(&self, b: &DVector<T>) -> DVector<T> {
        let mut x = b.clone();
        self.solve_in_place(x.as_mut_slice());
        x
    }

    /// Solve A x = b in place (`x` holds b on entry, global numbering), allocation-free: the
    /// interior unknowns are band-solved where they stand.
    pub fn solve_in_place(&self, x: &mut [T]) {
        let nr = self.nr;
        let m = 3 * (nr - 1);
        assert_eq!(x.len(), 3 + 3 * nr);
        let (border, z) = x.split_at_mut(6);
        self.band_solve(z);
        let mut r2 = SVector::<T, 6>::from_fn(|p, _| border[p]);
        // A₂₁ z, column by column of A₂₁ (column-major: contiguous), each row's sum in q order:
        // the hub rows over every interior column; node 0's rows couple to nodes 1 and n_r − 1
        // only (the ring's closure), so their sums run over those six columns (the others are
        // structural zeros, whose terms would add nothing)
        let a21 = self.a21.as_slice();
        let mut s = [T::zero(); 6];
        for (col, zq) in a21.chunks_exact(6).zip(z.iter()) {
            for p in 0..3 {
                s[p] += col[p] * *zq;
            }
        }
        for q in (0..3).chain(m - 3..m) {
            let col = &a21[6 * q..6 * q + 6];
            for p in 3..6 {
                s[p] += col[p] * z[q];
            }
        }
        for p in 0..6 {
            r2[p] -= s[p];
        }
        for &p in &self.pins {
            r2[p] = T::zero();
        }
        let x2 = self.s_lu.solve(&r2).expect("Schur complement checked nonsingular");
        border.copy_from_slice(x2.as_slice());
        // z − Y x₂ in one pass over z, each row's six terms subtracted in p order; four rows
        // at a time (independent sums, for the vector unit)
        let (y, xs) = (self.y.as_slice(), x2.as_slice());
        let cols: [&[T]; 6] = std::array::from_fn(|p| &y[p * m..(p + 1) * m]);
        let z = &mut z[..m];
        let whole = m - m % 4;
        for (b, zb) in z[..whole].chunks_exact_mut(4).enumerate() {
            let q = 4 * b;
            let mut zq: [T; 4] = zb.try_into().expect("four rows");
            for p in 0..6 {
                let c: &[T; 4] = cols[p][q..q + 4].try_into().expect("four rows");
                for k in 0..4 {
                    zq[k] -= c[k] * xs[p];
                }
            }
            zb.copy_from_slice(&zq);
        }
        for q in whole..m {
            let mut zq = z[q];
            for p in 0..6 {
                zq -= cols[p][q] * xs[p];
            }
            z[q] = zq;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    /// A random-ish diagonally dominant ring-arrow matrix.
    fn sample(nr: usize) -> RingArrow<f64> {
        let mut a = RingArrow::zeros(nr);
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let blk = |rnd: &mut dyn FnMut() -> f64| Matrix3::from_fn(|_, _| rnd());
        a.hh = blk(&mut rnd);
        for i in 0..nr {
            a.hr[i] = blk(&mut rnd);
            a.rh[i] = blk(&mut rnd);
            a.d[i] = blk(&mut rnd) + Matrix3::identity() * 10.0;
            a.up[i] = blk(&mut rnd);
            a.lo[i] = blk(&mut rnd);
        }
        a.hh += Matrix3::identity() * (10.0 * nr as f64);
        a
    }

    #[test]
    fn solve_matches_dense_and_matvec() {
        let a = sample(7);
        let n = a.dim();
        let b = DVector::from_fn(n, |i, _| (i as f64 * 0.37).sin());
        let dense = a.to_dense();
        assert!((dense.clone() * &b - a.mul(&b)).norm() < 1e-12);
        let lu = BorderedLu::new(&a).unwrap();
        let x = lu.solve(&b);
        assert!((&dense * &x - &b).norm() < 1e-10 * b.norm());
        // complex version
        let ac = a.map(|v| Complex64::new(v, 0.3 * v));
        let bc = b.map(|v| Complex64::new(v, -v));
        let xc = BorderedLu::new(&ac).unwrap().solve(&bc);
        assert!((ac.to_dense() * &xc - &bc).norm() < 1e-10 * bc.norm());
        assert_eq!(a.transpose().to_dense(), dense.transpose());
    }

    #[test]
    fn pinned_border_dof_is_zero_and_others_solve_reduced_system() {
        let a = sample(5);
        let n = a.dim();
        let b = DVector::from_fn(n, |i, _| 1.0 + i as f64);
        let x = BorderedLu::with_pins(&a, &[2]).unwrap().solve(&b);
        assert_eq!(x[2], 0.0);
        let d = a.to_dense();
        let r = &d * &x - &b;
        for i in 0..n {
            if i != 2 {
                assert!(r[i].abs() < 1e-10, "row {i}: {}", r[i]);
            }
        }
    }

    #[test]
    fn inertia_counts_negative_eigenvalues_of_symmetric_matrices() {
        let a = sample(6);
        let mut s = RingArrow::combination(&[(0.5, &a), (0.5, &a.transpose())]);
        // shift to get a few negative eigenvalues
        let d = s.to_dense();
        let mut ev: Vec<f64> = d.clone().symmetric_eigenvalues().iter().copied().collect();
        ev.sort_by(f64::total_cmp);
        let shift = 0.5 * (ev[3] + ev[4]);
        for i in 0..s.dim() {
            s.add(i, i, -shift);
        }
        assert_eq!(BorderedLu::new(&s).unwrap().negative_inertia(), 4);
    }

    #[test]
    fn singular_matrix_reported() {
        let a = RingArrow::<f64>::zeros(4);
        assert!(BorderedLu::new(&a).is_err());
    }
}
