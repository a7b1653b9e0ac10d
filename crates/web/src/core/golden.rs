//! Golden files of the page's tests (`index.html`'s controls, `web/preview/`): compared
//! with what the code makes, or written when `UPDATE_GOLDEN` is set.

use std::path::Path;

/// Whether `path` holds `want`. With `UPDATE_GOLDEN` set, `want` is written there first
/// (its folder made if need be), so the answer is yes.
pub fn matches(path: &Path, want: &str) -> bool {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).expect("the golden file's folder");
        }
        std::fs::write(path, want).expect("the golden file written");
        return true;
    }
    std::fs::read_to_string(path).ok().as_deref() == Some(want)
}

/// `html` with what stands between the markers `begin` and `end` replaced by
/// `body(indent)`, where `indent` is the spaces in front of `begin`; an error names a
/// missing marker. How the sections of `index.html` written from the key table (the
/// controls, the fit's checklist) are kept equal to it.
pub(crate) fn splice(
    html: &str,
    begin: &str,
    end: &str,
    body: impl Fn(&str) -> String,
) -> Result<String, String> {
    let b = html
        .find(begin)
        .ok_or(format!("index.html: no marker {begin:?}"))?;
    let indent: String = html[..b]
        .rsplit('\n')
        .next()
        .unwrap_or("")
        .chars()
        .take_while(|c| *c == ' ')
        .collect();
    let from = b + begin.len();
    let to = from
        + html[from..]
            .find(end)
            .ok_or(format!("index.html: no marker {end:?}"))?;
    let mut out = html.to_owned();
    out.replace_range(from..to, &body(&indent));
    Ok(out)
}

/// Checks that `index.html` holds what `generate` makes of it (a section the code writes
/// from a table: the controls, the fit's checklist), or writes it with `UPDATE_GOLDEN`.
/// Panics naming `what` and the command that brings the file up to date.
pub fn assert_index_html(generate: impl Fn(&str) -> Result<String, String>, what: &str) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../index.html");
    let html = std::fs::read_to_string(&path).expect("index.html");
    let want = generate(&html).expect("the markers");
    assert!(
        matches(&path, &want),
        "index.html's {what} differs from the key table: run `UPDATE_GOLDEN=1 cargo test -p aeropad-web`"
    );
}

/// A key's symbol as HTML, `x_bp` → `x<sub>bp</sub>` (the fit's checklist and the
/// tolerance boxes write it so).
pub fn symbol_html(symbol: &str) -> String {
    match symbol.split_once('_') {
        Some((base, sub)) => format!("{base}<sub>{sub}</sub>"),
        None => symbol.to_string(),
    }
}
