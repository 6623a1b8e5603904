//! How wide the resonance is and how fast the energy drains: the 3 dB points of A(ω)
//! (where A = A_max/√2) and the half-power points of P(ω) (where P = P_max/2), each
//! asked by its own name; and Q or b from how fast the free motion's energy or
//! amplitude falls.
//!
//! Each question is a function of the wing and the variant alone, so a structured
//! question can ask one as a part.

use super::sheet::{Parts, Sheet, ask, exact, form, named, numbers};
use super::wing::Regime;
use crate::format::num;
use crate::model::energy::power_half_points;
use crate::model::{Analysis, Params};
use crate::practice::answer::UnitKind;
use crate::practice::question::{Misconception, Topic};
use crate::practice::rng::Rng;
use std::f64::consts::{LN_2, PI, TAU};

/// The energy topic asks in four forms; the bandwidth topic in six: each definition's
/// bandwidth and each of its two points.
fn forms(topic: Topic) -> usize {
    match topic {
        Topic::Bandwidth => 6,
        _ => 4,
    }
}

pub(super) fn regimes(_topic: Topic) -> &'static [Regime] {
    &[Regime::Peak]
}

pub(super) fn units(topic: Topic, v: usize) -> Option<&'static [UnitKind]> {
    match (topic, form(v, forms(topic))) {
        (Topic::EnergyDecayQ, 1 | 3) => Some(&[UnitKind::Damping]),
        _ => None,
    }
}

/// Fractions of the energy left, and whole cycles, an energy question gives.
const ENERGY_LEFT: [f64; 6] = [0.5, 0.25, 0.2, 0.1, 0.8, 0.6];
const CYCLES: [usize; 5] = [2, 3, 4, 5, 10];

fn left(v: usize) -> f64 {
    ENERGY_LEFT[(v / 36) % ENERGY_LEFT.len()]
}

fn cycles(v: usize) -> usize {
    CYCLES[(v / 216) % CYCLES.len()]
}

/// Times an energy envelope is watched for, s.
const TIMES: [f64; 5] = [2.0, 5.0, 10.0, 20.0, 4.0];

fn watched(v: usize) -> f64 {
    TIMES[(v / 216) % TIMES.len()]
}

/// The logarithmic decrement δ = p·T_d a form of an energy question sets: energy left
/// `left` after N cycles is e^(−2Nδ); an amplitude halved in N cycles is e^(−Nδ) = ½.
fn decrement(v: usize) -> f64 {
    match form(v, 4) {
        2 => LN_2 / cycles(v) as f64,
        _ => (1.0 / left(v)).ln() / (2.0 * cycles(v) as f64),
    }
}

/// ζ from the decrement: δ = 2πζ/√(1 − ζ²).
fn zeta_of(delta: f64) -> f64 {
    delta / (4.0 * PI * PI + delta * delta).sqrt()
}

/// Sets a wing up for the topic, or None to draw another.
pub(super) fn prepare(topic: Topic, v: usize, p: &Params, _rng: &mut Rng) -> Option<Params> {
    let a = Analysis::new(p);
    match (topic, form(v, forms(topic))) {
        // Both 3 dB points, a peak to be 3 dB below.
        (Topic::Bandwidth, _) => a
            .half_power
            .is_some_and(|h| h.lower.is_some())
            .then_some(*p),
        // The wing whose free motion decays as the question says, from round m and k.
        (Topic::EnergyDecayQ, f) => {
            let zeta = if f == 3 {
                // e^(−2pt) = left after the time watched: p = ln(1/left)/(2t).
                (1.0 / left(v)).ln() / (2.0 * watched(v)) / a.omega0
            } else {
                zeta_of(decrement(v))
            };
            // Light damping, as real wing sections have.
            (0.01..=0.1)
                .contains(&zeta)
                .then(|| {
                    let b = 2.0 * (p.mass * p.stiffness).sqrt() * zeta;
                    Params::new(p.mass, p.stiffness, b, p.force, p.omega, 0.1, 0.0).ok()
                })
                .flatten()
        }
        _ => Some(*p),
    }
}

pub(super) fn parts(topic: Topic, s: &Sheet, v: usize) -> Parts {
    match topic {
        Topic::Bandwidth => bandwidth(s, v),
        _ => energy_decay_q(s, v),
    }
}

/// The two definitions, as a prompt names them.
const THREE_DB: &str = "the 3 dB points, where the steady amplitude A(ω) is A_max/√2";
const HALF_POWER: &str = "the half-power points, where the drive's mean power P(ω) = ½bω²A(ω)² is half its largest value";

