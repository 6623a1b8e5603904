//! Judging the reason given with a verdict: is each claim true of this wing, and which
//! verdicts does it allow? Both are found by evaluation: a claim is evaluated with the
//! wing's numbers, and what it implies is read off many wings of every kind (undamped,
//! underdamped, critical, overdamped, on and off the boundaries) — the verdicts of the
//! wings on which it holds.

use crate::format;
use crate::model::Params;
use crate::practice::answer::{Category, Claim, Fact, Reason, Rel, Side};
use crate::practice::question::{Question, Topic};
use crate::practice::rng::Rng;

/// What a verdict may be, for the question asked: a damping case, or whether ω_d (or
/// ω_r) exists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Undamped,
    Underdamped,
    Critical,
    Overdamped,
    /// The quantity asked for exists (a number is the answer).
    Exists,
    /// It does not (`none`).
    Missing,
}

/// The wing's quantities a reason may name, from m, b, k and ω.
#[derive(Debug, Clone, Copy)]
struct Wing {
    m: f64,
    b: f64,
    k: f64,
    omega: f64,
}

/// Equality of two computed values on a sampled wing (floating point only).
const SAMPLE_TOL: f64 = 1e-9;
/// Equality of two values in a reason about the question's wing: a student's numbers are
/// rounded (b² = 3.24×10⁶ for 3 240 000).
const STATED_TOL: f64 = 0.02;

impl Wing {
    fn of(p: &Params) -> Wing {
        Wing {
            m: p.mass,
            b: p.damping,
            k: p.stiffness,
            omega: p.omega,
        }
    }

    fn value(&self, name: &str) -> f64 {
        let (m, b, k) = (self.m, self.b, self.k);
        let p = b / (2.0 * m);
        let w0sq = k / m;
        match name {
            "b" => b,
            "m" => m,
            "k" => k,
            "p" => p,
            "ω0" => w0sq.sqrt(),
            "ω" => self.omega,
            "ζ" => b / (2.0 * (m * k).sqrt()),
            "ω_d" => (w0sq - p * p).sqrt(),
            "ω_r" => (w0sq - 2.0 * p * p).sqrt(),
            "b_c" => 2.0 * (m * k).sqrt(),
            "Δ" => b * b - 4.0 * m * k,
            _ => f64::NAN,
        }
    }

    /// The sign of b² − 4mk, with 0 for a value within floating point of the boundary.
    fn disc(&self) -> std::cmp::Ordering {
        let d = self.b * self.b - 4.0 * self.m * self.k;
        if d.abs() <= SAMPLE_TOL * 4.0 * self.m * self.k {
            std::cmp::Ordering::Equal
        } else {
            d.partial_cmp(&0.0).unwrap_or(std::cmp::Ordering::Equal)
        }
    }

    fn peak(&self) -> bool {
        let (p, w0sq) = (self.b / (2.0 * self.m), self.k / self.m);
        w0sq - 2.0 * p * p > SAMPLE_TOL * w0sq
    }

    fn case(&self) -> Class {
        use std::cmp::Ordering::*;
        if self.b == 0.0 {
            return Class::Undamped;
        }
        match self.disc() {
            Less => Class::Underdamped,
            Equal => Class::Critical,
            Greater => Class::Overdamped,
        }
    }

    fn fact(&self, f: Fact) -> bool {
        use std::cmp::Ordering::*;
        let d = self.disc();
        match f {
            Fact::ComplexRoots | Fact::Oscillates => d == Less,
            Fact::ImaginaryRoots | Fact::NoDamping => self.b == 0.0,
            Fact::RealRoots | Fact::DoesNotOscillate => d != Less,
            Fact::DistinctRealRoots => d == Greater,
            Fact::RepeatedRoot => d == Equal,
            Fact::Decays => self.b > 0.0,
            Fact::NoPeak => !self.peak(),
            Fact::HasPeak => self.peak(),
        }
    }
}

