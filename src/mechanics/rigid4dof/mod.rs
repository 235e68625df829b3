//! Rigid generator rotor on a massless flexible shaft: 4 degrees of freedom.
//!
//! Source: [G2, eqs. 2.1–2.25], re-derived here (summary in `docs/models.md`); the sign
//! the thesis prints for the shaft term of a₂ is a slip, corrected below.
//!
//! # Coordinates
//! Right-handed frame, z along the shaft **upward**, origin at the lower guide bearing b;
//! the upper bearing a is at z = L, the rotor (disc) at z = βL, i.e. at αL below bearing a
//! (α = `shaft.alpha`, β = 1 − α). q = (x, y, θx, θy): rotor-centre displacement and small
//! rotations about x and y. A rotation θy tilts the axis so that dx/dz = θy, a rotation θx so
//! that dy/dz = −θx. The rotor spins at ω > 0 about +z.
//!
//! # Stiffness (flexibility method)
//! In the x–z plane, a force P and a moment M (conjugate to the slope dx/dz) at the rotor
//! give [x; θy] = A [P; M]. With the rotor at ζL from the origin bearing (ζ = β, stiffness
//! k_b there, k_a at the far end), Euler–Bernoulli beam theory plus the rigid-body motion on
//! the two bearing springs gives
//!
//! a₁ = L³ζ²(1−ζ)²/(3EI) + ζ²/k_a + (1−ζ)²/k_b
//! a₂ = L²ζ(1−ζ)(1−2ζ)/(3EI) + (ζ/k_a − (1−ζ)/k_b)/L
//! a₃ = L(1 − 3ζ(1−ζ))/(3EI) + (1/k_a + 1/k_b)/L²
//!
//! (the beam slope at a load point is P·a·b·(b−a)/(3EIL): the shaft and bearing parts of a₂
//! have opposite signs for an off-centre rotor; [G2, eq. 2.6] prints both with the same sign).
//! K_p = A⁻¹ = [k₁ k₂; k₂ k₃]. The y–z plane is the same with (y, −θx) for (x, θy):
//!
//! K = [k₁ 0 0 k₂; 0 k₁ −k₂ 0; 0 −k₂ k₃ 0; k₂ 0 0 k₃].
//!
//! # Damping
//! As [G2, eqs. 2.10–2.14]: the same construction with the bearing dampers only (EI → ∞ and
//! k → c). This is exact for a rigid shaft and an approximation otherwise (the dampers sit
//! behind the shaft flexibility); documented in `docs/models.md`.
//!
//! # Inertia and gyroscopic coupling
//! T = ½m(ẋ²+ẏ²) + ½J_d(θ̇x²+θ̇y²) + ½J_pω² + J_pω(…) gives, from the angular momentum
//! H ≈ (J_d θ̇x + J_p ω θy, J_d θ̇y − J_p ω θx, J_p ω): M_x = J_d θ̈x + J_p ω θ̇y,
//! M_y = J_d θ̈y − J_p ω θ̇x, i.e. a skew matrix ωG with G[θx,θy] = J_p, G[θy,θx] = −J_p
//! ([G2, eq. 2.2]). The pole ring (mass m_p, its centre at axial offset l from the disc) adds
//! ½m_p|ẋ + l θ̇y|² + ½m_p|ẏ − l θ̇x|², i.e. m_p to the mass, m_p l² to J_d **and** the
//! coupling terms ±m_p l between translation and tilt that [G2, eq. 2.16] drops (`docs/models.md#correction-g2-pole-ring`).
//!
//! # Magnetic stiffness ([G2, eqs. 2.19–2.25])
//! A radial pull k_m/h per unit height over the pole ring ξ ∈ [l − h/2, l + h/2] acting on the
//! local displacement (x + ξθy, y − ξθx) integrates to
//! F_x = k_m(x + l θy), M_y = k_m(l x + Γ θy), F_y = k_m(y − l θx), M_x = k_m(−l y + Γ θx),
//! Γ = [(h/2 + l)³ + (h/2 − l)³]/(3h); all scaled by excitation². It is a negative stiffness:
//! the equation of motion is M q̈ + (C + ωG) q̇ + (K − e²K_m) q = F.
//!
//! # Unbalance ([G2, eq. 2.15])
//! F = m_u r ω² (cos(Θ + φ_u), sin(Θ + φ_u), 0, 0), Θ the rotor angle.

