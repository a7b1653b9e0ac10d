//! The Tolerances panel's boxes in `index.html`, generated from the key table
//! ([`KEYS`]) like the fit's checklist (`shell::fit::html`) and checked here: one text
//! box a continuous key, the main keys' in plain view, the others inside the panel's
//! `<details>`, each showing the panel's default half-width. After a change to the
//! table, `UPDATE_GOLDEN=1 cargo test -p aeropad-web` writes them.

#[cfg(test)]
use crate::core::state::tolerance::width_text;
#[cfg(test)]
use crate::core::state::ToleranceLink;
#[cfg(test)]
use crate::core::tolerance::{is_main, tolerable};
#[cfg(test)]
use aeropad_model::params::Key;

/// The id of key `key`'s tolerance box.
pub fn box_id(key: &str) -> String {
    format!("tol-{key}")
}

#[cfg(test)]
use crate::core::golden::symbol_html;

#[cfg(test)]
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('"', "&quot;")
        .replace('<', "&lt;")
}

/// One box with its label, on one line.
#[cfg(test)]
fn box_html(key: &Key, defaults: &ToleranceLink) -> String {
    let value = defaults.of(key.key).map(width_text).unwrap_or_default();
    let unit = if key.unit.is_empty() {
        "or %".to_string()
    } else {
        format!("{} or %", escape(key.unit))
    };
    format!(
        r#"<label class="tol-box" title="{}"><span class="sym">{}</span> ±<input type="text" id="{}" data-key="{}" value="{}" size="7" inputmode="decimal" autocomplete="off" aria-describedby="tol-alert"><span class="unit">{unit}</span></label>"#,
        escape(key.label),
        symbol_html(key.symbol),
        box_id(key.key),
        key.key,
        escape(&value),
    )
}

/// `html` with the block between `begin` and `end` replaced by the boxes of the keys
/// `main` selects; an error names a missing marker.
#[cfg(test)]
fn with_block(html: &str, begin: &str, end: &str, main: bool) -> Result<String, String> {
    let defaults = ToleranceLink::default();
    crate::core::golden::splice(html, begin, end, |indent| {
        let mut body = String::new();
        for (_, key) in tolerable().filter(|(_, k)| is_main(k) == main) {
            body.push_str(indent);
            body.push_str(&box_html(key, &defaults));
            body.push('\n');
        }
        body.push_str(indent);
        body
    })
}

#[cfg(test)]
const MAIN_BEGIN: &str =
    "<!-- tol:main (from the key table: crates/web/src/shell/tolerance/html.rs) -->\n";
#[cfg(test)]
const MAIN_END: &str = "<!-- /tol:main -->";
#[cfg(test)]
const MORE_BEGIN: &str =
    "<!-- tol:advanced (from the key table: crates/web/src/shell/tolerance/html.rs) -->\n";
#[cfg(test)]
const MORE_END: &str = "<!-- /tol:advanced -->";

/// `html` with both blocks of boxes as the key table says.
#[cfg(test)]
fn with_boxes(html: &str) -> Result<String, String> {
    let html = with_block(html, MAIN_BEGIN, MAIN_END, true)?;
    with_block(&html, MORE_BEGIN, MORE_END, false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn index_html_has_the_tolerance_boxes_of_the_key_table() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../index.html");
        let html = std::fs::read_to_string(&path).expect("index.html");
        let want = with_boxes(&html).expect("the markers");
        assert!(
            crate::core::golden::matches(&path, &want),
            "index.html's tolerance boxes differ from the key table: \
             run `UPDATE_GOLDEN=1 cargo test -p aeropad-web`"
        );
    }

    #[test]
    fn the_main_keys_are_in_plain_view_with_their_defaults() {
        let d = ToleranceLink::default();
        let main: Vec<String> = tolerable()
            .filter(|(_, k)| is_main(k))
            .map(|(_, k)| box_html(k, &d))
            .collect();
        assert_eq!(main.len(), 2);
        assert!(main[0].contains(r#"id="tol-km""#) && main[0].contains(r#"value="5%""#));
        assert!(main[1].contains(r#"id="tol-xn""#) && main[1].contains(r#"value="1""#));
        assert!(tolerable().all(|(_, k)| k.key != "n"));
    }
}
