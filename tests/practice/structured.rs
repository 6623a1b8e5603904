//! Questions in parts: every template's key earns full marks, and hand-marked student
//! transcripts get, code by code, the marks an examiner following the scheme would give
//! (the expected answers worked out by hand from the wing's numbers, not by the
//! templates' formulas).

use resonance::model::Params;
use resonance::practice::{Rng, StructuredQuestion, Topic, structured_for, structured_on};

fn paper(topic: Topic, i: u64) -> StructuredQuestion {
    structured_on(topic, &mut Rng::for_item(0x5EED, i)).expect("a structured topic")
}

/// A student's answers to one question and the examiner's marks for them.
struct Transcript {
    name: &'static str,
    /// One a part; "" leaves it blank.
    answers: &'static [&'static str],
    /// Each part's codes, as the examiner writes them.
    codes: &'static [&'static str],
    total: u32,
    /// The parts marked on the student's own earlier answers, with the parts followed:
    /// ("d", "ac").
    ft: &'static [(&'static str, &'static str)],
    /// Misconceptions named: (part, id).
    named: &'static [(&'static str, &'static str)],
}

fn examine(q: &StructuredQuestion, t: &Transcript) {
    assert_eq!(t.answers.len(), q.parts.len(), "{}", t.name);
    let answers: Vec<Option<&str>> = t.answers.iter().map(|a| Some(*a)).collect();
    let m = q.mark(&answers);
    let sheet: Vec<String> = m
        .parts
        .iter()
        .map(|p| format!("({}) {} — {}", p.label, p.codes_line(), p.feedback))
        .collect();
    let sheet = sheet.join("\n");
    for (p, want) in m.parts.iter().zip(t.codes) {
        assert_eq!(&p.codes_line(), want, "{} ({}):\n{sheet}", t.name, p.label);
        // No A or dM mark without the mark it needs.
        let part = &q.parts[(p.label as u8 - b'a') as usize];
        for (i, c) in p.codes.iter().enumerate() {
            if c.earned
                && let Some(j) = part.scheme[i].needs
            {
                assert!(p.codes[j].earned, "{}: {} without its M", t.name, c.code);
            }
        }
        let ft =
            t.ft.iter()
                .find(|(label, _)| label.starts_with(p.label))
                .map(|(_, from)| from.chars().collect::<Vec<char>>())
                .unwrap_or_default();
        assert_eq!(
            p.ft_from, ft,
            "{} ({}) follows through from:\n{sheet}",
            t.name, p.label
        );
        assert_eq!(p.ft, !ft.is_empty(), "{} ({})", t.name, p.label);
        if !ft.is_empty() {
            assert!(
                p.feedback.contains("Follow-through from your ("),
                "{}",
                p.feedback
            );
        }
        let named = t
            .named
            .iter()
            .find(|(label, _)| label.starts_with(p.label))
            .map(|(_, id)| *id);
        assert_eq!(
            p.misconception.map(|m| m.id()),
            named,
            "{} ({}) misconception:\n{sheet}",
            t.name,
            p.label
        );
        // The sheet names every mark withheld.
        for (s, c) in part.scheme.iter().zip(&p.codes).filter(|(_, c)| !c.earned) {
            if p.given.is_some() && p.verdict.id() != "unreadable" {
                assert!(
                    p.feedback
                        .contains(&format!("Withheld {}: {}", s.code(), c.earned_by)),
                    "{}",
                    p.feedback
                );
            }
        }
    }
    assert_eq!(m.awarded, t.total, "{} total:\n{sheet}", t.name);
    assert_eq!(m.marks, q.marks());
}

#[test]
fn every_template_has_three_to_six_parts_six_to_fifteen_marks_and_a_key_worth_full_marks() {
    for t in Topic::STRUCTURED {
        for i in 0..12 {
            let q = paper(t, i);
            assert!(
                (3..=6).contains(&q.parts.len()),
                "{}: {} parts",
                t.id(),
                q.parts.len()
            );
            assert!(
                (6..=15).contains(&q.marks()),
                "{}: {} marks",
                t.id(),
                q.marks()
            );
            let keys: Vec<String> = q.parts.iter().map(|p| p.key_typed()).collect();
            let answers: Vec<Option<&str>> = keys.iter().map(|k| Some(k.as_str())).collect();
            let m = q.mark(&answers);
            for p in &m.parts {
                assert_eq!(
                    p.awarded,
                    p.marks,
                    "{} {i} ({}): {}\n{}",
                    t.id(),
                    p.label,
                    p.feedback,
                    q.stem
                );
                assert!(!p.ft);
            }
            assert_eq!(m.awarded, q.marks());
        }
    }
}

/// Airplane W driven at ω = 2 from x(0) = 0.1, x'(0) = 0: p = 1, ω0 = 3, ω_d = 2√2. The
/// trial C cos 2t + D sin 2t gives 4500C + 3600D = 1800 and −3600C + 4500D = 0, so C =
/// 10/41, D = 8/41; A = √164/41 = 0.31235. With the true CF, x(0) = 0.1 gives
/// A = 0.1 − 10/41 = −0.143902 and x'(0) = 0 gives 2√2·B = A − 16/41, B = −0.188848.
fn airplane_trial() -> StructuredQuestion {
    let p = Params {
        omega: 2.0,
        x0: 0.1,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperTrialIvp, &p, 0, 0.0).expect("a template")
}

