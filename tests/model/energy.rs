//! Energy and power against an independent integration: classical RK4 of the real
//! equation m·x'' + b·x' + k·x = F0·cos(ωt), carrying the damper's work ∫b·x'² dt and
//! the drive's ∫F·x' dt along as two more equations. Nothing here uses the closed forms
//! it checks, only the parameters.

use resonance::model::energy::{self, Ledger};
use resonance::model::{Analysis, Curves, Params, SETUPS};
use std::f64::consts::TAU;

/// The state RK4 carries: x, x', the damper's work, the drive's work.
type State = [f64; 4];

fn rates(p: &Params, t: f64, s: State) -> State {
    let [x, v, _, _] = s;
    let f = p.force * (p.omega * t).cos();
    [
        v,
        (f - p.damping * v - p.stiffness * x) / p.mass,
        p.damping * v * v,
        f * v,
    ]
}

/// RK4 from `s` at `t0` for `n` steps of `h`; `each` sees every state.
fn rk4(p: &Params, t0: f64, s: State, h: f64, n: usize, mut each: impl FnMut(f64, State)) -> State {
    let mut s = s;
    let add = |s: State, k: State, f: f64| -> State {
        [
            s[0] + f * k[0],
            s[1] + f * k[1],
            s[2] + f * k[2],
            s[3] + f * k[3],
        ]
    };
    for i in 0..n {
        let t = t0 + h * i as f64;
        let k1 = rates(p, t, s);
        let k2 = rates(p, t + h / 2.0, add(s, k1, h / 2.0));
        let k3 = rates(p, t + h / 2.0, add(s, k2, h / 2.0));
        let k4 = rates(p, t + h, add(s, k3, h));
        for j in 0..4 {
            s[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        each(t + h, s);
    }
    s
}

fn held(p: &Params, s: State) -> f64 {
    0.5 * p.mass * s[1] * s[1] + 0.5 * p.stiffness * s[0] * s[0]
}

/// The wings checked: every setup, and a start, a free wing, no drive, no spring.
fn wings() -> Vec<Params> {
    let w = Params::airplane_w();
    let mut v: Vec<Params> = SETUPS.iter().map(|s| s.params).collect();
    v.extend([
        Params {
            omega: 5.0,
            x0: 0.2,
            v0: -1.0,
            ..w
        },
        Params {
            damping: 0.0,
            omega: 2.0,
            x0: 0.1,
            ..w
        },
        Params {
            force: 0.0,
            x0: 0.1,
            ..w
        },
        Params {
            stiffness: 0.0,
            omega: 1.0,
            ..w
        },
    ]);
    v
}

/// Over a run, the work the drive does is what the wing holds now, less its start,
/// plus what the damper took, to 1e-9 of the largest of them; and the model's ledger,
/// integrated along its closed-form X(t), agrees with the integration at every step.
#[test]
fn the_energy_account_balances_and_matches_an_independent_integration() {
    for p in wings() {
        let a = Analysis::new(&p);
        let c = Curves::new(&a);
        let t_end = c.t_end;
        let steps = 400;
        let sub = 50;
        let h = t_end / (steps * sub) as f64;
        let ledger: Vec<Ledger> = energy::ledger(&a, t_end, steps);
        let start: State = [p.x0, p.v0, 0.0, 0.0];
        let e0 = held(&p, start);
        let mut s = start;
        for (i, want) in ledger.iter().enumerate().skip(1) {
            s = rk4(
                &p,
                (i - 1) as f64 * t_end / steps as f64,
                s,
                h,
                sub,
                |_, _| {},
            );
            let (ke, pe) = (0.5 * p.mass * s[1] * s[1], 0.5 * p.stiffness * s[0] * s[0]);
            let scale = [s[2].abs(), s[3].abs(), e0, ke + pe]
                .into_iter()
                .fold(f64::MIN_POSITIVE, f64::max);
            let case = format!("{p:?} at t = {}", want.t);
            // The integration's own balance.
            let gap = s[3] - (ke + pe - e0) - s[2];
            assert!(
                gap.abs() <= 1e-9 * scale,
                "{case}: RK4 balance off by {gap:e}"
            );
            // The model's ledger against it, term by term.
            for (name, got, rk) in [
                ("kinetic", want.kinetic, ke),
                ("potential", want.potential, pe),
                ("damper", want.dissipated, s[2]),
                ("drive", want.supplied, s[3]),
            ] {
                assert!(
                    (got - rk).abs() <= 1e-9 * scale,
                    "{case}: {name} {got} against RK4 {rk} (scale {scale})"
                );
            }
            let gap = want.supplied - (want.stored() - e0) - want.dissipated;
            assert!(
                gap.abs() <= 1e-9 * scale,
                "{case}: ledger balance off by {gap:e}"
            );
        }
    }
}

/// Once the transient has died, one cycle of the integration takes π·b·ω·A² into the
/// damper and the drive puts the same in: mean power ½·b·ω²·A².
/// Returns (damper's work, drive's work, largest |x|, largest stored − smallest, largest
/// stored) over that cycle.
fn settled_cycle(p: &Params) -> (f64, f64, f64, f64, f64) {
    let period = TAU / p.omega;
    // Settle for many decay times, a whole number of periods.
    let decay = p.damping / (2.0 * p.mass);
    let cycles = (60.0 / decay / period).ceil().max(10.0);
    let n = 4000;
    let h = period / n as f64;
    let mut s = [p.x0, p.v0, 0.0, 0.0];
    for c in 0..cycles as usize {
        s = rk4(p, c as f64 * period, s, h, n, |_, _| {});
    }
    let t0 = cycles * period;
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    let mut peak = 0.0f64;
    let s0 = [s[0], s[1], 0.0, 0.0];
    let end = rk4(p, t0, s0, h, n, |_, st| {
        let e = held(p, st);
        lo = lo.min(e);
        hi = hi.max(e);
        peak = peak.max(st[0].abs());
    });
    (end[2], end[3], peak, hi - lo, hi)
}

#[test]
fn steady_state_energy_per_cycle_and_mean_power_match_the_integration() {
    let w = Params::airplane_w();
    for p in [
        w,
        Params { omega: 3.0, ..w },
        Params { omega: 4.5, ..w },
        Params {
            damping: 600.0,
            omega: 2.0,
            ..w
        },
    ] {
        let a = Analysis::new(&p);
        let st = energy::steady(&a).unwrap();
        let (damper, drive, ..) = settled_cycle(&p);
        let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
        assert!(
            rel(st.per_cycle, damper) < 1e-9,
            "{p:?}: {} vs {damper}",
            st.per_cycle
        );
        assert!(
            rel(st.per_cycle, drive) < 1e-9,
            "{p:?}: {} vs {drive}",
            st.per_cycle
        );
        let mean = drive / (TAU / p.omega);
        assert!(
            rel(st.mean_power, mean) < 1e-9,
            "{p:?}: {} vs {mean}",
            st.mean_power
        );
        // And P(ω) at this ω is that same mean power.
        let pw = energy::mean_power_at(&a, p.omega).unwrap();
        assert!(rel(pw, mean) < 1e-9, "{p:?}");
    }
}

/// Airplane W as the source states it: 900 W at ω0 = 3 s⁻¹, 787.5 W at ω_r = √7, and Q
/// as energy, 2π·450 J / 1885 J = 1.5, the stored energy constant over a cycle at ω0.
#[test]
fn airplane_w_power_at_omega0_and_omega_r_and_q_as_energy() {
    let w = Params::airplane_w();
    let at_w0 = Params { omega: 3.0, ..w };
    let (_, drive, _, swing, stored) = settled_cycle(&at_w0);
    assert!((drive / (TAU / 3.0) - 900.0).abs() < 1e-6, "{drive}");
    let (_, drive_r, ..) = settled_cycle(&w);
    assert!(
        (drive_r / (TAU / 7f64.sqrt()) - 787.5).abs() < 1e-6,
        "{drive_r}"
    );
    // At ω0 the wing holds ½kA² all cycle: what it holds varies by rounding only.
    assert!((stored - 450.0).abs() < 1e-6, "{stored}");
    assert!(swing < 1e-6 * stored, "{swing}");
    let a = Analysis::new(&at_w0);
    let (held_q, lost) = energy::q_energies(&a).unwrap();
    assert!((held_q - stored).abs() < 1e-9 * stored);
    assert!((lost - 1885.0).abs() < 0.1, "{lost}");
    let q = TAU * held_q / lost;
    assert!((q - 1.5).abs() < 1e-12, "{q}");
    assert!((q - a.quality_factor.unwrap()).abs() < 1e-12);
}

/// Golden-section search for the largest of `f` on [lo, hi].
fn argmax(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..200 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if f(x1) < f(x2) {
            lo = x1;
        } else {
            hi = x2;
        }
    }
    (lo + hi) / 2.0
}

/// Bisection for f(x) = 0 with a sign change on [lo, hi].
fn root(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let up = f(hi) > 0.0;
    for _ in 0..200 {
        let mid = (lo + hi) / 2.0;
        if (f(mid) > 0.0) == up {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo + hi) / 2.0
}

/// A search over ω finds the power's peak at ω0 (not ω_r) and its half-power points
/// 2p apart, for light, moderate and heavy damping.
#[test]
fn a_search_finds_the_power_peak_at_omega0_and_half_power_points_2p_apart() {
    let w = Params::airplane_w();
    for b in [90.0, 1800.0, 5400.0, 9000.0] {
        let p = Params { damping: b, ..w };
        let a = Analysis::new(&p);
        let power = |om: f64| energy::mean_power_at(&a, om).unwrap_or(f64::NAN);
        let peak = argmax(power, 0.01, 30.0);
        assert!((peak - 3.0).abs() < 1e-6, "b = {b}: the peak is at {peak}");
        let (w_peak, p_max) = energy::power_peak(&a).unwrap();
        assert_eq!(w_peak, a.omega0);
        assert!((power(peak) - p_max).abs() < 1e-9 * p_max, "b = {b}");
        if let Some(wr) = a.resonance.omega_r() {
            assert!(power(wr) < p_max, "b = {b}: P(ω_r) is below the peak");
        }
        let half = |om: f64| power(om) - p_max / 2.0;
        let lo = root(half, 1e-6, peak);
        let hi = root(half, peak, 1e3);
        let (want_lo, want_hi) = energy::power_half_points(&a).unwrap();
        assert!((want_lo.unwrap() - lo).abs() < 1e-9 * lo, "b = {b}: {lo}");
        assert!((want_hi - hi).abs() < 1e-9 * hi, "b = {b}: {hi}");
        assert!(((hi - lo) - b / p.mass).abs() < 1e-8, "b = {b}: Δω = 2p");
    }
}

/// The Bode gain is 20·log10 of the integrated steady amplitude over the static
/// deflection, falls 40 dB a decade far above ω0, and the undamped and no-spring wings
/// read the way the figure says.
#[test]
fn bode_gain_is_the_integrated_amplitude_in_decibels() {
    let w = Params::airplane_w();
    for om in [1.0, 3.0, 6.0] {
        let p = Params { omega: om, ..w };
        let a = Analysis::new(&p);
        let (_, _, amp, ..) = settled_cycle(&p);
        let want = 20.0 * (amp / (p.force / p.stiffness)).log10();
        let got = energy::gain_db(&a, om).unwrap();
        assert!(
            (got - want).abs() < 1e-4,
            "ω = {om}: {got} dB against {want} dB"
        );
    }
    let a = Analysis::new(&w);
    let drop = energy::gain_db(&a, 300.0).unwrap() - energy::gain_db(&a, 3000.0).unwrap();
    assert!((drop - 40.0).abs() < 0.01, "{drop}");
    let undamped = Analysis::new(&Params {
        damping: 0.0,
        omega: 3.0,
        ..w
    });
    assert_eq!(energy::gain_db(&undamped, 3.0), None);
    assert_eq!(energy::power_peak(&undamped), None);
    // No spring: A per unit of F0/m, in dB re 1 s²; at ω the integration's amplitude.
    let free = Params {
        stiffness: 0.0,
        omega: 1.0,
        ..w
    };
    let a = Analysis::new(&free);
    let got = energy::gain_db(&a, 1.0).unwrap();
    // |p(i·1)| = |−1 + 2i| = √5.
    assert!((got + 10.0 * 5f64.log10()).abs() < 1e-12, "{got}");
}
