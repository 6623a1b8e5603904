//! What an answer is: the expected answer of a question (numbers, a case, a function
//! of t) and the categories a student may name.

use serde::{Serialize, Serializer};

/// A categorical answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Category {
    Undamped,
    Underdamped,
    CriticallyDamped,
    Overdamped,
    /// The quantity does not exist for these parameters (no peak, no oscillation).
    None,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Undamped,
        Category::Underdamped,
        Category::CriticallyDamped,
        Category::Overdamped,
        Category::None,
    ];

    /// The machine name used in JSON: `critically_damped`, `none`.
    pub fn id(self) -> &'static str {
        match self {
            Category::Undamped => "undamped",
            Category::Underdamped => "underdamped",
            Category::CriticallyDamped => "critically_damped",
            Category::Overdamped => "overdamped",
            Category::None => "none",
        }
    }

    /// The words a student reads.
    pub fn label(self) -> &'static str {
        match self {
            Category::CriticallyDamped => "critically damped",
            other => other.id(),
        }
    }

    pub fn from_case(case: crate::model::DampingCase) -> Category {
        use crate::model::DampingCase as D;
        match case {
            D::Undamped => Category::Undamped,
            D::Underdamped => Category::Underdamped,
            D::CriticallyDamped => Category::CriticallyDamped,
            D::Overdamped => Category::Overdamped,
        }
    }

    pub fn is_case(self) -> bool {
        self != Category::None
    }
}

/// The expected answer of a question: numbers in SI units and radians, or a category.
/// Serialises as a JSON array of numbers or as the category's id string.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    Numbers(Vec<f64>),
    Category(Category),
    /// A function of t, typed as an expression (`x_p(t)`, `X(t)`).
    Expression(ExpressionAnswer),
}

/// The expected answer of a question that asks for a function of t.
///
/// The answer is judged on samples: the student's expression is evaluated at `times` and
/// compared with `values`. Where the question allows arbitrary constants (a general
/// solution: A, B, c1, c2 free), `basis` holds the functions those constants multiply,
/// and a student's answer is right when its family is `values + span(basis)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExpressionAnswer {
    /// The true function as the worked solution writes it, in t, e.g.
    /// `0.3536·cos(2.646t − 1.209)`.
    pub text: String,
    /// Times (s) at which the answer is judged: about two drive periods and the transient.
    pub times: Vec<f64>,
    /// The true function at `times` (m); with free constants, one member of the family.
    pub values: Vec<f64>,
    /// The functions the free constants multiply, each sampled at `times`; empty when
    /// the answer has no free constants.
    pub basis: Vec<Vec<f64>>,
}

impl Serialize for Answer {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Answer::Numbers(v) => v.serialize(s),
            Answer::Category(c) => s.serialize_str(c.id()),
            Answer::Expression(e) => {
                use serde::ser::SerializeMap;
                let samples: Vec<[f64; 2]> = e
                    .times
                    .iter()
                    .zip(&e.values)
                    .map(|(&t, &x)| [t, x])
                    .collect();
                let mut map = s.serialize_map(Some(2))?;
                map.serialize_entry("expression", &e.text)?;
                map.serialize_entry("samples", &samples)?;
                map.end()
            }
        }
    }
}
