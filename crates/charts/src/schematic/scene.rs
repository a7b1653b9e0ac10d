//! The state a schematic draws ([`SchematicScene`]: pressures, flows, gap and membrane
//! position with the geometry and scales), built from a steady point or a transient
//! sample, and its checks.

use crate::view::Render;
use crate::ChartError;
use aeropad_model::circuit::Circuit;
use aeropad_model::dynamics::Sample;
use aeropad_model::{CurvePoint, Params};

/// One state of the valve and the pad, with the geometry and scales to draw it. SI
/// units (Pa absolute, m, kg/s, N). Build with [`SchematicScene::from_point`] or
/// [`SchematicScene::from_sample`], or fill every field yourself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchematicScene {
    /// Supply pressure Ps \[Pa\] (top of the colour scale).
    pub ps: f64,
    /// Ambient pressure Pa \[Pa\] (bottom of the colour scale). Must be below `ps`.
    pub pa: f64,
    /// Valve chamber pressure P1 \[Pa\].
    pub p1: f64,
    /// Orifice outlet pressure P2 \[Pa\].
    pub p2: f64,
    /// Mean groove pressure P0 \[Pa\].
    pub p0: f64,
    /// Gap h \[m\], ≥ 0.
    pub h: f64,
    /// Membrane–nozzle distance x \[m\], ≥ 0 (x_bp in the by-pass zone).
    pub x: f64,
    /// Initial membrane–nozzle distance x_n \[m\] (negative = preloaded membrane): drawn
    /// as the membrane's dashed rest position.
    pub xn: f64,
    /// By-pass distance x_bp \[m\]: at x ≤ x_bp the valve is in by-pass.
    pub xbp: f64,
    /// Flow through the valve nozzle G1 \[kg/s\] (the supply flow Q).
    pub g1: f64,
    /// Flow through one pad orifice G2 \[kg/s\].
    pub g2: f64,
    /// Film outflow to ambient G3 \[kg/s\] (all four sides).
    pub g3: f64,
    /// External load F \[N\] (pressing the pad down).
    pub load: f64,
    /// Number of pad orifices n (the section shows two of them).
    pub orifices: u32,
    /// Membrane diameter d_m \[m\]: the chamber is drawn this wide, to scale with the
    /// nozzle; x is exaggerated relative to it.
    pub membrane_diameter: f64,
    /// Nozzle diameter d_n \[m\].
    pub nozzle_diameter: f64,
    /// Pad length A \[m\]: the pad's length is the scale of the lower drawing; h is
    /// exaggerated relative to it.
    pub pad_length: f64,
    /// Length a of the grooved supply rectangle \[m\] (the orifices sit at ±a/2).
    pub groove_length: f64,
    /// Orifice diameter d_p \[m\].
    pub orifice_diameter: f64,
    /// Largest x the drawing makes room for \[m\] (e.g. x at P1 = Ps); fixes the
    /// membrane's exaggeration factor so it does not change while x moves.
    pub x_max: f64,
    /// Largest gap the drawing makes room for \[m\] (larger gaps are clipped and flagged).
    pub h_max: f64,
    /// Contact height h_c \[m\]: at h ≤ h_c the drawing says "touchdown" (0 = never).
    pub h_contact: f64,
    /// The mass flow drawn with the full arrow thickness \[kg/s\]; `None` = the largest
    /// of G1, n·G2, G3 of this state. Pass a fixed value while animating.
    pub flow_ref: Option<f64>,
    /// Nl/min per kg/s, for the flow labels (ANR air: 1/ρ_ANR · 6·10⁴).
    pub nl_min_per_kg_s: f64,
    /// Dark theme.
    pub dark: bool,
    /// Backend pixels per CSS pixel, in (0, 16].
    pub scale: f64,
    /// Draw the title.
    pub title: bool,
}

/// Largest gap drawn by default \[m\].
pub const DEFAULT_H_MAX: f64 = 30e-6;

impl SchematicScene {
    /// Geometry, pressures and scales of `params`, with the state of nothing yet
    /// (P1 = P2 = P0 = Pa, h = h_max / 2, x = x_bp, no flow).
    pub fn base(params: &Params) -> Result<SchematicScene, ChartError> {
        let c = Circuit::new(params).map_err(|e| ChartError::Model(e.to_string()))?;
        Ok(SchematicScene {
            ps: params.ps,
            pa: params.pa,
            p1: params.pa,
            p2: params.pa,
            p0: params.pa,
            h: DEFAULT_H_MAX / 2.0,
            x: params.xbp,
            xn: params.xn,
            xbp: params.xbp,
            g1: 0.0,
            g2: 0.0,
            g3: 0.0,
            load: 0.0,
            orifices: params.n,
            membrane_diameter: params.dm,
            nozzle_diameter: params.dn,
            pad_length: params.pad_a,
            groove_length: params.sup_a,
            orifice_diameter: params.dp,
            x_max: c.x_of_p1(params.ps).0,
            h_max: DEFAULT_H_MAX,
            h_contact: params.h_contact,
            flow_ref: None,
            nl_min_per_kg_s: aeropad_model::params::AIR_CONSUMPTION.from_si(params, 1.0),
            dark: false,
            scale: 1.0,
            title: true,
        })
    }

