//! The load chart's description: the zones and the shape of the load–gap curve in
//! words that hold for every shape it takes. Along a traced curve (ordered by P1) the
//! load grows and the gap mostly narrows; the shapes differ in where that fails:
//!
//! - **monotone**: the gap narrows all the way; the zones are gap ranges.
//! - **saturated**: the valve never regulates (it stays in one zone, or saturates as
//!   soon as the membrane leaves the by-pass: B = C).
//! - **overcompensating** (an S-bend): from a point on, the gap widens as the load grows
//!   (negative stiffness, the pad rises when loaded) up to a fold of infinite stiffness,
//!   then narrows again. Each load still has one gap, but a gap in the band that bends
//!   back has three loads: a pad held at a set gap there would jump between branches
//!   at the band's ends.
//! - **folded in load**: the load itself falls for a stretch (a maximum, then a
//!   minimum): loaded past that maximum the pad would jump to a wider gap on the branch
//!   that carries the same load, and back when unloaded below the minimum.

use super::words::{gap_at, um, zone_name};
use crate::axis::num;
use crate::steady::{fold_indices, in_window};
use crate::Scene;
use aeropad_model::{SteadyCurve, Zone};

/// Load \[N\] in words, no decimals.
fn newtons(f: f64) -> String {
    num(f, 0)
}

/// The indices of `c`'s points inside the scene's gap window with a finite load.
fn window_indices(scene: &Scene, c: &SteadyCurve) -> Vec<usize> {
    (0..c.points.len())
        .filter(|&i| in_window(scene, &c.points[i]) && c.points[i].load.is_finite())
        .collect()
}

/// The load's first local maximum along `idx` followed by the next minimum, as indices
/// (the load falls in between), if the load is not monotone along the curve.
fn load_turn(c: &SteadyCurve, idx: &[usize]) -> Option<(usize, usize)> {
    let f = |k: usize| c.points[idx[k]].load;
    let top = (1..idx.len().saturating_sub(1)).find(|&k| f(k) > f(k - 1) && f(k) > f(k + 1))?;
    let bottom = (top + 1..idx.len().saturating_sub(1)).find(|&k| f(k) < f(k + 1))?;
    Some((idx[top], idx[bottom]))
}

/// Where a pad whose load passes the maximum at `top` (falls below the minimum at
/// `bottom`) lands: the first point after `bottom` carrying at least the maximum, and
/// the last point before `top` carrying at most the minimum.
fn landings(
    c: &SteadyCurve,
    idx: &[usize],
    top: usize,
    bottom: usize,
) -> (Option<f64>, Option<f64>) {
    let (f_top, f_bottom) = (c.points[top].load, c.points[bottom].load);
    let up = idx
        .iter()
        .find(|&&i| i > bottom && c.points[i].load >= f_top)
        .map(|&i| c.points[i].h * 1e6);
    let down = idx
        .iter()
        .rev()
        .find(|&&i| i < top && c.points[i].load <= f_bottom)
        .map(|&i| c.points[i].h * 1e6);
    (up, down)
}

/// The load jump of a curve whose load falls for a stretch, in words.
fn load_jump_text(c: &SteadyCurve, idx: &[usize], top: usize, bottom: usize) -> String {
    let (t, b) = (&c.points[top], &c.points[bottom]);
    let mut s = format!(
        "; the load falls from {} N at {} µm to {} N at {} µm before it rises again",
        newtons(t.load),
        um(t.h * 1e6),
        newtons(b.load),
        um(b.h * 1e6)
    );
    let (up, down) = landings(c, idx, top, bottom);
    if let Some(up) = up {
        s += &format!(
            ": loaded past {} N the pad would jump from {} to {} µm",
            newtons(t.load),
            um(t.h * 1e6),
            um(up)
        );
        if let Some(down) = down {
            s += &format!(
                ", and back from {} to {} µm when unloaded below {} N",
                um(b.h * 1e6),
                um(down),
                newtons(b.load)
            );
        }
    }
    s
}