const TRIAL_IVP: &[Transcript] = &[
    Transcript {
        name: "all right, as the student writes it",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "x = e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.2439cos(2t) + 0.1951sin(2t)",
            "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(-0.1439cos(2.828t) - 0.1888sin(2.828t))",
            "0.3123, 2",
        ],
        codes: &["M1 A1", "B1 M1 A1 A1", "B1", "M1 dM1 A1", "B1 B1"],
        total: 12,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "ω0 for ω_d in the CF, carried correctly through (c) and (d)",
        answers: &[
            "e^(-t)(A cos(3t) + B sin(3t))",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "e^(-t)(A cos(3t) + B sin(3t)) + 0.2439cos(2t) + 0.1951sin(2t)",
            // Their CF: A = −0.143902, 3B = A − 16/41, B = −0.178049.
            "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(-0.1439cos(3t) - 0.1780sin(3t))",
            "0.3123, 2",
        ],
        codes: &["M1 A0", "B1 M1 A1 A1", "B1ft", "M1 dM1 A0", "B1 B1"],
        total: 10,
        ft: &[("c", "a"), ("d", "c")],
        named: &[("a", "natural_for_damped")],
    },
    Transcript {
        name: "ω0 for ω_d in amplitude-phase form, carried through in the usual one",
        answers: &[
            "A e^(-t) cos(3t - B)",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "e^(-t)(C cos(3t) + D sin(3t)) + 0.2439cos(2t) + 0.1951sin(2t)",
            "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(-0.1439cos(3t) - 0.1780sin(3t))",
            "0.3123, 2",
        ],
        codes: &["M1 A0", "B1 M1 A1 A1", "B1ft", "M1 dM1 A0", "B1 B1"],
        total: 10,
        ft: &[("c", "a"), ("d", "c")],
        named: &[("a", "natural_for_damped")],
    },
    Transcript {
        name: "b/m for p in the CF, carried through",
        answers: &[
            // p = 2: roots −2 ± √5 i.
            "e^(-2t)(A cos(2.236t) + B sin(2.236t))",
            "10/41 cos(2t) + 8/41 sin(2t)",
            "e^(-2t)(A cos(2.236t) + B sin(2.236t)) + 10/41 cos(2t) + 8/41 sin(2t)",
            // A = −0.143902; −2A + √5 B + 16/41 = 0, B = (2A − 16/41)/√5 = −0.303235.
            "10/41 cos(2t) + 8/41 sin(2t) + e^(-2t)(-0.1439cos(2.236t) - 0.3032sin(2.236t))",
            "0.3123, 2",
        ],
        codes: &["M1 A0", "B1 M1 A1 A1", "B1ft", "M1 dM1 A0", "B1 B1"],
        total: 10,
        ft: &[("c", "a"), ("d", "c")],
        named: &[("a", "b_over_m_for_p")],
    },
    Transcript {
        name: "the initial conditions applied to the CF alone",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.2439cos(2t) + 0.1951sin(2t)",
            // x_c(0) = 0.1, x_c'(0) = 0: A = 0.1, B = 0.1/(2√2) = 0.035355.
            "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(0.1cos(2.828t) + 0.03536sin(2.828t))",
            "0.3123, 2",
        ],
        codes: &["M1 A1", "B1 M1 A1 A1", "B1", "M0 dM0 A0", "B1 B1"],
        total: 9,
        ft: &[],
        named: &[("d", "initial_conditions_on_cf")],
    },
    Transcript {
        name: "the PI not differentiated for x'(0)",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.2439cos(2t) + 0.1951sin(2t)",
            // A = −0.143902, then −A + 2√2B = 0: B = −0.050877.
            "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(-0.1439cos(2.828t) - 0.05088sin(2.828t))",
            "0.3123, 2",
        ],
        codes: &["M1 A1", "B1 M1 A1 A1", "B1", "M1 dM0 A0", "B1 B1"],
        total: 10,
        ft: &[],
        named: &[("d", "pi_not_differentiated")],
    },
    Transcript {
        name: "a sign slip in the sin equation, followed through",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.2439cos(2t) - 0.1951sin(2t)",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.2439cos(2t) - 0.1951sin(2t)",
            // A = −0.143902; −A + 2√2B − 16/41 = 0: B = (A + 16/41)/(2√2) = 0.087095.
            "0.2439cos(2t) - 0.1951sin(2t) + e^(-t)(-0.1439cos(2.828t) + 0.08710sin(2.828t))",
            "0.3123, 2",
        ],
        codes: &["M1 A1", "B1 M1 A1 A0", "B1ft", "M1 dM1 A0", "B1 B1"],
        total: 10,
        ft: &[("c", "b"), ("d", "c")],
        named: &[("b", "phase_lead")],
    },
    Transcript {
        name: "a trial with one term only",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            // 4500C = 1800 from a cos-only trial.
            "0.4cos(2t)",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.4cos(2t)",
            // A = 0.1 − 0.4 = −0.3, −A + 2√2B = 0: B = −0.106066.
            "0.4cos(2t) + e^(-t)(-0.3cos(2.828t) - 0.1061sin(2.828t))",
            "0.4, 2",
        ],
        codes: &["M1 A1", "B0 M0 A0 A0", "B1ft", "M1 dM1 A0", "B1 B1ft"],
        total: 7,
        ft: &[("c", "b"), ("d", "c"), ("e", "b")],
        named: &[("b", "one_trial_term")],
    },
    Transcript {
        name: "real roots for complex ones",
        answers: &[
            "A e^(-t) + B e^(-9t)",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "A e^(-t) + B e^(-9t) + 0.2439cos(2t) + 0.1951sin(2t)",
            "",
            "0.3123, 2",
        ],
        codes: &["M0 A0", "B1 M1 A1 A1", "B1ft", "M0 dM0 A0", "B1 B1"],
        total: 7,
        ft: &[("c", "a")],
        named: &[("a", "real_roots_for_complex")],
    },
    Transcript {
        name: "one arbitrary constant in the general solution",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.2439cos(2t) + 0.1951sin(2t)",
            "A e^(-t)cos(2.828t) + 0.2439cos(2t) + 0.1951sin(2t)",
            "0.2439cos(2t) + 0.1951sin(2t) + e^(-t)(-0.1439cos(2.828t) - 0.1888sin(2.828t))",
            "0.3123, 2",
        ],
        codes: &["M1 A1", "B1 M1 A1 A1", "B0", "M1 dM1 A1", "B1 B1"],
        total: 11,
        ft: &[],
        named: &[("c", "constant_count")],
    },
    Transcript {
        name: "the transient's frequency for large t, a rounding slip in C",
        answers: &[
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.2475cos(2t) + 0.1951sin(2t)",
            "",
            "",
            "0.3123, 2.828",
        ],
        codes: &["M1 A1", "B1 M1 A0 A1", "B0", "M0 dM0 A0", "B0 B1"],
        total: 6,
        ft: &[],
        named: &[],
    },
];

