//! The pressure map's chart, from the model: the drawn field.

use crate::core::film::pressure::map_of;
use crate::core::model::Model;
use aeropad_charts::pressure::PressureMap;

/// The drawn field's map at `scale` (`None` before the first field, or when it failed).
pub fn pressure_map(m: &Model, scale: f64) -> Option<PressureMap> {
    let view = m.field_view.as_ref()?;
    let sol = view.result.as_ref().ok()?;
    Some(map_of(sol, &view.params, m.dark, scale))
}
