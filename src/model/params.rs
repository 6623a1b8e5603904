//! The seven parameters of m·x'' + b·x' + k·x = F0·cos(ωt) and the one place their rules live.

use serde::Serialize;
use std::fmt;

/// Largest magnitude accepted for any parameter. Beyond it the derived quantities
/// (ω0² = k/m, p² = (b/2m)², …) would overflow an f64, so the numbers on screen would
/// stop meaning anything.
pub const MAX_MAGNITUDE: f64 = 1e50;
/// Smallest mass accepted, for the same reason: k/m and b/m must stay finite.
pub const MIN_MASS: f64 = 1e-50;
/// Smallest size of any other non-zero value: below it p = b/2m, ω0 or A(0) = F0/k run
/// to 0 or ∞ (b = 1e-310 gave Q = ∞ and an infinite peak), so such values are refused
/// rather than rounded.
pub const MIN_MAGNITUDE: f64 = 1e-50;

/// One of the seven parameters, in the order the tutor lists them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Param {
    Mass,
    Stiffness,
    Damping,
    Force,
    Omega,
    X0,
    V0,
}

impl Param {
    pub const ALL: [Param; 7] = [
        Param::Mass,
        Param::Stiffness,
        Param::Damping,
        Param::Force,
        Param::Omega,
        Param::X0,
        Param::V0,
    ];

    /// The word a student reads: "mass", "stiffness", …
    pub fn name(self) -> &'static str {
        match self {
            Param::Mass => "mass",
            Param::Stiffness => "stiffness",
            Param::Damping => "damping",
            Param::Force => "force",
            Param::Omega => "omega",
            Param::X0 => "x0",
            Param::V0 => "v0",
        }
    }

    /// The command-line flag that sets it.
    pub fn flag(self) -> &'static str {
        match self {
            Param::Mass => "--mass",
            Param::Stiffness => "--stiffness",
            Param::Damping => "--damping",
            Param::Force => "--force",
            Param::Omega => "--omega",
            Param::X0 => "--x0",
            Param::V0 => "--v0",
        }
    }

    /// The symbol used in the equations.
    pub fn symbol(self) -> &'static str {
        match self {
            Param::Mass => "m",
            Param::Stiffness => "k",
            Param::Damping => "b",
            Param::Force => "F0",
            Param::Omega => "ω",
            Param::X0 => "x0",
            Param::V0 => "v0",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            Param::Mass => "kg",
            Param::Stiffness => "N/m",
            Param::Damping => "kg/s",
            Param::Force => "N",
            Param::Omega => "s⁻¹",
            Param::X0 => "m",
            Param::V0 => "m/s",
        }
    }

    /// The rule, as a sentence fragment: "must be greater than 0".
    pub fn rule(self) -> &'static str {
        match self {
            Param::Mass => "must be a finite number greater than 0",
            Param::Stiffness | Param::Damping | Param::Omega => {
                "must be a finite number greater than or equal to 0"
            }
            Param::Force | Param::X0 | Param::V0 => "must be a finite number",
        }
    }

    /// Checks one value against this parameter's rule.
    pub fn check(self, value: f64) -> Result<f64, ParamError> {
        let fail = |rule: String| ParamError {
            param: self,
            given: format_given(value),
            rule,
        };
        if !value.is_finite() {
            return Err(fail(self.rule().to_string()));
        }
        let ok = match self {
            Param::Mass => value > 0.0,
            Param::Stiffness | Param::Damping | Param::Omega => value >= 0.0,
            Param::Force | Param::X0 | Param::V0 => true,
        };
        if !ok {
            return Err(fail(self.rule().to_string()));
        }
        if value.abs() > MAX_MAGNITUDE {
            return Err(fail(format!(
                "must be at most {MAX_MAGNITUDE:e} in size (larger values overflow the derived quantities)"
            )));
        }
        if self == Param::Mass && value < MIN_MASS {
            return Err(fail(format!(
                "must be at least {MIN_MASS:e} (smaller masses overflow k/m and b/m)"
            )));
        }
        if value != 0.0 && value.abs() < MIN_MAGNITUDE {
            return Err(fail(format!(
                "must be 0 or at least {MIN_MAGNITUDE:e} in size (smaller values overflow the derived quantities)"
            )));
        }
        // -0.0 would print as "-0"; it is the same physical value as 0.
        Ok(if value == 0.0 { 0.0 } else { value })
    }

    /// Parses text typed by a user (a flag value or the tutor's input box) and checks it.
    pub fn parse(self, text: &str) -> Result<f64, ParamError> {
        let trimmed = text.trim();
        match trimmed.parse::<f64>() {
            // 1e-400 reads as 0 and 1e400 as inf: judge what was typed, not the rounding.
            Ok(0.0) if mantissa_is_nonzero(trimmed) => Err(ParamError {
                param: self,
                given: trimmed.to_string(),
                rule: if self == Param::Mass {
                    format!(
                        "is not usable: it rounds to 0, and the mass must be at least {MIN_MASS:e}"
                    )
                } else {
                    format!(
                        "is not usable: it rounds to 0, and a nonzero {} must be at least {MIN_MAGNITUDE:e} in size",
                        self.name()
                    )
                },
            }),
            Ok(v) if v.is_infinite() && !trimmed.to_ascii_lowercase().contains("inf") => {
                Err(ParamError {
                    param: self,
                    given: trimmed.to_string(),
                    rule: format!(
                        "is not usable: it is beyond what a number can hold, and {} must be at most {MAX_MAGNITUDE:e} in size",
                        self.name()
                    ),
                })
            }
            Ok(v) => self.check(v),
            Err(_) => Err(ParamError {
                param: self,
                given: trimmed.to_string(),
                rule: "is not a number (write it like 900, 2.5 or 1e-3)".to_string(),
            }),
        }
    }
}

