//! What can be wrong with a link, and the limit on the forces it may give.

/// Largest |load| or |step| a link may give \[N\] (the pad carries a few hundred N).
pub const MAX_FORCE_N: f64 = 1e5;

/// A problem found in a link: the key it is about and one line for the user.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LinkProblem {
    /// The query key (a parameter key, `preset`, or the unknown key as written).
    pub key: String,
    /// The message, naming the key and saying what is used instead.
    pub message: String,
}

impl LinkProblem {
    /// `key` is given again: the first is used.
    pub fn repeated(key: &str) -> LinkProblem {
        LinkProblem {
            key: key.into(),
            message: format!("Link: `{key}` is given more than once; using the first."),
        }
    }

    /// `key` names an unknown `what` (the first 40 characters of `given` are quoted):
    /// the `known` ones are listed and what the page does `instead` is said.
    pub fn unknown(key: &str, what: &str, given: &str, known: &str, instead: &str) -> LinkProblem {
        LinkProblem {
            key: key.into(),
            message: format!(
                "Link: unknown {what} `{}` (known: {known}); {instead}.",
                given.chars().take(40).collect::<String>()
            ),
        }
    }
}
