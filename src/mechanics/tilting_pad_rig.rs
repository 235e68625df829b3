//! The vertical test rig of Paper A: a rigid rotor on two tilting-pad guide bearings whose
//! housings sit on brackets ([PaperA, §2.1, eqs. 14–16]; `docs/models.md#paper-a-rig`).
//!
//! # Degrees of freedom
//! q = (x, y, θx, θy, x_u, y_u, x_l, y_l): the rotor's centre of mass (at the disc, which is
//! equidistant from the bearings) and its small tilts (dx/dz = θy, dy/dz = −θx, z up), and the
//! displacements of the upper and lower bearing housings. Eight DOFs, as Paper A eq. (16)
//! lists (its text says six: the two tilts are not excited by the centred unbalance of a
//! symmetric rotor, but they are kept).
//!
//! # Equations
//! M = diag(m, m, J_d, J_d, m_h, m_h, m_h, m_h), gyroscopic ωG (G[θx,θy] = J_p = −G[θy,θx]),
//! bracket springs k_br on the housing DOFs. The journals sit at z = ±a (a = span/2):
//! e_u = (x + a θy − x_u, y − a θx − y_u), e_l = (x − a θy − x_l, y + a θx − y_l), i.e.
//! e = B q. The film force F(e, ė) of each bearing acts on the journal and, reversed, on the
//! housing: generalised force Bᵀ F (virtual work), tangent Bᵀ (∂F/∂e) B and Bᵀ (∂F/∂ė) B.
//! Unbalance ([PaperA, eq. 14]): m_u r Ω² (cos Θ, sin Θ) at the disc.
//!
//! The housings are massless in Paper A. A small housing mass m_h (a documented assumption)
//! keeps the equations an ODE for the integrator; the bracket mode √(k_br/m_h) is two orders
//! above the eighth running-speed harmonic, and the results do not depend on m_h (tested).

use crate::params::{ParamError, ParamValues};
use nalgebra::{DMatrix, SMatrix};

/// Parameters of the rig (defaults: Paper A with the preset's assumptions).
pub mod spec {
    use crate::params::ParamSpec;
    pub const MASS: ParamSpec = ParamSpec::real(
        "rig.rotor_mass",
        "kg",
        1e-3,
        1e6,
        12.0,
        "Rotor mass m of the Paper A rig (shaft and disc).",
    );
    pub const JD: ParamSpec = ParamSpec::real(
        "rig.J_d",
        "kg.m2",
        1e-9,
        1e6,
        0.1685,
        "Diametral moment of inertia of the rig rotor about its centre of mass.",
    );
    pub const JP: ParamSpec = ParamSpec::real(
        "rig.J_p",
        "kg.m2",
        0.0,
        1e6,
        0.01772,
        "Polar moment of inertia of the rig rotor.",
    );
    pub const SPAN: ParamSpec = ParamSpec::real(
        "rig.bearing_span",
        "m",
        1e-3,
        100.0,
        0.45,
        "Distance between the upper and lower guide bearings (disc midway).",
    );
    pub const BRACKET_K: ParamSpec = ParamSpec::real(
        "rig.bracket_stiffness",
        "N/m",
        1e3,
        1e13,
        500e6,
        "Bracket stiffness of each bearing housing, x and y (Paper A: 500 MN/m).",
    );
    pub const HOUSING_MASS: ParamSpec = ParamSpec::real(
        "rig.housing_mass",
        "kg",
        1e-4,
        1e5,
        0.5,
        "Mass of each bearing housing on its bracket (Paper A: massless; assumption).",
    );
    pub const SPEED: ParamSpec = ParamSpec::real(
        "rig.speed",
        "rad/s",
        0.0,
        5000.0,
        157.07963267948966,
        "Rig rotor speed (Paper A: 1500, 1750, 2000 rpm); the input f_grid is not used by the rig.",
    );
    pub const STEPS_PER_REV: ParamSpec = ParamSpec::integer(
        "rig.steps_per_revolution",
        16,
        100000,
        480,
        "Sub-steps are no longer than one revolution over this (resolves the N-pad harmonics).",
    );
    pub const UNB_MASS: ParamSpec = ParamSpec::real(
        "unbalance.mass",
        "kg",
        0.0,
        1e8,
        0.08,
        "Unbalance mass m_u (force m_u*r*omega^2; the mass is counted in the rotor mass).",
    );
    pub const UNB_RADIUS: ParamSpec = ParamSpec::real(
        "unbalance.radius",
        "m",
        0.0,
        50.0,
        0.070,
        "Radius r of the unbalance mass.",
    );
    pub const UNB_ANGLE: ParamSpec = ParamSpec::real(
        "unbalance.angle",
        "rad",
        -7.0,
        7.0,
        0.0,
        "Angular position of the unbalance on the rotor at rotor angle 0.",
    );
    pub const ALL: &[ParamSpec] = &[
        MASS,
        JD,
        JP,
        SPAN,
        BRACKET_K,
        HOUSING_MASS,
        SPEED,
        STEPS_PER_REV,
        UNB_MASS,
        UNB_RADIUS,
        UNB_ANGLE,
    ];
}

