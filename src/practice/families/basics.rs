//! The first ten topics: ω0, the damping case, the roots, ω_d, ω_r, the amplitude, the
//! phase, the constants of x_c, Q and the steady state.

use super::sheet::{Parts, Sheet, ask, case_sentence, exact, minus, named, numbers, trap};
use crate::describe;
use crate::format::{self, num};
use crate::model::tolerance::difference;
use crate::model::{Complementary, Resonance};
use crate::practice::answer::{Answer, Category};
use crate::practice::question::{Misconception, TOLERANCE, Trap};
use std::f64::consts::PI;

pub(super) fn natural_frequency(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let ask_text = match ask(v) {
        0 => "Find its natural (undamped) angular frequency ω0, in s⁻¹.",
        1 => {
            "Show that the natural angular frequency of the undamped system is ω0 = √(k/m) and find its value in rad/s."
        }
        _ => {
            "Find the angular frequency ω0 at which the wing would oscillate if the damper were removed."
        }
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
    let hints = vec![
        "ω0 = √(k/m): the stiffness over the mass, under a square root; the damping plays no part."
            .to_string(),
        format!("k/m = {}/{} = {} s⁻².", s.k, s.m, s.w0sq),
    ];
    let solution = format!(
        "ω0 = √(k/m) = √({}/{}) = √{} = {} s⁻¹.",
        s.k, s.m, s.w0sq, s.w0
    );
    let mut traps = vec![
        named(
            &[a.omega0_sq],
            Misconception::Squared,
            "That is ω0² = k/m: take its square root.",
        ),
        named(
            &[a.omega0 / (2.0 * PI)],
            Misconception::Hertz,
            "That is f = ω0/2π in Hz; ω0 itself is in rad/s.",
        ),
    ];
    if let Some(wd) = a.damped_frequency.filter(|_| a.p > 0.0) {
        traps.push(trap(
            &[wd],
            "That is the damped frequency ω_d = √(ω0² − p²); ω0 leaves the damping out.",
        ));
    }
    if let Some(wr) = a.resonance.omega_r().filter(|_| a.p > 0.0) {
        traps.push(named(
            &[wr],
            Misconception::ResonantForNatural,
            "That is ω_r = √(ω0² − 2p²), where the driven amplitude peaks; ω0 = √(k/m) has no damping in it.",
        ));
    }
    (prompt, numbers(&[a.omega0]), hints, solution, traps)
}

/// The damping case of p and ω0² (b > 0 when p > 0).
fn case_of(p: f64, w0sq: f64) -> Category {
    let d = p.mul_add(p, -w0sq);
    if p == 0.0 {
        Category::Undamped
    } else if d < 0.0 {
        Category::Underdamped
    } else if d == 0.0 {
        Category::CriticallyDamped
    } else {
        Category::Overdamped
    }
}

pub(super) fn damping_case(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let ask_text = match ask(v) {
        0 => "Is its free motion undamped, underdamped, critically damped or overdamped?",
        1 => {
            "Determine whether the system is lightly damped, critically damped or heavily damped (or undamped), giving a reason."
        }
        _ => {
            "State, with a reason, the type of damping: will the wing oscillate as its free motion dies away?"
        }
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
    let hints = vec![
        format!(
            "Divide by m: {}, so 2p = b/m and ω0² = k/m.",
            describe::normalized_equation(a)
        ),
        s.p_step(),
        "The roots −p ± √(p² − ω0²) are complex when p² < ω0² (underdamped), equal when p² = ω0² (critical), real when p² > ω0² (overdamped); with b = 0 the wing is undamped.".to_string(),
    ];
    let solution = format!("{}\n{}", s.p_step(), case_sentence(s));
    let right = Category::from_case(a.case());
    let slipped = case_of(s.slipped_p(), a.omega0_sq);
    let mut traps = Vec::new();
    if slipped != right {
        traps.push(Trap {
            answer: Answer::Category(slipped),
            explanation: format!(
                "With p = b/m = {} you would get {}; but p = b/(2m) = {}.",
                num(s.slipped_p()),
                slipped.label(),
                s.p
            ),
            misconception: Some(Misconception::BOverMForP),
        });
    }
    (prompt, Answer::Category(right), hints, solution, traps)
}

pub(super) fn roots(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let [r1, r2] = a.roots.shown;
    let ask_text = match ask(v) {
        0 => "Find both roots of its characteristic equation.",
        1 => "Write down the auxiliary equation of the unforced motion and solve it.",
        _ => "Find the values of r for which x = e^(rt) solves the unforced equation.",
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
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
    let mut traps = Vec::new();
    if a.p > 0.0 {
        // The sign slip: +p ± √(p² − ω0²).
        traps.push(named(
            &[-r1.re, r1.im, -r2.re, r2.im],
            Misconception::Sign,
            "Check the sign: the roots of r² + 2pr + ω0² are −p ± √(p² − ω0²), and with p > 0 their real parts are negative.",
        ));
        let q = s.slipped_p();
        let d = num_complex::Complex64::new(q.mul_add(q, -a.omega0_sq), 0.0).sqrt();
        let (w1, w2) = (-q + d, -q - d);
        traps.push(named(
            &[w1.re, w1.im, w2.re, w2.im],
            Misconception::BOverMForP,
            format!(
                "Those are the roots with p = b/m; the equation divided by m is r² + (b/m)r + k/m, so p = b/(2m) = {}.",
                s.p
            ),
        ));
    }
    (
        prompt,
        numbers(&[r1.re, r1.im, r2.re, r2.im]),
        hints,
        solution,
        traps,
    )
}

pub(super) fn damped_frequency(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let ask_text = match ask(v) {
        0 => {
            "Find the damped frequency ω_d of its free (transient) motion in s⁻¹, or type none if the free motion does not oscillate."
        }
        1 => {
            "The wing is displaced and released. Find the angular frequency ω_d of the resulting damped oscillations (none if it does not oscillate)."
        }
        _ => {
            "Find the quasi-frequency ω_d of the transient x_c(t), in rad/s, or type none if x_c does not oscillate."
        }
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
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
        traps.push(named(
            &[a.omega0],
            Misconception::NaturalForDamped,
            "That is ω0, the natural frequency; the damping slows the free oscillation to ω_d = √(ω0² − p²).",
        ));
        let q = s.slipped_p();
        if a.omega0_sq > q * q && a.damped_frequency.is_some() {
            traps.push(named(
                &[q.mul_add(-q, a.omega0_sq).sqrt()],
                Misconception::BOverMForP,
                format!(
                    "That is √(ω0² − (b/m)²): p is b/(2m) = {}, half of b/m.",
                    s.p
                ),
            ));
        }
    }
    if let Some(wr) = a.resonance.omega_r().filter(|_| a.p > 0.0) {
        traps.push(trap(
            &[wr],
            "That is ω_r = √(ω0² − 2p²), where the driven amplitude peaks; ω_d = √(ω0² − p²) is the free oscillation's.",
        ));
    }
    (prompt, answer, hints, solution, traps)
}

pub(super) fn resonant_frequency(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let wr_sq = (-2.0 * a.p).mul_add(a.p, a.omega0_sq);
    let ask_text = match ask(v) {
        0 => {
            "At what drive frequency ω_r (s⁻¹) is the steady-state amplitude largest? Type none if A(ω) has no peak at any ω > 0."
        }
        1 => {
            "Find the practical resonance frequency ω_r: the value of ω that maximises the amplitude of the steady-state response (none if there is no such ω > 0)."
        }
        _ => {
            "The drive frequency ω can be varied. For what ω > 0 are the forced oscillations largest? Type none if the amplitude only falls as ω grows."
        }
    };
    let intro = match (v / 3) % 3 {
        0 => format!(
            "{}, driven by a force of amplitude F0 = {} N.",
            s.wing(),
            s.f0
        ),
        1 => format!(
            "A wing section (m = {} kg, b = {} kg/s, k = {} N/m) is driven by a periodic force F0 cos(ωt) with F0 = {} N.",
            s.m, s.b, s.k, s.f0
        ),
        _ => format!(
            "The forced motion of a wing section satisfies {}·x'' + {}·x' + {}·x = {} cos(ωt) (m = {} kg).",
            s.m, s.b, s.k, s.f0, s.m
        ),
    };
    let prompt = format!("{intro}\n{ask_text}");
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
    let mut traps = vec![named(
        &[a.omega0],
        Misconception::NaturalForResonant,
        "That is ω0; with damping the amplitude peaks lower, at ω_r = √(ω0² − 2p²).",
    )];
    if let Some(wd) = a.damped_frequency {
        traps.push(named(
            &[wd],
            Misconception::DampedForResonant,
            "That is the damped frequency ω_d = √(ω0² − p²) of the free motion; the driven peak is at √(ω0² − 2p²).",
        ));
    }
    let q = s.slipped_p();
    let slipped = q.mul_add(-2.0 * q, a.omega0_sq);
    if slipped > 0.0 && a.p > 0.0 {
        traps.push(named(
            &[slipped.sqrt()],
            Misconception::BOverMForP,
            format!("That is √(ω0² − 2(b/m)²): p is b/(2m) = {}.", s.p),
        ));
    }
    (prompt, answer, hints, solution, traps)
}

/// |p(iω)| with p = b/m in place of b/(2m).
fn slipped_abs(s: &Sheet) -> f64 {
    let a = s.a;
    crate::model::response::p_of_i_omega(s.slipped_p(), a.omega0_sq, a.params.omega).norm()
}

pub(super) fn amplitude(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let (re, im, abs) = s.p_of_i_omega();
    let amp = a.amplitude().unwrap_or(f64::NAN);
    let ask_text = match ask(v) {
        0 => format!(
            "Find the amplitude A of its steady-state response at ω = {} s⁻¹, in m.",
            s.w
        ),
        1 => format!(
            "The particular integral has the form A cos({}t − φ). Find A, in m.",
            s.w
        ),
        // With no damper the free motion never dies away: ask for the forced part.
        _ if a.params.damping == 0.0 => format!(
            "With no damper the free motion never dies away; the forced part of the motion oscillates at ω = {} rad/s. Find the amplitude of these forced oscillations, in m.",
            s.w
        ),
        _ => format!(
            "After the transient has died away the wing oscillates at ω = {} rad/s. Find the amplitude of these forced oscillations, in m.",
            s.w
        ),
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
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
    let mut traps = vec![
        named(
            &[a.params.force / abs],
            Misconception::ForgotMass,
            "That is F0/|p(iω)|: divide the equation by m first, so the drive is F0/m.",
        ),
        named(
            &[a.params.force / a.params.stiffness / abs],
            Misconception::ForgotMass,
            "That is (F0/k)/|p(iω)|: after dividing by m the drive is F0/m, not F0/k.",
        ),
    ];
    if a.p > 0.0 {
        traps.push(named(
            &[a.force_per_mass.abs() / slipped_abs(s)],
            Misconception::BOverMForP,
            format!(
                "That uses p = b/m; with p = b/(2m) = {} the imaginary part of p(iω) is 2pω = b·ω/m.",
                s.p
            ),
        ));
    }
    (prompt, numbers(&[amp]), hints, solution, traps)
}

pub(super) fn phase(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let (re, im, _) = s.p_of_i_omega();
    let phi = a.phase().unwrap_or(f64::NAN);
    let ask_text = match ask(v) {
        0 => format!(
            "By what angle φ does its steady-state response lag the drive at ω = {} s⁻¹?",
            s.w
        ),
        1 => format!(
            "The steady-state response is A cos({}t − φ) with 0 ≤ φ ≤ π. Find the phase lag φ.",
            s.w
        ),
        _ => format!(
            "Find the phase angle φ by which the displacement lags behind the driving force at ω = {} rad/s.",
            s.w
        ),
    };
    let prompt = format!("{}\n{ask_text}", s.intro(v));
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
        traps.push(named(
            &[naive],
            Misconception::ArctanQuadrant,
            "That is arctan(2pω/(ω0² − ω²)), which goes negative once ω passes ω0: the lag is arg p(iω), in [0, π], so add π.",
        ));
    }
    if phi > 0.0 {
        traps.push(named(
            &[phi.to_degrees()],
            Misconception::DegreesRadians,
            "That is the right angle in degrees: write deg after it (angles without a unit are radians).",
        ));
        traps.push(named(
            &[-phi],
            Misconception::PhaseLead,
            "That is a lead: the response lags the drive, x_p = A cos(ωt − φ) with φ between 0 and π.",
        ));
    }
    if a.p > 0.0 {
        let slipped = crate::model::response::phase_at(s.slipped_p(), a.omega0_sq, a.params.omega);
        traps.push(named(
            &[slipped],
            Misconception::BOverMForP,
            format!(
                "That uses p = b/m; 2pω = (b/m)·ω with p = b/(2m) = {}.",
                s.p
            ),
        ));
    }
    (prompt, numbers(&[phi]), hints, solution, traps)
}

/// Fewest significant figures (4 to 9) with which the numbers a student works from —
/// x_p's amplitude and phase and the basis rates — give c1 and c2 within half the
/// tolerance.
fn constants_digits(a: &crate::model::Analysis) -> usize {
    let r = |x: f64, d: usize| format::sig(x, d).parse::<f64>().unwrap_or(x);
    let (amp, phi) = (a.amplitude().unwrap_or(0.0), a.phase().unwrap_or(0.0));
    let w = a.params.omega;
    let floor = 0.1 * a.c1.abs().max(a.c2.abs());
    for d in 4..=9 {
        let (ar, pr) = (r(amp, d), r(phi, d));
        let xp0 = ar * pr.cos();
        let vp0 = ar * w * pr.sin();
        let (y0, y1) = (a.params.x0 - xp0, a.params.v0 - vp0);
        let basis = match a.complementary {
            Complementary::Underdamped { p, omega_d } => Complementary::Underdamped {
                p: r(p, d),
                omega_d: r(omega_d, d),
            },
            Complementary::Critical { p } => Complementary::Critical { p: r(p, d) },
            Complementary::Overdamped { r1, r2 } => Complementary::Overdamped {
                r1: r(r1, d),
                r2: r(r2, d),
            },
            Complementary::Undamped { omega0 } => Complementary::Undamped {
                omega0: r(omega0, d),
            },
            other => other,
        };
        let (c1, c2) = basis.constants(y0, y1);
        let ok = |x: f64, e: f64| (x - e).abs() <= 0.5 * TOLERANCE * e.abs().max(floor);
        if ok(c1, a.c1) && ok(c2, a.c2) {
            return d;
        }
    }
    9
}

pub(super) fn constants(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let (xp0, vp0) = a.particular_start;
    let (y0, y1) = (difference(a.params.x0, xp0), difference(a.params.v0, vp0));
    let d = constants_digits(a);
    let n = |x: f64| format::sig(x, d);
    let (basis, equations) = match a.complementary {
        Complementary::Underdamped { p, omega_d } => (
            format!("p = {} and ω_d = {}", n(p), n(omega_d)),
            "x_c(0) = c1 and x_c'(0) = −p·c1 + ω_d·c2.",
        ),
        Complementary::Critical { p } => (
            format!("p = {}", n(p)),
            "x_c(0) = c1 and x_c'(0) = c2 − p·c1.",
        ),
        Complementary::Overdamped { r1, r2 } => (
            format!("r1 = {} and r2 = {}", n(r1), n(r2)),
            "x_c(0) = c1 + c2 and x_c'(0) = r1·c1 + r2·c2.",
        ),
        Complementary::Undamped { omega0 } => (
            format!("ω0 = {}", n(omega0)),
            "x_c(0) = c1 and x_c'(0) = ω0·c2.",
        ),
        Complementary::FreeMass => (String::new(), "x_c(0) = c1 and x_c'(0) = c2."),
    };
    let xp = match (a.amplitude(), a.phase()) {
        (Some(amp), Some(phi)) if phi != 0.0 => {
            format!("{} cos({}t - {})", n(amp), exact(a.params.omega), n(phi))
        }
        (Some(amp), _) => format!("{} cos({}t)", n(amp), exact(a.params.omega)),
        _ => describe::particular(a),
    };
    let start = match ask(v) {
        0 => format!(
            "{} It starts from x(0) = {} m and x'(0) = {} m/s.",
            s.intro(v),
            s.x0,
            s.v0
        ),
        1 => format!(
            "{} Initially x = {} m and dx/dt = {} m/s.",
            s.intro(v),
            s.x0,
            s.v0
        ),
        _ => format!(
            "{} At t = 0 the wing is at x(0) = {} m moving with x'(0) = {} m/s.",
            s.intro(v),
            s.x0,
            s.v0
        ),
    };
    let prompt = format!(
        "{start}\nIts particular solution is x_p(t) = {xp}. Write the transient as x_c = {}, with {}. Find c1 and c2.",
        describe::complementary_form(a),
        basis
    );
    let hints = vec![
        "X = x_p + x_c, so x_c(0) = x(0) − x_p(0) and x_c'(0) = x'(0) − x_p'(0).".to_string(),
        format!(
            "x_p(0) = {} and x_p'(0) = {}, so x_c(0) = {} and x_c'(0) = {}.",
            n(xp0),
            n(vp0),
            n(y0),
            n(y1)
        ),
        format!("In this basis {equations} Solve for c1 and c2."),
    ];
    let solution = format!(
        "x_c(0) = {} = {}, x_c'(0) = {} = {}\n{}\nc1 = {}, c2 = {}\nX(t) = {}",
        minus(&s.x0, xp0),
        n(y0),
        minus(&s.v0, vp0),
        n(y1),
        equations,
        num(a.c1),
        num(a.c2),
        describe::general_solution(a)
    );
    let (c0, c0v) = a.complementary.constants(a.params.x0, a.params.v0);
    let traps = vec![
        named(
            &[c0, c0v],
            Misconception::InitialConditionsOnCf,
            "Those constants fit x(0) and x'(0) with x_c alone: subtract x_p(0) and x_p'(0) first, since X = x_p + x_c.",
        ),
        named(
            &[a.c2, a.c1],
            Misconception::SwappedConstants,
            "Those are c2, c1: c1 multiplies the first basis function and c2 the second.",
        ),
    ];
    (prompt, numbers(&[a.c1, a.c2]), hints, solution, traps)
}

pub(super) fn quality_factor(s: &Sheet, v: usize) -> Parts {
    let a = s.a;
    let q = a.quality_factor.unwrap_or(f64::NAN);
    let ask_text = match ask(v) {
        0 => "Find its quality factor Q.",
        1 => "Find the Q factor of the system, Q = ω0/(2p), where 2p = b/m.",
        _ => "How sharp is its resonance? Find the quality factor Q.",
    };
    let prompt = format!("{}\n{ask_text}", s.free_intro(v));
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
    let traps = vec![
        trap(
            &[a.omega0 / a.p],
            "That is ω0/p: Q = ω0/(2p), with 2p = b/m.",
        ),
        named(
            &[a.omega0 / (2.0 * s.slipped_p())],
            Misconception::BOverMForP,
            format!("That uses p = b/m; p = b/(2m) = {}.", s.p),
        ),
    ];
    (prompt, numbers(&[q]), hints, solution, traps)
}

pub(super) fn steady_state(s: &Sheet, v: usize) -> Parts {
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
    let ask_text = match ask(v) {
        0 => {
            "Long after the start, which part of X(t) = x_p + x_c is left? Give the amplitude A (m) and angular frequency ω (s⁻¹) of the motion that remains, as A, ω."
        }
        1 => {
            "Describe the motion for large t: give the amplitude A (m) and angular frequency ω (s⁻¹) of the steady-state oscillation, as A, ω."
        }
        _ => {
            "What motion survives once the transient has died away? Give its amplitude A in m and its angular frequency ω in rad/s, as A, ω."
        }
    };
    let prompt = format!(
        "{} It starts from x(0) = {} m and x'(0) = {} m/s.\n{ask_text}",
        s.intro(v),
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
        .map(|t| format!(" (|x_c| stays under 1% of A after {} s)", num(t)))
        .unwrap_or_default();
    let (re, im, _) = s.p_of_i_omega();
    let solution = format!(
        "x_c = {} dies away{}; x_p = {} is what remains.\n{}\np(iω) = (ω0² − ω²) + i·2pω = {}, |p(iω)| = {}\nA = (F0/m)/|p(iω)| = {}/{} = {} m, at ω = {} s⁻¹.",
        describe::complementary(a),
        settle,
        describe::particular(a),
        s.p_step(),
        format::complex(num_complex::Complex64::new(re, im), 4),
        num(abs),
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
    traps.push(named(
        &[a.params.force / abs, omega],
        Misconception::ForgotMass,
        "That amplitude is F0/|p(iω)|: divide the equation by m first, so the drive is F0/m.",
    ));
    (prompt, numbers(&[amp, omega]), hints, solution, traps)
}