pub mod magnetic;

use crate::params::{ParamError, ParamValues};
use nalgebra::{Matrix2, Matrix4, Vector4};

/// The rotor slot of the machine's 5-DOF state with the speed as a state (`sim::rigid`): the
/// lead ψ of the hub over the stator field after the lateral (x, y, θx, θy), its rate the slip
/// Ω − ω_s, its acceleration Ω̇.
pub const SLOT: usize = 4;

/// Parameter declarations of the rigid 4-DOF model (defaults: the Krangfors G2 machine [G2]).
pub mod spec {
    use crate::params::ParamSpec;
    pub const ROTOR_MASS: ParamSpec = ParamSpec::real(
        "rotor.mass",
        "kg",
        1.0,
        1e8,
        98165.0,
        "Rotor mass m_r without the pole ring (rigid 4-DOF model).",
    );
    pub const ROTOR_JD: ParamSpec = ParamSpec::real(
        "rotor.J_d",
        "kg.m2",
        1e-6,
        1e10,
        226380.0,
        "Diametral moment of inertia J_d of the rotor about its centre (rigid 4-DOF model).",
    );
    pub const ROTOR_JP: ParamSpec = ParamSpec::real(
        "rotor.J_p",
        "kg.m2",
        0.0,
        1e10,
        430000.0,
        "Polar moment of inertia J_p of the rotor (rigid 4-DOF model).",
    );
    pub const ROTOR_RADIUS: ParamSpec = ParamSpec::real(
        "rotor.radius",
        "m",
        0.01,
        50.0,
        2.7625,
        "Rotor (pole face) radius (rigid 4-DOF model).",
    );
    pub const POLE_RING_MASS: ParamSpec = ParamSpec::real(
        "pole.ring_mass",
        "kg",
        0.0,
        1e8,
        0.0,
        "Total mass m_p of the pole ring (rigid 4-DOF model).",
    );
    pub const POLE_OFFSET: ParamSpec = ParamSpec::real(
        "pole.offset",
        "m",
        -10.0,
        10.0,
        0.0,
        "Axial offset l of the pole-ring centre above the rotor centre (rigid 4-DOF model).",
    );
    pub const POLE_HEIGHT: ParamSpec = ParamSpec::real(
        "pole.height",
        "m",
        1e-3,
        20.0,
        1.18,
        "Axial height h of the poles (rigid 4-DOF model).",
    );
    pub const SHAFT_LENGTH: ParamSpec = ParamSpec::real(
        "shaft.length",
        "m",
        1e-3,
        100.0,
        4.7,
        "Shaft length L between the guide bearings (rigid 4-DOF model).",
    );
    pub const SHAFT_E: ParamSpec = ParamSpec::real(
        "shaft.E",
        "Pa",
        1e6,
        1e13,
        2.0e11,
        "Young's modulus E of the shaft (rigid 4-DOF model).",
    );
    pub const SHAFT_I: ParamSpec = ParamSpec::real(
        "shaft.I",
        "m4",
        1e-12,
        100.0,
        0.0045,
        "Area moment of inertia I of the shaft (rigid 4-DOF model).",
    );
    pub const SHAFT_ALPHA: ParamSpec = ParamSpec::real(
        "shaft.alpha",
        "1",
        0.01,
        0.99,
        0.32,
        "Rotor position: distance from the upper bearing a as a fraction of L (rigid 4-DOF model).",
    );
    pub const BEARING_KA: ParamSpec = ParamSpec::real(
        "bearing.k_a",
        "N/m",
        1e3,
        1e13,
        165e6,
        "Stiffness of the upper guide bearing a (rigid 4-DOF model).",
    );
    pub const BEARING_KB: ParamSpec = ParamSpec::real(
        "bearing.k_b",
        "N/m",
        1e3,
        1e13,
        165e6,
        "Stiffness of the lower guide bearing b (rigid 4-DOF model).",
    );
    pub const BEARING_CA: ParamSpec = ParamSpec::real(
        "bearing.c_a",
        "N.s/m",
        0.0,
        1e12,
        230e3,
        "Damping of the upper guide bearing a (rigid 4-DOF model).",
    );
    pub const BEARING_CB: ParamSpec = ParamSpec::real(
        "bearing.c_b",
        "N.s/m",
        0.0,
        1e12,
        230e3,
        "Damping of the lower guide bearing b (rigid 4-DOF model).",
    );
    pub const MAGNETIC_KM: ParamSpec = ParamSpec::real(
        "magnetic.k_m",
        "N/m",
        -1.0,
        1e12,
        -1.0,
        "Total magnetic (negative) stiffness k_m at excitation 1: -1 = derived from magnetic.flux_density (Behrend, default); >= 0 overrides the linear law (0 = none).",
    );