#[test]
fn trial_and_initial_values_transcripts_get_the_examiners_marks() {
    let q = airplane_trial();
    for t in TRIAL_IVP {
        examine(&q, t);
    }
}

/// Airplane W (p = 1, ω0 = 3, F0/m = 2) at ω = 2: p(2i) = 5 + 4i, C = 2/(5 + 4i) =
/// (10 − 8i)/41, x_p = (10/41)cos 2t + (8/41)sin 2t = 0.31235 cos(2t − 0.67474). At
/// ω = 5: p(5i) = −16 + 10i, A = 2/√356 = 0.10600, φ = π − atan(10/16) = 2.58299.
fn airplane_erf() -> StructuredQuestion {
    let p = Params {
        omega: 2.0,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperErf, &p, 0, 5.0).expect("a template")
}

const ERF: &[Transcript] = &[
    Transcript {
        name: "erf: all right",
        answers: &[
            "5 + 4i",
            "0.2439 - 0.1951i",
            "0.3123cos(2t - 0.6747)",
            "0.106",
            "2.583",
        ],
        codes: &["M1 A1", "M1 A1", "M1 A1", "M1 A1", "M1 A1"],
        total: 10,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "erf: (iω)² taken as +ω², carried through",
        // p = 13 + 4i, C = 2/(13 + 4i) = (26 − 8i)/185, x_p = 0.14054cos 2t + 0.04324sin 2t.
        answers: &[
            "13 + 4i",
            "0.1405 - 0.04324i",
            "0.1405cos(2t) + 0.04324sin(2t)",
            "0.106",
            "2.583",
        ],
        codes: &["M1 A0", "M1 A1ft", "M1 A1ft", "M1 A1", "M1 A1"],
        total: 9,
        ft: &[("b", "a"), ("c", "b")],
        named: &[],
    },
    Transcript {
        name: "erf: F0 for F0/m in the ERF, and again at the new ω",
        // C = 1800/(5 + 4i) = 219.51 − 175.61i; A = 1800/√356 = 95.399.
        answers: &[
            "5 + 4i",
            "219.5 - 175.6i",
            "219.5cos(2t) + 175.6sin(2t)",
            "95.4",
            "2.583",
        ],
        codes: &["M1 A1", "M1 A0", "M1 A1ft", "M1 A0", "M1 A1"],
        total: 8,
        ft: &[("c", "b")],
        named: &[("b", "forgot_mass"), ("d", "forgot_mass")],
    },
    Transcript {
        name: "erf: a lead for the lag, and arctan without the +π",
        answers: &[
            "5 + 4i",
            "0.2439 - 0.1951i",
            "0.3123cos(2t + 0.6747)",
            "0.106",
            "-0.5586",
        ],
        codes: &["M1 A1", "M1 A1", "M1 A0", "M1 A1", "M1 A0"],
        total: 8,
        ft: &[],
        named: &[("c", "phase_lead"), ("e", "arctan_quadrant")],
    },
    Transcript {
        name: "erf: blank, wrong, right, unreadable, degrees",
        answers: &["", "1 + i", "0.3123cos(2t - 0.6747)", "fast", "148deg"],
        codes: &["M0 A0", "M0 A0", "M1 A1", "M0 A0", "M1 A1"],
        total: 4,
        ft: &[],
        named: &[],
    },
];

#[test]
fn exponential_response_transcripts_get_the_examiners_marks() {
    let q = airplane_erf();
    for t in ERF {
        examine(&q, t);
    }
}

/// m = 900, k = 8100 (ω0 = 3), b = 0, F0 = 108 at ω = 3: x_p = t(C cos 3t + D sin 3t)
/// gives 6(D cos 3t − C sin 3t) = 0.12 cos 3t, so C = 0, D = 0.02; 0.5 m is reached at
/// t = 0.5/0.02 = 25 s.
fn pure_resonance() -> StructuredQuestion {
    let p = Params {
        damping: 0.0,
        force: 108.0,
        omega: 3.0,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperPureResonance, &p, 0, 0.5).expect("a template")
}

