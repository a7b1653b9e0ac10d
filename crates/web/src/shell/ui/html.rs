//! The parameter controls' markup in `index.html`, generated from the key table
//! ([`KEYS`]) and checked here.
//!
//! The page used to build its 15 controls at start (`Ui::build`): 150 ms of the start's
//! task at 4× CPU in a profile of the load, and nothing to see until the wasm ran. The
//! markup is now in `index.html`, so the controls show at first paint and the start only
//! looks them up. This test keeps the HTML equal to what the table says; after a change
//! to the table, `UPDATE_GOLDEN=1 cargo test -p aeropad-web` writes it.
//!
//! Each control (one line of HTML, no white space inside it, so the DOM has exactly the
//! nodes the page built before): a `div.param[data-key]` with the label (symbol with its
//! `<sub>`, name, unit), the slider `#key`, the number field `#key-num`, the reset button
//! `#key-reset`, the spoken range `#key-range` and the error line `#key-err`. The slider
//! and the field show the default, as `Control::show` writes it.

use crate::core::fmt::{field_text, sig, MAX_DIGITS};
use crate::core::state::unit_suffix;
use crate::shell::ui::slider_bounds;
use aeropad_model::params::{Group, Key, KEYS};
use aeropad_model::query::format_number;

/// The three boxes of controls in `index.html`, by their marker name.
const BOXES: [&str; 3] = ["main", "advanced", "stability"];

/// The box a key's control is in (the moving mass lives with the stability view).
fn box_of(key: &Key) -> &'static str {
    match key.group {
        _ if key.key == "mass" => "stability",
        Group::Main => "main",
        Group::Advanced => "advanced",
    }
}

/// `s` as HTML text or attribute value.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Plain-text symbol for accessible names (`k_m` → `k m`).
fn spoken_symbol(symbol: &str) -> String {
    symbol.replace('_', " ")
}

/// `k_m` → `<span class="sym">k<sub>m</sub></span>`.
fn symbol_html(symbol: &str) -> String {
    let inner = match symbol.split_once('_') {
        Some((base, sub)) => format!("{}<sub>{}</sub>", esc(base), esc(sub)),
        None => esc(symbol),
    };
    format!(r#"<span class="sym">{inner}</span>"#)
}

fn label_html(key: &Key) -> String {
    let id = key.key;
    let unit = if key.unit.is_empty() {
        String::new()
    } else {
        format!(r#"<span class="unit"> [{}]</span>"#, esc(key.unit))
    };
    format!(
        r#"<label class="param-label" for="{id}" id="{id}-label">{} {}{unit}</label>"#,
        symbol_html(key.symbol),
        esc(key.label)
    )
}

fn range_html(key: &Key) -> String {
    let id = key.key;
    let value = key.default_display();
    let (lo, hi) = slider_bounds(key, value);
    let text = format_number(value);
    format!(
        r#"<input class="param-range" type="range" id="{id}" min="{}" max="{}" step="{}" value="{text}" aria-describedby="{id}-err" aria-valuetext="{}">"#,
        format_number(lo),
        format_number(hi),
        format_number(key.step),
        esc(&format!(
            "{}{}",
            sig(value, MAX_DIGITS),
            unit_suffix(key.unit)
        ))
    )
}

fn number_html(key: &Key) -> String {
    let id = key.key;
    let (step, mode) = if key.integer {
        ("1", "numeric")
    } else {
        ("any", "decimal")
    };
    let spoken = format!(
        "{} {}{}, exact value",
        spoken_symbol(key.symbol),
        key.label,
        unit_suffix(key.unit)
    );
    format!(
        r#"<input class="param-number" type="number" id="{id}-num" min="{}" max="{}" step="{step}" value="{}" inputmode="{mode}" aria-label="{}" aria-describedby="{id}-err {id}-range">"#,
        format_number(key.min),
        format_number(key.max),
        field_text(key.default_display()),
        esc(&spoken)
    )
}

fn reset_html(key: &Key) -> String {
    let id = key.key;
    let default_text = format!(
        "{}{}",
        format_number(key.default_display()),
        unit_suffix(key.unit)
    );
    let spoken = format!(
        "Reset {} to its default, {default_text}",
        spoken_symbol(key.symbol)
    );
    format!(
        r#"<button class="param-reset" type="button" id="{id}-reset" aria-label="{}" title="{}" data-at-default="true">↺</button>"#,
        esc(&spoken),
        esc(&format!("Reset to {default_text}"))
    )
}

/// One control, on one line.
fn control_html(key: &Key) -> String {
    let id = key.key;
    let allowed = format!(
        "allowed {} to {}{}",
        format_number(key.min),
        format_number(key.max),
        unit_suffix(key.unit)
    );
    format!(
        r#"<div class="param" data-key="{id}">{}<div class="param-inputs">{}{}{}</div><span class="visually-hidden" id="{id}-range">{}</span><p class="field-error" id="{id}-err" aria-live="polite" hidden></p></div>"#,
        label_html(key),
        range_html(key),
        number_html(key),
        reset_html(key),
        esc(&allowed)
    )
}

/// The markers around box `name`'s controls in `index.html`.
fn markers(name: &str) -> (String, String) {
    (
        format!("<!-- controls:{name} (from the key table: crates/web/src/shell/ui/html.rs) -->\n"),
        format!("<!-- /controls:{name} -->"),
    )
}

/// What belongs between box `name`'s markers: its controls, one a line, each line
/// indented as `indent`, and the end marker's own indent.
fn box_html(name: &str, indent: &str) -> String {
    let mut out = String::new();
    for key in KEYS.iter().filter(|k| box_of(k) == name) {
        out.push_str(indent);
        out.push_str(&control_html(key));
        out.push('\n');
    }
    out.push_str(indent);
    out
}

/// `html` with every box's controls as the key table says; an error names a missing
/// marker.
fn with_controls(html: &str) -> Result<String, String> {
    let mut out = html.to_owned();
    for name in BOXES {
        let (begin, end) = markers(name);
        out = crate::core::golden::splice(&out, &begin, &end, |indent| box_html(name, indent))?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_html_has_the_controls_of_the_key_table() {
        crate::core::golden::assert_index_html(with_controls, "controls");
    }

    #[test]
    fn every_key_has_one_control_in_one_box() {
        let html = BOXES.map(|b| box_html(b, "")).concat();
        for key in KEYS {
            let row = format!(r#"data-key="{}""#, key.key);
            assert_eq!(html.matches(&row).count(), 1, "{}", key.key);
        }
        assert_eq!(html.matches(r#"<div class="param""#).count(), KEYS.len());
    }

    #[test]
    fn text_is_escaped() {
        assert_eq!(esc(r#"a<b & "c">"#), "a&lt;b &amp; &quot;c&quot;&gt;");
        assert_eq!(
            symbol_html("x_bp"),
            r#"<span class="sym">x<sub>bp</sub></span>"#
        );
    }
}