    pub const JOURNAL_MASS: ParamSpec = ParamSpec::real(
        "bearing.journal_mass",
        "kg",
        1e-6,
        1e8,
        100.0,
        "Shaft mass lumped at each journal when the bearings are tilting-pad (the 4-DOF shaft is massless; keeps the journal equations an ODE).",
    );
    /// Parameters added by the tilting-pad option (with `crate::bearing::spec::all_specs`).
    pub const TILTING_PAD: &[ParamSpec] = &[BEARING_MODEL, JOURNAL_MASS];

    pub use crate::specs::{
        BEARING_MODEL, MAG_C_TANGENTIAL, MAG_K_TANGENTIAL, POLE_COUNT, STATOR_RADIUS, TORQUE_LAW, UNBALANCE_ANGLE,
        UNBALANCE_MASS, UNBALANCE_RADIUS,
    };

    pub const ALL: &[ParamSpec] = &[
        ROTOR_MASS,
        ROTOR_JD,
        ROTOR_JP,
        ROTOR_RADIUS,
        POLE_COUNT,
        POLE_RING_MASS,
        POLE_OFFSET,
        POLE_HEIGHT,
        SHAFT_LENGTH,
        SHAFT_E,
        SHAFT_I,
        SHAFT_ALPHA,
        BEARING_KA,
        BEARING_KB,
        BEARING_CA,
        BEARING_CB,
        STATOR_RADIUS,
        MAGNETIC_KM,
        UNBALANCE_MASS,
        UNBALANCE_RADIUS,
        UNBALANCE_ANGLE,
        MAG_K_TANGENTIAL,
        MAG_C_TANGENTIAL,
        TORQUE_LAW,
    ];
}

/// Physical data of the rigid 4-DOF machine.
#[derive(Clone, Debug, PartialEq)]
pub struct Rigid4DofParams {
    pub rotor_mass: f64,
    pub j_d: f64,
    pub j_p: f64,
    pub rotor_radius: f64,
    pub pole_count: u32,
    pub pole_ring_mass: f64,
    pub pole_offset: f64,
    pub pole_height: f64,
    pub shaft_length: f64,
    pub shaft_e: f64,
    pub shaft_i: f64,
    pub alpha: f64,
    pub k_a: f64,
    pub k_b: f64,
    pub c_a: f64,
    pub c_b: f64,
    pub stator_radius: f64,
    pub k_m: f64,
    pub unbalance_mass: f64,
    pub unbalance_radius: f64,
    pub unbalance_angle: f64,
    /// Tangential (synchronising) magnetic stiffness per pole at the rotor radius [N/m].
    pub k_tangential: f64,
    /// Damper-winding coefficient per pole [N s/m].
    pub c_tangential: f64,
    pub torque_law: crate::mechanics::electromech::TorqueLaw,
}

