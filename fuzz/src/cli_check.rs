//! Property checks of the `aeropad` command line (`aeropad_cli`) on argument vectors
//! decoded from fuzz bytes: parsing never panics; every rejection is one line naming
//! the flag or key, with the exit code of `main_with_args`; accepted parameters are the
//! ones the URL codec accepts; successful output holds no NaN and infinity only at
//! flagged folds. Used by the `cli` fuzz target and `crates/cli/tests/fuzz_regressions.rs`.

use crate::reader::Reader;
use aeropad_cli::args::ParamFlags;
use aeropad_cli::cmd::curve::Method;
use aeropad_cli::error::EXIT_BAD_INPUT;
use aeropad_cli::{clap_error_line, Cli, CliError, Command};
use aeropad_model::export::CURVE_COLUMNS;
use aeropad_model::params::{Params, KEYS};
use aeropad_model::query::{parse_query, percent_encode};
use aeropad_model::SolveError;
use clap::error::{ContextKind, ContextValue};
use clap::{CommandFactory, Parser};
use std::ffi::OsString;

/// At most this many arguments after the program name (keeps each run short).
const MAX_ARGS: usize = 12;

/// Subcommand chosen by the first byte (unless it asks for none).
const SUBCOMMANDS: &[&str] = &["curve", "point", "partials", "keys", "tune"];

/// Words of the command line besides `--KEY` for every key of the table.
const WORDS: &[&str] = &[
    "curve",
    "point",
    "partials",
    "keys",
    "tune",
    "help",
    "--preset",
    "fig7",
    "fig10",
    "fig11",
    "--family",
    "--passive",
    "--method",
    "fast",
    "paper",
    "--load",
    "--h-um",
    "--p1-mpa",
    "--x-um",
    "--help",
    "-h",
    "--version",
    "-V",
    "--",
    "-",
    "--sup-a",
    "--sup-b",
    "-30",
    "0",
    "-0",
    "1e400",
    "NaN",
    "inf",
    "-inf",
    "0x10",
    "",
    " ",
    "1e-320",
    "250000",
    "120",
    "12",
    "0.45",
    "30",
    "1.5",
    "-1",
    "2.5",
    "1e5",
    "+5",
    "5e",
    ".",
    "%41",
    "\u{FEFF}1",
    "\u{b5}m",
];

/// The argument vector encoded by `data` (program name first). Each argument is a word
/// of [`WORDS`] or a `--KEY`, a number printed from 8 bytes, a short literal (lossy UTF-8,
/// or raw bytes on Unix); a joiner byte glues the next argument on with `=`.
pub fn decode_argv(data: &[u8]) -> Vec<OsString> {
    let mut r = Reader::new(data);
    let mut argv = vec![OsString::from("aeropad")];
    let first = r.u8();
    if first < 240 {
        argv.push(SUBCOMMANDS[usize::from(first) % SUBCOMMANDS.len()].into());
    }
    let mut join = false;
    while !r.is_empty() && argv.len() <= MAX_ARGS {
        let b = r.u8();
        let arg: OsString = match b {
            0..=199 => {
                let i = usize::from(b) % (WORDS.len() + KEYS.len());
                match WORDS.get(i) {
                    Some(w) => (*w).into(),
                    None => format!("--{}", KEYS[i - WORDS.len()].key).into(),
                }
            }
            200..=219 => format!("{}", f64::from_bits(r.u64())).into(),
            220..=239 => {
                let mantissa = r.u64() as i32;
                let exp = i32::from(r.u8() % 16) - 8;
                format!("{mantissa}e{exp}").into()
            }
            240..=249 => {
                let n = usize::from(r.u8() % 32);
                String::from_utf8_lossy(r.take(n)).into_owned().into()
            }
            250..=254 => {
                join = true;
                continue;
            }
            255 => {
                let n = usize::from(r.u8() % 16);
                raw_os_string(r.take(n))
            }
        };
        let glue = join && argv.len() > 1;
        match argv.last_mut() {
            Some(last) if glue => {
                last.push("=");
                last.push(arg);
            }
            _ => argv.push(arg),
        }
        join = false;
    }
    argv
}

#[cfg(unix)]
fn raw_os_string(bytes: &[u8]) -> OsString {
    use std::os::unix::ffi::OsStringExt;
    OsString::from_vec(bytes.to_vec())
}

#[cfg(not(unix))]
fn raw_os_string(bytes: &[u8]) -> OsString {
    String::from_utf8_lossy(bytes).into_owned().into()
}

/// Check every property on the command line decoded from `data`.
pub fn check_cli(data: &[u8]) -> Result<(), String> {
    let argv = decode_argv(data);
    check_argv(&argv).map_err(|e| format!("argv {argv:?}: {e}"))
}

