//! The flexible rim at a grid frequency near zero: its geometric stiffness is split at the grid
//! speed only from `limits::SPLIT_MIN_GRID_FREQUENCY` on, at the 50 Hz speed below (as at
//! f_grid = 0). A subnormal f_grid (5e-324, found by the FMI call-sequence property test) made
//! the split's quotient overflow and every step fail with a singular effective matrix. Here
//! a subnormal or tiny f_grid, full and reduced rim, steps like f_grid = 0, and f_grid around
//! the floor steps with finite outputs.

use hydrogenerator::limits::SPLIT_MIN_GRID_FREQUENCY;
use hydrogenerator::machine::Machine;
use hydrogenerator::sim::{self, Inputs, OUTPUTS};

fn run(name: &str, set: &[(&str, f64)], f_grid: f64) -> Vec<f64> {
    let machine = Machine::load(name, None).expect("preset");
    let mut values = machine.resolved_values();
    for (k, v) in set {
        values.set(k, *v);
    }
    let mut s = sim::build(&machine, &values).expect("build");
    let inputs = Inputs {
        f_grid,
        ..Inputs::default()
    };
    s.initialize(0.0, &inputs)
        .unwrap_or_else(|e| panic!("{name} {set:?} f_grid {f_grid:e}: initialize: {e}"));
    for k in 0..10 {
        s.step(0.01, &inputs)
            .unwrap_or_else(|e| panic!("{name} {set:?} f_grid {f_grid:e}: step {k}: {e}"));
    }
    let o = s.outputs();
    OUTPUTS.iter().map(|d| (d.get)(&o)).collect()
}

#[test]
fn a_grid_frequency_near_zero_steps_like_standstill() {
    // with the G 6.3 unbalance of docs/analysis.md, so that every mechanical output has a
    // scale in the rated run
    let u = [("unbalance.mass", 50.2), ("unbalance.radius", 4.4)];
    for set in [&u[..], &[u[0], u[1], ("rim.reduction", 1.0)][..]] {
        let zero = run("prototype", set, 0.0);
        // each output's scale: the largest output of its unit in the rated run (the round-off
        // of a standstill run's small outputs is far below it)
        let rated = run("prototype", set, 50.0);
        let scale = |k: usize| {
            (0..OUTPUTS.len())
                .filter(|&j| OUTPUTS[j].unit == OUTPUTS[k].unit)
                .map(|j| rated[j].abs().max(zero[j].abs()))
                .fold(0.0, f64::max)
        };
        // the grid side is a convention at exactly 0 Hz (a dead grid: no terminal voltage, no
        // powers), so those outputs are compared among the tiny frequencies; the mechanics
        // with standstill's
        let mechanical = |k: usize| ["m", "rad", "N"].contains(&OUTPUTS[k].unit);
        let first = run("prototype", set, 5e-324);
        for f in [5e-324, 1e-300, 1e-160] {
            let tiny = run("prototype", set, f);
            for (k, b) in tiny.iter().enumerate() {
                // f_grid enters as the field speed 4π f/n, ≤ 1e-160 rad/s here: standstill
                let a = if mechanical(k) { zero[k] } else { first[k] };
                assert!(
                    (a - b).abs() <= 1e-9 * scale(k),
                    "{set:?} f_grid {f:e}: {} = {b:e} against {a:e}",
                    OUTPUTS[k].name
                );
            }
        }
        // across the floor: the split's reference changes, the run stays finite
        for f in [
            0.5 * SPLIT_MIN_GRID_FREQUENCY,
            SPLIT_MIN_GRID_FREQUENCY,
            2.0 * SPLIT_MIN_GRID_FREQUENCY,
        ] {
            let o = run("prototype", set, f);
            assert!(o.iter().all(|x| x.is_finite()), "{set:?} f_grid {f}: {o:?}");
        }
    }
}