const PURE_RESONANCE: &[Transcript] = &[
    Transcript {
        name: "resonance: all right",
        answers: &[
            "A cos(3t) + B sin(3t)",
            "0.02t sin(3t)",
            "A cos(3t) + B sin(3t) + 0.02t sin(3t)",
            "0.02",
            "25",
        ],
        codes: &["M1 A1", "B1 M1 A1", "B1", "B1", "M1 A1"],
        total: 9,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "resonance: the plain trial, no factor t",
        answers: &[
            "A cos(3t) + B sin(3t)",
            "0.02sin(3t)",
            "A cos(3t) + B sin(3t) + 0.02sin(3t)",
            "0.02",
            "25",
        ],
        codes: &["M1 A1", "B0 M0 A0", "B1ft", "B1", "M1 A1"],
        total: 6,
        ft: &[("c", "b")],
        named: &[("b", "no_t_factor")],
    },
    Transcript {
        name: "resonance: F0 for F0/m, carried to the rate and the time",
        // F0/(2ω0) = 18; 0.5/18 = 0.027778 s.
        answers: &[
            "A cos(3t) + B sin(3t)",
            "18t sin(3t)",
            "A cos(3t) + B sin(3t) + 18t sin(3t)",
            "18",
            "0.02778",
        ],
        codes: &["M1 A1", "B1 M1 A0", "B1ft", "B1ft", "M1 A1ft"],
        total: 8,
        ft: &[("c", "b"), ("d", "b"), ("e", "d")],
        named: &[("b", "forgot_mass")],
    },
    Transcript {
        name: "resonance: a wrong rate in (d) carried to (e)",
        answers: &[
            "A cos(3t) + B sin(3t)",
            "0.02t sin(3t)",
            "A cos(3t) + B sin(3t) + 0.02t sin(3t)",
            "0.04",
            "12.5",
        ],
        codes: &["M1 A1", "B1 M1 A1", "B1", "B0", "M1 A1ft"],
        total: 8,
        ft: &[("e", "d")],
        named: &[],
    },
    Transcript {
        name: "resonance: t cos for t sin, the right size",
        answers: &[
            "A cos(3t) + B sin(3t)",
            "0.02t cos(3t)",
            "A cos(3t) + B sin(3t) + 0.02t cos(3t)",
            "0.02",
            "25",
        ],
        codes: &["M1 A1", "B1 M1 A0", "B1ft", "B1", "M1 A1"],
        total: 8,
        ft: &[("c", "b")],
        named: &[],
    },
];

#[test]
fn pure_resonance_transcripts_get_the_examiners_marks() {
    let q = pure_resonance();
    for t in PURE_RESONANCE {
        examine(&q, t);
    }
}

/// Airplane W's m, b, k (p = 1, ω_d = 2√2) with F0 = 81 constant: x_e = 81/8100 = 0.01,
/// x = 0.01 − e^(−t)(0.01 cos 2√2t + (0.01/2√2) sin 2√2t), first at rest at
/// t = π/(2√2) = 1.11072 s.
fn constant_load() -> StructuredQuestion {
    let p = Params {
        force: 81.0,
        omega: 0.0,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperConstantLoad, &p, 0, 0.0).expect("a template")
}

const CONSTANT_LOAD: &[Transcript] = &[
    Transcript {
        name: "load: all right",
        answers: &[
            "0.01",
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.01 - e^(-t)(0.01cos(2.828t) + 0.003536sin(2.828t))",
            "1.111",
        ],
        codes: &["M1 A1", "M1 A1", "M1 dM1 A1", "M1 A1"],
        total: 9,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "load: F0/m for the equilibrium, carried through",
        // 0.09 − e^(−t)(0.09 cos + 0.031820 sin): the same first rest.
        answers: &[
            "0.09",
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.09 - e^(-t)(0.09cos(2.828t) + 0.03182sin(2.828t))",
            "1.111",
        ],
        codes: &["M0 A0", "M1 A1", "M1 dM1 A0", "M1 A1"],
        total: 6,
        ft: &[("c", "a")],
        named: &[("a", "forgot_mass")],
    },
    Transcript {
        name: "load: ω0 for ω_d, carried to the first rest",
        // x = 0.01 − e^(−t)(0.01 cos 3t + 0.003333 sin 3t): x' ∝ e^(−t) sin 3t, at rest
        // at π/3 = 1.0472.
        answers: &[
            "0.01",
            "e^(-t)(A cos(3t) + B sin(3t))",
            "0.01 - e^(-t)(0.01cos(3t) + 0.003333sin(3t))",
            "1.047",
        ],
        codes: &["M1 A1", "M1 A0", "M1 dM1 A0", "M1 A1ft"],
        total: 7,
        ft: &[("c", "b"), ("d", "c")],
        named: &[("b", "natural_for_damped")],
    },
    Transcript {
        name: "load: a whole period for the first rest",
        answers: &[
            "0.01",
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.01 - e^(-t)(0.01cos(2.828t) + 0.003536sin(2.828t))",
            "2.221",
        ],
        codes: &["M1 A1", "M1 A1", "M1 dM1 A1", "M1 A0"],
        total: 8,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "load: the initial conditions on the CF alone",
        // x_c(0) = 0, x_c'(0) = 0: the CF vanishes and x = 0.01 for all t.
        answers: &[
            "0.01",
            "e^(-t)(A cos(2.828t) + B sin(2.828t))",
            "0.01",
            "1.111",
        ],
        codes: &["M1 A1", "M1 A1", "M0 dM0 A0", "M1 A1"],
        total: 6,
        ft: &[],
        named: &[("c", "initial_conditions_on_cf")],
    },
];

#[test]
fn constant_load_transcripts_get_the_examiners_marks() {
    let q = constant_load();
    for t in CONSTANT_LOAD {
        examine(&q, t);
    }
}

/// m = 900, k = 8100: b_c = 2√(900·8100) = 5400. At b = 1800, b² − 4mk = −2.592e7,
/// p² − ω0² = −8, ζ = 1/3. At b = 3600, p = 2 and ω_d = √5 = 2.23607.
fn damping_design() -> StructuredQuestion {
    structured_for(Topic::PaperDampingDesign, &Params::airplane_w(), 0, 3600.0).expect("a template")
}

