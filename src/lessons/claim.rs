//! What a checkpoint's choice claims will happen, written in its file (`right = "ω_r falls"`
//! spelt `right = "omega_r falls"`), and decided on the wing before and after the change.
//! A choice is right exactly where its claim holds, so the right choice is computed from
//! the model in every regime, not stated once for Airplane W (doubling b from 2700 kg/s
//! removes the peak, and there "ω_r falls" is wrong).
//!
//! A claim is clauses joined by ` and `, each one of:
//! - a condition (`peak`, `not unbounded`, …, as for paragraphs), of the wing after;
//! - `Q rises`, `falls`, `stays`, `changes`, `halves`, `doubles`, `times N` (after
//!   against before; `halves`, `doubles` and `times` need a value that is not 0), `none`
//!   (no such value after), `exists` or `infinite` (not finite after);
//! - `Q = R`, `Q != R`, `Q < R`, `Q > R` after the change, R a number or a quantity;
//! - `most_power_at Q` (a quantity or a number): the drive's mean power P(ω) after is
//!   largest at ω = Q, found by a scan of P(ω) (not by the formula ω0);
//! - `xp stays` or `xp changes`: the particular solution x_p(t) itself, compared at
//!   several times.

use super::{Condition, parse_condition};
use crate::model::{Analysis, Curves, energy, tolerance};

/// A quantity a claim can name: (name, value in the wing, None where it does not exist).
type Reader = fn(&Analysis) -> Option<f64>;

const QUANTITIES: &[(&str, Reader)] = &[
    ("m", |a| Some(a.params.mass)),
    ("k", |a| Some(a.params.stiffness)),
    ("b", |a| Some(a.params.damping)),
    ("F0", |a| Some(a.params.force)),
    ("omega", |a| Some(a.params.omega)),
    ("x0", |a| Some(a.params.x0)),
    ("v0", |a| Some(a.params.v0)),
    ("p", |a| Some(a.p)),
    ("two_p", |a| Some(2.0 * a.p)),
    ("omega0", |a| Some(a.omega0)),
    ("omega0_sq", |a| Some(a.omega0_sq)),
    ("omega_d", |a| a.damped_frequency),
    ("omega_r", |a| a.resonance.omega_r()),
    ("peak_A", |a| a.resonance.peak_amplitude()),
    ("A", Analysis::amplitude),
    ("phi_deg", |a| a.phase().map(f64::to_degrees)),
    ("p_re", |a| Some(a.p_of_i_omega.re)),
    ("p_im", |a| Some(a.p_of_i_omega.im)),
    ("c1", |a| Some(a.c1)),
    ("c2", |a| Some(a.c2)),
    ("xp0", |a| Some(a.particular_start.0)),
    ("vp0", |a| Some(a.particular_start.1)),
    ("settling_time", |a| a.settling_time),
    ("mean_power", |a| energy::mean_power_at(a, a.params.omega)),
];

/// The names a claim can use as quantities.
pub fn names() -> impl Iterator<Item = &'static str> {
    QUANTITIES.iter().map(|(n, _)| *n)
}

fn reader(name: &str) -> Option<Reader> {
    QUANTITIES.iter().find(|(n, _)| *n == name).map(|&(_, r)| r)
}

/// The verbs a claim reads after a quantity (`times N` apart).
const VERBS: [&str; 9] = [
    "rises", "falls", "stays", "changes", "halves", "doubles", "none", "exists", "infinite",
];

#[derive(Debug, Clone, Copy, PartialEq)]
enum Verb {
    Rises,
    Falls,
    Stays,
    Changes,
    Times(f64),
    None,
    Exists,
    Infinite,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Op {
    Eq,
    Ne,
    Lt,
    Gt,
}

#[derive(Debug, Clone, Copy)]
enum Side {
    Number(f64),
    Quantity(Reader),
}

#[derive(Debug, Clone, Copy)]
enum Clause {
    Cond(Condition),
    Change(Reader, Verb),
    Compare(Reader, Op, Side),
    MostPowerAt(Side),
    Particular { stays: bool },
}

/// A claim, checked when the file is loaded.
#[derive(Debug, Clone)]
pub struct Claim {
    clauses: Vec<Clause>,
    /// As written, for messages.
    pub text: String,
}

impl PartialEq for Claim {
    fn eq(&self, other: &Claim) -> bool {
        self.text == other.text
    }
}

/// Reads a claim; the error says what could not be read.
pub fn parse(text: &str) -> Result<Claim, String> {
    let mut clauses = Vec::new();
    for part in text.split(" and ") {
        clauses.push(clause(part.trim())?);
    }
    Ok(Claim {
        clauses,
        text: text.trim().to_string(),
    })
}

fn quantity(name: &str) -> Result<Reader, String> {
    reader(name).ok_or_else(|| {
        format!(
            "unknown quantity \"{name}\" in a claim (known: {})",
            names().collect::<Vec<_>>().join(", ")
        )
    })
}

/// A number or a quantity.
fn side(text: &str) -> Result<Side, String> {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(Side::Number(x)),
        _ => quantity(text).map(Side::Quantity),
    }
}

