//! Flexible-rim generator ([PaperB]; `docs/models.md`): rigid hub on isotropic bearings, a rim of
//! curved Timoshenko beams carrying rigid poles, connection plates, linear magnetic forces.
//!
//! # Frame and degrees of freedom
//! Everything is written in the frame rotating at the nominal speed Ω = 4π f_grid / n: for
//! isotropic bearings every matrix is then constant ([PaperB] keeps the hub on fixed axes,
//! which leaves its matrices periodic in time through the node angles).
//! u = (ξ, η, φ_R, u₀, v₀, ψ₀, …, u_{N−1}, v_{N−1}, ψ_{N−1}):
//! - (ξ, η): hub centre, measured from the bearing centre (the static eccentricity
//!   `stator.eccentricity_*` is the bearing centre's offset from the stator centre), on the rotating axes (X, Y)
//!   (fixed-frame x + iy = (ξ + iη) e^{iΩt});
//! - φ_R: hub twist relative to the rotating frame;
//! - ring node i at angle θᵢ = 2πi/N on the rim centreline (N = n · `rim.elements_per_pole`;
//!   pole j sits on node j·e): u radial, v tangential, ψ section rotation, all **measured from
//!   the hub centre** in the node's polar basis (ê_r,i, ê_θ,i) — one frame for δr, which
//!   resolves the mixed plate term of [PaperB, eq. 16] (δr from the stator centre there, from the
//!   shaft centre in [PaperB, eq. 8]). Internal nodes (e > 1) are kept as
//!   DOFs (no condensation), so the structure stays a ring of 3×3 blocks bordered by the hub.
//!
//! # Inertia: one formula for every body (derived, not lumped)
//! A point mass m at rotating-frame position p = p₀ + L u (L linear in u, exact to first order)
//! has T = ½m|L u̇ + Ω S p|², S = [0 −1; 1 0]; Lagrange's equations give
//!
//! m LᵀL ü + 2Ω m LᵀSL u̇ − Ω² m LᵀL u = Ω² m Lᵀp₀ + Q,
//!
//! i.e. mass M_t = m LᵀL, Coriolis C_cor = 2Ω m LᵀSL (skew), centrifugal softening −Ω²M_t and
//! centrifugal load Ω² m Lᵀp₀ — the same matrices as [PaperB, eqs. 10–14, A.5] (with A.5's sign
//! of the δα term of the x row; [PaperB, eq. B.2] prints the opposite), now constant. A body rotating with angle Ωt + ψ adds
//! J ψ̈ only (½J(Ω + ψ̇)²). Bodies:
//! - hub: p = (ξ, η), mass m_R; twist inertia J_R on φ_R;
//! - rim: p = (ξ, η) + (R + u(φ)) ê_r + v(φ) ê_θ with the element shape functions
//!   ([`curved_beam`]); consistent translational mass, rotary inertia ρI on ψ;
//! - pole j: its centre at d_p outward from the rim centreline, rigidly attached to the rim
//!   section: p = (ξ, η) + (R + d_p + u_j) ê_r + (v_j + d_p ψ_j) ê_θ — the true position,
//!   which gives the coupling m_p d_p between v_j and ψ_j that the lumping of
//!   [PaperB, App. B] drops, and m_p d_p² on ψ_j; plus J_p on ψ_j.
//!
//! # Stiffness
//! Rim elements (extension, shear, bending), plates ([`plates`]), bearings, magnetic
//! stiffness ([`magnetic`]) and, with `rim.geometric_stiffening`, the second-order terms of
//! the steady state ([`assembly`]): hoop tension N₀ of the rim acting on the centreline
//! rotation, the centrifugal pendulum m_p Ω²(R+d_p)d_p of each offset pole, and the central
//! magnetic pull. With them a rigid rotation of the spinning rotor stores no energy (tested);
//! without them the linear kinematics leave a spurious softening −Ω²Σm r² on the twist mode.

