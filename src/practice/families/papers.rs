//! The question types a real paper sets beyond the first ten topics: designing the damper,
//! periods and frequencies in Hz, the logarithmic decrement, settling, the peak, energy and
//! power, pure resonance, solutions typed as functions of t, sine and constant drives, and
//! reading the damping off a solution.

use super::sheet::{Parts, Sheet, ask, case_sentence, exact, form, named, numbers, trap};
use super::wing::{Regime, force_per_mass};
use crate::format::{self, num};
use crate::model::tolerance::difference;
use crate::model::{Analysis, Complementary, DampingCase, Params};
use crate::practice::answer::{Answer, Category, ExpressionAnswer, UnitKind};
use crate::practice::question::{Drive, Misconception, Topic, Trap};
use crate::practice::rng::Rng;
use std::f64::consts::PI;

/// How many forms (what is asked) each topic has; the phrasing is chosen separately.
pub(super) fn forms(topic: Topic) -> usize {
    match topic {
        Topic::CriticalDamping | Topic::LogDecrement | Topic::AveragePower => 3,
        Topic::PureResonance | Topic::SineDrive | Topic::ConstantDrive => 3,
        Topic::DesignDamping | Topic::FrequencyHz | Topic::SettlingTime => 2,
        Topic::EnergyPerCycle => 2,
        _ => 1,
    }
}

/// The kind of quantity asked, for the topics whose forms ask for different ones (the
/// unit a student may type depends on it); `None`: the topic's own
/// ([`Topic::units`]).
pub(super) fn units(topic: Topic, v: usize) -> Option<&'static [UnitKind]> {
    let f = form(v, forms(topic));
    Some(match (topic, f) {
        (Topic::CriticalDamping, 0) => &[UnitKind::Damping],
        (Topic::CriticalDamping, 1) => &[UnitKind::Mass],
        (Topic::CriticalDamping, _) => &[UnitKind::Stiffness],
        (Topic::LogDecrement, 2) => &[UnitKind::Damping],
        (Topic::AveragePower, 1) => &[UnitKind::AngularFrequency],
        (Topic::PureResonance, 0) => &[UnitKind::Velocity],
        (Topic::PureResonance, 2) => &[UnitKind::Time],
        _ => return None,
    })
}

/// The regimes each new topic's wings are drawn from.
pub(super) fn regimes(topic: Topic) -> &'static [Regime] {
    use Regime::*;
    match topic {
        Topic::CriticalDamping => &[Critical],
        Topic::DesignDamping
        | Topic::LogDecrement
        | Topic::PeakAmplitude
        | Topic::AveragePower
        | Topic::SettlingTime => &[Peak],
        Topic::Period | Topic::FrequencyHz => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Peak, Peak, Flat, Undamped,
        ],
        Topic::PureResonance => &[Undamped],
        Topic::EnergyPerCycle => &[Peak, Peak, Peak, Peak, Peak, Peak, Peak, Flat, Over],
        Topic::RegimeFromSolution => &[Peak, Peak, Flat, Critical, Over, Over, Undamped],
        Topic::ConstantDrive => &[Peak, Peak, Peak, Peak, Peak, Peak, Flat, Critical, Over],
        _ => &[
            Peak, Peak, Peak, Peak, Peak, Peak, Peak, Flat, Critical, Over, Undamped,
        ],
    }
}

/// The force's time dependence for a topic's questions.
pub(super) fn drive(topic: Topic, _v: usize) -> Drive {
    match topic {
        Topic::SineDrive => Drive::Sin,
        Topic::ConstantDrive => Drive::Constant,
        _ => Drive::Cos,
    }
}

/// Fractions of A (or of the first swing) a settling question asks about.
const FRACTIONS: [f64; 4] = [0.01, 0.02, 0.05, 0.1];
/// Ratios of successive peaks a log-decrement question gives.
const RATIOS: [f64; 9] = [0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85];
/// Amplitudes a pure-resonance question asks the time to reach, m.
const REACH: [f64; 5] = [0.05, 0.1, 0.2, 0.25, 0.5];

fn fraction(v: usize) -> f64 {
    FRACTIONS[(v / 27) % FRACTIONS.len()]
}

fn ratio(v: usize) -> f64 {
    RATIOS[(v / 27) % RATIOS.len()]
}

fn reach(v: usize) -> f64 {
    REACH[(v / 27) % REACH.len()]
}

/// The value rounded up to two significant figures, e.g. 0.0347 → 0.035.
fn round_up_2sf(x: f64) -> f64 {
    if x <= 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powf(x.log10().floor() - 1.0);
    // A value already on two figures (up to rounding) stays put.
    let up = (x / scale - 1e-9).ceil() * scale;
    // Print-and-read so the bound is exactly the decimal the prompt shows.
    format::sig(up, 2).parse().unwrap_or(up)
}

/// The smallest b for which the steady amplitude at ω stays at or under `bound`.
fn design_b_at(m: f64, k: f64, f0: f64, w: f64, bound: f64) -> Option<f64> {
    let need = (f0 / bound).powi(2) - (k - m * w * w).powi(2);
    (need > 0.0 && w > 0.0).then(|| need.sqrt() / w)
}

/// The smallest b for which the peak of A(ω) stays at or under `bound` (the peak exists
/// while ζ < 1/√2; there A_max = F0/(b·√(k/m − b²/4m²))).
fn design_b_peak(m: f64, k: f64, f0: f64, bound: f64) -> Option<f64> {
    let g = f0 / bound;
    (g < k).then(|| (2.0 * m * (k - (k * k - g * g).sqrt())).sqrt())
}

/// Sets up a wing for `topic` (a designed b, a drive at ω0, a constant force…), or None to
/// draw another wing. The old topics pass through unchanged.
pub(super) fn prepare(topic: Topic, v: usize, p: &Params, rng: &mut Rng) -> Option<Params> {
    let a = Analysis::new(p);
    let f = form(v, forms(topic));
    let (m, k) = (p.mass, p.stiffness);
    let with = |damping: f64, force: f64, omega: f64, x0: f64, v0: f64| {
        Params::new(m, k, damping, force, omega, x0, v0).ok()
    };
    match topic {
        Topic::DesignDamping => {
            let b = if f == 0 {
                let bound = round_up_2sf(a.amplitude()?);
                design_b_at(m, k, p.force, p.omega, bound)?
            } else {
                let gain = 1.0 / (2.0 * a.p * a.damped_frequency?);
                let fpm = force_per_mass(rng, gain)?;
                let bound = round_up_2sf(fpm * gain);
                let b = design_b_peak(m, k, m * fpm, bound)?;
                return with(b, m * fpm, p.omega, 0.0, 0.0)
                    .filter(|q| good_zeta(q) && q.damping > 0.3 * p.damping);
            };
            with(b, p.force, p.omega, 0.0, 0.0).filter(|q| good_zeta(q) && b > 0.5 * p.damping)
        }
        // Successive peaks that a student could measure: ζ up to 0.3.
        Topic::LogDecrement if f != 2 => a.zeta.filter(|&z| z <= 0.3).map(|_| *p),
        Topic::LogDecrement => {
            let delta = (1.0 / ratio(v)).ln();
            let zeta = delta / (4.0 * PI * PI + delta * delta).sqrt();
            with(2.0 * m * a.omega0 * zeta, p.force, p.omega, p.x0, p.v0)
        }
        Topic::PeakAmplitude => {
            let wr = a.resonance.omega_r()?;
            let gain = 1.0 / (2.0 * a.p * a.damped_frequency?);
            let fpm = force_per_mass(rng, gain)?;
            with(p.damping, m * fpm, wr, 0.0, 0.0)
        }
        Topic::AveragePower if f != 0 => {
            let gain = 1.0 / (2.0 * a.p * a.omega0);
            let fpm = force_per_mass(rng, gain)?;
            with(p.damping, m * fpm, p.omega, 0.0, 0.0)
        }
        Topic::SettlingTime => {
            let q = if f == 0 {
                with(p.damping, p.force, p.omega, 0.0, 0.0)?
            } else {
                *p
            };
            let qa = Analysis::new(&q);
            let r = qa.c1.hypot(qa.c2);
            // A transient that starts well above the stated fraction of A.
            (f == 0 || r > 2.0 * fraction(v) * qa.amplitude()?).then_some(q)
        }
        Topic::PureResonance => {
            let w0 = a.omega0;
            let rates: Vec<f64> = (1..=8)
                .map(|i| f64::from(i) * 0.005)
                .filter(|r| (0.002..=0.04).contains(r))
                .collect();
            let rate = rng.pick(&rates)?;
            let fpm = rate * 2.0 * w0;
            let t = reach(v) / rate;
            (f != 2 || (2.0..=200.0).contains(&t))
                .then(|| with(0.0, m * fpm, w0, p.x0, p.v0))
                .flatten()
        }
        Topic::ConstantDrive => {
            let fpm = force_per_mass(rng, 1.0 / a.omega0_sq)?;
            let (x0, v0) = if f == 1 { (p.x0, p.v0) } else { (0.0, 0.0) };
            let q = with(p.damping, m * fpm, 0.0, x0, v0)?;
            (f != 2 || Analysis::new(&q).case() == DampingCase::Underdamped).then_some(q)
        }
        Topic::SineDrive => Some(*p).filter(|q| !(q.damping == 0.0 && q.omega * q.omega == k / m)),
        Topic::RegimeFromSolution => Some(*p),
        _ => Some(*p),
    }
}

fn good_zeta(p: &Params) -> bool {
    let z = p.damping / (2.0 * (p.mass * p.stiffness).sqrt());
    (0.02..0.6).contains(&z)
}

