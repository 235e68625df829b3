//! Rotor and stator shape deviations of the flexible rim, taken from the machine's one
//! [`ShapeSet`] (`[shapes]` of the machine file, `docs/machine-files.md`; the same data the
//! rigid 4-DOF machine uses).
//!
//! The gap of pole j, at stator angle α_j = θ_j + Θ, is reduced by ([G2, eq. 2.26])
//!
//! Δgap_j = Δr_j − Δs(α_j),
//!
//! - Δr_j: the **rotor** deviation of pole j (its face, rigid, read at the pole centre θ_j =
//!   2πj/n as [`ShapeSet::pole_of`] does); it turns with the rotor, so on the rotating axes of
//!   the rim model it is a constant load;
//! - Δs(α): the **stator** bore deviation at the fixed stator angle α; seen by the turning
//!   poles it is periodic in the rotor angle Θ, order k giving the harmonic e^{ikΘ}.
//!
//! The rim model is planar (no axial coordinate): it uses the **mean of the upper and lower
//! edge**, Δ = ½(Δ_upper + Δ_lower) — the axial mean of the shape that the rigid model
//! interpolates linearly between the edges ([`ShapeSet::gap_reduction_at`] at ξ_rel = 0),
//! independent of `shape.case` ([`ShapeSet::mean_stator_fourier`]). The part of the shapes
//! that differs between the edges would tilt the rotor, which the rim model has no DOF for.
//!
//! The stator deviation is carried as its Fourier series: exact for `harmonics` profiles; a
//! measured table enters through its orders 0…[`STATOR_TABLE_ORDERS`] ([`Profile::fourier`],
//! error bound there). Every computation of the rim (loads, periodic steady state, gaps,
//! outputs, Maxwell law) evaluates this one series, so they are mutually consistent.
//!
//! [`Profile::fourier`]: crate::magnetics::shapes::Profile::fourier

use super::RimParams;
use crate::magnetics::shapes::{fourier_samples, ShapeSet, GAP_CHECK_SAMPLES};
use crate::params::ParamError;
use std::f64::consts::PI;

/// Fourier orders kept from a measured stator table.
pub const STATOR_TABLE_ORDERS: usize = 64;

/// Shape deviations as the rim sees them (edge mean).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct RimShapes {
    /// Rotor deviation Δr_j of pole j [m] (+ outward); empty: round rotor.
    pub rotor: Vec<f64>,
    /// Stator deviation Δs(α) = Σ a_k cos kα + b_k sin kα: (k, a_k, b_k) [m] (+ outward).
    pub stator: Vec<(u32, f64, f64)>,
}

impl RimShapes {
    /// From the machine's shapes (already scaled) for `poles` poles.
    pub fn from_shape_set(s: &ShapeSet, poles: usize) -> Self {
        if s.is_zero() {
            return RimShapes::default();
        }
        let rotor: Vec<f64> = (0..poles)
            .map(|j| s.mean_rotor_deviation(2.0 * PI * j as f64 / poles as f64))
            .collect();
        RimShapes {
            rotor: if rotor.iter().all(|r| *r == 0.0) {
                Vec::new()
            } else {
                rotor
            },
            stator: s.mean_stator_fourier(STATOR_TABLE_ORDERS),
        }
    }

    pub fn is_round(&self) -> bool {
        self.rotor.is_empty() && self.stator.is_empty()
    }

    /// Δr_j.
    pub fn rotor(&self, j: usize) -> f64 {
        self.rotor.get(j).copied().unwrap_or(0.0)
    }

    /// Δs(α).
    pub fn stator(&self, alpha: f64) -> f64 {
        self.stator
            .iter()
            .map(|&(k, a, b)| {
                let x = k as f64 * alpha;
                a * x.cos() + b * x.sin()
            })
            .sum()
    }

    /// Mean (order 0) of the stator deviation.
    pub fn stator_mean(&self) -> f64 {
        self.stator.iter().filter(|t| t.0 == 0).map(|t| t.1).sum()
    }

    /// Gap reduction of pole j at stator angle α: Δr_j − Δs(α).
    pub fn gap_reduction(&self, j: usize, alpha: f64) -> f64 {
        self.rotor(j) - self.stator(alpha)
    }
}