/// Whether the digits before any exponent include one that is not 0: "1e-400" is a
/// nonzero number too small for a float, "0e5" and "-0.0" are zero.
fn mantissa_is_nonzero(text: &str) -> bool {
    text.split(['e', 'E'])
        .next()
        .is_some_and(|m| m.chars().any(|c| matches!(c, '1'..='9')))
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

fn format_given(value: f64) -> String {
    if value.is_nan() {
        "NaN".to_string()
    } else if value.is_infinite() {
        if value > 0.0 { "inf" } else { "-inf" }.to_string()
    } else if value != 0.0 && !(1e-4..1e15).contains(&value.abs()) {
        // 1e-60, not sixty zeros.
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// A value that breaks a parameter's rule: names the parameter, the value and the rule.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    pub param: Param,
    pub given: String,
    pub rule: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.rule.starts_with("is not") {
            write!(f, "{} '{}' {}", self.param.name(), self.given, self.rule)
        } else {
            write!(
                f,
                "{} = {} is not allowed: {} {}",
                self.param.name(),
                self.given,
                self.param.name(),
                self.rule
            )
        }
    }
}

impl std::error::Error for ParamError {}

/// The parameters of one forced, damped oscillator. Construct through [`Params::new`] (or
/// [`Params::with`]) so that every value has passed its rule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Params {
    /// m, kg
    pub mass: f64,
    /// k, N/m
    pub stiffness: f64,
    /// b, kg/s
    pub damping: f64,
    /// F0, N
    pub force: f64,
    /// ω, 1/s
    pub omega: f64,
    /// x(0), m
    pub x0: f64,
    /// x'(0), m/s
    pub v0: f64,
}

impl Params {
    /// Builds parameters, checking every rule. The first broken rule is reported.
    pub fn new(
        mass: f64,
        stiffness: f64,
        damping: f64,
        force: f64,
        omega: f64,
        x0: f64,
        v0: f64,
    ) -> Result<Params, ParamError> {
        Ok(Params {
            mass: Param::Mass.check(mass)?,
            stiffness: Param::Stiffness.check(stiffness)?,
            damping: Param::Damping.check(damping)?,
            force: Param::Force.check(force)?,
            omega: Param::Omega.check(omega)?,
            x0: Param::X0.check(x0)?,
            v0: Param::V0.check(v0)?,
        })
    }

