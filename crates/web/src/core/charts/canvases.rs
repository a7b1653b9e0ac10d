//! The charts' canvases by id: the four steady charts and the step lab's four charts,
//! in page order.

use aeropad_charts::ChartKind;

/// The four charts, in page order, with their canvas ids and file names.
pub const CHARTS: [(ChartKind, &str, &str); 4] = [
    (ChartKind::Load, "chart-load", "load"),
    (ChartKind::Flow, "chart-flow", "flow"),
    (ChartKind::Membrane, "chart-membrane", "membrane"),
    (ChartKind::Stiffness, "chart-stiffness", "stiffness"),
];

/// The step-force lab's canvases, in [`aeropad_charts::StepKind::ALL`] order.
pub const STEP_CANVASES: [&str; 4] = [
    "chart-step-gap",
    "chart-step-p1",
    "chart-step-x",
    "chart-step-flow",
];

/// A canvas drawn only near the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Canvas {
    /// Steady chart `i` (an index into [`CHARTS`]).
    Steady(usize),
    /// Step chart `i` (an index into [`aeropad_charts::StepKind::ALL`]).
    Step(usize),
    /// The dynamic stiffness chart.
    Dynstiff,
    /// The schematic.
    Schematic,
    /// The pressure map.
    Pressure,
}

/// How many canvases are drawn only near the screen.
pub const COUNT: usize = CHARTS.len() + STEP_CANVASES.len() + 3;

impl Canvas {
    /// Every such canvas, in page order of their bits.
    pub fn all() -> impl Iterator<Item = Canvas> {
        (0..COUNT).map(Canvas::from_bit)
    }

    /// The canvas's element id.
    pub fn id(self) -> &'static str {
        match self {
            Canvas::Steady(i) => CHARTS[i].1,
            Canvas::Step(i) => STEP_CANVASES[i],
            Canvas::Dynstiff => "chart-dynstiff",
            Canvas::Schematic => "schematic",
            Canvas::Pressure => "chart-pressure",
        }
    }

    fn bit(self) -> usize {
        let (steady, steps) = (CHARTS.len(), STEP_CANVASES.len());
        match self {
            Canvas::Steady(i) => i,
            Canvas::Step(i) => steady + i,
            Canvas::Dynstiff => steady + steps,
            Canvas::Schematic => steady + steps + 1,
            Canvas::Pressure => steady + steps + 2,
        }
    }

    fn from_bit(bit: usize) -> Canvas {
        let (steady, steps) = (CHARTS.len(), STEP_CANVASES.len());
        match bit {
            b if b < steady => Canvas::Steady(b),
            b if b < steady + steps => Canvas::Step(b - steady),
            b if b == steady + steps => Canvas::Dynstiff,
            b if b == steady + steps + 1 => Canvas::Schematic,
            _ => Canvas::Pressure,
        }
    }
}

/// A set of [`Canvas`]es.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Canvases(u16);

impl Canvases {
    /// The empty set.
    pub const NONE: Canvases = Canvases(0);

    /// Whether `c` is in the set.
    pub fn contains(self, c: Canvas) -> bool {
        self.0 & (1 << c.bit()) != 0
    }

    /// Put `c` in.
    pub fn insert(&mut self, c: Canvas) {
        self.0 |= 1 << c.bit();
    }

    /// Take `c` out.
    pub fn remove(&mut self, c: Canvas) {
        self.0 &= !(1 << c.bit());
    }

    /// Whether the set is empty.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The canvases of both sets.
    pub fn union(self, other: Canvases) -> Canvases {
        Canvases(self.0 | other.0)
    }

    /// The canvases of this set that are not in `other`.
    pub fn minus(self, other: Canvases) -> Canvases {
        Canvases(self.0 & !other.0)
    }

    /// The canvases in both sets.
    pub fn and(self, other: Canvases) -> Canvases {
        Canvases(self.0 & other.0)
    }

    /// The canvases of the set, in bit order.
    pub fn iter(self) -> impl Iterator<Item = Canvas> {
        Canvas::all().filter(move |c| self.contains(*c))
    }
}

impl FromIterator<Canvas> for Canvases {
    fn from_iter<I: IntoIterator<Item = Canvas>>(iter: I) -> Self {
        let mut set = Canvases::NONE;
        for c in iter {
            set.insert(c);
        }
        set
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_canvas_has_its_own_bit_and_id() {
        let all: Vec<Canvas> = Canvas::all().collect();
        assert_eq!(all.len(), COUNT);
        for (bit, c) in all.iter().enumerate() {
            assert_eq!(c.bit(), bit);
            assert_eq!(Canvas::from_bit(bit), *c);
        }
        let mut ids: Vec<&str> = all.iter().map(|c| c.id()).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), COUNT, "one element a canvas");
    }
}
