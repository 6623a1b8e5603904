//! A verdict with its reason: `underdamped, since b² < 4mk`, `none (it does not
//! oscillate)`, `b² = 3.24e6 < 4mk = 2.92e7 so underdamped`. The reason is read into
//! claims — comparisons of the wing's quantities, or facts in words — that marking
//! judges against the wing (true here? which cases do they allow?).

use super::error::ParseError;
use super::expr::{Env, Expr, Parser, eval};
use super::key::Category;
use super::lex::{Lexing, lex};
use super::words::{WordMatch, word};

/// One side of a comparison in a reason: an expression in the wing's quantities.
#[derive(Debug, Clone, PartialEq)]
pub struct Side {
    expr: Expr,
    /// As typed: `4mk`.
    pub text: String,
    /// The quantities it names, in the order they first appear: `b`, `m`, `k`, `ω0` …
    pub names: Vec<String>,
}

impl Side {
    /// Its value with each named quantity given by `value`; None where it has no
    /// finite real value.
    pub fn value(&self, value: impl Fn(&str) -> f64) -> Option<f64> {
        let values: Vec<f64> = self.names.iter().map(|n| value(n)).collect();
        let env = Env {
            t: 0.0,
            constants: &values,
            pm: 1.0,
        };
        let z = eval(&self.expr, &env).ok()?;
        (z.re.is_finite() && z.im.abs() <= 1e-9 * z.re.abs().max(1e-300)).then_some(z.re)
    }

    /// Whether it names no quantity (a number alone).
    pub fn is_number(&self) -> bool {
        self.names.is_empty()
    }
}

/// A relation between two sides of a comparison.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rel {
    Less,
    LessEq,
    Greater,
    GreaterEq,
    Equal,
    NotEqual,
}

impl Rel {
    pub fn symbol(self) -> &'static str {
        match self {
            Rel::Less => "<",
            Rel::LessEq => "≤",
            Rel::Greater => ">",
            Rel::GreaterEq => "≥",
            Rel::Equal => "=",
            Rel::NotEqual => "≠",
        }
    }

    /// Whether `a rel b` holds, equality within `tol` of the larger size.
    pub fn holds(self, a: f64, b: f64, tol: f64) -> bool {
        let near = (a - b).abs() <= tol * a.abs().max(b.abs());
        match self {
            Rel::Less => a < b && !near,
            Rel::LessEq => a < b || near,
            Rel::Greater => a > b && !near,
            Rel::GreaterEq => a > b || near,
            Rel::Equal => near,
            Rel::NotEqual => !near,
        }
    }

    /// The relation of a chain `a r1 b r2 c` between its ends, if the links agree in
    /// direction (`=` joins either).
    pub fn chain(rels: &[Rel]) -> Option<Rel> {
        let mut out = Rel::Equal;
        for &r in rels {
            out = match (out, r) {
                (Rel::NotEqual, _) | (_, Rel::NotEqual) => return None,
                (o, Rel::Equal) => o,
                (Rel::Equal, r) => r,
                (Rel::Less | Rel::LessEq, Rel::Less) | (Rel::Less, Rel::LessEq) => Rel::Less,
                (Rel::LessEq, Rel::LessEq) => Rel::LessEq,
                (Rel::Greater | Rel::GreaterEq, Rel::Greater) | (Rel::Greater, Rel::GreaterEq) => {
                    Rel::Greater
                }
                (Rel::GreaterEq, Rel::GreaterEq) => Rel::GreaterEq,
                _ => return None,
            };
        }
        Some(out)
    }
}

/// A fact about the wing stated in words.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fact {
    /// Complex (conjugate) roots.
    ComplexRoots,
    /// Purely imaginary roots, ±iω0.
    ImaginaryRoots,
    /// Real roots (equal or not).
    RealRoots,
    DistinctRealRoots,
    RepeatedRoot,
    Oscillates,
    DoesNotOscillate,
    NoDamping,
    /// The free motion dies away.
    Decays,
    /// A(ω) has no peak at any ω > 0.
    NoPeak,
    HasPeak,
}