/// The question on one of the new topics.
pub(super) fn parts(topic: Topic, s: &Sheet, v: usize) -> Parts {
    match topic {
        Topic::CriticalDamping => critical_damping(s, v),
        Topic::DesignDamping => design_damping(s, v),
        Topic::Period => period(s, v),
        Topic::FrequencyHz => frequency_hz(s, v),
        Topic::LogDecrement => log_decrement(s, v),
        Topic::SettlingTime => settling_time(s, v),
        Topic::PeakAmplitude => peak_amplitude(s, v),
        Topic::EnergyPerCycle => energy_per_cycle(s, v),
        Topic::AveragePower => average_power(s, v),
        Topic::PureResonance => pure_resonance(s, v),
        Topic::GeneralSolution => general_solution(s, v),
        Topic::ParticularSolution => particular_solution(s, v),
        Topic::IvpSolution => ivp_solution(s, v),
        Topic::SineDrive => sine_drive(s, v),
        Topic::ConstantDrive => constant_drive(s, v),
        _ => regime_from_solution(s, v),
    }
}

// ----- writing functions of t -----

/// Digits of the numbers in an expression answer.
const EXPR_DIGITS: usize = 5;

pub(super) fn n5(x: f64) -> String {
    format::sig(x, EXPR_DIGITS)
}

/// `2.6458t`, or `t` when the rate is 1.
pub(super) fn rate_t(r: f64) -> String {
    let s = n5(r);
    if s == "1" {
        "t".to_string()
    } else {
        format!("{s}t")
    }
}

/// `a·u + b·v` with the signs folded in; terms that print as 0 left out.
pub(super) fn combine(terms: &[(f64, String)]) -> String {
    let mut out = String::new();
    for (coef, basis) in terms {
        let mag = n5(coef.abs());
        if mag == "0" {
            continue;
        }
        let body = match (mag.as_str(), basis.as_str()) {
            (m, "") => m.to_string(),
            ("1", b) => b.to_string(),
            (m, b) => format!("{m} {b}"),
        };
        if out.is_empty() {
            if *coef < 0.0 {
                out.push('-');
            }
        } else {
            out.push_str(if *coef < 0.0 { " - " } else { " + " });
        }
        out.push_str(&body);
    }
    if out.is_empty() { "0".to_string() } else { out }
}

/// `u = v`, or `u` alone when the two forms print the same.
pub(super) fn also(u: &str, v: &str) -> String {
    if u == v {
        u.to_string()
    } else {
        format!("{u} = {v}")
    }
}

/// `u + v` for two expressions, folding a leading minus of `v`.
pub(super) fn plus(u: &str, v: &str) -> String {
    match (u, v) {
        ("0", _) => v.to_string(),
        (_, "0") => u.to_string(),
        _ => match v.strip_prefix('-') {
            Some(rest) => format!("{u} - {rest}"),
            None => format!("{u} + {v}"),
        },
    }
}

/// `R trig(ωt − φ)` with R ≥ 0 and φ ∈ [0, π]: `0.35355 cos(2.6458t - 1.2094)`,
/// `-0.1 cos(3t)` for φ = π.
pub(super) fn wave(amp: f64, trig: &str, omega: f64, phi: f64) -> String {
    if (phi - PI).abs() < 1e-12 {
        return combine(&[(-amp, format!("{trig}({})", rate_t(omega)))]);
    }
    if n5(phi) == "0" {
        return combine(&[(amp, format!("{trig}({})", rate_t(omega)))]);
    }
    combine(&[(amp, format!("{trig}({} - {})", rate_t(omega), n5(phi)))])
}

/// The two functions of x_c's basis, as text with `t`.
pub(super) fn basis_text(c: &Complementary) -> [String; 2] {
    match *c {
        Complementary::Underdamped { p, omega_d } => [
            format!("cos({})", rate_t(omega_d)),
            format!("sin({})", rate_t(omega_d)),
        ]
        .map(|b| format!("{} {b}", decay_text(p)).trim().to_string()),
        Complementary::Critical { p } => {
            [decay_text(p), format!("t {}", decay_text(p))].map(|s| s.trim().to_string())
        }
        Complementary::Overdamped { r1, r2 } => [decay_text(-r1), decay_text(-r2)],
        Complementary::Undamped { omega0 } => [
            format!("cos({})", rate_t(omega0)),
            format!("sin({})", rate_t(omega0)),
        ],
        Complementary::FreeMass => ["1".to_string(), "t".to_string()],
    }
}

pub(super) fn decay_text(rate: f64) -> String {
    if n5(rate) == "0" {
        String::new()
    } else {
        format!("e^(-{})", rate_t(rate))
    }
}

/// x_c with constants (numbers, or the letters A and B), written as a student would.
pub(super) fn transient_text(c: &Complementary, c1: Option<f64>, c2: Option<f64>) -> String {
    let inner = |u: &str, w: &str| -> String {
        match (c1, c2) {
            (Some(x), Some(y)) => combine(&[(x, u.to_string()), (y, w.to_string())]),
            _ => format!("A {u} + B {w}")
                .replace("A  +", "A +")
                .trim()
                .to_string(),
        }
    };
    let wrap = |factor: String, body: String| {
        if body == "0" || factor.is_empty() {
            body
        } else {
            format!("{factor}({body})")
        }
    };
    match *c {
        Complementary::Underdamped { p, omega_d } => wrap(
            decay_text(p),
            inner(
                &format!("cos({})", rate_t(omega_d)),
                &format!("sin({})", rate_t(omega_d)),
            ),
        ),
        Complementary::Critical { p } => {
            let body = match (c1, c2) {
                (Some(x), Some(y)) => combine(&[(x, String::new()), (y, "t".to_string())]),
                _ => "A + B t".to_string(),
            };
            wrap(decay_text(p), body)
        }
        Complementary::Overdamped { .. } | Complementary::Undamped { .. } => {
            let [u, w] = basis_text(c);
            inner(&u, &w)
        }
        Complementary::FreeMass => inner("", "t"),
    }
}

/// The basis functions of x_c at t.
pub(super) fn basis_at(c: &Complementary, t: f64) -> (f64, f64) {
    match *c {
        Complementary::Underdamped { p, omega_d } => {
            let e = (-p * t).exp();
            (e * (omega_d * t).cos(), e * (omega_d * t).sin())
        }
        Complementary::Critical { p } => {
            let e = (-p * t).exp();
            (e, t * e)
        }
        Complementary::Overdamped { r1, r2 } => ((r1 * t).exp(), (r2 * t).exp()),
        Complementary::Undamped { omega0 } => ((omega0 * t).cos(), (omega0 * t).sin()),
        Complementary::FreeMass => (1.0, t),
    }
}

/// 64 times over about two drive periods and the transient.
pub(super) fn sample_times(a: &Analysis, omega: f64) -> Vec<f64> {
    let free = a.damped_frequency.unwrap_or(0.0).max(a.omega0).max(1e-3);
    let mut span = 2.0 * 2.0 * PI / free;
    if omega > 0.0 {
        span = span.max(2.0 * 2.0 * PI / omega);
    }
    let rate = match a.complementary {
        Complementary::Overdamped { r1, .. } => -r1,
        _ => a.p,
    };
    if rate > 0.0 {
        span = span.max((3.0 / rate).min(4.0 * span));
    }
    (0..64).map(|i| span * f64::from(i) / 63.0).collect()
}

pub(super) fn expression(
    text: String,
    times: Vec<f64>,
    f: impl Fn(f64) -> f64,
    basis: Vec<Vec<f64>>,
) -> Answer {
    let values = times.iter().map(|&t| f(t)).collect();
    Answer::Expression(ExpressionAnswer {
        text,
        times,
        values,
        basis,
    })
}

/// A known wrong function of t, sampled at the answer's times.
pub(super) fn expression_trap(
    times: &[f64],
    text: String,
    f: impl Fn(f64) -> f64,
    misconception: Option<Misconception>,
    why: &str,
) -> Trap {
    Trap {
        answer: expression(text, times.to_vec(), f, Vec::new()),
        explanation: why.to_string(),
        misconception,
    }
}

/// The traps of a steady response x_p = A·trig(ωt − φ): F0 not divided by m, and a lead
/// for the lag (where it makes a visible difference).
pub(super) fn steady_traps(a: &Analysis, xp: &Steady, times: &[f64]) -> Vec<Trap> {
    let m = a.params.mass;
    let big = Steady {
        amp: xp.amp * m,
        ..*xp
    };
    let lead = Steady {
        phi: -xp.phi,
        ..*xp
    };
    let mut traps = vec![expression_trap(
        times,
        big.text(),
        move |t| big.at(t),
        Some(Misconception::ForgotMass),
        "That amplitude is F0/|p(iω)|: divide the equation by m first, so the drive is F0/m.",
    )];
    if xp.phi.sin() > 0.05 {
        traps.push(expression_trap(
            times,
            lead.text_lead(),
            move |t| lead.at(t),
            Some(Misconception::PhaseLead),
            "That leads the drive: the response lags it by φ = arg p(iω), between 0 and π, so the phase is ωt − φ.",
        ));
    }
    traps
}

/// The steady response to F0·trig(ωt): x_p = A·trig(ωt − φ) (trig = cos or sin), its text,
/// and (x_p(0), x_p'(0)).
#[derive(Debug, Clone, Copy)]
pub(super) struct Steady {
    pub(super) amp: f64,
    pub(super) phi: f64,
    pub(super) omega: f64,
    pub(super) sine: bool,
}

impl Steady {
    pub(super) fn of(a: &Analysis, sine: bool) -> Steady {
        let (amp, phi) = (a.amplitude().unwrap_or(f64::NAN), a.phase().unwrap_or(0.0));
        // A lag of exactly π (undamped, above ω0) is a sign: −A·trig(ωt).
        let (amp, phi) = if phi == PI { (-amp, 0.0) } else { (amp, phi) };
        Steady {
            amp,
            phi,
            omega: a.params.omega,
            sine,
        }
    }

