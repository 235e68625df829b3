//! `hydrogenerator`: analyses of the machines and the FMU's build helpers.
//!
//! Every analysis takes `--machine NAME|FILE` and `--set name=value` with the same names as
//! the FMU parameters and inputs (e.g. `--set f_grid=0 --set excitation=0` for the
//! non-rotating, unmagnetised machine) and prints text, or JSON with `--json`.

mod bearing;
mod campbell;
mod common;
mod describe;
mod frf;
mod harmonic;
mod linearised;
mod modes;
mod orbit;
mod simulate;
mod ump;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "hydrogenerator",
    version,
    about = "Hydropower generator rotordynamics: analyses and FMU tools"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write the modelDescription.xml (FMI 2.0, or 3.0 with --fmi-version 3) of an FMU (HydroGenerator by default).
    ModelDescription(describe::XmlArgs),
    /// Write the FMU's documentation/index.html (variables, units, machines, sources).
    Documentation(describe::XmlArgs),
    /// List the machine presets.
    Presets,
    /// List the FMUs this build provides (model identifiers).
    Fmus,
    /// Complex modes (frequency, damping, whirl) at the operating point.
    Modes(modes::Args),
    /// Campbell data: the modes over a range of grid frequencies (flexible-rim and rigid models).
    Campbell(campbell::Args),
    /// Transfer functions of a pulse on one pole (flexible-rim model, Paper B Fig. 13).
    Frf(frf::Args),
    /// Steady unbalance response (harmonic solution) at the operating point.
    Orbit(orbit::Args),
    /// Time-domain run of a machine without the FMU (CSV on stdout or to a file).
    Simulate(simulate::Args),
    /// Magnetic pull on the rigid rotor held at a relative eccentricity, total and per pole.
    Ump(ump::Args),
    /// Steady response to the shape deviations, harmonic by harmonic (force and response spectra).
    Harmonic(harmonic::Args),
    /// Tilting-pad bearing coefficients at a journal position (pad solver and time-domain model).
    Bearing(bearing::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::ModelDescription(a) => describe::model_description(&a),
        Command::Documentation(a) => describe::documentation(&a),
        Command::Presets => describe::presets(),
        Command::Fmus => describe::fmus(),
        Command::Modes(a) => modes::run(&a),
        Command::Campbell(a) => campbell::run(&a),
        Command::Frf(a) => frf::run(&a),
        Command::Orbit(a) => orbit::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Ump(a) => ump::run(&a),
        Command::Harmonic(a) => harmonic::run(&a),
        Command::Bearing(a) => bearing::run(&a),
    };
    if let Err(e) = result {
        eprintln!("hydrogenerator: {e}");
        std::process::exit(2);
    }
}
