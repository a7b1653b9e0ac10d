//! The classroom features' messages: the tables' toggles, the SVG downloads, the embed
//! snippet, and the live region's announcement once the operating point settles.

use crate::core::classroom::{announcement, ClassEffect, ClassMsg};
use crate::core::effects::Effects;
use crate::core::model::Model;

/// The announcement for the model as it is (`None` before the lab's first answer).
fn announce_now(m: &Model) -> Option<String> {
    m.lab.as_ref().map(|l| announcement(&l.operating))
}

/// Handle a classroom message.
pub fn update(m: &mut Model, msg: ClassMsg, fx: &mut Effects) {
    match msg {
        ClassMsg::CopyEmbed => fx.classroom.push(ClassEffect::CopyEmbed),
        ClassMsg::ToggleTable(i) => {
            if let Some(t) = m.class.tables.get_mut(i) {
                *t = !*t;
                fx.classroom.push(ClassEffect::Tables);
            }
        }
        ClassMsg::ExportSvg(c) => fx.classroom.push(ClassEffect::Svg(c)),
        ClassMsg::Settled => {
            m.class.announce_pending = true;
            after_answer(m, fx);
        }
    }
}

/// After a redraw or a message: announce a pending operating point once nothing is
/// in flight and the lab's answer is for the current parameters.
pub fn after_answer(m: &mut Model, fx: &mut Effects) {
    if !m.class.announce_pending || m.busy() || m.lab_params != m.state.params {
        return;
    }
    if let Some(text) = announce_now(m) {
        m.class.announce_pending = false;
        fx.classroom.push(ClassEffect::Announce(text));
    }
}