    /// The Airplane W wing: m = 900 kg, k = 8100 N/m, b = 1800 kg/s, F0 = 1800 N, driven at
    /// its resonant frequency ω_r = √7 s⁻¹, starting at rest.
    pub fn airplane_w() -> Params {
        Params {
            mass: 900.0,
            stiffness: 8100.0,
            damping: 1800.0,
            force: 1800.0,
            omega: 7f64.sqrt(),
            x0: 0.0,
            v0: 0.0,
        }
    }

    pub fn get(&self, param: Param) -> f64 {
        match param {
            Param::Mass => self.mass,
            Param::Stiffness => self.stiffness,
            Param::Damping => self.damping,
            Param::Force => self.force,
            Param::Omega => self.omega,
            Param::X0 => self.x0,
            Param::V0 => self.v0,
        }
    }

    /// A copy with one parameter changed, or the rule it breaks.
    pub fn with(&self, param: Param, value: f64) -> Result<Params, ParamError> {
        let value = param.check(value)?;
        let mut next = *self;
        match param {
            Param::Mass => next.mass = value,
            Param::Stiffness => next.stiffness = value,
            Param::Damping => next.damping = value,
            Param::Force => next.force = value,
            Param::Omega => next.omega = value,
            Param::X0 => next.x0 = value,
            Param::V0 => next.v0 = value,
        }
        Ok(next)
    }

    /// The driving frequency a student would pick by default for this wing: the resonant
    /// frequency ω_r = √(ω0² − 2p²) when the amplitude curve has a peak, otherwise ω0.
    pub fn default_omega(mass: f64, stiffness: f64, damping: f64) -> f64 {
        let p = damping / (2.0 * mass);
        let w0sq = stiffness / mass;
        let wr_sq = super::response::resonance_sq(p, w0sq);
        if damping > 0.0 && wr_sq > 0.0 {
            wr_sq.sqrt()
        } else {
            w0sq.sqrt()
        }
    }
}

impl Params {
    /// Flags that reproduce these values exactly (shortest round-trip digits).
    pub fn command_line(&self) -> String {
        Param::ALL
            .iter()
            .map(|&p| format!("{} {}", p.flag(), self.get(p)))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

impl Default for Params {
    fn default() -> Self {
        Params::airplane_w()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_rule_names_the_parameter_and_value() {
        let cases: &[(Param, f64)] = &[
            (Param::Mass, 0.0),
            (Param::Mass, -1.0),
            (Param::Stiffness, -1.0),
            (Param::Damping, -0.5),
            (Param::Omega, -2.0),
            (Param::Force, f64::NAN),
            (Param::X0, f64::INFINITY),
            (Param::V0, f64::NEG_INFINITY),
            (Param::Stiffness, 1e60),
            (Param::Damping, 1e-310),
            (Param::X0, -1e-51),
        ];
        for &(param, value) in cases {
            let err = param.check(value).unwrap_err();
            let text = err.to_string();
            assert!(text.contains(param.name()), "{text}");
            assert!(text.contains(&err.given), "{text}");
            assert!(text.contains("must be"), "{text}");
        }
    }

    #[test]
    fn text_that_is_not_a_number_is_refused() {
        let err = Param::Mass.parse("heavy").unwrap_err();
        assert_eq!(err.given, "heavy");
        assert!(err.to_string().contains("not a number"));
        assert!(Param::Mass.parse("1e400").is_err());
        assert!(Param::Mass.parse("nan").is_err());
        assert_eq!(Param::Mass.parse(" 900 ").ok(), Some(900.0));
    }

    #[test]
    fn negative_zero_becomes_zero() {
        assert!(Param::Damping.check(-0.0).unwrap().is_sign_positive());
    }

    #[test]
    fn default_omega_is_the_peak_or_omega0() {
        assert!((Params::default_omega(900.0, 8100.0, 1800.0) - 7f64.sqrt()).abs() < 1e-15);
        assert_eq!(Params::default_omega(900.0, 8100.0, 0.0), 3.0);
        assert_eq!(Params::default_omega(900.0, 8100.0, 9000.0), 3.0);
    }
}
