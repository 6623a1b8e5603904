//! The mathematics of the forced, damped oscillator. No terminal, no files: pure functions
//! of [`Params`], gathered once into an [`Analysis`].
//!
//! Direction: `tolerance`, `divided`, `regimes` ← `roots`, `response` ← `params`, `energy` ← `solution`, `setups`, `sweep` ← `analysis` ← `system` ← `curves`

pub mod analysis;
pub mod curves;
pub mod divided;
pub mod energy;
pub mod params;
pub mod regimes;
pub mod response;
pub mod roots;
pub mod setups;
pub mod solution;
pub mod sweep;
pub mod system;
pub mod tolerance;

pub use analysis::Analysis;
pub use curves::Curves;
pub use curves::Window;
pub use params::{Param, ParamError, Params};
pub use response::{HalfPower, NoPeak, Particular, Resonance};
pub use roots::{DampingCase, Roots};
pub use setups::{SETUPS, Setup};
pub use solution::Complementary;
