//! The rig's 8 × 8 Newton tangent factorised by block elimination of the two bearing
//! housings (block Gaussian elimination, [GVL, §3.2]).
//!
//! With the rotor DOFs r = (x, y, θx, θy) and the housings h₁ = (x_u, y_u), h₂ = (x_l, y_l),
//! each journal map is B_i = [R_i, −I]: e_i = R_i r − h_i, R_i = [I, ρ_i L] with the journal's
//! arm ρ_i and L = [0 1; −1 0] ([`RigParams::journal_arms`](crate::mechanics::tilting_pad_rig::RigParams::journal_arms)).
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
//! (the film in series with the housing on its bracket; R_iᵀ G R_i = [G, ρ G L; ρ Lᵀ G, ρ² Lᵀ G L]),
//! factorised with partial pivoting ([`SmallLu`]). A solve J x = b: x_r = S⁻¹ (b_r − Σ R_iᵀ W_i b_i), then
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
use nalgebra::{Matrix2, Matrix4, SMatrix, Vector2};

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

/// Which factors hold the tangent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// None yet (or the last factorisation found J singular).
    Empty,
    /// The housings eliminated, the rotor's Schur complement factorised.
    Block,
    /// The whole tangent (a housing block failed the dominance test).
    Dense,
}

/// The factorised tangent, factorised in place ([`RigLu::factorise`]: a factorisation moves
/// no factors).
#[derive(Clone, Debug, PartialEq)]
pub struct RigLu {
    kind: Kind,
    housings: [Housing; 2],
    arms: [f64; 2],
    schur: SmallLu<4>,
    dense: SmallLu<N>,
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

/// R x = (x₀ + ρ x₃, x₁ − ρ x₂) of the arm ρ.
#[inline]
fn rotor_map(rho: f64, x: &[f64; 4]) -> Vector2<f64> {
    Vector2::new(x[0] + rho * x[3], x[1] - rho * x[2])
}

/// The journal map B = [I, ρ L, −I on housing i] (2 × 8) of journal `i` with the arm ρ.
pub fn journal_map(i: usize, rho: f64) -> SMatrix<f64, 2, N> {
    let mut b = SMatrix::<f64, 2, N>::zeros();
    b[(0, 0)] = 1.0;
    b[(0, 3)] = rho;
    b[(0, 4 + 2 * i)] = -1.0;
    b[(1, 1)] = 1.0;
    b[(1, 2)] = -rho;
    b[(1, 5 + 2 * i)] = -1.0;
    b
}

impl Default for RigLu {
    fn default() -> Self {
        let none = Housing {
            h_inv: Matrix2::zeros(),
            w: Matrix2::zeros(),
        };
        RigLu {
            kind: Kind::Empty,
            housings: [none; 2],
            arms: [0.0; 2],
            schur: SmallLu::identity(),
            dense: SmallLu::identity(),
        }
    }
}

impl RigLu {
    /// Factorise J of the rotor's `a0` (c_a M + c_v C on the rotor DOFs), the housings'
    /// diagonal `s`, the journals' arms and film blocks `d` (module docs); `false` (and no
    /// factors) when J is singular.
    pub fn factorise(&mut self, a0: &Matrix4<f64>, s: f64, arms: [f64; 2], d: &[Matrix2<f64>; 2]) -> bool {
        self.kind = if self.block(a0, s, arms, d) {
            Kind::Block
        } else {
            match SmallLu::new(&Self::assemble(a0, s, arms, d)) {
                Some(lu) => {
                    self.dense = lu;
                    Kind::Dense
                }
                None => Kind::Empty,
            }
        };
        self.kind != Kind::Empty
    }

    /// Forget the factors (a solve then fails).
    pub fn clear(&mut self) {
        self.kind = Kind::Empty;
    }

    /// The block factorisation, `false` where a housing block fails the dominance test or
    /// the Schur complement is singular (then [`RigLu::factorise`] factorises the whole
    /// tangent, which finds the same singularity or pivots around it).
    fn block(&mut self, a0: &Matrix4<f64>, s: f64, arms: [f64; 2], d: &[Matrix2<f64>; 2]) -> bool {
        let mut schur: [[f64; 4]; 4] = std::array::from_fn(|j| std::array::from_fn(|k| a0[(j, k)]));
        for (i, (&rho, d)) in arms.iter().zip(d).enumerate() {
            let Some(h_inv) = inverse2(&(Matrix2::from_diagonal_element(s) - d)) else {
                return false;
            };
            // ‖R_iᵀ D_i‖₁ = (1 + |ρ|) ‖D_i‖₁: column j of R_iᵀ D_i is (d_0j, d_1j, −ρ d_1j, ρ d_0j)
            let multipliers = (1.0 + rho.abs()) * norm1_2x2(d) * norm1_2x2(&h_inv);
            if !(multipliers <= 1.0) {
                return false;
            }
            let w = h_inv * d;
            let g = w * s;
            let (g00, g01, g10, g11) = (g[(0, 0)], g[(0, 1)], g[(1, 0)], g[(1, 1)]);
            let r2 = rho * rho;
            let rtgr = [
                [g00, g01, -rho * g01, rho * g00],
                [g10, g11, -rho * g11, rho * g10],
                [-rho * g10, -rho * g11, r2 * g11, -r2 * g10],
                [rho * g00, rho * g01, -r2 * g01, r2 * g00],
            ];
            for (row, sub) in schur.iter_mut().zip(&rtgr) {
                for (x, y) in row.iter_mut().zip(sub) {
                    *x -= y;
                }
            }
            self.housings[i] = Housing { h_inv, w };
        }
        match SmallLu::from_rows(schur) {
            Some(lu) => {
                self.schur = lu;
                self.arms = arms;
                true
            }
            None => false,
        }
    }

