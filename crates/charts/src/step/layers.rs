//! The layers of a step chart: title, reference lines, trajectory with the moving
//! dot, notes, legend.

use super::run::{signed_n, value_at, Run};
use super::scene::{Prediction, StepKind, LEGEND_RESPONSE, NOTE_UNSTABLE};
use crate::axis::num;
use crate::figure::{Dash, Figure, LegendEntry, Line, Marker, Note, RefLine, Shape, Swatch};
use aeropad_model::dynamics::Outcome;

/// The title with the step, "… after a −20 N step (120 → 100 N)".
pub(super) fn add_title(r: &Run<'_>, fig: &mut Figure) {
    let Run {
        kind,
        scene,
        step,
        load_before,
        load_after,
        ..
    } = *r;
    if scene.title {
        let (long, short) = kind.text().title;
        fig.title = Some((
            format!(
                "{long} after a {} step ({} → {} N)",
                signed_n(step),
                num(load_before, 0),
                num(load_after, 0)
            ),
            format!("{short} after {}", signed_n(step)),
        ));
    }
}

/// Reference lines: the value before the step (faint), the prediction (dashed), the
/// contact height (gap chart), the event and the clock.
pub(super) fn add_refs(r: &Run<'_>, fig: &mut Figure) {
    let Run {
        kind,
        outcome,
        t_event,
        now,
        event_reached,
        contact_um,
        predicted,
        initial,
        ..
    } = *r;
    let theme = &r.theme;
    // Reference lines: the value before the step (faint), the prediction (dashed),
    // the contact height (gap chart).
    fig.ref_lines.push(RefLine::horizontal(
        initial,
        theme.muted,
        0.55,
        1.4,
        Dash::Solid,
    ));
    if let Some(v) = predicted {
        fig.ref_lines
            .push(RefLine::horizontal(v, theme.text, 0.85, 1.5, Dash::Dashed));
    }
    let touchdown = matches!(outcome, Outcome::Touchdown { .. });
    if let (StepKind::Gap, Some(hc)) = (kind, contact_um) {
        fig.ref_lines.push(RefLine::horizontal(
            hc,
            theme.unstable,
            if touchdown { 0.95 } else { 0.55 },
            if touchdown { 2.0 } else { 1.2 },
            Dash::Solid,
        ));
    }
    if let (Some(te), true) = (t_event, event_reached) {
        fig.ref_lines.push(RefLine::vertical(
            te * 1e3,
            theme.unstable,
            0.8,
            1.2,
            Dash::Dotted,
        ));
    }
    if let Some(tn) = now {
        fig.ref_lines.push(RefLine::vertical(
            tn * 1e3,
            theme.muted,
            0.45,
            1.0,
            Dash::Dotted,
        ));
    }
}

/// The trajectory up to the clock, the touchdown / lift-off point, the moving dot.
pub(super) fn add_trajectory(r: &Run<'_>, fig: &mut Figure) {
    let Run {
        kind,
        samples,
        last,
        t_event,
        now,
        event_reached,
        unit,
        dec,
        line_color,
        ..
    } = *r;
    let theme = &r.theme;
    // The trajectory up to the clock.
    let mut pts: Vec<(f64, f64)> = samples
        .iter()
        .take_while(|s| now.is_none_or(|tn| s.t <= tn))
        .map(|s| (s.t * 1e3, kind.of_sample(r.scene.gas_r, s)))
        .collect();
    let now_value = now.map(|tn| value_at(kind, r.scene.gas_r, samples, tn));
    if let (Some(tn), Some(v)) = (now, now_value) {
        if pts.last().is_none_or(|p| p.0 < tn * 1e3) {
            pts.push((tn * 1e3, v));
        }
    }
    fig.lines.push(Line {
        points: pts,
        color: line_color,
        alpha: 1.0,
        width: 2.0,
        dash: Dash::Solid,
    });

    // Touchdown / lift-off point, then the moving dot on top.
    if let (Some(te), true) = (t_event, event_reached) {
        fig.markers.push(Marker {
            at: (te * 1e3, kind.of_sample(r.scene.gas_r, last)),
            shape: Shape::Diamond,
            size: 4.5,
            fill: Some(theme.unstable),
            stroke: None,
            label: None,
            guides: false,
            clamp: true,
            edge_label: false,
        });
    }
    if let (Some(tn), Some(v)) = (now, now_value) {
        fig.markers.push(Marker {
            at: (tn * 1e3, v),
            shape: Shape::Circle,
            size: 4.5,
            fill: Some(line_color),
            stroke: None,
            label: None,
            guides: false,
            clamp: true,
            edge_label: false,
        });
        // The value at the dot, boxed beside it, clear of the data and the reference lines.
        fig.notes.push(Note {
            text: format!("{} {unit}", num(v, dec)),
            short_text: None,
            color: theme.text,
            near: Some((tn * 1e3, v)),
        });
    }
}

