//! The regime table: every lesson, printed as `resonance lesson N --print` prints it, in
//! the regimes where floating point, rounding for display and wording written for one
//! wing meet another, and in a sweep of b through critical damping. Each regime is
//! checked against an independent method: the settling time against a Runge–Kutta
//! integration of the equation itself, the plot range against a dense scan of X(t).

use resonance::lessons;
use resonance::model::{Analysis, Curves, DampingCase, Params, SETUPS, Window};
use resonance::plain::{self, Layout};

/// Airplane W with some values changed.
fn wing(f: impl Fn(&mut Params)) -> Params {
    let mut p = Params::airplane_w();
    f(&mut p);
    p
}

/// The regimes of the table: (name, parameters).
fn regimes() -> Vec<(String, Params)> {
    let mut v: Vec<(String, Params)> = vec![
        ("Airplane W".into(), Params::airplane_w()),
        ("b = 5399".into(), wing(|p| p.damping = 5399.0)),
        ("b = 5399.99".into(), wing(|p| p.damping = 5399.99)),
        ("b = 5400".into(), wing(|p| p.damping = 5400.0)),
        ("b = 5400.01".into(), wing(|p| p.damping = 5400.01)),
        (
            // ω0 = √2 is irrational, and ω defaults to it.
            "m = 1, k = 2, b = 2".into(),
            Params {
                mass: 1.0,
                stiffness: 2.0,
                damping: 2.0,
                omega: Params::default_omega(1.0, 2.0, 2.0),
                ..Params::airplane_w()
            },
        ),
        (
            "beats".into(),
            wing(|p| {
                p.damping = 0.0;
                p.omega = 2.9
            }),
        ),
        (
            "pure resonance".into(),
            wing(|p| {
                p.damping = 0.0;
                p.omega = 3.0
            }),
        ),
        ("b = 3000".into(), wing(|p| p.damping = 3000.0)),
        (
            "b = 3818".into(),
            wing(|p| {
                p.damping = 3818.0;
                p.omega = Params::default_omega(900.0, 8100.0, 3818.0)
            }),
        ),
        (
            "no spring".into(),
            wing(|p| {
                p.stiffness = 0.0;
                p.omega = Params::default_omega(900.0, 0.0, 1800.0)
            }),
        ),
        (
            "no spring, ω = 2".into(),
            wing(|p| {
                p.stiffness = 0.0;
                p.omega = 2.0
            }),
        ),
        ("no force".into(), wing(|p| p.force = 0.0)),
        (
            "slow build-up".into(),
            wing(|p| {
                p.damping = 1.0;
                p.omega = Params::default_omega(900.0, 8100.0, 1.0)
            }),
        ),
        ("ω > ω0".into(), wing(|p| p.omega = 4.0)),
        // 628 cycles in the window, drawn as a band whose bound turns faster than the
        // plot's samples: the largest |X| must come from X, not the samples.
        ("ω = 700, a band".into(), wing(|p| p.omega = 700.0)),
        (
            "overdamped, started".into(),
            wing(|p| {
                p.damping = 20000.0;
                p.x0 = 0.2;
                p.v0 = -1.0
            }),
        ),
        (
            "undamped, ω = 0".into(),
            wing(|p| {
                p.damping = 0.0;
                p.omega = 0.0
            }),
        ),
        (
            "negative force".into(),
            wing(|p| {
                p.force = -1800.0;
                p.x0 = 0.1
            }),
        ),
    ];
    for s in &SETUPS {
        v.push((s.name.to_string(), s.params));
    }
    v.extend(sweep());
    v
}

/// b/b_crit from 0.99 to 1.01 in 21 steps.
fn sweep() -> Vec<(String, Params)> {
    (0..21)
        .map(|i| {
            let ratio = 0.99 + 0.001 * i as f64;
            (
                format!("b/b_crit = {ratio:.3}"),
                wing(|p| {
                    p.damping = 5400.0 * ratio;
                    p.omega = 3.0
                }),
            )
        })
        .collect()
}

