//! `hydrogenerator bearing-maps`: the tilting-pad coefficient maps of machines, precomputed
//! into a folder (`make fmu` writes those of the shipped presets into the FMU's
//! `resources/bearing-maps/`, where the FMU reads them instead of running the pad solver at
//! initialisation; `bearing::map_cache`), or checked against the pad solver (`--verify`).

use hydrogenerator::bearing::map_cache;
use hydrogenerator::machine::{Machine, PRESETS};
use hydrogenerator::sim;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Folder to write the maps into (one `<key>.hgmap` per bearing geometry).
    #[arg(short, long, conflicts_with = "verify")]
    pub output: Option<PathBuf>,
    /// Recompute the maps with the pad solver and check that the files of this folder hold
    /// exactly them, byte for byte.
    #[arg(long)]
    pub verify: Option<PathBuf>,
    /// Machines (presets or files); default: every preset.
    #[arg(long = "machine")]
    pub machines: Vec<String>,
}

pub fn run(a: &Args) -> Result<(), String> {
    let names: Vec<String> = if a.machines.is_empty() {
        PRESETS.iter().map(|(n, _)| n.to_string()).collect()
    } else {
        a.machines.clone()
    };
    map_cache::clear();
    for name in &names {
        let m = Machine::load(name, None).map_err(|e| e.to_string())?;
        // building the machine computes its bearings' maps into the process cache
        sim::build_in(
            &m,
            &m.resolved_values(),
            &mut map_cache::MapContext {
                dir: None,
                log: &mut |s: &str| eprintln!("{name}: {s}"),
            },
        )
        .map_err(|e| format!("{name}: {e}"))?;
    }
    let maps = map_cache::cached();
    if let Some(dir) = &a.output {
        for (key, map) in &maps {
            let p = map_cache::write_file(dir, key, map).map_err(|e| format!("{}: {e}", dir.display()))?;
            println!(
                "wrote {} ({} bytes)",
                p.display(),
                std::fs::metadata(&p).map_or(0, |m| m.len())
            );
        }
        return Ok(());
    }
    let dir = a.verify.as_ref().ok_or("give --output DIR or --verify DIR")?;
    let mut bad = Vec::new();
    for (key, map) in &maps {
        let p = dir.join(key.file_name());
        match std::fs::read(&p) {
            Ok(b) if b == map_cache::encode(key, map) => {
                println!("{}: the pad solver's map, byte for byte", p.display())
            }
            Ok(_) => bad.push(format!("{}: differs from the pad solver's map", p.display())),
            Err(e) => bad.push(format!("{}: {e}", p.display())),
        }
    }
    if bad.is_empty() {
        Ok(())
    } else {
        Err(bad.join("; "))
    }
}
