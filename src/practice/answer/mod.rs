//! Reading what a student types.
//!
//! Accepted forms (spaces anywhere; names in any case, units as written):
//! - numbers `2.6458`, `.5`, `3e-2`; constants `pi` (`π`), `e`, `i` (or `j`, the imaginary unit);
//! - `+ - * / ^ ( )` (`[ ]` and `{ }` as brackets too), implicit products (`2pi`, `2.83i`, `2 sqrt(7)`, `2√7`), left to
//!   right, so `1/2pi` is π/2; `−`, `×`, `·` and `÷` work too;
//! - functions `sqrt` (`√`), `atan`/`arctan`, `atan2(y, x)`, `sin`, `cos`, `tan`, `exp`,
//!   `ln`, `abs`; `sqrt` of a negative number is imaginary, so `-1 ± sqrt(-8)` is a pair;
//!   without brackets a function takes the product right after it: `sin 2t` is sin(2t),
//!   `sin t cos t` is sin(t)·cos(t); likewise `e^-2t` is e^(−2t);
//! - a unit after a value: `2.65 rad/s`, `2.65 s^-1` (`s⁻¹`, `/s`, `1/s`), `0.354 m`, `35.4 cm`,
//!   `354 mm`, `69.4deg` (`°`, `º`, `degrees`), `1.21 rad`, `540 kg/s` (`N s/m`), `0.5 J`,
//!   `2 W`, `0.42 Hz`, `2.4 s`, `900 kg`, `8100 N/m`, `1800 N`, `0.1 m/s`, or spelt out,
//!   singular or plural (`metres`, `meters`, `sec`, `seconds`, `joules`, `watts`,
//!   `newtons`, `kilograms`, `radians per second`); angles are radians unless marked in
//!   degrees. Which units an answer takes is its [`UnitKind`]: a unit of
//!   another kind (`Hz` for an angular frequency) is refused with the reason;
//! - several values separated by `,`, `;` or spaces (`0.354 m 2.65 rad/s`: a number after
//!   a space starts a new value, and so does `-` written against a number after a space
//!   when there is no comma: `-0.125 -0.354`, but `2 - 1` is 1), each with an optional label (`c1=-0.5 c2=-0.125`,
//!   `A = 0.354, ω = 2.65`); a label that names a place (c1, c2, r1, r2, A, ω) must be in
//!   that place;
//! - `a ± b` (also `+-`, `+/-`) for the two values a + b and a − b, also inside brackets:
//!   `(-4 ± sqrt(16-144))/4`; one ± per value;
//! - a damping case by name or by a prefix of at least two letters that fits only one name
//!   (`under`, `crit`, `over`, `unda`; `un` and `und` are ambiguous and refused), in the
//!   A-level wording too (`light damping`, `heavy damping`, `critical damping`, `light`,
//!   `heavy`), `no damping` and `simple harmonic motion` for b = 0, and `none` (or `no`,
//!   `no peak`) where a quantity does not exist; a verdict with its reason before or
//!   after it (`underdamped, since b² < 4mk`, `none (it does not oscillate)`): the reason
//!   read into claims (`reason`) for the marker to judge;
//! - where a question asks for a range of a quantity, a range as [`read_range`] reads it:
//!   `0 ≤ b < 3600`, `b < 3600`, `b in [0, 3600)`, `0 to 3600`, `b less than 3600`;
//! - with [`read_grouped`], a thousands separator in a number (`3,600`, `3 600`);
//! - for an answer that is a function of t ([`Form::Function`]): one expression in `t`,
//!   optionally labelled (`x(t) =`, `x_p =`), e.g. `2sin t − cos t`, `13 sin(t − 0.395)`,
//!   `t sin(3t)/6`, `e^(-t)(A cos(2.83t) + B sin(2.83t)) + 0.354cos(2.65t - 1.21)`,
//!   `Re((0.125 − 0.331i) e^(2.65it))`, with free constants `A`–`D`, `R`, `K`, `d`, `δ`,
//!   `φ` (`phi`), `θ`, `c1`, `c2`, `C1`, `C2`, `k1`, `k2` (c and k with digits) where the
//!   question allows them, real or complex.
//!
//! Parsing never panics and is bounded: at most [`MAX_INPUT_CHARS`] characters and a
//! nesting depth of 128; anything it cannot read comes back as a [`ParseError`] that says
//! which form was expected, and such input is not counted as an attempt.
//!
//! A topic says which units its answer takes with `Topic::units` (one [`UnitKind`] per
//! value, the last repeated), a small match in `practice::question`; a new quantity needs a
//! [`UnitKind`] here only if none of the existing ones fits (a kind is a name, the units
//! it accepts in [`UnitKind::accepts`], and its words for messages). A topic whose
//! questions ask for different quantities takes a kind that accepts each of them, as
//! [`UnitKind::Coefficient`] does for b, m or k.

//!
//! Direction: `key`, `units`, `error` ← `words`, `lex` ← `expr` ← `reason` ← `read` ← `range`

mod error;
mod expr;
mod key;
mod lex;
mod range;
mod read;
mod reason;
mod units;
mod words;

pub use error::ParseError;
pub use key::{Answer, Category, ExpressionAnswer};
pub use range::{End, RANGE_FORMS, Range, read_range};
pub use read::{Form, Function, MAX_INPUT_CHARS, Reading, Typed, Value, parse, read, read_grouped};
pub use reason::{Claim, Fact, Reason, Rel, Side, read_reason};
pub use units::{Dimension, Unit, UnitKind};
