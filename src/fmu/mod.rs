//! The product's FMUs: the HydroGenerator model adapter, its variable table and the
//! exported FMI 2.0 C functions. This layer connects the generic FMI code (`crate::fmi`)
//! with the machine simulations (`crate::sim`); neither of those imports it.
// clippy::pedantic holds in this module, except:
// - `module_name_repetitions`: `fmi2::instance::FmiState`-style names read better at use sites;
// - `doc_markdown`: the docs name FMI functions and variables (fmi2GetReal, pole.count) in prose;
// - `cast_precision_loss`, `cast_possible_truncation`, `cast_sign_loss`: counts and integer
//   codes (≤ 2^31, range-checked before the cast) move between f64, i32 and usize;
// - `missing_errors_doc`, `missing_panics_doc`: every error is typed and carries its reason;
//   the only panics are on invariants of tables built in this crate (tested);
// - `must_use_candidate`: the functions return plain data; dropping a value is not a bug
//   class here.
#![warn(clippy::pedantic)]
#![allow(
    clippy::module_name_repetitions,
    clippy::doc_markdown,
    clippy::cast_precision_loss,
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    clippy::missing_errors_doc,
    clippy::missing_panics_doc,
    clippy::must_use_candidate
)]

pub mod block;
pub mod catalog;
pub mod docs;
pub mod exports;
pub mod generator;
pub mod units;
pub mod variables;

use crate::fmi::registry::Registry;

use crate::plant::{exciter::Exciter, governor::Governor, grid::Grid, turbine::Turbine};

/// Models this binary can instantiate, selected by the GUID (FMI 2.0) or instantiation
/// token (FMI 3.0) of their model description: the generator and its plant partners. Each
/// is packaged as its own FMU around a copy of this one shared library.
pub static REGISTRY: Registry = Registry::new(&[
    &generator::GeneratorFactory,
    &block::BlockFactory::<Turbine>::new(),
    &block::BlockFactory::<Governor>::new(),
    &block::BlockFactory::<Grid>::new(),
    &block::BlockFactory::<Exciter>::new(),
]);

/// (model identifier, model description) of every FMU this binary provides.
pub fn all_descriptions() -> Vec<(String, crate::fmi::description::ModelDescription)> {
    REGISTRY
        .factories()
        .iter()
        .map(|f| {
            let d = f.description();
            (d.model_identifier.clone(), d)
        })
        .collect()
}

/// A co-simulation model description with the capabilities every FMU of this product has
/// (variable steps, state get/set/serialize, many instances, input derivatives
/// (`fmi2SetRealInputDerivatives`), no output derivatives).
pub fn cs_description(
    model_identifier: &str,
    description: &str,
    variables: Vec<crate::fmi::description::VarDef>,
    default_experiment: crate::fmi::description::DefaultExperiment,
) -> crate::fmi::description::ModelDescription {
    use crate::fmi::description::{CoSimCapabilities, ModelDescription, STANDARD_LOG_CATEGORIES};
    ModelDescription {
        model_name: model_identifier.into(),
        model_identifier: model_identifier.into(),
        description: description.into(),
        author: "HydroGenerator developers".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: format!("hydrogenerator {}", env!("CARGO_PKG_VERSION")),
        capabilities: CoSimCapabilities {
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: true,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: false,
        },
        default_experiment,
        units: Vec::new(),
        variables,
        log_categories: STANDARD_LOG_CATEGORIES.to_vec(),
    }
    .with_units()
}
