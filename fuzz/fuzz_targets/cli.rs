//! Fuzz target `cli`: the `aeropad` command line: `Cli::try_parse_from` on argument vectors, then `Command::run` into a buffer.
//! Properties: see `aeropad_fuzz::cli_check::check_cli`.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Err(violation) = aeropad_fuzz::cli_check::check_cli(data) {
        panic!("property violated: {violation}");
    }
});