/// Every lesson as `lesson N --print --width 100` prints it.
fn printed(a: &Analysis, c: &Curves) -> Vec<String> {
    let ls = lessons::builtin().unwrap();
    let layout = Layout {
        width: 100,
        ascii: false,
    };
    (0..ls.len())
        .map(|i| plain::lesson(&ls, i, a, c, layout).unwrap())
        .collect()
}

/// The numbers written in a text: digits with an optional point and exponent.
fn numbers(text: &str) -> Vec<f64> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let starts = chars[i].is_ascii_digit() && (i == 0 || !chars[i - 1].is_alphanumeric());
        if !starts {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
            j += 1;
        }
        if j + 1 < chars.len()
            && chars[j] == 'e'
            && (chars[j + 1] == '-' || chars[j + 1].is_ascii_digit())
        {
            j += 2;
            while j < chars.len() && chars[j].is_ascii_digit() {
                j += 1;
            }
        }
        let s: String = chars[i..j].iter().collect();
        if let Ok(v) = s.trim_end_matches('.').parse::<f64>() {
            out.push(v);
        }
        i = j.max(i + 1);
    }
    out
}

/// No printed value is rounding left over, and "none" never stands for a number with a
/// unit, in any lesson as printed (its text, its figures in words and its checkpoint).
#[test]
fn no_printed_value_is_only_rounding_or_none() {
    // Every regime of this table has m, k, b, F0 and ω of size 1e-3 or more, so every
    // quantity the lessons derive (A, ω0, p, the constants, times) is far above 1e-10 in
    // its unit; a printed value below 1e-10 is rounding left over from a quantity that is
    // zero. The audit's regimes (extreme scales among them) are read for "none" only.
    let table = regimes().into_iter().map(|r| (r, true));
    let audit = resonance::model::regimes::audit()
        .into_iter()
        .map(|(n, p)| ((n.to_string(), p), false));
    for ((name, params), small_is_rounding) in table.chain(audit) {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for (i, text) in printed(&a, &c).iter().enumerate() {
            if small_is_rounding {
                for v in numbers(text) {
                    assert!(
                        v == 0.0 || v.abs() >= 1e-10,
                        "{name}, lesson {}: {v:e} is only rounding:\n{text}",
                        i + 1
                    );
                }
            }
            let flat = text.replace('\n', " ");
            for unit in [
                "s⁻¹", "s⁻²", "m", "m/s", "dB", "J", "W", "s", "N", "kg/s", "rad", "°",
            ] {
                assert!(
                    !flat.contains(&format!("none {unit} "))
                        && !flat.contains(&format!("none {unit}.")),
                    "{name}, lesson {}: none {unit}\n{text}",
                    i + 1
                );
            }
        }
    }
}

/// x_p by hand, for the check: (F0/m)·cos(ωt − φ)/|p(iω)|.
fn particular(params: &Params, t: f64) -> f64 {
    let p = params.damping / (2.0 * params.mass);
    let w0sq = params.stiffness / params.mass;
    let w = params.omega;
    let (re, im) = (w0sq - w * w, 2.0 * p * w);
    params.force / params.mass / re.hypot(im) * (w * t - im.atan2(re)).cos()
}

