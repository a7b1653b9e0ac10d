//! The film model choice (issue 11): the URL key `film` (`lumped`, the default, or
//! `reynolds`) and its link problems. Pure.

use crate::state::LinkProblem;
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

#[cfg(test)]
mod tests {
    use crate::state::PageState;
    use aeropad_model::film2d::Film;

    #[test]
    fn film_round_trips_through_the_url() {
        let mut s = PageState::from_query("preset=fig7").state;
        assert_eq!(s.film, Film::Lumped);
        assert!(!s.to_query().contains("film"), "the default is not written");
        s.film = Film::Reynolds;
        let q = s.to_query();
        assert!(q.contains("film=reynolds"), "{q}");
        let back = PageState::from_query(&q);
        assert!(back.problems.is_empty(), "{:?}", back.problems);
        assert_eq!(back.state, s);
    }

    #[test]
    fn a_bad_film_is_a_problem_naming_film() {
        let r = PageState::from_query("film=finite-elements&km=2e5");
        assert_eq!(r.state.film, Film::Lumped);
        assert_eq!(r.problems.len(), 1, "{:?}", r.problems);
        assert_eq!(r.problems[0].key, "film");
        assert!(r.problems[0].message.contains("finite-elements"));
        let twice = PageState::from_query("film=reynolds&film=lumped");
        assert_eq!(twice.state.film, Film::Reynolds);
        assert_eq!(twice.problems[0].key, "film");
    }
}
