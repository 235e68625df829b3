//! Generalized-α time integration of M q̈ + C q̇ + K q = f(t, q, q̇).
//!
//! Chung & Hulbert (1993), "A time integration algorithm for structural dynamics with
//! improved numerical dissipation: the generalized-α method", J. Appl. Mech. 60:371-375.
//! With spectral radius at infinity ρ∞ ∈ [0, 1]:
//! α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ − α_m + α_f, β = ¼(1 − α_m + α_f)².
//! Newmark updates q₁ = q₀ + h v₀ + h²[(½ − β) a₀ + β a₁], v₁ = v₀ + h[(1 − γ) a₀ + γ a₁],
//! and equilibrium at the intermediate point
//! M a_{1−α_m} + C v_{1−α_f} + K q_{1−α_f} = f(t_{1−α_f}, q_{1−α_f}, v_{1−α_f}),
//! x_{1−α} = (1 − α) x₁ + α x₀.
//!
//! Properties (proved in the paper, checked in the tests): unconditionally stable for linear
//! systems, second-order accurate, high-frequency dissipation controlled by ρ∞. ρ∞ = 1 gives
//! α_m = α_f = ½, γ = ½, β = ¼: no numerical dissipation; for a linear undamped system the
//! (q, q̇) sequence then conserves the energy ½q̇ᵀMq̇ + ½qᵀKq exactly (a quadratic
//! invariant of the trapezoidal rule). The relative period error of a resolved mode of
//! angular frequency Ω is ≈ (Ωh)²/12 for ρ∞ = 1 and of the same order for ρ∞ close to 1.
//!
//! This module holds the coefficients, the predictor and update formulas and the steps of
//! linear systems ([CH93]); every machine is advanced by the one nonlinear stepper built on
//! them, [`crate::solver::stepper`].

use nalgebra::{DMatrix, DVector, Dyn, LU};

/// Integration coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenAlpha {
    pub rho_inf: f64,
    pub alpha_m: f64,
    pub alpha_f: f64,
    pub gamma: f64,
    pub beta: f64,
}

/// A nonlinear, state-dependent force and its tangent (∂f/∂q, ∂f/∂q̇).
pub trait StateForce {
    /// f(t, q, v) added to the right-hand side.
    fn force(&mut self, t: f64, q: &DVector<f64>, v: &DVector<f64>, out: &mut DVector<f64>);
    /// Tangent matrices; `None` when the force does not depend on q and v.
    fn tangent(&mut self, t: f64, q: &DVector<f64>, v: &DVector<f64>) -> Option<(DMatrix<f64>, DMatrix<f64>)>;
}

/// A linear second-order system with structured matrices (e.g. banded): products with M, C,
/// K and a solve with the effective matrix of [`GenAlpha::effective`] for the step in use.
pub trait StructuredSystem {
    fn mul_m(&self, x: &DVector<f64>) -> DVector<f64>;
    fn mul_c(&self, x: &DVector<f64>) -> DVector<f64>;
    fn mul_k(&self, x: &DVector<f64>) -> DVector<f64>;
    /// Solve S a = r with S = (1−α_m)M + (1−α_f)γh C + (1−α_f)βh² K.
    fn solve_effective(&self, r: &DVector<f64>) -> DVector<f64>;
}

/// Failure of a linear step.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StepError {
    #[error("effective matrix is singular")]
    Singular,
    #[error("state became non-finite")]
    NonFinite,
}

/// State of a second-order system.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Kinematics {
    pub q: DVector<f64>,
    pub v: DVector<f64>,
    pub a: DVector<f64>,
}

impl Kinematics {
    /// Write q, v, a (fixed-endian; part of a simulation's serialized state).
    pub fn save(&self, w: &mut crate::bytes::Writer) {
        w.f64s(self.q.as_slice());
        w.f64s(self.v.as_slice());
        w.f64s(self.a.as_slice());
    }

