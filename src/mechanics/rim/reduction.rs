//! Modal reduction of the flexible rim with static correction (`rim.reduction = modal`,
//! `docs/models.md#rim-reduction`).
//!
//! The hub-frame state of the rim machine is q = (ξ, η, ψ, u_ring), the ring DOFs relative to
//! the hub. The reduced model keeps the hub translations and the rotor lead as physical
//! coordinates and writes the ring as u_ring = V z:
//!
//! q = T (h, z),  T = ⎡I₃ 0⎤
//!                    ⎣0  V⎦,
//!
//! V (3n_r × r_V) M_rr-orthonormal (VᵀM_rrV = I). Its columns are, in this order
//! (Craig–Bampton with the interface fixed at the hub, extended by static correction
//! [CB68], [GR15] (modal truncation with static correction)):
//!
//! 1. the r lowest fixed-interface modes of the ring: (K_rr − λ M_rr)φ = 0 with the hub held,
//!    K = K_s − Ω_ref² M̃ the symmetric part of the speed model's stiffness at its reference
//!    speed (the centrifugal softening and hoop stiffening of the spinning rim included),
//!    M the ring's mass;
//! 2. the static responses K_rr⁻¹ f of the loads that reach the ring: the hub coupling columns
//!    of K, M, G and M̃ (the ring's response to a hub translation, its acceleration, Coriolis and
//!    centrifugal couplings), the rotor acceleration load e₀, the centrifugal load f_c, the
//!    radial magnetic preload, the shape loads F̂ₛ (real and imaginary parts), the pole torque
//!    pattern, and unit radial and tangential pole-force patterns of wave numbers 0 and 1 (the
//!    pull of an eccentric rotor); each orthogonalised against the columns before it
//!    (M_rr-Gram–Schmidt, twice) and dropped when less than [`STATIC_DROP`] of it is left;
//!
//! then rotated to the Rayleigh–Ritz vectors of their span (the same span: the same reduced
//! model), so that VᵀM_rrV = I and VᵀK_rrV = Λ: the projected mass and reference stiffness are
//! diagonal on the ring but for their hub border, and [`ReducedOps`] multiplies them so.
//!
//! The reduced equations are the Galerkin projection Tᵀ R(T z) = 0 of the full residual
//! (`sim::rim::reduced`): every law — the per-pole forces, the Maxwell law, the shape loads,
//! the electrical coupling — is evaluated on the reconstructed physical displacements and
//! projected back with Tᵀ, so that the reduced model is the full one restricted to span T.

use super::speed::SpeedModel;
use super::{dof, magnetic, RimParams};
use nalgebra::{DMatrix, DVector, DVectorView, DVectorViewMut};

/// A static-correction vector is dropped when its M-norm after orthogonalisation is below this
/// fraction of its norm before: it is then (to this relative accuracy) in the span already, and
/// keeping it would make the reduced mass matrix ill-conditioned (its smallest eigenvalue is
/// about the square of the kept fraction).
pub const STATIC_DROP: f64 = 1e-6;

/// What a column of V is.
#[derive(Clone, Debug, PartialEq)]
pub enum Column {
    /// A fixed-interface ring mode: its frequency [Hz] at the reference speed (negative when
    /// the mode is statically unstable there) and its dominant wave number.
    Mode { frequency_hz: f64, wave_number: usize },
    /// A static-correction vector: the load it answers.
    Static { load: &'static str },
}

/// The reduction basis T of the rim.
#[derive(Clone, Debug)]
pub struct RimBasis {
    /// Full DOFs 3 + 3n_r.
    pub n: usize,
    /// Ring part V (3n_r × r_V), M_rr-orthonormal.
    pub v: DMatrix<f64>,
    /// M_rr V: the projection z = (M_rr V)ᵀ u_ring (exact on span V).
    pub mv: DMatrix<f64>,
    /// Vᵀ (the projection of a tangent by one matrix product).
    vt: DMatrix<f64>,
    pub columns: Vec<Column>,
    /// The pole rows of T (n_p × dim): row j gives the face lead w_j = v_j + d_f ψ_j of pole j
    /// on z (a velocity on ż).
    pub faces: DMatrix<f64>,
    /// The pole rows of T for the radial displacement u_j of pole j's node relative to the hub
    /// (n_p × dim; zero on the hub columns): the air gaps of [`magnetic::gaps`] on z.
    pub radial: DMatrix<f64>,
    /// Column j: Tᵀ b_j, the generalised force of a unit tangential force on pole j (rows
    /// v_j, ψ_j with d_f, hub ê_θ); also, transposed, the pole's velocity w_j + ê_θ·ḣ on ż.
    pub loads: DMatrix<f64>,
    /// w̄ = face_meanᵀz (the mean of the rows of `faces`).
    pub face_mean: DVector<f64>,
    /// Column j: Tᵀc_j, c_j = e_{u_j} + ê_r,j on the hub: the generalised force of a unit radial
    /// force on pole j (the Maxwell law's per-pole remainder).
    pub pulls: DMatrix<f64>,
}

/// Why the basis could not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BasisError {
    #[error("rim.modes = {modes} exceeds the {dofs} ring DOFs of the mesh")]
    TooManyModes { modes: usize, dofs: usize },
    #[error("the ring's mass matrix is not positive definite")]
    Mass,
    #[error("the ring's stiffness with the hub held is singular")]
    Stiffness,
}

/// Dominant wave number of a ring vector: the k of the largest Σ|Û_k|² over the node
/// displacements (u, v, ψ) as functions of the node angle 2πi/n_r.
fn wave_number(phi: &[f64], nr: usize) -> usize {
    let mut best = (0, -1.0);
    for k in 0..=nr / 2 {
        let mut e = 0.0;
        for c in 0..3 {
            let (mut re, mut im) = (0.0, 0.0);
            for i in 0..nr {
                let a = 2.0 * std::f64::consts::PI * (k * i) as f64 / nr as f64;
                re += phi[3 * i + c] * a.cos();
                im -= phi[3 * i + c] * a.sin();
            }
            e += re * re + im * im;
        }
        if e > best.1 {
            best = (k, e);
        }
    }
    best.0
}

