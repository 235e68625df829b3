//! Parameter declarations shared by several models, declared once: the rotor and stator data
//! common to the rigid 4-DOF machine and the flexible rim, the tangential (synchronising)
//! magnetic law and the bearing switch of both, and the solver and start settings of every
//! machine. The models' `spec` modules re-export the ones they read, so that each model's
//! table names all its parameters; [`concat`] joins tables at compile time.

use crate::params::ParamSpec;

// ---- rotor and stator (rigid 4-DOF machine and flexible rim) ----

/// Pole count, 2…416. Why 416: the benchmark's pole-count scaling (`make bench`) runs the
/// flexible rim up to 416 poles (cost per sub-step linear in the poles); built machines stay far
/// below (a 50 Hz generator with 416 poles would turn at 14.4 rpm; the slowest large units have
/// ≈ 80–100 poles). Above ≈ 330 poles the rim's dense eigenanalyses exceed
/// `limits::EIGEN_MAX_DIMENSION` and are refused with that reason; time-domain runs are not.
pub const POLE_COUNT: ParamSpec = ParamSpec::integer(
    "pole.count",
    2,
    416,
    44,
    "Number of poles n; mechanical speed = 4*pi*f_grid/n.",
);

pub const STATOR_RADIUS: ParamSpec = ParamSpec::real(
    "stator.radius",
    "m",
    0.01,
    50.0,
    2.775,
    "Stator bore radius; nominal air gap = stator.radius - rotor.radius.",
);

pub const UNBALANCE_MASS: ParamSpec = ParamSpec::real(
    "unbalance.mass",
    "kg",
    0.0,
    1e8,
    0.0,
    "Unbalance mass m_u (force m_u*r*omega^2; the mass is counted in the rotor mass).",
);

pub const UNBALANCE_RADIUS: ParamSpec = ParamSpec::real(
    "unbalance.radius",
    "m",
    0.0,
    50.0,
    0.0,
    "Radius r of the unbalance mass.",
);

pub const UNBALANCE_ANGLE: ParamSpec = ParamSpec::real(
    "unbalance.angle",
    "rad",
    -7.0,
    7.0,
    0.0,
    "Angular position of the unbalance on the rotor at rotor angle 0.",
);

/// The runaway speed: the speed a hydro unit reaches when it loses its load with the wicket
/// gates open, the highest speed its rotor must survive and the second speed its critical
/// speeds are separated from (`campbell --speed-rpm`, [`crate::analysis::critical`]).
/// 0 (the default): assumed [`crate::analysis::critical::RUNAWAY_RATIO`] times the running
/// speed, the Francis value ([USBR20]: 200–220 % of normal speed; [TI-BM4406]: 1.5–2×); Kaplan
/// and propeller units run away faster (250–300 % [USBR20], 2.5–3× [ASME61]) and should set it.
pub const RUNAWAY_SPEED: ParamSpec = ParamSpec::real(
    "rotor.runaway_speed",
    "rad/s",
    0.0,
    1e4,
    0.0,
    "Runaway speed of the unit (load lost, gates open), for the separation margins of the critical speeds (campbell); 0: assumed 2 times the running speed 4*pi*f_grid/n (Francis units; Kaplan and bulb units reach 2.5-3 times). Not used by the time-domain model.",
);

/// Parameters of the analyses only (the time-domain model does not read them), after every
/// model part of the machines that have them (rigid 4-DOF machine, flexible rim), so that
/// the FMU's earlier variables keep their value references.
pub const ANALYSIS: &[ParamSpec] = &[RUNAWAY_SPEED];

// ---- electromagnetic torque of the machines with a speed state ----

pub const MAG_K_TANGENTIAL: ParamSpec = ParamSpec::real("magnetic.k_tangential", "N/m", 0.0, 1e12, 8.75e6, "Tangential (synchronising) magnetic stiffness k_mt per pole at excitation 1, on the pole-face tangential displacement.");

