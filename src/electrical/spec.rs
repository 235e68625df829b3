//! Parameters of the electrical machine model (`electrical.*`, `init.V_t`, `grid.use_angle`).
//!
//! Per-unit reactances and resistances are on the machine's own base: rated apparent power
//! `electrical.rated_power` S [VA] and rated line-to-line voltage `electrical.rated_voltage`
//! [V] (impedance base V²/S); the torque base is S/Ω_rated with Ω_rated = 4π f_rated/n
//! (`docs/electrical.md`). The defaults are the hydro-unit data of the Nordic test system
//! [TR19] on the rating proposed for the default machine (`docs/electrical.md`, "Default
//! rating and data"); every one is an assumption for the prototype of [PaperB], which gives no
//! electrical data.

use crate::params::ParamSpec;

/// Labels of `electrical.model` (index = code).
pub const MODELS: crate::params::EnumLabels = crate::params::EnumLabels {
    type_name: "ElectricalModel",
    labels: &["paper_b", "salient_pole"],
    descriptions: &[
        "Paper B's tangential pole force (magnetic.k_tangential, magnetic.c_tangential, magnetic.torque_law).",
        "Two-axis salient-pole model with field and damper circuits (GENSAL / model 2.1) on electrical.x_grid.",
    ],
};

/// `electrical.model`: which electromagnetic torque law drives the rotor.
pub const MODEL: ParamSpec = ParamSpec::enumeration(
    "electrical.model",
    &MODELS,
    1,
    "Electrical machine model: 0 = paper_b (tangential pole force k_tangential/c_tangential and magnetic.torque_law, as Paper B), 1 = salient_pole (two-axis salient-pole model with field and damper circuits, GENSAL / model 2.1; the paper_b parameters are then ignored).",
);

pub const RATED_POWER: ParamSpec = ParamSpec::real(
    "electrical.rated_power",
    "VA",
    1e3,
    1e10,
    111.1e6,
    "Rated apparent power S: the per-unit power base (torque base S/rated mechanical speed).",
);
pub const POWER_FACTOR: ParamSpec = ParamSpec::real(
    "electrical.power_factor",
    "1",
    0.5,
    1.0,
    0.9,
    "Rated power factor: rated active power = rated_power * power_factor.",
);
pub const RATED_VOLTAGE: ParamSpec = ParamSpec::real(
    "electrical.rated_voltage",
    "V",
    100.0,
    1e6,
    13.8e3,
    "Rated stator voltage, line to line, rms: the per-unit voltage base.",
);
pub const RATED_FREQUENCY: ParamSpec = ParamSpec::real(
    "electrical.rated_frequency",
    "Hz",
    1.0,
    1000.0,
    50.0,
    "Rated frequency: rated mechanical speed = 4*pi*f/pole.count, the base of the per-unit speed and torque.",
);
pub const X_D: ParamSpec = ParamSpec::real(
    "electrical.x_d",
    "1",
    0.05,
    5.0,
    1.10,
    "Direct-axis synchronous reactance x_d [pu].",
);
pub const X_Q: ParamSpec = ParamSpec::real(
    "electrical.x_q",
    "1",
    0.05,
    5.0,
    0.70,
    "Quadrature-axis synchronous reactance x_q [pu].",
);
pub const X_D_P: ParamSpec = ParamSpec::real(
    "electrical.x_d_p",
    "1",
    0.02,
    5.0,
    0.25,
    "Direct-axis transient reactance x'_d [pu].",
);
pub const X_D_PP: ParamSpec = ParamSpec::real(
    "electrical.x_d_pp",
    "1",
    0.01,
    5.0,
    0.20,
    "Direct-axis subtransient reactance x''_d [pu].",
);
pub const X_Q_PP: ParamSpec = ParamSpec::real(
    "electrical.x_q_pp",
    "1",
    0.01,
    5.0,
    0.20,
    "Quadrature-axis subtransient reactance x''_q [pu] (GENSAL has x''_q = x''_d; other values give subtransient saliency).",
);
pub const X_L: ParamSpec = ParamSpec::real(
    "electrical.x_l",
    "1",
    0.0,
    1.0,
    0.15,
    "Stator leakage reactance x_l [pu] (below x''_d and x''_q).",
);
pub const T_D0_P: ParamSpec = ParamSpec::real(
    "electrical.T_d0_p",
    "s",
    0.05,
    50.0,
    5.0,
    "Direct-axis transient open-circuit time constant T'_d0 (field circuit).",
);
pub const T_D0_PP: ParamSpec = ParamSpec::real(
    "electrical.T_d0_pp",
    "s",
    1e-3,
    2.0,
    0.05,
    "Direct-axis subtransient open-circuit time constant T''_d0 (d-axis damper).",
);
pub const T_Q0_PP: ParamSpec = ParamSpec::real(
    "electrical.T_q0_pp",
    "s",
    1e-3,
    2.0,
    0.10,
    "Quadrature-axis subtransient open-circuit time constant T''_q0 (q-axis damper).",
);
pub const R_A: ParamSpec = ParamSpec::real(
    "electrical.r_a",
    "1",
    0.0,
    0.2,
    0.002,
    "Stator (armature) resistance r_a [pu].",
);
pub const S_1_0: ParamSpec = ParamSpec::real(
    "electrical.S_1_0",
    "1",
    0.0,
    1.0,
    0.1,
    "Saturation factor S(1.0) of the quadratic GENSAL saturation function at E'_q = 1.0 pu (0 with S_1_2 = 0: no saturation).",
);
pub const S_1_2: ParamSpec = ParamSpec::real(
    "electrical.S_1_2",
    "1",
    0.0,
    5.0,
    0.3,
    "Saturation factor S(1.2) at E'_q = 1.2 pu (larger than S_1_0).",
);
pub const X_GRID: ParamSpec = ParamSpec::real(
    "electrical.x_grid",
    "1",
    0.0,
    2.0,
    0.15,
    "Reactance [pu on the machine base] between the terminals and the grid voltage V_grid: the step-up transformer (typically 0.10-0.15), plus any line.",
);
pub const INIT_V_T: ParamSpec = ParamSpec::real(
    "init.V_t",
    "1",
    0.5,
    1.5,
    1.0,
    "Terminal voltage [pu] of the steady start; with T_hyd and V_grid it fixes the start's reactive power and the field voltage init.E_fd (not used when electrical.x_grid = 0: the terminals are then the grid bus).",
);
pub const USE_GRID_ANGLE: ParamSpec = ParamSpec::boolean(
    "grid.use_angle",
    false,
    "Take the grid voltage angle from the input grid.angle [rad, electrical] instead of integrating f_grid.",
);