pub mod assembly;
pub mod continuum;
pub mod curved_beam;
pub mod loads;
pub mod magnetic;
pub mod maxwell;
pub mod plates;
pub mod pole;
pub mod reduction;
pub mod shapes;
pub mod speed;

use crate::magnetics::shapes::{ShapeCase, ShapeSet};
use crate::params::{ParamError, ParamValues};

pub use assembly::{RimError, RimMatrices, RimModel};
pub use shapes::RimShapes;

/// Parameter declarations of the flexible-rim model (defaults: Paper B Table 1; values not
/// in the table default to the preset's documented assumptions).
pub mod spec {
    pub use super::reduction::DEFAULT_MODES;
    use crate::params::{EnumLabels, ParamSpec};
    pub use crate::specs::{
        BEARING_MODEL, MAG_C_TANGENTIAL, MAG_K_TANGENTIAL, POLE_COUNT, STATOR_RADIUS, TORQUE_LAW, UNBALANCE_ANGLE,
        UNBALANCE_MASS, UNBALANCE_RADIUS,
    };
    pub const RIM_RADIUS: ParamSpec = ParamSpec::real(
        "rim.radius",
        "m",
        0.1,
        50.0,
        4.04,
        "Mean (centreline) radius R of the rim (flexible-rim model).",
    );
    pub const RIM_DEPTH: ParamSpec = ParamSpec::real(
        "rim.depth",
        "m",
        1e-3,
        10.0,
        0.58,
        "Radial depth b of the rectangular rim section (flexible-rim model).",
    );
    pub const RIM_HEIGHT: ParamSpec = ParamSpec::real(
        "rim.height",
        "m",
        1e-3,
        20.0,
        1.6,
        "Axial height a of the rectangular rim section (flexible-rim model).",
    );
    pub const RIM_DENSITY: ParamSpec = ParamSpec::real(
        "rim.density",
        "kg/m3",
        1.0,
        1e5,
        7900.0,
        "Density of the rim (flexible-rim model).",
    );
    pub const RIM_E: ParamSpec = ParamSpec::real(
        "rim.E",
        "Pa",
        1e6,
        1e13,
        210e9,
        "Young's modulus of the rim (flexible-rim model).",
    );
    pub const RIM_POISSON: ParamSpec = ParamSpec::real(
        "rim.poisson",
        "1",
        0.0,
        0.499,
        0.3,
        "Poisson's ratio of the rim; G = E/(2(1+nu)) (flexible-rim model).",
    );
    pub const RIM_SHEAR_COEFF: ParamSpec = ParamSpec::real(
        "rim.shear_coefficient",
        "1",
        0.01,
        10.0,
        5.0 / 6.0,
        "Timoshenko shear coefficient k_s of the rim section (5/6: rectangle; Cowper: 10(1+nu)/(12+11nu)).",
    );
    pub const RIM_ELEMENTS_PER_POLE: ParamSpec = ParamSpec::integer(
        "rim.elements_per_pole",
        0,
        16,
        0,
        "Curved-beam elements per pole pitch (internal nodes kept as DOFs); 0: automatic, the fewest giving the ring at least 52 elements (rim::RING_MIN_ELEMENTS).",
    );
    pub const RIM_GEOMETRIC: ParamSpec = ParamSpec::boolean("rim.geometric_stiffening", true, "Second-order terms of the steady spinning state: rim hoop-tension stiffness, centrifugal pendulum of the offset poles, central magnetic pull.");
    pub const RIM_PAPER_K_EXTRA: ParamSpec = ParamSpec::boolean(
        "rim.paper_k_extra",
        false,
        "Paper-compatibility: add Paper B's K_extra ([PaperB, eq. 7]) to every rim element (double-counts u/R; off by default).",
    );
    pub const RIM_STRUCT_DAMPING: ParamSpec = ParamSpec::real(
        "rim.structural_damping",
        "s",
        0.0,
        1.0,
        0.0,
        "Stiffness-proportional structural damping coefficient beta: C_s = beta (K_rim + K_plates).",
    );
    pub const HUB_MASS: ParamSpec = ParamSpec::real(
        "hub.mass",
        "kg",
        1.0,
        1e9,
        154900.0,
        "Mass m_R of the hub (shaft and spider) (flexible-rim model).",
    );
    pub const HUB_J: ParamSpec = ParamSpec::real(
        "hub.J",
        "kg.m2",
        0.0,
        1e12,
        1.0892e6,
        "Polar moment of inertia J_R of the hub (flexible-rim model).",
    );
    pub const POLE_MASS: ParamSpec = ParamSpec::real(
        "pole.mass",
        "kg",
        0.0,
        1e7,
        1600.0,
        "Mass m_p of one pole (flexible-rim model).",
    );
    pub const POLE_RADIAL_OFFSET: ParamSpec = ParamSpec::real(
        "pole.radial_offset",
        "m",
        0.0,
        10.0,
        0.431,
        "Radial distance d_p from the rim centreline to the pole's centre of mass (flexible-rim model).",
    );
    pub const POLE_FACE_RADIUS: ParamSpec = ParamSpec::real(
        "pole.face_radius",
        "m",
        0.1,
        50.0,
        4.611,
        "Radius R_p of the pole face (flexible-rim model); nominal air gap = stator.radius - pole.face_radius.",
    );
    pub const POLE_J: ParamSpec = ParamSpec::real(
        "pole.J",
        "kg.m2",
        0.0,
        1e8,
        49.3,
        "Moment of inertia J_p of one pole about its centre (axial axis) (flexible-rim model).",
    );
    pub const PLATES_COUNT: ParamSpec = ParamSpec::integer(
        "plates.count",
        0,
        200,
        13,
        "Number of rim-to-spider connection plates, evenly spaced on pole nodes starting at pole 1.",
    );
    pub const PLATES_K_RADIAL: ParamSpec = ParamSpec::real(
        "plates.k_radial",
        "N/m",
        0.0,
        1e14,
        7.05e7,
        "Radial stiffness k_delta of one connection plate.",
    );
    pub const PLATES_K_TANGENTIAL: ParamSpec = ParamSpec::real(
        "plates.k_tangential",
        "N/m",
        0.0,
        1e14,
        2.82e10,
        "Tangential stiffness k_t of one connection plate.",
    );
    pub const BEARING_K: ParamSpec = ParamSpec::real(
        "bearing.k",
        "N/m",
        0.0,
        1e14,
        3.16e9,
        "Isotropic stiffness of the (lumped) guide bearing (flexible-rim model).",
    );
    pub const BEARING_C: ParamSpec = ParamSpec::real(
        "bearing.c",
        "N.s/m",
        0.0,
        1e13,
        4.12e8,
        "Isotropic damping of the (lumped) guide bearing (flexible-rim model).",
    );
    pub const MAG_K_RADIAL: ParamSpec = ParamSpec::real("magnetic.k_radial", "N/m", -1e12, 1e12, -1.67e7, "Radial magnetic stiffness k_m_delta per pole at excitation 1: F_r = k*gap + preload (negative: the pull grows as the gap closes).");
    pub const MAG_PRELOAD: ParamSpec = ParamSpec::real(
        "magnetic.preload",
        "N",
        -1e9,
        1e9,
        6.27e5,
        "Preload factor F_pre per pole at excitation 1 (radial force at zero gap of the linear law).",
    );
    pub const STATOR_ECC_X: ParamSpec = ParamSpec::real(
        "stator.eccentricity_x",
        "m",
        -0.1,
        0.1,
        0.0,
        "Static eccentricity: bearing (rotor) centre offset from the stator centre, x (flexible-rim model).",
    );
    pub const STATOR_ECC_Y: ParamSpec = ParamSpec::real(
        "stator.eccentricity_y",
        "m",
        -0.1,
        0.1,
        0.0,
        "Static eccentricity: bearing (rotor) centre offset from the stator centre, y (flexible-rim model).",
    );
    pub const UNBALANCE_ON_POLE: ParamSpec = ParamSpec::boolean("unbalance.on_pole", false, "Flexible-rim model: add the unbalance mass to the pole nearest unbalance.angle (at the pole centre) instead of applying the force m_u r omega^2 on the hub.");
    pub const PROBE_POLE: ParamSpec = ParamSpec::integer(
        "probe_pole",
        1,
        200,
        1,
        "Pole (1-based) whose displacements are output as pole.dr and pole.dalpha.",
    );