/// Gaps \[µm\] `a`, `b` in words with one decimal, or as many more (up to three) as
/// it takes to tell them apart.
fn gaps(a: f64, b: f64) -> (String, String) {
    let d = (1..=3).find(|&d| num(a, d) != num(b, d)).unwrap_or(3);
    (num(a, d), num(b, d))
}

/// How the gap and the load move from point `i` to `j`: (gap widens, load grows).
fn direction(c: &SteadyCurve, i: usize, j: usize) -> (bool, bool) {
    let (p, q) = (&c.points[i], &c.points[j]);
    (q.h > p.h, q.load > p.load)
}

/// The indices of `idx` where the gap or the load turns back (the ends included).
fn turning_points(c: &SteadyCurve, idx: &[usize]) -> Vec<usize> {
    let mut out = vec![idx[0]];
    for w in idx.windows(3) {
        if direction(c, w[0], w[1]) != direction(c, w[1], w[2]) {
            out.push(w[1]);
        }
    }
    out.push(idx[idx.len() - 1]);
    out
}

/// One stretch of the curve from point `i` to `j` in words (where it ends).
fn stretch_text(c: &SteadyCurve, i: usize, j: usize, folds: &[usize]) -> String {
    let (p, q) = (&c.points[i], &c.points[j]);
    let h = gaps(p.h * 1e6, q.h * 1e6).1;
    let f = newtons(q.load);
    let fold = if folds.contains(&j) {
        ", up to the fold (infinite stiffness)"
    } else {
        ""
    };
    match direction(c, i, j) {
        (false, true) => format!("the gap narrows to {h} µm at {f} N{fold}"),
        (true, true) => format!(
            "the gap widens to {h} µm as the load grows to {f} N (negative stiffness: the pad rises when loaded){fold}"
        ),
        (true, false) => format!("the load falls to {f} N as the gap widens to {h} µm{fold}"),
        (false, false) => format!("the gap narrows to {h} µm as the load falls to {f} N{fold}"),
    }
}

/// For a gap band that bends back (between the lowest and the highest gap where the
/// curve turns): a gap there has three loads, so a pad held at a set gap jumps at the
/// band's ends.
fn gap_band_text(c: &SteadyCurve, turns: &[usize]) -> Option<String> {
    // The gap's turning points: B (or where the regulation starts) and the folds; not
    // where the regulation ends.
    let ends = &turns[..turns.len() - 1];
    let widening = turns.windows(2).any(|w| direction(c, w[0], w[1]).0);
    if !widening || ends.len() < 2 {
        return None;
    }
    let hs = ends.iter().map(|&i| c.points[i].h * 1e6);
    let lo = hs.clone().fold(f64::INFINITY, f64::min);
    let hi = hs.fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = gaps(lo, hi);
    Some(format!(
        "; a gap between {lo} and {hi} µm carries three loads: held at a set gap there, the pad would jump between branches at {lo} and {hi} µm"
    ))
}

/// The zones of a curve that regulates (B exists, C after it or none), and its shape:
/// the zones as gap ranges when the gap narrows all the way, else the regulation zone
/// stretch by stretch with the jumps it implies.
fn regulating_text(scene: &Scene, c: &SteadyCurve, b: usize) -> String {
    let idx = window_indices(scene, c);
    let hb = um(c.points[b].h * 1e6);
    let last = c.c.unwrap_or(c.points.len() - 1);
    let reg: Vec<usize> = idx
        .iter()
        .copied()
        .filter(|&i| i >= b && i <= last)
        .collect();
    let turns = if reg.len() >= 2 {
        turning_points(c, &reg)
    } else {
        Vec::new()
    };
    let turn = load_turn(c, &idx);
    let narrowing = turns.len() == 2 && !direction(c, turns[0], turns[1]).0;
    if turn.is_none() && (turns.len() < 2 || narrowing) {
        return match gap_at(c, c.c) {
            Some(hc) => format!(
                "by-pass above {hb} µm, regulation from {hb} to {hc} µm, saturation below {hc} µm; the gap narrows steadily as the load grows",
                hc = um(hc)
            ),
            None => format!("by-pass above {hb} µm, regulation below; the gap narrows steadily as the load grows"),
        };
    }
    let folds = fold_indices(c);
    let stretches: Vec<String> = turns
        .windows(2)
        .map(|w| stretch_text(c, w[0], w[1], &folds))
        .collect();
    let mut s = format!(
        "by-pass above {hb} µm (up to {} N); regulation from {} to {} N in an S-bend: {}",
        newtons(c.points[b].load),
        newtons(c.points[b].load),
        newtons(c.points[last].load),
        stretches.join(", then ")
    );
    if let Some(hc) = gap_at(c, c.c) {
        s += &format!("; saturation below {} µm", um(hc));
    }
    s += &gap_band_text(c, &turns).unwrap_or_default();
    if let Some((top, bottom)) = turn {
        s += &load_jump_text(c, &idx, top, bottom);
    }
    s
}

