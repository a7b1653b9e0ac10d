//! The one typed failure that crosses the worker boundary ([`WorkerError`]: kind,
//! offending key, message), and how each model error becomes one. Apart from the
//! message types so that the jobs (map, lesson, packing) report failures without
//! depending on the protocol that carries their answers.

use aeropad_model::dynamics::DynamicsError;
use aeropad_model::film2d::Film2dError;
use aeropad_model::params::ParamError;
use aeropad_model::SolveError;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// What kind of failure a [`WorkerError`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ErrorKind {
    /// A parameter is invalid ([`WorkerError::key`] names it).
    Param,
    /// The model could not solve this configuration.
    Solve,
    /// The message could not be decoded or asks for too much.
    Protocol,
}

/// A typed failure that crosses the worker boundary: kind, offending key, message.
#[derive(Debug, Clone, PartialEq, Error, Serialize, Deserialize)]
#[error("{message}")]
pub struct WorkerError {
    /// Kind of failure.
    pub kind: ErrorKind,
    /// The parameter key at fault (`km`, `xn`, …) for [`ErrorKind::Param`].
    pub key: Option<String>,
    /// Label of the family member the failure is about (`None`: the primary configuration).
    pub member: Option<String>,
    /// One line for the user, naming the key when there is one.
    pub message: String,
}

impl WorkerError {
    /// A protocol failure (undecodable or oversized request).
    pub fn protocol(message: impl Into<String>) -> Self {
        WorkerError {
            kind: ErrorKind::Protocol,
            key: None,
            member: None,
            message: message.into(),
        }
    }

    /// A model failure of the primary configuration (`member` = `None`) or of a family member.
    pub fn from_solve(err: &SolveError, member: Option<&str>) -> Self {
        let (kind, key) = match err {
            SolveError::Param(p) => (ErrorKind::Param, Some(p.key().to_string())),
            _ => (ErrorKind::Solve, None),
        };
        let message = match member {
            Some(m) => format!("{m}: {err}"),
            None => err.to_string(),
        };
        WorkerError {
            kind,
            key,
            member: member.map(str::to_string),
            message,
        }
    }

    /// A 2-D film failure: a parameter error names its key (`n` for a count
    /// of orifices other than 4), anything else is a solve failure.
    pub fn from_film(err: &Film2dError, member: Option<&str>) -> Self {
        match err {
            Film2dError::Solve(e) => Self::from_solve(e, member),
            _ => WorkerError {
                kind: match err {
                    Film2dError::Orifices { .. } => ErrorKind::Param,
                    _ => ErrorKind::Solve,
                },
                key: matches!(err, Film2dError::Orifices { .. }).then(|| err.field().to_string()),
                member: member.map(str::to_string),
                message: match member {
                    Some(m) => format!("{m}: {err}"),
                    None => err.to_string(),
                },
            },
        }
    }

    /// A dynamics failure (of the primary configuration's lab).
    pub fn from_dynamics(err: &DynamicsError) -> Self {
        match err {
            DynamicsError::Solve(e) => Self::from_solve(e, None),
            _ => WorkerError {
                kind: ErrorKind::Solve,
                key: None,
                member: None,
                message: err.to_string(),
            },
        }
    }

    /// A parameter failure.
    pub fn from_param(err: &ParamError, member: Option<&str>) -> Self {
        Self::from_solve(&SolveError::Param(err.clone()), member)
    }
}
