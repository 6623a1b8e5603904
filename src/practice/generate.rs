//! Question generators: random but sensible wings with numbers a student can work by
//! hand, every damping regime represented, and every answer read off the [`Analysis`].

use super::answer::{Answer, Category};
use super::question::{Drive, Question, TOLERANCE, Topic, Trap};
use super::rng::Rng;
use crate::describe;
use crate::format::{self, num};
use crate::model::{Analysis, Complementary, DampingCase, Params, Resonance};

/// The kind of wing a question is set on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// b = 0.
    Undamped,
    /// Underdamped with a resonant peak: 2p² < ω0².
    Peak,
    /// Underdamped without a peak: ω0²/2 < p² < ω0².
    Flat,
    /// p = ω0.
    Critical,
    /// p > ω0.
    Over,
}

impl Regime {
    pub const ALL: [Regime; 5] = [
        Regime::Undamped,
        Regime::Peak,
        Regime::Flat,
        Regime::Critical,
        Regime::Over,
    ];
}

const MASSES: [f64; 5] = [1.0, 2.0, 4.0, 5.0, 10.0];
const MASS_SCALES: [f64; 5] = [1.0, 1.0, 1.0, 10.0, 100.0];
const OMEGA0S: [f64; 8] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0];
/// ω0² for the wings whose ω0 is a square root: √2, √3, …
const SURD_SQUARES: [f64; 8] = [2.0, 3.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0];
const PS: [f64; 20] = [
    0.1, 0.2, 0.25, 0.4, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0,
    15.0, 20.0,
];
const FORCES_PER_MASS: [f64; 8] = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0];
const OMEGAS: [f64; 13] = [
    0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0,
];
const X0S: [f64; 10] = [0.0, 0.0, 0.0, 0.0, 0.1, 0.2, 0.5, 1.0, -0.1, -0.5];
const V0S: [f64; 8] = [0.0, 0.0, 0.0, 0.5, 1.0, -1.0, 2.0, -2.0];

/// Whether p (s⁻¹) on a wing with ω0² = `w0sq` falls in `regime`, with margins so that
/// no question sits on a boundary a student's rounding could cross.
fn p_fits(regime: Regime, p: f64, w0sq: f64) -> bool {
    let p2 = p * p;
    match regime {
        Regime::Undamped => p == 0.0,
        Regime::Peak => p2 <= 0.45 * w0sq && p2 >= 0.0025 * w0sq,
        Regime::Flat => p2 >= 0.55 * w0sq && p2 <= 0.9 * w0sq,
        Regime::Critical => p2 == w0sq,
        Regime::Over => p2 >= 1.2 * w0sq && p2 <= 16.0 * w0sq,
    }
}

/// A wing in `regime` with round numbers: m from {1, 2, 4, 5, 10}·{1, 10, 100} kg, ω0 a
/// whole number (or, sometimes, the square root of one), p a short decimal, F0/m a whole
/// number, ω a round drive frequency. With `bounded`, ω ≠ ω0 on an undamped wing (so the
/// steady response exists).
pub fn wing(rng: &mut Rng, regime: Regime, bounded: bool) -> Params {
    for _ in 0..100 {
        let m = pick(rng, &MASSES) * pick(rng, &MASS_SCALES);
        let surd = regime != Regime::Critical && rng.chance(3, 10);
        let (w0sq, w0) = if surd {
            let n = pick(rng, &SURD_SQUARES);
            (n, n.sqrt())
        } else {
            let w = pick(rng, &OMEGA0S);
            (w * w, w)
        };
        let p = match regime {
            Regime::Undamped => 0.0,
            Regime::Critical => w0,
            _ => {
                let fits: Vec<f64> = PS
                    .iter()
                    .copied()
                    .filter(|&p| p_fits(regime, p, w0sq))
                    .collect();
                match rng.pick(&fits) {
                    Some(p) => p,
                    None => continue,
                }
            }
        };
        let near: Vec<f64> = OMEGAS
            .iter()
            .copied()
            .filter(|&w| w >= 0.25 * w0 && w <= 3.0 * w0)
            .filter(|&w| !(bounded && p == 0.0 && w * w == w0sq))
            .collect();
        let at_omega0 = !(surd || (bounded && p == 0.0)) && rng.chance(1, 5);
        let omega = if at_omega0 {
            w0
        } else {
            match rng.pick(&near) {
                Some(w) => w,
                None => continue,
            }
        };
        let force = m * pick(rng, &FORCES_PER_MASS);
        let x0 = pick(rng, &X0S);
        let v0 = pick(rng, &V0S);
        if let Ok(params) = Params::new(m, m * w0sq, 2.0 * m * p, force, omega, x0, v0) {
            return params;
        }
    }
    // Unreachable with the tables above; Airplane W is a sensible wing in any case.
    Params::airplane_w()
}

