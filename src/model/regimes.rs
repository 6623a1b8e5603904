//! The regimes every figure and every sentence is checked in: the setups, the edges of
//! each damping case, the drive at the frequencies that matter, the degenerate wings (no
//! spring, no damper, no drive, a still drive) and extreme scales. One list, so a check
//! of the words, of the labels or of the numbers covers the same ground as the others,
//! and a regime added here reaches them all.

use super::{Params, SETUPS};

/// Each regime with a short name (the setups by their own), no two alike.
pub fn audit() -> Vec<(&'static str, Params)> {
    let w = Params::airplane_w();
    let mut all: Vec<(&'static str, Params)> = SETUPS.iter().map(|s| (s.name, s.params)).collect();
    let edges = [
        (
            "undamped b = 0 at ω0",
            Params {
                damping: 0.0,
                omega: 3.0,
                ..w
            },
        ),
        (
            "undamped b = 0 at ω = 2",
            Params {
                damping: 0.0,
                omega: 2.0,
                ..w
            },
        ),
        (
            "light b = 100",
            Params {
                damping: 100.0,
                ..w
            },
        ),
        (
            "b = 1900 near the peak",
            Params {
                damping: 1900.0,
                omega: 2.602,
                ..w
            },
        ),
        (
            "b = 3000",
            Params {
                damping: 3000.0,
                ..w
            },
        ),
        (
            "critical b = 5400",
            Params {
                damping: 5400.0,
                omega: 3.0,
                ..w
            },
        ),
        (
            "over b = 9000",
            Params {
                damping: 9000.0,
                omega: 3.0,
                ..w
            },
        ),
        (
            "over b = 20000",
            Params {
                damping: 20000.0,
                omega: 3.0,
                ..w
            },
        ),
        (
            "no spring k = 0",
            Params {
                stiffness: 0.0,
                omega: 1.0,
                ..w
            },
        ),
        (
            "free mass k = b = 0, still drive",
            Params {
                stiffness: 0.0,
                damping: 0.0,
                omega: 0.0,
                ..w
            },
        ),
        (
            "free mass k = b = 0",
            Params {
                stiffness: 0.0,
                damping: 0.0,
                omega: 2.0,
                ..w
            },
        ),
        (
            "no drive, a start",
            Params {
                force: 0.0,
                x0: 0.1,
                ..w
            },
        ),
        ("no drive, at rest", Params { force: 0.0, ..w }),
        (
            "negative F0",
            Params {
                force: -1800.0,
                ..w
            },
        ),
        (
            "a start and a speed",
            Params {
                omega: 5.0,
                x0: 0.2,
                v0: -1.0,
                ..w
            },
        ),
        ("still drive ω = 0", Params { omega: 0.0, ..w }),
        ("ω = ω0", Params { omega: 3.0, ..w }),
        (
            "ω = ω_r",
            Params {
                omega: 7f64.sqrt(),
                ..w
            },
        ),
        ("near ω0", Params { omega: 2.99, ..w }),
        ("above ω0", Params { omega: 4.0, ..w }),
        ("large ω", Params { omega: 20.0, ..w }),
        (
            "tiny masses",
            Params {
                mass: 1e-40,
                stiffness: 1e-38,
                damping: 1e-41,
                omega: 10.0,
                ..w
            },
        ),
        (
            "huge masses",
            Params {
                mass: 1e40,
                stiffness: 1e45,
                damping: 1e42,
                force: 1e40,
                ..w
            },
        ),
    ];
    for (name, p) in edges {
        if all.iter().all(|(_, q)| *q != p) {
            all.push((name, p));
        }
    }
    all
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_regime_passes_the_parameter_rules_and_none_repeats() {
        let all = super::audit();
        for (i, (name, p)) in all.iter().enumerate() {
            for q in crate::model::Param::ALL {
                assert!(q.check(p.get(q)).is_ok(), "{name}: {q:?} in {p:?}");
            }
            assert!(all[..i].iter().all(|(_, q)| q != p), "{name} repeats");
        }
    }
}