    /// A steady point of `params` (G1 = n·G2 = G3 = the point's flow).
    pub fn from_point(params: &Params, p: &CurvePoint) -> Result<SchematicScene, ChartError> {
        let n = f64::from(params.n.max(1));
        Ok(SchematicScene {
            p1: p.p1,
            p2: p.p2,
            p0: p.p0,
            h: p.h,
            x: p.x,
            g1: p.flow,
            g2: p.flow / n,
            g3: p.flow,
            load: p.load,
            ..SchematicScene::base(params)?
        })
    }

    /// One sample of a transient of `params`: G1 from the sample, G2 and G3 from the
    /// circuit at the sample's pressures and gap (they differ from G1 while the
    /// chamber and the film fill or empty). The load is the external load.
    pub fn from_sample(params: &Params, s: &Sample) -> Result<SchematicScene, ChartError> {
        let c = Circuit::new(params).map_err(|e| ChartError::Model(e.to_string()))?;
        let (g2, g3) = if s.h > 0.0 && s.h.is_finite() {
            (c.g2(s.p1, s.p2, s.h).g, c.g3(s.p0, s.h))
        } else {
            (0.0, 0.0)
        };
        Ok(SchematicScene {
            p1: s.p1,
            p2: s.p2,
            p0: s.p0,
            h: s.h.max(0.0),
            x: s.x,
            g1: s.flow,
            g2,
            g3,
            load: s.f_ext,
            ..SchematicScene::base(params)?
        })
    }

    pub(super) fn validate(&self) -> Result<(), ChartError> {
        use Rule::{Finite, NonNegative, Positive};
        self.view().check_scale()?;
        let values = [
            ("ps", self.ps, Finite),
            ("pa", self.pa, Finite),
            ("p1", self.p1, Finite),
            ("p2", self.p2, Finite),
            ("p0", self.p0, Finite),
            ("x", self.x, Finite),
            ("xn", self.xn, Finite),
            ("xbp", self.xbp, Finite),
            ("g1", self.g1, Finite),
            ("g2", self.g2, Finite),
            ("g3", self.g3, Finite),
            ("load", self.load, Finite),
            ("pa", self.pa, Positive),
            ("membrane_diameter", self.membrane_diameter, Positive),
            ("nozzle_diameter", self.nozzle_diameter, Positive),
            ("pad_length", self.pad_length, Positive),
            ("groove_length", self.groove_length, Positive),
            ("orifice_diameter", self.orifice_diameter, Positive),
            ("x_max", self.x_max, Positive),
            ("h_max", self.h_max, Positive),
            ("nl_min_per_kg_s", self.nl_min_per_kg_s, Positive),
        ];
        for (field, value, rule) in values {
            rule.check(field, value)?;
        }
        check(self.ps > self.pa, "ps", self.ps, "must exceed pa")?;
        NonNegative.check("h", self.h)?;
        NonNegative.check("h_contact", self.h_contact)?;
        check(self.x >= 0.0, "x", self.x, "must be ≥ 0")?;
        let (a, len) = (self.groove_length, self.pad_length);
        check(a < len, "groove_length", a, "must be below pad_length")?;
        if let Some(g) = self.flow_ref {
            Positive.check("flow_ref", g)?;
        }
        Ok(())
    }
}

/// What a scene value must be.
#[derive(Debug, Clone, Copy)]
enum Rule {
    Finite,
    Positive,
    NonNegative,
}

impl Rule {
    /// [`ChartError::BadValue`] naming `field` unless `value` keeps the rule.
    fn check(self, field: &'static str, value: f64) -> Result<(), ChartError> {
        let (ok, text) = match self {
            Rule::Finite => (value.is_finite(), "must be finite"),
            Rule::Positive => (value > 0.0, "must be positive and finite"),
            Rule::NonNegative => (value >= 0.0, "must be ≥ 0 and finite"),
        };
        check(ok && value.is_finite(), field, value, text)
    }
}

/// [`ChartError::BadValue`] naming `field` unless `ok`.
fn check(ok: bool, field: &'static str, value: f64, rule: &'static str) -> Result<(), ChartError> {
    if ok {
        Ok(())
    } else {
        Err(ChartError::BadValue { field, value, rule })
    }
}
