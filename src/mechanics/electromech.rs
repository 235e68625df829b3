//! Grid-synchronous electromagnetic torque on the rotor (the speed state of `docs/models.md`;
//! the linear law of [PaperB, eqs. 21–28]).
//!
//! The stator field turns at ω_s = 4π f_grid / n (mechanical rad/s), Θ_s = ∫ω_s dt. With the
//! rotor angle Θ, the mechanical angle of the rotor ahead of the field is ψ = Θ − Θ_s and the
//! electrical load angle δ = p ψ, p = n/2 pole pairs.
//!
//! Torque-angle characteristic (opposing the rotor's lead, i.e. braking a generator):
//! - linear ([PaperB, eqs. 21–28]): the tangential pole force F_t = −k_mt·R_p ψ per pole gives
//!   T = K_s ψ with K_s = n k_mt R_p² — the small-angle form of
//! - sinusoidal: T = T_max sin(p ψ), T_max = K_s / p, so that both have the same stiffness
//!   K_s at ψ = 0 and the same torque at small load angles.
//!
//! Damper windings add D_d (Ω − ω_s) ("strongly damped", [Lic, ch. 4.4]). With the breaker open
//! there is no electrical torque (the radial pull of the excitation stays).

use serde::Serialize;

/// Parameters of the grid-synchronous torque shared by the machines with a speed state.
pub mod spec {
    pub use crate::specs::TORQUE_LAW;
}

/// The lead ψ reduced to the nearest synchronous position, (−π/p, π/p]: the linear law is the
/// small-angle form about it (a pole pitch further on, the rotor is synchronised again).
pub fn wrap_lead(psi: f64, pole_pairs: f64) -> f64 {
    let pitch = 2.0 * std::f64::consts::PI / pole_pairs;
    psi - pitch * (psi / pitch).round()
}

/// Which torque-angle characteristic.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum TorqueLaw {
    Linear,
    Sinusoidal,
}

impl TorqueLaw {
    pub fn from_code(c: i64) -> Option<Self> {
        match c {
            0 => Some(TorqueLaw::Linear),
            1 => Some(TorqueLaw::Sinusoidal),
            _ => None,
        }
    }
}

/// Electromagnetic torque model of a synchronous machine (mechanical quantities).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyncTorque {
    /// Synchronising stiffness K_s [N m / rad] at ψ = 0.
    pub k_s: f64,
    /// Damper-winding coefficient D_d [N m s / rad].
    pub damping: f64,
    /// Pole pairs p.
    pub pole_pairs: f64,
    pub law: TorqueLaw,
}

/// Why an operating point does not exist.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum OperatingPointError {
    #[error("torque {torque:.4e} N m exceeds the pull-out torque {pull_out:.4e} N m")]
    BeyondPullOut { torque: f64, pull_out: f64 },
}

impl SyncTorque {
    /// Pull-out torque (sinusoidal law); infinite for the linear law.
    pub fn pull_out(&self) -> f64 {
        match self.law {
            TorqueLaw::Linear => f64::INFINITY,
            TorqueLaw::Sinusoidal => self.k_s / self.pole_pairs,
        }
    }

    /// Synchronising torque at mechanical lead ψ (no damping).
    pub fn synchronising(&self, psi: f64) -> f64 {
        match self.law {
            TorqueLaw::Linear => self.k_s * psi,
            TorqueLaw::Sinusoidal => self.k_s / self.pole_pairs * (self.pole_pairs * psi).sin(),
        }
    }

    /// dT/dψ.
    pub fn stiffness(&self, psi: f64) -> f64 {
        match self.law {
            TorqueLaw::Linear => self.k_s,
            TorqueLaw::Sinusoidal => self.k_s * (self.pole_pairs * psi).cos(),
        }
    }

    /// Total electrical torque at lead ψ and slip speed Ω − ω_s, breaker closed.
    pub fn torque(&self, psi: f64, slip: f64) -> f64 {
        self.synchronising(psi) + self.damping * slip
    }

    /// Lead ψ₀ at which the synchronising torque equals `t` (steady operation).
    pub fn lead_for_torque(&self, t: f64) -> Result<f64, OperatingPointError> {
        match self.law {
            TorqueLaw::Linear => Ok(t / self.k_s),
            TorqueLaw::Sinusoidal => {
                let tm = self.pull_out();
                if t.abs() >= tm {
                    return Err(OperatingPointError::BeyondPullOut {
                        torque: t,
                        pull_out: tm,
                    });
                }
                Ok((t / tm).asin() / self.pole_pairs)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn laws() -> [SyncTorque; 2] {
        let base = SyncTorque {
            k_s: 9.67e9,
            damping: 1e8,
            pole_pairs: 26.0,
            law: TorqueLaw::Linear,
        };
        [
            base,
            SyncTorque {
                law: TorqueLaw::Sinusoidal,
                ..base
            },
        ]
    }

    #[test]
    fn same_small_angle_behaviour() {
        let [lin, sin] = laws();
        // sin(pψ)/p = ψ(1 − (pψ)²/6 + …): the laws differ by the cubic term only
        for psi in [1e-4, -3e-4] {
            let rel = (lin.synchronising(psi) - sin.synchronising(psi)) / lin.synchronising(psi);
            let cubic = (26.0 * psi).powi(2) / 6.0;
            assert!((rel - cubic).abs() < 0.01 * cubic, "{rel} vs {cubic}");
        }
        assert_eq!(lin.stiffness(0.0), sin.stiffness(0.0));
        // tangent stiffness by differences
        let psi = 0.01;
        let d = (sin.synchronising(psi + 1e-7) - sin.synchronising(psi - 1e-7)) / 2e-7;
        assert!((d - sin.stiffness(psi)).abs() < 1e-6 * d);
    }

    #[test]
    fn operating_point_and_pull_out() {
        let [lin, sin] = laws();
        let t = 8.3e6;
        for law in [lin, sin] {
            let psi = law.lead_for_torque(t).unwrap();
            assert!((law.synchronising(psi) - t).abs() < 1e-6 * t);
        }
        assert!(sin.lead_for_torque(2.0 * sin.pull_out()).is_err());
        assert!(lin.lead_for_torque(1e20).is_ok());
    }
}