const DAMPING_DESIGN: &[Transcript] = &[
    Transcript {
        name: "design: all right",
        answers: &["-2.592e7, underdamped", "5400", "0, 5400", "2.236"],
        codes: &["M1 A1", "M1 A1", "B1 B1", "M1 A1"],
        total: 8,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "design: the case with no reason",
        answers: &["underdamped", "5400", "0, 5400", "2.236"],
        codes: &["M0 A0", "M1 A1", "B1 B1", "M1 A1"],
        total: 6,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "design: ζ for the reason; b/m = ω0 for critical, carried to the range",
        answers: &["0.3333, under", "2700", "0, 2700", "2.236"],
        codes: &["M1 A1", "M0 A0", "B1 B1ft", "M1 A1"],
        total: 6,
        ft: &[("c", "b")],
        named: &[("b", "b_over_m_for_p")],
    },
    Transcript {
        name: "design: the right reason, the wrong case",
        answers: &["-8, overdamped", "5400", "0, 5400", "2.236"],
        codes: &["M1 A0", "M1 A1", "B1 B1", "M1 A1"],
        total: 7,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "design: the reason in symbols, as a student writes it",
        answers: &["underdamped, since b^2 < 4mk", "5400", "0, 5400", "2.236"],
        codes: &["M1 A1", "M1 A1", "B1 B1", "M1 A1"],
        total: 8,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "design: a true reason, and the case it rules out",
        answers: &["overdamped, since b² < 4mk", "5400", "0, 5400", "2.236"],
        codes: &["M1 A0", "M1 A1", "B1 B1", "M1 A1"],
        total: 7,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "design: the right case for a false reason",
        answers: &["underdamped, since b² > 4mk", "5400", "0, 5400", "2.236"],
        codes: &["M0 A0", "M1 A1", "B1 B1", "M1 A1"],
        total: 6,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "design: ω0 for ω_d",
        answers: &["2.592e7, underdamped", "5400", "0, 5400", "3"],
        codes: &["M1 A1", "M1 A1", "B1 B1", "M0 A0"],
        total: 6,
        ft: &[],
        named: &[("d", "natural_for_damped")],
    },
];

#[test]
fn damping_design_transcripts_get_the_examiners_marks() {
    let q = damping_design();
    for t in DAMPING_DESIGN {
        examine(&q, t);
    }
}

/// Airplane W at ω = 2: A = 2/√41 = 0.31235; D = u² − 14u + 81, so β = −14 and
/// ω_r = √7 = 2.64575; A_max = 2/(2·√8) = 0.35355; the half-power width b/m = 2.
fn resonance_peak() -> StructuredQuestion {
    let p = Params {
        omega: 2.0,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperResonancePeak, &p, 0, 0.0).expect("a template")
}

const RESONANCE_PEAK: &[Transcript] = &[
    Transcript {
        name: "peak: all right",
        answers: &["0.3123", "-14, 2.646", "0.3536", "2"],
        codes: &["M1 A1", "M1 A1", "M1 A1", "M1 A1"],
        total: 8,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "peak: 2p² for 4p² in β, its vertex carried to A_max",
        // β = −16, ω² = 8: A = 2/√((9 − 8)² + 4·8) = 2/√33 = 0.34816.
        answers: &["0.3123", "-16, 2.828", "0.3482", "2"],
        codes: &["M1 A1", "M0 A0", "M1 A1ft", "M1 A1"],
        total: 6,
        ft: &[("c", "b")],
        named: &[("b", "damped_for_resonant")],
    },
    Transcript {
        name: "peak: ω0 for ω_r, carried",
        // A(3) = 2/6.
        answers: &["0.3123", "-14, 3", "0.3333", "2"],
        codes: &["M1 A1", "M1 A0", "M1 A1ft", "M1 A1"],
        total: 7,
        ft: &[("c", "b")],
        named: &[("b", "natural_for_resonant")],
    },
    Transcript {
        name: "peak: F0 for F0/m; p for the bandwidth",
        answers: &["281.1", "-14, 2.646", "0.3536", "1"],
        codes: &["M1 A0", "M1 A1", "M1 A1", "M0 A0"],
        total: 5,
        ft: &[],
        named: &[("a", "forgot_mass")],
    },
    Transcript {
        // The 3 dB points: |p(iω)|² = (ω² − 7)² + 32 = 64 at ω² = 7 ± √32, 2.3988 apart.
        name: "peak: the 3 dB bandwidth of A for the half-power bandwidth of P",
        answers: &["0.3123", "-14, 2.646", "0.3536", "2.399"],
        codes: &["M1 A1", "M1 A1", "M1 A1", "M0 A0"],
        total: 6,
        ft: &[],
        named: &[("d", "bandwidth_definition")],
    },
    Transcript {
        name: "peak: rounded too far",
        answers: &["0.3123", "-14, 2.646", "0.35", "2"],
        codes: &["M1 A1", "M1 A1", "M1 A0", "M1 A1"],
        total: 7,
        ft: &[],
        named: &[],
    },
];

#[test]
fn resonance_peak_transcripts_get_the_examiners_marks() {
    let q = resonance_peak();
    for t in RESONANCE_PEAK {
        examine(&q, t);
    }
}

/// Airplane W driven at ω0 = 3: A = 2/(2·1·3) = 1/3, E = π·1800·3/9 = 600π = 1884.96 J,
/// P = E·3/(2π) = 900 W, Q = π·8100/9/(600π) = 1.5.
fn energy() -> StructuredQuestion {
    let p = Params {
        omega: 3.0,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperEnergy, &p, 0, 0.0).expect("a template")
}

