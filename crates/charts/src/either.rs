//! [`EitherBackend`]: one backend type that is one of two, so a program that draws the
//! same charts on two backends (the page: its canvases, and SVG for the downloads)
//! compiles every chart once instead of once per backend.
//!
//! Every chart function is generic over [`DrawingBackend`]; a program that calls it with
//! two backend types gets two copies of it. In the page's wasm that was 43 KB of code
//! (measured by the name section of a build without wasm-opt: the schematic, the
//! figure painter, the pen, plotters' drawing area). With both backends behind this
//! enum there is one copy, and each backend call goes through one `match`.
//!
//! Every trait method is handed on, defaults included, so a drawing on
//! `EitherBackend::Right(svg)` is byte for byte the drawing on `svg` (tested).

use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};
use std::fmt;

/// `L` or `R`, as one [`DrawingBackend`].
#[derive(Debug)]
pub enum EitherBackend<L, R> {
    /// The first backend (the page: its canvas).
    Left(L),
    /// The second backend (the page: the SVG of a download).
    Right(R),
}

/// An error of either backend.
#[derive(Debug)]
pub enum EitherError<L, R> {
    /// The first backend's error.
    Left(L),
    /// The second backend's error.
    Right(R),
}

impl<L: fmt::Display, R: fmt::Display> fmt::Display for EitherError<L, R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EitherError::Left(e) => e.fmt(f),
            EitherError::Right(e) => e.fmt(f),
        }
    }
}

impl<L: std::error::Error, R: std::error::Error> std::error::Error for EitherError<L, R> {}

type Fail<L, R> = DrawingErrorKind<
    EitherError<<L as DrawingBackend>::ErrorType, <R as DrawingBackend>::ErrorType>,
>;

/// A backend's error as the pair's: the same kind, its value tagged with its side.
fn tag<E, T>(e: DrawingErrorKind<E>, side: impl FnOnce(E) -> T) -> DrawingErrorKind<T>
where
    E: std::error::Error + Send + Sync,
    T: std::error::Error + Send + Sync,
{
    match e {
        DrawingErrorKind::DrawingError(e) => DrawingErrorKind::DrawingError(side(e)),
        DrawingErrorKind::FontError(e) => DrawingErrorKind::FontError(e),
    }
}

/// Call `$call` on whichever backend `$self` holds, tagging its error.
macro_rules! on_either {
    ($self:expr, $b:ident => $call:expr) => {
        match $self {
            EitherBackend::Left($b) => $call.map_err(|e| tag(e, EitherError::Left)),
            EitherBackend::Right($b) => $call.map_err(|e| tag(e, EitherError::Right)),
        }
    };
}

/// `fn name[generics](args);` → the trait method `name`, handed on with [`on_either`].
macro_rules! hand_on {
    ($(fn $name:ident[$($gen:tt)*]($($arg:ident: $ty:ty),*);)*) => {$(
        fn $name<$($gen)*>(&mut self, $($arg: $ty),*) -> Result<(), Fail<L, R>> {
            on_either!(self, b => b.$name($($arg),*))
        }
    )*};
}

impl<L: DrawingBackend, R: DrawingBackend> DrawingBackend for EitherBackend<L, R> {
    type ErrorType = EitherError<L::ErrorType, R::ErrorType>;

    fn get_size(&self) -> (u32, u32) {
        match self {
            EitherBackend::Left(b) => b.get_size(),
            EitherBackend::Right(b) => b.get_size(),
        }
    }

    // Each `&mut self` method: its signature (the trait's), handed on to the side held.
    hand_on! {
        fn ensure_prepared[]();
        fn present[]();
        fn draw_pixel[](point: BackendCoord, color: BackendColor);
        fn draw_line[S: BackendStyle](from: BackendCoord, to: BackendCoord, style: &S);
        fn draw_rect[S: BackendStyle](
            corner: BackendCoord, opposite: BackendCoord, style: &S, fill: bool
        );
        fn draw_path[S: BackendStyle, I: IntoIterator<Item = BackendCoord>](path: I, style: &S);
        fn draw_circle[S: BackendStyle](
            center: BackendCoord, radius: u32, style: &S, fill: bool
        );
        fn fill_polygon[S: BackendStyle, I: IntoIterator<Item = BackendCoord>](vert: I, style: &S);
        fn draw_text[S: BackendTextStyle](text: &str, style: &S, pos: BackendCoord);
        fn blit_bitmap[](pos: BackendCoord, size: (u32, u32), src: &[u8]);
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Fail<L, R>> {
        on_either!(self, b => b.estimate_text_size(text, style))
    }
}
