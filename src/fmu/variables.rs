//! The variables of the HydroGenerator FMU, generated from the model declarations:
//! inputs here, outputs from `sim::OUTPUTS`, per-pole and per-pad arrays (FMI 3.0) from
//! [`ARRAYS`], parameters from the `ParamSpec`s of every model kind and of the solver. Start
//! values of parameters are those of the default machine. This is the one source of the
//! model descriptions of both FMI versions.

use crate::fmi::description::ModelDescription;
use crate::fmi::description::{EnumType, Start, VarBuilder, VarDef, VarType};
use crate::machine::{Machine, ModelKind, DEFAULT_MACHINE};
use crate::params::{ParamKind, ParamSpec};
use crate::sim::{self, ArrayOutput, ARRAY_OUTPUTS, OUTPUTS};

pub const MODEL_IDENTIFIER: &str = "HydroGenerator";

/// Role of a variable in the generator model (what the runtime does with it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Role {
    Input(InputId),
    Output(usize),
    /// A calculated parameter (index into [`CALCULATED`]).
    Calculated(usize),
    /// FMI 3.0 array output (index into [`ARRAY_OUTPUTS`]).
    Array(usize),
    Machine,
    Param(ParamSpec),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputId {
    FGrid,
    Excitation,
    THyd,
    VGrid,
    GridAngle,
    Breaker,
}

impl InputId {
    /// Store the value of this input (Booleans as 0/1) in `inputs`.
    pub fn apply(self, inputs: &mut sim::Inputs, x: f64) {
        match self {
            InputId::FGrid => inputs.f_grid = x,
            InputId::Excitation => inputs.excitation = x,
            InputId::THyd => inputs.t_hyd = x,
            InputId::VGrid => inputs.v_grid = x,
            InputId::GridAngle => inputs.grid_angle = x,
            InputId::Breaker => inputs.breaker = x != 0.0,
        }
    }

    /// The channel of the input in the extrapolation of the real inputs (f_grid, T_hyd,
    /// V_grid, excitation); `None`: not extrapolated (the grid angle follows f_grid within a
    /// step, the breaker switches).
    pub fn channel(self) -> Option<usize> {
        match self {
            InputId::FGrid => Some(0),
            InputId::THyd => Some(1),
            InputId::VGrid => Some(2),
            InputId::Excitation => Some(3),
            InputId::GridAngle | InputId::Breaker => None,
        }
    }
}

/// Calculated parameters: (name, unit, description).
pub const CALCULATED: &[(&str, &str, &str)] = &[(
    "init.E_fd",
    "1",
    "Field voltage E_fd,0 of the start [pu, air-gap-line base] (salient_pole; 0 for paper_b): the steady field for T_hyd, init.V_t and V_grid at the start divided by the start's excitation, so that E_fd = excitation * init.E_fd.",
)];

/// Inputs: (id, name, unit, start, min, max, description).
pub const INPUTS: &[(InputId, &str, &str, f64, f64, f64, &str)] = &[
    (
        InputId::FGrid,
        "f_grid",
        "Hz",
        50.0,
        0.0,
        1000.0,
        "Grid (electrical) frequency; mechanical speed 4*pi*f_grid/n.",
    ),
    (
        InputId::Excitation,
        "excitation",
        "1",
        1.0,
        0.0,
        5.0,
        "Relative field excitation, 1 = the start's field: salient_pole, field voltage E_fd = excitation * init.E_fd; paper_b, the magnetic forces scale with its square. 0: the unmagnetised machine (no magnetic force in any model).",
    ),
    (
        InputId::THyd,
        "T_hyd",
        "N.m",
        0.0,
        -1e10,
        1e10,
        "Turbine (hydraulic) torque on the rotor, driving it when positive; the machine starts at the operating point where T_el balances it (tilting_pad_rig: not used).",
    ),
    (
        InputId::VGrid,
        "V_grid",
        "1",
        1.0,
        0.0,
        2.0,
        "Grid voltage magnitude [pu of electrical.rated_voltage] behind electrical.x_grid (salient_pole; 0: a bolted fault at the grid bus).",
    ),
    (
        InputId::GridAngle,
        "grid.angle",
        "rad",
        0.0,
        -1e9,
        1e9,
        "Grid voltage angle [rad, electrical] in the frame turning at electrical.rated_frequency (the convention of RMS tools), used with grid.use_angle instead of integrating f_grid; within a step the angle follows f_grid.",
    ),
];

/// Boolean inputs: (id, name, start, description).
pub const BOOLEAN_INPUTS: &[(InputId, &str, bool, &str)] = &[(
    InputId::Breaker,
    "breaker",
    true,
    "Generator breaker closed: the stator field turns with the grid and the tangential magnetic forces (T_el) act; open: no electrical torque, the excitation's radial pull stays.",
)];

/// All model kinds whose parameters the FMU exposes.
pub const MODEL_KINDS: &[ModelKind] = &[ModelKind::Rigid4Dof, ModelKind::TiltingPadRig, ModelKind::FlexibleRim];

