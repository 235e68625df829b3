//! The resource-location URI parser (FMI 2.0 `fmuResourceLocation`, FMI 3.0
//! `resourcePath`-style file URIs) for both path styles, and percent decoding.
#![no_main]

use hydrogenerator::fmi::uri::{file_uri_to_local, percent_decode, PathStyle};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(s) = std::str::from_utf8(data) else { return };
    let _ = percent_decode(s);
    let _ = file_uri_to_local(s, PathStyle::Posix);
    let _ = file_uri_to_local(s, PathStyle::Windows);
});
