//! Air-gap geometry of a rigid eccentric rotor: gap function, permeance and the closed-form
//! pull it implies ([Lic, ch. 4.2] after Guo et al.; `docs/models.md#magnetics-airgap`).
//!
//! # Gap and permeance [Lic, eqs. 4.1–4.3]
//! A rotor displaced by e = ε δ₀ in the direction θ leaves the gap
//! δ(α) = δ₀ (1 − ε cos(α − θ)) (to first order in δ₀/R). Its permeance per unit area
//! Λ(α) = μ₀/δ(α) has the Fourier series Λ = Λ₀ + Σ_{k≥1} Λ_k cos k(α − θ) with
//! Λ₀ = μ₀/(δ₀ s), Λ_k = 2μ₀/(δ₀ s) ρ^k, s = √(1 − ε²), ρ = (1 − s)/ε
//! (the generating function 1/(1 − ε cos u) = (1/s)(1 + 2 Σ ρ^k cos ku)).
//!
//! # Pull of the rotating field, closed form (derived here)
//! With the fundamental MMF the flux density is B = B₀ (δ₀/δ) cos(p(α − Θ)) (B₀: amplitude
//! at the nominal gap, p pole pairs, Θ the field (= rotor) angle) and the normal stress
//! σ = B²/(2μ₀) pulls the rotor surface towards the stator. Take θ = 0. The force
//! F = ∫ σ R L ê_r dα, with cos² = ½(1 + cos 2p(α − Θ)) and
//! cos α/(1 − ε cos α)² = ∂/∂ε [1/(1 − ε cos α)] = Σ a_k'(ε) cos kα,
//! sin α/(1 − ε cos α)² = −(1/ε) ∂/∂α [1/(1 − ε cos α)] = (1/ε) Σ k a_k sin kα,
//! a₀ = 1/s, a_k = 2ρ^k/s, is, exactly (q₀ = R L B₀²/(4μ₀)):
//!
//! F_x = q₀ [2π a₀'(ε) + π a_{2p}'(ε) cos 2pΘ],   F_y = q₀ (π/ε) 2p a_{2p}(ε) sin 2pΘ.
//!
//! Its average over the field rotation is F̄ = (π R L B₀²/(2μ₀)) ε/(1 − ε²)^{3/2}
//! (a₀' = ε/s³, the integral ∫ cos α/(1 − ε cos α)² dα = 2πε/(1 − ε²)^{3/2}); the remainder
//! is a ripple at 2p times the field angle, of relative size a_{2p}'/(2a₀') = O(ε^{2p−2}):
//! for p ≥ 2 the tangent stiffness at ε = 0 is exactly Behrend's k = π R L B₀²/(2μ₀δ₀),
//! for p = 1 the ripple is ±50 % already in the linear range.

use std::f64::consts::PI;

/// Vacuum permeability μ₀ [H/m] (the classical value 4π·10⁻⁷; the SI 2019 value differs by 1e-10).
pub const MU0: f64 = 4e-7 * PI;

/// Gap of the rigid eccentric rotor, δ(α) = δ₀(1 − ε cos(α − θ)) [Lic, eq. 4.1].
pub fn eccentric_gap(delta0: f64, eps: f64, theta: f64, alpha: f64) -> f64 {
    delta0 * (1.0 - eps * (alpha - theta).cos())
}

/// ρ = (1 − √(1 − ε²))/ε, the ratio of the permeance series (ρ → ε/2 for ε → 0).
pub fn rho(eps: f64) -> f64 {
    if eps.abs() < 1e-8 {
        eps / 2.0
    } else {
        (1.0 - (1.0 - eps * eps).sqrt()) / eps
    }
}

/// Fourier coefficient Λ_k of the permeance μ₀/δ of the eccentric gap [Lic, eq. 4.3], 0 ≤ ε < 1.
pub fn permeance_coefficient(delta0: f64, eps: f64, k: u32) -> f64 {
    let s = (1.0 - eps * eps).sqrt();
    if k == 0 {
        MU0 / (delta0 * s)
    } else {
        2.0 * MU0 / (delta0 * s) * rho(eps).powi(k as i32)
    }
}

/// Permeance from the series truncated after `kmax` terms.
pub fn permeance_series(delta0: f64, eps: f64, theta: f64, alpha: f64, kmax: u32) -> f64 {
    (0..=kmax)
        .map(|k| permeance_coefficient(delta0, eps, k) * (k as f64 * (alpha - theta)).cos())
        .sum()
}