const ENERGY: &[Transcript] = &[
    Transcript {
        name: "energy: all right",
        answers: &["0.3333", "1885", "900", "1.5"],
        codes: &["M1 A1", "M1 A1", "M1 A1", "M1 A1"],
        total: 8,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "energy: F0 for F0/m, carried to E and P (Q does not depend on A)",
        // A = 300: E = π·1800·3·9e4 = 1.52681e9, P = 7.29e8.
        answers: &["300", "1.527e9", "7.29e8", "1.5"],
        codes: &["M1 A0", "M1 A1ft", "M1 A1ft", "M1 A1"],
        total: 7,
        ft: &[("b", "a"), ("c", "b")],
        named: &[("a", "forgot_mass")],
    },
    Transcript {
        name: "energy: 2π·b·ω·A², carried to P and Q",
        // E = 3769.9: P = 1800, Q = π·900/3769.9 = 0.75.
        answers: &["0.3333", "3770", "1800", "0.75"],
        codes: &["M1 A1", "M0 A0", "M1 A1ft", "M1 A1ft"],
        total: 6,
        ft: &[("c", "b"), ("d", "b")],
        named: &[("b", "missing_half")],
    },
    Transcript {
        name: "energy: Q without its 2π",
        answers: &["0.3333", "1885", "900", "0.2387"],
        codes: &["M1 A1", "M1 A1", "M1 A1", "M0 A0"],
        total: 6,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "energy: (a) left blank",
        answers: &["", "1885", "900", "1.5"],
        codes: &["M0 A0", "M1 A1", "M1 A1", "M1 A1"],
        total: 6,
        ft: &[],
        named: &[],
    },
];

#[test]
fn energy_transcripts_get_the_examiners_marks() {
    let q = energy();
    for t in ENERGY {
        examine(&q, t);
    }
}

/// Airplane W with F0 sin 2t: the trial gives 4500C + 3600D = 0 and −3600C + 4500D =
/// 1800, so C = −8/41 = −0.19512, D = 10/41 = 0.24390, A = √164/41 = 0.31235.
fn verify_trial() -> StructuredQuestion {
    let p = Params {
        omega: 2.0,
        ..Params::airplane_w()
    };
    structured_for(Topic::PaperVerifyTrial, &p, 0, 0.0).expect("a template")
}

const VERIFY_TRIAL: &[Transcript] = &[
    Transcript {
        name: "trial: all right",
        answers: &[
            "-0.1951, 0.2439",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) - 0.1951cos(2t) + 0.2439sin(2t)",
            "0.3123, 2",
        ],
        codes: &["M1 A1 A1", "M1 A1 B1", "B1 B1"],
        total: 8,
        ft: &[],
        named: &[],
    },
    Transcript {
        name: "trial: solved for a cosine drive, carried through",
        answers: &[
            "0.2439, 0.1951",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.2439cos(2t) + 0.1951sin(2t)",
            "0.3123, 2",
        ],
        codes: &["M0 A0 A0", "M1 A1 B1ft", "B1 B1"],
        total: 5,
        ft: &[("b", "a")],
        named: &[],
    },
    Transcript {
        name: "trial: C and D swapped, carried through",
        answers: &[
            "0.2439, -0.1951",
            "e^(-t)(A cos(2.828t) + B sin(2.828t)) + 0.2439cos(2t) - 0.1951sin(2t)",
            "0.3123, 2",
        ],
        codes: &["M1 A0 A0", "M1 A1 B1ft", "B1 B1"],
        total: 6,
        ft: &[("b", "a")],
        named: &[("a", "swapped_constants")],
    },
    Transcript {
        name: "trial: real roots in the general solution",
        answers: &[
            "-0.1951, 0.2439",
            "A e^(-t) + B e^(-9t) - 0.1951cos(2t) + 0.2439sin(2t)",
            "0.3123, 2",
        ],
        codes: &["M1 A1 A1", "M0 A0 B1", "B1 B1"],
        total: 6,
        ft: &[],
        named: &[("b", "real_roots_for_complex")],
    },
    Transcript {
        name: "trial: one arbitrary constant",
        answers: &[
            "-0.1951, 0.2439",
            "A e^(-t)cos(2.828t) - 0.1951cos(2t) + 0.2439sin(2t)",
            "0.3123, 2",
        ],
        codes: &["M1 A1 A1", "M1 A0 B0", "B1 B1"],
        total: 6,
        ft: &[],
        named: &[("b", "constant_count")],
    },
];

#[test]
fn given_trial_transcripts_get_the_examiners_marks() {
    let q = verify_trial();
    for t in VERIFY_TRIAL {
        examine(&q, t);
    }
}

#[test]
fn there_are_forty_hand_marked_transcripts_or_more() {
    let all = [
        TRIAL_IVP,
        ERF,
        PURE_RESONANCE,
        CONSTANT_LOAD,
        DAMPING_DESIGN,
        RESONANCE_PEAK,
        ENERGY,
        VERIFY_TRIAL,
    ];
    let n: usize = all.iter().map(|t| t.len()).sum();
    assert!(n >= 40, "{n}");
    // Right and wrong, and wrong but consistent: some transcripts follow through.
    let ft = all
        .iter()
        .flat_map(|t| t.iter())
        .filter(|t| !t.ft.is_empty())
        .count();
    assert!(ft >= 15, "{ft}");
}

// ---- A question in parts in a practice session, in an exam round, in the records ----

use resonance::practice::exam::{ExamKind, ExamRound};
use resonance::practice::records::schedule::{self, Grade};
use resonance::practice::{Item, Outcome, PracticeSession};
use std::time::{Duration, Instant};

fn session_on(q: StructuredQuestion) -> PracticeSession {
    let mut s = PracticeSession::new(1);
    s.set_item(Item::Structured(q));
    s
}

