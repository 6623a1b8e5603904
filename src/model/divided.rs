//! Divided differences of z ↦ e^{zt}, evaluated without catastrophic cancellation.
//!
//! Why: the response of the wing starting from rest to the drive e^{αt} is exactly the
//! second divided difference e^{zt}[α, r1, r2] over the drive exponent α = iω and the two
//! characteristic roots. The textbook form, x_p plus a complementary solution fitted to
//! cancel it at t = 0, subtracts two huge numbers near pure resonance (α ≈ r1) and near
//! critical damping (r1 ≈ r2). Divided differences have no such trouble when each level is
//! formed from the two nodes farthest apart, with a Taylor series for nodes that lie close
//! together on the scale 1/t.

use num_complex::Complex64;

/// Below this value of |Δz|·t nodes count as "close": a series replaces the quotient.
const CLOSE: f64 = 1.0;

/// sinh(w)/w, with the series 1 + w²/3! + w⁴/5! + … for small |w|.
fn sinhc(w: Complex64) -> Complex64 {
    if w.norm() >= 0.5 {
        return w.sinh() / w;
    }
    let w2 = w * w;
    let mut term = Complex64::new(1.0, 0.0);
    let mut sum = term;
    for n in 1..20 {
        term = term * w2 / (((2 * n) * (2 * n + 1)) as f64);
        sum += term;
        if term.norm() < 1e-18 * sum.norm() {
            break;
        }
    }
    sum
}

/// e^{zt}[a, b] = (e^{at} − e^{bt}) / (a − b), which is t·e^{at} when a = b.
pub fn first(a: Complex64, b: Complex64, t: f64) -> Complex64 {
    let half = (a - b) * (0.5 * t);
    if half.norm() < CLOSE {
        // t·e^{(a+b)t/2}·sinhc((a−b)t/2): |Re half| < 1, so nothing overflows here.
        ((a + b) * (0.5 * t)).exp() * sinhc(half) * t
    } else {
        ((a * t).exp() - (b * t).exp()) / (a - b)
    }
}

/// e^{zt}[z0, z1, z2], symmetric in its nodes.
pub fn second(nodes: [Complex64; 3], t: f64) -> Complex64 {
    // Put the two nodes farthest apart on the outside of the quotient.
    let [a, b, c] = nodes;
    let (dab, dbc, dac) = ((a - b).norm(), (b - c).norm(), (a - c).norm());
    let (lo, mid, hi) = if dac >= dab && dac >= dbc {
        (a, b, c)
    } else if dab >= dbc {
        (a, c, b)
    } else {
        (b, a, c)
    };
    let spread = (lo - hi).norm();
    if spread * t >= CLOSE {
        return (first(lo, mid, t) - first(mid, hi, t)) / (lo - hi);
    }
    // All three within 1/t of each other: expand about the middle node.
    // e^{zt}[mid+d0, mid, mid+d2] = e^{mid·t} Σ_{n≥2} tⁿ/n! · h_{n−2}(d0, d2)
    //                              = e^{mid·t} t² Σ_{n≥2} h_{n−2}(d0·t, d2·t)/n!,
    // where h_k(d0, d2) = Σ_j d0^j d2^{k−j} is the complete homogeneous polynomial. The
    // scaled form keeps every factor near 1 (|dᵢ·t| < 1): with tⁿ and dᵏ apart, a long
    // time over close nodes (t = 1e23 s, |d| = 1e-24 s⁻¹) overflowed one to ∞ and the
    // other to 0, and their product was NaN.
    let (u0, u2) = ((lo - mid) * t, (hi - mid) * t);
    let u_max = u0.norm().max(u2.norm());
    let mut sum = Complex64::new(0.0, 0.0);
    let mut coeff = 0.5; // 1/n! at n = 2
    let mut h = Complex64::new(1.0, 0.0); // h_0
    let mut u2_pow = Complex64::new(1.0, 0.0); // u2^k
    let mut u_max_pow = 1.0; // u_max^k
    for n in 2..60 {
        let term = h * coeff;
        sum += term;
        // Stop on the bound |h_k| ≤ (k+1)·u_max^k, not on the term itself: a term can
        // vanish while later ones do not (h_k = 0 for every odd k when d0 = −d2, as for
        // the nodes 0, ±iω0 of an undamped wing under a constant force).
        if n > 4 && coeff * (n - 1) as f64 * u_max_pow <= 1e-18 * sum.norm() {
            break;
        }
        // h_{k+1} = u0·h_k + u2^{k+1}
        u2_pow *= u2;
        h = u0 * h + u2_pow;
        u_max_pow *= u_max;
        coeff /= (n + 1) as f64;
    }
    (mid * t).exp() * sum * (t * t)
}

/// d/dt e^{zt}[z0, z1, z2] = (z·e^{zt})[z0, z1, z2] = z_j·e^{zt}[z0, z1, z2] + e^{zt}[others],
/// by Leibniz's rule for divided differences; z_j is the node of least size, so the
/// product adds as little rounding as it can.
pub fn second_rate(nodes: [Complex64; 3], t: f64) -> Complex64 {
    let j = (0..3)
        .min_by(|&i, &k| nodes[i].norm().total_cmp(&nodes[k].norm()))
        .unwrap_or(0);
    let others: Vec<Complex64> = (0..3).filter(|&i| i != j).map(|i| nodes[i]).collect();
    nodes[j] * second(nodes, t) + first(others[0], others[1], t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn first_matches_quotient_and_limit() {
        let (a, b, t) = (c(-1.0, 2.0), c(0.5, -1.0), 1.3);
        let direct = ((a * t).exp() - (b * t).exp()) / (a - b);
        assert!((first(a, b, t) - direct).norm() < 1e-14);
        let same = first(a, a, t);
        assert!((same - (a * t).exp() * t).norm() < 1e-14);
    }

    #[test]
    fn second_of_three_equal_nodes_is_half_t_squared_exp() {
        let z = c(-0.3, 0.7);
        for t in [0.0, 0.1, 1.0, 5.0] {
            let got = second([z, z, z], t);
            let want = (z * t).exp() * (0.5 * t * t);
            assert!(
                (got - want).norm() <= 1e-15 * want.norm().max(1e-300),
                "{t}"
            );
        }
    }

    #[test]
    fn second_stays_finite_for_long_times_over_close_nodes() {
        // An undamped wing with ω0 = 1e-24 s⁻¹ under a constant force, watched for 1e23 s.
        let w0 = 1.0540925533894598e-24;
        let nodes = [c(0.0, 0.0), c(0.0, w0), c(0.0, -w0)];
        for t in [1e22, 1.9869176531592203e23, 3.9738353063184405e23, 4.7e25] {
            let got = second(nodes, t);
            // e^{zt}[0, iω0, −iω0] = (1 − cos ω0t)/ω0² = 2·sin²(ω0t/2)/ω0².
            let want = 2.0 * (0.5 * w0 * t).sin().powi(2) / (w0 * w0);
            assert!(
                (got.re - want).abs() <= 1e-12 * want.abs(),
                "{t}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn second_is_continuous_when_nodes_merge() {
        let (a, b, t) = (c(0.0, 3.0), c(-1.0, 0.0), 2.0);
        let merged = second([a, a, b], t);
        for eps in [1e-3, 1e-6, 1e-9, 1e-12] {
            let near = second([a, a + c(eps, eps), b], t);
            assert!((near - merged).norm() < 10.0 * eps * merged.norm(), "{eps}");
        }
    }
}
