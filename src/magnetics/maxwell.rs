//! Normal Maxwell stress of the fundamental air-gap field, integrated per pole and in total
//! ([Lic, ch. 4.2–4.3, eqs. 4.4–4.8]; `docs/models.md#magnetics-maxwell`).
//!
//! # Field
//! B(α) = Λ(α) F(α, t) with the fundamental MMF F = F̂ cos(p(α − Θ)) [Lic, eq. 4.4], p = n/2 pole
//! pairs, Θ the rotor angle (a synchronous machine's field turns with its poles; pole j,
//! j = 0…n−1, sits at the rotor-fixed angle θ_j = 2πj/n, a maximum of |F|). The permeance is
//! taken directly as Λ = μ₀/δ(α) for any gap δ(α) (the Fourier form [Lic, eqs. 4.2–4.3] of the
//! eccentric gap is in [`super::airgap`] and tested equal). F̂ is fixed by the flux density
//! amplitude B₀ at the nominal gap δ₀: μ₀F̂/δ₀ = B₀, so B = B₀ (δ₀/δ) cos(p(α − Θ)), with the
//! amplitude optionally limited by [`Saturation`].
//!
//! # Stress and force
//! σ = B²/(2μ₀) [Lic, eq. 4.5] pulls the rotor surface radially towards the stator. The force on the
//! rotor is F = ∫ σ ê_r(α) R L dα [Lic, eq. 4.6], discretised by the midpoint rule with N = n·m points
//! (m per pole) starting at a pole edge, P(α_k) = σ(α_k) R L Δα [Lic, eqs. 4.7–4.8]; the points of
//! pole j are those inside its sector θ_j ± π/n, so the pole forces add up to the total
//! exactly. Over the whole circle the midpoint rule of a smooth periodic integrand converges
//! exponentially; per pole it is at least second order, fourth order here because the
//! integrand and its slope vanish at the pole edges (tested).
//!
//! # Axial direction (4-DOF rotor)
//! For a tilted rotor or shapes that differ between the upper and lower rim edge the gap
//! depends on the axial coordinate ξ (from the rotor centre, up); the stress is integrated
//! over the pole height ξ ∈ [l − h/2, l + h/2] by Gauss–Legendre quadrature, giving the
//! moments M_y = ∫ξ dF_x and M_x = −∫ξ dF_y conjugate to θy (dx/dz = θy) and θx (dy/dz = −θx).

use super::airgap::MU0;
use super::saturation::Saturation;
use std::f64::consts::PI;

/// Air-gap field of one machine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirGapField {
    /// Radius R at which the stress acts (mean air-gap radius) [m].
    pub radius: f64,
    /// Nominal gap δ₀ [m].
    pub delta0: f64,
    /// Number of poles n (even).
    pub poles: u32,
    /// Flux-density amplitude B₀ at the nominal gap, already scaled by the excitation [T].
    pub b0: f64,
    pub saturation: Saturation,
}

/// Radial pull of one pole (integrated over its sector) [N per unit axial length, or N].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PoleForce {
    /// Stator-frame angle of the pole centre [rad].
    pub angle: f64,
    pub fx: f64,
    pub fy: f64,
    /// Component along the pole's own radial direction (its pull) [N].
    pub radial: f64,
}

/// Total pull and its distribution over the poles.
#[derive(Clone, Debug, PartialEq)]
pub struct Pull {
    pub fx: f64,
    pub fy: f64,
    pub poles: Vec<PoleForce>,
}

/// The gap closed somewhere: the field model has no meaning there.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("air gap closed: {gap:.4e} m at stator angle {alpha:.4} rad")]
pub struct GapClosed {
    pub alpha: f64,
    pub gap: f64,
}

impl AirGapField {
    /// Local amplitude of the fundamental flux density at gap δ.
    pub fn amplitude(&self, gap: f64) -> f64 {
        self.saturation.apply(self.b0 * self.delta0 / gap)
    }

