//! The model-parameter flags shared by every subcommand, generated from the one key
//! table [`aeropad_model::params::KEYS`] (so the CLI, the URL and the UI agree), plus
//! `--preset`. Flatten [`ParamFlags`] into a subcommand's derive struct to get them.

use crate::error::CliError;
use aeropad_model::params::{Group, Key, ParamError, Params, KEYS};
use aeropad_model::presets;
use aeropad_model::query::format_number;
use clap::builder::{PossibleValue, PossibleValuesParser};
use clap::{Arg, ArgAction, ArgMatches, Command};

/// Help heading of the main parameters (k_m, x_n).
const MAIN_HEADING: &str = "Model parameters (display units; applied after --preset)";
/// Help heading of the other parameters.
const ADVANCED_HEADING: &str = "Advanced model parameters";

/// `--preset NAME` and `--KEY VALUE` for every key of [`KEYS`], as given on the
/// command line (text, display units). Turned into [`Params`] by [`ParamFlags::resolve`],
/// which reports bad values as [`ParamError`]s naming the key.
#[derive(Debug, Clone, Default)]
pub struct ParamFlags {
    /// Preset name (one of [`presets::NAMES`]), if given.
    pub preset: Option<String>,
    /// Explicit `--KEY VALUE` flags, in the order of [`KEYS`].
    pub values: Vec<(&'static Key, String)>,
}

impl ParamFlags {
    /// Whether `--KEY` was given explicitly.
    pub fn has(&self, key: &str) -> bool {
        self.values.iter().any(|(k, _)| k.key == key)
    }

    /// The preset selected by `--preset`, if any.
    pub fn preset(&self) -> Result<Option<presets::Preset>, CliError> {
        match &self.preset {
            None => Ok(None),
            Some(name) => presets::preset(name).map(Some).ok_or_else(|| {
                CliError::input(
                    "--preset",
                    format!(
                        "unknown preset `{name}` (known: {})",
                        presets::NAMES.join(", ")
                    ),
                )
            }),
        }
    }

    /// The parameters: the preset's primary set (or the defaults), then every explicit
    /// flag, then [`Params::validate`] for the cross-field rules (e.g. a < A).
    pub fn resolve(&self) -> Result<Params, CliError> {
        let base = self.preset()?.map_or_else(Params::default, |p| p.params);
        Ok(self.apply(base)?)
    }

    /// Every member of the selected preset's family (label, parameters), with the
    /// explicit flags applied to each member. Without `--preset`: the single curve of
    /// [`ParamFlags::resolve`], labelled `custom`.
    pub fn resolve_family(&self) -> Result<Vec<(String, Params)>, CliError> {
        match self.preset()? {
            None => Ok(vec![("custom".to_string(), self.resolve()?)]),
            Some(p) => p
                .family
                .into_iter()
                .map(|m| Ok((m.label, self.apply(m.params)?)))
                .collect(),
        }
    }