    /// Read what [`Kinematics::save`] wrote, refusing any length other than `ndof`.
    pub fn load(r: &mut crate::bytes::Reader, ndof: usize) -> Result<Kinematics, crate::bytes::BytesError> {
        let (q, v, a) = (r.f64s()?, r.f64s()?, r.f64s()?);
        if q.len() != ndof || v.len() != ndof || a.len() != ndof {
            return Err(crate::bytes::BytesError::Length);
        }
        Ok(Kinematics {
            q: DVector::from_vec(q),
            v: DVector::from_vec(v),
            a: DVector::from_vec(a),
        })
    }
}

impl GenAlpha {
    pub fn new(rho_inf: f64) -> Self {
        let r = rho_inf.clamp(0.0, 1.0);
        let alpha_m = (2.0 * r - 1.0) / (r + 1.0);
        let alpha_f = r / (r + 1.0);
        let gamma = 0.5 - alpha_m + alpha_f;
        let beta = 0.25 * (1.0 - alpha_m + alpha_f).powi(2);
        GenAlpha {
            rho_inf: r,
            alpha_m,
            alpha_f,
            gamma,
            beta,
        }
    }

    /// Effective matrix S = (1−α_m)M + (1−α_f)γh C + (1−α_f)βh² K.
    pub fn effective(&self, m: &DMatrix<f64>, c: &DMatrix<f64>, k: &DMatrix<f64>, h: f64) -> DMatrix<f64> {
        let cf = (1.0 - self.alpha_f) * self.gamma * h;
        let kf = (1.0 - self.alpha_f) * self.beta * h * h;
        m * (1.0 - self.alpha_m) + c * cf + k * kf
    }

    /// Predicted q, v at the intermediate point for a₁ = 0 (the part independent of a₁).
    pub fn predictors(&self, s: &Kinematics, h: f64) -> (DVector<f64>, DVector<f64>) {
        let af = self.alpha_f;
        // q_f = (1−αf)(q0 + h v0 + h²(½−β)a0 + h²β a1) + αf q0
        let qf0 = &s.q + (&s.v * h + &s.a * (h * h * (0.5 - self.beta))) * (1.0 - af);
        let vf0 = &s.v + &s.a * (h * (1.0 - self.gamma) * (1.0 - af));
        (qf0, vf0)
    }

    /// The Newmark update of (q, v) for the new acceleration a₁.
    pub fn update(&self, s: &Kinematics, a1: DVector<f64>, h: f64) -> Kinematics {
        let q1 = &s.q + &s.v * h + (&s.a * (0.5 - self.beta) + &a1 * self.beta) * (h * h);
        let v1 = &s.v + (&s.a * (1.0 - self.gamma) + &a1 * self.gamma) * h;
        Kinematics { q: q1, v: v1, a: a1 }
    }

    /// One step of a linear system whose force depends on time only: `f_mid` is the force at
    /// t₀ + (1−α_f)h, `lu` the factorisation of [`GenAlpha::effective`] for this h.
    #[allow(clippy::too_many_arguments)]
    pub fn step_linear(
        &self,
        lu: &LU<f64, Dyn, Dyn>,
        m: &DMatrix<f64>,
        c: &DMatrix<f64>,
        k: &DMatrix<f64>,
        h: f64,
        f_mid: &DVector<f64>,
        s: &Kinematics,
    ) -> Result<Kinematics, StepError> {
        let (qf0, vf0) = self.predictors(s, h);
        let rhs = f_mid - m * (&s.a * self.alpha_m) - c * vf0 - k * qf0;
        let a1 = lu.solve(&rhs).ok_or(StepError::Singular)?;
        let next = self.update(s, a1, h);
        if next.q.iter().chain(next.v.iter()).any(|x| !x.is_finite()) {
            return Err(StepError::NonFinite);
        }
        Ok(next)
    }

    /// [`GenAlpha::step_linear`] for a [`StructuredSystem`] (same algorithm, the system's own
    /// products and solve).
    pub fn step_structured(
        &self,
        sys: &dyn StructuredSystem,
        h: f64,
        f_mid: &DVector<f64>,
        s: &Kinematics,
    ) -> Result<Kinematics, StepError> {
        let (qf0, vf0) = self.predictors(s, h);
        let rhs = f_mid - sys.mul_m(&(&s.a * self.alpha_m)) - sys.mul_c(&vf0) - sys.mul_k(&qf0);
        let a1 = sys.solve_effective(&rhs);
        let next = self.update(s, a1, h);
        if next.q.iter().chain(next.v.iter()).any(|x| !x.is_finite()) {
            return Err(StepError::NonFinite);
        }
        Ok(next)
    }

