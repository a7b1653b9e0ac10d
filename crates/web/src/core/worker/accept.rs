//! A new answer becomes the drawn scene: series (preset members, pins, the current
//! curve), stability marks, the kept picked point, the lab and the tuning outcome.

use crate::core::charts::pick;
use crate::core::effects::{Effects, Render};
use crate::core::lab::{self, Clock};
use crate::core::model::{passive_pad_params, primary_label, Model, Picked};
use crate::core::update::redraw::schedule_anim;
use crate::core::update::url::url_changed;
use aeropad_charts::{Scene, Series, StabilityMarks};
use aeropad_worker::protocol::{Curves, LabResult, Tuned};

/// Turn an answer into the scene to draw; keep the picked point at the same gap.
pub(crate) fn accept(m: &mut Model, fx: &mut Effects, curves: Curves) {
    m.last_worker_ms = curves.timings.total_ms;
    m.last_points = curves.point_count();
    m.last_primary_ms = curves.timings.primary_ms;
    m.last_lab_ms = curves.timings.lab_ms;
    take_tuning(m, fx, curves.tuned.as_ref());
    let folds = curves.primary.folds.len();
    let picked_h = m.picked_point().map(|p| p.h);
    let old_series = m.picked.map(|p| p.series);
    let series = series_of(m, curves.family, curves.primary);
    // With the 2-D film: the lumped curves, dashed, in the same series order.
    let comparison = curves
        .lumped
        .map(|l| series_of(m, l.family, l.primary))
        .unwrap_or_default();
    let lab = curves.lab;
    // The lab's stability flags belong to the lumped curve (the dynamics stay lumped).
    let stability = stability_marks(lab.as_ref(), &series).filter(|_| comparison.is_empty());
    let unstable = lab
        .as_ref()
        .and_then(|l| l.along.as_ref().ok())
        .map_or(0, |f| f.iter().filter(|s| !**s).count());
    fx.render(Render::ChartHooks { folds, unstable });
    let passive = match curves.passive {
        Some(p) => {
            m.drawn_passive = Some(passive_pad_params(&m.state.params));
            Some(p)
        }
        // Not asked for: the drawn one is still the passive pad of these parameters.
        None => m.scene.as_mut().and_then(|s| s.passive.take()),
    };
    // One rule for the gap window: the charts crate's, from the drawn curves (the
    // paper's 0–40 µm when the regulation region lies inside it, so every preset).
    let h_range_um = aeropad_charts::gap_window_um(series.iter().map(|s| &s.curve));
    let scene = Scene {
        series,
        passive,
        h_range_um,
        operating: lab.as_ref().map(|l| l.operating),
        stability,
        comparison,
        gas_r: m
            .requested_curves
            .as_ref()
            .map_or(m.state.params.gas_r, |(p, _)| p.gas_r),
        ..Scene::default()
    };
    // Without a lab (curves-only answer during a drag) the previous lab stays on its
    // panel and charts until the complete answer arrives; only its marks on the
    // steady charts, which belong to the old curve, are left out above.
    m.lab_missing = lab.is_none();
    m.drawn_curves = m.requested_curves.clone();
    if let Some(lab) = lab {
        m.lab_params = m.state.params;
        accept_lab(m, fx, lab);
    }
    m.picked = match (old_series, picked_h) {
        (Some(s), Some(h)) => {
            let curve = match s {
                Some(i) => scene.series.get(i).map(|s| &s.curve),
                None => scene.passive.as_ref(),
            };
            curve
                .and_then(|c| pick::nearest_gap(c, h))
                .map(|index| Picked { series: s, index })
        }
        _ => None,
    };
    m.scene = Some(scene);
    fx.render(Render::Readout);
    crate::core::film::update::want_field(m);
}

/// The chart series: the preset's members, then the pins (never primary), then the
/// current curve unless a preset member is it.
fn series_of(
    m: &Model,
    family: Vec<aeropad_worker::protocol::MemberCurve>,
    primary: aeropad_model::steady::SteadyCurve,
) -> Vec<Series> {
    let mut series: Vec<Series> = Vec::with_capacity(family.len() + 1);
    let n_preset = m.state.family().len().min(family.len());
    let has_primary_member = family[..n_preset].iter().any(|c| c.primary);
    for (i, c) in family.into_iter().enumerate() {
        let pin = i.checked_sub(n_preset).and_then(|j| m.state.pins.get(j));
        series.push(Series {
            label: c.label,
            color: pin.map_or(i, |p| p.color),
            curve: c.curve,
            primary: c.primary && pin.is_none(),
        });
    }
    if !has_primary_member {
        let label = if series.is_empty() {
            primary_label(&m.state.params)
        } else {
            format!("current: {}", primary_label(&m.state.params))
        };
        let color = series.len();
        series.push(Series {
            label,
            color,
            curve: primary,
            primary: true,
        });
    }
    series
}

/// The primary curve's dynamic-stability flags as chart marks.
fn stability_marks(lab: Option<&LabResult>, series: &[Series]) -> Option<StabilityMarks> {
    let (l, pi) = (lab?, series.iter().position(|s| s.primary)?);
    let flags = l.along.as_ref().ok()?;
    let mut per_series = vec![None; series.len()];
    per_series[pi] = Some(flags.clone());
    Some(StabilityMarks {
        mass_kg: l.mass_kg,
        series: per_series,
        passive: None,
    })
}

/// Adopt the outcome of a tuning request: the curves belong to the tuned parameters.
fn take_tuning(m: &mut Model, fx: &mut Effects, tuned: Option<&Tuned>) {
    match tuned {
        Some(Tuned::Set {
            target,
            value,
            threshold,
            params,
        }) => {
            m.state.params = *params;
            m.state.clear_stale_preset();
            fx.render(Render::ClearControlErrors);
            fx.render(Render::Controls { typing: None });
            url_changed(m, fx);
            let text = lab::tune_done(*target, *value, *threshold, params);
            fx.render(Render::TuneStatus(text));
        }
        Some(Tuned::Failed { target, error }) => {
            let text = format!(
                "No {} gives infinite stiffness: {}",
                target.key(),
                error.message
            );
            fx.render(Render::TuneStatus(text));
        }
        None => {}
    }
}

/// Keep the lab of a new answer: its panel, and the animation from t = 0.
fn accept_lab(m: &mut Model, fx: &mut Effects, l: LabResult) {
    let end_s = l
        .transient
        .as_ref()
        .ok()
        .and_then(|r| r.samples.last())
        .map_or(0.0, |s| s.t);
    m.anim.clock = Clock::start(end_s, m.anim.clock.speed);
    m.anim.last_ms = None;
    m.lab = Some(l);
    m.lab_dirty = true;
    fx.render(Render::LabPanel);
    schedule_anim(m, fx);
}
