//! The Maxwell-stress law of the per-pole radial pull in the flexible rim (`magnetic.model = 1`;
//! [Lic, ch. 4.2–4.3, eqs. 4.4–4.8]; `docs/models.md#magnetics-pole-pull`, `#rim-nonlinear`).
//!
//! # Law
//! Pole j with the gap δ_j of [`super::magnetic`] ([PaperB, eq. 26], shapes and eccentricity included)
//! carries the normal stress σ = B²/(2μ₀) of the fundamental field B = B̂(δ_j) cos(p(α − Θ)),
//! B̂ = e B₀ δ₀/δ_j (optionally limited by `magnetic.saturation`), integrated over its sector:
//!
//! F_j = R_g L W_n B̂(δ_j)²/(2μ₀) = e² F₀ (δ₀/δ_j)² (unsaturated),
//!
//! along the pole axis (`AirGapField::pole_pull_uniform`; R_g = ½(R_p + R_s) the mean gap
//! radius, L = `rim.height` the axial length of the poles, W_n = sin(π/n)n²/(n² − 1)). The
//! pole face is taken parallel to the bore over its pitch — one gap per pole, as the linear law
//! [PaperB, eq. 26]; the variation of the gap across one pitch (O(e π/n) for an eccentricity e) is
//! neglected. For a rigidly displaced rotor, Σ_j F_j ê_j = n F₀ ε/(1 − ε²)^{3/2} up to O(ρⁿ)
//! (the discrete sum of 1/(1 − ε cos)² over the poles), the thesis's nonlinear pull (tested
//! against `airgap::mean_pull` and the rigid machine's distributed Maxwell integration).
//!
//! # One source of truth at the nominal gap
//! Paper B's Table 1 gives the linear law (k_mδ, F_pre per pole), not B₀. The Maxwell law has
//! one constant (B₀); its tangent at δ₀ is −2F₀/δ₀. **The tangent k_mδ is the source of truth**
//! (it is what Paper B's modal analyses use): F₀ = −k_mδ δ₀/2, B₀ = √(2μ₀F₀/(R_g L W_n)). The
//! pull at the nominal gap then equals the linear law's k_mδ δ₀ + F_pre only if
//! F_pre = (3/2)|k_mδ|δ₀ (the linear law is the tangent of F₀(δ₀/δ)²). A pair that misses
//! this by more than [`CONSISTENCY_TOLERANCE`] is refused with the reason: Table 1 gives three
//! significant digits, whose rounding alone moves k_mδ δ₀ + F_pre by up to 0.84 %; the
//! prototype's pair is consistent to 0.36 % (tested), B₀ = 1.084 T.
//!
//! # Time domain
//! The matrices keep the linear law (tangent e²k_mδ per pole); the remainder
//! r_j = F_j(δ_j) − e²(k_mδ δ_j + F_pre) is a state force with the exact tangent
//! ∂r_j/∂δ_j = dF_j/dδ − e²k_mδ, rank one per pole on (u_j, ξ, η): the Newton iteration of
//! `sim::rim_nonlinear` keeps the ring-arrow structure (cost O(n) per iteration).

use super::RimParams;
use crate::magnetics::maxwell::{sector_weight, AirGapField, GapClosed};
use crate::magnetics::saturation::Saturation;
use crate::params::ParamError;

/// Largest relative difference between k_mδ δ₀ + F_pre and −k_mδ δ₀/2 accepted with the Maxwell
/// law (covers the 3-digit rounding of Table 1, at most 0.84 %).
pub const CONSISTENCY_TOLERANCE: f64 = 0.01;

/// The Maxwell law's constants, derived from the linear law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RimMaxwell {
    /// Field at the nominal gap and excitation 1 (derived) [T].
    pub b0: f64,
    /// Pull of one pole at the nominal gap, excitation 1 [N].
    pub f0: f64,
    /// (k_mδ δ₀ + F_pre)/F₀ − 1 of the given linear law.
    pub mismatch: f64,
    pub radius: f64,
    pub length: f64,
    pub delta0: f64,
    pub poles: u32,
    pub saturation: f64,
}

impl RimMaxwell {
    /// Derive B₀ from k_mδ (see the module doc) and check F_pre; `saturation` in T (0 = off).
    pub fn derive(p: &RimParams, saturation: f64) -> Result<Self, ParamError> {
        let d0 = p.air_gap();
        let k = p.mag_k_radial;
        let f_lin = k * d0 + p.mag_preload;
        let f0 = -k * d0 / 2.0;
        if k > 0.0 {
            return Err(ParamError::Inconsistent(format!(
                "magnetic.model = maxwell needs magnetic.k_radial <= 0 (a pull that grows as the gap closes), got {k}"
            )));
        }
        let mismatch = if f0 > 0.0 {
            f_lin / f0 - 1.0
        } else if f_lin == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        if mismatch.abs() > CONSISTENCY_TOLERANCE {
            return Err(ParamError::Inconsistent(format!(
                "magnetic.model = maxwell: the linear law's pull at the nominal gap, k_radial*gap + preload = {f_lin:.5e} N, differs by {:.2} % (> {:.0} %) from the Maxwell pull with the same tangent k_radial, -k_radial*gap/2 = {f0:.5e} N (a field pull F0 (gap0/gap)^2 has preload = 1.5 |k_radial| gap0 = {:.5e} N); make magnetic.preload consistent or use the linear law",
                100.0 * mismatch,
                100.0 * CONSISTENCY_TOLERANCE,
                1.5 * (-k) * d0
            )));
        }
        let radius = 0.5 * (p.pole_face_radius + p.stator_radius);
        let length = p.rim_height;
        let poles = p.pole_count as u32;
        let w = radius * length * sector_weight(poles) / (2.0 * crate::magnetics::airgap::MU0);
        Ok(RimMaxwell {
            b0: (f0 / w).sqrt(),
            f0,
            mismatch,
            radius,
            length,
            delta0: d0,
            poles,
            saturation,
        })
    }

    pub fn field(&self, excitation: f64) -> AirGapField {
        AirGapField {
            radius: self.radius,
            delta0: self.delta0,
            poles: self.poles,
            b0: self.b0 * excitation,
            saturation: Saturation::from_value(self.saturation),
        }
    }

    /// An antiderivative A(δ) of the pull in the gap, A′ = F_j (the magnetic co-energy of one
    /// pole up to a constant): −w (eB₀δ₀)²/δ unsaturated, continued linearly, w B_s²δ − 2w B_s eB₀δ₀,
    /// below the gap δ_s = eB₀δ₀/B_s where the amplitude is limited (w = R_g L W_n/(2μ₀)). Used
    /// for the energy of the state force (`sim::rim_nonlinear`).
    pub fn pole_energy(&self, gap: f64, excitation: f64) -> f64 {
        let w = self.radius * self.length * sector_weight(self.poles) / (2.0 * crate::magnetics::airgap::MU0);
        let a = excitation * self.b0 * self.delta0;
        match Saturation::from_value(self.saturation) {
            Saturation::Limit(bs) if a > bs * gap => w * bs * bs * gap - 2.0 * w * bs * a,
            _ => -w * a * a / gap,
        }
    }

    /// Pull F_j of a pole at gap δ and its derivative dF/dδ at excitation e.
    pub fn pole_force(&self, gap: f64, excitation: f64) -> Result<(f64, f64), GapClosed> {
        self.field(excitation).pole_pull_uniform(gap, self.length)
    }
}
