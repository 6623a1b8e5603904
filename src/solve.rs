//! `resonance solve`: the whole analysis as a report for people or as one JSON object.

use crate::describe;
use crate::format::{complex, degrees, sig};
use crate::model::{Analysis, Params};
use serde::Serialize;

#[derive(Serialize)]
struct ComplexJson {
    re: f64,
    im: f64,
}

impl From<num_complex::Complex64> for ComplexJson {
    fn from(c: num_complex::Complex64) -> Self {
        ComplexJson {
            re: z(c.re),
            im: z(c.im),
        }
    }
}

/// −0.0 written as 0.0: the sign of a zero carries no meaning here, and "-0.0" in the
/// output only puzzles.
fn z(x: f64) -> f64 {
    x + 0.0
}

#[derive(Serialize)]
struct Sample {
    t: f64,
    x: f64,
    v: f64,
}

/// The `--json` contract: field names and order are fixed.
#[derive(Serialize)]
struct SolveJson {
    params: Params,
    p: f64,
    omega0: f64,
    zeta: Option<f64>,
    damping: &'static str,
    roots: [ComplexJson; 2],
    damped_frequency: Option<f64>,
    p_of_i_omega: ComplexJson,
    amplitude: Option<f64>,
    phase: Option<f64>,
    unbounded: bool,
    resonant_frequency: Option<f64>,
    peak_amplitude: Option<f64>,
    quality_factor: Option<f64>,
    bandwidth: Option<f64>,
    c1: f64,
    c2: f64,
    samples: Vec<Sample>,
}

/// One JSON object, on one line, with every number at full precision.
pub fn json(a: &Analysis, times: &[f64]) -> String {
    let pr = a.params;
    let params = Params {
        mass: z(pr.mass),
        stiffness: z(pr.stiffness),
        damping: z(pr.damping),
        force: z(pr.force),
        omega: z(pr.omega),
        x0: z(pr.x0),
        v0: z(pr.v0),
    };
    let doc = SolveJson {
        params,
        p: z(a.p),
        omega0: z(a.omega0),
        zeta: a.zeta.map(z),
        damping: a.case().id(),
        roots: [a.roots.shown[0].into(), a.roots.shown[1].into()],
        damped_frequency: a.damped_frequency.map(z),
        p_of_i_omega: a.p_of_i_omega.into(),
        amplitude: a.amplitude().map(z),
        phase: a.phase().map(z),
        unbounded: a.unbounded(),
        resonant_frequency: a.resonance.omega_r().map(z),
        peak_amplitude: a.resonance.peak_amplitude().map(z),
        quality_factor: a.quality_factor.map(z),
        bandwidth: a.half_power.and_then(|h| h.width()).map(z),
        c1: z(a.c1),
        c2: z(a.c2),
        samples: times
            .iter()
            .map(|&t| {
                let (x, v) = a.at(t);
                Sample {
                    t: z(t),
                    x: z(x),
                    v: z(v),
                }
            })
            .collect(),
    };
    // Serialising plain numbers, strings and options cannot fail; fall back to an empty
    // object rather than panic if it somehow did.
    serde_json::to_string(&doc).unwrap_or_else(|_| "{}".to_string())
}