fn clause(text: &str) -> Result<Clause, String> {
    let words: Vec<&str> = text.split_whitespace().collect();
    match words[..] {
        ["xp", "stays"] => Ok(Clause::Particular { stays: true }),
        ["xp", "changes"] => Ok(Clause::Particular { stays: false }),
        ["most_power_at", q] => Ok(Clause::MostPowerAt(side(q)?)),
        [q, "times", n] => match n.parse::<f64>() {
            Ok(n) if n.is_finite() && n != 0.0 => Ok(Clause::Change(quantity(q)?, Verb::Times(n))),
            _ => Err(format!("\"{q} times {n}\": times takes a number that is not 0")),
        },
        [q, verb] if VERBS.contains(&verb) => {
            let verb = match verb {
                "rises" => Verb::Rises,
                "falls" => Verb::Falls,
                "stays" => Verb::Stays,
                "changes" => Verb::Changes,
                "halves" => Verb::Times(0.5),
                "doubles" => Verb::Times(2.0),
                "none" => Verb::None,
                "exists" => Verb::Exists,
                "infinite" => Verb::Infinite,
                other => {
                    return Err(format!(
                        "a claim cannot read \"{other}\" after {q} (rises, falls, stays, changes, halves, doubles, times N, none, exists, infinite)"
                    ));
                }
            };
            Ok(Clause::Change(quantity(q)?, verb))
        }
        [q, op, rhs] => {
            let op = match op {
                "=" => Op::Eq,
                "!=" | "≠" => Op::Ne,
                "<" => Op::Lt,
                ">" => Op::Gt,
                other => return Err(format!("a claim cannot compare with \"{other}\" (=, !=, <, >)")),
            };
            Ok(Clause::Compare(quantity(q)?, op, side(rhs)?))
        }
        _ => parse_condition(text).map(Clause::Cond).map_err(|e| {
            format!("cannot read the claim \"{text}\": not a quantity with a verb or a comparison, and {e}")
        }),
    }
}

impl Claim {
    /// Whether the claim holds for the change from `before` to `after` (with its curves).
    pub fn holds(&self, before: &Analysis, after: &Analysis, after_curves: &Curves) -> bool {
        self.clauses
            .iter()
            .all(|c| c.holds(before, after, after_curves))
    }
}

impl Clause {
    fn holds(&self, before: &Analysis, after: &Analysis, curves: &Curves) -> bool {
        match *self {
            Clause::Cond(c) => c.holds(after, curves),
            Clause::Change(q, verb) => {
                let (was, now) = (q(before), q(after));
                match (verb, was, now) {
                    (Verb::None, _, now) => now.is_none(),
                    (Verb::Exists, _, now) => now.is_some(),
                    (Verb::Infinite, _, now) => now.is_some_and(|v| !v.is_finite()),
                    (_, Some(was), Some(now)) => match verb {
                        Verb::Stays => tolerance::equal(was, now),
                        Verb::Changes => !tolerance::equal(was, now),
                        Verb::Rises => now > was && !tolerance::equal(was, now),
                        Verb::Falls => now < was && !tolerance::equal(was, now),
                        Verb::Times(n) => was != 0.0 && tolerance::equal(now, was * n),
                        Verb::None | Verb::Exists | Verb::Infinite => false,
                    },
                    _ => false,
                }
            }
            Clause::Compare(q, op, side) => {
                let rhs = match side {
                    Side::Number(x) => Some(x),
                    Side::Quantity(r) => r(after),
                };
                let (Some(lhs), Some(rhs)) = (q(after), rhs) else {
                    return false;
                };
                match op {
                    Op::Eq => tolerance::equal(lhs, rhs),
                    Op::Ne => !tolerance::equal(lhs, rhs),
                    Op::Lt => lhs < rhs && !tolerance::equal(lhs, rhs),
                    Op::Gt => lhs > rhs && !tolerance::equal(lhs, rhs),
                }
            }
            Clause::MostPowerAt(side) => {
                let w = match side {
                    Side::Number(x) => Some(x),
                    Side::Quantity(q) => q(after),
                };
                w.is_some_and(|w| most_power_at(after, w))
            }
            Clause::Particular { stays } => same_particular(before, after) == stays,
        }
    }
}

/// Whether the mean power P(ω) of `a` is largest at ω = `w`: P(w) is at least P on a
/// scan of 0 < ω ≤ 4·max(ω0, w, 1/s-scale) and at w·(1 ± 1e-3), within a part in 10⁹.
fn most_power_at(a: &Analysis, w: f64) -> bool {
    let Some(at) = energy::mean_power_at(a, w) else {
        return false;
    };
    let span = 4.0 * a.omega0.max(w).max(a.p);
    if !(span.is_finite() && span > 0.0) {
        return false;
    }
    let n = 2000;
    let beaten = (1..=n)
        .map(|i| span * f64::from(i) / f64::from(n))
        .chain([w * (1.0 - 1e-3), w * (1.0 + 1e-3)])
        .filter_map(|om| energy::mean_power_at(a, om))
        .any(|p| p > at * (1.0 + 1e-9));
    !beaten
}

/// Whether x_p(t) is the same function for both wings: equal at several times, to a part
/// in 10⁹ of its size.
fn same_particular(before: &Analysis, after: &Analysis) -> bool {
    let w = before.params.omega.max(after.params.omega);
    let period = if w > 0.0 {
        std::f64::consts::TAU / w
    } else {
        1.0
    };
    let times = [0.0, 0.13, 0.37, 0.71, 1.1, 2.3].map(|f| f * period);
    let size = times
        .iter()
        .map(|&t| before.particular_at(t).0.abs())
        .fold(0.0, f64::max);
    times.iter().all(|&t| {
        let (x, y) = (before.particular_at(t), after.particular_at(t));
        (x.0 - y.0).abs() <= 1e-9 * size && (x.1 - y.1).abs() <= 1e-9 * size * w.max(1.0)
    })
}