    /// Labels of `rim.reduction`.
    pub const REDUCTIONS: EnumLabels = EnumLabels {
        type_name: "RimReduction",
        labels: &["none", "modal"],
        descriptions: &[
            "The full ring of curved-beam elements (3 DOFs per node).",
            "The ring on rim.modes fixed-interface modes plus static corrections; hub, rotor and electrical states physical.",
        ],
    };
    pub const REDUCTION: ParamSpec = ParamSpec::enumeration(
        "rim.reduction",
        &REDUCTIONS,
        0,
        "Flexible rim: 0 = none (every ring DOF), 1 = modal (the ring on rim.modes fixed-interface modes with static correction, the hub translations, rotor lead and electrical states physical; the state holds the reduced coordinates, every pole law is evaluated on the pole displacements reconstructed from them and projected back; docs/models.md#rim-reduction).",
    );
    pub const MODES: ParamSpec = ParamSpec::integer(
        "rim.modes",
        1,
        1200,
        DEFAULT_MODES as i32,
        "Fixed-interface ring modes kept with rim.reduction = modal (the lowest at the reference speed; the static corrections come on top).",
    );

    pub use crate::magnetics::spec::{MODEL as MAG_MODEL, SATURATION as MAG_SATURATION, SHAPE_SCALE};

