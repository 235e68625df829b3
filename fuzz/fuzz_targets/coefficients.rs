//! The bearing coefficient-table parser (`[bearing.*.coefficients] file = ...` tables: 17
//! numbers a row): a table or a typed error, never a panic.
#![no_main]

use hydrogenerator::bearing::map::CurveSet;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let _ = CurveSet::parse_table(text, 10.0, "fuzz.txt");
});
