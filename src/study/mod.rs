//! Studies that couple the generator with its plant partners (no FMI involved: the same
//! models the FMUs wrap, stepped in one process).

pub mod frequency_regulation;

use crate::machine::Machine;
use crate::params::ParamValues;
use frequency_regulation::Config;

/// The frequency-regulation study of `docs/studies/frequency-regulation.md`.
///
/// Assumptions (not in the publications; none tuned to a result):
/// - unit rating 100 MW (per-unit base of turbine, governor and grid), operating at 70 MW;
/// - penstock water starting time T_w = 1.0 s, inelastic, no head loss; turbine gain and
///   damping A_t = 1.2, D_t = 0.5, no-load flow 0.08 (IEEE 1992 / PSS/E HYGOV typical values);
/// - governor with the HYGOV-like defaults (R = 0.05, r = 0.3, T_r = 5 s, T_f = 0.05 s,
///   T_g = 0.5 s, VELM = 0.2 /s);
/// - an isolated grid: the generator is the only regulating unit; aggregated inertia of the
///   rest H = 4 s and load damping D = 1 on 100 MW; the load steps by 10 MW (0.1 pu) at t = 5 s;
/// - the default machine as it is (`prototype`: the salient-pole model with its damper
///   circuits, constant field: `excitation` = 1, no voltage regulator) — no study-only damper;
///   the turbine supplies the air-gap power, P_el plus the stator loss, so the plant starts
///   balanced (P_el = load);
/// - a residual unbalance of balance grade G 6.3 (ISO 21940-11): 221 kg m, as 50.2 kg at 4.40 m
///   (the demo's), so that the bearing force has something to show.
pub fn frequency_regulation_config() -> Config {
    let machine = Machine::load("prototype", None).expect("preset");
    let mut mv = machine.resolved_values();
    mv.set("unbalance.mass", 50.2);
    mv.set("unbalance.radius", 4.40);
    let w0 = 4.0 * std::f64::consts::PI * 50.0 / mv.0["pole.count"];
    let rated = 100e6;
    let mut turbine = ParamValues::default();
    turbine.set("turbine.rated_power", rated);
    turbine.set("turbine.rated_speed", w0);
    let mut governor = ParamValues::default();
    governor.set("governor.rated_speed", w0);
    let mut grid = ParamValues::default();
    grid.set("grid.base_power", rated);
    grid.set("grid.H", 4.0);
    grid.set("grid.D", 1.0);
    grid.set("grid.load", 70e6);
    grid.set("grid.step_time", 5.0);
    grid.set("grid.step_size", 10e6);
    Config {
        machine,
        machine_values: mv,
        turbine,
        governor,
        grid,
        p0: 70e6,
    }
}