/// The last time |x_c| ≥ 1% of A, by integrating m·x'' + b·x' + k·x = F0·cos ωt with
/// fourth-order Runge–Kutta and subtracting x_p: no formula of the tutor's is used.
fn brute_settling(params: &Params, t_max: f64) -> f64 {
    let p = params.damping / (2.0 * params.mass);
    let w0sq = params.stiffness / params.mass;
    let w = params.omega;
    let amp = params.force.abs() / params.mass / (w0sq - w * w).hypot(2.0 * p * w);
    let target = 0.01 * amp;
    let rate = w.max(w0sq.sqrt()).max(2.0 * p);
    let h = (0.02 / rate).min(t_max / 20000.0);
    let f = |t: f64, x: f64, v: f64| {
        (params.force * (w * t).cos() - params.damping * v - params.stiffness * x) / params.mass
    };
    let (mut t, mut x, mut v) = (0.0, params.x0, params.v0);
    let mut last = 0.0;
    while t < t_max {
        let (k1x, k1v) = (v, f(t, x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            f(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            f(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, f(t + h, x + h * k3x, v + h * k3v));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t += h;
        if (x - particular(params, t)).abs() >= target {
            last = t;
        }
    }
    last
}

#[test]
fn settling_time_matches_an_integration_and_is_continuous_across_critical() {
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        let Some(ts) = a.settling_time else { continue };
        if params.stiffness == 0.0 || ts > 1000.0 {
            // No spring: x_c keeps a constant; a slow build-up: too long to integrate here.
            continue;
        }
        let brute = brute_settling(&params, 2.0 * ts.max(1.0));
        assert!(
            (ts - brute).abs() <= 0.01 * brute.max(1e-3),
            "{name}: settling time {ts} against {brute} by integration"
        );
    }
    let times: Vec<f64> = sweep()
        .iter()
        .map(|(_, p)| Analysis::new(p).settling_time.unwrap())
        .collect();
    for pair in times.windows(2) {
        // b changes by 0.1% a step: the time may change by a few percent, never jump.
        assert!(
            (pair[0] - pair[1]).abs() <= 0.03 * pair[0],
            "settling times jump: {times:?}"
        );
    }
    // Within a hundredth of a kg/s of critical, the same time to the digit shown.
    let near: Vec<String> = [5399.99, 5400.0, 5400.01]
        .iter()
        .map(|&b| {
            let a = Analysis::new(&wing(|p| {
                p.damping = b;
                p.omega = 3.0
            }));
            format!("{:.3}", a.settling_time.unwrap())
        })
        .collect();
    assert!(near.iter().all(|s| s == &near[0]), "{near:?}");
}

#[test]
fn every_plotted_value_is_inside_the_range_and_the_envelope_touches() {
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        // An independent dense scan of |X| over the window.
        let n = 20_000;
        let scanned = (0..=n)
            .map(|i| a.x(c.t_end * i as f64 / n as f64).abs())
            .fold(0.0, f64::max);
        assert!(
            c.x_max >= scanned * (1.0 - 1e-9),
            "{name}: range ±{} below the largest |X| {scanned}",
            c.x_max
        );
        let stated = c.largest.map_or(0.0, |p| p.1);
        assert!(
            stated >= scanned * (1.0 - 1e-6),
            "{name}: stated {stated}, scanned {scanned}"
        );
        for &(_, y) in c
            .displacement
            .iter()
            .chain(&c.particular)
            .chain(&c.envelope)
        {
            assert!(y.abs() <= c.x_max, "{name}: {y} outside ±{}", c.x_max);
        }
        // The envelope is on or above |x_c| everywhere and touches it.
        if !c.envelope.is_empty() {
            let mut gap_min = f64::INFINITY;
            let top = c.envelope.iter().map(|p| p.1).fold(0.0, f64::max);
            for &(t, e) in &c.envelope {
                let xc = a.transient(t).0.abs();
                assert!(
                    e >= xc * (1.0 - 1e-9) - 1e-12 * c.x_max,
                    "{name}: envelope {e} under |x_c| = {xc} at t = {t}"
                );
                gap_min = gap_min.min(e - xc);
            }
            assert!(
                gap_min <= 1e-3 * top.max(f64::MIN_POSITIVE),
                "{name}: the envelope never touches |x_c| (closest {gap_min})"
            );
        }
        // The printed range holds the printed largest |X|.
        let text = printed(&a, &c)[8].clone();
        let flat = text.replace('\n', " ");
        if let (Some(range), Some(largest)) = (
            after(&flat, "Up: displacement from "),
            after(&flat, "The largest |X| on the plot is "),
        ) {
            let hi = numbers(&range).get(1).copied().unwrap_or(0.0);
            let big = numbers(&largest).first().copied().unwrap_or(0.0);
            assert!(big <= hi, "{name}: largest {big} beyond the range {hi}");
        }
    }
}

/// The text after `marker`, up to 60 characters.
fn after(text: &str, marker: &str) -> Option<String> {
    let i = text.find(marker)? + marker.len();
    Some(text[i..].chars().take(60).collect())
}

#[test]
fn the_windows_show_the_behaviour() {
    let beats = Analysis::new(&wing(|p| {
        p.damping = 0.0;
        p.omega = 2.9
    }));
    let c = Curves::new(&beats);
    let beat = std::f64::consts::TAU / 0.1;
    assert!(
        c.t_end >= beat * (1.0 - 1e-9),
        "{} of a {beat} s beat",
        c.t_end
    );
    assert!(matches!(c.window, Window::Beat { .. }));
    let slow = Analysis::new(&wing(|p| {
        p.damping = 1.0;
        p.omega = Params::default_omega(900.0, 8100.0, 1.0)
    }));
    let c = Curves::new(&slow);
    // The window holds the whole build-up, to the settling time and past it.
    let ts = slow.settling_time.unwrap();
    assert!(c.t_end >= ts, "{} s of a {ts} s build-up", c.t_end);
    assert!(c.banded.is_some());
    let nine = printed(&slow, &c)[8].replace('\n', " ");
    assert!(nine.contains("drawn as the band it sweeps out"), "{nine}");
    // The band reaches A by the end of the window.
    let end = c
        .displacement
        .iter()
        .rev()
        .take(20)
        .map(|p| p.1.abs())
        .fold(0.0, f64::max);
    assert!(end >= 0.98 * slow.amplitude().unwrap(), "{end}");
}

/// Sentences that are true only in some regimes: (words, where they may appear).
type Rule = (&'static str, fn(&Analysis, &Curves) -> bool);

#[test]
fn no_sentence_appears_where_it_is_false() {
    let rules: &[Rule] = &[
        ("a little below ω0", |_, _| false),
        ("just below ω0", |a, _| {
            a.resonance
                .omega_r()
                .is_some_and(|w| 1.0 - w / a.omega0 < 0.01)
        }),
        ("the dots are the steady state", |a, _| {
            a.p > 0.0 && a.params.stiffness > 0.0 && !a.unbounded()
        }),
        ("on the steady state", |a, _| a.settling_time.is_some()),
        ("the spring already holds up", |a, _| {
            a.params.stiffness > 0.0
        }),
        ("Verdict: no resonant peak", |a, _| a.p > 0.0),
        ("dies away to rest", |a, _| a.c1 != 0.0 || a.c2 != 0.0),
        ("the free motion dies away", |a, _| {
            a.c1 != 0.0 || a.c2 != 0.0
        }),
        ("carries the memory of how it started", |a, _| {
            a.c1 != 0.0 || a.c2 != 0.0 || a.params.force != 0.0
        }),
        ("ζ = p/ω0 = 1 says", |a, _| {
            a.case() == DampingCase::CriticallyDamped
        }),
        ("r² + 6 r + 9 = 0", |a, _| {
            a.case() == DampingCase::CriticallyDamped
        }),
        ("Here ω = ω0", |a, _| a.at_omega0()),
        ("because ω is above ω0", |a, _| {
            !a.at_omega0() && a.params.omega > a.omega0
        }),
        ("because ω is below ω0", |a, _| {
            !a.at_omega0() && a.params.omega < a.omega0
        }),
        ("Heavily damped (no peak)", |_, _| false),
    ];
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        for (i, text) in printed(&a, &c).iter().enumerate() {
            let flat = text.replace('\n', " ");
            for (words, allowed) in rules {
                assert!(
                    !flat.contains(words) || allowed(&a, &c),
                    "{name}, lesson {}: {words:?} is false here:\n{text}",
                    i + 1
                );
            }
        }
    }
    let heavy = Analysis::new(&SETUPS[4].params);
    assert_eq!(heavy.case(), DampingCase::Underdamped);
    assert!(SETUPS[4].name.contains("nderdamped"), "{}", SETUPS[4].name);
}

#[test]
fn the_hand_route_agrees_with_the_polar_form() {
    // x_p = a·cos ωt + b·sin ωt read back from lesson 6's own numbers, against x_p(t).
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        let five = printed(&a, &c)[5].replace('\n', " ");
        let Some(form) = after(&five, "/N = ") else {
            continue;
        };
        let Some((cos, sin)) = resonance::describe::rationalised(&a) else {
            panic!("{name}: lesson 6 shows a hand route without a bounded x_p");
        };
        // The first term printed is the cosine's unless its coefficient is 0.
        let form = form.split("  ").next().unwrap_or("").to_string();
        let first = if form.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '−')
            && form.find("cos(").unwrap_or(usize::MAX) < form.find("sin(").unwrap_or(usize::MAX)
        {
            cos
        } else {
            sin
        };
        let printed_first = numbers(&form)[0];
        assert!(
            (printed_first - first.abs()).abs() <= 1e-3 * cos.abs().max(sin.abs()),
            "{name}: {form}"
        );
        for t in [0.0, 0.3, 1.7, 4.2] {
            let w = params.omega;
            let hand = cos * (w * t).cos() + sin * (w * t).sin();
            let polar = particular(&params, t);
            assert!(
                (hand - polar).abs() <= 1e-12 * a.amplitude().unwrap(),
                "{name} at {t}: {hand} vs {polar}"
            );
        }
    }
}