impl Fact {
    pub fn words(self) -> &'static str {
        match self {
            Fact::ComplexRoots => "complex roots",
            Fact::ImaginaryRoots => "imaginary roots",
            Fact::RealRoots => "real roots",
            Fact::DistinctRealRoots => "two distinct real roots",
            Fact::RepeatedRoot => "a repeated root",
            Fact::Oscillates => "it oscillates",
            Fact::DoesNotOscillate => "it does not oscillate",
            Fact::NoDamping => "no damping",
            Fact::Decays => "the free motion dies away",
            Fact::NoPeak => "A(ω) has no peak",
            Fact::HasPeak => "A(ω) has a peak",
        }
    }
}

/// One claim of a reason.
#[derive(Debug, Clone, PartialEq)]
pub enum Claim {
    /// `a r1 b r2 c …`: each side a quantity of the wing (b, m, k, p, ω0, ω, ζ, ω_d, ω_r,
    /// b_c = 2√(mk), Δ = b² − 4mk) or a number.
    Chain {
        sides: Vec<Side>,
        rels: Vec<Rel>,
        text: String,
    },
    Fact {
        fact: Fact,
        text: String,
    },
}

impl Claim {
    pub fn text(&self) -> &str {
        match self {
            Claim::Chain { text, .. } | Claim::Fact { text, .. } => text,
        }
    }
}

/// A reason as read: its claims, and any part that could not be read.
#[derive(Debug, Clone, PartialEq)]
pub struct Reason {
    pub text: String,
    pub claims: Vec<Claim>,
    pub unread: Vec<String>,
}

/// Words that join a verdict to its reason, or a reason to its verdict.
const BEFORE_REASON: &[&str] = &[
    " since ",
    " because ",
    " as ",
    " given ",
    " due to ",
    " with ",
    " for ",
    " where ",
    " — ",
    " – ",
    " - ",
    " so ",
];
const BEFORE_VERDICT: &[&str] = &[
    " so ",
    " therefore ",
    " hence ",
    " thus ",
    " ⇒ ",
    " => ",
    " -> ",
    " → ",
    ", ",
    ": ",
];

/// The verdict and its reason, where `text` is a case (or `none`) with a reason before
/// or after it. None when no part of it is a verdict.
pub(super) fn split_verdict(text: &str) -> Option<(Category, String)> {
    let padded = format!(" {} ", text.trim());
    let lower = padded.to_lowercase();
    // Verdict first: the earliest separator that leaves a verdict before it.
    let mut cuts: Vec<(usize, usize)> = BEFORE_REASON
        .iter()
        .filter_map(|s| lower.find(s).map(|i| (i, s.len())))
        .collect();
    for sep in [',', ';', ':', '(', '['] {
        if let Some(i) = lower.find(sep) {
            cuts.push((i, sep.len_utf8()));
        }
    }
    cuts.sort();
    for (at, len) in cuts {
        let (Some(head), Some(tail)) = (lower.get(..at), padded.get(at + len..)) else {
            continue;
        };
        if let WordMatch::One(c) = word(&verdict_words(head))
            && !tail.trim().is_empty()
        {
            return Some((c, tidy(tail)));
        }
    }
    // Verdict last: after the last joining word.
    let mut best: Option<(usize, usize)> = None;
    for s in BEFORE_VERDICT {
        if let Some(i) = lower.rfind(s)
            && best.is_none_or(|(b, _)| i > b)
        {
            best = Some((i, s.len()));
        }
    }
    let (at, len) = best?;
    let head = padded.get(..at)?;
    let tail = lower.get(at + len..)?;
    match word(&verdict_words(tail)) {
        WordMatch::One(c) if !head.trim().is_empty() => Some((c, tidy(head))),
        _ => None,
    }
}