/// The zones and shape of `c` in words (without the maximum load).
pub(super) fn zones_text(c: &SteadyCurve, scene: &Scene) -> String {
    match (c.b, c.c) {
        (Some(b), Some(cc)) if cc <= b => format!(
            "by-pass above {h} µm (up to {f} N), saturation below {h} µm: the valve saturates as soon as the membrane leaves the by-pass (no regulation zone)",
            h = um(c.points[b].h * 1e6),
            f = newtons(c.points[b].load)
        ),
        (Some(b), _) => regulating_text(scene, c, b),
        (None, Some(cc)) if c.points.first().map(|p| p.zone) == Some(Zone::Regulation) => format!(
            "regulation above {h} µm (the membrane never rests at the by-pass), saturation below {h} µm",
            h = um(c.points[cc].h * 1e6)
        ),
        _ => match c.points.first().map(|p| p.zone) {
            Some(Zone::Passive) => "a passive pad (no valve)".to_string(),
            Some(z) => format!("the valve stays in {} (no regulation)", zone_name(z)),
            None => "no points".to_string(),
        },
    }
}

#[cfg(test)]
mod tests {
    use crate::{describe, ChartKind, Scene, Series};
    use aeropad_model::presets::preset;
    use aeropad_model::{solve_curve, CurveOptions, Params, SteadyCurve};

    /// The curve of `p` (the paper's gap window) and its load chart's description.
    fn described(p: Params) -> (SteadyCurve, String) {
        let c = solve_curve(&p, &CurveOptions::default()).expect("curve");
        let scene = Scene {
            series: vec![Series::new("", 0, c.clone())],
            ..Scene::default()
        };
        let text = describe(ChartKind::Load, &scene);
        (c, text)
    }

    fn with(km: f64, xn_um: f64) -> Params {
        Params {
            km,
            xn: xn_um * 1e-6,
            ..Params::default()
        }
    }

    /// Gap \[µm\] and load \[N\] of point `i` as the description writes them.
    fn hf(c: &SteadyCurve, i: usize) -> (String, String) {
        let p = &c.points[i];
        (format!("{:.1}", p.h * 1e6), format!("{:.0}", p.load))
    }

    #[test]
    fn a_monotone_curve_gives_its_zones_as_gap_ranges() {
        // fig7's x_n = 0 µm: regulation without overcompensation (MODEL.md §7).
        let (c, text) = described(with(1.8e5, 0.0));
        let (b, cc) = (c.b.expect("B"), c.c.expect("C"));
        assert!(
            c.points[b].h > c.points[cc].h,
            "the gap narrows from B to C"
        );
        let ((hb, _), (hc, _)) = (hf(&c, b), hf(&c, cc));
        assert!(
            text.starts_with(&format!(
                "Load capacity: by-pass above {hb} µm, regulation from {hb} to {hc} µm, \
                 saturation below {hc} µm; the gap narrows steadily as the load grows; maximum load"
            )),
            "{text}"
        );
        for word in ["S-bend", "negative", "fold", "jump"] {
            assert!(!text.contains(word), "{word}: {text}");
        }
    }

