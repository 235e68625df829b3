//! Stator and network: the currents i_d, i_q from the state, δ and V_grid, and their exact
//! derivatives (module doc of [`super::model`] for the 2 × 2 system A i = b).
//!
//! b = (−ψ''_q − V sin δ, ψ''_d − V cos δ) is linear in the state and in V, so
//! ∂i/∂x = A⁻¹ ∂b/∂x (constant), ∂i/∂δ = A⁻¹ (−V cos δ, V sin δ), ∂i/∂V = A⁻¹ (−sin δ, −cos δ);
//! A⁻¹ = [[r_a, X_q], [−X_d, r_a]]/(r_a² + X_d X_q), X_d = x''_d + x_g, X_q = x''_q + x_g.

use super::model::{Drive, SalientPole, State, Stator, EQ_P, PSI_KD, PSI_Q_PP};

/// Stator currents and their derivatives at one (state, drive).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Currents {
    pub i_d: f64,
    pub i_q: f64,
    /// ∂(i_d, i_q)/∂x, rows d and q.
    pub di_dx: [[f64; 3]; 2],
    /// ∂(i_d, i_q)/∂δ.
    pub di_ddelta: [f64; 2],
    /// ∂(i_d, i_q)/∂V_grid.
    pub di_dv: [f64; 2],
}

impl SalientPole {
    /// A⁻¹ of the stator-network system (formed with the model, [`SalientPole::new`]).
    fn network_inverse(&self) -> [[f64; 2]; 2] {
        self.network_inv
    }

    /// The currents (i_d, i_q) alone, zero with the stator open: those of
    /// [`SalientPole::currents`], to the bit (one sine and cosine of δ, no derivative).
    pub fn stator_currents(&self, x: &State, d: &Drive) -> [f64; 2] {
        let v = match d.stator {
            Stator::Open => return [0.0; 2],
            Stator::Grid { v_grid } => v_grid,
        };
        let (s, c) = d.delta.sin_cos();
        Self::currents_of(&self.network_inverse(), self.psi_d_pp(x), x, v, s, c)
    }

    /// i = A⁻¹ b (`ai` = A⁻¹) at ψ''_d = `psi_d_pp`, the grid voltage `v` and
    /// (sin δ, cos δ) = (`s`, `c`).
    fn currents_of(ai: &[[f64; 2]; 2], psi_d_pp: f64, x: &State, v: f64, s: f64, c: f64) -> [f64; 2] {
        let b = [-x[PSI_Q_PP] - v * s, psi_d_pp - v * c];
        [ai[0][0] * b[0] + ai[0][1] * b[1], ai[1][0] * b[0] + ai[1][1] * b[1]]
    }

    /// The currents (zero with the stator open) and their derivatives.
    pub fn currents(&self, x: &State, d: &Drive) -> Currents {
        let v = match d.stator {
            Stator::Open => return Currents::default(),
            Stator::Grid { v_grid } => v_grid,
        };
        let ai = self.network_inverse();
        let (s, c) = d.delta.sin_cos();
        let apply = |u: [f64; 2]| [ai[0][0] * u[0] + ai[0][1] * u[1], ai[1][0] * u[0] + ai[1][1] * u[1]];
        let i = Self::currents_of(&ai, self.psi_d_pp(x), x, v, s, c);
        // ∂b/∂x: b₁ = −ψ''_q, b₂ = γ_d1 E'_q + (1 − γ_d1) ψ_kd
        let mut di_dx = [[0.0; 3]; 2];
        let cols = [
            (EQ_P, [0.0, self.gd1]),
            (PSI_KD, [0.0, 1.0 - self.gd1]),
            (PSI_Q_PP, [-1.0, 0.0]),
        ];
        for (k, db) in cols {
            let di = apply(db);
            di_dx[0][k] = di[0];
            di_dx[1][k] = di[1];
        }
        Currents {
            i_d: i[0],
            i_q: i[1],
            di_dx,
            di_ddelta: apply([-v * c, v * s]),
            di_dv: apply([-s, -c]),
        }
    }
}