#[test]
fn in_practice_each_part_is_marked_on_enter_with_its_codes_and_the_marks_are_recorded() {
    let q = airplane_trial();
    let total = q.marks();
    let mut s = session_on(q);
    let answers = TRIAL_IVP[1].answers; // ω0 for ω_d, carried through
    for (i, a) in answers.iter().enumerate() {
        s.select_part(i);
        match s.submit(a) {
            Outcome::Part { mark } => {
                assert_eq!(mark.codes_line(), TRIAL_IVP[1].codes[i], "({})", mark.label);
            }
            other => panic!("{other:?}"),
        }
        // Nothing is counted until every part has an answer.
        if i + 1 < answers.len() {
            assert_eq!(s.records().get(Topic::PaperTrialIvp).attempts, 0);
        }
    }
    assert!(s.is_finished());
    let r = s.records().get(Topic::PaperTrialIvp);
    assert_eq!((r.attempts, r.marks, r.marks_out_of), (1, 10, total));
    assert_eq!(r.right_first_time, 0);
    assert_eq!(
        s.score().summary(),
        "0/1 right first time, 0 solved, 0 hints, 10/12 marks"
    );
    // Graded by the share of its marks: 10/12 is recalled well.
    assert_eq!(
        s.take_grades(),
        vec![(Topic::PaperTrialIvp, Grade::of_marks(10, 12, false))]
    );
    // The misconception the marking named in (a) is handed on once.
    assert_eq!(
        s.take_misconceptions(),
        vec![resonance::practice::Misconception::NaturalForDamped]
    );
}

#[test]
fn a_part_answered_again_is_re_marked_but_the_record_keeps_the_first_answers() {
    let mut s = session_on(airplane_erf());
    s.select_part(0);
    assert!(matches!(s.submit("13 + 4i"), Outcome::Part { .. }));
    // (b) on their p(iω): follow-through.
    s.select_part(1);
    let Outcome::Part { mark } = s.submit("0.1405 - 0.04324i") else {
        panic!("a part")
    };
    assert_eq!((mark.codes_line().as_str(), mark.ft), ("M1 A1ft", true));
    assert!(
        mark.feedback.contains("Follow-through from your (a)"),
        "{}",
        mark.feedback
    );
    // (a) put right: (b) no longer follows from it, so it is marked on the key alone.
    s.select_part(0);
    let Outcome::Part { mark } = s.submit("5 + 4i") else {
        panic!("a part")
    };
    assert_eq!(mark.codes_line(), "M1 A1");
    let now = s.part_marks().expect("in parts");
    assert_eq!(now.parts[1].codes_line(), "M0 A0");
    assert!(!now.parts[1].ft);
    for (i, a) in ["0.3123cos(2t - 0.6747)", "0.106", "2.583"]
        .iter()
        .enumerate()
    {
        s.select_part(i + 2);
        s.submit(a);
    }
    // The record counts the first answers: (a) M1 A0, (b) M1 A1ft, the rest right.
    assert_eq!(s.records().get(Topic::PaperErf).marks, 9);
    // Unreadable input to a part is not counted and names the form.
    s.select_part(3);
    match s.submit("banana") {
        Outcome::Unreadable { message } => assert!(!message.is_empty()),
        other => panic!("{other:?}"),
    }
}

#[test]
fn hints_and_worked_solutions_are_per_part() {
    let q = airplane_trial();
    let hint_b = q.parts[1].question.hints[0].clone();
    let solution_c = q.parts[2].question.solution.clone();
    let mut s = session_on(q);
    s.select_part(1);
    assert_eq!(s.hint(), Some(hint_b.as_str()));
    assert_eq!(s.hints_shown().len(), 1);
    s.select_part(0);
    assert!(s.hints_shown().is_empty(), "each part its own hints");
    assert_eq!(s.solution(), None);
    s.select_part(2);
    assert_eq!(s.reveal(), solution_c);
    assert_eq!(s.solution(), Some(solution_c.as_str()));
    assert_eq!(s.score().hints_used, 1);
    // Moving on counts what was done: nothing answered, (c) given up.
    s.next_question();
    let r = s.records().get(Topic::PaperTrialIvp);
    assert_eq!(
        (r.attempts, r.marks, r.marks_out_of, r.hints_used),
        (1, 0, 12, 1)
    );
}

#[test]
fn an_exam_round_marks_nothing_until_the_end_and_scores_in_marks() {
    let t0 = Instant::now();
    let q = airplane_trial();
    let single = resonance::practice::question_at(4, 0);
    let mut exam = ExamRound::from_items(
        4,
        vec![Item::Single(single.clone()), Item::Structured(q)],
        Some(Duration::from_secs(900)),
        t0,
    )
    .expect("a round");
    exam.answer(&single.answer_text(), t0).expect("taken");
    assert!(exam.advance());
    assert_eq!((exam.position(), exam.part()), (1, 0));
    for a in TRIAL_IVP[1].answers {
        exam.answer(a, t0).expect("taken as typed");
        exam.advance();
    }
    // A unit of the wrong kind is taken as typed; only unreadable text is refused.
    exam.select_part(4);
    assert!(exam.answer("fast", t0).is_err());
    exam.answer("0.3123, 2", t0).expect("taken");
    assert!(exam.result().is_none());
    let result = exam.finish(t0 + Duration::from_secs(600)).clone();
    assert_eq!((result.awarded, result.out_of), (2 + 10, 2 + 12));
    assert_eq!(result.summary(), "12/14 marks (86%) in 10:00");
    let parts = result.marks[1].parts.as_ref().expect("in parts");
    let codes: Vec<String> = parts.parts.iter().map(|p| p.codes_line()).collect();
    assert_eq!(codes, TRIAL_IVP[1].codes);
    let r = exam.take_unsaved().get(Topic::PaperTrialIvp);
    assert_eq!((r.attempts, r.marks, r.marks_out_of), (1, 10, 12));
}

