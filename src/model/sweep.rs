//! A frequency sweep: the drive's frequency rising steadily through resonance while the
//! wing answers, found by integrating the real equation
//!
//!   m·x'' + b·x' + k·x = F0·cos θ(t),   θ' = ω(t) = ω_from + α·t,
//!
//! with the classical fourth-order Runge–Kutta method at a fixed small step, never from
//! the steady formula. A slow sweep (α small against p² and ω0²) keeps up with the
//! steady amplitude A(ω) at every moment; a fast one lags: its swing peaks later, at a
//! higher ω, and lower, because the transient never has time to build up.

use super::params::Params;
use super::response::p_of_i_omega;

/// Most steps a sweep takes in all; a longer one takes longer steps.
pub const MAX_STEPS: f64 = 4.0e6;
/// About this many samples of x(t) are kept for the plot, whatever the sweep's length.
pub const TRACE_SAMPLES: f64 = 4000.0;

/// One sweep in progress (or finished).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The wing (its ω is not used: the sweep sets the drive's frequency).
    pub params: Params,
    /// The drive frequency at the start and at the end, s⁻¹.
    pub from: f64,
    pub to: f64,
    /// How fast ω rises, s⁻².
    pub rate: f64,
    /// The integrator's step, s.
    pub step: f64,
    /// Time since the start, s.
    pub t: f64,
    /// x (m), x' (m/s) and the drive's angle θ (rad) at `t`.
    pub state: [f64; 3],
    /// Samples (t, x) of the motion so far, for X(t).
    pub trace: Vec<(f64, f64)>,
    /// The swing: (ω at that moment, |x|) at each turning point of x so far.
    pub envelope: Vec<(f64, f64)>,
    /// Time between two samples of the trace.
    every: f64,
    next_sample: f64,
}

impl Sweep {
    /// A sweep of `params`'s wing from `from` to `to` (s⁻¹) at `rate` (s⁻²), starting in
    /// the steady state of the drive at `from` (so the only transient is the sweep's own),
    /// with the step chosen from the fastest motion on show. None when the sweep is empty
    /// or its numbers are not finite.
    pub fn new(params: &Params, from: f64, to: f64, rate: f64) -> Option<Sweep> {
        let m = params.mass;
        let p = params.damping / (2.0 * m);
        let omega0 = (params.stiffness / m).sqrt();
        // The fastest rate in the free motion: ω0 when it rings, up to 2p overdamped.
        let fastest = to.max(omega0).max(2.0 * p);
        let step = if fastest > 0.0 {
            (0.05 / fastest).min(0.01)
        } else {
            0.01
        };
        Sweep::with_step(params, from, to, rate, step)
    }

    /// As [`Sweep::new`] with the step given (longer when the sweep would take more than
    /// [`MAX_STEPS`]).
    pub fn with_step(params: &Params, from: f64, to: f64, rate: f64, step: f64) -> Option<Sweep> {
        let ok = [from, to, rate, step].iter().all(|v| v.is_finite());
        if !ok || from < 0.0 || to <= from || rate <= 0.0 || step <= 0.0 {
            return None;
        }
        let duration = (to - from) / rate;
        let step = step.max(duration / MAX_STEPS);
        let m = params.mass;
        let p = params.damping / (2.0 * m);
        let z = p_of_i_omega(p, params.stiffness / m, from);
        // x_p = Re(F0/m · e^{iθ} / p(iω)) at θ = 0, and its velocity.
        let (x, v) = if z.norm() > 0.0 {
            let big_x = (params.force / m) / z;
            (big_x.re, -from * big_x.im)
        } else {
            (0.0, 0.0)
        };
        if !(x.is_finite() && v.is_finite()) {
            return None;
        }
        let every = duration / TRACE_SAMPLES;
        Some(Sweep {
            params: *params,
            from,
            to,
            rate,
            step,
            t: 0.0,
            state: [x, v, 0.0],
            trace: vec![(0.0, x)],
            envelope: Vec::new(),
            every,
            next_sample: every,
        })
    }

