//! The serialized FMU state (format 6): self-contained, validated after the checksum,
//! bit-exact when restored by the same instance (current simulation reused) or by a fresh one
//! (simulation rebuilt from the state's own machine), refused when it is of an older format.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use hydrogenerator::fmi::description::{Causality, VarType};
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::state_bytes;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::fmu::variables;
use std::ptr::null_mut;

/// Serialize the instance's current state.
fn serialize(f: &Fmu) -> Vec<u8> {
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), FMI2_OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), FMI2_OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr(), size), FMI2_OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), FMI2_OK);
        buf.into_iter().map(|b| b as u8).collect()
    }
}

/// Deserialize `bytes` into `f` and set it; the status of the deserialisation.
fn restore(f: &Fmu, bytes: &[u8]) -> fmi2Status {
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        let st = fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut s);
        if st == FMI2_OK {
            assert_eq!(fmi2SetFMUstate(f.c, s), FMI2_OK);
            assert_eq!(fmi2FreeFMUstate(f.c, &mut s), FMI2_OK);
        } else {
            assert!(s.is_null());
        }
        st
    }
}

fn run(f: &Fmu, t0: f64, n: usize, h: f64) -> Vec<Vec<u64>> {
    let mut t = t0;
    (0..n)
        .map(|_| {
            assert_eq!(f.step(t, h), FMI2_OK, "{:?}", f.log.errors());
            t += h;
            f.outputs().iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

#[test]
fn every_preset_restores_bit_exactly_in_the_same_and_in_a_fresh_instance() {
    for (name, _) in hydrogenerator::machine::PRESETS {
        let f = Fmu::new("saved");
        assert_eq!(f.set_string("machine", name), FMI2_OK);
        assert_eq!(f.set_real("excitation", 0.9), FMI2_OK);
        f.init();
        let _ = run(&f, 0.0, 5, 0.01);
        let bytes = serialize(&f);
        let reference = run(&f, 0.05, 20, 0.01);
        // the same instance: its simulation was built from the same machine, it is reused
        let t = std::time::Instant::now();
        assert_eq!(restore(&f, &bytes), FMI2_OK, "{name}: {:?}", f.log.errors());
        let same = t.elapsed();
        assert_eq!(run(&f, 0.05, 20, 0.01), reference, "{name}: same instance");
        // a fresh instance (only instantiated): the simulation is built from the state's machine
        let g = Fmu::new("fresh");
        let t = std::time::Instant::now();
        assert_eq!(restore(&g, &bytes), FMI2_OK, "{name}: {:?}", g.log.errors());
        let fresh = t.elapsed();
        assert_eq!(g.get_string("machine"), *name);
        assert_eq!(run(&g, 0.05, 20, 0.01), reference, "{name}: fresh instance");
        eprintln!(
            "{name}: {} bytes, restore {same:.2?} (same instance), {fresh:.2?} (fresh)",
            bytes.len()
        );
    }
}

#[test]
fn a_machine_file_edited_after_saving_does_not_change_the_restored_run() {
    let dir = std::env::temp_dir().join(format!("hg-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("machine.toml");
    let text = std::fs::read_to_string("src/machine/presets/krangfors_g2.toml").unwrap();
    std::fs::write(&path, &text).unwrap();
    let f = Fmu::new("file");
    assert_eq!(f.set_string("machine", path.to_str().unwrap()), FMI2_OK);
    f.init();
    let _ = run(&f, 0.0, 5, 0.01);
    let bytes = serialize(&f);
    let reference = run(&f, 0.05, 20, 0.01);
    // the file changes (another shaft), then disappears: the state carries its own machine
    std::fs::write(&path, text.replace("shaft.alpha = 0.32", "shaft.alpha = 0.5")).unwrap();
    let g = Fmu::new("edited");
    assert_eq!(restore(&g, &bytes), FMI2_OK, "{:?}", g.log.errors());
    assert_eq!(g.get_real("shaft.alpha"), 0.32);
    assert_eq!(run(&g, 0.05, 20, 0.01), reference);
    std::fs::remove_dir_all(&dir).unwrap();
    let h = Fmu::new("gone");
    assert_eq!(restore(&h, &bytes), FMI2_OK, "{:?}", h.log.errors());
    assert_eq!(run(&h, 0.05, 20, 0.01), reference);
}

/// Offset of the model payload in a framed FMI 2.0 state: magic, version, GUID, payload
/// length, then the experiment's fields (`state_bytes::ExperimentBytes`) and the payload's
/// length.
fn model_payload_offset(bytes: &[u8]) -> usize {
    let glen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    16 + glen + 8 + (1 + 8 + 1 + 8 + 1 + 8 + 8 + 8) + 8
}

/// The frame's body (between the payload length and the CRC).
fn body(bytes: &[u8]) -> &[u8] {
    let glen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    &bytes[16 + glen + 8..bytes.len() - 4]
}

/// The model payload's sections in a frame's body: (tag, byte range of the section's body).
fn sections(body: &[u8]) -> Vec<([u8; 4], std::ops::Range<usize>)> {
    // the experiment's fields, the payload's length, the model's format version
    let mut at = (1 + 8 + 1 + 8 + 1 + 8 + 8 + 8) + 8 + 8;
    let mut out = Vec::new();
    while at + 12 <= body.len() {
        let tag: [u8; 4] = body[at..at + 4].try_into().unwrap();
        let n = u64::from_le_bytes(body[at + 4..at + 12].try_into().unwrap()) as usize;
        out.push((tag, at + 12..at + 12 + n));
        at += 12 + n;
    }
    assert_eq!(at, body.len());
    out
}

#[test]
fn a_state_of_an_older_format_is_refused_with_the_reason() {
    let f = Fmu::new("old");
    f.init();
    let bytes = serialize(&f);
    let at = model_payload_offset(&bytes);
    let mut b = body(&bytes).to_vec();
    let off = at - (16 + u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize + 8);
    b[off..off + 8].copy_from_slice(&3u64.to_le_bytes());
    let old = state_bytes::frame(&guid().into_string().unwrap(), &b);
    assert_eq!(restore(&f, &old), FMI2_ERROR);
    let e = f.log.errors().pop().unwrap();
    assert!(e.contains("format 3") && e.contains("format 9"), "{e}");
}

/// The experiment of issue 15: change one 8-byte word of a state anywhere after the frame's
/// header, frame it again with a correct checksum, and restore it. Every such state must be
/// refused, or restore a run whose parameters are within their ranges, whose outputs are
/// finite, and whose next step returns a status (an OK step again with finite outputs).
fn reframed_words(machine: &str, words: &[f64], skip_parameters: bool) -> (usize, usize) {
    let md = variables::model_description();
    let f = Fmu::new("source");
    assert_eq!(f.set_string("machine", machine), FMI2_OK);
    f.init();
    let _ = run(&f, 0.0, 3, 0.01);
    let bytes = serialize(&f);
    let g = guid().into_string().unwrap();
    let b0 = body(&bytes).to_vec();
    let target = Fmu::new("target");
    assert_eq!(target.set_string("machine", machine), FMI2_OK);
    target.init();
    // after every attempt the target goes back to this state (from the error state a refused
    // state leaves, too)
    let mut good: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(target.c, &mut good), FMI2_OK) };
    let back = || unsafe { assert_eq!(fmi2SetFMUstate(target.c, good), FMI2_OK) };
    let (mut tried, mut accepted) = (0, 0);
    let full = std::env::var("HG_REFRAME_FULL").is_ok();
    let sections = sections(&b0);
    let section_of = |off: usize| sections.iter().find(|(_, r)| r.contains(&off)).map(|(t, _)| *t);
    for off in 0..b0.len().saturating_sub(7) {
        // every offset of the headers and the small sections; in the simulation's arrays of
        // numbers every fifth (HG_REFRAME_FULL: every one); with `skip_parameters` none in
        // the parameters (a changed bearing parameter rebuilds that machine's maps, seconds)
        match section_of(off).as_ref() {
            Some(b"SIM ") if !full && off % 5 != 0 => continue,
            Some(b"VALS" | b"MACH") if skip_parameters => continue,
            _ => {}
        }
        let w = words[off % words.len()];
        let mut b = b0.clone();
        if b[off..off + 8] == w.to_le_bytes() {
            continue;
        }
        b[off..off + 8].copy_from_slice(&w.to_le_bytes());
        tried += 1;
        if std::env::var("HG_DEBUG_REFRAME").is_ok() {
            eprintln!("try {off} {w:e}");
        }
        let st = restore(&target, &state_bytes::frame(&g, &b));
        if st != FMI2_OK {
            assert_eq!(st, FMI2_ERROR);
            back();
            continue;
        }
        accepted += 1;
        let mut status = FMI2_OK;
        unsafe { fmi2GetStatus(target.c, FMI2_DO_STEP_STATUS, &mut status) };
        for v in md.variables.iter().filter(|v| v.in_fmi2()) {
            let r = v.value_reference;
            match (&v.ty, v.causality) {
                (VarType::Real { min, max, .. }, Causality::Parameter | Causality::Input) => {
                    let mut x = f64::NAN;
                    assert_eq!(unsafe { fmi2GetReal(target.c, &r, 1, &mut x) }, FMI2_OK);
                    assert!(
                        x.is_finite() && min.is_none_or(|m| x >= m) && max.is_none_or(|m| x <= m),
                        "word {w:e} at {off}: {} = {x} outside its range",
                        v.name
                    );
                }
                (VarType::Real { .. }, Causality::Output) => {
                    let mut x = f64::NAN;
                    assert_eq!(unsafe { fmi2GetReal(target.c, &r, 1, &mut x) }, FMI2_OK);
                    assert!(x.is_finite(), "word {w:e} at {off}: output {} = {x}", v.name);
                }
                _ => {}
            }
        }
        let t = target.last_successful_time();
        let st = target.step(t, 0.01);
        assert!(
            [FMI2_OK, FMI2_DISCARD, FMI2_ERROR].contains(&st),
            "word {w:e} at {off}: step status {st}"
        );
        if st == FMI2_OK {
            assert!(target.outputs().iter().all(|x| x.is_finite()), "word {w:e} at {off}");
        }
        back();
    }
    (tried, accepted)
}

const WORDS: [f64; 9] = [0.0, f64::NAN, f64::INFINITY, -1.0, 1e300, 1e-310, 7.0, -3.5e9, 0.37];

#[test]
fn reframed_states_with_one_changed_word_are_refused_or_valid() {
    let mut total = (0, 0);
    let only = std::env::var("HG_REFRAME_MACHINE").ok();
    for (machine, skip_parameters) in [("prototype", false), ("krangfors_g2", false), ("paper_a_rig", true)] {
        if only.as_deref().is_some_and(|m| m != machine) {
            continue;
        }
        let (tried, accepted) = reframed_words(machine, &WORDS, skip_parameters);
        eprintln!("{machine}: {tried} re-framed states, {accepted} accepted");
        // the rig's state without its parameters is short (the pad states and the experiment)
        let least = if skip_parameters { 100 } else { 500 };
        assert!(tried > least, "{machine}: only {tried} re-framed states");
        total = (total.0 + tried, total.1 + accepted);
    }
    eprintln!("all: {} re-framed states, {} accepted", total.0, total.1);
}
