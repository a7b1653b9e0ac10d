//! The fit's checklist in `index.html`, generated from the key table ([`KEYS`]) like
//! the parameter controls (`shell::ui::html`) and checked here: one checkbox a
//! continuous key (the orifice count is a whole number and is not fitted), checked for
//! [`DEFAULT_KEYS`]. After a change to the table, `UPDATE_GOLDEN=1 cargo test -p
//! aeropad-web` writes it.

#[cfg(test)]
use crate::core::fit::DEFAULT_KEYS;
use aeropad_model::params::{Key, KEYS};

/// The id of key `key`'s checkbox.
pub fn checkbox_id(key: &str) -> String {
    format!("fit-key-{key}")
}

/// The keys that can be fitted, in key-table order.
pub fn fittable() -> impl Iterator<Item = (usize, &'static Key)> {
    KEYS.iter().enumerate().filter(|(_, k)| !k.integer)
}

#[cfg(test)]
use crate::core::golden::symbol_html;

/// One checkbox with its label, on one line.
#[cfg(test)]
fn checkbox_html(key: &Key) -> String {
    let checked = if DEFAULT_KEYS.contains(&key.key) {
        " checked"
    } else {
        ""
    };
    format!(
        r#"<label class="fit-key" title="{}"><input type="checkbox" id="{}" value="{}"{checked}> {}</label>"#,
        key.label
            .replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('<', "&lt;"),
        checkbox_id(key.key),
        key.key,
        symbol_html(key.symbol)
    )
}

#[cfg(test)]
const BEGIN: &str = "<!-- fit:keys (from the key table: crates/web/src/shell/fit/html.rs) -->\n";
#[cfg(test)]
const END: &str = "<!-- /fit:keys -->";

/// `html` with the checklist as the key table says; an error names a missing marker.
#[cfg(test)]
fn with_checklist(html: &str) -> Result<String, String> {
    crate::core::golden::splice(html, BEGIN, END, |indent| {
        let mut body = String::new();
        for (_, key) in fittable() {
            body.push_str(indent);
            body.push_str(&checkbox_html(key));
            body.push('\n');
        }
        body.push_str(indent);
        body
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_html_has_the_fit_checklist_of_the_key_table() {
        crate::core::golden::assert_index_html(with_checklist, "fit checklist");
    }

    #[test]
    fn the_default_keys_are_checked_and_whole_numbers_are_left_out() {
        let boxes: Vec<String> = fittable().map(|(_, k)| checkbox_html(k)).collect();
        let checked = boxes.iter().filter(|b| b.contains(" checked")).count();
        assert_eq!(checked, DEFAULT_KEYS.len());
        assert!(fittable().all(|(_, k)| k.key != "n"));
        assert!(boxes.iter().any(|b| b.contains(r#"id="fit-key-km""#)));
    }
}
