//! The canvas backend every chart draws through: plotters-canvas's
//! `CanvasBackend`, with three things a drag does hundreds of times a frame done once.
//!
//! - **Strokes in batches.** Consecutive paths of one colour and width (a dashed line's
//!   dashes, the grid's lines, a tick's segments) become one canvas path with one
//!   `stroke()`: a steady redraw made ~340 strokes (canvas calls counted in the browser
//!   during a drag), and the canvas rasterises each stroke on its own. A batch is
//!   stroked before anything else is drawn, at `present` and when the backend is dropped,
//!   so what is drawn over what is unchanged.
//! - **Context state set only when it changes.** `strokeStyle`, `lineWidth`, `fillStyle`,
//!   `font`, `textAlign` and `textBaseline` are written when they differ from what this
//!   backend last wrote; a pixel, which it hands on to `CanvasBackend`, forgets the colours,
//!   which that call sets.
//! - **Strings made once.** A label, font or colour goes to the canvas as a JS string
//!   kept from the last time it was drawn ([`crate::core::memo::Memo`]), not decoded from the
//!   wasm's memory again in every redraw.
//!
//! Lines, rectangles, circles and polygons are drawn here too, as `CanvasBackend` draws
//! them but with the colour kept; a single pixel is `CanvasBackend`'s own.

use crate::core::memo::Memo;
use aeropad_charts::simplify::{simplify, Px, CANVAS_TOLERANCE_PX};
use js_sys::JsString;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};
use plotters_canvas::CanvasBackend;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

#[wasm_bindgen]
extern "C" {
    /// The 2-D context, seen through the calls that take a kept JS string.
    #[wasm_bindgen(js_name = CanvasRenderingContext2D)]
    type KeptStrings;
    /// `ctx.font = value`.
    #[wasm_bindgen(method, setter = font)]
    fn set_font(this: &KeptStrings, value: &JsString);
    /// `ctx.fillStyle = value`.
    #[wasm_bindgen(method, setter = fillStyle)]
    fn set_fill_style(this: &KeptStrings, value: &JsString);
    /// `ctx.strokeStyle = value`.
    #[wasm_bindgen(method, setter = strokeStyle)]
    fn set_stroke_style(this: &KeptStrings, value: &JsString);
    /// `ctx.textAlign = value`.
    #[wasm_bindgen(method, setter = textAlign)]
    fn set_text_align(this: &KeptStrings, value: &JsString);
    /// `ctx.textBaseline = value`.
    #[wasm_bindgen(method, setter = textBaseline)]
    fn set_text_baseline(this: &KeptStrings, value: &JsString);
    /// `ctx.fillText(text, x, y)`.
    #[wasm_bindgen(method, catch, js_name = fillText)]
    fn fill_text(this: &KeptStrings, text: &JsString, x: f64, y: f64) -> Result<(), JsValue>;
}

/// How many distinct texts the canvases' string memo keeps: a page's redraw hands on
/// ~150 labels, fonts and colours, most of them the same from one redraw to the next.
const TEXTS_KEPT: usize = 2048;

thread_local! {
    static JS_TEXTS: RefCell<Memo<JsString>> = RefCell::new(Memo::new(TEXTS_KEPT));
}

/// Run `f` with `text` as a JS string, made only the first time it is asked for.
fn with_js<R>(text: &str, f: impl FnOnce(&JsString) -> R) -> R {
    JS_TEXTS.with(|memo| f(memo.borrow_mut().get_or_make(text, |t| JsString::from(t))))
}

/// A failed canvas call, as text.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct CanvasFail(String);

type Drawn = Result<(), DrawingErrorKind<CanvasFail>>;

/// A stroke: colour and width in backend px.
#[derive(Clone, Copy)]
struct Stroke(BackendColor, u32);

impl PartialEq for Stroke {
    fn eq(&self, other: &Self) -> bool {
        same_color(self.0, other.0) && self.1 == other.1
    }
}

fn same_color(a: BackendColor, b: BackendColor) -> bool {
    a.rgb == b.rgb && a.alpha == b.alpha
}

/// The canvas colour string of `c`, as plotters-canvas writes it.
fn css_color(c: BackendColor) -> String {
    let (r, g, b) = c.rgb;
    format!("rgba({r},{g},{b},{})", c.alpha)
}

/// The text state last written: font (style, size, family), alignment, baseline.
#[derive(PartialEq)]
struct TextState {
    style: &'static str,
    size: f64,
    family: String,
    align: &'static str,
    baseline: &'static str,
}

/// [`CanvasBackend`] with batched strokes and remembered context state.
pub struct BatchedCanvas {
    inner: CanvasBackend,
    ctx: CanvasRenderingContext2d,
    /// The stroke of the path being collected (not yet stroked).
    open: Option<Stroke>,
    stroke: Option<Stroke>,
    fill: Option<BackendColor>,
    text: Option<TextState>,
}

