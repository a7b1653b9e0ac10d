//! The design map's messages ([`MapMsg`]) and [`sync`], run after every message: it
//! starts the pool when the map is shown, restarts the map when a parameter it depends
//! on changed (never for k_m or x_n, its own axes: those only move the crosshair) and
//! hands queued work to idle pool members. The main model worker is apart, so curve
//! requests never wait behind map cells.

use crate::core::effects::{Effects, Render};
use crate::core::map::{map_key, MapMsg, Task, DRAW_INTERVAL_MS};
use crate::core::model::Model;
use crate::core::msg::Msg;
use crate::core::state::DesignLink;
use crate::core::update::url::url_changed;
use crate::core::worker::request::state_changed;
use aeropad_worker::mapjob::{MapAnswer, MapResult};
use aeropad_worker::protocol::{FromWorker, PROTOCOL_VERSION};

/// Handle one map message.
pub(crate) fn map(m: &mut Model, msg: MapMsg, fx: &mut Effects) {
    match msg {
        MapMsg::Show(on) => {
            m.state.map = on;
            m.map.dirty = true;
            fx.map_panel = true;
            url_changed(m, fx);
        }
        MapMsg::Worker { member, gen, msg } => worker(m, member, gen, *msg, fx),
        MapMsg::Lost { member, gen } => {
            if m.map.members.get(member).is_some_and(|w| w.gen == gen) {
                m.map.restarts += 1;
                m.map.respawn(member, &mut fx.pool);
            }
        }
        MapMsg::Pointer { x, y, click } => {
            let cell = m.map.layout.and_then(|l| l.pick(x, y));
            m.map.hover = cell;
            fx.map_panel = true;
            if let (true, Some(c)) = (click, cell) {
                m.map.cursor = Some(c);
                set_cell(m, fx, c);
            }
        }
        MapMsg::Leave => {
            m.map.hover = None;
            fx.map_panel = true;
        }
        MapMsg::Key(key) => on_key(m, &key, fx),
        MapMsg::DrawDue => {
            m.map.draw_timer = false;
            m.map.dirty = true;
        }
        MapMsg::DesignField(i, text) => {
            let d = &mut m.map.design;
            match i {
                0 => d.lo = text,
                1 => d.hi = text,
                _ => d.tol = text,
            }
        }
        MapMsg::DesignRun => design_run(m, fx),
    }
}

/// Arrows move the cursor cell, Enter sets the sliders to it.
fn on_key(m: &mut Model, key: &str, fx: &mut Effects) {
    let Some(spec) = m.map.spec else {
        return;
    };
    let n = spec.n;
    let (i, j) = m.map.cursor.unwrap_or((n / 2, n / 2));
    let next = match key {
        "ArrowLeft" => (i.saturating_sub(1), j),
        "ArrowRight" => ((i + 1).min(n - 1), j),
        "ArrowDown" => (i, j.saturating_sub(1)),
        "ArrowUp" => (i, (j + 1).min(n - 1)),
        "Enter" | " " => {
            set_cell(m, fx, (i, j));
            (i, j)
        }
        _ => return,
    };
    m.map.cursor = Some(next);
    m.map.hover = Some(next);
    m.map.dirty = true;
    fx.map_panel = true;
}

/// Set both sliders to cell `c`'s centre, as a slider move does.
fn set_cell(m: &mut Model, fx: &mut Effects, (i, j): (usize, usize)) {
    let Some(spec) = m.map.spec else {
        return;
    };
    set_km_xn(m, fx, spec.km(i), spec.xn(j));
}

fn set_km_xn(m: &mut Model, fx: &mut Effects, km: f64, xn: f64) {
    m.state.params.km = km;
    m.state.params.xn = xn;
    m.state.clear_stale_preset();
    fx.render(Render::Controls { typing: None });
    state_changed(m, fx);
}

/// Parse a design field: a finite number, else the message naming the field.
fn field(text: &str, id: &str, label: &str) -> Result<f64, (String, String)> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| {
            let problem = if text.trim().is_empty() {
                "enter a number".to_string()
            } else {
                format!("“{text}” is not a number")
            };
            (id.to_string(), format!("{label}: {problem}"))
        })
}

fn design_run(m: &mut Model, fx: &mut Effects) {
    fx.map_panel = true;
    let d = &m.map.design;
    let parsed = field(&d.lo, "design-lo", "Design F_lo (N)").and_then(|lo| {
        let hi = field(&d.hi, "design-hi", "Design F_hi (N)")?;
        let tol = field(&d.tol, "design-tol", "Design tolerance (µm)")?;
        Ok((lo, hi, tol))
    });
    let (lo, hi, tol_um) = match parsed {
        Ok(v) => v,
        Err(e) => {
            m.map.design_error = Some(e);
            return;
        }
    };
    if !(lo < hi) {
        m.map.design_error = Some((
            "design-lo".into(),
            format!("Design F_lo (N): {lo} N must be below F_hi = {hi} N"),
        ));
        return;
    }
    let tol = tol_um; // design() refuses a tolerance ≤ 0, naming `tol`
    m.map.design_error = None;
    let job = m.map.next_job();
    m.map.design_job = Some(job);
    m.map.design_asked_ms = m.now_ms;
    m.map.design_asked = Some(DesignLink {
        lo_n: lo,
        hi_n: hi,
        tol_um,
    });
    m.map.queue.retain(|t| !matches!(t, Task::Design(..)));
    m.map.queue.push_front(Task::Design(lo, hi, tol * 1e-6));
}