impl Rigid4DofParams {
    pub fn from_values(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        let p = Rigid4DofParams {
            rotor_mass: v.get(&ROTOR_MASS)?,
            j_d: v.get(&ROTOR_JD)?,
            j_p: v.get(&ROTOR_JP)?,
            rotor_radius: v.get(&ROTOR_RADIUS)?,
            pole_count: v.get_int(&POLE_COUNT)? as u32,
            pole_ring_mass: v.get(&POLE_RING_MASS)?,
            pole_offset: v.get(&POLE_OFFSET)?,
            pole_height: v.get(&POLE_HEIGHT)?,
            shaft_length: v.get(&SHAFT_LENGTH)?,
            shaft_e: v.get(&SHAFT_E)?,
            shaft_i: v.get(&SHAFT_I)?,
            alpha: v.get(&SHAFT_ALPHA)?,
            k_a: v.get(&BEARING_KA)?,
            k_b: v.get(&BEARING_KB)?,
            c_a: v.get(&BEARING_CA)?,
            c_b: v.get(&BEARING_CB)?,
            stator_radius: v.get(&STATOR_RADIUS)?,
            k_m: v.get(&MAGNETIC_KM)?,
            unbalance_mass: v.get(&UNBALANCE_MASS)?,
            unbalance_radius: v.get(&UNBALANCE_RADIUS)?,
            unbalance_angle: v.get(&UNBALANCE_ANGLE)?,
            k_tangential: v.get(&MAG_K_TANGENTIAL)?,
            c_tangential: v.get(&MAG_C_TANGENTIAL)?,
            torque_law: crate::mechanics::electromech::TorqueLaw::from_code(v.get_int(&TORQUE_LAW)?)
                .ok_or_else(|| ParamError::Inconsistent("magnetic.torque_law must be 0 or 1".into()))?,
        };
        if p.stator_radius <= p.rotor_radius {
            return Err(ParamError::Inconsistent(format!(
                "stator.radius = {} m must exceed rotor.radius = {} m (no air gap)",
                p.stator_radius, p.rotor_radius
            )));
        }
        let mut p = p;
        p.k_m = magnetic::resolve_k_m(v, &p)?;
        if (p.c_a > 0.0 && p.c_b > 0.0) || (p.c_a == 0.0 && p.c_b == 0.0) {
            Ok(p)
        } else {
            Err(ParamError::Inconsistent(format!(
                "bearing.c_a = {} N s/m and bearing.c_b = {} N s/m must be both positive or both zero (the damping matrix is built from 1/c)",
                p.c_a, p.c_b
            )))
        }
    }

    /// Default values (Krangfors G2) as a value map.
    pub fn defaults() -> ParamValues {
        ParamValues::defaults(spec::ALL)
    }

    /// Total translating mass m = m_r + m_p.
    pub fn total_mass(&self) -> f64 {
        self.rotor_mass + self.pole_ring_mass
    }

    /// Nominal (centred) air gap δ₀ = R_s − R_r.
    pub fn air_gap(&self) -> f64 {
        self.stator_radius - self.rotor_radius
    }

    /// Synchronous torque of the machine at excitation e: the tangential force k_t per pole on
    /// the pole's tangential lead R ψ at the rotor radius R gives K_s = n e² k_t R², the damper
    /// D = n e² c_t R² ([`crate::mechanics::electromech`]; `docs/models.md`).
    pub fn sync_torque(&self, excitation: f64) -> crate::mechanics::electromech::SyncTorque {
        let scale = self.pole_count as f64 * excitation * excitation * self.rotor_radius * self.rotor_radius;
        crate::mechanics::electromech::SyncTorque {
            k_s: scale * self.k_tangential,
            damping: scale * self.c_tangential,
            pole_pairs: self.pole_count as f64 / 2.0,
            law: self.torque_law,
        }
    }

    /// Polar moment of inertia about the spin axis, J_p + m_u r² (the unbalance mass at its
    /// radius; it is counted in the rotor mass, not in J_p).
    pub fn polar_inertia(&self) -> f64 {
        self.j_p + self.unbalance_mass * self.unbalance_radius * self.unbalance_radius
    }

    /// Mechanical speed ω = 4π f / n of an n-pole machine on a grid of frequency f ([PaperB, eq. 32]).
    pub fn speed(&self, f_grid: f64) -> f64 {
        4.0 * std::f64::consts::PI * f_grid / self.pole_count as f64
    }

    /// Position of the rotor measured from the lower (origin) bearing b, as a fraction of L.
    fn zeta(&self) -> f64 {
        1.0 - self.alpha
    }

