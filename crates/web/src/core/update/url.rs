//! The address bar: written at once for a single change, once a burst (a drag)
//! pauses, and at least every [`URL_MAX_WAIT_MS`] during one.

use crate::core::effects::Effects;
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::core::update::timer::arm_timer;

/// Shortest interval between two `history.replaceState` calls \[ms\] (browsers refuse
/// more than ~100 per 10 s); the last state is always written.
pub const URL_INTERVAL_MS: f64 = 150.0;
/// A change less than this after the previous one \[ms\] is part of a burst (a drag):
/// the address bar waits until the state has stood still this long, since a
/// `replaceState` costs 5–15 ms of the main thread in Chromium.
pub const URL_QUIET_MS: f64 = 300.0;
/// Longest a burst holds the address bar back \[ms\].
pub const URL_MAX_WAIT_MS: f64 = 2000.0;

/// Keep the address bar current: the first change of a burst is written at once (at
/// most every [`URL_INTERVAL_MS`]); the rest of a burst, such as the moves of a drag,
/// once it pauses [`URL_QUIET_MS`].
pub fn url_changed(m: &mut Model, fx: &mut Effects) {
    let in_burst = m.url_settle.wait_ms(m.now_ms, URL_QUIET_MS).is_some();
    m.url_settle.moved(m.now_ms);
    if !in_burst && m.now_ms - m.url_written_at >= URL_INTERVAL_MS {
        write_url(m, fx);
    } else {
        arm_url(m, fx, URL_QUIET_MS);
    }
}

/// The URL timer fired: write once the state has stood still [`URL_QUIET_MS`] or the
/// last write is [`URL_MAX_WAIT_MS`] old, else wait on.
pub fn url_due(m: &mut Model, fx: &mut Effects) {
    let overdue = m.now_ms - m.url_written_at >= URL_MAX_WAIT_MS;
    match m.url_settle.wait_ms(m.now_ms, URL_QUIET_MS) {
        Some(wait) if !overdue => arm_url(m, fx, wait),
        _ => write_url(m, fx),
    }
}

/// Send [`Msg::UrlDue`] after `wait` ms (one timer at a time).
pub fn arm_url(m: &mut Model, fx: &mut Effects, wait: f64) {
    arm_timer(fx, &mut m.url_settle, m.now_ms, wait, Msg::UrlDue);
}

/// Write the address bar now (the lesson's link while one is shown).
pub fn write_url(m: &mut Model, fx: &mut Effects) {
    m.url_written_at = m.now_ms;
    fx.write_url = Some(m.lesson.query().unwrap_or_else(|| m.state.to_query()));
}