fn bandwidth(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let f = form(v, forms(Topic::Bandwidth));
    let hp = a.half_power;
    let lower_a = hp.and_then(|h| h.lower).unwrap_or(f64::NAN);
    let upper_a = hp.map_or(f64::NAN, |h| h.upper);
    let width_a = hp.and_then(|h| h.width()).unwrap_or(f64::NAN);
    let (lower_p, upper_p) = power_half_points(a)
        .map(|(lo, hi)| (lo.unwrap_or(f64::NAN), hi))
        .unwrap_or((f64::NAN, f64::NAN));
    let width_p = 2.0 * a.p;
    let intro = s.intro(v);
    let wd = a.damped_frequency.unwrap_or(f64::NAN);
    let u_r = a.omega0_sq - 2.0 * a.p * a.p;
    let a_steps = vec![
        "|p(iω)|² = (ω² − ω_r²)² + (2pω_d)² with ω_r² = ω0² − 2p²: A = A_max/√2 where |p(iω)|² is twice its least value.".to_string(),
        format!(
            "So ω² = ω_r² ± 2pω_d = {} ± {}.",
            num(u_r),
            num(2.0 * a.p * wd)
        ),
    ];
    let p_steps = vec![
        "P = ½bω²A² = F0²/(2b) · 1/(1 + ((k/ω − mω)/b)²): it is half its peak where (k/ω − mω)² = b².".to_string(),
        format!(
            "k/ω − mω = ±b gives ω = √(ω0² + p²) ∓ p, with p = {} s⁻¹ and ω0² = {} s⁻².",
            s.p, s.w0sq
        ),
    ];
    let (ask_text, answer, hints, solution, other, other_name) = match f {
        0 => (
            match ask(v) {
                0 => format!("The bandwidth is measured between {THREE_DB}. Find it, in s⁻¹."),
                1 => format!(
                    "Find the 3 dB bandwidth ω₊ − ω₋ of the amplitude response: the distance between {THREE_DB}."
                ),
                _ => format!("Taking the bandwidth between {THREE_DB}, find its value in s⁻¹."),
            },
            width_a,
            a_steps,
            format!(
                "ω₋² = {} − {} and ω₊² = {} + {}\nω₋ = {}, ω₊ = {} s⁻¹\nΔω = ω₊ − ω₋ = {} s⁻¹ (the estimate 2p = {} is good only for light damping).",
                num(u_r),
                num(2.0 * a.p * wd),
                num(u_r),
                num(2.0 * a.p * wd),
                num(lower_a),
                num(upper_a),
                num(width_a),
                num(width_p)
            ),
            width_p,
            "That is 2p, the half-power bandwidth of P(ω) (and only an estimate of the 3 dB width): the 3 dB points of A are a different pair.",
        ),
        1 => (
            match ask(v) {
                0 => format!("The bandwidth is measured between {HALF_POWER}. Find it, in s⁻¹."),
                1 => format!("Find the half-power bandwidth: the distance between {HALF_POWER}."),
                _ => format!("Taking the bandwidth between {HALF_POWER}, find its value in s⁻¹."),
            },
            width_p,
            p_steps,
            format!(
                "ω₁ = √(ω0² + p²) − p = {} and ω₂ = √(ω0² + p²) + p = {} s⁻¹\nΔω = ω₂ − ω₁ = 2p = b/m = {} s⁻¹, exactly.",
                num(lower_p),
                num(upper_p),
                num(width_p)
            ),
            width_a,
            "That is the 3 dB bandwidth of A(ω); the half-power points of P are a different pair, exactly 2p apart.",
        ),
        2 => (
            match ask(v) {
                0 => format!("Find the lower of {THREE_DB}, in s⁻¹."),
                1 => format!("Of {THREE_DB}, find the one below the peak (s⁻¹)."),
                _ => format!("Find ω₋, the lower of {THREE_DB}."),
            },
            lower_a,
            with_sign(
                a_steps,
                "The lower point takes the − sign: ω₋² = ω_r² − 2pω_d.",
            ),
            format!(
                "ω₋² = ω_r² − 2pω_d = {} − {} = {}\nω₋ = {} s⁻¹.",
                num(u_r),
                num(2.0 * a.p * wd),
                num(u_r - 2.0 * a.p * wd),
                num(lower_a)
            ),
            lower_p,
            "That is the lower half-power point of P(ω), √(ω0² + p²) − p; the 3 dB points of A are a different pair.",
        ),
        3 => (
            match ask(v) {
                0 => format!("Find the upper of {HALF_POWER}, in s⁻¹."),
                1 => format!("Of {HALF_POWER}, find the one above ω0 (s⁻¹)."),
                _ => format!("Find ω₂, the upper of {HALF_POWER}."),
            },
            upper_p,
            with_sign(
                p_steps,
                "Above ω0, mω is the larger, so k/ω − mω = −b: mω² − bω − k = 0, and ω₂ is its positive root.",
            ),
            format!(
                "k/ω − mω = −b gives mω² − bω − k = 0, so ω₂ = √(ω0² + p²) + p = √({} + {}) + {} = {} s⁻¹.",
                s.w0sq,
                s.p2,
                s.p,
                num(upper_p)
            ),
            upper_a,
            "That is the upper 3 dB point of A(ω); the half-power points of P are a different pair.",
        ),
        4 => (
            match ask(v) {
                0 => format!("Find the upper of {THREE_DB}, in s⁻¹."),
                1 => format!("Of {THREE_DB}, find the one above the peak (s⁻¹)."),
                _ => format!("Find ω₊, the upper of {THREE_DB}."),
            },
            upper_a,
            with_sign(
                a_steps,
                "The upper point takes the + sign: ω₊² = ω_r² + 2pω_d.",
            ),
            format!(
                "ω₊² = ω_r² + 2pω_d = {} + {} = {}\nω₊ = {} s⁻¹.",
                num(u_r),
                num(2.0 * a.p * wd),
                num(u_r + 2.0 * a.p * wd),
                num(upper_a)
            ),
            upper_p,
            "That is the upper half-power point of P(ω), √(ω0² + p²) + p; the 3 dB points of A are a different pair.",
        ),
        _ => (
            match ask(v) {
                0 => format!("Find the lower of {HALF_POWER}, in s⁻¹."),
                1 => format!("Of {HALF_POWER}, find the one below ω0 (s⁻¹)."),
                _ => format!("Find ω₁, the lower of {HALF_POWER}."),
            },
            lower_p,
            with_sign(
                p_steps,
                "Below ω0, k/ω is the larger, so k/ω − mω = +b: mω² + bω − k = 0, and ω₁ is its positive root.",
            ),
            format!(
                "k/ω − mω = b gives mω² + bω − k = 0, so ω₁ = √(ω0² + p²) − p = √({} + {}) − {} = {} s⁻¹.",
                s.w0sq,
                s.p2,
                s.p,
                num(lower_p)
            ),
            lower_a,
            "That is the lower 3 dB point of A(ω); the half-power points of P are a different pair.",
        ),
    };
    let traps = vec![named(
        &[other],
        Misconception::BandwidthDefinition,
        other_name,
    )];
    let solution = format!("{}\n{solution}", s.p_step());
    (
        format!("{intro}\n{ask_text}"),
        numbers(&[answer]),
        hints,
        solution,
        traps,
    )
}

