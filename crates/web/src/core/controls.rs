//! Parameters, presets and the lab's inputs (load, step, duration, tuning, pins).

use crate::core::effects::{Effects, Render};
use crate::core::model::{duration_s, Model};
use crate::core::msg::{finite_number, LabMsg, ParamMsg};
use crate::core::state::{check_field, PageState, MAX_FORCE_N, MAX_PINS};
use crate::core::worker::request::{request, state_changed};
use aeropad_model::params::{Key, Params, KEYS};
use aeropad_model::presets;

/// Where a parameter change came from (the field being typed in is not rewritten).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    Range,
    Number,
    Reset,
}

/// The parameter controls, presets and "reset all".
pub(crate) fn parameters(m: &mut Model, msg: ParamMsg, fx: &mut Effects) {
    match msg {
        ParamMsg::Range { key, value } => set_key(m, fx, key, value, Source::Range),
        // Only a value inside the key's allowed range reaches the state (and the
        // worker); anything else marks the field invalid and keeps the last valid value.
        ParamMsg::Typed { key, text } => match check_field(&KEYS[key], &text) {
            Ok(v) => set_key(m, fx, key, v, Source::Number),
            Err(message) => fx.render(Render::ControlError {
                key,
                message: Some(message),
            }),
        },
        ParamMsg::TypingDone(key) => {
            fx.render(Render::ControlError { key, message: None });
            fx.render(Render::ControlValue(key));
        }
        ParamMsg::ResetKey(key) => {
            let v = KEYS[key].default_display();
            set_key(m, fx, key, v, Source::Reset);
        }
        ParamMsg::Preset(name) => {
            if let Some(p) = presets::preset(name) {
                set_state(m, fx, PageState::from_preset(&p));
            }
        }
        ParamMsg::ResetAll => set_state(m, fx, PageState::default()),
    }
}

/// Set key `i` to `value` (display units) from a control.
fn set_key(m: &mut Model, fx: &mut Effects, i: usize, value: f64, source: Source) {
    let mut params = m.state.params;
    if let Err(e) = params.set_display(&KEYS[i], value) {
        fx.render(Render::ControlError {
            key: i,
            message: Some(e.to_string()),
        });
        return;
    }
    fx.render(Render::ControlError {
        key: i,
        message: None,
    });
    if params == m.state.params && source == Source::Range {
        return;
    }
    let (old, preset) = (m.state.params, m.state.preset);
    m.state.params = params;
    m.state.clear_stale_preset();
    // A slider that moved only its own key redraws only its own control (a
    // drag move showed all 24 again, 0.5 ms a move at 1× in scripts/profile-drag.mjs).
    let only_this =
        source == Source::Range && m.state.preset == preset && only_key_changed(&old, &params, i);
    if only_this {
        fx.render(Render::ControlValue(i));
    } else {
        let typing = (source == Source::Number).then_some(i);
        fx.render(Render::Controls { typing });
    }
    state_changed(m, fx);
}

/// Whether `new` shows the same value as `old` for every key but key `i`.
fn only_key_changed(old: &Params, new: &Params, i: usize) -> bool {
    let same = |k: &Key| k.display(old).to_bits() == k.display(new).to_bits();
    KEYS.iter().enumerate().all(|(k, key)| k == i || same(key))
}

/// Replace the whole state (preset, reset all); pins survive, they are there to
/// compare against.
fn set_state(m: &mut Model, fx: &mut Effects, mut state: PageState) {
    state.pins = std::mem::take(&mut m.state.pins);
    state.film = m.state.film;
    m.state = state;
    fx.render(Render::ClearControlErrors);
    fx.render(Render::Controls { typing: None });
    state_changed(m, fx);
}

/// The lab's inputs and the pins.
pub(crate) fn lab(m: &mut Model, msg: LabMsg, fx: &mut Effects) {
    match msg {
        LabMsg::LoadRange(v) => set_load(m, fx, v, false),
        LabMsg::LoadTyped(text) => {
            if let Some(v) = finite_number(&text) {
                set_load(m, fx, v, true);
            }
        }
        LabMsg::StepRange(v) => set_step(m, fx, v, false),
        LabMsg::StepTyped(text) => {
            if let Some(v) = finite_number(&text).filter(|v| v.abs() <= MAX_FORCE_N) {
                set_step(m, fx, v, true);
            }
        }
        LabMsg::Duration(text) => {
            m.duration_s = duration_s(&text);
            request(m, fx);
        }
        LabMsg::FindInfinite(t) => {
            m.tune_next = Some(t);
            let text = format!("Searching the {} of infinite stiffness…", t.key());
            fx.render(Render::TuneStatus(text));
            request(m, fx);
        }
        LabMsg::Pin => {
            if m.state.pin() {
                fx.render(Render::Pins);
                state_changed(m, fx);
            } else {
                let why = if m.state.pins.len() >= MAX_PINS {
                    format!("At most {MAX_PINS} pins: remove one first.")
                } else {
                    "This configuration is already pinned.".to_string()
                };
                fx.render(Render::TuneStatus(why));
            }
        }
        LabMsg::Unpin(n) => {
            if n < m.state.pins.len() {
                m.state.pins.remove(n);
            }
            state_changed(m, fx);
            fx.render(Render::Pins);
        }
    }
}

/// Move the operating point to `load_n` \[N\] (`typed`: from the number field).
pub(crate) fn set_load(m: &mut Model, fx: &mut Effects, load_n: f64, typed: bool) {
    if !load_n.is_finite() {
        return;
    }
    m.state.load_n = Some(load_n);
    if !typed {
        fx.render(Render::LoadField(load_n));
    }
    state_changed(m, fx);
}

/// Set the lab's load step ΔF \[N\] (`typed`: from the number field).
fn set_step(m: &mut Model, fx: &mut Effects, step_n: f64, typed: bool) {
    if !step_n.is_finite() {
        return;
    }
    m.state.step_n = Some(step_n);
    fx.render(Render::StepField {
        value: step_n,
        to_range: typed,
    });
    state_changed(m, fx);
}