    /// Planar flexibility [a₁ a₂; a₂ a₃] of shaft + bearings with supports of compliance
    /// `ha` (far, upper bearing a) and `hb` (origin, lower bearing b); `beam` switches the
    /// Euler–Bernoulli shaft part on.
    fn planar_flexibility(&self, ha: f64, hb: f64, beam: bool) -> Matrix2<f64> {
        let l = self.shaft_length;
        let z = self.zeta();
        let ei3 = 3.0 * self.shaft_e * self.shaft_i;
        let (b1, b2, b3) = if beam {
            (
                l.powi(3) * z * z * (1.0 - z) * (1.0 - z) / ei3,
                l * l * z * (1.0 - z) * (1.0 - 2.0 * z) / ei3,
                l * (1.0 - 3.0 * z * (1.0 - z)) / ei3,
            )
        } else {
            (0.0, 0.0, 0.0)
        };
        let a1 = b1 + z * z * ha + (1.0 - z) * (1.0 - z) * hb;
        let a2 = b2 + (z * ha - (1.0 - z) * hb) / l;
        let a3 = b3 + (ha + hb) / (l * l);
        Matrix2::new(a1, a2, a2, a3)
    }

    /// Planar flexibility of the stiffness path (shaft + bearing springs).
    pub fn stiffness_flexibility(&self) -> Matrix2<f64> {
        self.planar_flexibility(1.0 / self.k_a, 1.0 / self.k_b, true)
    }

    /// Expand a planar 2×2 matrix [p11 p12; p12 p22] acting on (x, θy) to the 4-DOF pattern.
    fn expand(p: &Matrix2<f64>) -> Matrix4<f64> {
        let (k1, k2, k3) = (p[(0, 0)], p[(0, 1)], p[(1, 1)]);
        Matrix4::new(
            k1, 0.0, 0.0, k2, //
            0.0, k1, -k2, 0.0, //
            0.0, -k2, k3, 0.0, //
            k2, 0.0, 0.0, k3,
        )
    }

    /// Structural stiffness K of shaft and bearings.
    pub fn stiffness(&self) -> Matrix4<f64> {
        let kp = self
            .stiffness_flexibility()
            .try_inverse()
            .expect("flexibility of positive springs and shaft is positive definite");
        Self::expand(&kp)
    }

    /// Bearing damping C ([G2, eqs. 2.10–2.14]).
    pub fn damping(&self) -> Matrix4<f64> {
        if self.c_a == 0.0 {
            return Matrix4::zeros();
        }
        let a = self.planar_flexibility(1.0 / self.c_a, 1.0 / self.c_b, false);
        let cp = a
            .try_inverse()
            .expect("damping flexibility of positive dampers is invertible");
        Self::expand(&cp)
    }

    /// Mass matrix with the pole-ring offset terms.
    pub fn mass(&self) -> Matrix4<f64> {
        let m = self.total_mass();
        let mp = self.pole_ring_mass;
        let l = self.pole_offset;
        let j = self.j_d + mp * l * l;
        Matrix4::new(
            m,
            0.0,
            0.0,
            mp * l, //
            0.0,
            m,
            -mp * l,
            0.0, //
            0.0,
            -mp * l,
            j,
            0.0, //
            mp * l,
            0.0,
            0.0,
            j,
        )
    }

    /// Gyroscopic matrix G per unit speed (skew): the term is ω G q̇.
    pub fn gyroscopic(&self) -> Matrix4<f64> {
        let mut g = Matrix4::zeros();
        g[(2, 3)] = self.j_p;
        g[(3, 2)] = -self.j_p;
        g
    }

    /// Γ = [(h/2 + l)³ + (h/2 − l)³]/(3h) ([G2, eq. 2.25]).
    pub fn gamma(&self) -> f64 {
        let (h, l) = (self.pole_height, self.pole_offset);
        ((h / 2.0 + l).powi(3) + (h / 2.0 - l).powi(3)) / (3.0 * h)
    }

    /// Magnetic stiffness K_m at excitation 1 (enters as −e²K_m).
    pub fn magnetic_stiffness(&self) -> Matrix4<f64> {
        let (km, l, g) = (self.k_m, self.pole_offset, self.gamma());
        Matrix4::new(
            km,
            0.0,
            0.0,
            km * l, //
            0.0,
            km,
            -km * l,
            0.0, //
            0.0,
            -km * l,
            km * g,
            0.0, //
            km * l,
            0.0,
            0.0,
            km * g,
        )
    }

    /// Unbalance force at rotor angle `theta` and speed `omega`.
    pub fn unbalance_force(&self, theta: f64, omega: f64) -> Vector4<f64> {
        let f = self.unbalance_mass * self.unbalance_radius * omega * omega;
        let a = theta + self.unbalance_angle;
        Vector4::new(f * a.cos(), f * a.sin(), 0.0, 0.0)
    }