/// Notes: instability and missing equilibrium always (they are properties of the
/// set-up), events once the clock has reached them.
pub(super) fn add_notes(r: &Run<'_>, fig: &mut Figure) {
    let Run {
        kind,
        scene,
        outcome,
        last,
        t_end,
        t_event,
        event_reached,
        at_end,
        load_after,
        ..
    } = *r;
    let theme = &r.theme;
    // Notes: instability and missing equilibrium always (they are properties of the
    // set-up), events once the clock has reached them.
    let warn = theme.unstable;
    if scene.unstable {
        fig.notes.push(Note {
            text: NOTE_UNSTABLE.into(),
            short_text: Some("unstable".into()),
            color: warn,
            near: None,
        });
    }
    if scene.prediction == Prediction::NoEquilibrium {
        fig.notes.push(Note {
            text: format!("no equilibrium at F + ΔF = {} N", num(load_after, 0)),
            short_text: Some("no equilibrium at F + ΔF".into()),
            color: warn,
            near: None,
        });
    }
    if event_reached {
        let event_pos = t_event.map(|te| (te * 1e3, kind.of_sample(scene.gas_r, last)));
        match outcome {
            Outcome::Touchdown { t } => fig.notes.push(Note {
                text: format!("touchdown at t = {} ms", num(t * 1e3, 2)),
                short_text: Some(format!("touchdown {} ms", num(t * 1e3, 1))),
                color: warn,
                near: event_pos,
            }),
            Outcome::LiftOff { t } => fig.notes.push(Note {
                text: format!(
                    "lift-off at t = {} ms: the pad left the air film",
                    num(t * 1e3, 2)
                ),
                short_text: Some(format!("lift-off {} ms", num(t * 1e3, 1))),
                color: warn,
                near: event_pos,
            }),
            Outcome::Settled | Outcome::TimeUp => {}
        }
    }
    if at_end && outcome == Outcome::TimeUp && !scene.unstable {
        fig.notes.push(Note {
            text: format!("still moving at t = {} ms", num(t_end * 1e3, 0)),
            short_text: Some("not settled".into()),
            color: theme.muted,
            near: None,
        });
    }
}

/// Legend (a fixed set per chart kind, dimmed when absent, so the plot area does not
/// jump when the operating point moves).
pub(super) fn add_legend(r: &Run<'_>, fig: &mut Figure) {
    let Run {
        kind,
        scene,
        contact_um,
        predicted,
        initial,
        unit,
        dec,
        line_color,
        load_before,
        load_after,
        ..
    } = *r;
    let theme = &r.theme;
    // Legend (a fixed set per chart kind, dimmed when absent, so the plot area does
    // not jump when the operating point moves).
    let sym = kind.text().symbol;
    fig.legend.push(LegendEntry {
        label: format!("{LEGEND_RESPONSE} {sym}(t)"),
        short_label: Some(format!("{sym}(t)")),
        swatch: Swatch::Line {
            color: line_color,
            width: 2.0,
            dash: Dash::Solid,
        },
        dimmed: false,
    });
    fig.legend.push(LegendEntry {
        label: format!(
            "before the step ({} N): {} {unit}",
            num(load_before, 0),
            num(initial, dec)
        ),
        short_label: Some(format!("before: {} {unit}", num(initial, dec))),
        swatch: Swatch::Line {
            color: theme.muted,
            width: 1.4,
            dash: Dash::Solid,
        },
        dimmed: false,
    });
    let (pred_label, pred_short) = match (scene.prediction, predicted) {
        (Prediction::Steady(_), Some(v)) => (
            format!(
                "static prediction at {} N: {} {unit}",
                num(load_after, 0),
                num(v, dec)
            ),
            format!("prediction: {} {unit}", num(v, dec)),
        ),
        (Prediction::NoEquilibrium, _) => (
            format!("static prediction: none at {} N", num(load_after, 0)),
            "prediction: none".to_string(),
        ),
        _ => ("static prediction".to_string(), "prediction".to_string()),
    };
    fig.legend.push(LegendEntry {
        label: pred_label,
        short_label: Some(pred_short),
        swatch: Swatch::Line {
            color: theme.text,
            width: 1.5,
            dash: Dash::Dashed,
        },
        dimmed: predicted.is_none(),
    });
    if let (StepKind::Gap, Some(hc)) = (kind, contact_um) {
        fig.legend.push(LegendEntry {
            label: format!("contact h_c = {} µm", num(hc, 2)),
            short_label: Some("contact".into()),
            swatch: Swatch::Line {
                color: theme.unstable,
                width: 2.0,
                dash: Dash::Solid,
            },
            dimmed: !r.contact_shown(),
        });
    }
}