impl BatchedCanvas {
    /// The backend of `canvas`'s 2-D context (`None`: the canvas has none).
    pub fn new(canvas: HtmlCanvasElement) -> Option<BatchedCanvas> {
        let ctx = canvas.get_context("2d").ok()??.dyn_into().ok()?;
        Some(BatchedCanvas {
            inner: CanvasBackend::with_canvas_object(canvas)?,
            ctx,
            open: None,
            stroke: None,
            fill: None,
            text: None,
        })
    }

    /// The context, for the calls that take a kept JS string.
    fn kept(&self) -> &KeptStrings {
        self.ctx.unchecked_ref()
    }

    /// Whether `color` draws anything; if it does, the collected path is stroked first,
    /// so that a shape drawn now lies over it.
    fn begin_shape(&mut self, color: BackendColor) -> bool {
        if color.alpha == 0.0 {
            return false;
        }
        self.flush();
        true
    }

    /// [`Self::begin_shape`] for a filled (`fill`) or outlined shape in `style`, with
    /// its colour set as the fill or as the stroke.
    fn begin_painted_shape<S: BackendStyle>(&mut self, style: &S, fill: bool) -> bool {
        let color = style.color();
        if !self.begin_shape(color) {
            return false;
        }
        if fill {
            self.set_fill(color);
        } else {
            self.set_stroke(Stroke(color, style.stroke_width()));
        }
        true
    }

    /// Stroke the collected path, if any.
    fn flush(&mut self) {
        if self.open.take().is_some() {
            self.ctx.stroke();
        }
    }

    /// Flush, then let `CanvasBackend` draw; it sets the colours itself.
    fn hand_on(
        &mut self,
        draw: impl FnOnce(
            &mut CanvasBackend,
        )
            -> Result<(), DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>>,
    ) -> Drawn {
        self.flush();
        self.stroke = None;
        self.fill = None;
        draw(&mut self.inner).map_err(from_inner)
    }

    fn set_stroke(&mut self, st: Stroke) {
        if self.stroke != Some(st) {
            with_js(&css_color(st.0), |c| self.kept().set_stroke_style(c));
            self.ctx.set_line_width(f64::from(st.1));
            self.stroke = Some(st);
        }
    }

    fn set_fill(&mut self, c: BackendColor) {
        if !self.fill.is_some_and(|f| same_color(f, c)) {
            with_js(&css_color(c), |c| self.kept().set_fill_style(c));
            self.fill = Some(c);
        }
    }

    fn set_text(&mut self, t: TextState) {
        if self.text.as_ref() == Some(&t) {
            return;
        }
        let last = self.text.as_ref();
        if last.map(|l| l.baseline) != Some(t.baseline) {
            with_js(t.baseline, |v| self.kept().set_text_baseline(v));
        }
        if last.map(|l| l.align) != Some(t.align) {
            with_js(t.align, |v| self.kept().set_text_align(v));
        }
        if last.is_none_or(|l| (l.style, l.size, &l.family) != (t.style, t.size, &t.family)) {
            let font = format!("{} {}px {}", t.style, t.size, t.family);
            with_js(&font, |f| self.kept().set_font(f));
        }
        self.text = Some(t);
    }
}

impl std::fmt::Debug for BatchedCanvas {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BatchedCanvas")
            .field("batching", &self.open.is_some())
            .finish_non_exhaustive()
    }
}

impl Drop for BatchedCanvas {
    fn drop(&mut self) {
        self.flush();
    }
}

/// An error of the wrapped `CanvasBackend`, as this backend's.
fn from_inner<E: std::error::Error + Send + Sync>(
    e: DrawingErrorKind<E>,
) -> DrawingErrorKind<CanvasFail> {
    match e {
        DrawingErrorKind::DrawingError(e) => {
            DrawingErrorKind::DrawingError(CanvasFail(e.to_string()))
        }
        DrawingErrorKind::FontError(e) => DrawingErrorKind::FontError(e),
    }
}

/// A line's ends as `CanvasBackend` draws them: a level line half a pixel up, an upright
/// one half a pixel left (plotters-canvas's `fine_hor_ver_lines`).
fn on_pixel_grid(from: BackendCoord, to: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let (mut a, mut b) = (
        (f64::from(from.0), f64::from(from.1)),
        (f64::from(to.0), f64::from(to.1)),
    );
    if from.0 == to.0 {
        a.0 -= 0.5;
        b.0 -= 0.5;
    }
    if from.1 == to.1 {
        a.1 -= 0.5;
        b.1 -= 0.5;
    }
    (a, b)
}

fn js_fail(e: wasm_bindgen::JsValue) -> DrawingErrorKind<CanvasFail> {
    DrawingErrorKind::DrawingError(CanvasFail(format!("{e:?}")))
}

fn text_state<S: BackendTextStyle>(style: &S) -> TextState {
    let font_style = match style.style() {
        plotters_backend::FontStyle::Normal => "normal",
        plotters_backend::FontStyle::Italic => "italic",
        plotters_backend::FontStyle::Oblique => "oblique",
        plotters_backend::FontStyle::Bold => "bold",
    };
    let anchor = style.anchor();
    TextState {
        style: font_style,
        size: style.size(),
        family: style.family().as_str().to_string(),
        align: match anchor.h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "center",
        },
        baseline: match anchor.v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        },
    }
}