/// The Rayleigh–Ritz vectors of span V: V Y with (VᵀKV) Y = (VᵀMV) Y Λ, YᵀVᵀMVY = I, in
/// ascending order of λ — the same span, now M-orthonormal and K-orthogonal to round-off, so
/// that the projected mass and stiffness at the reference speed are the identity and a diagonal
/// on the ring (their hub border aside; [`ReducedOps`] multiplies them so). The kept modes are
/// Ritz vectors already (K-orthogonal to everything M-orthogonal to them) and stay first, their
/// frequencies the Ritz values': a static correction is M-orthogonal to the kept modes, so its
/// Rayleigh quotient is at least the first dropped eigenvalue. The corrections keep their load
/// labels in their order (each Ritz vector past the modes mixes them).
fn ritz(
    v: DMatrix<f64>,
    krr: &DMatrix<f64>,
    mrr: &DMatrix<f64>,
    mut columns: Vec<Column>,
    nr: usize,
) -> Result<(DMatrix<f64>, Vec<Column>), BasisError> {
    let a = v.transpose() * (krr * &v);
    let b = v.transpose() * (mrr * &v);
    let (a, b) = ((&a + a.transpose()) * 0.5, (&b + b.transpose()) * 0.5);
    let l = b.cholesky().ok_or(BasisError::Mass)?.l();
    let li_a = l.solve_lower_triangular(&a).ok_or(BasisError::Mass)?;
    let c = l.solve_lower_triangular(&li_a.transpose()).ok_or(BasisError::Mass)?;
    let eig = ((&c + c.transpose()) * 0.5).symmetric_eigen();
    let mut order: Vec<usize> = (0..c.nrows()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let y = DMatrix::from_columns(&order.iter().map(|&i| eig.eigenvectors.column(i)).collect::<Vec<_>>());
    let y = l.transpose().solve_upper_triangular(&y).ok_or(BasisError::Mass)?;
    let w = v * y;
    for (c, &i) in columns.iter_mut().zip(&order) {
        if let Column::Mode { .. } = c {
            let lam = eig.eigenvalues[i];
            *c = Column::Mode {
                frequency_hz: lam.signum() * lam.abs().sqrt() / (2.0 * std::f64::consts::PI),
                wave_number: 0,
            };
        }
    }
    for (j, c) in columns.iter_mut().enumerate() {
        if let Column::Mode { wave_number, .. } = c {
            *wave_number = self::wave_number(w.column(j).as_slice(), nr);
        }
    }
    Ok((w, columns))
}

impl RimBasis {
    /// The basis of `modes` fixed-interface modes plus the static corrections (module doc).
    pub fn new(speed: &SpeedModel, p: &RimParams, modes: usize) -> Result<Self, BasisError> {
        let n = speed.ndof();
        let nr = speed.nr;
        let nd = 3 * nr;
        if modes > nd {
            return Err(BasisError::TooManyModes { modes, dofs: nd });
        }
        let w = speed.omega_ref;
        let k_full = speed.k.to_dense() - speed.m_cent.to_dense() * (w * w);
        let k_sym = (&k_full + k_full.transpose()) * 0.5;
        let m_full = speed.m.to_dense();
        let m_sym = (&m_full + m_full.transpose()) * 0.5;
        let krr = k_sym.view((3, 3), (nd, nd)).into_owned();
        let mrr = m_sym.view((3, 3), (nd, nd)).into_owned();
        // (K − λM)φ = 0 as the symmetric A = L⁻¹KL⁻ᵀ, M = LLᵀ
        let l = mrr.clone().cholesky().ok_or(BasisError::Mass)?.l();
        let li_k = l.solve_lower_triangular(&krr).ok_or(BasisError::Mass)?;
        let a = l.solve_lower_triangular(&li_k.transpose()).ok_or(BasisError::Mass)?;
        let a = (&a + a.transpose()) * 0.5;
        let eig = a.symmetric_eigen();
        let mut order: Vec<usize> = (0..nd).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let lt = l.transpose();
        let mut cols: Vec<DVector<f64>> = Vec::new();
        let mut columns = Vec::new();
        for &i in order.iter().take(modes) {
            let y = eig.eigenvectors.column(i).into_owned();
            let phi = lt.solve_upper_triangular(&y).ok_or(BasisError::Mass)?;
            let lam = eig.eigenvalues[i];
            columns.push(Column::Mode {
                frequency_hz: lam.signum() * lam.abs().sqrt() / (2.0 * std::f64::consts::PI),
                wave_number: wave_number(phi.as_slice(), nr),
            });
            cols.push(phi);
        }
        // the static corrections
        let klu = krr.clone().lu();
        let ring = |f: &DVector<f64>| f.rows(3, nd).into_owned();
        let mut loads: Vec<(&'static str, DVector<f64>)> = Vec::new();
        let g = speed.gyro.to_dense();
        let mc = speed.m_cent.to_dense();
        for (name, mat) in [
            ("hub stiffness coupling", &k_full),
            ("hub inertia coupling", &m_full),
            ("hub Coriolis coupling", &g),
            ("hub centrifugal coupling", &mc),
        ] {
            for c in [dof::XI, dof::ETA] {
                loads.push((name, mat.view((3, c), (nd, 1)).column(0).into_owned()));
            }
        }
        loads.push(("rotor acceleration", ring(&speed.e0)));
        loads.push(("centrifugal load", ring(&speed.f_c)));
        loads.push(("magnetic preload", ring(&speed.f_mag1)));
        for (_, f) in &speed.harmonics1 {
            loads.push(("shape load", ring(&f.map(|z| z.re))));
            loads.push(("shape load", ring(&f.map(|z| z.im))));
        }
        loads.push(("pole torque", ring(&speed.torque_pattern())));
        let df = magnetic::face_offset(p);
        // wave numbers 0 and 1: cos 0, cos α_j, sin α_j
        for (k, phase) in [(0.0, 0.0), (1.0, 0.0), (1.0, -0.5 * std::f64::consts::PI)] {
            let (mut fr, mut ft) = (DVector::zeros(nd), DVector::zeros(nd));
            for j in 0..p.pole_count {
                let s = (k * magnetic::pole_angle(p, j) + phase).cos();
                let node = p.pole_node(j);
                fr[dof::u(node) - 3] += s;
                ft[dof::v(node) - 3] += s;
                ft[dof::psi(node) - 3] += df * s;
            }
            loads.push(("radial pole forces", fr));
            loads.push(("tangential pole forces", ft));
        }
        let mnorm = |x: &DVector<f64>| x.dot(&(&mrr * x)).max(0.0).sqrt();
        let mut mcols: Vec<DVector<f64>> = cols.iter().map(|c| &mrr * c).collect();
        for (name, f) in loads {
            if f.amax() == 0.0 {
                continue;
            }
            let mut x = klu.solve(&f).ok_or(BasisError::Stiffness)?;
            let before = mnorm(&x);
            if !(before.is_finite() && before > 0.0) {
                continue;
            }
            for _ in 0..2 {
                for (c, mc) in cols.iter().zip(&mcols) {
                    let proj = x.dot(mc);
                    x.axpy(-proj, c, 1.0);
                }
            }
            let after = mnorm(&x);
            if after > STATIC_DROP * before {
                let x = x / after;
                mcols.push(&mrr * &x);
                cols.push(x);
                columns.push(Column::Static { load: name });
            }
        }
        let (v, columns) = ritz(DMatrix::from_columns(&cols), &krr, &mrr, columns, nr)?;
        let mv = &mrr * &v;
        let vt = v.transpose();
        let mut basis = RimBasis {
            n,
            v,
            mv,
            vt,
            columns,
            faces: DMatrix::zeros(0, 0),
            radial: DMatrix::zeros(0, 0),
            loads: DMatrix::zeros(0, 0),
            face_mean: DVector::zeros(0),
            pulls: DMatrix::zeros(0, 0),
        };
        basis.pole_rows(p);
        Ok(basis)
    }

    /// The pole rows `faces`, `radial`, `loads` and `face_mean` of T.
    fn pole_rows(&mut self, p: &RimParams) {
        let (n, k, np) = (self.n, self.dim(), p.pole_count);
        let df = magnetic::face_offset(p);
        let (mut faces, mut radial, mut loads) = (DMatrix::zeros(np, k), DMatrix::zeros(np, k), DMatrix::zeros(k, np));
        let mut pulls = DMatrix::zeros(k, np);
        let mut f = DVector::zeros(n);
        let mut out = DVector::zeros(k);
        for j in 0..np {
            let node = p.pole_node(j);
            let (_, e) = super::pole::polar_basis(magnetic::pole_angle(p, j));
            f.fill(0.0);
            f[dof::v(node)] = 1.0;
            f[dof::psi(node)] = df;
            self.restrict(f.as_slice(), out.as_mut_slice());
            faces.row_mut(j).copy_from(&out.transpose());
            f[dof::XI] = e[0];
            f[dof::ETA] = e[1];
            self.restrict(f.as_slice(), out.as_mut_slice());
            loads.column_mut(j).copy_from(&out);
            f.fill(0.0);
            f[dof::u(node)] = 1.0;
            self.restrict(f.as_slice(), out.as_mut_slice());
            out[dof::XI] = 0.0;
            out[dof::ETA] = 0.0;
            radial.row_mut(j).copy_from(&out.transpose());
            let (er, _) = super::pole::polar_basis(magnetic::pole_angle(p, j));
            out[dof::XI] = er[0];
            out[dof::ETA] = er[1];
            pulls.column_mut(j).copy_from(&out);
        }
        self.pulls = pulls;
        self.face_mean = faces.row_sum().transpose() / np as f64;
        self.faces = faces;
        self.radial = radial;
        self.loads = loads;
    }

    /// One line on what the basis keeps: the modes (frequency at the reference speed, wave
    /// number) and the static corrections by load.
    pub fn describe(&self) -> String {
        let modes: Vec<String> = self
            .columns
            .iter()
            .filter_map(|c| match c {
                Column::Mode {
                    frequency_hz,
                    wave_number,
                } => Some(format!("{frequency_hz:.2} Hz (n = {wave_number})")),
                Column::Static { .. } => None,
            })
            .collect();
        let mut loads: Vec<&str> = Vec::new();
        for c in &self.columns {
            if let Column::Static { load } = c {
                if !loads.contains(load) {
                    loads.push(load);
                }
            }
        }
        let statics = self.columns.len() - modes.len();
        format!(
            "rim: {} fixed-interface ring modes [{}] and {statics} static corrections ({}); hub, rotor lead and electrical states physical; {} reduced DOFs for {}",
            modes.len(),
            modes.join(", "),
            loads.join(", "),
            self.dim(),
            self.n
        )
    }

    /// Reduced DOFs 3 + r_V.
    pub fn dim(&self) -> usize {
        3 + self.v.ncols()
    }

    /// q = T z (lengths n and [`RimBasis::dim`]).
    pub fn expand(&self, z: &[f64], q: &mut [f64]) {
        q[..3].copy_from_slice(&z[..3]);
        let nd = q.len() - 3;
        let mut ring = DVectorViewMut::from_slice(&mut q[3..], nd);
        let zr = DVectorView::from_slice(&z[3..], z.len() - 3);
        ring.gemv(1.0, &self.v, &zr, 0.0);
    }

    /// z = the coordinates of q on T: the hub DOFs and (M_rr V)ᵀ u_ring (exact when q is in
    /// span T).
    pub fn project(&self, q: &[f64], z: &mut [f64]) {
        z[..3].copy_from_slice(&q[..3]);
        Self::tr_mul(&self.mv, &q[3..], &mut z[3..]);
    }

    /// Tᵀ r: the generalised forces of the reduced coordinates.
    pub fn restrict(&self, r: &[f64], out: &mut [f64]) {
        out[..3].copy_from_slice(&r[..3]);
        Self::tr_mul(&self.v, &r[3..], &mut out[3..]);
    }

    /// out = aᵀx.
    fn tr_mul(a: &DMatrix<f64>, x: &[f64], out: &mut [f64]) {
        let k = out.len();
        let mut o = DVectorViewMut::from_slice(out, k);
        o.gemv_tr(1.0, a, &DVectorView::from_slice(x, x.len()), 0.0);
    }

    /// TᵀW of a matrix W with n rows (e.g. the tangent times T).
    pub fn restrict_matrix(&self, w: &DMatrix<f64>) -> DMatrix<f64> {
        let nd = self.n - 3;
        let mut out = DMatrix::zeros(self.dim(), w.ncols());
        out.rows_mut(0, 3).copy_from(&w.rows(0, 3));
        out.rows_mut(3, self.v.ncols()).gemm(1.0, &self.vt, &w.rows(3, nd), 0.0);
        out
    }

    /// Column j of T as a full vector into `out` (length n).
    pub fn column_into(&self, j: usize, out: &mut [f64]) {
        out.iter_mut().for_each(|x| *x = 0.0);
        if j < 3 {
            out[j] = 1.0;
        } else {
            out[3..].copy_from_slice(self.v.column(j - 3).as_slice());
        }
    }
}

/// Default of `rim.modes`: 14 fixed-interface modes. On the prototype (and any ring of
/// Paper B's proportions) the lowest 14 are the bending pairs of wave numbers 1…6 and both
/// n = 0 modes (the ring's twist on the plates and the extensional mode): the wave numbers
/// whose frequencies the ring mesh is validated for (n = 2…6 and the extensional mode,
/// [`super::RING_MIN_ELEMENTS`]), the eccentric pull and unbalance (n = 1) and the stator and
/// rotor shapes of the validation cases (n = 2, 3). The static corrections carry the
/// quasi-static response to every load pattern besides; the error against the full model with
/// this default and its fall with r: `tests/rim_reduced.rs`.
pub const DEFAULT_MODES: usize = 14;

// The dense kernels of the reduced coordinates. Each is written once (`*_body`, inlined) and
// compiled twice, for the baseline and with AVX enabled; the AVX instance is taken when the
// processor has it. Every lane performs the same operations in the same order either way (no
// fused multiply-add, no reassociation: Rust contracts neither), so the results are bit for bit
// the same on every x86-64 processor — AVX only halves the instructions of the 4-wide sums.

/// Whether the processor runs the AVX instances of the kernels (detected once by std).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn has_avx() -> bool {
    std::arch::is_x86_feature_detected!("avx")
}

/// Defines `pub fn $name` dispatching to `$body` compiled for AVX or for the baseline.
macro_rules! kernel {
    ($(#[$doc:meta])* $vis:vis $name:ident, $avx:ident, $body:ident, ($($arg:ident: $ty:ty),*) $(-> $ret:ty)?) => {
        $(#[$doc])*
        #[inline]
        $vis fn $name($($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            {
                if has_avx() {
                    // SAFETY: the processor supports AVX (checked just above); the function is
                    // the portable kernel compiled with AVX enabled, no other requirement.
                    return unsafe { $avx($($arg),*) };
                }
            }
            $body($($arg),*)
        }

        $(#[$doc])*
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx")]
        unsafe fn $avx($($arg: $ty),*) $(-> $ret)? {
            $body($($arg),*)
        }
    };
}

kernel!(
    /// y += A x for the column-major A (rows of y, columns of x): column by column, so that the
    /// inner loop is a contiguous axpy.
    pub add_mul, add_mul_avx, add_mul_body, (a: &DMatrix<f64>, x: &[f64], y: &mut [f64])
);

#[inline(always)]
fn add_mul_body(a: &DMatrix<f64>, x: &[f64], y: &mut [f64]) {
    let r = a.nrows();
    if r == 0 {
        return;
    }
    for (col, &xj) in a.as_slice().chunks_exact(r).zip(x) {
        for (yi, &aij) in y.iter_mut().zip(col) {
            *yi += aij * xj;
        }
    }
}

/// aᵀb over the shorter length, in four interleaved partial sums (so that the compiler can
/// keep them in vector registers; their order is fixed, so the result is too).
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (mut ca, mut cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let mut s = [0.0f64; 4];
    for (x, y) in (&mut ca).zip(&mut cb) {
        s[0] += x[0] * y[0];
        s[1] += x[1] * y[1];
        s[2] += x[2] * y[2];
        s[3] += x[3] * y[3];
    }
    let mut r = (s[0] + s[2]) + (s[1] + s[3]);
    for (x, y) in ca.remainder().iter().zip(cb.remainder()) {
        r += x * y;
    }
    r
}

/// A constant r × n matrix for its products with vectors: column-major with each column padded
/// to a multiple of four rows (zeros), so that y = A x runs over blocks of 16, 8 and 4 rows whose
/// sums stay in registers, one column (x_j broadcast) at a time. Row i's sum is
/// Σ_j a_ij x_j in the order of j from 0.0, the same on every instance of the kernel.
#[derive(Clone, Debug, Default)]
pub struct Dense {
    rows: usize,
    padded: usize,
    cols: usize,
    data: Vec<f64>,
}

impl Dense {
    pub fn new(a: &DMatrix<f64>) -> Self {
        let (rows, cols) = a.shape();
        let padded = rows.div_ceil(4) * 4;
        let mut data = vec![0.0; padded * cols];
        for j in 0..cols {
            data[j * padded..j * padded + rows].copy_from_slice(a.column(j).as_slice());
        }
        Dense {
            rows,
            padded,
            cols,
            data,
        }
    }

    /// Shape r × n, zero (allocates only when it grows).
    pub fn resize(&mut self, rows: usize, cols: usize) {
        self.rows = rows;
        self.cols = cols;
        self.padded = rows.div_ceil(4) * 4;
        self.data.clear();
        self.data.resize(self.padded * cols, 0.0);
    }

    /// Column j's r entries.
    pub fn column_mut(&mut self, j: usize) -> &mut [f64] {
        let at = j * self.padded;
        &mut self.data[at..at + self.rows]
    }

    pub fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    /// y = A x (`add`: y += A x); x of length n, y of length r.
    #[inline]
    pub fn mul(&self, x: &[f64], y: &mut [f64], add: bool) {
        dense_mul(self, &x[..self.cols], &mut y[..self.rows], add);
    }

    /// y = A x and u = A w in one pass over A.
    #[inline]
    pub fn mul2(&self, x: &[f64], w: &[f64], y: &mut [f64], u: &mut [f64]) {
        dense_mul2(
            self,
            &x[..self.cols],
            &w[..self.cols],
            &mut y[..self.rows],
            &mut u[..self.rows],
        );
    }
}

/// The sums of rows r0 … r0 + B of A x.
#[inline(always)]
fn block<const B: usize>(a: &Dense, r0: usize, x: &[f64]) -> [f64; B] {
    let mut acc = [0.0; B];
    for (col, &xj) in a.data.chunks_exact(a.padded).zip(x) {
        let c: &[f64; B] = col[r0..r0 + B].try_into().expect("block");
        for l in 0..B {
            acc[l] += c[l] * xj;
        }
    }
    acc
}

/// The sums of rows r0 … r0 + B of A x and A w.
#[inline(always)]
fn block2<const B: usize>(a: &Dense, r0: usize, x: &[f64], w: &[f64]) -> ([f64; B], [f64; B]) {
    let (mut acc, mut acw) = ([0.0; B], [0.0; B]);
    for ((col, &xj), &wj) in a.data.chunks_exact(a.padded).zip(x).zip(w) {
        let c: &[f64; B] = col[r0..r0 + B].try_into().expect("block");
        for l in 0..B {
            acc[l] += c[l] * xj;
            acw[l] += c[l] * wj;
        }
    }
    (acc, acw)
}

/// y[r0..] = (or +=) the block's sums (its rows below r).
#[inline(always)]
fn put<const B: usize>(y: &mut [f64], r0: usize, sums: &[f64; B], add: bool) {
    match y.get_mut(r0..r0 + B) {
        Some(dst) => {
            let dst: &mut [f64; B] = dst.try_into().expect("block");
            for l in 0..B {
                dst[l] = if add { dst[l] + sums[l] } else { sums[l] };
            }
        }
        None => {
            for (yi, &s) in y.iter_mut().skip(r0).zip(sums) {
                *yi = if add { *yi + s } else { s };
            }
        }
    }
}

kernel!(
    /// y = A x or y += A x of a [`Dense`].
    dense_mul, dense_mul_avx, dense_mul_body, (a: &Dense, x: &[f64], y: &mut [f64], add: bool)
);

#[inline(always)]
fn dense_mul_body(a: &Dense, x: &[f64], y: &mut [f64], add: bool) {
    // up to 48 rows in one pass over the columns (the sums of every row in registers)
    macro_rules! whole {
        ($($b:literal)*) => {
            match a.padded {
                $($b => {
                    put(y, 0, &block::<$b>(a, 0, x), add);
                    return;
                })*
                _ => {}
            }
        };
    }
    whole!(4 8 12 16 20 24 28 32 36 40 44 48);
    let mut r0 = 0;
    while r0 + 16 <= a.padded {
        put(y, r0, &block::<16>(a, r0, x), add);
        r0 += 16;
    }
    if r0 + 8 <= a.padded {
        put(y, r0, &block::<8>(a, r0, x), add);
        r0 += 8;
    }
    if r0 + 4 <= a.padded {
        put(y, r0, &block::<4>(a, r0, x), add);
    }
}

kernel!(
    /// y = A x and u = A w of a [`Dense`].
    dense_mul2, dense_mul2_avx, dense_mul2_body, (a: &Dense, x: &[f64], w: &[f64], y: &mut [f64], u: &mut [f64])
);

#[inline(always)]
fn dense_mul2_body(a: &Dense, x: &[f64], w: &[f64], y: &mut [f64], u: &mut [f64]) {
    let mut r0 = 0;
    while r0 + 16 <= a.padded {
        let (s, t) = block2::<16>(a, r0, x, w);
        put(y, r0, &s, false);
        put(u, r0, &t, false);
        r0 += 16;
    }
    if r0 + 8 <= a.padded {
        let (s, t) = block2::<8>(a, r0, x, w);
        put(y, r0, &s, false);
        put(u, r0, &t, false);
        r0 += 8;
    }
    if r0 + 4 <= a.padded {
        let (s, t) = block2::<4>(a, r0, x, w);
        put(y, r0, &s, false);
        put(u, r0, &t, false);
    }
}

kernel!(
    /// [`ReducedOps::residual_into`].
    #[allow(clippy::too_many_arguments)]
    residual_kernel, residual_kernel_avx, residual_body, (ops: &ReducedOps, speed: &SpeedModel, z: &[f64], zd: &[f64], zdd: &[f64], theta: f64, d: &super::speed::Drive, r: &mut [f64], w: &mut OpsWork)
);

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn residual_body(
    ops: &ReducedOps,
    speed: &SpeedModel,
    z: &[f64],
    zd: &[f64],
    zdd: &[f64],
    theta: f64,
    d: &super::speed::Drive,
    r: &mut [f64],
    w: &mut OpsWork,
) {
    ops.residual_terms(speed, z, zd, zdd, theta, d, r, w);
}

/// The element-wise part of [`ReducedOps::residual_into`]: e + Gz, f_c + M̃z into `e_gu`,
/// `fc_mq`, and r += (e + Gz)Ω̇ + 2Ω Gż + (Ω_ref² − Ω²)M̃z − Ω² f_c − F_m (`c` = (Ω̇, 2Ω,
/// Ω_ref² − Ω², Ω²)); its own function, so that its slices are known apart and the loop runs
/// on vectors.
#[inline(always)]
fn combine(
    [e0, fc, fmag]: [&[f64]; 3],
    [gu, mq, t]: [&[f64]; 3],
    [domega, w2, dm, o2]: [f64; 4],
    e_gu: &mut [f64],
    fc_mq: &mut [f64],
    r: &mut [f64],
) {
    let k = r.len();
    let (e0, fc, fmag, gu, mq, t) = (&e0[..k], &fc[..k], &fmag[..k], &gu[..k], &mq[..k], &t[..k]);
    let (e_gu, fc_mq) = (&mut e_gu[..k], &mut fc_mq[..k]);
    for i in 0..k {
        e_gu[i] = e0[i] + gu[i];
        fc_mq[i] = fc[i] + mq[i];
        r[i] += e_gu[i] * domega + t[i] * w2 + mq[i] * dm - fc[i] * o2 - fmag[i];
    }
}

/// Work vectors of the projected operators (sizes k and n_p; contents never outlive a call),
/// so that a residual, a tangent or a power allocates nothing once sized.
#[derive(Clone, Debug, Default)]
pub struct OpsWork {
    gu: Vec<f64>,
    mq: Vec<f64>,
    e_gu: Vec<f64>,
    fc_mq: Vec<f64>,
    t: Vec<f64>,
    fs: Vec<f64>,
    dfs: Vec<f64>,
    w: Vec<f64>,
    wd: Vec<f64>,
    f: Vec<f64>,
}

impl OpsWork {
    #[inline]
    fn size(&mut self, k: usize, np: usize) {
        if self.gu.len() == k && self.w.len() == np {
            return;
        }
        self.resize(k, np);
    }

    #[cold]
    fn resize(&mut self, k: usize, np: usize) {
        for v in [
            &mut self.gu,
            &mut self.mq,
            &mut self.e_gu,
            &mut self.fc_mq,
            &mut self.t,
            &mut self.fs,
            &mut self.dfs,
        ] {
            v.resize(k, 0.0);
        }
        for v in [&mut self.w, &mut self.wd, &mut self.f] {
            v.resize(np, 0.0);
        }
    }
}

/// The speed model's operators projected on T once: its residual ([`SpeedModel::residual`]),
/// tangent ([`SpeedModel::effective`]), powers and pull potential in the reduced coordinates
/// without reconstructing the ring — X_r = TᵀXT for the matrices, x_r = Tᵀx for the loads, the
/// pole faces w_j = f_jᵀTz and the pole loads Tᵀb_j ([`RimBasis::faces`],
/// [`RimBasis::loads`]). With the salient-pole drive the pole forces are affine in the faces
/// (`sim::rim::electrical`), so that their load is P z with P = Σ_j (Tᵀb_j)(Tᵀf_j)ᵀ projected
/// once. Built for one speed model (its excitation and reference speed); equal to the Galerkin
/// projection Tᵀ R(Tz, Tż, Tz̈) to round-off (`tests/rim_reduced.rs`).
#[derive(Clone, Debug)]
pub struct ReducedOps {
    /// (excitation, Ω_ref) of the speed model the operators were projected from.
    pub of: (f64, f64),
    m: DMatrix<f64>,
    c: DMatrix<f64>,
    k: DMatrix<f64>,
    g: DMatrix<f64>,
    mc: DMatrix<f64>,
    kmag1: DMatrix<f64>,
    e0: DVector<f64>,
    fc: DVector<f64>,
    fmag: DVector<f64>,
    fmag1: DVector<f64>,
    harmonics: Vec<(i32, DVector<num_complex::Complex64>)>,
    harmonics1: Vec<(i32, DVector<num_complex::Complex64>)>,
    /// [`RimBasis::faces`] (n_p × k; the loads are in `t`).
    faces: DMatrix<f64>,
    /// Σ_j w_j = face_sumᵀz and Σ_j Tᵀb_j.
    face_sum: DVector<f64>,
    load_sum: DVector<f64>,
    /// The pole blocks of the tangent: rows Tᵀ(b_j + R_p e_ψ), columns Tᵀ(f_j + R_p e_ψ)
    /// (k × n_p each), and Σ_j rows_j colsᵀ_j.
    rows: DMatrix<f64>,
    cols: DMatrix<f64>,
    rows_cols: DMatrix<f64>,
    /// w̄ = face_meanᵀz.
    pub face_mean: DVector<f64>,
    /// The operators multiplied by vectors.
    t: Products,
    /// M and K_ref = K − Ω_ref²M̃ bordered-diagonal ([`Bordered`]; `None`: dense products of
    /// M and K), and Ω_ref².
    mk: Option<(Bordered, Bordered)>,
    omega_ref2: f64,
}

/// Largest ring off-diagonal entry, relative to the largest entry, that [`Bordered`] drops: the
/// projected mass and reference stiffness on the Ritz basis are diagonal on the ring to
/// round-off ([`ritz`]); larger entries (a stiffness whose ring block is not symmetric, or a
/// basis not built by [`RimBasis::new`]) keep the dense products.
pub const BORDERED_ROUNDOFF: f64 = 1e-12;

/// A k × k matrix diagonal on the ring (indices ≥ 3) but for its hub border, the first three
/// rows and columns: A = D + rows 0..3 + columns 0..3 (of [`RimBasis`]'s hub coordinates).
#[derive(Clone, Debug)]
struct Bordered {
    /// A_ii of the ring rows i ≥ 3 (at i − 3).
    diag: Vec<f64>,
    /// Row a < 3 of A at a·k (contiguous).
    rows: Vec<f64>,
    /// Column a < 3 of A on the ring rows (at i − 3).
    cols: [Vec<f64>; 3],
}

impl Bordered {
    /// The bordered form of `a` when its ring block is diagonal to [`BORDERED_ROUNDOFF`].
    fn of(a: &DMatrix<f64>) -> Option<Self> {
        let k = a.nrows();
        let scale = a.amax();
        for j in 3..k {
            for i in 3..k {
                if i != j && a[(i, j)].abs() > BORDERED_ROUNDOFF * scale {
                    return None;
                }
            }
        }
        Some(Bordered {
            diag: (3..k).map(|i| a[(i, i)]).collect(),
            rows: (0..3).flat_map(|r| (0..k).map(move |c| a[(r, c)])).collect(),
            cols: [0, 1, 2].map(|c| (3..k).map(|i| a[(i, c)]).collect()),
        })
    }
}

kernel!(
    /// y = M a + K x of two [`Bordered`] matrices of one size, in one pass.
    bordered_pair, bordered_pair_avx, bordered_pair_body, (m: &Bordered, kk: &Bordered, a: &[f64], x: &[f64], y: &mut [f64])
);

#[inline(always)]
fn bordered_pair_body(m: &Bordered, kk: &Bordered, a: &[f64], x: &[f64], y: &mut [f64]) {
    let nr = m.diag.len();
    let k = nr + 3;
    let (a, x, y) = (&a[..k], &x[..k], &mut y[..k]);
    for r in 0..3 {
        y[r] = dot(&m.rows[r * k..(r + 1) * k], a) + dot(&kk.rows[r * k..(r + 1) * k], x);
    }
    let (ah, ar) = a.split_at(3);
    let (xh, xr) = x.split_at(3);
    let yr = &mut y[3..];
    let (dm, dk) = (&m.diag[..nr], &kk.diag[..nr]);
    let [m0, m1, m2] = &m.cols;
    let [k0, k1, k2] = &kk.cols;
    let (m0, m1, m2, k0, k1, k2) = (&m0[..nr], &m1[..nr], &m2[..nr], &k0[..nr], &k1[..nr], &k2[..nr]);
    let (ar, xr, yr) = (&ar[..nr], &xr[..nr], &mut yr[..nr]);
    for i in 0..nr {
        yr[i] = (dm[i] * ar[i] + dk[i] * xr[i])
            + ((m0[i] * ah[0] + m1[i] * ah[1] + m2[i] * ah[2]) + (k0[i] * xh[0] + k1[i] * xh[1] + k2[i] * xh[2]));
    }
}

/// [`ReducedOps`]' matrices for their products with vectors ([`Dense`]); `pf` is
/// P = Σ_j (Tᵀb_j)(Tᵀf_j)ᵀ, the load of pole forces proportional to the faces; `loads` the
/// [`RimBasis::loads`] and `loads_tr` their transpose (the pole velocities b_jᵀTż).
#[derive(Clone, Debug)]
struct Products {
    m: Dense,
    c: Dense,
    k: Dense,
    g: Dense,
    mc: Dense,
    kmag1: Dense,
    pf: Dense,
    faces: Dense,
    loads: Dense,
    loads_tr: Dense,
}

impl ReducedOps {
    pub fn new(speed: &SpeedModel, basis: &RimBasis) -> Self {
        use super::speed::SLOT;
        let n = basis.n;
        let k = basis.dim();
        let project = |a: &crate::solver::bordered_banded::RingArrow<f64>| {
            let mut w = DMatrix::zeros(n, k);
            let mut col = vec![0.0; n];
            for j in 0..k {
                basis.column_into(j, &mut col);
                a.mul_into(&col, w.column_mut(j).as_mut_slice());
            }
            basis.restrict_matrix(&w)
        };
        let vec = |x: &DVector<f64>| {
            let mut out = DVector::zeros(k);
            basis.restrict(x.as_slice(), out.as_mut_slice());
            out
        };
        let cvec = |x: &DVector<num_complex::Complex64>| {
            let re = vec(&x.map(|z| z.re));
            let im = vec(&x.map(|z| z.im));
            re.zip_map(&im, num_complex::Complex64::new)
        };
        let rp = speed.face_radius;
        let faces = basis.faces.clone();
        let loads = basis.loads.clone();
        let mut rows = loads.clone();
        rows.row_mut(SLOT).add_scalar_mut(rp);
        let mut cols = faces.transpose();
        cols.row_mut(SLOT).add_scalar_mut(rp);
        let (m, c, kk, g, mc, kmag1) = (
            project(&speed.m),
            project(&speed.c_struct),
            project(&speed.k),
            project(&speed.gyro),
            project(&speed.m_cent),
            project(&speed.k_mag1),
        );
        let pf = &loads * &faces;
        let w2 = speed.omega_ref * speed.omega_ref;
        let t = Products {
            m: Dense::new(&m),
            c: Dense::new(&c),
            k: Dense::new(&kk),
            g: Dense::new(&g),
            mc: Dense::new(&mc),
            kmag1: Dense::new(&kmag1),
            pf: Dense::new(&pf),
            faces: Dense::new(&faces),
            loads: Dense::new(&loads),
            loads_tr: Dense::new(&loads.transpose()),
        };
        let ops = ReducedOps {
            of: (speed.excitation, speed.omega_ref),
            mk: Bordered::of(&m).zip(Bordered::of(&(&kk - &mc * w2))),
            omega_ref2: w2,
            m,
            c,
            k: kk,
            g,
            mc,
            kmag1,
            e0: vec(&speed.e0),
            fc: vec(&speed.f_c),
            fmag: vec(&speed.f_mag),
            fmag1: vec(&speed.f_mag1),
            harmonics: speed.harmonics.iter().map(|(s, f)| (*s, cvec(f))).collect(),
            harmonics1: speed.harmonics1.iter().map(|(s, f)| (*s, cvec(f))).collect(),
            face_sum: faces.row_sum().transpose(),
            load_sum: loads.column_sum(),
            rows_cols: &rows * cols.transpose(),
            rows,
            cols,
            faces,
            face_mean: basis.face_mean.clone(),
            t,
        };
        ops
    }

    /// Reduced DOFs.
    pub fn dim(&self) -> usize {
        self.m.nrows()
    }

    /// Σ Re(F̂ₛ e^{isΘ}) into `f` and its Θ-derivative into `df` of projected harmonics.
    fn shapes_into(h: &[(i32, DVector<num_complex::Complex64>)], theta: f64, f: &mut [f64], df: &mut [f64]) {
        f.fill(0.0);
        df.fill(0.0);
        for (s, fh) in h {
            let e = num_complex::Complex64::from_polar(1.0, *s as f64 * theta);
            let ie = e * num_complex::Complex64::new(0.0, *s as f64);
            for i in 0..f.len() {
                f[i] += (fh[i] * e).re;
                df[i] += (fh[i] * ie).re;
            }
        }
    }

    /// Tᵀ R(Tz, Tż, Tz̈) of [`SpeedModel::residual`] (with the shape loads) at hub angle Θ and
    /// drive `d` into `r` (length k), term by term in the reduced coordinates; no allocation
    /// once `w` is sized.
    /// (Its element-wise loops and sums compiled with AVX where the processor has it: the same
    /// operations lane by lane, bit for bit the baseline's.)
    #[allow(clippy::too_many_arguments)]
    pub fn residual_into(
        &self,
        speed: &SpeedModel,
        z: &[f64],
        zd: &[f64],
        zdd: &[f64],
        theta: f64,
        d: &super::speed::Drive,
        r: &mut [f64],
        w: &mut OpsWork,
    ) {
        residual_kernel(self, speed, z, zd, zdd, theta, d, r, w);
    }

    /// [`ReducedOps::residual_into`]'s terms.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn residual_terms(
        &self,
        speed: &SpeedModel,
        z: &[f64],
        zd: &[f64],
        zdd: &[f64],
        theta: f64,
        d: &super::speed::Drive,
        r: &mut [f64],
        w: &mut OpsWork,
    ) {
        use super::speed::SLOT;
        let k = self.dim();
        let np = self.faces.nrows();
        w.size(k, np);
        let r = &mut r[..k];
        let omega = d.omega_s + zd[SLOT];
        let domega = zdd[SLOT];
        // two passes: for k ≤ 48 each keeps every row's sum in registers, cheaper than the
        // blocked pass of `mul2` (the same sums, bit for bit)
        self.t.g.mul(z, &mut w.gu, false);
        self.t.g.mul(zd, &mut w.t, false);
        self.t.mc.mul(z, &mut w.mq, false);
        let (w2, o2) = (2.0 * omega, omega * omega);
        // K z − Ω²(f_c + M̃z) = K_ref z + (Ω_ref² − Ω²) M̃z − Ω² f_c on the bordered forms
        let dm = match &self.mk {
            Some((m, kref)) => {
                bordered_pair(m, kref, zdd, z, r);
                self.t.c.mul(zd, r, true);
                self.omega_ref2 - o2
            }
            None => {
                self.t.m.mul(zdd, r, false);
                self.t.c.mul(zd, r, true);
                self.t.k.mul(z, r, true);
                -o2
            }
        };
        combine(
            [self.e0.as_slice(), self.fc.as_slice(), self.fmag.as_slice()],
            [&w.gu, &w.mq, &w.t],
            [domega, w2, dm, o2],
            &mut w.e_gu,
            &mut w.fc_mq,
            r,
        );
        let c = speed.bearing_c;
        let (x, y, xd, yd) = (z[dof::XI], z[dof::ETA], zd[dof::XI], zd[dof::ETA]);
        r[dof::XI] += c * (xd - omega * y);
        r[dof::ETA] += c * (yd + omega * x);
        let tau_b = -c * (x * yd - y * xd + omega * (x * x + y * y));
        let mut tau = d.t_hyd + tau_b;
        if !self.harmonics.is_empty() {
            Self::shapes_into(&self.harmonics, theta, &mut w.fs, &mut w.dfs);
            for i in 0..k {
                r[i] -= w.fs[i];
            }
            tau += dot(&w.dfs, z);
        }
        if speed.has_tangential(d) {
            let rp = speed.face_radius;
            match d.electrical {
                Some(e) => {
                    // F_t,j = −(a + b(w_j − w̄))/R_p: the load −(a/R_p)Σb_j − (b/R_p)(Pz − w̄Σb_j)
                    let (a, b) = (e.torque / np as f64, e.stiffness / rp);
                    self.t.pf.mul(z, &mut w.t, false);
                    let (ls, t) = (&self.load_sum.as_slice()[..k], &w.t[..k]);
                    for i in 0..k {
                        r[i] += (a * ls[i] + b * (t[i] - e.w_mean * ls[i])) / rp;
                    }
                    let sum_w = dot(self.face_sum.as_slice(), z);
                    tau -= np as f64 * a + b * (sum_w - np as f64 * e.w_mean);
                }
                None => {
                    self.t.faces.mul2(z, zd, &mut w.w, &mut w.wd);
                    let psi = crate::mechanics::electromech::wrap_lead(z[SLOT], speed.pole_law.pole_pairs);
                    let mut sum = 0.0;
                    for j in 0..np {
                        let f = -speed.pole_law.torque(psi + w.w[j] / rp, zd[SLOT] + w.wd[j] / rp) / rp;
                        w.f[j] = -f;
                        sum += f;
                    }
                    self.t.loads.mul(&w.f, r, true);
                    tau += rp * sum;
                }
            }
        }
        let j = speed.j0 + 2.0 * dot(self.fc.as_slice(), z) + dot(z, &w.mq);
        r[SLOT] = j * domega + dot(&w.e_gu, zdd) + 2.0 * omega * dot(&w.fc_mq, zd) - tau;
        if let Some(ds) = speed.pull_change(d) {
            self.t.kmag1.mul(z, &mut w.t, false);
            for i in 0..k {
                w.t[i] -= self.fmag1[i];
            }
            if !self.harmonics1.is_empty() {
                Self::shapes_into(&self.harmonics1, theta, &mut w.fs, &mut w.dfs);
                for i in 0..k {
                    w.t[i] -= w.fs[i];
                }
                w.t[SLOT] -= dot(&w.dfs, z);
            }
            for i in 0..k {
                r[i] += ds * w.t[i];
            }
        }
    }

    /// The effective matrix c_a M + c_v C + c_q K of [`SpeedModel::tangent`] projected on T
    /// into `j` (k × k), term by term in the reduced coordinates (equal to Tᵀ E T to
    /// round-off): the projected operators, the rotor row and column vectors, the hub bearing
    /// terms and per pole the rank-one blocks (Tᵀrow pattern)(Tᵀcolumn pattern)ᵀ (with the
    /// salient-pole drive one stiffness for all poles: their sum, projected once).
    #[allow(clippy::too_many_arguments)]
    pub fn effective_into(
        &self,
        speed: &SpeedModel,
        z: &[f64],
        zd: &[f64],
        zdd: &[f64],
        d: &super::speed::Drive,
        coef: [f64; 3],
        j: &mut DMatrix<f64>,
        w: &mut OpsWork,
    ) {
        use super::speed::SLOT;
        let [ca, cv, cq] = coef;
        let k = self.dim();
        let np = self.faces.nrows();
        w.size(k, np);
        let omega = d.omega_s + zd[SLOT];
        let a_s = zdd[SLOT];
        self.t.g.mul(z, &mut w.gu, false);
        self.t.mc.mul(z, &mut w.mq, false);
        for i in 0..k {
            w.e_gu[i] = self.e0[i] + w.gu[i];
            w.fc_mq[i] = self.fc[i] + w.mq[i];
        }
        w.e_gu[SLOT] = 0.0;
        w.fc_mq[SLOT] = 0.0;
        // c_a M + c_v (2ΩG + C_s) + c_q (K − Ω²M̃ + Ω̇ G)
        let (cg, cm) = (cv * 2.0 * omega + cq * a_s, cq * omega * omega);
        {
            let js = j.as_mut_slice();
            let (m, g, c, kk, mc) = (
                self.m.as_slice(),
                self.g.as_slice(),
                self.c.as_slice(),
                self.k.as_slice(),
                self.mc.as_slice(),
            );
            for i in 0..k * k {
                js[i] = m[i] * ca + g[i] * cg + c[i] * cv + kk[i] * cq - mc[i] * cm;
            }
        }
        let (e, f) = (&w.e_gu, &w.fc_mq);
        for i in 0..k {
            // M: e in the rotor row and column; C: ∓2Ωf; K: 2Ω̇ f in the rotor row
            j[(i, SLOT)] += ca * e[i] - cv * 2.0 * omega * f[i];
            j[(SLOT, i)] += ca * e[i] + cv * 2.0 * omega * f[i] + cq * 2.0 * a_s * f[i];
        }
        j[(SLOT, SLOT)] += ca * (speed.j0 + 2.0 * dot(self.fc.as_slice(), z) + dot(z, &w.mq));
        let c = speed.bearing_c;
        let (x, y) = (z[dof::XI], z[dof::ETA]);
        j[(dof::XI, dof::XI)] += cv * c;
        j[(dof::ETA, dof::ETA)] += cv * c;
        j[(dof::XI, SLOT)] += -cv * c * y;
        j[(dof::ETA, SLOT)] += cv * c * x;
        j[(SLOT, dof::XI)] += -cv * c * y;
        j[(SLOT, dof::ETA)] += cv * c * x;
        j[(SLOT, SLOT)] += cv * c * (x * x + y * y);
        j[(dof::XI, dof::ETA)] += -cq * c * omega;
        j[(dof::ETA, dof::XI)] += cq * c * omega;
        if speed.has_tangential(d) {
            let rp = speed.face_radius;
            match d.electrical {
                Some(el) => {
                    let s = cq * el.stiffness / (rp * rp);
                    for (ji, qi) in j.as_mut_slice().iter_mut().zip(self.rows_cols.as_slice()) {
                        *ji += s * qi;
                    }
                    // T_el(Ω): the slip column of every pole's rows
                    let coef = cv * el.damping / rp;
                    let rows = self.rows.as_slice();
                    for jj in 0..np {
                        for i in 0..k {
                            j[(i, SLOT)] += coef * rows[i + jj * k];
                        }
                    }
                }
                None => {
                    self.t.faces.mul(z, &mut w.w, false);
                    let psi = crate::mechanics::electromech::wrap_lead(z[SLOT], speed.pole_law.pole_pairs);
                    let damper = cv * speed.pole_law.damping / (rp * rp);
                    let (rows, cols) = (self.rows.as_slice(), self.cols.as_slice());
                    for jj in 0..np {
                        let s = cq * speed.pole_law.stiffness(psi + w.w[jj] / rp) / (rp * rp) + damper;
                        let row = &rows[jj * k..(jj + 1) * k];
                        let colv = &cols[jj * k..(jj + 1) * k];
                        for (cc, &b) in colv.iter().enumerate() {
                            let sb = s * b;
                            let out = &mut j.as_mut_slice()[cc * k..(cc + 1) * k];
                            for (o, &a) in out.iter_mut().zip(row) {
                                *o += a * sb;
                            }
                        }
                    }
                }
            }
        }
        if let Some(pl) = d.pull {
            if let Some(ds) = speed.pull_change(d) {
                for (ji, ki) in j.as_mut_slice().iter_mut().zip(self.kmag1.as_slice()) {
                    *ji += ki * (cq * ds);
                }
            }
            if pl.d_psi != 0.0 {
                self.t.kmag1.mul(z, &mut w.t, false);
                for i in 0..k {
                    j[(i, SLOT)] += cq * (w.t[i] - self.fmag1[i]) * pl.d_psi;
                }
            }
        }
    }

    /// The powers of [`SpeedModel::powers_with`] at the reduced state (z, ż): the dissipation
    /// żᵀC_rż (rotor slot out) and the bearing's, the pole forces' power on the deformation
    /// Σ_j F_t,j (b_jᵀTż), T_hyd Ω and T_el Ω.
    pub fn powers(
        &self,
        speed: &SpeedModel,
        z: &[f64],
        zd: &[f64],
        d: &super::speed::Drive,
        w: &mut OpsWork,
    ) -> super::speed::Powers {
        use super::speed::SLOT;
        let k = self.dim();
        let np = self.faces.nrows();
        w.size(k, np);
        let omega = d.omega_s + zd[SLOT];
        w.fs.copy_from_slice(&zd[..k]);
        w.fs[SLOT] = 0.0;
        self.t.c.mul(&w.fs, &mut w.t, false);
        let (x, y) = (z[dof::XI], z[dof::ETA]);
        let (ax, ay) = (zd[dof::XI] - omega * y, zd[dof::ETA] + omega * x);
        let dissipated = dot(&w.fs, &w.t) + speed.bearing_c * (ax * ax + ay * ay);
        let (mut sum_f, mut deformation) = (-0.0, -0.0);
        if speed.has_tangential(d) {
            let rp = speed.face_radius;
            match d.electrical {
                Some(e) => {
                    // Σ F_j ℓ_j with F_j = −(a + b(w_j − w̄))/R_p, ℓ = loadsᵀż, Σ w_jℓ_j = żᵀPz
                    let (a, b) = (e.torque / np as f64, e.stiffness / rp);
                    self.t.pf.mul(z, &mut w.t, false);
                    let (sl, swl) = (dot(self.load_sum.as_slice(), zd), dot(&w.t, zd));
                    let sum_w = dot(self.face_sum.as_slice(), z);
                    sum_f = -(np as f64 * a + b * (sum_w - np as f64 * e.w_mean)) / rp;
                    deformation = -(a * sl + b * (swl - e.w_mean * sl)) / rp;
                }
                None => {
                    self.t.faces.mul2(z, zd, &mut w.w, &mut w.wd);
                    let psi = crate::mechanics::electromech::wrap_lead(z[SLOT], speed.pole_law.pole_pairs);
                    self.t.loads_tr.mul(zd, &mut w.f, false);
                    for jj in 0..np {
                        let f = -speed.pole_law.torque(psi + w.w[jj] / rp, zd[SLOT] + w.wd[jj] / rp) / rp;
                        sum_f += f;
                        deformation += f * w.f[jj];
                    }
                }
            }
        }
        let t_el = -speed.face_radius * sum_f;
        super::speed::Powers {
            hydraulic: d.t_hyd * omega,
            electrical: t_el * omega,
            deformation,
            dissipated,
        }
    }

    /// The radial law's potential at excitation 1 of [`SpeedModel::pull_potential`] at the
    /// reduced state: ½uᵀK_m,1u − F_m,1ᵀu − F_s,1(Θ)ᵀu with u = z less its rotor slot.
    pub fn pull_potential(&self, z: &[f64], theta: f64, w: &mut OpsWork) -> f64 {
        use super::speed::SLOT;
        let k = self.dim();
        w.size(k, self.faces.nrows());
        w.fs.copy_from_slice(&z[..k]);
        w.fs[SLOT] = 0.0;
        let mut fs = 0.0;
        for (s, fh) in &self.harmonics1 {
            let e = num_complex::Complex64::from_polar(1.0, *s as f64 * theta);
            fs += (0..k).map(|i| (fh[i] * e).re * w.fs[i]).sum::<f64>();
        }
        self.t.kmag1.mul(&w.fs, &mut w.t, false);
        0.5 * dot(&w.fs, &w.t) - dot(self.fmag1.as_slice(), &w.fs) - fs
    }
}