fn pick(rng: &mut Rng, items: &[f64]) -> f64 {
    rng.pick(items).unwrap_or(1.0)
}

/// The regimes a topic's questions are drawn from, each listed once per share.
fn regimes(topic: Topic) -> &'static [Regime] {
    use Regime::*;
    match topic {
        // Each of the four cases a quarter of the time.
        Topic::DampingCase => &[
            Undamped, Peak, Flat, Critical, Over, Undamped, Critical, Over,
        ],
        // A peak half of the time; undamped is left out (pure resonance has no finite peak).
        Topic::ResonantFrequency => &[Peak, Peak, Peak, Flat, Critical, Over],
        Topic::QualityFactor => &[Peak, Peak, Flat, Critical, Over],
        // Something has to die away for a steady state to be reached.
        Topic::SteadyState => &[Peak, Flat, Critical, Over],
        Topic::Phase | Topic::Amplitude => &[Peak, Peak, Flat, Critical, Over, Undamped],
        _ => &Regime::ALL,
    }
}

/// The topic of the `index`-th question of a seed's sequence: every run of ten questions
/// covers all ten topics, in an order shuffled by the seed.
pub fn topic_at(seed: u64, index: u64) -> Topic {
    let mut order = Topic::ALL;
    let block = index / order.len() as u64;
    Rng::for_item(seed, block | (1 << 63)).shuffle(&mut order);
    order[(index % order.len() as u64) as usize]
}

/// The `index`-th question of the sequence for `seed`.
pub fn question_at(seed: u64, index: u64) -> Question {
    question_on(topic_at(seed, index), &mut Rng::for_item(seed, index))
}

/// The first `count` questions for `seed`.
pub fn questions(seed: u64, count: usize) -> Vec<Question> {
    (0..count as u64).map(|i| question_at(seed, i)).collect()
}

/// A fresh question on `topic`.
pub fn question_on(topic: Topic, rng: &mut Rng) -> Question {
    let regime = rng.pick(regimes(topic)).unwrap_or(Regime::Peak);
    let bounded = !matches!(
        topic,
        Topic::NaturalFrequency
            | Topic::DampingCase
            | Topic::Roots
            | Topic::DampedFrequency
            | Topic::QualityFactor
            | Topic::ResonantFrequency
    );
    let params = wing(rng, regime, bounded);
    build(topic, &params)
}

/// The question on `topic` for one wing. Public so a lesson can ask about its own setup.
pub fn build(topic: Topic, params: &Params) -> Question {
    let a = Analysis::new(params);
    let s = Sheet::new(&a);
    let (prompt, answer, hints, solution, traps) = match topic {
        Topic::NaturalFrequency => natural_frequency(&s),
        Topic::DampingCase => damping_case(&s),
        Topic::Roots => roots(&s),
        Topic::DampedFrequency => damped_frequency(&s),
        Topic::ResonantFrequency => resonant_frequency(&s),
        Topic::Amplitude => amplitude(&s),
        Topic::Phase => phase(&s),
        Topic::Constants => constants(&s),
        Topic::QualityFactor => quality_factor(&s),
        Topic::SteadyState => steady_state(&s),
    };
    Question {
        topic,
        prompt,
        params: *params,
        drive: Drive::Cos,
        answer,
        tolerance: TOLERANCE,
        hints,
        solution,
        traps,
    }
}

