//! The default charts' previews, `web/preview/<chart>-<theme>.svg`.
//!
//! A first visit with no query shows them as the chart boxes' backgrounds (style.css)
//! until the canvases draw over them: on a slow line the default curves appear with the
//! page, ~2 s before the wasm has arrived and answered. They must be the very drawing
//! the canvas then makes, so they are made here from the page's own first answer (the
//! real worker code) and scene ([`dress_scene`]), and checked against the files. After
//! a change to the model or the charts, `UPDATE_GOLDEN=1 cargo test -p aeropad-web`
//! writes them.

use crate::core::charts::canvases::CHARTS;
use crate::core::charts::dress::dress_scene;
use crate::core::update::tests::{answer, started};
use std::path::{Path, PathBuf};

/// The previews' size in CSS px: the aspect of `.plot` (4 : 3.3), about a phone's chart.
const PREVIEW_SIZE: (u32, u32) = (400, 330);

/// The load chart's on a phone, where it comes first and flatter (4 : 2.9, style.css).
const PHONE_LOAD_SIZE: (u32, u32) = (400, 290);

fn preview_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/preview")
}

/// The SVG of every steady chart of the default page's first answer, light and dark,
/// with its file name.
fn previews() -> Vec<(String, String)> {
    let (mut m, first) = started();
    answer(&mut m, &first);
    let mut out = Vec::new();
    for (theme, dark) in [("light", false), ("dark", true)] {
        m.dark = dark;
        dress_scene(&mut m, 1.0);
        let scene = m.scene.as_ref().expect("the first answer's scene");
        let phone = (CHARTS[0].0, "load-phone", PHONE_LOAD_SIZE);
        let sized = CHARTS.map(|(kind, _, name)| (kind, name, PREVIEW_SIZE));
        for (kind, name, (w, h)) in sized.into_iter().chain([phone]) {
            let svg = aeropad_charts::render_svg(kind, scene, w, h).expect("draws");
            out.push((format!("{name}-{theme}.svg"), svg));
        }
    }
    out
}

#[test]
fn the_previews_are_the_default_pages_first_charts() {
    let dir = preview_dir();
    let stale: Vec<String> = previews()
        .into_iter()
        .filter(|(file, svg)| !crate::core::golden::matches(&dir.join(file), svg))
        .map(|(file, _)| file)
        .collect();
    assert!(
        stale.is_empty(),
        "web/preview/ differs from the default page's charts ({stale:?}): \
         run `UPDATE_GOLDEN=1 cargo test -p aeropad-web`"
    );
}

#[test]
fn the_previews_show_the_curves_and_follow_the_theme() {
    let all = previews();
    let per_theme = CHARTS.len() + 1;
    assert_eq!(all.len(), 2 * per_theme);
    for (file, svg) in &all {
        assert!(svg.contains("<polyline"), "{file}: curves drawn");
        let (w, h) = if file.contains("phone") {
            PHONE_LOAD_SIZE
        } else {
            PREVIEW_SIZE
        };
        let view_box = format!(r#"viewBox="0 0 {w} {h}""#);
        assert!(svg.contains(&view_box), "{file}: scales with its box");
    }
    let background = |svg: &str| svg.lines().nth(1).unwrap_or_default().to_owned();
    assert_ne!(
        background(&all[0].1),
        background(&all[per_theme].1),
        "dark differs"
    );
}
