//! The design map's chart scene, from the model: the cells and threshold so far, the
//! crosshair at the current k_m, x_n and the design optimum.

use crate::core::model::Model;
use aeropad_charts::map::MapScene;

/// The map's scene at `scale` (`None` before the map has a grid).
pub fn map_scene(m: &Model, scale: f64) -> Option<MapScene> {
    let spec = m.map.spec?;
    Some(MapScene {
        cells: m.map.cells.clone(),
        threshold: m.map.threshold.clone(),
        current: Some((m.state.params.km, m.state.params.xn)),
        optimum: m.map.result.as_ref().map(|(d, _, _)| (d.km, d.xn)),
        dark: m.dark,
        scale,
        ..MapScene::new(spec)
    })
}
