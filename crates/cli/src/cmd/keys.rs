//! `aeropad keys`: the parameter table (keys, units, defaults, allowed ranges) that the
//! CLI flags, the URL query and the page's controls all share, as Markdown.

use crate::CliError;
use aeropad_model::params::KEYS;
use aeropad_model::query::format_number;
use clap::Args;
use std::io::Write;

/// Arguments of `aeropad keys` (none).
#[derive(Debug, Args)]
pub struct KeysArgs {}

impl KeysArgs {
    /// Print the table.
    pub fn run(&self, out: &mut dyn Write) -> Result<(), CliError> {
        writeln!(
            out,
            "| key | symbol | meaning | unit | default | allowed range |"
        )?;
        writeln!(out, "|---|---|---|---|---|---|")?;
        for k in KEYS {
            let unit = if k.unit.is_empty() { "–" } else { k.unit };
            writeln!(
                out,
                "| `{}` | {} | {} | {} | {} | {} … {} |",
                k.key,
                k.symbol,
                k.label,
                unit,
                format_number(k.default_display()),
                format_number(k.min),
                format_number(k.max)
            )?;
        }
        Ok(())
    }
}