/// The parameters of the salient-pole model and its network, in declaration order.
pub const ALL: &[ParamSpec] = &[
    MODEL,
    RATED_POWER,
    POWER_FACTOR,
    RATED_VOLTAGE,
    RATED_FREQUENCY,
    X_D,
    X_Q,
    X_D_P,
    X_D_PP,
    X_Q_PP,
    X_L,
    T_D0_P,
    T_D0_PP,
    T_Q0_PP,
    R_A,
    S_1_0,
    S_1_2,
    X_GRID,
    INIT_V_T,
    USE_GRID_ANGLE,
];

/// Labels of `electrical.model`, index = code (for an FMI Enumeration, machine files and the
/// CLI).
pub const MODEL_LABELS: &[&str] = MODELS.labels;

/// Labels of the enumeration-like Integer parameters of this module (index = code).
pub fn labels(name: &str) -> Option<&'static [&'static str]> {
    match name {
        "electrical.model" => Some(MODEL_LABELS),
        _ => None,
    }
}

/// Which electromagnetic torque law drives the rotor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElectricalModel {
    /// [PaperB]'s tangential pole force (`crate::mechanics::electromech`), unchanged.
    PaperB,
    /// The two-axis salient-pole model ([`super::SalientPole`]).
    SalientPole,
}

impl ElectricalModel {
    pub fn from_code(c: i64) -> Option<Self> {
        match c {
            0 => Some(ElectricalModel::PaperB),
            1 => Some(ElectricalModel::SalientPole),
            _ => None,
        }
    }

    pub fn code(self) -> i64 {
        match self {
            ElectricalModel::PaperB => 0,
            ElectricalModel::SalientPole => 1,
        }
    }

    pub fn label(self) -> &'static str {
        MODEL_LABELS[self.code() as usize]
    }

    pub fn from_label(s: &str) -> Option<Self> {
        MODEL_LABELS
            .iter()
            .position(|l| *l == s)
            .and_then(|i| Self::from_code(i as i64))
    }

    /// The `paper_b` parameters this model ignores (a warning names them when set).
    pub fn ignored_parameters(self) -> &'static [&'static str] {
        match self {
            ElectricalModel::PaperB => &[],
            ElectricalModel::SalientPole => &["magnetic.torque_law", "magnetic.k_tangential", "magnetic.c_tangential"],
        }
    }
}