fn check_argv(argv: &[OsString]) -> Result<(), String> {
    let cli = match Cli::try_parse_from(argv) {
        Ok(cli) => cli,
        Err(e) => return check_clap_error(&e),
    };
    if let Some(flags) = param_flags(&cli.command) {
        check_same_as_url(flags)?;
    }
    // Bounded work: only the steady commands and the key table run; not tuning (a root
    // search over curves), the paper's procedure (seconds) or the dynamics commands.
    match &cli.command {
        Command::Curve(a) if a.method == Method::Paper => return Ok(()),
        Command::Curve(_) | Command::Point(_) | Command::Partials(_) | Command::Keys(_) => {}
        _ => return Ok(()),
    }
    let mut out = Vec::new();
    match cli.command.run(&mut out) {
        Ok(()) => check_output(&cli.command, &out),
        Err(e) => check_run_error(&cli.command, &e),
    }
}

/// A clap error: `main_with_args` prints help/version on stdout (exit 0) and anything
/// else as one stderr line (exit 2) that must name the offending argument.
fn check_clap_error(e: &clap::Error) -> Result<(), String> {
    let text = e.to_string();
    if text.trim().is_empty() {
        return Err(format!("clap error {:?} renders empty", e.kind()));
    }
    if !e.use_stderr()
        || e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    {
        return Ok(());
    }
    let line = clap_error_line(e);
    if line.contains('\n') || !line.starts_with("error:") {
        return Err(format!("clap error line {line:?} is not one `error:` line"));
    }
    // The line names the argument. Clap's rendering drops control characters (and the
    // escape sequences they start), a newline splits the message and `clap_error_line`
    // trims the pieces, so only the part before the first control character, trimmed,
    // must appear verbatim.
    if let Some(ContextValue::String(arg)) = e.get(ContextKind::InvalidArg) {
        let printable = arg.split(char::is_control).next().unwrap_or("").trim();
        if !line.contains(printable) {
            return Err(format!("clap error line {line:?} does not name `{arg}`"));
        }
    }
    Ok(())
}

/// The model-parameter flags of a subcommand that has them.
fn param_flags(c: &Command) -> Option<&ParamFlags> {
    match c {
        Command::Curve(a) => Some(&a.params),
        Command::Point(a) => Some(&a.params),
        Command::Partials(a) => Some(&a.params),
        Command::Tune(a) => Some(&a.params),
        _ => None,
    }
}

/// The CLI and the URL codec enforce the same rules from the same key table: without a
/// preset, `--KEY TEXT` flags give the same parameters (or an error on the same key) as
/// `?KEY=TEXT`. (Values the codec refuses for length alone, > 256 bytes encoded, are left out.)
fn check_same_as_url(flags: &ParamFlags) -> Result<(), String> {
    if flags.preset.is_some() {
        return Ok(());
    }
    let values: Vec<(&str, String)> = flags
        .values
        .iter()
        .map(|(k, text)| (k.key, percent_encode(text)))
        .collect();
    if values.iter().any(|(_, v)| v.len() > 256) {
        return Ok(());
    }
    let encoded: Vec<String> = values.iter().map(|(k, v)| format!("{k}={v}")).collect();
    let q = parse_query(&encoded.join("&"), &[]);
    match flags.apply(Params::default()) {
        Ok(p) if q.errors.is_empty() && q.params == p => Ok(()),
        Ok(p) => Err(format!(
            "CLI accepts {p:?}; the URL {:?} gives {:?} with errors {:?}",
            encoded.join("&"),
            q.params,
            q.errors
        )),
        Err(e) if q.errors.iter().any(|qe| qe.key() == e.key()) => Ok(()),
        Err(e) => Err(format!(
            "CLI refuses `{}` ({e}); the URL {:?} gives errors {:?}",
            e.key(),
            encoded.join("&"),
            q.errors
        )),
    }
}

/// A failed run: exit code 2, one line, naming a given key or a real flag.
fn check_run_error(c: &Command, e: &CliError) -> Result<(), String> {
    let line = e.one_line();
    if e.exit_code() != EXIT_BAD_INPUT || line.is_empty() || line.contains('\n') {
        return Err(format!("error {e:?}: exit {} line {line:?}", e.exit_code()));
    }
    let given =
        |key: &str| param_flags(c).is_some_and(|f| f.values.iter().any(|(k, _)| k.key == key));
    match e {
        CliError::Param(pe) => {
            let in_table = KEYS.iter().any(|k| k.key == pe.key());
            let cross = matches!(pe, aeropad_model::ParamError::Inconsistent { .. });
            // A preset member may break a cross rule with a key that was not given.
            if !in_table || !(cross || given(pe.key())) {
                return Err(format!("parameter error {pe:?} does not name a given key"));
            }
            Ok(())
        }
        CliError::Solve(SolveError::Param(pe)) => {
            Err(format!("parameters validated, then refused: {pe:?}"))
        }
        CliError::Solve(_) => Ok(()),
        CliError::Input { flag, .. } => {
            let name = subcommand_name(c);
            let cmd = Cli::command();
            let has_flag = cmd.find_subcommand(name).is_some_and(|s| {
                s.get_arguments().any(|a| {
                    a.get_long()
                        .is_some_and(|l| flag.strip_prefix("--") == Some(l))
                })
            });
            if has_flag {
                Ok(())
            } else {
                Err(format!(
                    "input error names `{flag}`, not a flag of `{name}`"
                ))
            }
        }
        // An arbitrary operating point may overflow the linearisation: refused, named.
        CliError::NonFinite { .. } if matches!(c, Command::Partials(_)) => Ok(()),
        CliError::NonFinite { field } => Err(format!("the solver returned a non-finite `{field}`")),
        CliError::Io(io) => Err(format!("writing to a Vec failed: {io}")),
    }
}

