//! The film force on each pad of a tilting-pad bearing in the time domain: the pad-assembly
//! solver's static pad forces, tabulated with the coefficient map, interpolated at the
//! journal's current position (a quasi-static law).
//!
//! # Law
//! The coefficient map ([`super::map`]) runs the pad solver at every (ε_i, α_m) of its grid;
//! there each pad k is in tilt equilibrium and its film force on the journal is the pressure
//! resultant F_k (Reynolds equation, [`super::pad::reynolds`]). Since a freely tilting pad
//! carries no moment about its pivot, F_k passes through the pivot: |F_k| is the load on pad
//! k's pivot. The table holds |F_k|(ε_i, α_m) for the M load angles of one pad pitch; a
//! rotation of the journal position by one pitch 2π/N maps the bearing onto itself with the
//! pads relabelled, so
//!
//!   |F_k|(ε, α + 2πj/N) = |F_{k−j}|(ε, α)   (indices mod N),
//!
//! which extends the table periodically over the whole circle. At a journal state (ε, α) the
//! law interpolates monotone cubics in ε (Fritsch–Carlson, [`super::fit::Pchip`]) and a cubic
//! (Catmull–Rom) in α over the periodic extension, and scales with the speed as the
//! isoviscous film does (p ∝ μω: |F_k|(ω) = |F_k|(ω_ref) ω/ω_ref; zero at ω ≤ 0).
//!
//! # What it neglects
//! - the squeeze-film part of each pad's force (the journal velocity): the law is the static
//!   film force at the instantaneous position; on an orbit its error is of the order of the
//!   damping force C ė against the stiffness force;
//! - the pads' own dynamics (inertia, tilt lag): each pad is at its static tilt
//!   equilibrium for the instantaneous journal position;
//! - the bearing-level force law of the time domain is Paper A's coefficient model
//!   ([`super::force`], [PaperA]); the vector sum of these pad forces is the solver's static
//!   film force at (ε, α), which that model approximates by its secant stiffness, not exactly
//!   the film force the simulation applies to the journal.
//!
//! Machine-file coefficient tables (`[bearing.<position>.coefficients]`) carry no pad data:
//! a bearing built from them reports no pad forces (the FMU's array is zeros).

use super::fit::Pchip;
use super::map::CoefficientMap;
use super::BearingError;
use std::f64::consts::PI;

/// The tabulated pad forces of one bearing.
#[derive(Clone, Debug, PartialEq)]
pub struct PadForceTable {
    pads: usize,
    /// First load angle of the table α₀ and its spacing Δα = 2π/(N M).
    alpha0: f64,
    dalpha: f64,
    n_alpha: usize,
    /// Speed of the table [rad/s].
    omega_ref: f64,
    eps_max: f64,
    /// [α index][pad]: |F_k| over ε.
    curves: Vec<Vec<Pchip>>,
}

impl PadForceTable {
    /// From a coefficient map with pad forces (`None` when the map has none).
    pub fn from_map(map: &CoefficientMap) -> Result<Option<Self>, BearingError> {
        let n = map.pads;
        if n == 0 || map.pad_force.is_empty() || map.pad_force.iter().flatten().any(|p| p.len() != n) {
            return Ok(None);
        }
        let m = map.alpha.len();
        let curves = (0..m)
            .map(|ia| {
                (0..n)
                    .map(|k| {
                        let y: Vec<f64> = map.pad_force.iter().map(|row| row[ia][k]).collect();
                        Pchip::new(&map.eps, &y)
                    })
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Some(PadForceTable {
            pads: n,
            alpha0: map.alpha[0],
            dalpha: 2.0 * PI / (n * m) as f64,
            n_alpha: m,
            omega_ref: map.omega,
            eps_max: *map.eps.last().unwrap_or(&0.0),
            curves,
        }))
    }

    pub fn pads(&self) -> usize {
        self.pads
    }

    /// Largest ε of the table (beyond it the last cubic is continued).
    pub fn eps_max(&self) -> f64 {
        self.eps_max
    }

    /// |F_k| of every pad at eccentricity ratio ε, load angle α and speed ω into `out`
    /// (length N, pad k at θ₀ + 2πk/N).
    pub fn evaluate(&self, eps: f64, alpha: f64, omega: f64, out: &mut Vec<f64>) {
        let (n, m) = (self.pads, self.n_alpha as i64);
        out.clear();
        out.resize(n, 0.0);
        let u = (alpha - self.alpha0) / self.dalpha;
        if !u.is_finite() || !eps.is_finite() {
            out.iter_mut().for_each(|x| *x = f64::NAN);
            return;
        }
        let j0 = u.floor();
        let t = u - j0;
        // Catmull–Rom weights of the nodes j0 − 1 … j0 + 2
        let (t2, t3) = (t * t, t * t * t);
        let w = [
            0.5 * (-t3 + 2.0 * t2 - t),
            0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
            0.5 * (-3.0 * t3 + 4.0 * t2 + t),
            0.5 * (t3 - t2),
        ];
        // the isoviscous film scales with the speed; none at standstill (reverse rotation, for
        // which the leading and trailing edges swap, is not modelled: zero)
        let scale = (omega / self.omega_ref).max(0.0);
        let j0 = j0 as i64;
        for (d, wd) in w.iter().enumerate() {
            let j = j0 - 1 + d as i64;
            // node j = shift·M + ja: the table's column ja with the pads relabelled by shift
            let (shift, ja) = (j.div_euclid(m), j.rem_euclid(m) as usize);
            for (k, o) in out.iter_mut().enumerate() {
                let src = (k as i64 - shift).rem_euclid(n as i64) as usize;
                *o += wd * self.curves[ja][src].eval(eps.max(0.0)).0;
            }
        }
        for o in out.iter_mut() {
            // a pad's load is not negative (the cubic may undershoot where a pad unloads)
            *o = o.max(0.0) * scale;
        }
    }
}