    pub const ALL: &[ParamSpec] = &[
        RIM_RADIUS,
        RIM_DEPTH,
        RIM_HEIGHT,
        RIM_DENSITY,
        RIM_E,
        RIM_POISSON,
        RIM_SHEAR_COEFF,
        RIM_ELEMENTS_PER_POLE,
        RIM_GEOMETRIC,
        RIM_PAPER_K_EXTRA,
        RIM_STRUCT_DAMPING,
        HUB_MASS,
        HUB_J,
        POLE_COUNT,
        POLE_MASS,
        POLE_RADIAL_OFFSET,
        POLE_FACE_RADIUS,
        POLE_J,
        PLATES_COUNT,
        PLATES_K_RADIAL,
        PLATES_K_TANGENTIAL,
        BEARING_K,
        BEARING_C,
        STATOR_RADIUS,
        STATOR_ECC_X,
        STATOR_ECC_Y,
        MAG_K_RADIAL,
        MAG_K_TANGENTIAL,
        MAG_C_TANGENTIAL,
        MAG_PRELOAD,
        UNBALANCE_MASS,
        UNBALANCE_RADIUS,
        UNBALANCE_ANGLE,
        UNBALANCE_ON_POLE,
        TORQUE_LAW,
        PROBE_POLE,
        SHAPE_SCALE,
        MAG_MODEL,
        MAG_SATURATION,
        BEARING_MODEL,
        REDUCTION,
        MODES,
    ];
}

/// Fewest ring elements of the automatic mesh (`rim.elements_per_pole = 0`).
///
/// Why 52: the consistent-mass curved Timoshenko elements converge from above, and the error
/// of a ring mode of wave number n falls with the elements per wavelength N/n. Measured on
/// the free ring of the prototype section (0.58 m deep) and of a 1.0 m deep rim
/// (`tests/physics_rim.rs`, `mesh_follows_the_pole_count`): 52 elements keep the modes
/// n = 2…6 and the extensional mode of the prototype's section within 0.31 % of the
/// continuum Timoshenko ring ([`continuum`]) for any pole count, where one element per pole
/// on 26 poles was 1.3 % off at n = 6; a 1.0 m deep section (shear and rotary inertia
/// matter more) is 0.63 % off at n = 6 with 52 elements and 0.16 % with 104: set
/// `rim.elements_per_pole` for deep rims or high wave numbers. 52 keeps the default
/// 52-pole machine at one element per pole (Paper B's mesh, its tables reproduced).
pub const RING_MIN_ELEMENTS: usize = 52;

