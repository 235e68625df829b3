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
    /// Print JSON instead of text (schema: docs/cli.md).
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// Print CSV (units in the header) instead of text.
    #[arg(long)]
    pub csv: bool,
    /// Also draw the command's picture to FILE.svg or FILE.png.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<std::path::PathBuf>,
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
                    (Err(_), Some((p, labels))) => p.code_of(s).ok_or_else(|| {
                        let hint = nearest(s, labels.iter().copied())
                            .map(|n| format!("; did you mean '{n}'?"))
                            .unwrap_or_default();
                        format!("--set {k}: '{}' is not one of {}{hint}", clip(s), labels.join(", "))
                    })?,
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

/// Version of the JSON output contract (docs/cli.md): a top-level object with this number in
/// `schema_version` beside the command's keys. Raised when a key is removed or changes meaning;
/// adding keys keeps it.
pub const SCHEMA_VERSION: u32 = 1;

/// Print a command's result as pretty JSON, with `schema_version` added to a top-level object.
pub fn print_json(v: &serde_json::Value) {
    let mut v = v.clone();
    if let Some(m) = v.as_object_mut() {
        m.insert("schema_version".into(), serde_json::json!(SCHEMA_VERSION));
    }
    println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
}

/// One CSV field: quoted when it holds a comma, a quote or a line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Print a CSV table: a header of "name [unit]" fields, then the rows.
pub fn print_csv(header: &[String], rows: &[Vec<String>]) {
    let line = |r: &[String]| r.iter().map(|f| csv_field(f)).collect::<Vec<_>>().join(",");
    println!("{}", line(header));
    for r in rows {
        println!("{}", line(r));
    }
}

/// Print an aligned text table (numbers right-aligned, text left-aligned).
pub fn print_table(header: &[String], rows: &[Vec<String>]) {
    let n = header.len();
    let mut w: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (i, f) in r.iter().enumerate().take(n) {
            w[i] = w[i].max(f.chars().count());
        }
    }
    let numeric = |i: usize| {
        rows.iter()
            .all(|r| r.get(i).is_none_or(|f| f.is_empty() || f.parse::<f64>().is_ok()))
    };
    let fmt = |r: &[String]| {
        r.iter()
            .enumerate()
            .take(n)
            .map(|(i, f)| {
                let pad = w[i].saturating_sub(f.chars().count());
                if numeric(i) {
                    format!("{}{f}", " ".repeat(pad))
                } else {
                    format!("{f}{}", " ".repeat(pad))
                }
            })
            .collect::<Vec<_>>()
            .join("  ")
            .trim_end()
            .to_string()
    };
    println!("{}", fmt(header));
    for r in rows {
        println!("{}", fmt(r));
    }
}

/// A number for a CSV or table cell (full precision, exponent form).
pub fn num(x: f64) -> String {
    format!("{x:.10e}")
}

/// `--speed-rpm`: the rotor speed of the analysis, for the commands whose speed is otherwise
/// the synchronous speed 4π f_grid / n of the grid frequency (or `rig.speed` of the rig).
#[derive(clap::Args, Debug, Clone, Default)]
pub struct SpeedArgs {
    /// Rotor speed [rpm]: sets f_grid = n_rpm · pole.count / 120 (rig: rig.speed); instead of
    /// `--set f_grid=…`.
    #[arg(long = "speed-rpm", value_name = "RPM")]
    pub speed_rpm: Option<f64>,
}

impl SpeedArgs {
    /// Apply the speed to the resolved machine (checked against the input's or parameter's range).
    pub fn apply(&self, m: &MachineArgs, r: &mut Resolved) -> Result<(), String> {
        let Some(n) = self.speed_rpm else { return Ok(()) };
        if !(n.is_finite() && n >= 0.0) {
            return Err(format!("--speed-rpm {n}: must be a finite speed >= 0"));
        }
        if m.sets.iter().any(|s| s.trim_start().starts_with("f_grid=")) {
            return Err("--speed-rpm and --set f_grid=… both give the speed: use one".into());
        }
        if r.machine.model == hydrogenerator::machine::ModelKind::TiltingPadRig {
            let spec = hydrogenerator::mechanics::tilting_pad_rig::spec::SPEED;
            let w = n * std::f64::consts::PI / 30.0;
            check(&spec, w).map_err(|e| format!("--speed-rpm {n}: {e}"))?;
            r.values.set(spec.name, w);
            return r.machine.validate(&r.values).map_err(|e| e.to_string());
        }
        let poles = r
            .values
            .0
            .get("pole.count")
            .copied()
            .ok_or("--speed-rpm: the machine has no pole.count")?;
        let f = n * poles / 120.0;
        let inp = INPUTS.iter().find(|i| i.1 == "f_grid").ok_or("no f_grid input")?;
        if f < inp.4 || f > inp.5 {
            return Err(format!(
                "--speed-rpm {n}: f_grid = {f} Hz outside [{}, {}]",
                inp.4, inp.5
            ));
        }
        inp.0.apply(&mut r.inputs, f);
        Ok(())
    }
}