/// Mechanical data of the rig.
#[derive(Clone, Debug, PartialEq)]
pub struct RigParams {
    pub mass: f64,
    pub j_d: f64,
    pub j_p: f64,
    pub span: f64,
    pub bracket_k: f64,
    pub housing_mass: f64,
    pub speed: f64,
    pub steps_per_rev: usize,
    pub unbalance_mass: f64,
    pub unbalance_radius: f64,
    pub unbalance_angle: f64,
}

/// Number of DOFs.
pub const NDOF: usize = 8;

impl RigParams {
    pub fn from_values(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        Ok(RigParams {
            mass: v.get(&MASS)?,
            j_d: v.get(&JD)?,
            j_p: v.get(&JP)?,
            span: v.get(&SPAN)?,
            bracket_k: v.get(&BRACKET_K)?,
            housing_mass: v.get(&HOUSING_MASS)?,
            speed: v.get(&SPEED)?,
            steps_per_rev: v.get_int(&STEPS_PER_REV)? as usize,
            unbalance_mass: v.get(&UNB_MASS)?,
            unbalance_radius: v.get(&UNB_RADIUS)?,
            unbalance_angle: v.get(&UNB_ANGLE)?,
        })
    }

    pub fn mass_matrix(&self) -> DMatrix<f64> {
        let mh = self.housing_mass;
        DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
            self.mass, self.mass, self.j_d, self.j_d, mh, mh, mh, mh,
        ]))
    }

    /// Gyroscopic matrix per unit speed.
    pub fn gyroscopic(&self) -> DMatrix<f64> {
        let mut g = DMatrix::zeros(NDOF, NDOF);
        g[(2, 3)] = self.j_p;
        g[(3, 2)] = -self.j_p;
        g
    }

    pub fn bracket_stiffness(&self) -> DMatrix<f64> {
        let mut k = DMatrix::zeros(NDOF, NDOF);
        for i in 4..8 {
            k[(i, i)] = self.bracket_k;
        }
        k
    }

    /// The arm ρ of each journal, upper and lower (ρ = ±span/2): the journal's displacement
    /// relative to its housing is e = (x + ρ θy − x_h, y − ρ θx − y_h), the housing's DOFs
    /// 4, 5 (upper) and 6, 7 (lower) ([`RigParams::journal_maps`]).
    pub fn journal_arms(&self) -> [f64; 2] {
        let a = self.span / 2.0;
        [a, -a]
    }

    /// Journal-minus-housing displacement maps e = B q of the upper and lower bearing
    /// ([`RigParams::journal_arms`]).
    pub fn journal_maps(&self) -> [SMatrix<f64, 2, NDOF>; 2] {
        let arms = self.journal_arms();
        std::array::from_fn(|i| {
            let mut b = SMatrix::<f64, 2, NDOF>::zeros();
            b[(0, 0)] = 1.0;
            b[(0, 3)] = arms[i];
            b[(0, 4 + 2 * i)] = -1.0;
            b[(1, 1)] = 1.0;
            b[(1, 2)] = -arms[i];
            b[(1, 5 + 2 * i)] = -1.0;
            b
        })
    }

    /// Unbalance force m_u r Ω² at rotor angle Θ ([PaperA, eq. 14]).
    pub fn unbalance(&self, theta: f64) -> nalgebra::DVector<f64> {
        let f = self.unbalance_mass * self.unbalance_radius * self.speed * self.speed;
        let a = theta + self.unbalance_angle;
        let mut v = nalgebra::DVector::zeros(NDOF);
        v[0] = f * a.cos();
        v[1] = f * a.sin();
        v
    }
}