/// The trial function's C and D as lesson 5 prints them ("so C = 0.125 m and D = 0.3307
/// m"), put back into the equation: m·x'' + b·x' + k·x − F0·cos ωt, with the derivatives
/// by central differences, is rounding only; and √(C² + D²) is the polar form's A.
#[test]
fn the_trial_lesson_s_c_and_d_solve_the_equation() {
    let mut checked = 0;
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        let text = printed(&a, &c)[4].replace('\n', " ");
        let (Some(cc), Some(dd)) = (after(&text, "so C = "), after(&text, "m and D = ")) else {
            continue;
        };
        let (cc, dd) = (numbers(&cc)[0], numbers(&dd)[0]);
        let sign = |s: &str, v: f64| if s.starts_with('−') { -v } else { v };
        let cc = sign(&after(&text, "so C = ").unwrap_or_default(), cc);
        let dd = sign(&after(&text, "m and D = ").unwrap_or_default(), dd);
        let w = params.omega;
        let x = |t: f64| cc * (w * t).cos() + dd * (w * t).sin();
        let h = 1e-4 / w.max(1.0);
        let scale = params.force.abs();
        for t in [0.2, 1.1, 3.7] {
            let v = (x(t + h) - x(t - h)) / (2.0 * h);
            let acc = (x(t + h) - 2.0 * x(t) + x(t - h)) / (h * h);
            let r = params.mass * acc + params.damping * v + params.stiffness * x(t)
                - params.force * (w * t).cos();
            // Four printed figures: the residual is a few parts in 10⁴ of F0.
            assert!(
                r.abs() <= 2e-3 * scale,
                "{name}: C = {cc}, D = {dd}: {r} at {t}"
            );
        }
        let amp = a.amplitude().unwrap();
        assert!(
            (cc.hypot(dd) / amp - 1.0).abs() < 2e-3,
            "{name}: {cc}, {dd}, A = {amp}"
        );
        checked += 1;
    }
    assert!(checked > 10, "{checked}");
}