    pub(super) fn at(&self, t: f64) -> f64 {
        let arg = self.omega * t - self.phi;
        self.amp * if self.sine { arg.sin() } else { arg.cos() }
    }

    pub(super) fn rate_at(&self, t: f64) -> f64 {
        let arg = self.omega * t - self.phi;
        self.amp * self.omega * if self.sine { arg.cos() } else { -arg.sin() }
    }

    /// The text of a response with a negative phase (a lead): `A cos(ωt + φ)`.
    pub(super) fn text_lead(&self) -> String {
        let trig = if self.sine { "sin" } else { "cos" };
        combine(&[(
            self.amp,
            format!("{trig}({} + {})", rate_t(self.omega), n5(-self.phi)),
        )])
    }

    pub(super) fn text(&self) -> String {
        if self.omega == 0.0 {
            return n5(self.amp * self.phi.cos());
        }
        wave(
            self.amp,
            if self.sine { "sin" } else { "cos" },
            self.omega,
            self.phi,
        )
    }
}

/// The whole motion for a cosine, sine or constant drive from (x0, v0): text and values.
pub(super) type Curve = Box<dyn Fn(f64) -> f64>;

pub(super) fn full_motion(a: &Analysis, sine: bool) -> (String, Curve, (f64, f64)) {
    let xp = Steady::of(a, sine);
    let y0 = difference(a.params.x0, xp.at(0.0));
    let y1 = difference(a.params.v0, xp.rate_at(0.0));
    let c = a.complementary;
    let (c1, c2) = c.constants(y0, y1);
    // Rounding noise in a constant that is exactly 0 would print as 1e-18.
    let scale = c1.abs().max(c2.abs()).max(xp.amp.abs());
    let clean = |x: f64| if x.abs() <= 1e-12 * scale { 0.0 } else { x };
    let (c1, c2) = (clean(c1), clean(c2));
    let text = plus(&xp.text(), &transient_text(&c, Some(c1), Some(c2)));
    let f = Box::new(move |t: f64| {
        let (u, w) = basis_at(&c, t);
        xp.at(t) + c1 * u + c2 * w
    });
    (text, f, (c1, c2))
}

pub(super) fn basis_samples(c: &Complementary, times: &[f64]) -> Vec<Vec<f64>> {
    vec![
        times.iter().map(|&t| basis_at(c, t).0).collect(),
        times.iter().map(|&t| basis_at(c, t).1).collect(),
    ]
}

// ----- the topics -----

fn critical_damping(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let (m, k, b) = (pr.mass, pr.stiffness, pr.damping);
    let asked = match ask(v) {
        0 => "critically damped",
        1 => {
            "critically damped, so that it returns to rest as fast as possible without oscillating"
        }
        _ => "critically damped, on the boundary between oscillating and not oscillating",
    };
    let (prompt, answer, hints, solution, traps) = match form(v, 3) {
        0 => (
            format!(
                "A wing section of mass m = {} kg is supported with stiffness k = {} N/m; a damper of constant b acts on it.\nFind the value of b (kg/s) that makes the motion {asked}.",
                s.m, s.k
            ),
            b,
            vec![
                "Critical damping is p = ω0, where the roots −p ± √(p² − ω0²) coincide: the discriminant b² − 4mk is 0.".to_string(),
                format!("So b = 2√(mk) = 2√({}·{}).", s.m, s.k),
            ],
            format!(
                "b² − 4mk = 0, so b = 2√(mk) = 2√({}·{}) = 2·{} = {} kg/s (p = b/2m = ω0 = {} s⁻¹).",
                s.m,
                s.k,
                num((m * k).sqrt()),
                num(b),
                s.w0
            ),
            vec![named(
                &[(m * k).sqrt()],
                Misconception::BOverMForP,
                "That is √(mk): it sets b/m = ω0, but critical damping is p = b/(2m) = ω0, so b = 2√(mk).",
            )],
        ),
        1 => (
            format!(
                "A wing section of unknown mass m is held with stiffness k = {} N/m and a damper of constant b = {} kg/s.\nFor what mass m (kg) is the motion {asked}?",
                s.k, s.b
            ),
            m,
            vec![
                "Critical damping: b² − 4mk = 0 (equal roots of m r² + b r + k = 0).".to_string(),
                format!("So m = b²/(4k) = {}²/(4·{}).", s.b, s.k),
            ],
            format!(
                "b² = 4mk, so m = b²/(4k) = {}²/(4·{}) = {}/{} = {} kg.",
                s.b,
                s.k,
                num(b * b),
                num(4.0 * k),
                num(m)
            ),
            vec![named(
                &[b * b / k],
                Misconception::BOverMForP,
                "That is b²/k, from b/m = ω0; critical damping is b/(2m) = ω0, so m = b²/(4k).",
            )],
        ),
        _ => (
            format!(
                "A wing section of mass m = {} kg has a damper of constant b = {} kg/s.\nWhat stiffness k (N/m) makes its motion {asked}?",
                s.m, s.b
            ),
            k,
            vec![
                "Critical damping: b² − 4mk = 0.".to_string(),
                format!("So k = b²/(4m) = {}²/(4·{}).", s.b, s.m),
            ],
            format!(
                "b² = 4mk, so k = b²/(4m) = {}/{} = {} N/m.",
                num(b * b),
                num(4.0 * m),
                num(k)
            ),
            vec![named(
                &[b * b / m],
                Misconception::BOverMForP,
                "That is b²/m, from b/m = ω0; critical damping is b/(2m) = ω0, so k = b²/(4m).",
            )],
        ),
    };
    (prompt, numbers(&[answer]), hints, solution, traps)
}

fn design_damping(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let (m, k, b, f0, w) = (pr.mass, pr.stiffness, pr.damping, pr.force, pr.omega);
    let at_omega = form(v, 2) == 0;
    let bound = if at_omega {
        round_up_2sf(a.amplitude().unwrap_or(f64::NAN))
    } else {
        round_up_2sf(a.resonance.peak_amplitude().unwrap_or(f64::NAN))
    };
    let bound_text = format!("{} m ({} cm)", exact(bound), exact(100.0 * bound));
    let design = |what: &str| match ask(v) {
        0 => format!("Find the smallest damping constant b (kg/s) for which {what}."),
        1 => format!(
            "The damper is to be chosen as light as possible. Find the least b (kg/s) such that {what}."
        ),
        _ => {
            format!("An engineer must fit a damper. What is the minimum b (kg/s) for which {what}?")
        }
    };
    let wing = format!(
        "A wing section of mass m = {} kg and stiffness k = {} N/m is driven by F0 cos(ωt) with F0 = {} N",
        s.m, s.k, s.f0
    );
    if at_omega {
        let re = k - m * w * w;
        let prompt = format!(
            "{wing} at ω = {} s⁻¹.\n{}",
            s.w,
            design(&format!(
                "the steady-state amplitude does not exceed {bound_text}"
            ))
        );
        let hints = vec![
            "A = F0/√((k − mω²)² + (bω)²), and it falls as b grows: set A equal to the bound and solve for b.".to_string(),
            format!(
                "k − mω² = {} − {}·{}² = {}, and F0/A_max = {}/{} = {}.",
                s.k,
                s.m,
                s.w,
                num(re),
                s.f0,
                exact(bound),
                num(f0 / bound)
            ),
            format!(
                "(bω)² = (F0/A_max)² − (k − mω²)² = {} − {}.",
                num((f0 / bound).powi(2)),
                num(re * re)
            ),
        ];
        let solution = format!(
            "A = F0/√((k − mω²)² + (bω)²) ≤ A_max ⇔ (bω)² ≥ (F0/A_max)² − (k − mω²)²\n(bω)² ≥ {} − {} = {}\nb ≥ √{}/{} = {} kg/s.",
            num((f0 / bound).powi(2)),
            num(re * re),
            num((f0 / bound).powi(2) - re * re),
            num((f0 / bound).powi(2) - re * re),
            s.w,
            num(b)
        );
        let traps = vec![trap(
            &[f0 / (bound * w)],
            "That is F0/(A_max·ω), the b that would do if the spring and mass cancelled (ω = ω0); here k − mω² is not 0.",
        )];
        (prompt, numbers(&[b]), hints, solution, traps)
    } else {
        let prompt = format!(
            "{wing}, where ω can take any value.\n{}",
            design(&format!(
                "the amplitude of the forced oscillations never exceeds {bound_text}, whatever ω"
            ))
        );
        let g = f0 / bound;
        let hints = vec![
            "The largest amplitude is at ω_r = √(ω0² − 2p²), where A_max = F0/(b·√(ω0² − p²)) = F0/(b·ω_d).".to_string(),
            format!(
                "With p = b/(2m): b²(k/m) − b⁴/(4m²) = (F0/A_max)² = ({}/{})² = {}.",
                s.f0,
                exact(bound),
                num(g * g)
            ),
            "That is a quadratic in b²: take the smaller root (the larger one has no peak at all).".to_string(),
        ];
        let solution = format!(
            "A_max = F0/(b·ω_d) with ω_d² = k/m − b²/(4m²): b²·k/m − b⁴/(4m²) = (F0/A_max)² = {}\nb² = 2m(k − √(k² − (F0/A_max)²)) = 2·{}·({} − √({}² − {}²)) = {}\nb = {} kg/s (then ζ = {}, ω_r = {} s⁻¹).",
            num(g * g),
            s.m,
            s.k,
            s.k,
            num(g),
            num(b * b),
            num(b),
            num(a.zeta.unwrap_or(0.0)),
            num(a.resonance.omega_r().unwrap_or(0.0))
        );
        let traps = vec![named(
            &[f0 / (bound * a.omega0)],
            Misconception::NaturalForResonant,
            "That keeps A(ω0) = F0/(bω0) under the bound, but the peak is at ω_r, below ω0, and there A = F0/(b·ω_d) is larger.",
        )];
        (prompt, numbers(&[b]), hints, solution, traps)
    }
}