    #[test]
    fn an_overcompensating_s_bend_names_the_branch_that_bends_back_and_the_gaps_of_the_jumps() {
        // fig7's primary curve, x_n = −30 µm: the gap widens from B to the fold, then
        // narrows to C, which lies between them (MODEL.md §7's table).
        let (c, text) = described(preset("fig7").expect("fig7").params);
        let (b, cc, fold) = (c.b.expect("B"), c.c.expect("C"), c.folds[0]);
        let h = |i: usize| c.points[i].h;
        assert!(
            h(b) < h(cc) && h(cc) < h(fold),
            "an S-bend: B below C below the fold"
        );
        let ((hb, fb), (hc, fc), (hfold, ffold)) = (hf(&c, b), hf(&c, cc), hf(&c, fold));
        for part in [
            format!("by-pass above {hb} µm (up to {fb} N)"),
            format!("regulation from {fb} to {fc} N in an S-bend"),
            format!(
                "the gap widens to {hfold} µm as the load grows to {ffold} N (negative stiffness: \
                 the pad rises when loaded), up to the fold (infinite stiffness)"
            ),
            format!("then the gap narrows to {hc} µm at {fc} N; saturation below {hc} µm"),
            format!("the pad would jump between branches at {hb} and {hfold} µm"),
        ] {
            assert!(text.contains(&part), "missing \"{part}\" in: {text}");
        }
        // No zone given as a gap range: those overlap on a curve that bends back.
        assert!(
            !text.contains(&format!("regulation from {hb} to")),
            "{text}"
        );
        assert!(!text.contains(&format!("below {hb} µm")), "{text}");
        // The load rises all along: no jump under a growing load.
        assert!(!text.contains("load falls"), "{text}");
    }

    #[test]
    fn a_curve_whose_load_turns_back_names_the_jump_under_load() {
        // A soft, strongly preloaded membrane: past B the load falls for a stretch while
        // the gap widens, so a growing load must jump to a wider gap.
        let (c, text) = described(with(5e4, -60.0));
        let loads: Vec<f64> = c.points.iter().map(|p| p.load).collect();
        let top = (1..loads.len() - 1)
            .find(|&i| loads[i] > loads[i - 1] && loads[i] > loads[i + 1])
            .expect("a load maximum");
        let bottom = (top + 1..loads.len() - 1)
            .find(|&i| loads[i] < loads[i + 1])
            .expect("a load minimum after it");
        let ((ht, ft), (hb, fb)) = (hf(&c, top), hf(&c, bottom));
        let said = format!(
            "the load falls from {ft} N at {ht} µm to {fb} N at {hb} µm before it rises again: \
             loaded past {ft} N the pad would jump from {ht} to "
        );
        let at = text
            .find(&said)
            .unwrap_or_else(|| panic!("missing \"{said}\" in: {text}"));
        // It lands on the branch that carries the same load, at a wider gap.
        let rest = &text[at + said.len()..];
        let landing: f64 = rest
            .split(' ')
            .next()
            .and_then(|s| s.parse().ok())
            .expect("a gap");
        assert!(landing > c.points[top].h * 1e6, "{landing} µm: {text}");
        assert!(
            text.contains(&format!("when unloaded below {fb} N")),
            "{text}"
        );
    }

    #[test]
    fn a_valve_that_saturates_at_once_has_no_regulation_zone() {
        // fig10's primary curve, k_m = 3e5 N/m: point C is point B (MODEL.md §7).
        let (c, text) = described(preset("fig10").expect("fig10").params);
        assert_eq!(c.b, c.c);
        let (hb, fb) = hf(&c, c.b.expect("B"));
        assert!(
            text.starts_with(&format!(
                "Load capacity: by-pass above {hb} µm (up to {fb} N), saturation below {hb} µm: \
                 the valve saturates as soon as the membrane leaves the by-pass (no regulation zone)"
            )),
            "{text}"
        );
    }

    #[test]
    fn a_membrane_off_the_nozzle_regulates_from_the_start() {
        // x_n = +40 µm: the membrane never rests at the by-pass distance.
        let (c, text) = described(with(1.8e5, 40.0));
        assert_eq!(c.b, None);
        let (hc, _) = hf(&c, c.c.expect("C"));
        assert!(
            text.starts_with(&format!(
                "Load capacity: regulation above {hc} µm (the membrane never rests at the \
                 by-pass), saturation below {hc} µm"
            )),
            "{text}"
        );
    }
}