/// The words of a verdict without "it is", "the wing is" and the like around them.
fn verdict_words(text: &str) -> String {
    let mut t = text
        .trim()
        .trim_end_matches(['.', '!', ')'])
        .trim()
        .to_string();
    for lead in [
        "it is ",
        "it's ",
        "the wing is ",
        "the system is ",
        "the motion is ",
        "the damping is ",
        "this is ",
        "so ",
        "therefore ",
        "hence ",
        "thus ",
    ] {
        if let Some(rest) = t.strip_prefix(lead) {
            t = rest.trim().to_string();
        }
    }
    t
}

/// A reason without its brackets, leading joining words and final full stop.
fn tidy(text: &str) -> String {
    let mut t = text.trim();
    loop {
        let before = t;
        t = t.trim_start_matches([',', ';', ':']).trim();
        t = t.trim_end_matches('.').trim();
        // A bracket around the whole, or one left open by the split: `(b² < 4mk)`.
        let opens = t.matches(['(', '[']).count();
        let closes = t.matches([')', ']']).count();
        if t.starts_with(['(', '[']) && opens > closes {
            t = t[1..].trim();
        } else if t.ends_with([')', ']']) && closes > opens {
            t = t[..t.len() - 1].trim();
        } else if t.starts_with(['(', '[']) && t.ends_with([')', ']']) && opens == 1 && closes == 1
        {
            t = t[1..t.len() - 1].trim();
        }
        for lead in [
            "since ", "because ", "as ", "so ", "given ", "due to ", "with ",
        ] {
            if t.get(..lead.len())
                .is_some_and(|h| h.eq_ignore_ascii_case(lead))
            {
                t = t.get(lead.len()..).unwrap_or_default().trim();
            }
        }
        if t == before {
            return t.to_string();
        }
    }
}

/// Relations written in words, as symbols.
const RELATION_WORDS: &[(&str, &str)] = &[
    (" is less than or equal to ", " ≤ "),
    (" is greater than or equal to ", " ≥ "),
    (" is less than ", " < "),
    (" is smaller than ", " < "),
    (" is greater than ", " > "),
    (" is bigger than ", " > "),
    (" is larger than ", " > "),
    (" is more than ", " > "),
    (" less than ", " < "),
    (" smaller than ", " < "),
    (" greater than ", " > "),
    (" bigger than ", " > "),
    (" larger than ", " > "),
    (" more than ", " > "),
    (" exceeds ", " > "),
    (" is equal to ", " = "),
    (" equal to ", " = "),
    (" equals ", " = "),
    (" is not equal to ", " ≠ "),
    (" is negative", " < 0"),
    (" is positive", " > 0"),
    (" is zero", " = 0"),
    (" is 0", " = 0"),
    (" negative", " < 0"),
    (" positive", " > 0"),
    (" is ", " = "),
];

/// Reads a reason. Never panics; what cannot be read is kept in `unread`.
pub fn read_reason(text: &str) -> Reason {
    let mut claims = Vec::new();
    let mut unread = Vec::new();
    for clause in clauses(text) {
        match claim(&clause) {
            Some(c) => claims.push(c),
            None => unread.push(clause),
        }
    }
    Reason {
        text: text.trim().to_string(),
        claims,
        unread,
    }
}

/// The clauses of a reason: split at `,`, `;` and `and` outside brackets.
fn clauses(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut cur = String::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            _ => {}
        }
        let rest: String = chars[i..].iter().take(5).collect::<String>().to_lowercase();
        if depth == 0 && (c == ',' || c == ';') {
            out.push(std::mem::take(&mut cur));
        } else if depth == 0 && rest == " and " {
            out.push(std::mem::take(&mut cur));
            i += 4;
        } else {
            cur.push(c);
        }
        i += 1;
    }
    out.push(cur);
    out.into_iter()
        .map(|c| tidy(&c))
        .filter(|c| !c.is_empty())
        .collect()
}

