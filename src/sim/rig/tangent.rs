//! The rig's 8 × 8 Newton tangent factorised by block elimination of the two bearing
//! housings (block Gaussian elimination, [GVL, §3.2]).
//!
//! With the rotor DOFs r = (x, y, θx, θy) and the housings h₁ = (x_u, y_u), h₂ = (x_l, y_l),
//! each journal map is B_i = [R_i, −I] (e_i = R_i r − h_i,
//! [`RigParams::journal_rotor_maps`](crate::mechanics::tilting_pad_rig::RigParams::journal_rotor_maps)).
//! With the film's Newton block D_i = c_q ∂F/∂e + c_v ∂F/∂ė of bearing i, the tangent
//! c_a M + c_v C + c_q K − Σ B_iᵀ D_i B_i is the arrow matrix
//!
//!   J = [ A₀ − Σ R_iᵀ D_i R_i   R₁ᵀ D₁   R₂ᵀ D₂ ]
//!       [ D₁ R₁                 H₁       0      ]
//!       [ D₂ R₂                 0        H₂     ],   H_i = s I − D_i,
//!
//! A₀ the rotor's c_a M + c_v C, s = c_a m_h + c_q k_br the housing's own diagonal. The
//! housings eliminated first leave the 4 × 4 Schur complement of the rotor: H_i and D_i
//! commute (H_i is a polynomial in D_i), so with W_i = H_i⁻¹ D_i,
//!
//!   S = A₀ − Σ R_iᵀ (D_i + D_i H_i⁻¹ D_i) R_i = A₀ − Σ s R_iᵀ W_i R_i
//!
//! (the film in series with the housing on its bracket), factorised with partial pivoting
//! ([`SmallLu`]). A solve J x = b: x_r = S⁻¹ (b_r − Σ R_iᵀ W_i b_i), then
//! x_i = H_i⁻¹ b_i − W_i R_i x_r.
//!
//! The housing blocks are pivots taken without a search, so they are taken only where
//! they keep partial pivoting's bound: the multipliers of their block column, R_iᵀ D_i H_i⁻¹,
//! no larger than 1 in the 1-norm, ‖R_iᵀ D_i‖₁ ‖H_i⁻¹‖₁ ≤ 1 (the block column diagonally
//! dominant, [GVL, §4.1]); the Schur complement then grows by no more than the
//! housing-to-rotor coupling, ‖S‖₁ ≤ ‖A‖₁ + Σ ‖D_i R_i‖₁. The rig's film is an order below
//! its housing's mass and bracket (the product is ~0.3 on the preset); where it is not (a
//! housing light and soft against its film) the tangent is assembled whole and factorised
//! with partial pivoting ([`SmallLu`] of 8 × 8), as before.

use crate::solver::small_lu::SmallLu;
use nalgebra::{Matrix2, Matrix4, SMatrix, Vector2, Vector4};

/// The rotor part R of a journal map (2 × 4).
pub type RotorMap = SMatrix<f64, 2, 4>;

/// DOFs of the rig: the rotor's 4, then two for each housing.
const N: usize = 8;

/// One housing's part of the block factorisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Housing {
    /// H⁻¹, H = s I − D.
    h_inv: Matrix2<f64>,
    /// W = H⁻¹ D.
    w: Matrix2<f64>,
}

/// The factorised tangent.
#[derive(Clone, Debug, PartialEq)]
pub enum RigLu {
    /// The housings eliminated, the rotor's Schur complement factorised.
    Block {
        housings: [Housing; 2],
        rotor: [RotorMap; 2],
        schur: SmallLu<4>,
    },
    /// The whole tangent (a housing block fails the dominance test).
    Dense(SmallLu<N>),
}

/// ‖m‖₁ of a 4 × 2 matrix (largest column sum of |m_ij|).
fn norm1_4x2(m: &SMatrix<f64, 4, 2>) -> f64 {
    m.column(0).abs().sum().max(m.column(1).abs().sum())
}

/// ‖m‖₁ of a 2 × 2 matrix.
fn norm1_2x2(m: &Matrix2<f64>) -> f64 {
    (m[(0, 0)].abs() + m[(1, 0)].abs()).max(m[(0, 1)].abs() + m[(1, 1)].abs())
}

