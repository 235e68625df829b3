//! Loads of the flexible-rim model that are not magnetic (rotating frame).
//!
//! - Centrifugal load Ω² Σ m Lᵀp₀ ([PaperB, eqs. 14, B.4], derived in the module root): assembled with the
//!   inertia in [`super::assembly`].
//! - Unbalance ([PaperB, eq. 20]): m_u r Ω² along the unbalance direction, on the hub rows; constant on
//!   the rotating axes. Alternatively (`unbalance.on_pole`) the mass m_u is added to the pole
//!   nearest `unbalance.angle` and then enters inertia, Coriolis and centrifugal load exactly.
//! - The turbine torque T_hyd is an input of the speed equation ([`super::speed`]), not a load
//!   of the constant-speed model.
//! - Static eccentricity: the bearing centre is offset from the stator centre; the DOFs are
//!   measured from the bearing centre, so the offset only changes the air gaps
//!   ([`super::magnetic`]) — equivalent to the bearing preload K_B (x_s, y_s) of [PaperB, eq. 19]
//!   ([Lic, eq. 4.16]) applied to DOFs measured from the stator centre (`docs/models.md#reading-paperb-eccentricity`).

use super::{dof, RimParams};
use nalgebra::DVector;

/// Unbalance force (time-independent on the rotating axes) at speed Ω.
pub fn constant_loads(p: &RimParams, omega: f64) -> DVector<f64> {
    let mut f = DVector::zeros(3 + 3 * p.ring_nodes());
    if !p.unbalance_on_pole {
        let fu = p.unbalance_mass * p.unbalance_radius * omega * omega;
        f[dof::XI] += fu * p.unbalance_angle.cos();
        f[dof::ETA] += fu * p.unbalance_angle.sin();
    }
    f
}

/// Pole that carries the unbalance mass when `unbalance.on_pole` is set.
pub fn unbalance_pole(p: &RimParams) -> usize {
    let pitch = 2.0 * std::f64::consts::PI / p.pole_count as f64;
    ((p.unbalance_angle.rem_euclid(2.0 * std::f64::consts::PI) / pitch).round() as usize) % p.pole_count
}