#[test]
fn a_mixed_round_sets_short_questions_then_questions_in_parts() {
    let t0 = Instant::now();
    for seed in 0..6 {
        let round = ExamRound::of_kind(seed, 6, ExamKind::Mixed, None, t0);
        let kinds: Vec<bool> = round
            .items()
            .iter()
            .map(|i| matches!(i, Item::Structured(_)))
            .collect();
        assert_eq!(
            kinds,
            [false, false, false, false, true, true],
            "seed {seed}"
        );
        let only = ExamRound::of_kind(seed, 4, ExamKind::Structured, None, t0);
        assert!(
            only.items()
                .iter()
                .all(|i| matches!(i, Item::Structured(_)))
        );
        let short = ExamRound::of_kind(seed, 4, ExamKind::Short, None, t0);
        assert!(short.items().iter().all(|i| matches!(i, Item::Single(_))));
    }
}

#[test]
fn the_review_grades_a_question_in_parts_by_the_share_of_its_marks() {
    let t0 = chrono::Utc::now();
    let after = |g: Grade| schedule::review(None, g, t0).due - t0;
    // Most marks are recalled as a right answer is; half as one after help; few as wrong.
    assert_eq!(
        after(Grade::of_marks(11, 12, false)),
        after(Grade::RightFirstTime)
    );
    assert_eq!(
        after(Grade::of_marks(6, 12, false)),
        after(Grade::RightAfterHelp)
    );
    assert_eq!(
        after(Grade::of_marks(11, 12, true)),
        after(Grade::RightAfterHelp)
    );
    assert_eq!(after(Grade::of_marks(2, 12, false)), after(Grade::Wrong));
    assert!(after(Grade::of_marks(11, 12, false)) > after(Grade::of_marks(2, 12, false)));
}

#[test]
fn mastery_of_a_topic_in_parts_follows_its_marks() {
    use resonance::practice::TopicRecord;
    let record = |marks, out_of| TopicRecord {
        attempts: 2,
        marks,
        marks_out_of: out_of,
        ..Default::default()
    };
    // Two questions of 12 marks: 22 gained stands well above 8, though neither pair
    // had a question with every mark.
    assert!(record(22, 24).mastery() > 0.8);
    assert!(record(8, 24).mastery() < 0.4);
    assert!(record(22, 24).mastery() > record(8, 24).mastery());
}

// ---- Properties: every key right, no answer panics ----

use proptest::prelude::*;

/// Answers built from pieces a student might type, keys cut and spliced among them.
fn scrawl() -> impl Strategy<Value = String> {
    let piece = prop_oneof![
        Just("e^(-t)".to_string()),
        Just("(A cos(3t) + B sin(3t))".to_string()),
        Just("t sin(2t)".to_string()),
        Just(" + ".to_string()),
        Just(" - ".to_string()),
        Just("0.35".to_string()),
        Just("1e308".to_string()),
        Just("-0".to_string()),
        Just("i".to_string()),
        Just(", ".to_string()),
        Just("under".to_string()),
        Just("A".to_string()),
        Just("c1".to_string()),
        Just("/0".to_string()),
        Just("sqrt(-1)".to_string()),
        Just("ln(0)".to_string()),
        Just("3a)".to_string()),
        "[ -~]{0,12}",
    ];
    prop::collection::vec(piece, 0..6).prop_map(|v| v.concat())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Whatever wing a template draws, each part's key, typed, earns every mark, with no
    /// follow-through needed.
    #[test]
    fn every_part_s_key_is_marked_right(topic in 0..Topic::STRUCTURED.len(), i in 0u64..1_000_000) {
        let t = Topic::STRUCTURED[topic];
        let q = structured_on(t, &mut Rng::for_item(0x9A9E5, i)).expect("a template");
        let keys: Vec<String> = q.parts.iter().map(|p| p.key_typed()).collect();
        let answers: Vec<Option<&str>> = keys.iter().map(|k| Some(k.as_str())).collect();
        let m = q.mark(&answers);
        for p in &m.parts {
            prop_assert_eq!(p.awarded, p.marks, "{} ({}): {}\n{}", t.id(), p.label, p.feedback, q.stem);
            prop_assert!(!p.ft);
        }
    }

    /// No answer, to any part, panics; marks never exceed a part's, and no A or dM mark
    /// is given without the mark it needs.
    #[test]
    fn no_answer_panics_and_no_a_mark_comes_without_its_m(
        topic in 0..Topic::STRUCTURED.len(),
        i in 0u64..1_000_000,
        typed in prop::collection::vec(scrawl(), 6),
        keep in prop::collection::vec(any::<bool>(), 6),
    ) {
        let t = Topic::STRUCTURED[topic];
        let q = structured_on(t, &mut Rng::for_item(0xBAD, i)).expect("a template");
        // Some parts keep their key, so later parts follow through from wrong ones.
        let answers: Vec<String> = q
            .parts
            .iter()
            .enumerate()
            .map(|(k, p)| if keep[k] { p.key_typed() } else { typed[k].clone() })
            .collect();
        let given: Vec<Option<&str>> = answers.iter().map(|a| Some(a.as_str())).collect();
        let m = q.mark(&given);
        prop_assert!(m.awarded <= m.marks);
        for (p, part) in m.parts.iter().zip(&q.parts) {
            prop_assert!(p.awarded <= p.marks);
            prop_assert_eq!(p.codes.len(), part.scheme.len());
            for (c, s) in p.codes.iter().zip(&part.scheme) {
                if c.earned && let Some(j) = s.needs {
                    prop_assert!(p.codes[j].earned, "{}: {} without its M", t.id(), c.code);
                }
            }
            prop_assert!(!p.feedback.is_empty());
        }
        for (k, a) in answers.iter().enumerate() {
            let _ = q.readable(k, a);
            let _ = q.read_part(k, a);
        }
    }
}