fn period(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let t = 2.0 * PI / wd;
    let ask_text = match ask(v) {
        0 => "Find the period T of its free oscillations, in s.",
        1 => {
            "The wing is pulled down and released. Find the time between successive maxima of its displacement, in s."
        }
        _ => "Find the period of the (damped) free motion, T = 2π/ω_d, in seconds.",
    };
    let prompt = format!("{}\n{ask_text}", s.free_intro(v));
    let (hints, solution) = if a.p == 0.0 {
        (
            vec![
                "With b = 0 the free motion is c1 cos(ω0 t) + c2 sin(ω0 t), which repeats every 2π/ω0.".to_string(),
                format!("ω0 = √(k/m) = √({}/{}) = {} s⁻¹.", s.k, s.m, s.w0),
            ],
            format!("ω0 = {} s⁻¹, so T = 2π/ω0 = {} s.", s.w0, num(t)),
        )
    } else {
        (
            vec![
                "The free motion is e^(−pt)(c1 cos(ω_d t) + c2 sin(ω_d t)): successive maxima are 2π/ω_d apart.".to_string(),
                s.p_step(),
                format!(
                    "ω_d = √(ω0² − p²) = √({} − {}) = {} s⁻¹.",
                    s.w0sq,
                    s.p2,
                    num(wd)
                ),
            ],
            format!(
                "{}\nω_d = √(ω0² − p²) = {} s⁻¹\nT = 2π/ω_d = {} s.",
                s.p_step(),
                num(wd),
                num(t)
            ),
        )
    };
    let mut traps = vec![named(
        &[1.0 / wd],
        Misconception::Hertz,
        "That is 1/ω_d: ω_d is in radians per second, so one cycle (2π rad) takes 2π/ω_d.",
    )];
    if a.p > 0.0 {
        traps.push(named(
            &[2.0 * PI / a.omega0],
            Misconception::NaturalForDamped,
            "That is 2π/ω0, the undamped period; the damping slows the free oscillation to ω_d = √(ω0² − p²).",
        ));
    }
    (prompt, numbers(&[t]), hints, solution, traps)
}

fn frequency_hz(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let damped = form(v, 2) == 1 && a.p > 0.0;
    let (w, name) = if damped {
        (a.damped_frequency.unwrap_or(f64::NAN), "ω_d")
    } else {
        (a.omega0, "ω0")
    };
    let f = w / (2.0 * PI);
    let ask_text = match (damped, ask(v)) {
        (false, 0) => {
            "Find the natural frequency f0 of the undamped wing in Hz (cycles per second)."
        }
        (false, 1) => {
            "Find the frequency, in hertz, at which the wing would vibrate freely if the damper were removed."
        }
        (false, _) => {
            "How many oscillations per second would the wing make without its damper? Give f0 in Hz."
        }
        (true, 0) => "Find the frequency f_d of its damped free oscillations in Hz.",
        (true, 1) => {
            "The wing is displaced and released. How many oscillations per second does it make? Give the frequency in Hz."
        }
        (true, _) => "Find, in hertz, the frequency of the transient oscillation.",
    };
    let prompt = format!("{}\n{ask_text}", s.free_intro(v));
    let mut hints = vec![format!(
        "f = {name}/(2π): {name} is in radians per second and one cycle is 2π radians."
    )];
    let step = if damped {
        format!(
            "{} ω_d = √(ω0² − p²) = √({} − {}) = {} s⁻¹.",
            s.p_step(),
            s.w0sq,
            s.p2,
            num(w)
        )
    } else {
        format!("ω0 = √(k/m) = √({}/{}) = {} s⁻¹.", s.k, s.m, s.w0)
    };
    hints.push(step.clone());
    let solution = format!("{step}\nf = {name}/(2π) = {}/(2π) = {} Hz.", num(w), num(f));
    let mut traps = vec![named(
        &[w],
        Misconception::Hertz,
        format!("That is {name} in rad/s; the frequency in Hz is {name}/(2π)."),
    )];
    if damped {
        traps.push(named(
            &[a.omega0 / (2.0 * PI)],
            Misconception::NaturalForDamped,
            "That is ω0/(2π), the undamped frequency; the damped oscillation runs at ω_d = √(ω0² − p²).",
        ));
    }
    (prompt, numbers(&[f]), hints, solution, traps)
}

fn log_decrement(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let delta = a.p * 2.0 * PI / wd;
    let slipped = |p: f64| {
        let w2 = a.omega0_sq - p * p;
        (w2 > 0.0).then(|| p * 2.0 * PI / w2.sqrt())
    };
    match form(v, 3) {
        f @ (0 | 1) => {
            let ratio_asked = f == 0;
            let ask_text = match (ratio_asked, ask(v)) {
                (true, 0) => {
                    "The wing is displaced and released. Find the ratio x_(n+1)/x_n of the heights of successive maxima."
                }
                (true, 1) => {
                    "Each swing of the free motion is smaller than the last. By what factor does the amplitude shrink from one maximum to the next?"
                }
                (true, _) => {
                    "Find the ratio of successive peak displacements of the free oscillation (a number below 1)."
                }
                (false, 0) => {
                    "Find the logarithmic decrement δ = ln(x_n/x_(n+1)) of its free oscillation."
                }
                (false, 1) => {
                    "Find the logarithmic decrement of the damped free motion, the natural log of the ratio of successive maxima."
                }
                (false, _) => {
                    "The free oscillations decay. Find δ = p·T_d, the logarithmic decrement."
                }
            };
            let prompt = format!("{}\n{ask_text}", s.free_intro(v));
            let hints = vec![
                "Successive maxima are one period T_d = 2π/ω_d apart, and the envelope is e^(−pt): their ratio is e^(−p·T_d).".to_string(),
                format!("{} ω_d = √(ω0² − p²) = {} s⁻¹.", s.p_step(), num(wd)),
                format!(
                    "δ = p·2π/ω_d = {}·2π/{} = {}.",
                    s.p,
                    num(wd),
                    num(delta)
                ),
            ];
            let answer = if ratio_asked { (-delta).exp() } else { delta };
            let solution = format!(
                "{}\nω_d = {} s⁻¹, T_d = 2π/ω_d = {} s\nδ = p·T_d = {}{}",
                s.p_step(),
                num(wd),
                num(2.0 * PI / wd),
                num(delta),
                if ratio_asked {
                    format!(", so x_(n+1)/x_n = e^(−δ) = {}.", num(answer))
                } else {
                    ".".to_string()
                }
            );
            let shape = |d: f64| if ratio_asked { (-d).exp() } else { d };
            // With light damping 2π/ω0 is a fair estimate of the period; it is a trap only
            // where it gives a clearly different answer.
            let mut traps = Vec::new();
            let estimate = shape(a.p * 2.0 * PI / a.omega0);
            if (estimate - answer).abs() > 0.02 * answer.abs() {
                traps.push(named(
                    &[estimate],
                    Misconception::NaturalForDamped,
                    "That uses the undamped period 2π/ω0; successive maxima are 2π/ω_d apart, with ω_d = √(ω0² − p²).",
                ));
            }
            if let Some(d) = slipped(2.0 * a.p) {
                traps.push(named(
                    &[shape(d)],
                    Misconception::BOverMForP,
                    format!(
                        "That uses p = b/m; the envelope is e^(−pt) with p = b/(2m) = {}.",
                        s.p
                    ),
                ));
            }
            if ratio_asked {
                traps.push(trap(
                    &[delta],
                    "That is the decrement δ itself; the ratio of successive maxima is e^(−δ).",
                ));
            }
            (prompt, numbers(&[answer]), hints, solution, traps)
        }
        _ => {
            let r = ratio(v);
            let d = (1.0 / r).ln();
            let zeta = d / (4.0 * PI * PI + d * d).sqrt();
            let b = a.params.damping;
            let percent = exact(100.0 * r);
            let ask_text = match ask(v) {
                0 => format!(
                    "Released, it oscillates and each maximum is {} of the one before. Find b (kg/s).",
                    exact(r)
                ),
                1 => format!(
                    "Each swing of its free motion reaches {percent}% of the height of the previous one. Find the damping constant b in kg/s."
                ),
                _ => format!(
                    "Its free oscillations decay so that x_(n+1)/x_n = {}. Find the damping coefficient b (kg/s).",
                    exact(r)
                ),
            };
            let prompt = format!(
                "A wing section of mass m = {} kg has stiffness k = {} N/m and a damper of unknown constant b.\n{ask_text}",
                s.m, s.k
            );
            let hints = vec![
                format!(
                    "δ = ln(x_n/x_(n+1)) = ln(1/{}) = {}, and δ = p·2π/ω_d = 2πζ/√(1 − ζ²).",
                    exact(r),
                    num(d)
                ),
                format!(
                    "So ζ = δ/√(4π² + δ²) = {}/√(4π² + {}²) = {}.",
                    num(d),
                    num(d),
                    num(zeta)
                ),
                format!("b = 2mω0ζ with ω0 = √(k/m) = {} s⁻¹.", s.w0),
            ];
            let solution = format!(
                "δ = ln(1/{}) = {}\nζ = δ/√(4π² + δ²) = {}\nb = 2mω0ζ = 2·{}·{}·{} = {} kg/s.",
                exact(r),
                num(d),
                num(zeta),
                s.m,
                s.w0,
                num(zeta),
                num(b)
            );
            let traps = vec![
                named(
                    &[b / 2.0],
                    Misconception::BOverMForP,
                    "That takes p = b/m; p = b/(2m), so b is twice that.",
                ),
                trap(
                    &[2.0 * a.params.mass * a.omega0 * (1.0 - r).max(0.0) / (2.0 * PI)],
                    "That uses 1 − ratio for δ; δ is the natural log of the ratio of successive maxima.",
                ),
            ];
            (prompt, numbers(&[b]), hints, solution, traps)
        }
    }
}

