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