/// Wings of every kind, the boundaries included: b = 0, b = 2√(mk), b = √(2mk) (where
/// A(ω) stops having a peak), and b from a twentieth to twenty times critical.
fn samples() -> &'static [Wing] {
    use std::sync::OnceLock;
    static WINGS: OnceLock<Vec<Wing>> = OnceLock::new();
    WINGS.get_or_init(|| {
        let mut rng = Rng::for_item(0x5EA5_0000, 0);
        let mut unit = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        let mut out = Vec::new();
        for i in 0..400 {
            let m = 10f64.powf(1.0 + 3.0 * unit());
            let k = 10f64.powf(1.0 + 4.0 * unit());
            let bc = 2.0 * (m * k).sqrt();
            let b = match i % 5 {
                0 => 0.0,
                1 => bc,
                2 => bc / 2f64.sqrt(),
                _ => bc * 20f64.powf(2.0 * unit() - 1.0),
            };
            let omega = (k / m).sqrt() * 10f64.powf(unit() - 0.5);
            out.push(Wing { m, b, k, omega });
        }
        out
    })
}

/// What a judged reason comes to.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Judged {
    /// Every claim is true here and together they allow the verdict (and not every
    /// other): `shown` gives the numbers.
    Holds { shown: String },
    /// A claim is false for this wing.
    False { claim: String, detail: String },
    /// Every claim is true here, but they rule the verdict out: they mean `means`.
    RulesOut { claim: String, means: String },
    /// True, but it decides nothing (it holds for every verdict).
    Irrelevant,
    /// Nothing in it could be read.
    Unread(String),
}

impl Question {
    fn class_of(&self, w: &Wing) -> Option<Class> {
        match self.topic {
            Topic::DampingCase | Topic::RegimeFromSolution => Some(w.case()),
            Topic::DampedFrequency => Some(match w.case() {
                Class::Underdamped | Class::Undamped => Class::Exists,
                _ => Class::Missing,
            }),
            Topic::ResonantFrequency => Some(if w.b > 0.0 && !w.peak() {
                Class::Missing
            } else {
                Class::Exists
            }),
            _ => None,
        }
    }

    fn verdict_class(&self, c: Category) -> Option<Class> {
        Some(match c {
            Category::Undamped => Class::Undamped,
            Category::Underdamped => Class::Underdamped,
            Category::CriticallyDamped => Class::Critical,
            Category::Overdamped => Class::Overdamped,
            Category::None => Class::Missing,
        })
        .filter(|_| self.class_of(&Wing::of(&self.params)).is_some())
    }

    /// Judges `reason`, given for the verdict `c`, against this question's wing.
    pub(super) fn judge_reason(&self, c: Category, reason: &Reason) -> Judged {
        let here = Wing::of(&self.params);
        let Some(verdict) = self.verdict_class(c) else {
            return Judged::Irrelevant;
        };
        if reason.claims.is_empty() {
            return Judged::Unread(reason.text.clone());
        }
        // Each claim true here?
        for claim in &reason.claims {
            if let Some(detail) = falsity(claim, &here) {
                return Judged::False {
                    claim: claim.text().to_string(),
                    detail,
                };
            }
        }
        // What they allow, read off the sampled wings.
        let all: Vec<Class> = samples().iter().filter_map(|w| self.class_of(w)).collect();
        let mut allowed: Option<Vec<Class>> = None;
        let mut deciding = String::new();
        for claim in &reason.claims {
            for test in tests(claim) {
                let set: Vec<Class> = samples()
                    .iter()
                    .filter(|w| test(w))
                    .filter_map(|w| self.class_of(w))
                    .fold(Vec::new(), |mut v, c| {
                        if !v.contains(&c) {
                            v.push(c);
                        }
                        v
                    });
                let every = all.iter().all(|c| set.contains(c));
                if set.is_empty() || every {
                    continue;
                }
                if deciding.is_empty() {
                    deciding = claim.text().to_string();
                }
                allowed = Some(match allowed {
                    None => set,
                    Some(prev) => prev.into_iter().filter(|c| set.contains(c)).collect(),
                });
            }
        }
        let Some(allowed) = allowed else {
            return Judged::Irrelevant;
        };
        // The wing's own class first where the reason allows it.
        let mut allowed = allowed;
        if let Some(own) = self.class_of(&here)
            && let Some(i) = allowed.iter().position(|c| *c == own)
        {
            allowed.swap(0, i);
        }
        if allowed.contains(&verdict) {
            Judged::Holds {
                shown: shown(reason, &here),
            }
        } else {
            Judged::RulesOut {
                claim: deciding,
                means: self.means(&allowed),
            }
        }
    }

