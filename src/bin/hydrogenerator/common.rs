//! Options shared by the analysis commands: machine selection and `--set name=value`.

use hydrogenerator::fmu::variables::{BOOLEAN_INPUTS, INPUTS};
use hydrogenerator::machine::{Machine, DEFAULT_MACHINE};
use hydrogenerator::params::{check, ParamValues};
use hydrogenerator::sim::{self, Inputs};
use hydrogenerator::userfile::{clip, nearest};

#[derive(clap::Args, Debug, Clone)]
pub struct MachineArgs {
    /// Preset name or machine file (TOML).
    #[arg(long, default_value = DEFAULT_MACHINE)]
    pub machine: String,
    /// Override a parameter or input, e.g. `--set f_grid=0 --set bearing.k_a=2e8`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub sets: Vec<String>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// A machine with its resolved parameters and inputs.
pub struct Resolved {
    pub machine: Machine,
    pub values: ParamValues,
    pub inputs: Inputs,
}

impl MachineArgs {
    pub fn resolve(&self) -> Result<Resolved, String> {
        let machine = Machine::load(&self.machine, None).map_err(|e| e.to_string())?;
        let mut values = machine.resolved_values();
        let mut inputs = Inputs::default();
        for kv in &self.sets {
            let (k, v) = kv
                .split_once('=')
                .ok_or_else(|| format!("--set expects NAME=VALUE, got '{kv}'"))?;
            let spec_of = |k: &str| {
                machine
                    .model
                    .specs()
                    .iter()
                    .chain(sim::common_specs())
                    .find(|s| s.name == k)
            };
            let x: f64 = match v.trim() {
                "true" => 1.0,
                "false" => 0.0,
                s => match (s.parse(), spec_of(k).and_then(|p| p.labels().map(|l| (p, l)))) {
                    (Ok(x), _) => x,
                    // enumeration parameters accept their labels (magnetic.model=maxwell)
                    (Err(_), Some((p, labels))) => p
                        .code_of(s)
                        .ok_or_else(|| format!("--set {k}: '{s}' is not one of {}", labels.join(", ")))?,
                    (Err(_), None) => return Err(format!("--set {k}: '{v}' is not a number")),
                },
            };
            if let Some(inp) = INPUTS.iter().find(|i| i.1 == k) {
                if !x.is_finite() || x < inp.4 || x > inp.5 {
                    return Err(format!("--set {k}={x}: outside [{}, {}]", inp.4, inp.5));
                }
                inp.0.apply(&mut inputs, x);
                continue;
            }
            if let Some(inp) = BOOLEAN_INPUTS.iter().find(|i| i.1 == k) {
                if x != 0.0 && x != 1.0 {
                    return Err(format!("--set {k}={v}: expects true or false"));
                }
                inp.0.apply(&mut inputs, x);
                continue;
            }
            let spec = machine
                .model
                .specs()
                .iter()
                .chain(sim::common_specs())
                .find(|s| s.name == k)
                .ok_or_else(|| {
                    let names = machine
                        .model
                        .specs()
                        .iter()
                        .chain(sim::common_specs())
                        .map(|s| s.name)
                        .chain(INPUTS.iter().map(|i| i.1))
                        .chain(BOOLEAN_INPUTS.iter().map(|i| i.1));
                    let hint = nearest(k, names)
                        .map(|n| format!("; did you mean '{n}'?"))
                        .unwrap_or_default();
                    format!(
                        "--set {}: not a parameter of model '{}' nor an input{hint}",
                        clip(k),
                        machine.model.id()
                    )
                })?;
            check(spec, x).map_err(|e| e.to_string())?;
            values.set(k, x);
        }
        machine.validate(&values).map_err(|e| e.to_string())?;
        // the parameters the electrical model does not use (salient_pole: the paper_b law's)
        if let Ok(model) = hydrogenerator::sim::electrical::model_of(&values) {
            for name in model.ignored_parameters() {
                if self
                    .sets
                    .iter()
                    .any(|kv| kv.split_once('=').is_some_and(|(k, _)| k == *name))
                {
                    eprintln!(
                        "warning: --set {name} does not apply with electrical.model = {}; it is ignored",
                        model.label()
                    );
                }
            }
        }
        Ok(Resolved {
            machine,
            values,
            inputs,
        })
    }
}

/// Print a serde value as pretty JSON.
pub fn print_json(v: &serde_json::Value) {
    println!("{}", serde_json::to_string_pretty(v).unwrap_or_default());
}