/// Elements per pole: `requested`, or with 0 the fewest e ≥ 1 with n·e ≥ [`RING_MIN_ELEMENTS`].
pub fn elements_per_pole(requested: usize, poles: usize) -> usize {
    if requested > 0 {
        requested
    } else {
        RING_MIN_ELEMENTS.div_ceil(poles.max(1)).max(1)
    }
}

/// Physical data of the flexible-rim machine.
#[derive(Clone, Debug, PartialEq)]
pub struct RimParams {
    pub rim_radius: f64,
    pub rim_depth: f64,
    pub rim_height: f64,
    pub rim_density: f64,
    pub rim_e: f64,
    pub rim_poisson: f64,
    pub shear_coefficient: f64,
    pub elements_per_pole: usize,
    pub geometric_stiffening: bool,
    pub paper_k_extra: bool,
    pub structural_damping: f64,
    pub hub_mass: f64,
    pub hub_j: f64,
    pub pole_count: usize,
    pub pole_mass: f64,
    pub pole_offset: f64,
    pub pole_face_radius: f64,
    pub pole_j: f64,
    pub plates_count: usize,
    pub plates_k_radial: f64,
    pub plates_k_tangential: f64,
    pub bearing_k: f64,
    pub bearing_c: f64,
    pub stator_radius: f64,
    /// Static eccentricity (x_s, y_s) of the bearing centre from the stator centre.
    pub eccentricity: [f64; 2],
    /// Rotor and stator shape deviations (edge mean) from the machine's `[shapes]`, set by
    /// [`RimParams::with_shapes`]; round by default.
    pub shapes: RimShapes,
    /// Factor `shape.scale` applied by [`RimParams::with_shapes`].
    pub shape_scale: f64,
    pub mag_k_radial: f64,
    pub mag_k_tangential: f64,
    pub mag_c_tangential: f64,
    pub mag_preload: f64,
    /// The Maxwell-stress law (`magnetic.model = 1`), its B₀ derived from k_mδ; `None`: linear.
    pub maxwell: Option<maxwell::RimMaxwell>,
    /// Tilting-pad bearings (`bearing.model = 1`): the hub is the journal of the
    /// `bearing.upper.*` and `bearing.lower.*` bearings (`sim::rim_nonlinear`).
    pub tilting_pad: bool,
    pub unbalance_mass: f64,
    pub unbalance_radius: f64,
    pub unbalance_angle: f64,
    pub unbalance_on_pole: bool,
    /// Torque-angle characteristic of the tangential magnetic force.
    pub torque_law: crate::mechanics::electromech::TorqueLaw,
    /// Probe pole, 0-based.
    pub probe_pole: usize,
}