/// A definition's hints, and the sign that picks one of its two points.
fn with_sign(mut steps: Vec<String>, sign: &str) -> Vec<String> {
    steps.push(sign.to_string());
    steps
}

fn energy_decay_q(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let pr = &a.params;
    let f = form(v, 4);
    let n = cycles(v);
    let r = left(v);
    let pct = exact(100.0 * r);
    if f == 3 {
        // The envelope of the energy, E0·e^(−2pt), falls to r in a time t.
        let t = watched(v);
        let b = pr.mass * (1.0 / r).ln() / t;
        let ask_text = match ask(v) {
            0 => format!(
                "Released, the envelope of its energy falls to {pct}% of its starting value in {} s. Find b (kg/s).",
                exact(t)
            ),
            1 => format!(
                "The energy of its free oscillation, averaged over a cycle, is down to {pct}% after {} s. What is the damping constant b in kg/s?",
                exact(t)
            ),
            _ => format!(
                "Its free vibration loses energy so that after {} s only {pct}% of it is left (on average over a cycle). Find b in kg/s.",
                exact(t)
            ),
        };
        let prompt = format!(
            "A wing section of mass m = {} kg on a spring of stiffness k = {} N/m has a damper of unknown constant b.\n{ask_text}",
            s.m, s.k
        );
        let hints = vec![
            "The amplitude's envelope is e^(−pt), so the energy, which goes as its square, falls like e^(−2pt).".to_string(),
            format!(
                "e^(−2pt) = {} ⇔ 2p = ln(1/{})/t = {}/{}.",
                exact(r),
                exact(r),
                num((1.0 / r).ln()),
                exact(t)
            ),
            "b = 2mp.".to_string(),
        ];
        let solution = format!(
            "E ∝ e^(−2pt): e^(−2p·{}) = {} ⇔ 2p = ln(1/{})/{} = {} s⁻¹\nb = 2mp = {}·{} = {} kg/s.",
            exact(t),
            exact(r),
            exact(r),
            exact(t),
            num(b / pr.mass),
            s.m,
            num(b / pr.mass),
            num(b)
        );
        let traps = vec![
            named(
                &[2.0 * b],
                Misconception::EnergyAtAmplitudeRate,
                "That lets the energy fall like e^(−pt), the amplitude's rate; energy goes as the amplitude squared, e^(−2pt).",
            ),
            named(
                &[b / 2.0],
                Misconception::BOverMForP,
                "That takes p = b/m; p = b/(2m), so b = 2mp.",
            ),
        ];
        return (prompt, numbers(&[b]), hints, solution, traps);
    }
    let delta = decrement(v);
    let zeta = zeta_of(delta);
    let q = 1.0 / (2.0 * zeta);
    let what = match f {
        2 => format!(
            "Its free oscillation's amplitude halves every {n} cycles (the maxima {n} cycles apart are in the ratio 1 : 2)."
        ),
        _ => format!(
            "Released, its free oscillation keeps {pct}% of its energy over {n} whole cycles (compare the maxima {n} cycles apart)."
        ),
    };
    let ask_text = match (f, ask(v)) {
        (1, 0) => "Find the damping constant b (kg/s).".to_string(),
        (1, 1) => "What damping b, in kg/s, does the wing have?".to_string(),
        (1, _) => "Deduce b in kg/s.".to_string(),
        (_, 0) => "Find the quality factor Q = ω0/(2p).".to_string(),
        (_, 1) => "What is the wing's Q (= ω0/(2p))?".to_string(),
        (_, _) => "Deduce the quality factor Q of the wing.".to_string(),
    };
    let prompt = format!(
        "A wing section of mass m = {} kg on a spring of stiffness k = {} N/m has a damper of unknown constant b. {what}\n{ask_text}",
        s.m, s.k
    );
    let ratio_step = if f == 2 {
        format!(
            "Maxima one cycle apart are in the ratio e^(−δ), δ = p·T_d: e^(−{n}δ) = ½, so δ = ln 2/{n} = {}.",
            num(delta)
        )
    } else {
        format!(
            "The energy at maxima one cycle apart is in the ratio e^(−2δ), δ = p·T_d (energy goes as the amplitude squared): e^(−2·{n}δ) = {}, so δ = ln(1/{})/(2·{n}) = {}.",
            exact(r),
            exact(r),
            num(delta)
        )
    };
    let hints = vec![
        ratio_step.clone(),
        format!("δ = 2πζ/√(1 − ζ²), so ζ = δ/√(4π² + δ²) = {}.", num(zeta)),
        if f == 1 {
            format!("b = 2mω0ζ with ω0 = √(k/m) = {} s⁻¹.", s.w0)
        } else {
            "Q = ω0/(2p) = 1/(2ζ).".to_string()
        },
    ];
    let (answer, last) = if f == 1 {
        let b = pr.damping;
        (
            b,
            format!(
                "b = 2mω0ζ = 2·{}·{}·{} = {} kg/s.",
                s.m,
                s.w0,
                num(zeta),
                num(b)
            ),
        )
    } else {
        (
            q,
            format!(
                "Q = 1/(2ζ) = {} (the light-damping estimate π/δ = {}).",
                num(q),
                num(PI / delta)
            ),
        )
    };
    let solution = format!("{ratio_step}\nζ = δ/√(4π² + δ²) = {}\n{last}", num(zeta));
    // The energy taken to fall at the amplitude's rate (or the amplitude at the energy's).
    let slipped = if f == 2 { delta / 2.0 } else { 2.0 * delta };
    let slipped_zeta = zeta_of(slipped);
    let shaped = |z: f64| {
        if f == 1 {
            2.0 * (pr.mass * pr.stiffness).sqrt() * z
        } else {
            1.0 / (2.0 * z)
        }
    };
    let mut traps = vec![named(
        &[shaped(slipped_zeta)],
        Misconception::EnergyAtAmplitudeRate,
        if f == 2 {
            "That treats the amplitude ratio as an energy ratio; energy goes as the amplitude squared, so halving the amplitude quarters the energy."
        } else {
            "That lets the energy fall at the amplitude's rate, e^(−δ) a cycle; energy goes as the amplitude squared, e^(−2δ) a cycle."
        },
    )];
    if f == 1 {
        traps.push(named(
            &[answer / 2.0],
            Misconception::BOverMForP,
            "That is m·ω0·ζ: ζ = p/ω0 with p = b/(2m), so b = 2mω0ζ.",
        ));
    } else {
        traps.push(super::sheet::trap(
            &[TAU / (1.0 - (-2.0 * delta).exp())],
            "That is 2π over the fraction of the energy lost in one cycle, an estimate of Q that holds only for very light damping; here use Q = 1/(2ζ) with ζ from the decrement.",
        ));
    }
    (prompt, numbers(&[answer]), hints, solution, traps)
}
