//! Ready-made wings, one for each regime a student should see.

use super::params::Params;

/// A named set of parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setup {
    pub name: &'static str,
    /// What it shows, in a few words.
    pub shows: &'static str,
    pub params: Params,
}

const fn wing(damping: f64, omega: f64) -> Params {
    Params {
        mass: 900.0,
        stiffness: 8100.0,
        damping,
        force: 1800.0,
        omega,
        x0: 0.0,
        v0: 0.0,
    }
}

/// Airplane W and the same wing with other dampers. With m = 900 and k = 8100, ω0 = 3 s⁻¹
/// and critical damping is b = 2√(mk) = 5400 kg/s.
pub const SETUPS: [Setup; 5] = [
    Setup {
        name: "Airplane W",
        shows: "underdamped, driven at its resonant frequency √7",
        params: wing(1800.0, 2.6457513110645907),
    },
    Setup {
        name: "Critically damped",
        shows: "b = 2√(mk) = 5400: the fastest return without overshoot",
        params: wing(5400.0, 3.0),
    },
    Setup {
        name: "Overdamped",
        shows: "b = 20000: a slow creep back, no oscillation",
        params: wing(20000.0, 3.0),
    },
    Setup {
        name: "Undamped pure resonance",
        shows: "b = 0 and ω = ω0 = 3: the response grows without bound",
        params: wing(0.0, 3.0),
    },
    Setup {
        name: "Underdamped, no peak",
        shows: "b = 4000, ζ = 0.74: it rings, but 2p² > ω0², so A(ω) has no peak",
        params: wing(4000.0, 3.0),
    },
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Analysis, DampingCase};

    #[test]
    fn each_setup_shows_what_it_says() {
        let case = |i: usize| Analysis::new(&SETUPS[i].params);
        assert_eq!(SETUPS[0].params, Params::airplane_w());
        assert_eq!(case(1).case(), DampingCase::CriticallyDamped);
        assert_eq!(case(2).case(), DampingCase::Overdamped);
        assert!(case(3).unbounded());
        let heavy = case(4);
        assert_eq!(heavy.case(), DampingCase::Underdamped);
        assert!(heavy.resonance.omega_r().is_none());
    }
}