pub const MAG_C_TANGENTIAL: ParamSpec = ParamSpec::real(
    "magnetic.c_tangential",
    "N.s/m",
    0.0,
    1e12,
    0.0,
    "Tangential magnetic (damper-winding) damping per pole at excitation 1.",
);

pub const TORQUE_LAW: ParamSpec = ParamSpec::integer(
    "magnetic.torque_law",
    0,
    1,
    0,
    "Torque-angle characteristic of the tangential magnetic force: 0 linear (k_tangential times the pole's lead on the stator field, Paper B), 1 sinusoidal (same slope at zero load angle, pull-out torque K_s/p).",
);

// ---- guide bearings ----

/// Labels of `bearing.model`.
pub const BEARING_MODELS: crate::params::EnumLabels = crate::params::EnumLabels {
    type_name: "BearingModel",
    labels: &["linear", "tilting_pad"],
    descriptions: &[
        "Linear guide bearings (stiffness and damping coefficients).",
        "Tilting-pad guide bearings (bearing.upper.*, bearing.lower.*).",
    ],
};

pub const BEARING_MODEL: ParamSpec = ParamSpec::enumeration(
    "bearing.model",
    &BEARING_MODELS,
    0,
    "Guide bearings: 0 linear (rigid machine: bearing.k_a, c_a, k_b, c_b; flexible rim: bearing.k, bearing.c), 1 tilting-pad (bearing.upper.*, bearing.lower.*; rigid machine on journal DOFs, flexible rim on the hub).",
);

// ---- solver and start (every machine) ----

pub const MAX_STEP: ParamSpec = ParamSpec::real(
    "solver.max_step",
    "s",
    1e-7,
    1.0,
    1e-3,
    "Largest internal time step; each communication step is split into equal sub-steps no longer than this.",
);

pub const RHO_INF: ParamSpec = ParamSpec::real(
    "solver.rho_inf",
    "1",
    0.0,
    1.0,
    0.9,
    "Spectral radius at infinity of the generalized-alpha integrator (1: no numerical dissipation).",
);

pub const STEADY_START: ParamSpec = ParamSpec::boolean(
    "init.steady_state",
    true,
    "Start at the steady periodic (unbalance) response instead of at rest.",
);

pub const INIT_SPEED: ParamSpec = ParamSpec::real(
    "init.speed",
    "rad/s",
    0.0,
    1e4,
    0.0,
    "Initial rotor speed when the breaker is open at initialisation (0: standstill). With the breaker closed the machine starts synchronised at its operating point (speed 4*pi*f_grid/n); the tilting_pad_rig turns at its imposed rig.speed.",
);

pub const EXTRAPOLATE_INPUTS: ParamSpec = ParamSpec::boolean(
    "solver.extrapolate_inputs",
    true,
    "Follow the real inputs over a communication step with the secant of their last two communication points (a ramp instead of a zero-order hold; steps are held, solver::extrapolation); input derivatives set by the master (fmi2SetRealInputDerivatives) take precedence. false: hold every input over the step.",
);

/// The solver and start settings of every machine.
pub const SOLVER: &[ParamSpec] = &[MAX_STEP, RHO_INF, STEADY_START, INIT_SPEED, EXTRAPOLATE_INPUTS];

/// Total length of the tables.
pub const fn total(parts: &[&[ParamSpec]]) -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < parts.len() {
        n += parts[i].len();
        i += 1;
    }
    n
}

/// The tables one after the other, at compile time (`N` = [`total`] of the parts; a wrong
/// `N` fails the build).
pub const fn concat<const N: usize>(parts: &[&[ParamSpec]]) -> [ParamSpec; N] {
    let mut out = [MAX_STEP; N];
    let (mut k, mut i) = (0, 0);
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            out[k] = parts[i][j];
            k += 1;
            j += 1;
        }
        i += 1;
    }
    assert!(k == N, "concat: N is not the total length of the parts");
    out
}