    /// The whole 8 × 8 tangent J = [A₀, 0; 0, s I] − Σ B_iᵀ D_i B_i (module docs).
    pub fn assemble(a0: &Matrix4<f64>, s: f64, arms: [f64; 2], d: &[Matrix2<f64>; 2]) -> SMatrix<f64, N, N> {
        let mut j = SMatrix::<f64, N, N>::from_diagonal_element(s);
        j.fixed_view_mut::<4, 4>(0, 0).copy_from(a0);
        for (i, (&rho, d)) in arms.iter().zip(d).enumerate() {
            let b = journal_map(i, rho);
            j -= b.transpose() * d * b;
        }
        j
    }

    /// Solve J x = b in place (`b` becomes x); `false` (b unchanged) without factors.
    pub fn solve_in_place(&self, b: &mut [f64; N]) -> bool {
        match self.kind {
            Kind::Empty => return false,
            Kind::Dense => self.dense.solve_in_place(b),
            Kind::Block => {
                let mut br = [b[0], b[1], b[2], b[3]];
                let mut z = [Vector2::zeros(); 2];
                for (i, (hs, &rho)) in self.housings.iter().zip(&self.arms).enumerate() {
                    let bh = Vector2::new(b[4 + 2 * i], b[5 + 2 * i]);
                    z[i] = hs.h_inv * bh;
                    // b_r −= R_iᵀ W_i b_i, R_iᵀ t = (t₀, t₁, −ρ t₁, ρ t₀)
                    let t = hs.w * bh;
                    br[0] -= t[0];
                    br[1] -= t[1];
                    br[2] += rho * t[1];
                    br[3] -= rho * t[0];
                }
                self.schur.solve_in_place(&mut br);
                b[..4].copy_from_slice(&br);
                for (i, (hs, &rho)) in self.housings.iter().zip(&self.arms).enumerate() {
                    let xh = z[i] - hs.w * rotor_map(rho, &br);
                    b[4 + 2 * i] = xh[0];
                    b[5 + 2 * i] = xh[1];
                }
            }
        }
        true
    }

    /// Whether the housings were eliminated (else the whole tangent was factorised).
    #[cfg(test)]
    fn is_block(&self) -> bool {
        self.kind == Kind::Block
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    /// The rig's arms at half span `a`.
    fn maps(a: f64) -> [f64; 2] {
        [a, -a]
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
    fn case(g: &mut Cases, film: f64, s: f64) -> (Matrix4<f64>, f64, [f64; 2], [Matrix2<f64>; 2]) {
        let mut a0 =
            Matrix4::from_diagonal(&nalgebra::Vector4::new(7.0, 7.0, 0.12, 0.12).map(|x| x * (1.0 + 0.2 * g.next())));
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
            let mut lu = RigLu::default();
            assert!(lu.factorise(&a0, s, r, &d), "case {k}: regular");
            let j = RigLu::assemble(&a0, s, r, &d);
            let b = SVector::<f64, N>::from_fn(|_, _| g.next());
            let mut x = [0.0; N];
            x.copy_from_slice(b.as_slice());
            assert!(lu.solve_in_place(&mut x));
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
            if lu.is_block() {
                blocks += 1;
                assert!(film < 30.0, "case {k}: film {film} taken as a block");
            } else {
                assert!(film > 0.3, "case {k}: film {film} not taken as a block");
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
        let mut lu = RigLu::default();
        assert!(lu.factorise(&a0, s, r, &d));
        assert!(!lu.is_block());
        let j = RigLu::assemble(&a0, s, r, &d);
        let b = SVector::<f64, N>::from_fn(|i, _| 1.0 + i as f64);
        let mut x = [0.0; N];
        x.copy_from_slice(b.as_slice());
        assert!(lu.solve_in_place(&mut x));
        assert!(residual(&j, &x, &b) < 1e-14);
        // no rotor inertia and no film: the rotor rows are zero, no factors, no solve
        let none = [Matrix2::zeros(); 2];
        assert!(!lu.factorise(&Matrix4::zeros(), s, r, &none));
        assert!(!lu.solve_in_place(&mut x));
        // and a regular tangent after it is factorised again
        assert!(lu.factorise(&a0, s, r, &d));
        lu.clear();
        assert!(!lu.solve_in_place(&mut x));
    }

    #[test]
    fn the_journal_maps_are_the_rigs() {
        let p = crate::mechanics::tilting_pad_rig::RigParams {
            mass: 12.0,
            j_d: 0.17,
            j_p: 0.018,
            span: 0.45,
            bracket_k: 5e8,
            housing_mass: 0.5,
            speed: 157.0,
            steps_per_rev: 480,
            unbalance_mass: 0.08,
            unbalance_radius: 0.07,
            unbalance_angle: 0.0,
        };
        let (arms, b) = (p.journal_arms(), p.journal_maps());
        for i in 0..2 {
            assert_eq!(journal_map(i, arms[i]), b[i]);
            let x = [0.3, -0.7, 1.1, 2.3];
            let q = nalgebra::SVector::<f64, N>::from_fn(|j, _| if j < 4 { x[j] } else { 0.0 });
            assert_eq!(rotor_map(arms[i], &x), b[i] * q);
        }
    }
}