impl RimParams {
    pub fn from_values(v: &ParamValues) -> Result<Self, ParamError> {
        use spec::*;
        let p = RimParams {
            rim_radius: v.get(&RIM_RADIUS)?,
            rim_depth: v.get(&RIM_DEPTH)?,
            rim_height: v.get(&RIM_HEIGHT)?,
            rim_density: v.get(&RIM_DENSITY)?,
            rim_e: v.get(&RIM_E)?,
            rim_poisson: v.get(&RIM_POISSON)?,
            shear_coefficient: v.get(&RIM_SHEAR_COEFF)?,
            elements_per_pole: elements_per_pole(
                v.get_int(&RIM_ELEMENTS_PER_POLE)? as usize,
                v.get_int(&POLE_COUNT)? as usize,
            ),
            geometric_stiffening: v.get_bool(&RIM_GEOMETRIC)?,
            paper_k_extra: v.get_bool(&RIM_PAPER_K_EXTRA)?,
            structural_damping: v.get(&RIM_STRUCT_DAMPING)?,
            hub_mass: v.get(&HUB_MASS)?,
            hub_j: v.get(&HUB_J)?,
            pole_count: v.get_int(&POLE_COUNT)? as usize,
            pole_mass: v.get(&POLE_MASS)?,
            pole_offset: v.get(&POLE_RADIAL_OFFSET)?,
            pole_face_radius: v.get(&POLE_FACE_RADIUS)?,
            pole_j: v.get(&POLE_J)?,
            plates_count: v.get_int(&PLATES_COUNT)? as usize,
            plates_k_radial: v.get(&PLATES_K_RADIAL)?,
            plates_k_tangential: v.get(&PLATES_K_TANGENTIAL)?,
            bearing_k: v.get(&BEARING_K)?,
            bearing_c: v.get(&BEARING_C)?,
            stator_radius: v.get(&STATOR_RADIUS)?,
            eccentricity: [v.get(&STATOR_ECC_X)?, v.get(&STATOR_ECC_Y)?],
            shapes: RimShapes::default(),
            shape_scale: v.get(&SHAPE_SCALE)?,
            mag_k_radial: v.get(&MAG_K_RADIAL)?,
            mag_k_tangential: v.get(&MAG_K_TANGENTIAL)?,
            mag_c_tangential: v.get(&MAG_C_TANGENTIAL)?,
            mag_preload: v.get(&MAG_PRELOAD)?,
            maxwell: None,
            tilting_pad: v.get_int(&BEARING_MODEL)? == 1,
            unbalance_mass: v.get(&UNBALANCE_MASS)?,
            unbalance_radius: v.get(&UNBALANCE_RADIUS)?,
            unbalance_angle: v.get(&UNBALANCE_ANGLE)?,
            unbalance_on_pole: v.get_bool(&UNBALANCE_ON_POLE)?,
            torque_law: crate::mechanics::electromech::TorqueLaw::from_code(v.get_int(&TORQUE_LAW)?)
                .ok_or_else(|| ParamError::Inconsistent("magnetic.torque_law must be 0 or 1".into()))?,
            probe_pole: v.get_int(&PROBE_POLE)? as usize - 1,
        };
        let bad = |m: String| Err(ParamError::Inconsistent(m));
        if p.pole_count < 4 {
            return bad(format!(
                "pole.count = {} must be at least 4 for the flexible-rim model",
                p.pole_count
            ));
        }
        if p.plates_count > p.pole_count {
            return bad(format!(
                "plates.count = {} exceeds pole.count = {}",
                p.plates_count, p.pole_count
            ));
        }
        if p.probe_pole >= p.pole_count {
            return bad(format!(
                "probe_pole = {} exceeds pole.count = {}",
                p.probe_pole + 1,
                p.pole_count
            ));
        }
        if p.rim_depth >= p.rim_radius {
            return bad(format!(
                "rim.depth = {} m must be smaller than rim.radius = {} m",
                p.rim_depth, p.rim_radius
            ));
        }
        let outer = p.rim_radius + 0.5 * p.rim_depth;
        if p.pole_face_radius <= outer {
            return bad(format!(
                "pole.face_radius = {} m must exceed the rim's outer radius rim.radius + rim.depth/2 = {} + {}/2 = {outer} m (the poles sit on the rim)",
                p.pole_face_radius, p.rim_radius, p.rim_depth
            ));
        }
        if p.stator_radius <= p.pole_face_radius {
            return bad(format!(
                "stator.radius = {} m must exceed pole.face_radius = {} m (no air gap)",
                p.stator_radius, p.pole_face_radius
            ));
        }
        let mut p = p;
        if v.get_int(&MAG_MODEL)? == 1 {
            p.maxwell = Some(maxwell::RimMaxwell::derive(&p, v.get(&MAG_SATURATION)?)?);
        }
        Ok(p)
    }

    /// Default values as a value map.
    pub fn defaults() -> ParamValues {
        ParamValues::defaults(spec::ALL)
    }