    /// Apply the explicit flags to `params` and validate the result.
    pub fn apply(&self, mut params: Params) -> Result<Params, ParamError> {
        for (k, text) in &self.values {
            let v = k.parse(text)?;
            params.set_display(k, v)?;
        }
        params.validate()?;
        Ok(params)
    }
}

/// One `Arg` per key of [`KEYS`] plus `--preset`.
///
/// Values are kept as text and parsed by [`Key::parse`], so errors name the key in the
/// model's own words. `allow_hyphen_values` makes `--xn -30` work like `--xn=-30` (and
/// makes `--xn --km` report "`xn`: `--km` is not a number" rather than a confusing flag error).
pub fn param_args() -> Vec<Arg> {
    let preset_values = presets::NAMES.iter().map(|&name| {
        let v = PossibleValue::new(name);
        match presets::preset(name) {
            Some(p) => v.help(p.description),
            None => v,
        }
    });
    let mut args = vec![Arg::new("preset")
        .long("preset")
        .value_name("NAME")
        .action(ArgAction::Set)
        .value_parser(PossibleValuesParser::new(preset_values))
        .help("Start from a figure's primary parameters; explicit flags override them")
        .help_heading(MAIN_HEADING)];
    args.extend(KEYS.iter().map(key_arg));
    args
}

fn key_arg(k: &'static Key) -> Arg {
    let unit = if k.unit.is_empty() { "-" } else { k.unit };
    let help = format!(
        "{}: {} [{}], {} … {}{}, default {}",
        k.symbol,
        k.label,
        unit,
        format_number(k.min),
        format_number(k.max),
        if k.integer { ", whole" } else { "" },
        format_number(k.default_display()),
    );
    let mut arg = Arg::new(k.key)
        .long(k.key)
        .value_name(if k.unit.is_empty() { "VALUE" } else { k.unit })
        .action(ArgAction::Set)
        .num_args(1)
        .allow_hyphen_values(true)
        .help(help)
        .help_heading(if k.group == Group::Main {
            MAIN_HEADING
        } else {
            ADVANCED_HEADING
        });
    if k.key.contains('_') {
        // `--sup-a` as well as `--sup_a`.
        arg = arg.alias(k.key.replace('_', "-"));
    }
    arg
}

impl clap::FromArgMatches for ParamFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        Ok(ParamFlags {
            preset: m.get_one::<String>("preset").cloned(),
            values: KEYS
                .iter()
                .filter_map(|k| m.get_one::<String>(k.key).map(|v| (k, v.clone())))
                .collect(),
        })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl clap::Args for ParamFlags {
    fn augment_args(cmd: Command) -> Command {
        cmd.args(param_args())
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

/// Value parser for the subcommands' own numeric flags (`--load`, `--h-um`, …): a
/// finite decimal number; NaN, infinities and 1e400 are rejected.
pub fn finite_f64(text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    if v.is_finite() {
        Ok(if v == 0.0 { 0.0 } else { v })
    } else {
        Err(format!("`{text}` is not a finite number"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flags(pairs: &[(&str, &str)]) -> ParamFlags {
        ParamFlags {
            preset: None,
            values: pairs
                .iter()
                .map(|(k, v)| {
                    (
                        aeropad_model::params::key(k).expect("known key"),
                        v.to_string(),
                    )
                })
                .collect(),
        }
    }

    #[test]
    fn one_arg_per_key_plus_preset() {
        let args = param_args();
        assert_eq!(args.len(), KEYS.len() + 1);
        for k in KEYS {
            assert!(
                args.iter().any(|a| a.get_long() == Some(k.key)),
                "{}",
                k.key
            );
        }
    }

    #[test]
    fn flags_override_preset_and_cross_rules_are_checked() {
        let mut f = flags(&[("km", "2e5")]);
        f.preset = Some("fig10".into());
        let p = f.resolve().unwrap();
        assert_eq!(p.km, 2e5);
        assert!((p.xn + 25e-6).abs() < 1e-18);
        let e = flags(&[("sup_a", "70")]).resolve().unwrap_err();
        assert!(e.to_string().contains("sup_a"), "{e}");
    }

    #[test]
    fn family_applies_flags_to_every_member() {
        let mut f = flags(&[("ps", "0.6")]);
        f.preset = Some("fig7".into());
        let fam = f.resolve_family().unwrap();
        assert_eq!(fam.len(), 4);
        assert!(fam.iter().all(|(_, p)| (p.ps - 6e5).abs() < 1e-6));
        let xn: Vec<f64> = fam.iter().map(|(_, p)| (p.xn * 1e6).round()).collect();
        assert_eq!(xn, [0.0, -10.0, -20.0, -30.0]);
    }

    #[test]
    fn finite_f64_rejects_non_finite() {
        assert_eq!(finite_f64("-30"), Ok(-30.0));
        assert!(finite_f64("NaN").is_err());
        assert!(finite_f64("1e400").is_err());
        assert!(finite_f64("inf").is_err());
        assert!(finite_f64("x").is_err());
    }
}
