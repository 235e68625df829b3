//! `hydrogenerator`: analyses of the machines and the FMU's build helpers.
//!
//! Every analysis takes `--machine NAME|FILE` and `--set name=value` with the same names as
//! the FMU parameters and inputs (e.g. `--set f_grid=0 --set excitation=0` for the
//! non-rotating, unmagnetised machine) and prints a text table, JSON with `--json` or CSV with
//! `--csv` (the contract is docs/cli.md), and draws its picture with `--plot FILE.svg|png`.

mod bearing;
mod bearing_maps;
mod campbell;
mod common;
mod describe;
mod frf;
mod harmonic;
mod linearised;
mod matrices;
mod mode_table;
mod modes;
mod orbit;
mod params;
mod pictures;
mod plot;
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
    /// Every input and parameter of a machine: unit, range, default and the machine's value, by model part.
    Params(params::Args),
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
    /// Steady response to the loads that turn with the rotor (unbalance, shapes), harmonic by harmonic, on the linearised time-domain equations (force and response spectra).
    Harmonic(harmonic::Args),
    /// Tilting-pad bearing coefficients at a journal position (pad solver and time-domain model).
    Bearing(bearing::Args),
    /// Precompute the tilting-pad coefficient maps of machines into a folder, or verify them.
    BearingMaps(bearing_maps::Args),
    /// The linear equations of motion M, C, K, f at the operating point (dense, JSON).
    Matrices(matrices::Args),
}

/// A closed standard output (`| head`) ends the program quietly: on Unix the default action of
/// SIGPIPE (Rust ignores it, so that every print to the closed pipe would panic); elsewhere a
/// panic hook that turns the print's "Broken pipe" panic into exit status 0.
fn quiet_broken_pipe() {
    #[cfg(unix)]
    // SAFETY: called first in main, before any thread exists; SIG_DFL is a valid disposition.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let msg = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.starts_with("failed printing to stdout") {
            std::process::exit(0);
        }
        default(info);
    }));
}

fn main() {
    quiet_broken_pipe();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::ModelDescription(a) => describe::model_description(&a),
        Command::Documentation(a) => describe::documentation(&a),
        Command::Presets => describe::presets(),
        Command::Params(a) => params::run(&a),
        Command::Fmus => describe::fmus(),
        Command::Modes(a) => modes::run(&a),
        Command::Campbell(a) => campbell::run(&a),
        Command::Frf(a) => frf::run(&a),
        Command::Orbit(a) => orbit::run(&a),
        Command::Simulate(a) => simulate::run(&a),
        Command::Ump(a) => ump::run(&a),
        Command::Harmonic(a) => harmonic::run(&a),
        Command::Bearing(a) => bearing::run(&a),
        Command::Matrices(a) => matrices::run(&a),
        Command::BearingMaps(a) => bearing_maps::run(&a),
    };
    if let Err(e) = result {
        eprintln!("hydrogenerator: {e}");
        std::process::exit(2);
    }
}
