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
        named: &[("d", "ic_on_cf_alone")],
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
        named: &[("b", "one_term_trial")],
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
        named: &[("b", "no_resonance_factor")],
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
        named: &[("c", "ic_on_cf_alone")],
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
        named: &[],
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
