//! A tangent kept across communication steps (`Reuse::AcrossSteps`) under inputs that move at
//! every step: a state saved mid-run and restored (in the same and in a fresh simulation)
//! continues bit for bit, for every preset and for the flexible-rim presets reduced
//! (`rim.reduction = modal`, whose state is in its reduced coordinates). The stepper's saved linearisation point carries
//! the machine's inputs at that point, so that the restored run refactorises exactly the
//! tangent of the straight run although the step after the restore has other inputs.

use hydrogenerator::bytes::{Reader, Writer};
use hydrogenerator::machine::{Machine, PRESETS};
use hydrogenerator::sim::{self, InputRates, Inputs, MachineSim};

/// The inputs of step k: torque, field, grid voltage and frequency move at every step, with
/// rates over the step.
fn moving_inputs(k: usize, t_rated: f64) -> (Inputs, InputRates) {
    let x = k as f64;
    let inputs = Inputs {
        f_grid: 50.0 + 0.02 * (0.3 * x).sin(),
        excitation: 1.0 + 0.01 * (0.2 * x).cos(),
        t_hyd: t_rated * (0.5 + 0.05 * (0.1 * x).sin()),
        v_grid: 1.0 + 0.005 * (0.25 * x).sin(),
        ..Inputs::default()
    };
    let rates = InputRates {
        f_grid: 0.01 * (0.3 * x).cos(),
        t_hyd: 0.005 * t_rated * (0.1 * x).cos(),
        v_grid: 0.02,
        excitation: -0.01,
    };
    (inputs, rates)
}

/// A preset, or `NAME+reduced`: the flexible-rim preset with `rim.reduction = modal`.
fn build(name: &str) -> Box<dyn MachineSim> {
    let (preset, reduced) = match name.strip_suffix("+reduced") {
        Some(p) => (p, true),
        None => (name, false),
    };
    let m = Machine::load(preset, None).unwrap();
    let mut v = m.resolved_values();
    if reduced {
        v.set("rim.reduction", 1.0);
    }
    sim::build(&m, &v).unwrap()
}

fn run(s: &mut dyn MachineSim, from: usize, to: usize, h: f64, t_rated: f64) -> Vec<Vec<u64>> {
    (from..to)
        .map(|k| {
            let (i, r) = moving_inputs(k, t_rated);
            s.step_with_rates(h, &i, &r).unwrap();
            let o = s.outputs();
            [o.speed, o.t_el, o.airgap_min, o.bearing_fx, o.shaft_x, o.angle]
                .map(f64::to_bits)
                .to_vec()
        })
        .collect()
}

#[test]
fn a_restored_state_continues_bit_for_bit_under_inputs_that_move_at_every_step() {
    let reduced = ["prototype+reduced", "paper_b+reduced", "prototype_tilting_pad+reduced"];
    for name in PRESETS.iter().map(|(n, _)| *n).chain(reduced) {
        let mut a = build(name);
        // a modest torque the machine carries: the start's torque scale from a first run
        let t_rated = {
            let mut probe = build(name);
            probe.initialize(0.0, &Inputs::default()).unwrap();
            probe.outputs().t_el.abs().max(1e3)
        };
        let (i0, _) = moving_inputs(0, t_rated);
        a.initialize(0.0, &i0).unwrap();
        let h = 0.005;
        let _ = run(a.as_mut(), 0, 6, h, t_rated);
        let mut w = Writer::default();
        a.save(&mut w);
        let bytes = w.0;
        let reference = run(a.as_mut(), 6, 26, h, t_rated);
        let mut b = build(name);
        b.initialize(0.0, &i0).unwrap();
        b.load(&mut Reader::new(&bytes)).unwrap();
        assert_eq!(
            run(b.as_mut(), 6, 26, h, t_rated),
            reference,
            "{name}: fresh simulation"
        );
        a.load(&mut Reader::new(&bytes)).unwrap();
        assert_eq!(run(a.as_mut(), 6, 26, h, t_rated), reference, "{name}: same simulation");
    }
}
