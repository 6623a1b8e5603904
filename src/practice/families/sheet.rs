//! The numbers of one wing written once for every prompt, hint and worked solution,
//! and the pieces every question family builds its questions from.

use crate::describe;
use crate::format::{self, num};
use crate::model::{Analysis, DampingCase};
use crate::practice::answer::Answer;
use crate::practice::question::{Misconception, Trap};

pub(super) type Parts = (String, Answer, Vec<String>, String, Vec<Trap>);

/// The numbers of one wing, written once for all prompts and hints.
pub(super) struct Sheet<'a> {
    pub(super) a: &'a Analysis,
    pub(super) m: String,
    pub(super) k: String,
    pub(super) b: String,
    pub(super) f0: String,
    pub(super) w: String,
    pub(super) x0: String,
    pub(super) v0: String,
    pub(super) p: String,
    pub(super) p2: String,
    pub(super) w0: String,
    pub(super) w0sq: String,
    pub(super) fpm: String,
    /// p² − ω0²
    pub(super) disc: f64,
    pub(super) equation: String,
}

/// A rate written before t as a student writes it: `2.5t`, and `t` alone for 1
/// (e^(−t), not e^(−1t)).
pub(super) fn times_t(rate: &str) -> String {
    if rate == "1" {
        "t".to_string()
    } else {
        format!("{rate}t")
    }
}

pub(super) fn exact(x: f64) -> String {
    format::sig(x, 6)
}

impl<'a> Sheet<'a> {
    pub(super) fn new(a: &'a Analysis) -> Sheet<'a> {
        let pr = &a.params;
        Sheet {
            a,
            m: exact(pr.mass),
            k: exact(pr.stiffness),
            b: exact(pr.damping),
            f0: exact(pr.force),
            w: exact(pr.omega),
            x0: exact(pr.x0),
            v0: exact(pr.v0),
            p: num(a.p),
            p2: num(a.p * a.p),
            w0: num(a.omega0),
            w0sq: num(a.omega0_sq),
            fpm: num(a.force_per_mass),
            disc: a.p.mul_add(a.p, -a.omega0_sq),
            equation: describe::equation(a),
        }
    }

    pub(super) fn wing(&self) -> String {
        format!(
            "A wing section of mass m = {} kg on a spring of stiffness k = {} N/m with damping b = {} kg/s",
            self.m, self.k, self.b
        )
    }

    pub(super) fn p_step(&self) -> String {
        format!(
            "p = b/(2m) = {}/(2·{}) = {} s⁻¹ and ω0² = k/m = {}/{} = {} s⁻².",
            self.b, self.m, self.p, self.k, self.m, self.w0sq
        )
    }

    /// The steps of the exponential response formula a mark scheme credits, with this
    /// wing's numbers: p(iω), then |p(iω)| and its argument, then A and φ (`then` is the
    /// response's form: `A cos(ωt − φ)`, or `A sin(ωt − φ)` for a sine drive).
    pub(super) fn erf_steps(&self, then: &str) -> String {
        let (re, im, abs) = self.p_of_i_omega();
        let phi = self.a.phase().unwrap_or(0.0);
        let amp = self.a.amplitude().unwrap_or(f64::NAN);
        format!(
            "p(iω) = (ω0² − ω²) + i·2pω = ({} − {}²) + i·2·{}·{} = {}\n\
             |p(iω)| = √(({})² + ({})²) = {}, φ = arg p(iω) = atan2({}, {}) = {} rad ({})\n\
             A = (F0/m)/|p(iω)| = {}/{} = {} m, so x_p = {then}",
            self.w0sq,
            self.w,
            self.p,
            self.w,
            format::complex(num_complex::Complex64::new(re, im), 4),
            num(re),
            num(im),
            num(abs),
            num(im),
            num(re),
            num(phi),
            format::degrees(phi),
            self.fpm,
            num(abs),
            num(amp),
        )
    }

    /// Re and Im of p(iω), and |p(iω)|.
    pub(super) fn p_of_i_omega(&self) -> (f64, f64, f64) {
        let z =
            crate::model::response::p_of_i_omega(self.a.p, self.a.omega0_sq, self.a.params.omega);
        (z.re, z.im, z.norm())
    }
}

/// `a − b` written without a double sign: `0 − 0.3448`, `0 + 0.3448`.
pub(super) fn minus(a: &str, b: f64) -> String {
    if b < 0.0 {
        format!("{a} + {}", num(-b))
    } else {
        format!("{a} − {}", num(b))
    }
}

pub(super) fn numbers(v: &[f64]) -> Answer {
    Answer::Numbers(v.to_vec())
}

pub(super) fn trap(v: &[f64], why: impl Into<String>) -> Trap {
    Trap {
        answer: numbers(v),
        explanation: why.into(),
        misconception: None,
    }
}

/// A trap naming one of the documented misconceptions.
pub(super) fn named(v: &[f64], m: Misconception, why: impl Into<String>) -> Trap {
    Trap {
        answer: numbers(v),
        explanation: why.into(),
        misconception: Some(m),
    }
}

/// Which of three wordings of the question itself.
pub(super) fn ask(v: usize) -> usize {
    v % 3
}

/// Which of `n` forms of a topic's question (what is asked).
pub(super) fn form(v: usize, n: usize) -> usize {
    (v / 9) % n.max(1)
}

impl Sheet<'_> {
    /// The wing and its equation, in one of three wordings (each names m in kg).
    pub(super) fn intro(&self, v: usize) -> String {
        match (v / 3) % 3 {
            0 => format!("{}: {}.", self.wing(), self.equation),
            // With b = 0 there is no damper to name.
            1 if self.a.params.damping == 0.0 => format!(
                "A wing section is modelled as a spring–mass system with m = {} kg, k = {} N/m and no damping (b = 0), so that {}.",
                self.m, self.k, self.equation
            ),
            1 => format!(
                "A wing section is modelled as a damped spring–mass system with m = {} kg, b = {} kg/s and k = {} N/m, so that {}.",
                self.m, self.b, self.k, self.equation
            ),
            _ => format!(
                "The vertical displacement x (m) of a wing section of mass m = {} kg satisfies {}, where b = {} kg/s and k = {} N/m.",
                self.m, self.equation, self.b, self.k
            ),
        }
    }