/// a_k(ε) of 1/(1 − ε cos u) = Σ a_k cos ku and its derivative a_k'(ε).
fn a_k(eps: f64, k: u32) -> (f64, f64) {
    let s2 = 1.0 - eps * eps;
    let s = s2.sqrt();
    if k == 0 {
        return (1.0 / s, eps / (s2 * s));
    }
    let r = rho(eps);
    let kf = k as f64;
    // dρ/dε = ρ/(ε s) (from ρ = ε/(1 + s)); d(1/s)/dε = ε/s³.
    let a = 2.0 * r.powi(k as i32) / s;
    let da = if eps.abs() < 1e-8 {
        // a_k ≈ 2 (ε/2)^k: derivative k (ε/2)^{k−1}
        kf * (eps / 2.0).powi(k as i32 - 1)
    } else {
        a * (kf / (eps * s) + eps / s2)
    };
    (a, da)
}

/// Rotation-averaged pull of the rigid eccentric rotor,
/// F̄ = (π R L B₀²/(2μ₀)) ε/(1 − ε²)^{3/2} [N], directed towards the smallest gap.
pub fn mean_pull(radius: f64, length: f64, b0: f64, eps: f64) -> f64 {
    PI * radius * length * b0 * b0 / (2.0 * MU0) * eps / (1.0 - eps * eps).powf(1.5)
}

/// Exact pull (F_∥, F_⊥) of the rotating fundamental field on the rigid eccentric rotor
/// (components along and across the eccentricity direction) at field angle `phase` = Θ − θ
/// relative to it, p pole pairs — the closed form of the module doc, unsaturated.
pub fn exact_pull(radius: f64, length: f64, b0: f64, eps: f64, pole_pairs: u32, phase: f64) -> (f64, f64) {
    let q0 = radius * length * b0 * b0 / (4.0 * MU0);
    let (_, da0) = a_k(eps, 0);
    let (a2p, da2p) = a_k(eps, 2 * pole_pairs);
    let c = (2.0 * pole_pairs as f64 * phase).cos();
    let s = (2.0 * pole_pairs as f64 * phase).sin();
    let fy = if eps.abs() < 1e-12 {
        // a_{2p}/ε → 0 for p ≥ 1 except p = 1 where a_2/ε → ε/2·… → 0 as well
        0.0
    } else {
        q0 * PI / eps * 2.0 * pole_pairs as f64 * a2p * s
    };
    (q0 * (2.0 * PI * da0 + PI * da2p * c), fy)
}

/// Relative amplitude of the 2p-periodic ripple of the pull along the eccentricity,
/// a_{2p}'(ε)/(2 a₀'(ε)).
pub fn ripple_ratio(eps: f64, pole_pairs: u32) -> f64 {
    let (_, da0) = a_k(eps, 0);
    let (_, da2p) = a_k(eps, 2 * pole_pairs);
    da2p / (2.0 * da0)
}

/// Behrend's linear UMP stiffness k = π R L B₀²/(2μ₀δ₀) [N/m] (the tangent of
/// [`mean_pull`] at ε = 0 divided by δ₀).
pub fn behrend_stiffness(radius: f64, length: f64, b0: f64, delta0: f64) -> f64 {
    PI * radius * length * b0 * b0 / (2.0 * MU0 * delta0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permeance_series_converges_to_direct_inverse() {
        // Λ(α) = μ₀/δ(α): the truncated series against the direct inverse, ε = 0.5.
        let (d0, eps, th) = (0.0125, 0.5, 0.3);
        for i in 0..37 {
            let a = i as f64 * 0.17;
            let direct = MU0 / eccentric_gap(d0, eps, th, a);
            let ser = permeance_series(d0, eps, th, a, 40);
            assert!((ser - direct).abs() < 1e-12 * direct, "{ser} vs {direct}");
        }
    }

    #[test]
    fn derivative_of_a_k_by_finite_difference() {
        for &eps in &[1e-3, 0.1, 0.3, 0.6] {
            for k in [0u32, 1, 2, 5, 10] {
                let h = 1e-6;
                let fd = (a_k(eps + h, k).0 - a_k(eps - h, k).0) / (2.0 * h);
                let (_, d) = a_k(eps, k);
                assert!(
                    (fd - d).abs() < 1e-6 * d.abs().max(1e-12),
                    "eps {eps} k {k}: {fd} vs {d}"
                );
            }
        }
    }

    #[test]
    fn mean_pull_linear_limit_is_behrend() {
        let (r, l, b0, d0) = (2.76875, 1.18, 0.5, 0.0125);
        let eps = 1e-6;
        let k = mean_pull(r, l, b0, eps) / (eps * d0);
        assert!((k / behrend_stiffness(r, l, b0, d0) - 1.0).abs() < 1e-11);
    }
}
