//! The machine-file parser (TOML schema, parameters, shapes, coefficient tables given
//! inline), and the resolution of the parsed machine's parameters: an answer (a machine or a
//! typed error with a short message), never a panic, in bounded time.
#![no_main]

use hydrogenerator::machine::Machine;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match Machine::parse(text, "fuzz.toml") {
        Ok(m) => {
            let _ = m.effective_values();
        }
        Err(e) => {
            // messages quote at most a short excerpt of the file
            let msg = e.to_string();
            assert!(msg.len() < 4096, "message of {} bytes", msg.len());
        }
    }
});
