//! The distributed film: a 2-D Reynolds solve of the pad in place of the paper's
//! lumped film (eq 9–10 and the load formula), for the steady state only.
//!
//! Steady, isothermal, laminar, no sliding. With u = p² the land obeys ∇·(h³∇u) = 0;
//! the triangular groove adds a line conductance K_g along the loop; each of the four
//! orifices (midpoints of the loop's sides) feeds a pocket of radius d_p/2 at uniform
//! pressure through the lumped model's ISO 6358 law with Cd(Re), unchanged
//! ([`crate::circuit::Circuit::g2`]); p = Pa on the pad's edges.
//!
//! Numerics: finite volumes on a uniform vertex-centred grid ([`grid`]) over the quarter
//! pad by symmetry, one envelope Cholesky per gap ([`band`], why not a crate is in its
//! doc comment), unit-injection responses of the pockets and a 2-unknown Newton on the
//! short-side and long-side orifice flows ([`response`]). The steady curve with this
//! film is [`curve_with_film`]; the dynamics (transients, stability, K(ω)) stay lumped.

pub mod band;
pub mod curve;
mod error;
pub mod grid;
pub mod response;
mod solve;
mod sweep;

pub use curve::{curve_with_film, FilmCurve, LN_H_STEP};
pub use error::Film2dError;
pub use solve::{solve_field, FieldSolution, Film, Film2d, DEFAULT_CELL};
