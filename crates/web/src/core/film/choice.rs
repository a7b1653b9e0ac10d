//! The film model choice: the URL key `film` (`lumped`, the default, or
//! `reynolds`) and its link problems. Pure.

use crate::core::state::problem::LinkProblem;
use aeropad_model::film2d::Film;

/// The film model of a link's extras: the first valid `film`; a bad or repeated value
/// is a problem naming `film` (the lumped film is used instead).
pub fn restore_film(extras: &[(String, String)], problems: &mut Vec<LinkProblem>) -> Film {
    let mut film = None;
    for (_, v) in extras.iter().filter(|(k, _)| k == "film") {
        if film.is_some() {
            problems.push(LinkProblem::repeated("film"));
            continue;
        }
        match Film::parse(v) {
            Some(f) => film = Some(f),
            None => {
                problems.push(LinkProblem::unknown(
                    "film",
                    "film model",
                    v,
                    "lumped, reynolds",
                    "using lumped",
                ));
                film = Some(Film::Lumped);
            }
        }
    }
    film.unwrap_or_default()
}