/// Lesson 6's hand route as printed at 80 columns: from "The same answer by hand" to the
/// paragraph after it.
fn hand_route(params: Params) -> String {
    let a = Analysis::new(&params);
    let c = Curves::new(&a);
    let ls = lessons::builtin().unwrap();
    let layout = Layout {
        width: 80,
        ascii: false,
    };
    let text = plain::lesson(&ls, 5, &a, &c, layout).unwrap();
    let start = text.find("The same answer by hand").unwrap();
    let end = text[start..]
        .find("Try this")
        .map_or(text.len(), |i| start + i);
    text[start..end].trim_end().to_string()
}

#[test]
fn snapshot_the_hand_route_for_airplane_w_and_above_omega0() {
    insta::with_settings!({
        snapshot_path => "../../snapshots",
        prepend_module_to_snapshot => false,
        omit_expression => true,
    }, {
        insta::assert_snapshot!("lesson06_hand_route_airplane_w", hand_route(Params::airplane_w()));
        insta::assert_snapshot!(
            "lesson06_hand_route_above_omega0",
            hand_route(wing(|p| p.omega = 4.0))
        );
    });
}

/// Lesson 12's sentence on settling and damping, checked by the tutor's own definition
/// (the last time |x_c| reaches 1% of A) with the equation integrated by RK4: Airplane
/// W at ω = √7 settles fastest with b just over 4200 kg/s, not at critical damping, and
/// its settling time does not fall steadily as b rises.
#[test]
fn the_settling_sentence_holds_by_the_tutors_own_definition() {
    let ten = printed(
        &Analysis::new(&Params::airplane_w()),
        &Curves::new(&Analysis::new(&Params::airplane_w())),
    )[11]
        .replace('\n', " ");
    let said = after(&ten, "settles fastest with b just over ").expect("the sentence");
    let said = numbers(&said);
    let (b_best, t_best, t_crit) = (said[0], said[2], said[3]);
    let at = |b: f64| {
        let p = wing(|p| p.damping = b);
        brute_settling(&p, 8.0)
    };
    // Just over the stated b the settling time is the stated one, just under it a
    // swing more is left above the line, and critical damping is slower.
    assert!(
        (at(b_best + 1.0) - t_best).abs() < 0.01,
        "{}",
        at(b_best + 1.0)
    );
    assert!(at(b_best - 1.0) > t_best + 0.3, "{}", at(b_best - 1.0));
    assert!((at(5400.0) - t_crit).abs() < 0.005, "{}", at(5400.0));
    // Nowhere between b = 3000 and critical does it settle faster (a scan by the tutor's
    // settling time, 10 kg/s apart, each point checked against the integration).
    for i in 0..=240 {
        let b = 3000.0 + 10.0 * f64::from(i);
        let ts = Analysis::new(&wing(|p| p.damping = b))
            .settling_time
            .unwrap();
        assert!(ts >= t_best - 0.005, "b = {b}: {ts} s");
    }
    // It rises between 3000 and 3600 kg/s although the envelope shrinks faster.
    assert!(at(3600.0) > at(3000.0));
}