impl DrawingBackend for BatchedCanvas {
    type ErrorType = CanvasFail;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Drawn {
        Ok(())
    }

    fn present(&mut self) -> Drawn {
        self.flush();
        Ok(())
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Drawn {
        self.hand_on(|b| b.draw_pixel(point, color))
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Drawn {
        // As `CanvasBackend::draw_line` (a level or upright line half a pixel up or
        // left, onto the pixel grid), with the colour kept.
        if !self.begin_shape(style.color()) {
            return Ok(());
        }
        self.set_stroke(Stroke(style.color(), style.stroke_width()));
        let (from, to) = on_pixel_grid(from, to);
        self.ctx.begin_path();
        self.ctx.move_to(from.0, from.1);
        self.ctx.line_to(to.0, to.1);
        self.ctx.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Drawn {
        // As `CanvasBackend::draw_rect`, with the colour kept.
        if !self.begin_painted_shape(style, fill) {
            return Ok(());
        }
        let (x0, y0) = (f64::from(upper_left.0), f64::from(upper_left.1));
        let (x1, y1) = (f64::from(bottom_right.0), f64::from(bottom_right.1));
        if fill {
            self.ctx.fill_rect(x0, y0, x1 - x0, y1 - y0);
        } else {
            self.ctx.stroke_rect(x0, y0, x1 - x0, y1 - y0);
        }
        Ok(())
    }

    /// Collected into the open path while the stroke stays the same, its vertices
    /// thinned to a quarter pixel ([`simplify`]); as `CanvasBackend::draw_path`: no
    /// half-pixel shift, nothing for a clear colour.
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Drawn {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let path: Vec<Px> = path.into_iter().collect();
        let Some(&start) = path.first() else {
            return Ok(());
        };
        let st = Stroke(color, style.stroke_width());
        if self.open != Some(st) {
            self.flush();
            self.ctx.begin_path();
            self.set_stroke(st);
            self.open = Some(st);
        }
        self.ctx.move_to(f64::from(start.0), f64::from(start.1));
        for p in simplify(&path, CANVAS_TOLERANCE_PX).iter().skip(1) {
            self.ctx.line_to(f64::from(p.0), f64::from(p.1));
        }
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Drawn {
        // As `CanvasBackend::draw_circle`, with the colour kept.
        if !self.begin_painted_shape(style, fill) {
            return Ok(());
        }
        self.ctx.begin_path();
        let (x, y) = (f64::from(center.0), f64::from(center.1));
        self.ctx
            .arc(x, y, f64::from(radius), 0.0, std::f64::consts::TAU)
            .map_err(js_fail)?;
        if fill {
            self.ctx.fill();
        } else {
            self.ctx.stroke();
        }
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Drawn {
        // As `CanvasBackend::fill_polygon`, with the colour kept.
        if !self.begin_shape(style.color()) {
            return Ok(());
        }
        let mut vert = vert.into_iter();
        let Some(start) = vert.next() else {
            return Ok(());
        };
        self.set_fill(style.color());
        self.ctx.begin_path();
        self.ctx.move_to(f64::from(start.0), f64::from(start.1));
        for p in vert {
            self.ctx.line_to(f64::from(p.0), f64::from(p.1));
        }
        self.ctx.close_path();
        self.ctx.fill();
        Ok(())
    }

    /// As `CanvasBackend::draw_text`, writing only the state that changed. Rotated text
    /// is drawn between `save` and `restore`, which leaves the state as it was.
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Drawn {
        let color = style.color();
        if !self.begin_shape(color) {
            return Ok(());
        }
        let quarter_turns = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 1.0,
            FontTransform::Rotate180 => 2.0,
            FontTransform::Rotate270 => 3.0,
        };
        let (x, y) = (f64::from(pos.0), f64::from(pos.1));
        if quarter_turns == 0.0 {
            self.set_text(text_state(style));
            self.set_fill(color);
            return with_js(text, |t| self.kept().fill_text(t, x, y)).map_err(js_fail);
        }
        self.ctx.save();
        let (saved_text, saved_fill) = (self.text.take(), self.fill.take());
        let drawn = self
            .ctx
            .translate(x, y)
            .and_then(|()| self.ctx.rotate(quarter_turns * std::f64::consts::FRAC_PI_2))
            .and_then(|()| {
                self.set_text(text_state(style));
                self.set_fill(color);
                with_js(text, |t| self.kept().fill_text(t, 0.0, 0.0))
            })
            .map_err(js_fail);
        self.ctx.restore();
        (self.text, self.fill) = (saved_text, saved_fill);
        drawn
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<CanvasFail>> {
        self.inner
            .estimate_text_size(text, style)
            .map_err(from_inner)
    }
}
