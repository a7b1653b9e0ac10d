//! The steady charts' scene dressed for the page.

use crate::core::model::Model;

/// Make the model's scene (if there is one yet) the one the steady charts draw at
/// `dpr`: the picked point's marker, the theme, the lesson's zoom, the design's load
/// range, the measured points and a tolerance study's gap band. The default charts' previews in `web/preview/` are this scene's SVG.
pub fn dress_scene(m: &mut Model, dpr: f64) {
    let marker = m.picked_point();
    let zoom = m.lesson.chart_zoom();
    let (dark, load_range) = (m.dark, m.state.design.and_then(|d| d.load_range()));
    if let Some(scene) = m.scene.as_mut() {
        scene.scale = dpr * zoom;
        scene.dark = dark;
        scene.marker = marker;
        scene.load_range = load_range;
        if scene.measured != m.fit.points() {
            scene.measured = m.fit.points().to_vec();
        }
        scene.gap_band = m.tol.gap_band();
    }
}