fn settling_time(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let f = fraction(v);
    let pct = exact(100.0 * f);
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    if form(v, 2) == 0 {
        let t = (1.0 / f).ln() / a.p;
        let ask_text = match ask(v) {
            0 => format!(
                "The wing is displaced and released. How long (s) until the envelope of its oscillation has fallen to {pct}% of its initial size?"
            ),
            1 => format!(
                "After a gust the wing oscillates freely. Find the time for the amplitude of these oscillations to decay to {pct}% of its starting value."
            ),
            _ => format!(
                "The free motion is x = R e^(−pt) cos(ω_d t − δ). Find the time at which its envelope is {pct}% of R."
            ),
        };
        let prompt = format!("{}\n{ask_text}", s.free_intro(v));
        let hints = vec![
            "The envelope of e^(−pt)(c1 cos ω_d t + c2 sin ω_d t) is R·e^(−pt): solve e^(−pt) = fraction.".to_string(),
            s.p_step(),
            format!("t = ln(1/{})/p = {}/{}.", exact(f), num((1.0 / f).ln()), s.p),
        ];
        let solution = format!(
            "{}\nR·e^(−pt) = {}·R ⇔ t = ln(1/{})/p = {}/{} = {} s.",
            s.p_step(),
            exact(f),
            exact(f),
            num((1.0 / f).ln()),
            s.p,
            num(t)
        );
        let traps = vec![
            named(
                &[t / 2.0],
                Misconception::BOverMForP,
                format!(
                    "That takes p = b/m; the envelope decays as e^(−pt) with p = b/(2m) = {}.",
                    s.p
                ),
            ),
            trap(
                &[(1.0 / f).log10() / a.p],
                "That uses log base 10; e^(−pt) = fraction needs the natural log.",
            ),
        ];
        (prompt, numbers(&[t]), hints, solution, traps)
    } else {
        let amp = a.amplitude().unwrap_or(f64::NAN);
        let r = a.c1.hypot(a.c2);
        let t = (r / (f * amp)).ln() / a.p;
        let xc = format!(
            "e^(-{}t)({} cos({}t) + {} sin({}t))",
            n5(a.p),
            n5(a.c1),
            n5(wd),
            n5(a.c2),
            n5(wd)
        )
        .replace("+ -", "- ");
        let ask_text = match ask(v) {
            0 => format!(
                "How long (s) until the envelope of the transient is below {pct}% of the steady amplitude A?"
            ),
            1 => format!(
                "The motion counts as settled once the transient's envelope is under {pct}% of A. When is that?"
            ),
            _ => format!(
                "Find the time after which the transient's envelope stays below {pct}% of the steady-state amplitude."
            ),
        };
        let prompt = format!(
            "{} It starts from x(0) = {} m and x'(0) = {} m/s, and its transient is x_c = {xc}, while the steady-state amplitude is A = {} m.\n{ask_text}",
            s.intro(v),
            s.x0,
            s.v0,
            n5(amp)
        );
        let hints = vec![
            "The envelope of e^(−pt)(c1 cos ω_d t + c2 sin ω_d t) is √(c1² + c2²)·e^(−pt)."
                .to_string(),
            format!(
                "√(c1² + c2²) = √({}² + {}²) = {}; solve {}·e^(−{}t) = {}·{}.",
                n5(a.c1.abs()),
                n5(a.c2.abs()),
                num(r),
                num(r),
                n5(a.p),
                exact(f),
                n5(amp)
            ),
            format!(
                "t = ln(√(c1² + c2²)/({}·A))/p = ln({})/{}.",
                exact(f),
                num(r / (f * amp)),
                n5(a.p)
            ),
        ];
        let solution = format!(
            "Envelope √(c1² + c2²)·e^(−pt) = {}·e^(−{}t)\n{}·e^(−{}t) = {}·{} = {}\nt = ln({})/{} = {} s.",
            num(r),
            n5(a.p),
            num(r),
            n5(a.p),
            exact(f),
            n5(amp),
            num(f * amp),
            num(r / (f * amp)),
            n5(a.p),
            num(t)
        );
        let traps = vec![named(
            &[t / 2.0],
            Misconception::BOverMForP,
            format!(
                "That takes the decay rate as b/m; the envelope decays as e^(−pt) with p = b/(2m) = {}.",
                s.p
            ),
        )];
        (prompt, numbers(&[t]), hints, solution, traps)
    }
}

fn peak_amplitude(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let wr = a.resonance.omega_r().unwrap_or(f64::NAN);
    let peak = a.force_per_mass / (2.0 * a.p * wd);
    let ask_text = match ask(v) {
        0 => {
            "Find the largest steady-state amplitude that any drive frequency ω can produce, in m."
        }
        1 => {
            "The drive frequency is tuned to practical resonance ω_r. Find the amplitude of the forced oscillations there, in m."
        }
        _ => "Find the maximum value of the steady-state amplitude A(ω), in m.",
    };
    let prompt = format!(
        "A wing section of mass m = {} kg, stiffness k = {} N/m and damping b = {} kg/s is driven by F0 cos(ωt) with F0 = {} N.\n{ask_text}",
        s.m, s.k, s.b, s.f0
    );
    let hints = vec![
        format!(
            "A(ω) = (F0/m)/|p(iω)| peaks at ω_r = √(ω0² − 2p²). Here {}",
            s.p_step()
        ),
        format!(
            "At ω_r, |p(iω_r)|² = 4p²(ω0² − p²), so |p(iω_r)| = 2p·ω_d with ω_d = √(ω0² − p²) = {} s⁻¹.",
            num(wd)
        ),
        format!(
            "A_max = (F0/m)/(2p·ω_d) = {}/(2·{}·{}).",
            s.fpm,
            s.p,
            num(wd)
        ),
    ];
    let solution = format!(
        "{}\nω_r = √(ω0² − 2p²) = {} s⁻¹ and |p(iω_r)| = 2p·√(ω0² − p²) = {}\nA_max = (F0/m)/|p(iω_r)| = {}/{} = {} m.",
        s.p_step(),
        num(wr),
        num(2.0 * a.p * wd),
        s.fpm,
        num(2.0 * a.p * wd),
        num(peak)
    );
    let traps = vec![
        named(
            &[a.force_per_mass / (2.0 * a.p * a.omega0)],
            Misconception::NaturalForResonant,
            "That is A(ω0) = F0/(bω0); the peak is at ω_r, a little below ω0, and a little higher: F0/(b·ω_d).",
        ),
        named(
            &[a.params.force / (2.0 * a.p * wd)],
            Misconception::ForgotMass,
            "That is F0/|p(iω_r)|: divide the equation by m first, so the drive is F0/m.",
        ),
    ];
    (prompt, numbers(&[peak]), hints, solution, traps)
}

fn energy_per_cycle(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let b = a.params.damping;
    let w = a.params.omega;
    let amp = a.amplitude().unwrap_or(f64::NAN);
    let e = PI * b * w * amp * amp;
    let given_a = form(v, 2) == 1;
    let ask_text = match ask(v) {
        0 => {
            "How much energy (J) does the damper take out of the wing in each cycle of the steady-state motion?"
        }
        1 => {
            "Find the work done against the damping force b·x' in one period of the steady oscillation, in J."
        }
        _ => "In the steady state, find the energy dissipated per cycle by the damper, in joules.",
    };
    let prompt = if given_a {
        format!(
            "A wing section of mass m = {} kg with damping b = {} kg/s is in steady oscillation at ω = {} s⁻¹ with amplitude A = {} m.\n{ask_text}",
            s.m,
            s.b,
            s.w,
            n5(amp)
        )
    } else {
        format!("{}\n{ask_text}", s.intro(v))
    };
    let (_, _, abs) = s.p_of_i_omega();
    let mut hints = vec![
        "The damper's power is b·x'², and x' = −Aω sin(ωt − φ): over one period 2π/ω the mean of sin² is ½.".to_string(),
    ];
    if !given_a {
        hints.push(format!(
            "A = (F0/m)/|p(iω)| = {}/{} = {} m.",
            s.fpm,
            num(abs),
            num(amp)
        ));
    }
    hints.push(format!(
        "E = ∫ b·x'² dt over a period = b·A²ω²·(π/ω) = π·b·ω·A² = π·{}·{}·{}².",
        s.b,
        s.w,
        n5(amp)
    ));
    let solution = format!(
        "{}E = π·b·ω·A² = π·{}·{}·{}² = {} J.",
        if given_a {
            String::new()
        } else {
            format!("A = (F0/m)/|p(iω)| = {} m\n", num(amp))
        },
        s.b,
        s.w,
        n5(amp),
        num(e)
    );
    let traps = vec![
        named(
            &[2.0 * e],
            Misconception::MissingHalf,
            "That is 2π·b·ω·A²: the mean of sin² over a cycle is ½, so the energy is π·b·ω·A².",
        ),
        trap(
            &[e / (2.0 * PI)],
            "That is ½·b·ω·A²; the energy per cycle is the mean power ½·b·ω²·A² times the period 2π/ω.",
        ),
    ];
    (prompt, numbers(&[e]), hints, solution, traps)
}

