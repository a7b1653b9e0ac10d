//! One sentence on which fitted parameters this data cannot tell apart, and why.
//!
//! k_m and d_m: the steady model uses the membrane only through its compliance
//! A_m/k_m with A_m = π d_m²/4, in eq 1 (x = x_n + A_m (P1 − Pa)/k_m), in P1 at point B
//! (Pa + (x_bp − x_n) k_m/A_m) and in dx/dP1 = A_m/k_m of the stiffness (eq 21); no
//! steady quantity depends on k_m or d_m otherwise.

use crate::stats::Uncertainty;

/// Why a pair is confounded, when the model says so structurally.
fn structural_reason(a: &str, b: &str) -> Option<&'static str> {
    let pair = |x: &str, y: &str| (a == x && b == y) || (a == y && b == x);
    if pair("km", "dm") {
        Some("the steady model uses the membrane only through its compliance A_m/k_m = π d_m²/(4 k_m), so no steady measurement tells k_m and d_m apart: fix one of them (--km or --dm), or measure the membrane's stiffness on its own")
    } else {
        None
    }
}

/// The sentence for `keys` (fit order) and the analysis `u`; `None` if all identifiable.
pub fn explanation(keys: &[&str], u: &Uncertainty) -> Option<String> {
    if !u.singular && u.confounded.is_empty() {
        return None;
    }
    let mut parts: Vec<String> = Vec::new();
    for &(a, b) in &u.confounded {
        let (ka, kb) = (keys[a], keys[b]);
        let corr = u.correlation[a][b]
            .map(|c| format!(" (correlation {c:.4})"))
            .unwrap_or_default();
        parts.push(match structural_reason(ka, kb) {
            Some(why) => format!("`{ka}` and `{kb}` cannot be told apart by this data{corr}: {why}"),
            None => format!("`{ka}` and `{kb}` cannot be told apart by this data{corr}: they change the predictions in nearly the same way; fix one of them, or add measurements (flow, P1 or x, or loads over a wider range) that respond to them differently"),
        });
    }
    for &a in &u.inert {
        parts.push(format!(
            "`{}` does not change the steady model's predictions of this data: set it instead of fitting it",
            keys[a]
        ));
    }
    if parts.is_empty() {
        parts.push("the fitted parameters cannot be told apart by this data (JᵀJ is numerically singular): fix some of them or add measurements".into());
    }
    Some(parts.join("; "))
}