    /// Normal stress σ = B²/(2μ₀) at stator angle α, gap δ, rotor angle Θ.
    pub fn stress(&self, gap: f64, alpha: f64, theta: f64) -> f64 {
        let p = self.poles as f64 / 2.0;
        let b = self.amplitude(gap) * (p * (alpha - theta)).cos();
        b * b / (2.0 * MU0)
    }

    /// Same stress averaged over the field's pole pitch (cos² → ½): the stress of a field
    /// whose pattern is smeared over the rotation.
    pub fn mean_stress(&self, gap: f64) -> f64 {
        let b = self.amplitude(gap);
        b * b / (4.0 * MU0)
    }

    /// Integrate the stress of the gap function `gap(α, j)` (stator angle α facing pole j)
    /// over the circle, per unit axial length, at rotor angle `theta` with `per_pole`
    /// midpoint-rule points per pole.
    pub fn pull_per_length(
        &self,
        theta: f64,
        per_pole: usize,
        mut gap: impl FnMut(f64, usize) -> f64,
    ) -> Result<Pull, GapClosed> {
        let n = self.poles as usize;
        let m = per_pole.max(1);
        let da = 2.0 * PI / (n * m) as f64;
        let p = self.poles as f64 / 2.0;
        let amp0 = self.amplitude(self.delta0);
        let mut poles = Vec::with_capacity(n);
        let (mut fx, mut fy) = (0.0, 0.0);
        for j in 0..n {
            let centre = theta + 2.0 * PI * j as f64 / n as f64;
            let start = centre - PI / n as f64;
            let (mut px, mut py) = (0.0, 0.0);
            let (mut dx, mut dy) = (0.0, 0.0);
            for k in 0..m {
                let a = start + (k as f64 + 0.5) * da;
                let g = gap(a, j);
                if !(g > 0.0) {
                    return Err(GapClosed { alpha: a, gap: g });
                }
                let c = (p * (a - theta)).cos();
                let w = c * c * self.radius * da / (2.0 * MU0);
                let amp = self.amplitude(g);
                // The total is summed from the stress in excess of the nominal one: the
                // nominal stress integrates to zero exactly on this grid (Σ cos²(p u_k)
                // e^{i(Θ+u_k)} = 0 for N ≥ 2p), so subtracting it removes the round-off of
                // the large cancelling preloads (~1e-16 of Σ|σ|) from the net pull.
                let excess = (amp - amp0) * (amp + amp0) * w;
                let (ca, sa) = (a.cos(), a.sin());
                px += amp * amp * w * ca;
                py += amp * amp * w * sa;
                dx += excess * ca;
                dy += excess * sa;
            }
            fx += dx;
            fy += dy;
            poles.push(PoleForce {
                angle: centre,
                fx: px,
                fy: py,
                radial: px * centre.cos() + py * centre.sin(),
            });
        }
        Ok(Pull { fx, fy, poles })
    }
}

/// Sector weight W_n = ∫_{−π/n}^{π/n} cos²(n u/2) cos u du = sin(π/n) n²/(n² − 1): the radial
/// pull of one pole whose whole face has the same gap, per unit of R L B̂²/(2μ₀). (With
/// cos² = ½(1 + cos nu): ½[2 sin(π/n) + 2 sin(π/n)/(n² − 1)]; W_n = (π/n) c_n with the sector
/// factor c_n of `docs/magnetics.md`.)
pub fn sector_weight(poles: u32) -> f64 {
    let n = poles as f64;
    (PI / n).sin() * n * n / (n * n - 1.0)
}

impl AirGapField {
    /// Radial pull [N] of one pole over the axial length `length` when its whole face sees
    /// the gap `gap` (the pole face parallel to the bore over its pitch): the normal stress of
    /// the fundamental field integrated over the pole's sector, along the pole axis,
    /// F = R L W_n B̂(δ)²/(2μ₀), B̂ = B₀δ₀/δ (limited by the saturation), and its derivative
    /// dF/dδ (= −2F/δ unsaturated, 0 where the limit holds). Equal to the pole force of
    /// [`AirGapField::pull_per_length`] for a constant gap (tested).
    pub fn pole_pull_uniform(&self, gap: f64, length: f64) -> Result<(f64, f64), GapClosed> {
        if !(gap > 0.0) {
            return Err(GapClosed { alpha: f64::NAN, gap });
        }
        let amp = self.amplitude(gap);
        let w = self.radius * length * sector_weight(self.poles) / (2.0 * MU0);
        let f = w * amp * amp;
        let unsat = self.b0 * self.delta0 / gap;
        let df = if amp < unsat { 0.0 } else { -2.0 * f / gap };
        Ok((f, df))
    }
}

