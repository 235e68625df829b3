//! Heap allocations per communication step of each machine, counted by a global allocator
//! that counts the allocations of the calling thread. The rigid machines (on linear bearings
//! with the salient-pole model's states, and on tilting pads), the Paper A rig and the
//! flexible rim (the default machine with the salient-pole model, `paper_b`, full and reduced,
//! with the Maxwell law, and on tilting pads, whose film's state force goes into a work vector)
//! run on fixed-size kernels, work buffers and the stepper's buffers: a step allocates nothing.

use hydrogenerator::machine::Machine;
use hydrogenerator::sim::{self, Inputs, MachineSim};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: every call is forwarded unchanged to the system allocator; the counter is a
// thread-local `Cell` with a const initialiser (touching it never allocates).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: the caller's contract for `alloc` is passed on.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: `p` was allocated by `System` with layout `l` (alloc above).
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: the caller's contract for `realloc` is passed on.
        unsafe { System.realloc(p, l, new) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

/// Allocations per step of `steps` communication steps of `h` after a warm-up.
fn per_step(name: &str, set: &[(&str, f64)], h: f64, steps: u64) -> f64 {
    let m = Machine::load(name, None).unwrap();
    let mut v = m.resolved_values();
    if set.iter().any(|(k, x)| *k == "bearing.model" && *x == 1.0) {
        // the rigid machine on the tilting pads of the flexible-rim prototype
        let tp = Machine::load("prototype_tilting_pad", None).unwrap().resolved_values();
        for (k, x) in &tp.0 {
            if k.starts_with("bearing.upper.") || k.starts_with("bearing.lower.") {
                v.set(k, *x);
            }
        }
    }
    for (k, x) in set {
        v.set(k, *x);
    }
    let mut s: Box<dyn MachineSim> = sim::build(&m, &v).unwrap();
    let inputs = Inputs::default();
    s.initialize(0.0, &inputs).unwrap();
    for _ in 0..3 {
        s.step(h, &inputs).unwrap();
    }
    let before = allocations();
    for _ in 0..steps {
        s.step(h, &inputs).unwrap();
    }
    (allocations() - before) as f64 / steps as f64
}

#[test]
fn a_step_of_the_rigid_machines_the_rig_and_the_flexible_rim_allocates_nothing() {
    for (name, set) in [
        ("paper_a_rig", &[][..]),
        ("krangfors_g2", &[][..]),
        ("krangfors_g2", &[("electrical.model", 0.0)][..]),
        (
            "krangfors_g2",
            &[("bearing.model", 1.0), ("magnetic.k_m", 0.0), ("rotor.mass", 2000.0)][..],
        ),
        ("prototype", &[][..]),
        // the full rim with the Maxwell law: its state force pole by pole into a work vector
        ("prototype", &[("magnetic.model", 1.0)][..]),
        ("paper_b", &[][..]),
        // the reduced rim (rim.reduction = modal): its projected operators, pole rows and
        // dense tangent in buffers kept by the simulation, the Maxwell law through the pole rows
        ("prototype", &[("rim.reduction", 1.0)][..]),
        ("paper_b", &[("rim.reduction", 1.0)][..]),
        ("prototype", &[("rim.reduction", 1.0), ("magnetic.model", 1.0)][..]),
        ("prototype_tilting_pad", &[][..]),
        ("prototype_tilting_pad", &[("rim.reduction", 1.0)][..]),
    ] {
        for h in [1e-3, 1e-2] {
            let n = per_step(name, set, h, 20);
            eprintln!("{name} {set:?}, {h} s steps: {n} allocations per step");
            assert_eq!(n, 0.0, "{name} {set:?}: {n} heap allocations per {h} s step");
        }
    }
}