/// The inverse of a 2 × 2 matrix by its adjugate; `None` for a zero or non-finite determinant.
fn inverse2(h: &Matrix2<f64>) -> Option<Matrix2<f64>> {
    let det = h[(0, 0)] * h[(1, 1)] - h[(0, 1)] * h[(1, 0)];
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let r = 1.0 / det;
    Some(Matrix2::new(
        h[(1, 1)] * r,
        -h[(0, 1)] * r,
        -h[(1, 0)] * r,
        h[(0, 0)] * r,
    ))
}

impl RigLu {
    /// Factorise J of the rotor's `a0` (c_a M + c_v C on the rotor DOFs), the housings'
    /// diagonal `s`, the journals' rotor maps and film blocks `d` (module docs); `None` when
    /// J is singular.
    pub fn new(a0: &Matrix4<f64>, s: f64, rotor: &[RotorMap; 2], d: &[Matrix2<f64>; 2]) -> Option<Self> {
        Self::block(a0, s, rotor, d).or_else(|| SmallLu::new(&Self::assemble(a0, s, rotor, d)).map(RigLu::Dense))
    }

    /// The block factorisation, `None` where a housing block fails the dominance test or the
    /// Schur complement is singular (then [`RigLu::new`] factorises the whole tangent, which
    /// finds the same singularity or pivots around it).
    fn block(a0: &Matrix4<f64>, s: f64, rotor: &[RotorMap; 2], d: &[Matrix2<f64>; 2]) -> Option<Self> {
        let mut schur = *a0;
        let mut housings = [Housing {
            h_inv: Matrix2::zeros(),
            w: Matrix2::zeros(),
        }; 2];
        for (i, (r, d)) in rotor.iter().zip(d).enumerate() {
            let h_inv = inverse2(&(Matrix2::from_diagonal_element(s) - d))?;
            let multipliers = norm1_4x2(&(r.transpose() * d)) * norm1_2x2(&h_inv);
            if !(multipliers <= 1.0) {
                return None;
            }
            let w = h_inv * d;
            schur -= r.transpose() * (w * s) * r;
            housings[i] = Housing { h_inv, w };
        }
        Some(RigLu::Block {
            housings,
            rotor: *rotor,
            schur: SmallLu::new(&schur)?,
        })
    }

    /// The whole 8 × 8 tangent J (module docs).
    pub fn assemble(a0: &Matrix4<f64>, s: f64, rotor: &[RotorMap; 2], d: &[Matrix2<f64>; 2]) -> SMatrix<f64, N, N> {
        let mut j = SMatrix::<f64, N, N>::zeros();
        j.fixed_view_mut::<4, 4>(0, 0).copy_from(a0);
        for (i, (r, d)) in rotor.iter().zip(d).enumerate() {
            let h = 4 + 2 * i;
            let mut rr = j.fixed_view_mut::<4, 4>(0, 0);
            rr -= r.transpose() * d * r;
            j.fixed_view_mut::<4, 2>(0, h).copy_from(&(r.transpose() * d));
            j.fixed_view_mut::<2, 4>(h, 0).copy_from(&(d * r));
            j.fixed_view_mut::<2, 2>(h, h)
                .copy_from(&(Matrix2::from_diagonal_element(s) - d));
        }
        j
    }