/// One clause as a claim: a chain of comparisons, else a fact in words.
fn claim(clause: &str) -> Option<Claim> {
    let mut t = format!(" {} ", clause.to_lowercase());
    for w in ["the ", "here ", "we have ", "that ", "which "] {
        t = t.replace(&format!(" {w}"), " ");
    }
    for (w, s) in RELATION_WORDS {
        t = t.replace(w, s);
    }
    let t = t
        .replace("<=", "≤")
        .replace(">=", "≥")
        .replace("!=", "≠")
        .replace("=<", "≤")
        .replace("=>", "≥")
        .replace("<<", "<")
        .replace(">>", ">")
        .replace("==", "=")
        .replace('≈', "=")
        .replace('≪', "<")
        .replace('≫', ">");
    let (sides, rels) = split_relations(&t);
    if !rels.is_empty() {
        let sides: Option<Vec<Side>> = sides.iter().map(|s| read_side(s).ok()).collect();
        if let Some(sides) = sides {
            return Some(Claim::Chain {
                sides,
                rels,
                text: clause.to_string(),
            });
        }
    }
    fact(&clause.to_lowercase()).map(|fact| Claim::Fact {
        fact,
        text: clause.to_string(),
    })
}

/// Splits `a < b = c` into its sides and relations.
fn split_relations(t: &str) -> (Vec<String>, Vec<Rel>) {
    let mut sides = vec![String::new()];
    let mut rels = Vec::new();
    for c in t.chars() {
        let rel = match c {
            '<' => Some(Rel::Less),
            '>' => Some(Rel::Greater),
            '≤' => Some(Rel::LessEq),
            '≥' => Some(Rel::GreaterEq),
            '=' => Some(Rel::Equal),
            '≠' => Some(Rel::NotEqual),
            _ => None,
        };
        match rel {
            Some(r) => {
                rels.push(r);
                sides.push(String::new());
            }
            None => {
                if let Some(s) = sides.last_mut() {
                    s.push(c);
                }
            }
        }
    }
    (sides, rels)
}

/// One side of a comparison: an expression in the wing's quantities.
fn read_side(text: &str) -> Result<Side, ParseError> {
    let text = text.trim();
    if text.is_empty() {
        return Err(ParseError::new("a side of the comparison is missing"));
    }
    let tokens = lex(
        text,
        Lexing {
            symbols: true,
            ..Lexing::default()
        },
    )?
    .tokens;
    let mut parser = Parser {
        tokens,
        pos: 0,
        depth: 0,
        function: true,
        split_signs: false,
        constants: Vec::new(),
        uses_t: false,
    };
    let expr = parser.whole()?;
    if parser.uses_t {
        return Err(ParseError::new(
            "a reason compares quantities, not functions of t",
        ));
    }
    let side = Side {
        expr,
        text: text.to_string(),
        names: parser.constants,
    };
    // Every quantity set to 1 must give a number: 4mk, sqrt(k/m).
    let ones = vec![1.0; side.names.len()];
    let env = Env {
        t: 0.0,
        constants: &ones,
        pm: 1.0,
    };
    eval(&side.expr, &env)?;
    Ok(side)
}

/// A fact in words, negative forms first (`does not oscillate` before `oscillate`).
fn fact(t: &str) -> Option<Fact> {
    let s: String = t
        .chars()
        .filter(|c| !c.is_whitespace() && !matches!(c, '-' | '_' | '\'' | '’'))
        .collect();
    let has = |words: &[&str]| words.iter().any(|w| s.contains(w));
    Some(
        if has(&[
            "notosc",
            "noosc",
            "nonosc",
            "withoutosc",
            "wontosc",
            "cannotosc",
            "cantosc",
            "neverosc",
        ]) {
            Fact::DoesNotOscillate
        } else if has(&[
            "nopeak",
            "noresonan",
            "nomaximum",
            "onlyfalls",
            "onlydecreases",
        ]) {
            Fact::NoPeak
        } else if has(&[
            "nodamp",
            "undamped",
            "zerodamp",
            "nodamper",
            "simpleharmonic",
            "shm",
        ]) {
            Fact::NoDamping
        } else if has(&["purelyimaginary"]) {
            Fact::ImaginaryRoots
        } else if has(&["complex", "conjugate", "nonreal", "imaginary"]) {
            Fact::ComplexRoots
        } else if has(&[
            "repeated",
            "equalroot",
            "doubleroot",
            "realandequal",
            "equalreal",
            "coincid",
            "oneroot",
            "singleroot",
            "sameroot",
            "rootsareequal",
            "rootequal",
        ]) {
            Fact::RepeatedRoot
        } else if has(&["distinct", "tworeal", "differentreal", "unequal"]) {
            Fact::DistinctRealRoots
        } else if has(&["real"]) && has(&["root", "solution"]) {
            Fact::RealRoots
        } else if has(&["osc"]) {
            Fact::Oscillates
        } else if has(&["peak", "resonan"]) {
            Fact::HasPeak
        } else if has(&["decay", "diesaway", "diesout", "diesdown"]) {
            Fact::Decays
        } else {
            return None;
        },
    )
}