/// Every parameter spec once (the solver's, then each model kind's), first declaration wins.
pub fn all_param_specs() -> Vec<ParamSpec> {
    let mut out: Vec<ParamSpec> = Vec::new();
    for s in sim::common_specs()
        .iter()
        .chain(MODEL_KINDS.iter().flat_map(|k| k.specs().iter()))
    {
        if !out.iter().any(|o| o.name == s.name) {
            out.push(*s);
        }
    }
    out
}

/// FMI type and start value of a parameter whose value is `start`.
#[must_use]
pub fn param_type(s: &ParamSpec, start: f64) -> (VarType, Start) {
    // Integer parameter ranges are declared as i32 (FMI 2.0 Integer); the casts are exact.
    #[allow(clippy::cast_possible_truncation)]
    let int = |x: f64| x as i32;
    match s.kind {
        ParamKind::Real => (VarType::real(s.unit, Some(s.min), Some(s.max)), Start::Real(start)),
        ParamKind::Integer => (
            VarType::Integer {
                min: Some(int(s.min)),
                max: Some(int(s.max)),
            },
            Start::Integer(int(start)),
        ),
        ParamKind::Enumeration(l) => (
            VarType::Enumeration {
                ty: EnumType {
                    name: l.type_name,
                    labels: l.labels,
                    descriptions: l.descriptions,
                },
                min: Some(int(s.min)),
                max: Some(int(s.max)),
            },
            Start::Integer(int(start)),
        ),
        ParamKind::Boolean => (VarType::Boolean, Start::Boolean(start != 0.0)),
    }
}

/// Declare parameter `s` with start value `start`; returns its index.
pub fn push_param(b: &mut VarBuilder, s: &ParamSpec, start: f64) -> usize {
    let (ty, start) = param_type(s, start);
    b.parameter(s.name, ty, start, s.description)
}

/// Variables in index order with their runtime roles.
pub fn variables() -> Vec<(VarDef, Role)> {
    let default = Machine::load(DEFAULT_MACHINE, None).expect("default preset parses (tested)");
    let default_values = default.effective_values();
    let mut b = VarBuilder::new();
    let mut roles = Vec::new();
    for (id, name, unit, start, min, max, desc) in INPUTS {
        b.real_input(name, unit, *start, (*min, *max), desc);
        roles.push(Role::Input(*id));
    }
    for (id, name, start, desc) in BOOLEAN_INPUTS {
        b.boolean_input(name, *start, desc);
        roles.push(Role::Input(*id));
    }
    for (i, o) in OUTPUTS.iter().enumerate() {
        b.real_output(o.name, o.unit, o.description);
        roles.push(Role::Output(i));
    }
    for (k, (name, unit, desc)) in CALCULATED.iter().enumerate() {
        b.push(VarDef::new(
            *name,
            crate::fmi::description::Causality::CalculatedParameter,
            crate::fmi::description::Variability::Fixed,
            VarType::real(unit, None, None),
            *desc,
        ));
        roles.push(Role::Calculated(k));
    }
    let names: Vec<&str> = crate::machine::PRESETS.iter().map(|(n, _)| *n).collect();
    let machine = b.parameter(
        "machine",
        VarType::String,
        Start::String(DEFAULT_MACHINE.into()),
        &format!(
            "Machine: a preset name ({}) or the path of a machine file (TOML; absolute, or relative to the FMU resources). Explicitly set parameters override it.",
            names.join(", ")
        ),
    );
    // FMI 3.0: the machine sets the pole count and the pad counts that size the arrays.
    b.get_mut(machine).structural = true;
    roles.push(Role::Machine);
    for s in all_param_specs() {
        let in_default = default.model.specs().iter().any(|d| d.name == s.name)
            || sim::common_specs().iter().any(|d| d.name == s.name);
        let start = if in_default {
            default_values.0.get(s.name).copied().unwrap_or(s.default)
        } else {
            s.default
        };
        push_param(&mut b, &s, start);
        roles.push(Role::Param(s));
    }
    // FMI 3.0 arrays last, so that the FMI 2.0 variables keep their indices.
    for (k, a) in ARRAY_OUTPUTS.iter().enumerate() {
        let dim = (0..roles.len())
            .find(|i| b.get(*i).name == a.dimension)
            .expect("array dimensions are declared parameters (tested)");
        let i = b.real_output(a.name, a.unit, a.description);
        b.get_mut(i).dimensions = vec![dim];
        roles.push(Role::Array(k));
    }
    b.finish().into_iter().zip(roles).collect()
}

/// The array output `k`.
#[must_use]
pub fn array(k: usize) -> &'static ArrayOutput {
    &ARRAY_OUTPUTS[k]
}

/// The complete model description of the HydroGenerator FMU.
#[must_use]
pub fn model_description() -> ModelDescription {
    super::cs_description(
        MODEL_IDENTIFIER,
        "Hydropower generator rotor and guide bearings: shaft orbit, bearing loads, magnetic pull and air gap (co-simulation).",
        variables().into_iter().map(|(v, _)| v).collect(),
        crate::fmi::description::DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: 1e-6, step_size: 1e-3 },
    )
}