    /// Consistent initial acceleration a₀ = M⁻¹(f − C v₀ − K q₀).
    pub fn initial_acceleration(
        m: &DMatrix<f64>,
        c: &DMatrix<f64>,
        k: &DMatrix<f64>,
        f: &DVector<f64>,
        q: &DVector<f64>,
        v: &DVector<f64>,
    ) -> Option<DVector<f64>> {
        m.clone().lu().solve(&(f - c * v - k * q))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Single-DOF oscillator m q'' + k q = 0 against cos(ω t).
    fn sdof_error(rho: f64, steps_per_period: usize, periods: usize) -> f64 {
        let (m, k) = (2.0_f64, 50.0);
        let w = (k / m).sqrt();
        let h = 2.0 * std::f64::consts::PI / w / steps_per_period as f64;
        let ga = GenAlpha::new(rho);
        let mm = DMatrix::from_element(1, 1, m);
        let cc = DMatrix::zeros(1, 1);
        let kk = DMatrix::from_element(1, 1, k);
        let lu = ga.effective(&mm, &cc, &kk, h).lu();
        let mut s = Kinematics {
            q: DVector::from_element(1, 1.0),
            v: DVector::zeros(1),
            a: DVector::from_element(1, -k / m),
        };
        let f = DVector::zeros(1);
        let n = steps_per_period * periods;
        for _ in 0..n {
            s = ga.step_linear(&lu, &mm, &cc, &kk, h, &f, &s).unwrap();
        }
        let t = n as f64 * h;
        // State error (displacement and velocity/ω): first order in the phase error, so the
        // measured order is the order of the method (a displacement-only error at whole
        // periods would show the square of it).
        ((s.q[0] - (w * t).cos()).powi(2) + ((s.v[0] + w * (w * t).sin()) / w).powi(2)).sqrt()
    }

    #[test]
    fn second_order_convergence() {
        for rho in [1.0, 0.8, 0.5] {
            let e1 = sdof_error(rho, 40, 2);
            let e2 = sdof_error(rho, 80, 2);
            let order = (e1 / e2).log2();
            assert!(
                order > 1.9 && order < 2.2,
                "rho {rho}: order {order} ({e1:e} -> {e2:e})"
            );
        }
    }

    #[test]
    fn energy_conserved_for_rho_one_and_dissipated_below() {
        let m = DMatrix::from_row_slice(2, 2, &[2.0, 0.3, 0.3, 1.0]);
        let k = DMatrix::from_row_slice(2, 2, &[400.0, -100.0, -100.0, 900.0]);
        // skew gyroscopic-like term: does no work
        let c = DMatrix::from_row_slice(2, 2, &[0.0, 7.0, -7.0, 0.0]);
        let energy = |s: &Kinematics| 0.5 * s.v.dot(&(&m * &s.v)) + 0.5 * s.q.dot(&(&k * &s.q));
        for (rho, conserve) in [(1.0, true), (0.6, false)] {
            let ga = GenAlpha::new(rho);
            let h = 0.01;
            let lu = ga.effective(&m, &c, &k, h).lu();
            let q = DVector::from_vec(vec![0.1, -0.05]);
            let v = DVector::from_vec(vec![0.0, 1.0]);
            let f = DVector::zeros(2);
            let a = GenAlpha::initial_acceleration(&m, &c, &k, &f, &q, &v).unwrap();
            let mut s = Kinematics { q, v, a };
            let e0 = energy(&s);
            for _ in 0..5000 {
                s = ga.step_linear(&lu, &m, &c, &k, h, &f, &s).unwrap();
            }
            let drift = (energy(&s) - e0) / e0;
            if conserve {
                assert!(drift.abs() < 1e-11, "rho=1 energy drift {drift:e}");
            } else {
                assert!(drift < -1e-3, "rho<1 should dissipate, drift {drift:e}");
            }
        }
    }
}
