//! Journal bearings attached to a machine model: a [`StateForce`] built from journal force
//! laws and linear maps e = B q from the machine's DOFs to each journal's displacement
//! relative to its housing. Generalised force Σ Bᵀ F(B q, B q̇), tangent Σ Bᵀ ∂F/∂e B and
//! Σ Bᵀ ∂F/∂ė B (virtual work). The machines whose DOFs are fixed-frame (the Paper A rig, the
//! rigid 4-DOF machine on its journal DOFs) use it by giving their B matrices; the flexible
//! rim, whose hub DOFs turn with the rotor, carries its bearings as a state force in the hub
//! frame instead (`sim::rim_nonlinear`).

use super::force::{BearingState, JournalForce};
use crate::solver::genalpha::StateForce;
use nalgebra::{DMatrix, DVector};
use std::sync::Arc;

/// One bearing on a machine: its force law and e = B q (B: 2 × n, dense rows).
#[derive(Clone)]
pub struct AttachedBearing {
    pub law: Arc<dyn JournalForce>,
    pub b: DMatrix<f64>,
}

/// Every bearing of a machine at the speed `omega`.
#[derive(Clone)]
pub struct JournalForces {
    pub bearings: Vec<AttachedBearing>,
    pub omega: f64,
    /// Largest ε seen since the last [`JournalForces::take_max_eps`] (for range checks).
    max_eps: f64,
}

impl JournalForces {
    pub fn new(bearings: Vec<AttachedBearing>, omega: f64) -> Self {
        JournalForces {
            bearings,
            omega,
            max_eps: 0.0,
        }
    }

    /// Journal state and force law output of bearing `i` at (q, v).
    pub fn state(&self, i: usize, q: &DVector<f64>, v: &DVector<f64>) -> BearingState {
        let b = &self.bearings[i];
        let e = &b.b * q;
        let ed = &b.b * v;
        b.law.evaluate([e[0], e[1]], [ed[0], ed[1]], self.omega)
    }

    /// Pad forces of bearing `i` at the displacement of the DOFs q
    /// ([`JournalForce::pad_forces`]).
    pub fn pad_forces(&self, i: usize, q: &DVector<f64>, out: &mut Vec<f64>) {
        out.clear();
        if let Some(b) = self.bearings.get(i) {
            let e = &b.b * q;
            b.law.pad_forces([e[0], e[1]], self.omega, out);
        }
    }

    /// The largest ε seen since the last call, and reset.
    pub fn take_max_eps(&mut self) -> f64 {
        std::mem::take(&mut self.max_eps)
    }

    /// Largest eccentricity ratio with coefficient data over the bearings (∞: no map).
    pub fn eps_limit(&self) -> f64 {
        self.bearings
            .iter()
            .map(|b| b.law.eps_max())
            .fold(f64::INFINITY, f64::min)
    }
}

impl StateForce for JournalForces {
    fn force(&mut self, _t: f64, q: &DVector<f64>, v: &DVector<f64>, out: &mut DVector<f64>) {
        for i in 0..self.bearings.len() {
            let s = self.state(i, q, v);
            self.max_eps = self.max_eps.max(s.eps);
            let f = nalgebra::Vector2::new(s.force[0], s.force[1]);
            *out += self.bearings[i].b.transpose() * f;
        }
    }

    fn tangent(&mut self, _t: f64, q: &DVector<f64>, v: &DVector<f64>) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
        let n = q.len();
        let mut dq = DMatrix::zeros(n, n);
        let mut dv = DMatrix::zeros(n, n);
        for i in 0..self.bearings.len() {
            let s = self.state(i, q, v);
            let b = &self.bearings[i].b;
            let de = DMatrix::from_fn(2, 2, |r, c| s.dfde[(r, c)]);
            let dve = DMatrix::from_fn(2, 2, |r, c| s.dfdv[(r, c)]);
            dq += b.transpose() * de * b;
            dv += b.transpose() * dve * b;
        }
        Some((dq, dv))
    }
}
