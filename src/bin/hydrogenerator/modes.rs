//! `hydrogenerator modes`: complex modes of the time-domain model's equations linearised about
//! the operating point (`analysis::operating`; every machine, its bearings and magnetic laws as
//! `simulate` runs them).

use crate::common::MachineArgs;
use hydrogenerator::analysis::operating::About;
use hydrogenerator::analysis::rim_modes::RimMode;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub m: MachineArgs,
    /// List at most this many modes (lowest natural frequencies).
    #[arg(long, default_value_t = 40)]
    pub max_modes: usize,
    /// Linearise about the running orbit (harmonic balance in this many harmonics of the
    /// rotation) instead of the static operating point.
    #[arg(long, value_name = "HARMONICS")]
    pub orbit_harmonics: Option<usize>,
}

/// One text line per mode of the flexible-rim model.
pub fn rim_table(ms: &[RimMode]) {
    println!(
        "{:>12} {:>12} {:>10}  {:<17} {:>3} {:<9} {:>12} note",
        "f_d [Hz]", "f_n [Hz]", "zeta", "kind", "n", "whirl", "stator [Hz]"
    );
    for m in ms {
        let note = if m.unstable {
            "UNSTABLE"
        } else if m.overdamped {
            "overdamped (real eigenvalue)"
        } else {
            ""
        };
        println!(
            "{:12.5} {:12.5} {:10.5}  {:<17} {:>3} {:<9} {:12.5} {note}",
            m.frequency_hz,
            m.natural_frequency_hz,
            m.damping_ratio,
            m.kind,
            m.wave_number,
            m.direction,
            m.fixed_frame_frequency_hz
        );
    }
}

pub fn run(a: &Args) -> Result<(), String> {
    let r = a.m.resolve()?;
    crate::linearised::warn_unused(&r, &a.m.sets);
    let about = match a.orbit_harmonics {
        Some(h) => About::Orbit { harmonics: h },
        None => About::Static,
    };
    crate::linearised::modes(&r, a.m.json, a.max_modes, about)
}