type Parts = (String, Answer, Vec<String>, String, Vec<Trap>);

/// The numbers of one wing, written once for all prompts and hints.
struct Sheet<'a> {
    a: &'a Analysis,
    m: String,
    k: String,
    b: String,
    f0: String,
    w: String,
    x0: String,
    v0: String,
    p: String,
    p2: String,
    w0: String,
    w0sq: String,
    fpm: String,
    /// p² − ω0²
    disc: f64,
    equation: String,
}

fn exact(x: f64) -> String {
    format::sig(x, 6)
}

impl<'a> Sheet<'a> {
    fn new(a: &'a Analysis) -> Sheet<'a> {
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

    fn wing(&self) -> String {
        format!(
            "A wing section of mass m = {} kg on a spring of stiffness k = {} N/m with damping b = {} kg/s",
            self.m, self.k, self.b
        )
    }

    fn p_step(&self) -> String {
        format!(
            "p = b/(2m) = {}/(2·{}) = {} s⁻¹ and ω0² = k/m = {}/{} = {} s⁻².",
            self.b, self.m, self.p, self.k, self.m, self.w0sq
        )
    }

    /// Re and Im of p(iω), and |p(iω)|.
    fn p_of_i_omega(&self) -> (f64, f64, f64) {
        let z =
            crate::model::response::p_of_i_omega(self.a.p, self.a.omega0_sq, self.a.params.omega);
        (z.re, z.im, z.norm())
    }
}

/// `a − b` written without a double sign: `0 − 0.3448`, `0 + 0.3448`.
fn minus(a: &str, b: f64) -> String {
    if b < 0.0 {
        format!("{a} + {}", num(-b))
    } else {
        format!("{a} − {}", num(b))
    }
}

fn numbers(v: &[f64]) -> Answer {
    Answer::Numbers(v.to_vec())
}

fn trap(v: &[f64], why: impl Into<String>) -> Trap {
    Trap {
        answer: numbers(v),
        explanation: why.into(),
        misconception: None,
    }
}

fn natural_frequency(s: &Sheet) -> Parts {
    let a = s.a;
    let prompt = format!(
        "{}: {}.\nFind its natural (undamped) angular frequency ω0, in s⁻¹.",
        s.wing(),
        s.equation
    );
    let hints = vec![
        "ω0 = √(k/m): the stiffness over the mass, under a square root; the damping plays no part."
            .to_string(),
        format!("k/m = {}/{} = {} s⁻².", s.k, s.m, s.w0sq),
    ];
    let solution = format!(
        "ω0 = √(k/m) = √({}/{}) = √{} = {} s⁻¹.",
        s.k, s.m, s.w0sq, s.w0
    );
    let mut traps = vec![trap(
        &[a.omega0_sq],
        "That is ω0² = k/m: take its square root.",
    )];
    if let Some(wd) = a.damped_frequency.filter(|_| a.p > 0.0) {
        traps.push(trap(
            &[wd],
            "That is the damped frequency ω_d = √(ω0² − p²); ω0 leaves the damping out.",
        ));
    }
    (prompt, numbers(&[a.omega0]), hints, solution, traps)
}

fn case_sentence(s: &Sheet) -> String {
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

fn damping_case(s: &Sheet) -> Parts {
    let a = s.a;
    let prompt = format!(
        "{}: {}.\nIs its free motion undamped, underdamped, critically damped or overdamped?",
        s.wing(),
        s.equation
    );
    let hints = vec![
        format!(
            "Divide by m: {}, so 2p = b/m and ω0² = k/m.",
            describe::normalized_equation(a)
        ),
        s.p_step(),
        "The roots −p ± √(p² − ω0²) are complex when p² < ω0² (underdamped), equal when p² = ω0² (critical), real when p² > ω0² (overdamped); with b = 0 the wing is undamped.".to_string(),
    ];
    let solution = format!("{}\n{}", s.p_step(), case_sentence(s));
    (
        prompt,
        Answer::Category(Category::from_case(a.case())),
        hints,
        solution,
        Vec::new(),
    )
}

fn roots(s: &Sheet) -> Parts {
    let a = s.a;
    let [r1, r2] = a.roots.shown;
    let prompt = format!(
        "{}: {}.\nFind both roots of its characteristic equation.",
        s.wing(),
        s.equation
    );
    let sqrt_disc = if s.disc < 0.0 {
        format!("{}i", num((-s.disc).sqrt()))
    } else {
        num(s.disc.sqrt())
    };
    let hints = vec![
        format!(
            "Try x = e^(rt) in the unforced equation and divide by m·e^(rt): {}.",
            describe::characteristic_equation(a)
        ),
        format!(
            "By the quadratic formula r = −p ± √(p² − ω0²), with p = {} s⁻¹ and ω0² = {} s⁻².",
            s.p, s.w0sq
        ),
        format!(
            "p² − ω0² = {} − {} = {}, so √(p² − ω0²) = {}.",
            s.p2,
            s.w0sq,
            num(s.disc),
            sqrt_disc
        ),
    ];
    let solution = format!(
        "{}\nr = −p ± √(p² − ω0²) = −{} ± √({}) = −{} ± {}\nr1 = {}, r2 = {}.",
        describe::characteristic_equation(a),
        s.p,
        num(s.disc),
        s.p,
        sqrt_disc,
        format::complex(r1, 4),
        format::complex(r2, 4)
    );
    // The sign slip: +p ± √(p² − ω0²).
    let traps = vec![trap(
        &[-r1.re, r1.im, -r2.re, r2.im],
        "Check the sign: the roots of r² + 2pr + ω0² are −p ± √(p² − ω0²), and with p > 0 their real parts are negative.",
    )];
    (
        prompt,
        numbers(&[r1.re, r1.im, r2.re, r2.im]),
        hints,
        solution,
        traps,
    )
}

fn damped_frequency(s: &Sheet) -> Parts {
    let a = s.a;
    let prompt = format!(
        "{}: {}.\nFind the damped frequency ω_d of its free (transient) motion in s⁻¹, or type none if the free motion does not oscillate.",
        s.wing(),
        s.equation
    );
    let hints = vec![
        "The free motion oscillates only when the roots −p ± √(p² − ω0²) are complex; then they are −p ± iω_d with ω_d = √(ω0² − p²).".to_string(),
        s.p_step(),
        format!("ω0² − p² = {} − {} = {}.", s.w0sq, s.p2, num(-s.disc)),
    ];
    let (answer, solution) = match a.damped_frequency {
        Some(wd) if a.p == 0.0 => (
            numbers(&[wd]),
            format!(
                "b = 0, so p = 0 and the free motion is c1 cos(ω0 t) + c2 sin(ω0 t): ω_d = ω0 = {} s⁻¹.",
                num(wd)
            ),
        ),
        Some(wd) => (
            numbers(&[wd]),
            format!(
                "{}\nω_d = √(ω0² − p²) = √({} − {}) = √{} = {} s⁻¹.",
                s.p_step(),
                s.w0sq,
                s.p2,
                num(-s.disc),
                num(wd)
            ),
        ),
        None => (
            Answer::Category(Category::None),
            format!(
                "{}\nω0² − p² = {} ≤ 0: the roots are real, so the free motion does not oscillate and there is no damped frequency (none).",
                s.p_step(),
                num(-s.disc)
            ),
        ),
    };
    let mut traps = Vec::new();
    if a.p > 0.0 {
        traps.push(trap(
            &[a.omega0],
            "That is ω0, the natural frequency; the damping slows the free oscillation to ω_d = √(ω0² − p²).",
        ));
    }
    if let Some(wr) = a.resonance.omega_r() {
        traps.push(trap(
            &[wr],
            "That is ω_r = √(ω0² − 2p²), where the driven amplitude peaks; ω_d = √(ω0² − p²) is the free oscillation's.",
        ));
    }
    (prompt, answer, hints, solution, traps)
}

fn resonant_frequency(s: &Sheet) -> Parts {
    let a = s.a;
    let wr_sq = (-2.0 * a.p).mul_add(a.p, a.omega0_sq);
    let prompt = format!(
        "{}, driven by a force of amplitude F0 = {} N.\nAt what drive frequency ω_r (s⁻¹) is the steady-state amplitude largest? Type none if A(ω) has no peak at any ω > 0.",
        s.wing(),
        s.f0
    );
    let hints = vec![
        "A(ω) = (F0/m)/|p(iω)| is largest where |p(iω)|² = (ω0² − ω²)² + 4p²ω² is smallest: differentiate with respect to ω² and set the result to zero.".to_string(),
        format!(
            "That gives ω_r² = ω0² − 2p², a peak only when it is positive. Here {}",
            s.p_step()
        ),
        format!("ω0² − 2p² = {} − 2·{} = {}.", s.w0sq, s.p2, num(wr_sq)),
    ];
    let (answer, solution) = match a.resonance {
        Resonance::Peak {
            omega_r,
            peak_amplitude,
        } => (
            numbers(&[omega_r]),
            format!(
                "{}\nω_r = √(ω0² − 2p²) = √({} − 2·{}) = √{} = {} s⁻¹, where A = {} m.",
                s.p_step(),
                s.w0sq,
                s.p2,
                num(wr_sq),
                num(omega_r),
                num(peak_amplitude)
            ),
        ),
        Resonance::None(reason) => (
            Answer::Category(Category::None),
            format!(
                "{}\nω0² − 2p² = {} ≤ 0: {}; so there is no resonant frequency (none).",
                s.p_step(),
                num(wr_sq),
                reason.reason()
            ),
        ),
    };
    let mut traps = vec![trap(
        &[a.omega0],
        "That is ω0; with damping the amplitude peaks lower, at ω_r = √(ω0² − 2p²).",
    )];
    if let Some(wd) = a.damped_frequency {
        traps.push(trap(
            &[wd],
            "That is the damped frequency ω_d = √(ω0² − p²) of the free motion; the driven peak is at √(ω0² − 2p²).",
        ));
    }
    (prompt, answer, hints, solution, traps)
}

fn amplitude(s: &Sheet) -> Parts {
    let a = s.a;
    let (re, im, abs) = s.p_of_i_omega();
    let amp = a.amplitude().unwrap_or(f64::NAN);
    let prompt = format!(
        "{}: {}.\nFind the amplitude A of its steady-state response at ω = {} s⁻¹, in m.",
        s.wing(),
        s.equation,
        s.w
    );
    let hints = vec![
        "A = (F0/m)/|p(iω)| with p(iω) = (ω0² − ω²) + i·2pω.".to_string(),
        format!(
            "F0/m = {} m/s², ω0² − ω² = {} − {}² = {} and 2pω = 2·{}·{} = {}.",
            s.fpm,
            s.w0sq,
            s.w,
            num(re),
            s.p,
            s.w,
            num(im)
        ),
        format!(
            "|p(iω)| = √(({})² + ({})²) = {}.",
            num(re),
            num(im),
            num(abs)
        ),
    ];
    let solution = format!(
        "{}\np(iω) = {} + {}i, |p(iω)| = {}\nA = (F0/m)/|p(iω)| = {}/{} = {} m.",
        s.p_step(),
        num(re),
        num(im),
        num(abs),
        s.fpm,
        num(abs),
        num(amp)
    );
    let traps = vec![trap(
        &[a.params.force / abs],
        "That is F0/|p(iω)|: divide the equation by m first, so the drive is F0/m.",
    )];
    (prompt, numbers(&[amp]), hints, solution, traps)
}

fn phase(s: &Sheet) -> Parts {
    let a = s.a;
    let (re, im, _) = s.p_of_i_omega();
    let phi = a.phase().unwrap_or(f64::NAN);
    let prompt = format!(
        "{}: {}.\nBy what angle φ does its steady-state response lag the drive at ω = {} s⁻¹?",
        s.wing(),
        s.equation,
        s.w
    );
    let quadrant = if re > 0.0 {
        "Re p(iω) > 0, so φ is in the first quadrant: φ = arctan(Im/Re)."
    } else if re < 0.0 {
        "Re p(iω) < 0 (ω is above ω0), so φ is in the second quadrant: φ = π + arctan(Im/Re), not arctan alone."
    } else {
        "Re p(iω) = 0 (ω = ω0): p(iω) points straight up."
    };
    let hints = vec![
        "φ = arg p(iω), the angle of p(iω) = (ω0² − ω²) + i·2pω, and it lies between 0 and π."
            .to_string(),
        format!(
            "ω0² − ω² = {} − {}² = {} and 2pω = 2·{}·{} = {}.",
            s.w0sq,
            s.w,
            num(re),
            s.p,
            s.w,
            num(im)
        ),
        quadrant.to_string(),
    ];
    let solution = format!(
        "{}\np(iω) = {} + {}i\nφ = atan2({}, {}) = {} rad ({}).",
        s.p_step(),
        num(re),
        num(im),
        num(im),
        num(re),
        num(phi),
        format::degrees(phi)
    );
    let mut traps = Vec::new();
    if let Some(naive) = a.naive_arctan_phase().filter(|&x| x < 0.0) {
        traps.push(trap(
            &[naive],
            "That is arctan(2pω/(ω0² − ω²)), which goes negative once ω passes ω0: the lag is arg p(iω), in [0, π], so add π.",
        ));
    }
    traps.push(trap(
        &[phi.to_degrees()],
        "That is the right angle in degrees: write deg after it (angles without a unit are radians).",
    ));
    (prompt, numbers(&[phi]), hints, solution, traps)
}

fn constants(s: &Sheet) -> Parts {
    let a = s.a;
    let (xp0, vp0) = a.particular_start;
    let (y0, y1) = (a.params.x0 - xp0, a.params.v0 - vp0);
    let (basis, equations) = match a.complementary {
        Complementary::Underdamped { p, omega_d } => (
            format!("p = {} and ω_d = {}", num(p), num(omega_d)),
            "x_c(0) = c1 and x_c'(0) = −p·c1 + ω_d·c2.",
        ),
        Complementary::Critical { p } => (
            format!("p = {}", num(p)),
            "x_c(0) = c1 and x_c'(0) = c2 − p·c1.",
        ),
        Complementary::Overdamped { r1, r2 } => (
            format!("r1 = {} and r2 = {}", num(r1), num(r2)),
            "x_c(0) = c1 + c2 and x_c'(0) = r1·c1 + r2·c2.",
        ),
        Complementary::Undamped { omega0 } => (
            format!("ω0 = {}", num(omega0)),
            "x_c(0) = c1 and x_c'(0) = ω0·c2.",
        ),
        Complementary::FreeMass => (String::new(), "x_c(0) = c1 and x_c'(0) = c2."),
    };
    let prompt = format!(
        "{}: {}, starting from x(0) = {} m and x'(0) = {} m/s.\nIts particular solution is x_p = {}. Write the transient as x_c = {}, with {}. Find c1 and c2.",
        s.wing(),
        s.equation,
        s.x0,
        s.v0,
        describe::particular(a),
        describe::complementary_form(a),
        basis
    );
    let hints = vec![
        "X = x_p + x_c, so x_c(0) = x(0) − x_p(0) and x_c'(0) = x'(0) − x_p'(0).".to_string(),
        format!(
            "x_p(0) = {} and x_p'(0) = {}, so x_c(0) = {} and x_c'(0) = {}.",
            num(xp0),
            num(vp0),
            num(y0),
            num(y1)
        ),
        format!("In this basis {equations} Solve for c1 and c2."),
    ];
    let solution = format!(
        "x_c(0) = {} = {}, x_c'(0) = {} = {}\n{}\nc1 = {}, c2 = {}\nX(t) = {}",
        minus(&s.x0, xp0),
        num(y0),
        minus(&s.v0, vp0),
        num(y1),
        equations,
        num(a.c1),
        num(a.c2),
        describe::general_solution(a)
    );
    let (c0, c0v) = a.complementary.constants(a.params.x0, a.params.v0);
    let traps = vec![trap(
        &[c0, c0v],
        "Those constants fit x(0) and x'(0) with x_c alone: subtract x_p(0) and x_p'(0) first, since X = x_p + x_c.",
    )];
    (prompt, numbers(&[a.c1, a.c2]), hints, solution, traps)
}

fn quality_factor(s: &Sheet) -> Parts {
    let a = s.a;
    let q = a.quality_factor.unwrap_or(f64::NAN);
    let prompt = format!("{}.\nFind its quality factor Q.", s.wing());
    let hints = vec![
        "Q = ω0/(2p) = ω0/(b/m): large Q means a sharp, tall resonance.".to_string(),
        format!(
            "ω0 = √(k/m) = √{} = {} s⁻¹ and p = b/(2m) = {} s⁻¹.",
            s.w0sq, s.w0, s.p
        ),
    ];
    let solution = format!(
        "ω0 = {} s⁻¹, p = {} s⁻¹\nQ = ω0/(2p) = {}/(2·{}) = {}.",
        s.w0,
        s.p,
        s.w0,
        s.p,
        num(q)
    );
    let traps = vec![trap(
        &[a.omega0 / a.p],
        "That is ω0/p: Q = ω0/(2p), with 2p = b/m.",
    )];
    (prompt, numbers(&[q]), hints, solution, traps)
}

fn steady_state(s: &Sheet) -> Parts {
    let a = s.a;
    let amp = a.amplitude().unwrap_or(f64::NAN);
    let (_, _, abs) = s.p_of_i_omega();
    let omega = a.params.omega;
    let decay = match a.complementary {
        Complementary::Overdamped { r1, r2 } => {
            format!("e^({}t) or e^({}t)", num(r1), num(r2))
        }
        Complementary::Critical { .. } => format!("e^(−{}t) (times c1 + c2·t)", s.p),
        _ => format!("e^(−{}t)", s.p),
    };
    let prompt = format!(
        "{}: {}, starting from x(0) = {} m and x'(0) = {} m/s.\nLong after the start, which part of X(t) = x_p + x_c is left? Give the amplitude A (m) and angular frequency ω (s⁻¹) of the motion that remains, as A, ω.",
        s.wing(),
        s.equation,
        s.x0,
        s.v0
    );
    let hints = vec![
        format!("Every term of x_c carries a decaying factor, {decay}, so x_c dies away."),
        format!(
            "What remains is x_p = A cos(ωt − φ), at the drive frequency ω = {} s⁻¹, not at the free motion's frequency.",
            s.w
        ),
        format!("A = (F0/m)/|p(iω)| = {}/{}.", s.fpm, num(abs)),
    ];
    let settle = a
        .settling_time
        .map(|t| format!(" (its envelope is under 1% of A after {} s)", num(t)))
        .unwrap_or_default();
    let solution = format!(
        "x_c = {} dies away{}; x_p = {} is what remains.\nA = (F0/m)/|p(iω)| = {}/{} = {} m, at ω = {} s⁻¹.",
        describe::complementary(a),
        settle,
        describe::particular(a),
        s.fpm,
        num(abs),
        num(amp),
        s.w
    );
    let mut traps = Vec::new();
    if let Some(wd) = a.damped_frequency {
        traps.push(trap(
            &[amp, wd],
            "ω_d is the frequency of the transient x_c, which dies away; the motion that remains follows the drive, at ω.",
        ));
    }
    (prompt, numbers(&[amp, omega]), hints, solution, traps)
}