    /// The wing without its drive, in one of three wordings.
    pub(super) fn free_intro(&self, v: usize) -> String {
        match (v / 3) % 3 {
            0 => format!("{}.", self.wing()),
            1 if self.a.params.damping == 0.0 => format!(
                "A wing section of mass m = {} kg is held by a structure of stiffness k = {} N/m, with no damper (b = 0).",
                self.m, self.k
            ),
            1 => format!(
                "A wing section of mass m = {} kg is held by a structure of stiffness k = {} N/m and a damper of constant b = {} kg/s.",
                self.m, self.k, self.b
            ),
            _ => format!(
                "The free vertical motion of a wing section satisfies {}·x'' + {}·x' + {}·x = 0 (m = {} kg, b = {} kg/s, k = {} N/m).",
                self.m, self.b, self.k, self.m, self.b, self.k
            ),
        }
    }

    /// p and ω0² with b/m used for p (the b_over_m_for_p slip).
    pub(super) fn slipped_p(&self) -> f64 {
        2.0 * self.a.p
    }
}

pub(super) fn case_sentence(s: &Sheet) -> String {
    match s.a.case() {
        DampingCase::Undamped => "b = 0, so p = 0: nothing takes energy out and the free motion never dies out. The wing is undamped.".to_string(),
        case => {
            let rel = match case {
                DampingCase::Underdamped => "<",
                DampingCase::CriticallyDamped => "=",
                _ => ">",
            };
            format!(
                "p² − ω0² = {} − {} = {} {rel} 0, so the wing is {}.",
                s.p2,
                s.w0sq,
                num(s.disc),
                case.label()
            )
        }
    }
}

/// How far apart two answers must be for a trap to count as a different answer: a
/// student typing the trap is more than "close".
pub const TRAP_MARGIN: f64 = 0.02;

/// The relative distance between an answer and a trap: the largest relative difference of
/// their parts (roots as complex numbers in the nearer order; the parts of a pair on the
/// scale of the larger); infinite for answers of different shapes.
pub fn trap_distance(answer: &Answer, trap: &Answer) -> f64 {
    match (answer, trap) {
        (Answer::Category(a), Answer::Category(b)) if a == b => 0.0,
        (Answer::Numbers(e), Answer::Numbers(t)) if e.len() == t.len() => {
            if e.len() == 4 {
                let z = |v: &[f64], i: usize| num_complex::Complex64::new(v[2 * i], v[2 * i + 1]);
                let d = |a: num_complex::Complex64, b: num_complex::Complex64| {
                    (a - b).norm() / b.norm().max(1e-300)
                };
                let straight = d(z(t, 0), z(e, 0)).max(d(z(t, 1), z(e, 1)));
                let crossed = d(z(t, 0), z(e, 1)).max(d(z(t, 1), z(e, 0)));
                return straight.min(crossed);
            }
            let floor = 0.1 * e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            e.iter()
                .zip(t)
                .map(|(&e, &t)| (t - e).abs() / e.abs().max(floor).max(1e-300))
                .fold(0.0, f64::max)
        }
        (Answer::Expression(e), Answer::Expression(t)) if e.values.len() == t.values.len() => {
            let scale = e
                .values
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()))
                .max(1e-300);
            e.values
                .iter()
                .zip(&t.values)
                .map(|(a, b)| (a - b).abs() / scale)
                .fold(0.0, f64::max)
        }
        _ => f64::INFINITY,
    }
}