    /// Solve J x = b in place (`b` becomes x).
    pub fn solve_in_place(&self, b: &mut [f64; N]) {
        match self {
            RigLu::Dense(lu) => lu.solve_in_place(b),
            RigLu::Block { housings, rotor, schur } => {
                let mut br = [b[0], b[1], b[2], b[3]];
                let mut z = [Vector2::zeros(); 2];
                for (i, (hs, r)) in housings.iter().zip(rotor).enumerate() {
                    let bh = Vector2::new(b[4 + 2 * i], b[5 + 2 * i]);
                    z[i] = hs.h_inv * bh;
                    let t = r.transpose() * (hs.w * bh);
                    for (x, t) in br.iter_mut().zip(t.iter()) {
                        *x -= t;
                    }
                }
                schur.solve_in_place(&mut br);
                let xr = Vector4::from(br);
                b[..4].copy_from_slice(&br);
                for (i, (hs, r)) in housings.iter().zip(rotor).enumerate() {
                    let xh = z[i] - hs.w * (r * xr);
                    b[4 + 2 * i] = xh[0];
                    b[5 + 2 * i] = xh[1];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    /// The rig's rotor maps at half span `a`.
    fn maps(a: f64) -> [RotorMap; 2] {
        let m = |arm: f64| RotorMap::new(1.0, 0.0, 0.0, arm, 0.0, 1.0, -arm, 0.0);
        [m(a), m(-a)]
    }

    struct Cases(u64);
    impl Cases {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    /// A tangent of the rig's form: rotor mass and gyroscopic terms, films of scale `film`
    /// against the housing diagonal `s`.
    #[allow(clippy::type_complexity)]
    fn case(g: &mut Cases, film: f64, s: f64) -> (Matrix4<f64>, f64, [RotorMap; 2], [Matrix2<f64>; 2]) {
        let mut a0 = Matrix4::from_diagonal(&Vector4::new(7.0, 7.0, 0.12, 0.12).map(|x| x * (1.0 + 0.2 * g.next())));
        let gyro = 1e-3 * g.next();
        a0[(2, 3)] += gyro;
        a0[(3, 2)] -= gyro;
        let d = [0, 1].map(|_| {
            // −(stiffness + damping): a mostly positive-definite film with cross terms
            let diag = Matrix2::new(1.0 + 0.5 * g.next(), 0.0, 0.0, 1.0 + 0.5 * g.next());
            let cross = Matrix2::from_fn(|_, _| 0.3 * g.next());
            -(diag + cross) * film
        });
        (a0, s, maps(0.225 + 0.1 * g.next()), d)
    }

    fn residual(j: &SMatrix<f64, N, N>, x: &[f64; N], b: &SVector<f64, N>) -> f64 {
        (j * SVector::<f64, N>::from_column_slice(x) - b).amax()
            / (j.amax() * x.iter().fold(0.0f64, |m, v| m.max(v.abs())))
    }

    #[test]
    fn the_block_solve_is_the_dense_solve_to_round_off() {
        let mut g = Cases(0x2545f4914f6cdd1d);
        let mut blocks = 0;
        for k in 0..300 {
            // films from far below the housing diagonal to far above it (the block test fails
            // near film ~ s / a: ‖R_iᵀ D_i‖₁ ~ (1 + a) film against ‖H_i⁻¹‖₁ ~ 1 / (s + film))
            let film = 10f64.powf(-3.0 + 5.0 * (k as f64 / 299.0));
            let (a0, s, r, d) = case(&mut g, film, 0.8);
            let lu = RigLu::new(&a0, s, &r, &d).expect("regular");
            let j = RigLu::assemble(&a0, s, &r, &d);
            let b = SVector::<f64, N>::from_fn(|_, _| g.next());
            let mut x = [0.0; N];
            x.copy_from_slice(b.as_slice());
            lu.solve_in_place(&mut x);
            let mut y = b;
            assert!(j.lu().solve_mut(&mut y));
            assert!(
                residual(&j, &x, &b) < 1e-14,
                "case {k}: residual {:e}",
                residual(&j, &x, &b)
            );
            for i in 0..N {
                assert!(
                    (x[i] - y[i]).abs() <= 1e-11 * y.amax(),
                    "case {k}, x[{i}]: {} vs {}",
                    x[i],
                    y[i]
                );
            }
            match lu {
                RigLu::Block { .. } => {
                    blocks += 1;
                    assert!(film < 30.0, "case {k}: film {film} taken as a block");
                }
                RigLu::Dense(_) => assert!(film > 0.3, "case {k}: film {film} not taken as a block"),
            }
        }
        // both ways taken
        assert!(blocks > 100 && blocks < 280, "{blocks} block factorisations");
    }

    #[test]
    fn a_film_cancelling_the_housing_is_pivoted_around_and_a_singular_tangent_refused() {
        // H₁ = s I − D₁ = 0: the housing block is singular, J is not (the coupling to the
        // rotor is), and the dense factorisation pivots around it
        let (a0, s, r) = (Matrix4::from_diagonal_element(2.0), 0.5, maps(0.2));
        let d = [
            Matrix2::from_diagonal_element(0.5),
            Matrix2::from_diagonal_element(-0.1),
        ];
        let lu = RigLu::new(&a0, s, &r, &d).expect("regular");
        assert!(matches!(lu, RigLu::Dense(_)));
        let j = RigLu::assemble(&a0, s, &r, &d);
        let b = SVector::<f64, N>::from_fn(|i, _| 1.0 + i as f64);
        let mut x = [0.0; N];
        x.copy_from_slice(b.as_slice());
        lu.solve_in_place(&mut x);
        assert!(residual(&j, &x, &b) < 1e-14);
        // no rotor inertia and no film: the rotor rows are zero
        let none = [Matrix2::zeros(); 2];
        assert!(RigLu::new(&Matrix4::zeros(), s, &r, &none).is_none());
    }
}