/// Past critical damping the settling time grows with b, as lesson 12 says.
#[test]
fn overdamped_wings_settle_more_slowly_with_more_damping() {
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        if a.case() != DampingCase::Overdamped
            || params.stiffness == 0.0
            || a.settling_time.is_none()
        {
            continue;
        }
        let more = Analysis::new(&Params {
            damping: params.damping * 1.2,
            ..params
        });
        assert!(
            more.settling_time > a.settling_time,
            "{name}: {:?} then {:?}",
            a.settling_time,
            more.settling_time
        );
    }
}

/// √(ω0² − 2p²) in lesson 7 can be followed from the printed numbers: the difference of
/// the two printed values gives the printed ω_r (b = 3818 kg/s, just under the edge of
/// the peak, printed √(9 − 8.999) = 0.02443 before).
#[test]
fn the_printed_working_of_omega_r_can_be_followed() {
    let mut seen = 0;
    for (name, params) in regimes() {
        let a = Analysis::new(&params);
        let c = Curves::new(&a);
        let six = printed(&a, &c)[6].replace('\n', " ");
        let Some(working) = after(&six, "ω_r = √(ω0² − 2p²) = √(") else {
            continue;
        };
        let n = numbers(&working);
        let (w0sq, two_p_sq, omega_r) = (n[0], n[1], n[2]);
        let followed = (w0sq - two_p_sq).sqrt();
        assert!(
            (followed - omega_r).abs() <= 1e-3 * omega_r,
            "{name}: √({w0sq} − {two_p_sq}) = {followed}, printed {omega_r}"
        );
        seen += 1;
    }
    assert!(seen >= 5, "{seen}");
}
