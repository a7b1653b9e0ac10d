//! Fuzz target `query`: the URL query codec: `parse_query` on arbitrary text, then the `encode_query` round trip.
//! Properties: see `aeropad_fuzz::query_check::check_query`.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = aeropad_fuzz::query_check::check_query(data) {
        panic!("property violated: {violation}");
    }
});