impl RimParams {
    /// Refuse a rim whose air gap is closed by its geometry alone, with the rotor centred
    /// and undeformed: the gap of pole j at stator angle α ([`super::magnetic::gaps`] at
    /// u = 0) is R_s + Δs(α) − R_p − Δr_j − e_s·ê(α), and as every pole passes every stator
    /// angle once a revolution its minimum is
    ///
    /// (R_s − R_p − max_j Δr_j) + min_α (Δs(α) − e_s·ê(α)),
    ///
    /// α sampled at [`GAP_CHECK_SAMPLES`] angles (a sampled gap ≤ 0 is a real contact;
    /// [`fourier_samples`], bounded work). The
    /// message names the parameters and values that close it.
    pub fn check_air_gap(&self) -> Result<(), ParamError> {
        let nominal = self.stator_radius - self.pole_face_radius;
        let (pole, rotor) = (0..self.pole_count)
            .map(|j| (j, self.shapes.rotor(j)))
            .fold((0, f64::NEG_INFINITY), |b, c| if c.1 > b.1 { c } else { b });
        let [ex, ey] = self.eccentricity;
        let ds = fourier_samples(&self.shapes.stator, GAP_CHECK_SAMPLES);
        let (alpha, stator, ecc) = (0..GAP_CHECK_SAMPLES)
            .map(|i| {
                let a = 2.0 * PI * i as f64 / GAP_CHECK_SAMPLES as f64;
                (a, ds[i], ex * a.cos() + ey * a.sin())
            })
            .fold(
                (0.0, 0.0, f64::NEG_INFINITY),
                |b, c| if c.1 - c.2 < b.1 - b.2 { c } else { b },
            );
        let gap = nominal - rotor + stator - ecc;
        if gap > 0.0 {
            return Ok(());
        }
        let mut why = format!(
            "the air gap is closed by the geometry alone: stator.radius − pole.face_radius = {} − {} = {nominal:.4e} m",
            self.stator_radius, self.pole_face_radius
        );
        if rotor != 0.0 {
            why += &format!(
                ", less the rotor shape of pole {} ({rotor:.4e} m, [shapes.rotor] edge mean × shape.scale = {})",
                pole + 1,
                self.shape_scale
            );
        }
        if stator != 0.0 {
            why += &format!(
                ", plus the stator shape at {:.1}° ({stator:.4e} m, [shapes.stator] edge mean × shape.scale = {})",
                alpha.to_degrees(),
                self.shape_scale
            );
        }
        if ecc != 0.0 {
            why += &format!(
                ", less the static eccentricity stator.eccentricity_x = {ex} m, stator.eccentricity_y = {ey} m towards {:.1}° ({ecc:.4e} m)",
                alpha.to_degrees()
            );
        }
        Err(ParamError::Inconsistent(format!("{why}, leaves {gap:.4e} m ≤ 0")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::magnetics::shapes::{Edge, EdgePair, Profile, ShapeCase};

    #[test]
    fn rim_gap_reduction_is_the_edge_mean_of_the_shape_set() {
        let n = 52;
        let set = ShapeSet::new(
            EdgePair {
                upper: Profile::table((0..n).map(|j| 1e-5 * (j as f64 * 0.37).sin()).collect()),
                lower: Profile::Fourier(vec![(1, 2e-5, -1e-5), (4, 0.0, 3e-5)]),
            },
            EdgePair {
                upper: Profile::Fourier(vec![(2, 1e-4, 2e-5)]),
                lower: Profile::Fourier(vec![(2, 5e-5, 0.0), (3, -2e-5, 1e-5)]),
            },
        );
        for case in [ShapeCase::TwoShapes, ShapeCase::Mean, ShapeCase::UpperOnly] {
            let s = set.with_case(case, 1.7);
            let r = RimShapes::from_shape_set(&s, n);
            for j in 0..n {
                let th = 2.0 * PI * j as f64 / n as f64;
                for theta_rotor in [0.0, 0.4, 2.9] {
                    let alpha = th + theta_rotor;
                    let expect =
                        0.5 * (s.gap_reduction(alpha, th, Edge::Upper) + s.gap_reduction(alpha, th, Edge::Lower));
                    assert!(
                        (r.gap_reduction(j, alpha) - expect).abs() < 1e-18,
                        "{case:?} pole {j}: {} vs {expect}",
                        r.gap_reduction(j, alpha)
                    );
                }
            }
        }
        assert!(RimShapes::from_shape_set(&ShapeSet::default(), n).is_round());
    }
}