    /// How long the whole sweep takes, s.
    pub fn duration(&self) -> f64 {
        (self.to - self.from) / self.rate
    }

    /// The drive's frequency at time `t` of the sweep.
    pub fn omega_at(&self, t: f64) -> f64 {
        self.from + self.rate * t
    }

    /// The drive's frequency now.
    pub fn omega(&self) -> f64 {
        self.omega_at(self.t)
    }

    /// The sweep reached its end.
    pub fn done(&self) -> bool {
        self.t >= self.duration()
    }

    /// The derivatives (x', x'', θ') of `s` at time `t`.
    fn rates(&self, t: f64, s: [f64; 3]) -> [f64; 3] {
        let Params {
            mass: m,
            stiffness: k,
            damping: b,
            force: f0,
            ..
        } = self.params;
        let [x, v, theta] = s;
        [v, (f0 * theta.cos() - b * v - k * x) / m, self.omega_at(t)]
    }

    /// One RK4 step of length `h` from the current state.
    fn rk4(&self, h: f64) -> [f64; 3] {
        let (t, s) = (self.t, self.state);
        let add = |s: [f64; 3], d: [f64; 3], f: f64| [0, 1, 2].map(|i| s[i] + f * d[i]);
        let k1 = self.rates(t, s);
        let k2 = self.rates(t + h / 2.0, add(s, k1, h / 2.0));
        let k3 = self.rates(t + h / 2.0, add(s, k2, h / 2.0));
        let k4 = self.rates(t + h, add(s, k3, h));
        [0, 1, 2].map(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    /// Moves the sweep on by `dt` seconds of model time (or to its end), step by step.
    /// Returns false once it has ended (or the numbers stopped being finite).
    pub fn advance(&mut self, dt: f64) -> bool {
        let end = (self.t + dt.max(0.0)).min(self.duration());
        while self.t < end {
            let h = self.step.min(end - self.t);
            if h <= 0.0 {
                break;
            }
            let before = self.state;
            let next = self.rk4(h);
            if !next.iter().all(|v| v.is_finite()) {
                self.t = self.duration();
                return false;
            }
            // A turning point of x: x' changed sign. The extremum is where x' (taken as
            // linear over the step) is 0, and x there is x + x'·τ/2.
            let (v0, v1) = (before[1], next[1]);
            if (v0 > 0.0 && v1 <= 0.0) || (v0 < 0.0 && v1 >= 0.0) {
                let tau = h * v0 / (v0 - v1);
                let x = before[0] + v0 * tau / 2.0;
                self.envelope.push((self.omega_at(self.t + tau), x.abs()));
            }
            self.state = next;
            self.t += h;
            if self.t >= self.next_sample || self.t >= self.duration() {
                self.trace.push((self.t, self.state[0]));
                self.next_sample += self.every;
            }
        }
        !self.done()
    }

    /// The largest swing so far: (ω when it happened, |x|).
    pub fn peak(&self) -> Option<(f64, f64)> {
        self.envelope
            .iter()
            .copied()
            .max_by(|a, b| a.1.total_cmp(&b.1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_or_backward_sweep_is_refused() {
        let p = Params::airplane_w();
        assert!(Sweep::new(&p, 3.0, 2.0, 0.1).is_none());
        assert!(Sweep::new(&p, 1.0, 2.0, 0.0).is_none());
        assert!(Sweep::new(&p, 1.0, f64::NAN, 0.1).is_none());
    }

    #[test]
    fn the_sweep_ends_where_it_was_asked_to() {
        let p = Params::airplane_w();
        let Some(mut s) = Sweep::new(&p, 1.0, 2.0, 1.0) else {
            panic!("sweep refused");
        };
        while s.advance(0.1) {}
        assert!((s.omega() - 2.0).abs() < 1e-12);
        assert!(s.done());
        assert!(s.trace.len() > 100);
    }
}