fn worker(m: &mut Model, member: usize, gen: u32, msg: FromWorker, fx: &mut Effects) {
    if m.map.members.get(member).is_none_or(|w| w.gen != gen) {
        return; // an old start of this member
    }
    match msg {
        FromWorker::Ready { protocol } if protocol == PROTOCOL_VERSION => {
            m.map.members[member].ready = true;
        }
        FromWorker::Ready { .. } | FromWorker::Panicked { .. } => {
            m.map.restarts += 1;
            m.map.respawn(member, &mut fx.pool);
        }
        FromWorker::Map(answer) => {
            m.map.members[member].task = None;
            accept(m, answer, fx);
        }
        // A pool member is never asked for a field or a lesson step; a stray answer frees it.
        FromWorker::Done { .. }
        | FromWorker::Failed { .. }
        | FromWorker::Field { .. }
        | FromWorker::Lesson { .. }
        | FromWorker::Fit(_)
        | FromWorker::Tolerance(_) => {
            m.map.members[member].task = None;
        }
    }
}

fn accept(m: &mut Model, a: MapAnswer, fx: &mut Effects) {
    let is_map = a.job == m.map.map_job;
    match a.result {
        MapResult::Cells(cells) if is_map => {
            let n = m.map.spec.map_or(0, |s| s.n);
            for (i, j, c) in cells {
                if let Some(slot) = m.map.cells.get_mut(j * n + i) {
                    *slot = Some(c);
                }
            }
            if m.map.done() == m.map.cells.len() && m.map.done_ms.is_none() {
                m.map.done_ms = Some(m.now_ms - m.map.started_ms);
                m.map.draw_timer = false;
                m.map.drawn_at = f64::NEG_INFINITY; // the finished map is drawn now
            }
            m.map.dirty = true;
        }
        MapResult::Threshold(points) if is_map => {
            m.map.threshold.extend(points);
            aeropad_model::sort::by_key(&mut m.map.threshold, |a| a.0);
            m.map.dirty = true;
        }
        MapResult::Design(d) if Some(a.job) == m.map.design_job => {
            m.map.design_job = None;
            m.map.design_ms = Some(m.now_ms - m.map.design_asked_ms);
            // The range designed for joins the state: the URL and the load chart's band.
            m.state.design = m.map.design_asked.take();
            let (lo, hi) = m
                .state
                .design
                .map_or((f64::NAN, f64::NAN), |d| (d.lo_n, d.hi_n));
            m.map.result = Some((d, lo, hi));
            m.map.dirty = true;
            fx.map_panel = true;
            fx.draw.steady = true;
            set_km_xn(m, fx, d.km, d.xn);
        }
        MapResult::DesignRefused { field, message } if Some(a.job) == m.map.design_job => {
            m.map.design_job = None;
            let (id, label) = match field.as_str() {
                "load_min" => ("design-lo", "Design F_lo (N)"),
                "load_max" => ("design-hi", "Design F_hi (N)"),
                "tol" => ("design-tol", "Design tolerance (µm)"),
                other => (other, "Design"),
            };
            m.map.design_error = Some((id.to_string(), format!("{label}: {message}")));
            fx.map_panel = true;
        }
        MapResult::Failed(e) if is_map || Some(a.job) == m.map.design_job => {
            m.map.design_job = None;
            m.map.design_error = Some(("map".into(), e.message));
            fx.map_panel = true;
        }
        // An answer to a job cancelled since (a newer map or design was asked for).
        MapResult::Cells(_)
        | MapResult::Threshold(_)
        | MapResult::Design(_)
        | MapResult::DesignRefused { .. }
        | MapResult::Failed(_) => {}
    }
}

/// After every message: pool, restart, crosshair, dispatch, throttled redraw.
pub(crate) fn sync(m: &mut Model, fx: &mut Effects) {
    let design_wanted = m.map.design_job.is_some();
    if !m.state.map && !design_wanted {
        return;
    }
    m.map.ensure_pool(&mut fx.pool);
    let key = map_key(&m.state.params);
    if m.state.map && m.map.for_params != Some(key) {
        m.map.restart(key, m.now_ms);
        fx.map_panel = true;
    }
    let current = (m.state.params.km, m.state.params.xn);
    if m.state.map && m.map.drawn_current != Some(current) {
        m.map.dirty = true;
        m.map.drawn_at = f64::NEG_INFINITY; // the crosshair follows at once
    }
    let params = m.state.params;
    m.map.dispatch(&params, &mut fx.pool);
    if m.state.map && m.map.dirty {
        let since = m.now_ms - m.map.drawn_at;
        if since >= DRAW_INTERVAL_MS {
            m.map.dirty = false;
            m.map.drawn_at = m.now_ms;
            m.map.drawn_current = Some(current);
            if m.map.first_ms.is_none() && m.map.done() > 0 {
                m.map.first_ms = Some(m.now_ms - m.map.started_ms);
            }
            fx.draw.map = true;
            fx.map_panel = true;
        } else if !m.map.draw_timer {
            m.map.draw_timer = true;
            fx.timers
                .push(((DRAW_INTERVAL_MS - since).ceil(), Msg::Map(MapMsg::DrawDue)));
        }
    }
}

#[cfg(test)]
mod tests;