/// Name of a subcommand that [`check_argv`] runs.
fn subcommand_name(c: &Command) -> &'static str {
    match c {
        Command::Curve(_) => "curve",
        Command::Point(_) => "point",
        Command::Partials(_) => "partials",
        Command::Tune(_) => "tune",
        _ => "keys",
    }
}

/// A successful run's output: CSV or JSON with every number finite, except the
/// stiffness columns at rows flagged as folds (`inf` in CSV, `null` in JSON).
fn check_output(c: &Command, out: &[u8]) -> Result<(), String> {
    let text = std::str::from_utf8(out).map_err(|e| format!("output is not UTF-8: {e}"))?;
    match c {
        Command::Curve(a) => check_csv(text, a.family),
        Command::Point(_) => check_json(text, &["stiffness_n_per_um", "k_valve_n_per_um"]),
        Command::Partials(_) => check_json(text, &["k_n_per_um", "kvalve_n_per_um"]),
        Command::Keys(_) if text.lines().count() == KEYS.len() + 2 => Ok(()),
        Command::Keys(_) => Err("the key table has the wrong number of lines".into()),
        _ => Ok(()),
    }
}

/// The first CSV columns, in order (the stable output contract): the first ten of
/// the one list the CLI writes.
const CONTRACT_COLUMNS: &[&str] = CURVE_COLUMNS.split_at(10).0;

/// The values each text column may hold; every other column is a number.
const TEXT_COLUMNS: &[(&str, &[&str])] = &[
    ("zone", &["bypass", "regulation", "saturation", "passive"]),
    ("mark", &["", "B", "C", "B+C"]),
    ("fold", &["true", "false"]),
    ("stable", &["true", "false", ""]),
];

fn check_csv(text: &str, family: bool) -> Result<(), String> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let skip = usize::from(family);
    if !header[skip..].starts_with(CONTRACT_COLUMNS) || (family && header[0] != "member") {
        return Err(format!("CSV header {header:?}"));
    }
    let col = |name: &str| header.iter().position(|h| *h == name);
    let fold = col("fold").ok_or("CSV without a `fold` column")?;
    let infinite_ok = [col("stiffness_n_per_um"), col("k_valve_n_per_um")];
    let mut rows = 0;
    for line in lines {
        rows += 1;
        // A family's member label is the only field that may be quoted (and hold commas).
        let fields: Vec<&str> = match (family, line.strip_prefix('"')) {
            (true, Some(rest)) => {
                let end = rest
                    .find("\",")
                    .ok_or_else(|| format!("bad quoted label in {line:?}"))?;
                std::iter::once(&rest[..end])
                    .chain(rest[end + 2..].split(','))
                    .collect()
            }
            _ => line.split(',').collect(),
        };
        if fields.len() != header.len() {
            return Err(format!("row {rows} has {} fields: {line:?}", fields.len()));
        }
        let is_fold = fields[fold] == "true";
        for (i, f) in fields.iter().enumerate().skip(skip) {
            let bad = match TEXT_COLUMNS.iter().find(|(name, _)| *name == header[i]) {
                Some((_, allowed)) => !allowed.contains(f),
                None => match f.parse::<f64>() {
                    Ok(v) => {
                        v.is_nan()
                            || (v.is_infinite() && !(is_fold && infinite_ok.contains(&Some(i))))
                    }
                    Err(_) => true,
                },
            };
            if bad {
                return Err(format!(
                    "row {rows}: `{}` = {f:?} (fold = {is_fold})",
                    header[i]
                ));
            }
        }
    }
    if rows == 0 {
        return Err("curve CSV without rows".into());
    }
    Ok(())
}

fn check_json(text: &str, nullable: &[&str]) -> Result<(), String> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| format!("output is not JSON: {e}"))?;
    let obj = v.as_object().ok_or("JSON output is not an object")?;
    let fold = obj.get("fold").and_then(serde_json::Value::as_bool);
    for (k, v) in obj {
        let ok = match v {
            serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
            serde_json::Value::Null => nullable.contains(&k.as_str()) && fold == Some(true),
            serde_json::Value::Bool(_) | serde_json::Value::String(_) => true,
            _ => false,
        };
        if !ok {
            return Err(format!("JSON field `{k}` = {v} (fold = {fold:?})"));
        }
    }
    Ok(())
}