    /// Magnitude m_u r ω² of the unbalance force.
    pub fn unbalance_amplitude(&self, omega: f64) -> f64 {
        self.unbalance_mass * self.unbalance_radius * omega * omega
    }

    /// Largest radial displacement of the pole ring (its upper or lower edge) and the
    /// direction in which it points, for the state q; used for the air gap.
    pub fn pole_ring_excursion(&self, q: &Vector4<f64>) -> (f64, f64) {
        let mut best = (f64::NEG_INFINITY, 0.0);
        for xi in [
            self.pole_offset - self.pole_height / 2.0,
            self.pole_offset + self.pole_height / 2.0,
        ] {
            let dx = q[0] + xi * q[3];
            let dy = q[1] - xi * q[2];
            let r = dx.hypot(dy);
            if r > best.0 {
                best = (r, dy.atan2(dx));
            }
        }
        best
    }
}

impl Rigid4DofParams {
    /// Reactions of the upper (a) and lower (b) bearing on the shaft-rotor system, (x, y)
    /// each, for the generalised load `load` = K q + C q̇ that the rotor puts on the shaft.
    ///
    /// Statics of the massless shaft (z up, origin at b, rotor at ζL, ζ = 1 − α): in the x–z
    /// plane a force P and a moment M (conjugate to the slope θy) at the rotor are carried by
    /// R_a = (P ζ L + M)/L and R_b = P − R_a; the y–z plane is the same with (P_y, −M_x).
    /// The bearings push back with −R, so the two reactions sum to the total −(K q + C q̇)_xy.
    pub fn bearing_reactions(&self, load: &Vector4<f64>) -> ([f64; 2], [f64; 2]) {
        let l = self.shaft_length;
        let z = self.zeta();
        let split = |p: f64, m: f64| {
            let ra = (p * z * l + m) / l;
            (ra, p - ra)
        };
        let (ax, bx) = split(load[0], load[3]);
        let (ay, by) = split(load[1], -load[2]);
        ([-ax, -ay], [-bx, -by])
    }
}

/// The matrices of the equation of motion at one operating point.
#[derive(Clone, Debug, PartialEq)]
pub struct Rigid4DofMatrices {
    pub m: Matrix4<f64>,
    /// Bearing damping plus gyroscopic ωG.
    pub c: Matrix4<f64>,
    /// Structural minus magnetic stiffness K − e²K_m.
    pub k: Matrix4<f64>,
}

