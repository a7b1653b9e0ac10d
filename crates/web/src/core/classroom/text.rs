//! What each [`Described`] chart says in words and as a table, from the model, and
//! the version of the data they were made from (one made from an older version is
//! stale).

use crate::core::classroom::Described;
use crate::core::film::scene::pressure_map;
use crate::core::map::scene::map_scene;
use crate::core::model::Model;
use aeropad_charts::Table;

/// The version of the data chart `d` shows.
pub fn version(m: &Model, d: Described) -> String {
    match d {
        Described::Steady(_) => m.curves_seq.to_string(),
        Described::Pressure => m.field_seq.to_string(),
        Described::Map => {
            let map = &m.map;
            let p = &m.state.params;
            format!(
                "{:?}.{}.{}.{}.{}.{}",
                map.map_job,
                map.done(),
                map.threshold.len(),
                map.result.is_some(),
                p.km,
                p.xn
            )
        }
    }
}

/// Chart `d` in words (`None` before it has anything to show).
pub fn description(m: &Model, d: Described) -> Option<String> {
    match d {
        Described::Steady(kind) => m.scene.as_ref().map(|s| aeropad_charts::describe(kind, s)),
        Described::Pressure => pressure_map(m, 1.0).map(|p| aeropad_charts::describe_pressure(&p)),
        Described::Map => map_scene(m, 1.0).map(|s| aeropad_charts::describe_map(&s)),
    }
}

/// Chart `d` as a table (`None` before it has anything to show).
pub fn table(m: &Model, d: Described) -> Option<Table> {
    match d {
        Described::Steady(kind) => m.scene.as_ref().map(|s| aeropad_charts::table(kind, s)),
        Described::Pressure => pressure_map(m, 1.0).map(|p| aeropad_charts::pressure_table(&p)),
        Described::Map => map_scene(m, 1.0).map(|s| aeropad_charts::map_table(&s)),
    }
}