    /// A set of verdicts in words: "underdamped (or undamped)", "no oscillation".
    fn means(&self, set: &[Class]) -> String {
        let word = |c: &Class| match (c, self.topic) {
            (Class::Undamped, _) => "undamped",
            (Class::Underdamped, _) => "underdamped",
            (Class::Critical, _) => "critically damped",
            (Class::Overdamped, _) => "overdamped",
            (Class::Missing, Topic::ResonantFrequency) => "no resonant peak (none)",
            (Class::Missing, _) => "no oscillation (none)",
            (Class::Exists, Topic::ResonantFrequency) => "a resonant peak",
            (Class::Exists, _) => "an oscillation with a damped frequency",
        };
        match set {
            [one] => word(one).to_string(),
            [first, rest @ ..] => format!(
                "{} (or {})",
                word(first),
                rest.iter().map(word).collect::<Vec<_>>().join(" or ")
            ),
            [] => "nothing any wing does".to_string(),
        }
    }
}

/// The tests a claim makes of a wing: one per fact, one per pair of sides of a chain
/// (`b² = 3.24e6 < 4mk` tests b² < 4mk as well as each link).
/// A test a claim makes of a wing.
type Test<'a> = Box<dyn Fn(&Wing) -> bool + 'a>;

fn tests(claim: &Claim) -> Vec<Test<'_>> {
    match claim {
        Claim::Fact { fact, .. } => vec![Box::new(move |w: &Wing| w.fact(*fact))],
        Claim::Chain { sides, rels, .. } => {
            let mut out: Vec<Test<'_>> = Vec::new();
            for i in 0..sides.len() {
                for j in i + 1..sides.len() {
                    let Some(rel) = rels.get(i..j).and_then(Rel::chain) else {
                        continue;
                    };
                    let (a, b) = (&sides[i], &sides[j]);
                    if a.is_number() && b.is_number() {
                        continue;
                    }
                    out.push(Box::new(move |w: &Wing| compare(a, rel, b, w, SAMPLE_TOL)));
                }
            }
            out
        }
    }
}

fn compare(a: &Side, rel: Rel, b: &Side, w: &Wing, tol: f64) -> bool {
    match (a.value(|n| w.value(n)), b.value(|n| w.value(n))) {
        (Some(x), Some(y)) => rel.holds(x, y, tol),
        _ => false,
    }
}

/// Why a claim is false for this wing, or None when it is true.
fn falsity(claim: &Claim, w: &Wing) -> Option<String> {
    match claim {
        Claim::Fact { fact, .. } => (!w.fact(*fact)).then(|| {
            let why = match fact {
                Fact::NoDamping | Fact::ImaginaryRoots | Fact::Decays => {
                    format!("b = {} kg/s", format::num(w.b))
                }
                Fact::NoPeak | Fact::HasPeak => {
                    let (p, w0sq) = (w.b / (2.0 * w.m), w.k / w.m);
                    format!("ω0² − 2p² = {}", format::num(w0sq - 2.0 * p * p))
                }
                _ => format!("b² − 4mk = {}", format::num(w.value("Δ"))),
            };
            format!("\"{}\" is false here: {why}", fact.words())
        }),
        Claim::Chain { sides, rels, .. } => {
            for (i, rel) in rels.iter().enumerate() {
                let (a, b) = (&sides[i], &sides[i + 1]);
                let tol = if *rel == Rel::Equal || *rel == Rel::NotEqual {
                    STATED_TOL
                } else {
                    SAMPLE_TOL
                };
                if !compare(a, *rel, b, w, tol) {
                    let value = |s: &Side| {
                        s.value(|n| w.value(n))
                            .map_or("no real value".to_string(), format::num)
                    };
                    return Some(format!(
                        "{} {} {} is false here: {} = {} and {} = {}",
                        a.text.trim(),
                        rel.symbol(),
                        b.text.trim(),
                        a.text.trim(),
                        value(a),
                        b.text.trim(),
                        value(b)
                    ));
                }
            }
            None
        }
    }
}

/// The numbers behind a reason's comparisons, for the feedback: "b² = 3.24×10⁶,
/// 4mk = 2.92×10⁷".
fn shown(reason: &Reason, w: &Wing) -> String {
    let mut parts: Vec<String> = Vec::new();
    for claim in &reason.claims {
        if let Claim::Chain { sides, .. } = claim {
            for s in sides.iter().filter(|s| !s.is_number()) {
                if let Some(v) = s.value(|n| w.value(n)) {
                    let part = format!("{} = {}", s.text.trim(), format::num(v));
                    if !parts.contains(&part) {
                        parts.push(part);
                    }
                }
            }
        }
    }
    parts.join(", ")
}