    /// Mechanical speed Ω = 4π f / n ([PaperB, eq. 32]).
    pub fn speed(&self, f_grid: f64) -> f64 {
        4.0 * std::f64::consts::PI * f_grid / self.pole_count as f64
    }

    pub fn section(&self) -> curved_beam::Section {
        curved_beam::Section::rectangular(
            self.rim_radius,
            self.rim_depth,
            self.rim_height,
            self.rim_e,
            self.rim_poisson,
            self.rim_density,
            self.shear_coefficient,
        )
    }

    /// Ring nodes N = n · e.
    pub fn ring_nodes(&self) -> usize {
        self.pole_count * self.elements_per_pole
    }

    /// Ring node of pole j (0-based).
    pub fn pole_node(&self, j: usize) -> usize {
        j * self.elements_per_pole
    }

    /// Poles carrying a connection plate: ⌊k n / n_plates⌋, k = 0…n_plates−1 (pole 1 first).
    pub fn plate_poles(&self) -> Vec<usize> {
        (0..self.plates_count)
            .map(|k| k * self.pole_count / self.plates_count)
            .collect()
    }

    /// Rim mass ρ A 2πR.
    pub fn rim_mass(&self) -> f64 {
        self.rim_density * self.rim_depth * self.rim_height * 2.0 * std::f64::consts::PI * self.rim_radius
    }

    /// Total translating mass m_R + m_rim + n m_p.
    pub fn total_mass(&self) -> f64 {
        self.hub_mass + self.rim_mass() + self.pole_count as f64 * self.pole_mass
    }

    /// Nominal air gap R_s − R_p.
    pub fn air_gap(&self) -> f64 {
        self.stator_radius - self.pole_face_radius
    }

    /// Stator bore radius at stator angle α: R_s + Δs(α) (the shapes' stator series).
    pub fn stator_bore(&self, alpha: f64) -> f64 {
        self.stator_radius + self.shapes.stator(alpha)
    }

    /// Take the rotor and stator shapes from the machine's [`ShapeSet`] (the `[shapes]`
    /// table, scaled by `shape.scale`; edge mean, see [`shapes`]).
    pub fn with_shapes(mut self, s: &ShapeSet) -> Self {
        let scaled = s.with_case(ShapeCase::TwoShapes, self.shape_scale);
        self.shapes = RimShapes::from_shape_set(&scaled, self.pole_count);
        self
    }
}

/// Start-up stability check, O(n): the number of negative eigenvalues of the symmetric part
/// of K (Sylvester's inertia on the bordered band factorisation; the hub twist pinned when
/// nothing restrains it). A negative direction means divergence (e.g. magnetic pull above the
/// bearing and rim stiffness). Flutter (complex eigenvalues crossing) is not detected here;
/// [`crate::analysis::rim_modes::max_growth_rate`] (dense eigenvalues, `hydrogenerator modes`)
/// is the complete check. The
/// check is conservative for a rotor without bearing stiffness, whose rotating-frame
/// softening −Ω²m is gyroscopically stable.
pub fn static_instability(mats: &RimMatrices) -> usize {
    let ks = crate::solver::bordered_banded::RingArrow::combination(&[(0.5, &mats.k), (0.5, &mats.k.transpose())]);
    let pins: &[usize] = if mats.twist_free { &[dof::TWIST] } else { &[] };
    crate::solver::bordered_banded::BorderedLu::with_pins(&ks, pins)
        .map(|lu| lu.negative_inertia())
        .unwrap_or(0)
}

/// DOF index helpers (global numbering).
pub mod dof {
    pub const XI: usize = 0;
    pub const ETA: usize = 1;
    pub const TWIST: usize = 2;
    pub fn u(node: usize) -> usize {
        3 + 3 * node
    }
    pub fn v(node: usize) -> usize {
        4 + 3 * node
    }
    pub fn psi(node: usize) -> usize {
        5 + 3 * node
    }
}