impl Rigid4DofParams {
    pub fn matrices(&self, omega: f64, excitation: f64) -> Rigid4DofMatrices {
        Rigid4DofMatrices {
            m: self.mass(),
            c: self.damping() + self.gyroscopic() * omega,
            k: self.stiffness() - self.magnetic_stiffness() * (excitation * excitation),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn krangfors() -> Rigid4DofParams {
        Rigid4DofParams::from_values(&Rigid4DofParams::defaults()).unwrap()
    }

    #[test]
    fn flexibility_matches_direct_beam_solution() {
        // Independent check of a1, a2, a3 with rigid bearings: a simply supported beam
        // with load P at a from the origin (b = L - a): deflection P a²b²/(3EIL),
        // slope P a b (b - a)/(3EIL), slope from a moment M (a² - ab + b²)/(3EIL).
        let mut p = krangfors();
        p.k_a = 1e30;
        p.k_b = 1e30;
        let a = p.stiffness_flexibility();
        let l = p.shaft_length;
        let ei = p.shaft_e * p.shaft_i;
        let da = (1.0 - p.alpha) * l; // from the lower bearing (origin)
        let db = l - da;
        let rel = |x: f64, y: f64| ((x - y) / y).abs();
        assert!(rel(a[(0, 0)], da * da * db * db / (3.0 * ei * l)) < 1e-12);
        assert!(rel(a[(0, 1)], da * db * (db - da) / (3.0 * ei * l)) < 1e-12);
        assert!(rel(a[(1, 1)], (da * da - da * db + db * db) / (3.0 * ei * l)) < 1e-12);
    }

    #[test]
    fn rigid_shaft_on_springs_by_statics() {
        // EI -> infinity: rotor displacement and tilt from the two support springs alone.
        let mut p = krangfors();
        p.shaft_e = 1e30;
        p.k_a = 2e8;
        p.k_b = 1e8;
        let k = p.stiffness();
        // Pure translation x of the whole shaft: springs give forces k_a x + k_b x,
        // moment about the rotor: k_a x (L - z_r) - k_b x z_r (z up, bearing a above).
        let l = p.shaft_length;
        let zr = (1.0 - p.alpha) * l;
        let fx = -(k * Vector4::new(1.0, 0.0, 0.0, 0.0));
        assert!(((-fx[0]) - (p.k_a + p.k_b)).abs() / (p.k_a + p.k_b) < 1e-9);
        // Moment about y of the spring forces -k x at z_i (relative to the rotor): M_y = z F_x.
        let my = (l - zr) * (-p.k_a) + (0.0 - zr) * (-p.k_b);
        assert!((fx[3] - my).abs() / my.abs() < 1e-9, "{} vs {}", fx[3], my);
    }

    #[test]
    fn matrices_symmetric_and_gyroscopic_skew() {
        let p = krangfors();
        let k = p.stiffness();
        assert!((k - k.transpose()).norm() < 1e-6 * k.norm());
        let g = p.gyroscopic();
        assert_eq!(g, -g.transpose());
        let km = p.magnetic_stiffness();
        assert_eq!(km, km.transpose());
        assert!(p.mass().cholesky().is_some());
    }

    #[test]
    fn bearing_reactions_by_the_lever_rule() {
        let p = krangfors();
        // a pure force at the rotor, αL below the upper bearing: R_a = P(1 − α), R_b = P α
        let (a, b) = p.bearing_reactions(&Vector4::new(1000.0, -500.0, 0.0, 0.0));
        assert!((a[0] + 1000.0 * (1.0 - p.alpha)).abs() < 1e-9 && (b[0] + 1000.0 * p.alpha).abs() < 1e-9);
        assert!((a[1] - 500.0 * (1.0 - p.alpha)).abs() < 1e-9 && (b[1] - 500.0 * p.alpha).abs() < 1e-9);
        // a pure moment M_y is a couple: ±M/L, upper bearing pushed in −x for M_y > 0
        let (a, b) = p.bearing_reactions(&Vector4::new(0.0, 0.0, 0.0, 470.0));
        assert!((a[0] + 100.0).abs() < 1e-9 && (b[0] - 100.0).abs() < 1e-9);
        // and the reactions of the actual spring forces (rigid shaft) are the spring forces
        let mut r = krangfors();
        r.shaft_e = 1e30;
        let q = Vector4::new(1e-4, 2e-4, 3e-5, -1e-5);
        let (a, b) = r.bearing_reactions(&(r.stiffness() * q));
        let l = r.shaft_length;
        let zr = (1.0 - r.alpha) * l;
        // bearing a at z = L - zr above the rotor: journal displacement x + (L - zr) θy, y - (L - zr) θx
        let (ua, ub) = (
            (q[0] + (l - zr) * q[3], q[1] - (l - zr) * q[2]),
            (q[0] - zr * q[3], q[1] + zr * q[2]),
        );
        assert!(
            (a[0] + r.k_a * ua.0).abs() < 1e-6 * r.k_a * ua.0.abs(),
            "{} vs {}",
            a[0],
            -r.k_a * ua.0
        );
        assert!((a[1] + r.k_a * ua.1).abs() < 1e-6 * r.k_a * ua.1.abs());
        assert!((b[0] + r.k_b * ub.0).abs() < 1e-6 * r.k_b * ub.0.abs());
        assert!((b[1] + r.k_b * ub.1).abs() < 1e-6 * r.k_b * ub.1.abs());
    }

    #[test]
    fn magnetic_gamma_integral() {
        let mut p = krangfors();
        p.pole_offset = 0.2;
        // Γ = (1/h) ∫ ξ² dξ over [l - h/2, l + h/2], numerically.
        let (h, l) = (p.pole_height, p.pole_offset);
        let n = 20000;
        let mut s = 0.0;
        for i in 0..n {
            let xi = l - h / 2.0 + (i as f64 + 0.5) * h / n as f64;
            s += xi * xi * h / n as f64;
        }
        assert!((p.gamma() - s / h).abs() < 1e-8);
    }
}
