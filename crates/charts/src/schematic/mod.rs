//! A live schematic of the valve and the pad: supply Ps → valve nozzle → membrane →
//! chamber V1 → pipe → orifices → grooves → air gap → ambient. Pressures are colours
//! (with a colour bar from Pa to Ps), flows are arrows whose thickness is proportional
//! to the mass flow, the membrane–nozzle distance x and the gap h are drawn exaggerated
//! by stated factors. It takes one state (a steady point or a transient sample).

//!
//! Files: this one the order of drawing; `scene` the state drawn; `frame` the shared context
//! and sizes, `colors` the colours, `valve`, `pad` and `readout` (with the colour bar)
//! the parts.

mod colors;
mod frame;
mod pad;
mod readout;
mod scene;
mod valve;

pub use colors::pressure_color;

pub use scene::{SchematicScene, DEFAULT_H_MAX};

use crate::figure::Style;
use crate::pen::{backend_err, Pen};
use crate::ChartError;
use frame::Ctx;
use pad::Pad;
use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use readout::{readout, Bar};
use valve::Valve;

/// The scales a drawn schematic used (what it printed on the drawing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchematicInfo {
    /// x is drawn this many times larger than the valve's horizontal scale.
    pub membrane_factor: f64,
    /// h is drawn this many times larger than the pad's horizontal scale.
    pub gap_factor: f64,
    /// The gap did not fit (h > room): drawn at the limit, flagged "off scale".
    pub gap_clipped: bool,
}

/// Draw the schematic of `sc` on `root` in `style` (the whole area is used and
/// cleared); the page calls it through [`crate::draw_chart`].
pub(crate) fn draw_styled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    sc: &SchematicScene,
    style: &Style,
) -> Result<SchematicInfo, ChartError> {
    sc.validate()?;
    let s = sc.scale;
    let (wp, hp) = root.dim_in_pixel();
    let (w, h) = (wp as f64 / s, hp as f64 / s);
    if w < 300.0 || h < 300.0 {
        return Err(ChartError::AreaTooSmall {
            width: wp,
            height: hp,
            scale: s,
        });
    }
    let pen = Pen {
        root,
        style,
        unit: s,
    };
    let c = Ctx::new(pen, sc, w, h)?;
    let valve = Valve::new(&c);
    valve.draw(&c)?;
    let pad = Pad::new(&c);
    pad.draw(&c, &valve)?;
    readout(&c, &valve)?;
    Bar::new(&c).draw(&c)?;
    root.present().map_err(backend_err)?;
    Ok(SchematicInfo {
        membrane_factor: valve.membrane_factor,
        gap_factor: pad.gap_factor,
        gap_clipped: pad.gap_clipped,
    })
}
