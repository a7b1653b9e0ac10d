//! A small, backend-generic 2-D figure: the description of one chart (axes, shaded
//! bands, lines, markers, legend) and its renderer. The steady charts are built as a
//! [`Figure`]; later charts (step response, dynamic stiffness on log axes) can be too.
//!
//! Everything is drawn with plotters' basic elements on a `DrawingArea<DB, Shift>`, with
//! this module's own axes, clipping and legend layout. Text is never measured through
//! the backend (on wasm that would append a span to the DOM per label): widths are
//! estimated from the character count, conservatively, and text is placed by anchors.

//!
//! Files: `spec` the description ([`Figure`] and its parts), `layout` where
//! everything goes, `paint` the drawing (on the `canvas` every painting step shares), `clip` the clipping of data lines to the
//! plot, `occupancy` the free places for labels and notes.

mod canvas;
mod clip;
mod layout;
pub(crate) mod marks;
mod notes;
mod occupancy;
mod paint;
mod spec;

pub(crate) use crate::pen::backend_err;
pub use crate::pen::mix;
pub(crate) use clip::clip_polyline;
pub use layout::plan_layout;
pub use paint::{draw_figure, draw_message, paint_figure};
pub use spec::{
    Axis, Band, BandAxis, Dash, Figure, LegendEntry, Line, Marker, Note, RefLine, Shape, Style,
    Swatch, HALO_WIDTH,
};