fn average_power(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let b = a.params.damping;
    let w = a.params.omega;
    let f0 = a.params.force;
    let amp = a.amplitude().unwrap_or(f64::NAN);
    let (_, _, abs) = s.p_of_i_omega();
    let wing = format!(
        "A wing section of mass m = {} kg, stiffness k = {} N/m and damping b = {} kg/s is driven by F0 cos(ωt) with F0 = {} N",
        s.m, s.k, s.b, s.f0
    );
    match form(v, 3) {
        0 => {
            let pw = 0.5 * b * w * w * amp * amp;
            let ask_text = match ask(v) {
                0 => "Find the mean power (W) the driving force supplies in the steady state.",
                1 => {
                    "Find the average rate at which the drive does work on the wing over one cycle of the steady motion, in W."
                }
                _ => "In the steady state, what power (W) does the drive feed in on average?",
            };
            let prompt = format!("{wing} at ω = {} s⁻¹.\n{ask_text}", s.w);
            let hints = vec![
                "In the steady state the drive's mean power equals the damper's: ⟨b·x'²⟩ = ½·b·ω²·A².".to_string(),
                format!("A = (F0/m)/|p(iω)| = {}/{} = {} m.", s.fpm, num(abs), num(amp)),
                format!("P = ½·{}·{}²·{}².", s.b, s.w, n5(amp)),
            ];
            let solution = format!(
                "A = (F0/m)/|p(iω)| = {} m\nP = ½·b·ω²·A² = ½·{}·{}²·{}² = {} W.",
                num(amp),
                s.b,
                s.w,
                n5(amp),
                num(pw)
            );
            let traps = vec![named(
                &[b * w * w * amp * amp],
                Misconception::MissingHalf,
                "That is b·ω²·A², the peak power of the damper; over a cycle the mean of sin² is ½.",
            )];
            (prompt, numbers(&[pw]), hints, solution, traps)
        }
        1 => {
            let ask_text = match ask(v) {
                0 => {
                    "At what drive frequency ω (s⁻¹) is the mean power the drive supplies largest?"
                }
                1 => {
                    "The drive frequency can be varied. For which ω is the average power absorbed by the wing a maximum?"
                }
                _ => "Find the ω that maximises the average power input ½·b·ω²·A(ω)².",
            };
            let prompt = format!("{wing}.\n{ask_text}");
            let hints = vec![
                "½·b·ω²·A² = ½·b·F0²·ω²/((k − mω²)² + b²ω²) = ½·F0²·b/((k/ω − mω)² + b²)."
                    .to_string(),
                "That is largest when k/ω − mω = 0.".to_string(),
                format!("ω = √(k/m) = √({}/{}).", s.k, s.m),
            ];
            let solution = format!(
                "P(ω) = ½·F0²·b/((k/ω − mω)² + b²), largest where k/ω = mω:\nω = √(k/m) = ω0 = {} s⁻¹ exactly (not ω_r, where the amplitude peaks), with P = F0²/(2b) = {} W.",
                s.w0,
                num(f0 * f0 / (2.0 * b))
            );
            let mut traps = Vec::new();
            if let Some(wr) = a.resonance.omega_r() {
                traps.push(named(
                    &[wr],
                    Misconception::PowerAtResonant,
                    "That is ω_r, where the amplitude peaks; the power ½·b·ω²·A² peaks at ω0 = √(k/m) exactly.",
                ));
            }
            if let Some(wd) = a.damped_frequency {
                traps.push(trap(
                    &[wd],
                    "That is ω_d, the free oscillation's frequency; the mean power peaks at ω0 = √(k/m).",
                ));
            }
            (prompt, numbers(&[a.omega0]), hints, solution, traps)
        }
        _ => {
            let pmax = f0 * f0 / (2.0 * b);
            let ask_text = match ask(v) {
                0 => "As ω is varied, what is the largest mean power (W) the drive can supply?",
                1 => {
                    "Find the maximum, over all drive frequencies, of the average power absorbed by the wing, in W."
                }
                _ => {
                    "The drive is tuned for the greatest power transfer. Find that mean power in W."
                }
            };
            let prompt = format!("{wing}.\n{ask_text}");
            let hints = vec![
                "P(ω) = ½·F0²·b/((k/ω − mω)² + b²).".to_string(),
                format!(
                    "It is largest at ω0 = √(k/m) = {} s⁻¹, where k/ω − mω = 0.",
                    s.w0
                ),
                format!("P_max = F0²/(2b) = {}²/(2·{}).", s.f0, s.b),
            ];
            let solution = format!(
                "At ω0 = {} s⁻¹, k/ω − mω = 0, so P_max = ½·F0²·b/b² = F0²/(2b) = {}²/(2·{}) = {} W.",
                s.w0,
                s.f0,
                s.b,
                num(pmax)
            );
            let at_wr = a.resonance.omega_r().map(|wr| {
                let ar = a.amplitude_at(wr).unwrap_or(0.0);
                0.5 * b * wr * wr * ar * ar
            });
            let mut traps = vec![named(
                &[f0 * f0 / b],
                Misconception::MissingHalf,
                "That is F0²/b; the mean of cos² over a cycle is ½, so P_max = F0²/(2b).",
            )];
            if let Some(pr) = at_wr {
                traps.push(named(
                    &[pr],
                    Misconception::ResonantForNatural,
                    "That is the power at ω_r, where the amplitude peaks; the power peaks at ω0, where it is F0²/(2b).",
                ));
            }
            (prompt, numbers(&[pmax]), hints, solution, traps)
        }
    }
}

fn pure_resonance(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let w0 = a.omega0;
    let rate = a.force_per_mass / (2.0 * w0);
    let intro = match (v / 3) % 3 {
        0 => format!(
            "An undamped wing section (m = {} kg, k = {} N/m, b = 0) is driven at its natural frequency: {}·x'' + {}·x = {} cos({}t).",
            s.m, s.k, s.m, s.k, s.f0, s.w
        ),
        1 => format!(
            "A wing section of mass m = {} kg on a structure of stiffness k = {} N/m, with no damping, is driven by F0 cos(ω0 t), F0 = {} N, ω0 = √(k/m) = {} s⁻¹.",
            s.m, s.k, s.f0, s.w0
        ),
        _ => format!(
            "The equation {}·x'' + {}·x = {} cos({}t) models a wing section of mass m = {} kg driven at resonance with no damping.",
            s.m, s.k, s.f0, s.w, s.m
        ),
    };
    let hints = vec![
        format!(
            "p(iω0) = 0, so the ERF fails; the resonant case gives x_p = Re[t·(F0/m)e^(iω0 t)/p'(iω0)] with p'(iω0) = 2iω0 = {}i.",
            num(2.0 * w0)
        ),
        "So x_p = (F0/(2mω0))·t·sin(ω0 t): an oscillation whose amplitude grows linearly with t."
            .to_string(),
        format!(
            "F0/(2mω0) = {}/(2·{}·{}) = {} m/s.",
            s.f0,
            s.m,
            s.w0,
            num(rate)
        ),
    ];
    let xp_text = combine(&[(rate, format!("t sin({})", rate_t(w0)))]);
    let base = format!(
        "x_p = (F0/(2mω0))·t·sin(ω0 t) with F0/(2mω0) = {}/(2·{}·{}) = {} m/s, so x_p = {xp_text}.",
        s.f0,
        s.m,
        s.w0,
        num(rate)
    );
    let forgot = named(
        &[a.params.force / (2.0 * w0)],
        Misconception::ForgotMass,
        "That is F0/(2ω0): divide the equation by m first, so the growth rate is F0/(2mω0).",
    );
    match form(v, 3) {
        0 => {
            let ask_text = match ask(v) {
                0 => "The amplitude of the response grows like c·t. Find c, in m/s.",
                1 => {
                    "Show that x_p = c·t·sin(ω0 t) and find the rate c (m/s) at which the amplitude grows."
                }
                _ => "At what rate (m per second) does the amplitude of the oscillation grow?",
            };
            let prompt = format!("{intro}\n{ask_text}");
            let traps = vec![
                forgot,
                trap(
                    &[2.0 * rate],
                    "That is F0/(mω0); p'(iω0) = 2iω0, so the rate is F0/(2mω0).",
                ),
            ];
            (prompt, numbers(&[rate]), hints, base, traps)
        }
        1 => {
            let ask_text = match ask(v) {
                0 => "Find the particular solution x_p(t), as an expression in t.",
                1 => "Find a particular integral of the equation. Type it as a function of t.",
                _ => "Use the resonant form of the exponential response formula to find x_p(t).",
            };
            let prompt = format!("{intro}\n{ask_text}");
            let times = sample_times(a, w0);
            let m = a.params.mass;
            let traps = vec![expression_trap(
                &times,
                combine(&[(rate * m, format!("t sin({})", rate_t(w0)))]),
                move |t| rate * m * t * (w0 * t).sin(),
                Some(Misconception::ForgotMass),
                "That grows at F0/(2ω0): divide the equation by m first, so the rate is F0/(2mω0).",
            )];
            let answer = expression(
                xp_text,
                times,
                move |t| rate * t * (w0 * t).sin(),
                Vec::new(),
            );
            (prompt, answer, hints, base, traps)
        }
        _ => {
            let l = reach(v);
            let t = l / rate;
            let ask_text = match ask(v) {
                0 => format!(
                    "Roughly when (s) does the amplitude of the oscillation reach {} m?",
                    exact(l)
                ),
                1 => format!(
                    "The structure fails if the wing swings {} m from equilibrium. Using the growing amplitude c·t, estimate when, in s.",
                    exact(l)
                ),
                _ => format!(
                    "How long (s) until the envelope (F0/(2mω0))·t of the forced response reaches {} m?",
                    exact(l)
                ),
            };
            let prompt = format!("{intro}\n{ask_text}");
            let solution = format!(
                "{base}\nThe envelope {}·t reaches {} m at t = {}/{} = {} s.",
                num(rate),
                exact(l),
                exact(l),
                num(rate),
                num(t)
            );
            let traps = vec![named(
                &[l * 2.0 * w0 / a.params.force],
                Misconception::ForgotMass,
                "That uses F0/(2ω0) for the rate; with the mass it is F0/(2mω0), so the time is longer.",
            )];
            (prompt, numbers(&[t]), hints, solution, traps)
        }
    }
}