pub use crate::solver::quadrature::gauss_legendre;

#[cfg(test)]
mod tests {
    use super::super::airgap::{eccentric_gap, exact_pull, mean_pull, ripple_ratio};
    use super::*;

    fn field(poles: u32) -> AirGapField {
        AirGapField {
            radius: 2.76875,
            delta0: 0.0125,
            poles,
            b0: 0.8,
            saturation: Saturation::None,
        }
    }

    #[test]
    fn uniform_gap_pole_pull_is_the_sector_integral() {
        // The closed-form pole pull for a constant gap against the midpoint-rule integration
        // of the stress over the sector (4000 points per pole), 10 and 52 poles, with and
        // without saturation; and its derivative against central differences.
        for poles in [10u32, 52] {
            for sat in [Saturation::None, Saturation::Limit(0.9)] {
                let f = AirGapField {
                    saturation: sat,
                    poles,
                    ..field(poles)
                };
                for gap in [0.0125, 0.009, 0.02] {
                    let pull = f.pull_per_length(0.3, 4000, |_, _| gap).unwrap();
                    let (p, dp) = f.pole_pull_uniform(gap, 1.0).unwrap();
                    for pf in &pull.poles {
                        assert!(
                            (pf.radial - p).abs() < 1e-6 * p,
                            "n {poles} gap {gap}: {} vs {p}",
                            pf.radial
                        );
                    }
                    let h = 1e-8;
                    let fd = (f.pole_pull_uniform(gap + h, 1.0).unwrap().0
                        - f.pole_pull_uniform(gap - h, 1.0).unwrap().0)
                        / (2.0 * h);
                    assert!((fd - dp).abs() < 1e-5 * (p / gap), "dF/dδ {dp} vs {fd}");
                }
            }
        }
    }

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        let g = gauss_legendre(4);
        let w: f64 = g.iter().map(|p| p.1).sum();
        assert!((w - 2.0).abs() < 1e-14);
        let i6: f64 = g.iter().map(|(x, w)| w * x.powi(6)).sum();
        assert!((i6 - 2.0 / 7.0).abs() < 1e-14);
    }

    #[test]
    fn instantaneous_pull_equals_the_exact_closed_form() {
        // Exact force of the rotating field at any field phase, any ε, p = 1 … 5.
        for poles in [2u32, 4, 10] {
            let f = field(poles);
            for &eps in &[0.05, 0.3, 0.5] {
                for &th in &[0.0, 0.1, 0.77] {
                    let pull = f
                        .pull_per_length(th, 4000 / poles as usize, |a, _| eccentric_gap(f.delta0, eps, 0.0, a))
                        .unwrap();
                    let (fp, fq) = exact_pull(f.radius, 1.0, f.b0, eps, poles / 2, th);
                    let scale = mean_pull(f.radius, 1.0, f.b0, eps);
                    assert!(
                        (pull.fx - fp).abs() < 1e-10 * scale,
                        "n {poles} ε {eps}: {} vs {fp}",
                        pull.fx
                    );
                    assert!(
                        (pull.fy - fq).abs() < 1e-10 * scale,
                        "n {poles} ε {eps}: {} vs {fq}",
                        pull.fy
                    );
                    let sx: f64 = pull.poles.iter().map(|p| p.fx).sum();
                    assert!((sx - pull.fx).abs() < 1e-12 * scale);
                }
            }
        }
        // ripple: ±50 % for one pole pair in the linear range, negligible for five
        assert!((ripple_ratio(1e-4, 1) - 0.5).abs() < 1e-3);
        assert!(ripple_ratio(0.5, 5) < 1e-4);
    }
}
