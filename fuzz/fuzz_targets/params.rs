//! Fuzz target `params`: `Params::validate` → `solve_curve` / `solve_passive` on parameter sets with arbitrary f64 fields.
//! Properties: see `aeropad_fuzz::params_check::check_params`.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = aeropad_fuzz::params_check::check_params(data) {
        panic!("property violated: {violation}");
    }
});