/// The report for people: the equation, each step's result, and a table of samples.
pub fn human(a: &Analysis, times: &[f64]) -> String {
    let pr = &a.params;
    let n = |x: f64| sig(x, 6);
    let mut out = String::new();
    let mut line = |s: String| {
        out.push_str(&s);
        out.push('\n');
    };
    line("The equation".into());
    line(format!("  {}", describe::equation(a)));
    line(format!(
        "  divided by m: {}",
        describe::normalized_equation(a)
    ));
    line(String::new());
    line("Free motion".into());
    line(format!("  p  = b/(2m)  = {} s⁻¹", n(a.p)));
    line(format!("  ω0 = √(k/m)  = {} s⁻¹", n(a.omega0)));
    if let Some(z) = a.zeta {
        line(format!("  ζ  = p/ω0    = {}", n(z)));
    }
    line(format!(
        "  roots of {}:  r1 = {},  r2 = {}",
        describe::characteristic_equation(a),
        complex(a.roots.shown[0], 6),
        complex(a.roots.shown[1], 6)
    ));
    let case = a.case().label();
    match a.damped_frequency {
        Some(wd) => line(format!("  case: {case}, ω_d = √(ω0² − p²) = {} s⁻¹", n(wd))),
        None => line(format!("  case: {case}")),
    }
    line(String::new());
    line("Driven response (exponential response formula)".into());
    line(format!(
        "  p(iω) = (ω0² − ω²) + i·2pω = {}   at ω = {} s⁻¹",
        complex(a.p_of_i_omega, 6),
        n(pr.omega)
    ));
    match (a.amplitude(), a.phase()) {
        (Some(amp), Some(phase)) => {
            line(format!("  x_p = {}", describe::particular(a)));
            line(format!(
                "  A = |F0|/(m·|p(iω)|) = {} m,  φ = arg p(iω) = {} rad ({})",
                n(amp),
                n(phase),
                degrees(phase)
            ));
        }
        _ => {
            line(match a.particular {
                crate::model::Particular::Quadratic => {
                    "  p(iω) = p'(iω) = 0 (a double root at 0): x_p = t²·(F0/m)/p''(0) applies"
                        .into()
                }
                _ => "  p(iω) = 0: the generalized formula x_p = t·(F0/m)·e^{iωt}/p'(iω) applies"
                    .into(),
            });
            line(if a.unbounded() {
                format!(
                    "  x_p = {}   (grows without bound)",
                    describe::particular(a)
                )
            } else {
                format!(
                    "  x_p = {}   (F0 = 0: no drive, so nothing grows)",
                    describe::particular(a)
                )
            });
        }
    }
    line(format!("  {}", describe::resonance_sentence(a)));
    match a.quality_factor {
        Some(q) => line(format!(
            "  Q = ω0/(2p) = {};  {}",
            n(q),
            describe::bandwidth_sentence(a)
        )),
        None => line("  Q is infinite: there is no damping".into()),
    }
    line(String::new());
    line(format!(
        "Initial conditions x(0) = {} m, x'(0) = {} m/s",
        n(pr.x0),
        n(pr.v0)
    ));
    line(format!("  x_c = {}", describe::complementary_form(a)));
    line(format!("  c1 = {},  c2 = {}", n(a.c1), n(a.c2)));
    line(format!("  X(t) = {}", describe::general_solution(a)));
    line(String::new());
    line(format!(
        "{:>12}  {:>16}  {:>16}",
        "t (s)", "X(t) (m)", "X'(t) (m/s)"
    ));
    // Past about 1e15 rad a float cannot place a phase within a fraction of a cycle, so
    // a vibration there is noise however it is computed: say so rather than print digits.
    // Only a vibration that is still there counts: the drive's when it moves the wing,
    // the free one's while its envelope has not decayed to nothing.
    let drives = pr.omega > 0.0 && a.amplitude() != Some(0.0);
    let mut lost = false;
    for &t in times {
        let (x, v) = a.at(t);
        let drive_lost = drives && pr.omega * t > PHASE_LIMIT;
        let free_lost = a
            .damped_frequency
            .is_some_and(|wd| wd * t > PHASE_LIMIT && a.envelope(t) > 0.0);
        if drive_lost || free_lost {
            lost = true;
            line(format!(
                "{:>12}  {:>16}  {:>16}",
                n(t),
                "phase lost *",
                "phase lost *"
            ));
        } else {
            line(format!("{:>12}  {:>16}  {:>16}", n(t), n(x), n(v)));
        }
    }
    if lost {
        line(format!(
            "  * at these times the phase of a vibration still going (ωt of the drive, or ω_d·t \
             of the free motion) is past {PHASE_LIMIT:e} rad, where a float holds it no better \
             than to 0.1 rad: no digit of X would mean anything"
        ));
    }
    out
}

/// The largest phase, in radians, that a float still holds to about 0.1 rad (its
/// spacing there is 1/8).
const PHASE_LIMIT: f64 = 1e15;