fn general_solution(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let xp = Steady::of(a, false);
    let c = a.complementary;
    let ask_text = match ask(v) {
        0 => {
            "Find the general solution X(t), with arbitrary constants (call them A and B, or c1 and c2)."
        }
        1 => {
            "Find the general solution of the differential equation. Type it as an expression in t with two free constants."
        }
        _ => {
            "Solve the equation: give X(t) = x_p + x_c, with x_c containing two arbitrary constants."
        }
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
    let text = plus(&transient_text(&c, None, None), &xp.text());
    let [u, w] = basis_text(&c);
    let hints = vec![
        format!(
            "x_c solves the unforced equation: {}.",
            crate::describe::characteristic_equation(a)
        ),
        format!("The roots give x_c = A·{u} + B·{w}."),
        format!("x_p = (F0/m)/|p(iω)|·cos(ωt − φ) = {}.", xp.text()),
    ];
    let solution = format!(
        "{}: the wing is {}, so x_c = {}\n{}\n{}\nX(t) = {text}",
        crate::describe::characteristic_equation(a),
        a.case().label(),
        transient_text(&c, None, None),
        s.p_step(),
        s.erf_steps(&xp.text())
    );
    let times = sample_times(a, a.params.omega);
    let basis = basis_samples(&c, &times);
    let answer = expression(text, times, move |t| xp.at(t), basis);
    (prompt, answer, hints, solution, Vec::new())
}

fn particular_solution(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let xp = Steady::of(a, false);
    let (re, im, abs) = s.p_of_i_omega();
    let ask_text = match ask(v) {
        0 => {
            "Find the particular solution x_p(t) (the steady-state response), as an expression in t."
        }
        1 => {
            "Find a particular integral of the form a cos(ωt) + b sin(ωt). Type x_p(t) in any equivalent form."
        }
        _ => {
            "Using the exponential response formula, find x_p(t) in the form R cos(ωt − φ), or any equivalent form."
        }
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
    let hints = vec![
        "ERF: x_p = Re[(F0/m)·e^(iωt)/p(iω)] = (F0/m)/|p(iω)|·cos(ωt − φ), φ = arg p(iω)."
            .to_string(),
        format!(
            "p(iω) = (ω0² − ω²) + i·2pω = {} + {}i, |p(iω)| = {}.",
            num(re),
            num(im),
            num(abs)
        ),
        format!(
            "A = {}/{} = {} m and φ = atan2({}, {}) = {} rad.",
            s.fpm,
            num(abs),
            num(xp.amp),
            num(im),
            num(re),
            num(xp.phi)
        ),
    ];
    let (ca, sb) = (xp.amp * xp.phi.cos(), xp.amp * xp.phi.sin());
    let solution = format!(
        "{}\n{}",
        s.p_step(),
        s.erf_steps(&also(
            &xp.text(),
            &combine(&[
                (ca, format!("cos({})", rate_t(xp.omega))),
                (sb, format!("sin({})", rate_t(xp.omega))),
            ])
        ))
    );
    let times = sample_times(a, xp.omega);
    let text = xp.text();
    let traps = steady_traps(a, &xp, &times);
    let answer = expression(text, times, move |t| xp.at(t), Vec::new());
    (prompt, answer, hints, solution, traps)
}

fn ivp_solution(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let (text, f, (c1, c2)) = full_motion(a, false);
    let start = if a.params.x0 == 0.0 && a.params.v0 == 0.0 {
        "It starts from rest at equilibrium, x(0) = 0, x'(0) = 0.".to_string()
    } else {
        format!(
            "It starts from x(0) = {} m with x'(0) = {} m/s.",
            s.x0, s.v0
        )
    };
    let ask_text = match ask(v) {
        0 => "Find X(t) for t ≥ 0, as an expression in t.",
        1 => "Solve the initial-value problem: find x(t).",
        _ => "Find the displacement x(t) at every time t ≥ 0, with every constant determined.",
    };
    let prompt = format!("{} {start}\n{ask_text}", s.intro(v));
    let xp = Steady::of(a, false);
    let hints = vec![
        format!(
            "X = x_p + x_c with x_p = {} and x_c = {}.",
            xp.text(),
            transient_text(&a.complementary, None, None)
        ),
        format!(
            "x_c(0) = x(0) − x_p(0) = {} and x_c'(0) = x'(0) − x_p'(0) = {}.",
            n5(difference(a.params.x0, xp.at(0.0))),
            n5(difference(a.params.v0, xp.rate_at(0.0)))
        ),
        "Solve the two equations for the constants A and B.".to_string(),
    ];
    let solution = format!(
        "{}\n{}\nx_c(0) = {}, x_c'(0) = {}, so the constants are {} and {}\nX(t) = {text}",
        s.p_step(),
        s.erf_steps(&xp.text()),
        n5(difference(a.params.x0, xp.at(0.0))),
        n5(difference(a.params.v0, xp.rate_at(0.0))),
        n5(c1),
        n5(c2)
    );
    let times = sample_times(a, a.params.omega);
    let c = a.complementary;
    let swapped = move |t: f64| {
        let (u, w) = basis_at(&c, t);
        xp.at(t) + c2 * u + c1 * w
    };
    let traps = vec![expression_trap(
        &times,
        plus(&xp.text(), &transient_text(&c, Some(c2), Some(c1))),
        swapped,
        Some(Misconception::SwappedConstants),
        "The constants are swapped: the first multiplies the first basis function, fitted to x(0) − x_p(0).",
    )];
    let answer = expression(text, times, f, Vec::new());
    (prompt, answer, hints, solution, traps)
}

/// The equation with F0·sin(ωt) on the right.
pub(super) fn sine_equation(s: &Sheet) -> String {
    s.equation.replace("cos(", "sin(")
}

fn sine_drive(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let xp = Steady::of(a, true);
    let (re, im, abs) = s.p_of_i_omega();
    let intro = match (v / 3) % 3 {
        0 => format!("{}: {}.", s.wing(), sine_equation(s)),
        1 => format!(
            "A wing section with m = {} kg, b = {} kg/s and k = {} N/m is driven by a force F0 sin(ωt): {}.",
            s.m,
            s.b,
            s.k,
            sine_equation(s)
        ),
        _ => format!(
            "The vertical displacement x (m) of a wing section of mass m = {} kg satisfies {}.",
            s.m,
            sine_equation(s)
        ),
    };
    let hints = vec![
        "F0 sin(ωt) = Im[F0 e^(iωt)]: take the imaginary part of the ERF, x_p = (F0/m)/|p(iω)|·sin(ωt − φ).".to_string(),
        format!("p(iω) = {} + {}i, |p(iω)| = {}, φ = atan2({}, {}) = {} rad.", num(re), num(im), num(abs), num(im), num(re), num(xp.phi)),
        format!(
            "A = (F0/m)/|p(iω)| = {}/{} = {} m.",
            s.fpm,
            num(abs),
            num(xp.amp.abs())
        ),
    ];
    let times = sample_times(a, xp.omega);
    match form(v, 3) {
        0 => {
            let ask_text = match ask(v) {
                0 => "Find the steady-state response x_p(t), as an expression in t.",
                1 => "Find a particular integral of the equation, in any equivalent form.",
                _ => {
                    "Find the particular solution in the form R sin(ωt − φ) (or any equivalent form)."
                }
            };
            let prompt = format!("{intro}\n{ask_text}");
            let solution = format!(
                "{}\n{}",
                s.p_step(),
                s.erf_steps(&format!(
                    "Im[(F0/m)e^(iωt)/p(iω)] = {}",
                    also(
                        &xp.text(),
                        &combine(&[
                            (-xp.amp * xp.phi.sin(), format!("cos({})", rate_t(xp.omega))),
                            (xp.amp * xp.phi.cos(), format!("sin({})", rate_t(xp.omega)))
                        ])
                    )
                ))
            );
            let text = xp.text();
            let traps = steady_traps(a, &xp, &times);
            let answer = expression(text, times, move |t| xp.at(t), Vec::new());
            (prompt, answer, hints, solution, traps)
        }
        1 => {
            let ask_text = match ask(v) {
                0 => "Find the amplitude of the steady-state response, in m.",
                // With no damper the free motion never dies away: ask for the forced part.
                1 if a.params.damping == 0.0 => {
                    "The free motion never dies away without a damper. How far (m) does the forced part of the motion, x_p, swing either side of equilibrium?"
                }
                1 => {
                    "After the transient has died away, how far (m) does the wing swing either side of equilibrium?"
                }
                _ => "Find R in the steady-state response R sin(ωt − φ), in m.",
            };
            let prompt = format!("{intro}\n{ask_text}");
            let solution = format!(
                "A = (F0/m)/|p(iω)| = {}/{} = {} m, the same as for a cosine drive.",
                s.fpm,
                num(abs),
                num(xp.amp.abs())
            );
            let traps = vec![named(
                &[a.params.force / abs],
                Misconception::ForgotMass,
                "That is F0/|p(iω)|: divide the equation by m first, so the drive is F0/m.",
            )];
            (prompt, numbers(&[xp.amp.abs()]), hints, solution, traps)
        }
        _ => {
            let (text, f, (c1, c2)) = full_motion(a, true);
            let ask_text = match ask(v) {
                0 => format!(
                    "It starts from x(0) = {} m with x'(0) = {} m/s. Find X(t), as an expression in t.",
                    s.x0, s.v0
                ),
                1 => format!(
                    "Solve the initial-value problem with x(0) = {} m, x'(0) = {} m/s.",
                    s.x0, s.v0
                ),
                _ => format!(
                    "Given x(0) = {} m and x'(0) = {} m/s, find the displacement x(t) for t ≥ 0.",
                    s.x0, s.v0
                ),
            };
            let prompt = format!("{intro}\n{ask_text}");
            let solution = format!(
                "{}\n{}, x_p(0) = {}, x_p'(0) = {}\nx_c = {} with constants {} and {}\nX(t) = {text}",
                s.p_step(),
                s.erf_steps(&xp.text()),
                n5(xp.at(0.0)),
                n5(xp.rate_at(0.0)),
                transient_text(&a.complementary, None, None),
                n5(c1),
                n5(c2)
            );
            let answer = expression(text, times, f, Vec::new());
            (prompt, answer, hints, solution, Vec::new())
        }
    }
}

fn constant_drive(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let (f0, k) = (pr.force, pr.stiffness);
    let xs = f0 / k;
    let load = match (v / 3) % 3 {
        0 => format!(
            "A wing section (m = {} kg, b = {} kg/s, k = {} N/m) hangs at rest at equilibrium when, at t = 0, a store of weight F0 = {} N is attached to it, so that {}·x'' + {}·x' + {}·x = {}.",
            s.m, s.b, s.k, s.f0, s.m, s.b, s.k, s.f0
        ),
        1 => format!(
            "A wing section of mass m = {} kg, stiffness k = {} N/m and damping b = {} kg/s is loaded at t = 0 by a constant force F0 = {} N.",
            s.m, s.k, s.b, s.f0
        ),
        _ => format!(
            "The equation {}·x'' + {}·x' + {}·x = {} (a constant force) models a wing section of mass m = {} kg carrying a new load from t = 0.",
            s.m, s.b, s.k, s.f0, s.m
        ),
    };
    match form(v, 3) {
        0 => {
            let ask_text = match ask(v) {
                0 => "Find the new equilibrium position (the steady-state displacement), in m.",
                1 => "Where does the wing settle? Give the steady displacement in m.",
                _ => "Find the particular solution x_p, a constant, in m.",
            };
            let prompt = format!("{load}\n{ask_text}");
            let hints = vec![
                "Try a constant x_p = C: then x_p'' = x_p' = 0 and k·C = F0.".to_string(),
                format!("C = F0/k = {}/{}.", s.f0, s.k),
            ];
            let solution = format!(
                "k·x_p = F0, so x_p = F0/k = {}/{} = {} m.",
                s.f0,
                s.k,
                num(xs)
            );
            let traps = vec![named(
                &[f0 / pr.mass],
                Misconception::ForgotMass,
                "That is F0/m; the constant response balances the spring, k·x = F0, so x = F0/k.",
            )];
            (prompt, numbers(&[xs]), hints, solution, traps)
        }
        1 => {
            let (text, f, (c1, c2)) = full_motion(a, false);
            let start = if pr.x0 == 0.0 && pr.v0 == 0.0 {
                "It starts from x(0) = 0, x'(0) = 0.".to_string()
            } else {
                format!(
                    "It starts from x(0) = {} m with x'(0) = {} m/s.",
                    s.x0, s.v0
                )
            };
            let ask_text = match ask(v) {
                0 => "Find x(t) for t ≥ 0, as an expression in t.",
                1 => "Solve for the displacement x(t).",
                _ => "Find the motion x(t) that follows, with every constant determined.",
            };
            let prompt = format!("{load} {start}\n{ask_text}");
            let hints = vec![
                format!("x_p = F0/k = {} m, a constant.", n5(xs)),
                format!("x_c = {}.", transient_text(&a.complementary, None, None)),
                format!(
                    "x_c(0) = x(0) − F0/k = {} and x_c'(0) = x'(0) = {}; solve for the constants.",
                    n5(difference(pr.x0, xs)),
                    n5(pr.v0)
                ),
            ];
            let solution = format!(
                "x_p = F0/k = {} m\n{}\nconstants {} and {}\nx(t) = {text}",
                n5(xs),
                case_sentence(s),
                n5(c1),
                n5(c2)
            );
            let times = sample_times(a, 0.0);
            let answer = expression(text, times, f, Vec::new());
            (prompt, answer, hints, solution, Vec::new())
        }
        _ => {
            let wd = a.damped_frequency.unwrap_or(f64::NAN);
            let over = (-a.p * PI / wd).exp();
            let xmax = xs * (1.0 + over);
            let ask_text = match ask(v) {
                0 => {
                    "The wing overshoots its new equilibrium. Find the largest displacement it reaches, in m."
                }
                1 => {
                    "Find the maximum downward displacement x_max (m) of the wing after the load is attached."
                }
                _ => "How far (m) does the wing dip at the first maximum of its motion?",
            };
            let prompt = format!("{load}\n{ask_text}");
            let hints = vec![
                format!(
                    "x(t) = F0/k·[1 − e^(−pt)(cos(ω_d t) + (p/ω_d) sin(ω_d t))], with F0/k = {} m.",
                    num(xs)
                ),
                format!(
                    "{} ω_d = {} s⁻¹: x' = 0 first at t = π/ω_d = {} s.",
                    s.p_step(),
                    num(wd),
                    num(PI / wd)
                ),
                format!(
                    "x_max = F0/k·(1 + e^(−pπ/ω_d)) = {}·(1 + {}).",
                    num(xs),
                    num(over)
                ),
            ];
            let solution = format!(
                "F0/k = {} m; ω_d = {} s⁻¹\nx_max = x(π/ω_d) = F0/k·(1 + e^(−pπ/ω_d)) = {}·{} = {} m.",
                num(xs),
                num(wd),
                num(xs),
                num(1.0 + over),
                num(xmax)
            );
            let traps = vec![
                trap(
                    &[2.0 * xs],
                    "That is 2F0/k, the undamped overshoot; the damping takes the first swing down to F0/k·(1 + e^(−pπ/ω_d)).",
                ),
                trap(
                    &[xs],
                    "That is the new equilibrium F0/k; the wing overshoots it before settling.",
                ),
            ];
            (prompt, numbers(&[xmax]), hints, solution, traps)
        }
    }
}

/// Whole-number constants for a free solution shown to the student.
fn shown_constants(v: usize) -> (f64, f64) {
    const C: [(f64, f64); 6] = [
        (7.0, 2.0),
        (3.0, -1.0),
        (2.0, 5.0),
        (-4.0, 1.0),
        (5.0, 3.0),
        (1.0, -2.0),
    ];
    C[(v / 9) % C.len()]
}

fn regime_from_solution(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let (c1, c2) = shown_constants(v);
    let c = a.complementary;
    let free = transient_text(&c, Some(c1), Some(c2));
    let shown = if (v / 54) % 2 == 1 && a.p > 0.0 {
        let xp = Steady::of(a, false);
        plus(&free, &xp.text())
    } else {
        free.clone()
    };
    let ask_text = match ask(v) {
        0 => "Is the wing undamped, underdamped, critically damped or overdamped?",
        1 => "What type of damping does this solution show: light, critical or heavy (or none)?",
        _ => "From the form of the solution alone, name the damping case.",
    };
    let intro = match (v / 3) % 3 {
        0 => format!(
            "A wing section of mass m = {} kg moves as x(t) = {shown}.",
            s.m
        ),
        1 => format!(
            "The displacement of a wing section (m = {} kg) is found to be x(t) = {shown}.",
            s.m
        ),
        _ => format!(
            "A solution of the equation of motion of a wing section of mass m = {} kg is x(t) = {shown}.",
            s.m
        ),
    };
    let prompt = format!("{intro}\n{ask_text}");
    let why = match a.case() {
        DampingCase::Undamped => {
            "The transient is cos and sin at one frequency with no decaying factor: the roots are ±iω0, so b = 0 (undamped)."
        }
        DampingCase::Underdamped => {
            "The transient is e^(−pt) times cos and sin: the roots are complex, −p ± iω_d, so the wing is underdamped."
        }
        DampingCase::CriticallyDamped => {
            "The transient is (c1 + c2 t)e^(−pt): a repeated real root, so the wing is critically damped."
        }
        DampingCase::Overdamped => {
            "The transient is two different decaying exponentials: two distinct real roots, so the wing is overdamped."
        }
    };
    let hints = vec![
        "Look at the part that is not at the drive frequency: the free motion, x_c.".to_string(),
        "Complex roots give e^(−pt)·(cos, sin); a repeated root gives (A + Bt)e^(−pt); two real roots give two exponentials; b = 0 gives cos and sin alone.".to_string(),
        format!("Here the free part is x_c = {free}: which of those forms is it?"),
    ];
    let solution = format!("x_c = {free}.\n{why}");
    let right = Category::from_case(a.case());
    let mut traps: Vec<Trap> = Vec::new();
    if right == Category::Overdamped {
        traps.push(Trap {
            answer: Answer::Category(Category::CriticallyDamped),
            explanation: "Critical damping has one rate, (c1 + c2 t)e^(−pt); two different exponential rates mean two distinct real roots: overdamped.".to_string(),
            misconception: None,
        });
    }
    (prompt, Answer::Category(right), hints, solution, traps)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_round_up_to_two_figures() {
        assert_eq!(round_up_2sf(0.0347), 0.035);
        assert_eq!(round_up_2sf(0.12), 0.12);
        assert_eq!(round_up_2sf(2.01), 2.1);
    }

    #[test]
    fn designed_dampers_meet_their_bounds() {
        // Airplane W: m = 900, k = 8100, F0 = 1800.
        let b = design_b_at(900.0, 8100.0, 1800.0, 3.0, 0.5).unwrap_or(f64::NAN);
        let amp = 1800.0 / ((8100.0 - 900.0 * 9.0f64).powi(2) + (b * 3.0).powi(2)).sqrt();
        assert!((amp - 0.5).abs() < 1e-12, "{amp}");
        assert!(
            design_b_peak(900.0, 8100.0, 1800.0, 0.1).is_none(),
            "F0/k = 0.22 m is above the bound"
        );
    }
}