/// Whether `text` reads as a verdict with a reason, for the reader: the verdict, and
/// the reason read.
pub(super) fn verdict_with_reason(text: &str) -> Option<(Category, Reason)> {
    let (c, reason) = split_verdict(text)?;
    Some((c, read_reason(&reason)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts_are_split_from_their_reasons() {
        for (text, want, reason) in [
            (
                "underdamped, since b^2 < 4mk",
                Category::Underdamped,
                "b^2 < 4mk",
            ),
            (
                "underdamped since b² < 4mk",
                Category::Underdamped,
                "b² < 4mk",
            ),
            (
                "none (it does not oscillate)",
                Category::None,
                "it does not oscillate",
            ),
            (
                "Overdamped because the roots are real and distinct.",
                Category::Overdamped,
                "the roots are real and distinct",
            ),
            (
                "b^2 > 4mk so it is overdamped",
                Category::Overdamped,
                "b^2 > 4mk",
            ),
            (
                "since ζ = 1, critically damped",
                Category::CriticallyDamped,
                "ζ = 1",
            ),
            ("undamped: b = 0", Category::Undamped, "b = 0"),
        ] {
            let (c, r) = split_verdict(text).unwrap_or_else(|| panic!("{text}"));
            assert_eq!((c, r.as_str()), (want, reason), "{text}");
        }
        assert!(split_verdict("underdamped").is_none());
        assert!(split_verdict("banana, since b < 2").is_none());
    }

    #[test]
    fn claims_are_read_as_comparisons_or_facts() {
        let r = read_reason("b^2 = 3240000 < 4mk = 29160000");
        assert!(r.unread.is_empty(), "{r:?}");
        let Claim::Chain { sides, rels, .. } = &r.claims[0] else {
            panic!("{r:?}")
        };
        assert_eq!(rels, &[Rel::Equal, Rel::Less, Rel::Equal]);
        assert_eq!(sides[2].names, ["m", "k"]);
        let r = read_reason("the discriminant is negative and it oscillates");
        assert_eq!(r.claims.len(), 2, "{r:?}");
        let r = read_reason("zeta < 1/sqrt(2)");
        assert_eq!(r.claims.len(), 1, "{r:?}");
        let r = read_reason("p is less than ω0");
        assert!(matches!(&r.claims[0], Claim::Chain { rels, .. } if rels == &[Rel::Less]));
        assert!(matches!(
            read_reason("it does not oscillate").claims[0],
            Claim::Fact {
                fact: Fact::DoesNotOscillate,
                ..
            }
        ));
        assert_eq!(read_reason("bananas are yellow").claims.len(), 0);
    }

    #[test]
    fn a_chain_joins_links_of_one_direction() {
        use Rel::*;
        assert_eq!(Rel::chain(&[Equal, Less, Equal]), Some(Less));
        assert_eq!(Rel::chain(&[LessEq, Less]), Some(Less));
        assert_eq!(Rel::chain(&[Less, Greater]), None);
        assert_eq!(Rel::chain(&[Equal]), Some(Equal));
    }
}
