//! What a draw learned: the layouts of the charts it drew, kept for picking and hover.
//! The shell draws from the model and hands this back; only [`drawn`] writes it in.

use crate::core::charts::canvases::CHARTS;
use crate::core::model::Model;
use aeropad_charts::map::MapLayout;
use aeropad_charts::pressure::PressureLayout;
use aeropad_charts::Layout;

/// The layouts a draw produced (`None`: that chart was not drawn, its layout stays).
#[derive(Debug, Default)]
pub struct Drawn {
    /// Steady chart `i`'s layout (`Some(None)`: drawn as a message, nothing to pick).
    pub steady: [Option<Option<Layout>>; CHARTS.len()],
    /// The design map's layout.
    pub map: Option<MapLayout>,
    /// The pressure map's layout (`Some(None)`: drawn as a message).
    pub pressure: Option<Option<PressureLayout>>,
}

/// Keep what the draw learned.
pub fn drawn(m: &mut Model, d: Drawn) {
    for (slot, layout) in m.layouts.iter_mut().zip(d.steady) {
        if let Some(layout) = layout {
            *slot = layout;
        }
    }
    if let Some(layout) = d.map {
        m.map.layout = Some(layout);
    }
    if let Some(layout) = d.pressure {
        m.pressure_layout = layout;
    }
}
