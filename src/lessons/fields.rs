//! The names a lesson may use: placeholders for live values, conditions, figures.

use crate::describe;
use crate::format::{complex, num, sig};
use crate::model::{Analysis, Curves, DampingCase};
use num_complex::Complex64;

/// A live value a lesson can write with `{name}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    Mass,
    Stiffness,
    Damping,
    Force,
    Omega,
    X0,
    V0,
    P,
    TwoP,
    Omega0,
    Omega0Sq,
    Zeta,
    ForceOverMass,
    OmegaRatio,
    Case,
    Disc,
    R1,
    R2,
    OmegaD,
    PRe,
    PIm,
    POfIOmega,
    PAbs,
    PPrime,
    Gain,
    Amplitude,
    Phi,
    PhiDeg,
    ArctanPhi,
    ArctanPhiDeg,
    Equation,
    NormalizedEquation,
    CharEquation,
    Xp,
    XcForm,
    Xc,
    X,
    OmegaR,
    OmegaRSq,
    TwoPSq,
    PeakA,
    ResonanceSentence,
    Q,
    Bandwidth,
    BandwidthApprox,
    OmegaLower,
    OmegaUpper,
    BandwidthSentence,
    Xp0,
    Vp0,
    Y0,
    Y1,
    C1,
    C2,
    SettlingTime,
    Residual,
    RelativeResidual,
    BCritical,
    StaticDeflection,
    PhaseDelay,
    PAbsSq,
    XpCos,
    XpSin,
    XpRational,
    CosPhi,
    SinPhi,
    DnBelow,
    DnAbove,
    D2nPeak,
    Slope,
    EnergyPerCycle,
    MeanPower,
    PowerMax,
    PowerAtOmegaR,
    KineticMax,
    PotentialMax,
    Period,
    AmplitudeAtOmega0,
    StoredAtOmega0,
    LossAtOmega0,
    QEnergy,
    PowerLower,
    PowerUpper,
    PowerBandwidth,
    GainDb,
    PeakDb,
    GainDbOmega0,
    OmegaSq,
    ResonantD,
    ConstantK,
    SineC,
    SineD,
    Matrix,
    Eigen1,
    Eigen2,
    Portrait,
    PortraitPaths,
    EulerH,
    EulerT,
    EulerN,
    EulerX,
    EulerV,
    ExactX,
    ExactV,
    EulerError,
    EulerX1,
    EulerV1,
    EulerGain,
    EulerPeriodGain,
    EulerFactor,
    ExactFactor,
    EulerStableH,
    FreePeriod,
    FreqD,
    Freq0,
    LogDec,
    LogDecApprox,
    PeakRatio,
    HalfLife,
    FirstRest,
    FirstZero,
    BPeak,
    FourOverP,
    Envelope2Pct,
    OmegaDSq,
    EnergyRate,
    CycleLoss,
    TwoPiOverQ,
}

const FIELDS: &[(&str, Field)] = &[
    ("m", Field::Mass),
    ("k", Field::Stiffness),
    ("b", Field::Damping),
    ("F0", Field::Force),
    ("omega", Field::Omega),
    ("x0", Field::X0),
    ("v0", Field::V0),
    ("p", Field::P),
    ("two_p", Field::TwoP),
    ("omega0", Field::Omega0),
    ("omega0_sq", Field::Omega0Sq),
    ("zeta", Field::Zeta),
    ("F_over_m", Field::ForceOverMass),
    ("omega_ratio", Field::OmegaRatio),
    ("case", Field::Case),
    ("disc", Field::Disc),
    ("r1", Field::R1),
    ("r2", Field::R2),
    ("omega_d", Field::OmegaD),
    ("p_re", Field::PRe),
    ("p_im", Field::PIm),
    ("p_of_i_omega", Field::POfIOmega),
    ("p_abs", Field::PAbs),
    ("p_prime", Field::PPrime),
    ("gain", Field::Gain),
    ("A", Field::Amplitude),
    ("phi", Field::Phi),
    ("phi_deg", Field::PhiDeg),
    ("arctan_phi", Field::ArctanPhi),
    ("arctan_phi_deg", Field::ArctanPhiDeg),
    ("equation", Field::Equation),
    ("normalized_equation", Field::NormalizedEquation),
    ("char_equation", Field::CharEquation),
    ("xp", Field::Xp),
    ("xc_form", Field::XcForm),
    ("xc", Field::Xc),
    ("X", Field::X),
    ("omega_r", Field::OmegaR),
    ("omega_r_sq", Field::OmegaRSq),
    ("two_p_sq", Field::TwoPSq),
    ("peak_A", Field::PeakA),
    ("resonance_sentence", Field::ResonanceSentence),
    ("Q", Field::Q),
    ("bandwidth", Field::Bandwidth),
    ("bandwidth_approx", Field::BandwidthApprox),
    ("omega_lower", Field::OmegaLower),
    ("omega_upper", Field::OmegaUpper),
    ("bandwidth_sentence", Field::BandwidthSentence),
    ("xp0", Field::Xp0),
    ("vp0", Field::Vp0),
    ("y0", Field::Y0),
    ("y1", Field::Y1),
    ("c1", Field::C1),
    ("c2", Field::C2),
    ("settling_time", Field::SettlingTime),
    ("residual", Field::Residual),
    ("relative_residual", Field::RelativeResidual),
    ("b_critical", Field::BCritical),
    ("A0", Field::StaticDeflection),
    ("phase_delay", Field::PhaseDelay),
    ("N", Field::PAbsSq),
    ("xp_cos", Field::XpCos),
    ("xp_sin", Field::XpSin),
    ("xp_rational", Field::XpRational),
    ("cos_phi", Field::CosPhi),
    ("sin_phi", Field::SinPhi),
    ("dN_below", Field::DnBelow),
    ("dN_above", Field::DnAbove),
    ("d2N_peak", Field::D2nPeak),
    ("slope", Field::Slope),
    ("energy_per_cycle", Field::EnergyPerCycle),
    ("mean_power", Field::MeanPower),
    ("power_max", Field::PowerMax),
    ("power_at_omega_r", Field::PowerAtOmegaR),
    ("KE_max", Field::KineticMax),
    ("PE_max", Field::PotentialMax),
    ("period", Field::Period),
    ("A_omega0", Field::AmplitudeAtOmega0),
    ("stored_omega0", Field::StoredAtOmega0),
    ("loss_omega0", Field::LossAtOmega0),
    ("Q_energy", Field::QEnergy),
    ("power_lower", Field::PowerLower),
    ("power_upper", Field::PowerUpper),
    ("power_bandwidth", Field::PowerBandwidth),
    ("gain_dB", Field::GainDb),
    ("peak_dB", Field::PeakDb),
    ("gain_dB_omega0", Field::GainDbOmega0),
    ("omega_sq", Field::OmegaSq),
    ("resonant_D", Field::ResonantD),
    ("constant_K", Field::ConstantK),
    ("sine_C", Field::SineC),
    ("sine_D", Field::SineD),
    ("matrix", Field::Matrix),
    ("eigen1", Field::Eigen1),
    ("eigen2", Field::Eigen2),
    ("portrait", Field::Portrait),
    ("portrait_paths", Field::PortraitPaths),
    ("euler_h", Field::EulerH),
    ("euler_t", Field::EulerT),
    ("euler_n", Field::EulerN),
    ("euler_x", Field::EulerX),
    ("euler_v", Field::EulerV),
    ("exact_x", Field::ExactX),
    ("exact_v", Field::ExactV),
    ("euler_error", Field::EulerError),
    ("euler_x1", Field::EulerX1),
    ("euler_v1", Field::EulerV1),
    ("euler_gain", Field::EulerGain),
    ("euler_period_gain", Field::EulerPeriodGain),
    ("euler_factor", Field::EulerFactor),
    ("exact_factor", Field::ExactFactor),
    ("euler_stable_h", Field::EulerStableH),
    ("free_period", Field::FreePeriod),
    ("freq_d", Field::FreqD),
    ("freq0", Field::Freq0),
    ("log_dec", Field::LogDec),
    ("log_dec_approx", Field::LogDecApprox),
    ("peak_ratio", Field::PeakRatio),
    ("half_life", Field::HalfLife),
    ("first_rest", Field::FirstRest),
    ("first_zero", Field::FirstZero),
    ("b_peak", Field::BPeak),
    ("four_over_p", Field::FourOverP),
    ("envelope_2pct", Field::Envelope2Pct),
    ("omega_d_sq", Field::OmegaDSq),
    ("energy_rate", Field::EnergyRate),
    ("cycle_loss", Field::CycleLoss),
    ("two_pi_over_Q", Field::TwoPiOverQ),
];

const NONE: &str = "none";

fn opt(v: Option<f64>) -> String {
    v.map_or_else(|| NONE.to_string(), num)
}

impl Field {
    /// The placeholder called `name`, looked up in a table built once: a lesson folder
    /// may hold a hundred thousand of them.
    pub fn from_name(name: &str) -> Option<Field> {
        use std::collections::HashMap;
        use std::sync::OnceLock;
        static BY_NAME: OnceLock<HashMap<&'static str, Field>> = OnceLock::new();
        BY_NAME
            .get_or_init(|| FIELDS.iter().copied().collect())
            .get(name)
            .copied()
    }

    pub fn names() -> impl Iterator<Item = &'static str> {
        FIELDS.iter().map(|(n, _)| *n)
    }

    /// The value as the lesson prints it.
    pub fn value(self, a: &Analysis, curves: &Curves) -> String {
        let pr = &a.params;
        // What x_c must supply at t = 0, by the rule the constants were fitted with: a
        // difference that is only rounding is 0 (x0 set to x_p(0) leaves no 4e-17 m).
        let snap = crate::model::tolerance::snap;
        let (xp0, vp0) = a.particular_start;
        let y = (
            snap(pr.x0 - xp0, pr.x0.abs().max(xp0.abs())),
            snap(pr.v0 - vp0, pr.v0.abs().max(vp0.abs())),
        );
        match self {
            Field::Mass => num(pr.mass),
            Field::Stiffness => num(pr.stiffness),
            Field::Damping => describe::param_value(a, crate::model::Param::Damping),
            Field::Force => num(pr.force),
            Field::Omega => num(pr.omega),
            Field::X0 => num(pr.x0),
            Field::V0 => num(pr.v0),
            Field::P => sig(a.p, describe::case_digits(a)),
            Field::TwoP => sig(2.0 * a.p, describe::case_digits(a)),
            Field::Omega0 => num(a.omega0),
            Field::Omega0Sq => sig(a.omega0_sq, describe::peak_digits(a)),
            Field::Zeta => a
                .zeta
                .map_or_else(|| NONE.to_string(), |z| sig(z, describe::case_digits(a))),
            Field::ForceOverMass => num(a.force_per_mass),
            Field::OmegaRatio => opt((a.omega0 > 0.0).then(|| pr.omega / a.omega0)),
            Field::Case => describe::case_words(a),
            Field::Disc => num(a.disc()),
            Field::R1 => complex(a.roots.shown[0], describe::case_digits(a)),
            Field::R2 => complex(a.roots.shown[1], describe::case_digits(a)),
            Field::OmegaD => opt(a.damped_frequency),
            Field::PRe => num(a.p_of_i_omega.re),
            Field::PIm => num(a.p_of_i_omega.im),
            Field::POfIOmega => complex(a.p_of_i_omega, 4),
            Field::PAbs => num(a.p_of_i_omega.norm()),
            Field::PPrime => complex(Complex64::new(2.0 * a.p, 2.0 * pr.omega), 4),
            Field::Gain => opt(a.gain()),
            Field::Amplitude => opt(a.amplitude()),
            Field::Phi => opt(a.phase()),
            Field::PhiDeg => opt(a.phase().map(f64::to_degrees)),
            Field::ArctanPhi => opt(a.naive_arctan_phase()),
            Field::ArctanPhiDeg => opt(a.naive_arctan_phase().map(f64::to_degrees)),
            Field::Equation => describe::equation(a),
            Field::NormalizedEquation => describe::normalized_equation(a),
            Field::CharEquation => describe::characteristic_equation(a),
            Field::Xp => describe::particular(a),
            Field::XcForm => describe::complementary_form(a).to_string(),
            Field::Xc => describe::complementary(a),
            Field::X => describe::general_solution(a),
            Field::OmegaR => opt(a.resonance.omega_r()),
            Field::OmegaRSq => sig(
                crate::model::response::resonance_sq(a.p, a.omega0_sq),
                describe::peak_digits(a),
            ),
            Field::TwoPSq => sig(2.0 * a.p * a.p, describe::peak_digits(a)),
            Field::PeakA => opt(a.resonance.peak_amplitude()),
            Field::ResonanceSentence => describe::resonance_sentence(a),
            Field::Q => opt(a.quality_factor),
            Field::Bandwidth => opt(a.half_power.and_then(|h| h.width())),
            Field::BandwidthApprox => opt(a.approximate_bandwidth()),
            Field::OmegaLower => opt(a.half_power.and_then(|h| h.lower)),
            Field::OmegaUpper => opt(a.half_power.map(|h| h.upper)),
            Field::BandwidthSentence => describe::bandwidth_sentence(a),
            Field::Xp0 => num(a.particular_start.0),
            Field::Vp0 => num(a.particular_start.1),
            Field::Y0 => num(y.0),
            Field::Y1 => num(y.1),
            Field::C1 => num(a.c1),
            Field::C2 => num(a.c2),
            Field::SettlingTime => opt(a.settling_time),
            Field::Residual => crate::format::sig(curves.residual, 2),
            Field::RelativeResidual => crate::format::sig(curves.relative_residual, 2),
            // b = 2√(mk) makes p = ω0.
            Field::BCritical => num(2.0 * (pr.mass * pr.stiffness).sqrt()),
            Field::StaticDeflection => {
                opt((pr.stiffness > 0.0).then(|| pr.force.abs() / pr.stiffness))
            }
            Field::PhaseDelay => opt(a
                .phase()
                .filter(|_| pr.omega > 0.0)
                .map(|phi| phi / pr.omega)),
            Field::PAbsSq => num(a.p_of_i_omega.norm_sqr()),
            Field::XpCos => opt(describe::rationalised(a).map(|r| r.0)),
            Field::XpSin => opt(describe::rationalised(a).map(|r| r.1)),
            Field::XpRational => describe::rationalised_form(a),
            // cos(π/2) is 6.1e-17 in floating point: only rounding beside 1.
            Field::CosPhi => opt(a
                .phase()
                .map(|phi| crate::model::tolerance::snap(phi.cos(), 1.0))),
            Field::SinPhi => opt(a
                .phase()
                .map(|phi| crate::model::tolerance::snap(phi.sin(), 1.0))),
            Field::DnBelow => opt(a.resonance.omega_r().map(|w| dn_dw(a, 0.9 * w))),
            Field::DnAbove => opt(a.resonance.omega_r().map(|w| dn_dw(a, 1.1 * w))),
            // d²N/dω² = 12ω² − 4(ω0² − 2p²), which is 8ω_r² at ω_r.
            Field::D2nPeak => opt(a.resonance.omega_r().map(|w| 8.0 * w * w)),
            // y1 + p·y0: the critically damped c2, which the near-critical constants share.
            Field::Slope => num(crate::model::tolerance::snap(
                y.1 + a.p * y.0,
                y.1.abs().max((a.p * y.0).abs()),
            )),
            Field::EnergyPerCycle
            | Field::MeanPower
            | Field::PowerMax
            | Field::PowerAtOmegaR
            | Field::KineticMax
            | Field::PotentialMax
            | Field::Period
            | Field::AmplitudeAtOmega0
            | Field::StoredAtOmega0
            | Field::LossAtOmega0
            | Field::QEnergy
            | Field::PowerLower
            | Field::PowerUpper
            | Field::PowerBandwidth
            | Field::GainDb
            | Field::PeakDb
            | Field::GainDbOmega0 => opt(energy_value(self, a)),
            _ => route_value(self, a, curves),
        }
    }
}

/// The placeholders of the other routes to x_p (the trial function, the first-order
/// system and Euler's method) and of the free motion's timing and decay.
fn route_value(f: Field, a: &Analysis, curves: &Curves) -> String {
    use crate::model::system::{self, Portrait};
    use std::f64::consts::{LN_2, PI, TAU};
    let pr = &a.params;
    let n2 = a.p_of_i_omega.norm_sqr();
    let wd = a.damped_frequency;
    // The free motion's decrement, where it rings and decays.
    let decrement = wd.filter(|_| a.p > 0.0).map(|w| TAU * a.p / w);
    let euler = || curves.euler(a);
    let eigen = || system::eigenvalues(system::matrix(pr));
    match f {
        Field::OmegaSq => num(pr.omega * pr.omega),
        Field::ResonantD => opt((a.omega0 > 0.0).then(|| a.force_per_mass / (2.0 * a.omega0))),
        Field::ConstantK => opt((pr.stiffness > 0.0).then(|| pr.force / pr.stiffness)),
        // F0·sin ωt: (ω0² − ω²)C + 2pωD = 0 and −2pωC + (ω0² − ω²)D = F0/m.
        Field::SineC => opt((n2 > 0.0).then(|| -a.force_per_mass * a.p_of_i_omega.im / n2)),
        Field::SineD => opt((n2 > 0.0).then(|| a.force_per_mass * a.p_of_i_omega.re / n2)),
        Field::Matrix => {
            let m = system::matrix(pr);
            let e = |x: f64| num(x + 0.0);
            format!(
                "[[{}, {}], [{}, {}]]",
                e(m[0][0]),
                e(m[0][1]),
                e(m[1][0]),
                e(m[1][1])
            )
        }
        Field::Eigen1 => complex(eigen()[0], describe::case_digits(a)),
        Field::Eigen2 => complex(eigen()[1], describe::case_digits(a)),
        Field::Portrait => Portrait::of(a).name().to_string(),
        Field::PortraitPaths => Portrait::of(a).paths().to_string(),
        Field::EulerH => num(euler().h),
        Field::EulerT => num(euler().t_check),
        Field::EulerN => euler().steps_to_check.to_string(),
        Field::EulerX => num(euler().euler_at_check.0),
        Field::EulerV => num(euler().euler_at_check.1),
        Field::ExactX => num(euler().exact_at_check.0),
        Field::ExactV => num(euler().exact_at_check.1),
        Field::EulerError => opt(euler().percent_error(a)),
        Field::EulerX1 => num(euler().first().0),
        Field::EulerV1 => num(euler().first().1),
        Field::EulerGain => sig(system::energy_gain(a, euler().h), 5),
        // The amplitude over one free period of 2π/ω0: √(1 + ω0²h²) per step.
        Field::EulerPeriodGain => opt((a.omega0 > 0.0).then(|| {
            let h = euler().h;
            system::energy_gain(a, h).powf(PI / (a.omega0 * h))
        })),
        Field::EulerFactor => sig(system::step_factor(a, euler().h).0, 5),
        Field::ExactFactor => sig(system::step_factor(a, euler().h).1, 5),
        Field::EulerStableH => opt(system::stable_step(a)),
        Field::FreePeriod => opt(wd.map(|w| TAU / w)),
        Field::FreqD => opt(wd.map(|w| w / TAU)),
        Field::Freq0 => num(a.omega0 / TAU),
        Field::LogDec => opt(decrement),
        Field::LogDecApprox => opt(decrement.map(|_| TAU * a.p / a.omega0)),
        Field::PeakRatio => opt(decrement.map(|d| (-d).exp())),
        Field::HalfLife => opt((a.p > 0.0).then(|| LN_2 / a.p)),
        Field::FirstRest => opt(wd.map(|w| PI / w)),
        // Released from rest: x = x0·e^(−pt)(cos ω_d t + (p/ω_d)·sin ω_d t) = 0 first at
        // ω_d·t = π − arctan(ω_d/p).
        Field::FirstZero => opt(wd.map(|w| (PI - w.atan2(a.p)) / w)),
        Field::BPeak => num((2.0 * pr.mass * pr.stiffness).sqrt()),
        Field::FourOverP => opt((a.p > 0.0).then(|| 4.0 / a.p)),
        Field::Envelope2Pct => opt((a.p > 0.0).then(|| 50f64.ln() / a.p)),
        Field::OmegaDSq => opt(wd.map(|w| w * w)),
        Field::EnergyRate => num(2.0 * a.p),
        Field::CycleLoss => opt(decrement.map(|d| 1.0 - (-2.0 * d).exp())),
        Field::TwoPiOverQ => opt(a.quality_factor.map(|q| TAU / q)),
        _ => String::new(),
    }
}

/// The energy and power placeholders (`model::energy`), None where a value does not exist.
fn energy_value(f: Field, a: &Analysis) -> Option<f64> {
    use crate::model::energy;
    let pr = &a.params;
    let steady = energy::steady(a);
    let half = energy::power_half_points(a);
    let q = energy::q_energies(a);
    match f {
        Field::EnergyPerCycle => steady.map(|s| s.per_cycle),
        // ½·b·ω²·A²: 0 under a steady push (nothing moves in the steady state), None only
        // where the response is unbounded.
        Field::MeanPower => energy::mean_power_at(a, pr.omega),
        Field::PowerMax => energy::power_peak(a).map(|p| p.1),
        Field::PowerAtOmegaR => a
            .resonance
            .omega_r()
            .and_then(|w| energy::mean_power_at(a, w)),
        Field::KineticMax => steady.map(|s| s.kinetic_peak),
        Field::PotentialMax => steady.map(|s| s.potential_peak),
        Field::Period => (pr.omega > 0.0).then(|| std::f64::consts::TAU / pr.omega),
        Field::AmplitudeAtOmega0 => q.and_then(|_| a.amplitude_at(a.omega0)),
        Field::StoredAtOmega0 => q.map(|q| q.0),
        Field::LossAtOmega0 => q.map(|q| q.1),
        Field::QEnergy => q.map(|(stored, lost)| std::f64::consts::TAU * stored / lost),
        Field::PowerLower => half.and_then(|h| h.0),
        Field::PowerUpper => half.map(|h| h.1),
        // ω₊ − ω₋ = 2p exactly (the points are √(ω0² + p²) ± p).
        Field::PowerBandwidth => half.and_then(|(lo, _)| lo.map(|_| 2.0 * a.p)),
        Field::GainDb => energy::gain_db(a, pr.omega),
        Field::PeakDb => a.resonance.omega_r().and_then(|w| energy::gain_db(a, w)),
        Field::GainDbOmega0 => energy::gain_db(a, a.omega0),
        _ => None,
    }
}

/// dN/dω = 4ω(ω² − ω0² + 2p²), the slope of N = |p(iω)|² at ω.
fn dn_dw(a: &Analysis, omega: f64) -> f64 {
    4.0 * omega * (omega * omega - crate::model::response::resonance_sq(a.p, a.omega0_sq))
}

/// A fact about the current parameters that decides whether a paragraph shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cond {
    Undamped,
    Damped,
    Underdamped,
    CriticallyDamped,
    Overdamped,
    Unbounded,
    Bounded,
    Peak,
    NoPeak,
    AboveOmega0,
    BelowOmega0,
    AtOmega0,
    NoSpring,
    AtRest,
    Settles,
    TwoHalfPower,
    OneHalfPower,
    NegativeForce,
    GrowsQuadratically,
    ResidualSmall,
    NoForce,
    StaticDrive,
    NearCritical,
    SettlesAtOnce,
    Oscillates,
    Still,
    EulerPercent,
    EulerGrows,
}

const CONDS: &[(&str, Cond)] = &[
    ("undamped", Cond::Undamped),
    ("damped", Cond::Damped),
    ("underdamped", Cond::Underdamped),
    ("critically_damped", Cond::CriticallyDamped),
    ("overdamped", Cond::Overdamped),
    ("unbounded", Cond::Unbounded),
    ("bounded", Cond::Bounded),
    ("peak", Cond::Peak),
    ("no_peak", Cond::NoPeak),
    ("above_omega0", Cond::AboveOmega0),
    ("below_omega0", Cond::BelowOmega0),
    ("at_omega0", Cond::AtOmega0),
    ("no_spring", Cond::NoSpring),
    ("at_rest", Cond::AtRest),
    ("settles", Cond::Settles),
    ("two_half_power", Cond::TwoHalfPower),
    ("one_half_power", Cond::OneHalfPower),
    ("negative_force", Cond::NegativeForce),
    ("grows_quadratically", Cond::GrowsQuadratically),
    ("residual_small", Cond::ResidualSmall),
    ("no_force", Cond::NoForce),
    ("static_drive", Cond::StaticDrive),
    ("near_critical", Cond::NearCritical),
    ("settles_at_once", Cond::SettlesAtOnce),
    ("oscillates", Cond::Oscillates),
    ("still", Cond::Still),
    ("euler_percent", Cond::EulerPercent),
    ("euler_grows", Cond::EulerGrows),
];

impl Cond {
    pub fn from_name(name: &str) -> Option<Cond> {
        CONDS.iter().find(|(n, _)| *n == name).map(|&(_, c)| c)
    }

    pub fn names() -> impl Iterator<Item = &'static str> {
        CONDS.iter().map(|(n, _)| *n)
    }

    /// The condition in words, as a wing has it (or, `negated`, has it not): what a
    /// checkpoint asked of another wing says it needs.
    pub fn words(self, negated: bool) -> &'static str {
        let (yes, no) = match self {
            Cond::Undamped => ("no damping (b = 0)", "some damping (b > 0)"),
            Cond::Damped => ("some damping (b > 0)", "no damping (b = 0)"),
            Cond::Underdamped => ("underdamping", "a damping that is not under critical"),
            Cond::CriticallyDamped => ("critical damping", "a damping that is not critical"),
            Cond::Overdamped => ("overdamping", "a damping that is not over critical"),
            Cond::Unbounded => ("a response that grows without bound", "a bounded response"),
            Cond::Bounded => ("a bounded response", "a response that grows without bound"),
            Cond::Peak => ("a resonant peak (2p² < ω0²)", "no resonant peak"),
            Cond::NoPeak => ("no resonant peak", "a resonant peak (2p² < ω0²)"),
            Cond::AboveOmega0 => ("ω above ω0", "ω not above ω0"),
            Cond::BelowOmega0 => ("ω below ω0", "ω not below ω0"),
            Cond::AtOmega0 => ("ω = ω0", "ω ≠ ω0"),
            Cond::NoSpring => ("no spring (k = 0)", "a spring (k > 0)"),
            Cond::AtRest => ("a start at rest", "a start away from rest"),
            Cond::Settles => ("a transient that dies away", "a transient that never dies"),
            Cond::TwoHalfPower => ("two half-power points", "fewer than two half-power points"),
            Cond::OneHalfPower => (
                "only the upper half-power point",
                "not one half-power point alone",
            ),
            Cond::NegativeForce => ("F0 < 0", "F0 ≥ 0"),
            Cond::GrowsQuadratically => ("x_p growing like t²", "x_p not growing like t²"),
            Cond::ResidualSmall => (
                "numbers of a size the live check can confirm",
                "numbers too extreme for the live check",
            ),
            Cond::NoForce => ("no drive (F0 = 0)", "a drive (F0 ≠ 0)"),
            Cond::StaticDrive => ("a steady push (ω = 0)", "a drive that oscillates (ω > 0)"),
            Cond::NearCritical => ("ζ within 1% of 1", "ζ not within 1% of 1"),
            Cond::SettlesAtOnce => (
                "a transient that never reaches 1% of A",
                "a transient that reaches 1% of A",
            ),
            Cond::Oscillates => (
                "a free motion that oscillates",
                "a free motion that does not oscillate",
            ),
            Cond::Still => ("a wing that never moves", "a wing that moves"),
            Cond::EulerPercent => (
                "an exact x at Euler's check time large enough to compare",
                "an exact x at Euler's check time too near 0 to compare",
            ),
            Cond::EulerGrows => (
                "Euler's points growing step by step",
                "Euler's points not growing",
            ),
        };
        if negated { no } else { yes }
    }

    pub fn holds(self, a: &Analysis, curves: &Curves) -> bool {
        let omega = a.params.omega;
        // ω = ω0 by the one rule of `tolerance`, as the ERF decided it.
        let at_omega0 = a.at_omega0();
        match self {
            Cond::Undamped => a.case() == DampingCase::Undamped,
            Cond::Damped => a.case() != DampingCase::Undamped,
            Cond::Underdamped => a.case() == DampingCase::Underdamped,
            Cond::CriticallyDamped => a.case() == DampingCase::CriticallyDamped,
            Cond::Overdamped => a.case() == DampingCase::Overdamped,
            Cond::Unbounded => a.unbounded(),
            Cond::Bounded => !a.unbounded(),
            Cond::Peak => a.resonance.omega_r().is_some(),
            Cond::NoPeak => a.resonance.omega_r().is_none(),
            Cond::AboveOmega0 => omega > a.omega0 && !at_omega0,
            Cond::BelowOmega0 => omega < a.omega0 && !at_omega0,
            Cond::AtOmega0 => at_omega0,
            Cond::NoSpring => a.params.stiffness == 0.0,
            Cond::AtRest => a.params.x0 == 0.0 && a.params.v0 == 0.0,
            Cond::Settles => a.settling_time.is_some(),
            Cond::TwoHalfPower => a.half_power.is_some_and(|h| h.lower.is_some()),
            Cond::OneHalfPower => a.half_power.is_some_and(|h| h.lower.is_none()),
            Cond::NegativeForce => a.params.force < 0.0,
            Cond::GrowsQuadratically => {
                matches!(a.particular, crate::model::Particular::Quadratic) && a.unbounded()
            }
            // The numerical check agrees to a millionth of the largest term.
            Cond::ResidualSmall => curves.relative_residual < 1e-6,
            Cond::NoForce => a.params.force == 0.0,
            // ω = 0: the drive is a steady push F0, not a vibration.
            Cond::StaticDrive => omega == 0.0,
            // Not critical, but ζ within 1% of 1: the constants of x_c grow large.
            Cond::NearCritical => {
                matches!(a.case(), DampingCase::Underdamped | DampingCase::Overdamped)
                    && a.zeta.is_some_and(|z| (z - 1.0).abs() < 0.01)
            }
            // |x_c| stays under 1% of A from the start: nothing to wait for.
            Cond::SettlesAtOnce => a.settling_time == Some(0.0),
            // The free motion rings: under- or undamped, with a spring.
            Cond::Oscillates => a.damped_frequency.is_some(),
            // Nothing ever moves: no drive, and a start at rest in equilibrium.
            Cond::Still => a.params.force == 0.0 && a.params.x0 == 0.0 && a.params.v0 == 0.0,
            Cond::EulerPercent => curves.euler(a).percent_error(a).is_some(),
            // Euler's free motion grows along its slower eigenvalue: |1 + hλ| > 1.
            Cond::EulerGrows => {
                crate::model::system::step_factor(a, curves.euler(a).h).0 > 1.0 + 1e-12
            }
        }
    }
}

/// A figure a lesson can show.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Figure {
    Wing,
    Displacement,
    Amplitude,
    Phase,
    PhaseTriangle,
    Roots,
    /// Several wings of different ω0 under one drive.
    Wings,
    Energy,
    Power,
    Bode,
    BodePhase,
    /// The phase plane (x, x'): the wing's path, the free motion and Euler's points.
    PhasePlane,
}

const FIGURES: &[(&str, Figure)] = &[
    ("wing", Figure::Wing),
    ("displacement", Figure::Displacement),
    ("amplitude", Figure::Amplitude),
    ("phase", Figure::Phase),
    ("phase_triangle", Figure::PhaseTriangle),
    ("roots", Figure::Roots),
    ("wings", Figure::Wings),
    ("energy", Figure::Energy),
    ("power", Figure::Power),
    ("bode", Figure::Bode),
    ("bode_phase", Figure::BodePhase),
    ("phase_plane", Figure::PhasePlane),
];

impl Figure {
    pub fn from_name(name: &str) -> Option<Figure> {
        FIGURES.iter().find(|(n, _)| *n == name).map(|&(_, f)| f)
    }

    pub fn names() -> impl Iterator<Item = &'static str> {
        FIGURES.iter().map(|(n, _)| *n)
    }

    /// Every figure, in the order of their names.
    pub fn all() -> impl Iterator<Item = Figure> {
        FIGURES.iter().map(|&(_, f)| f)
    }

    pub fn title(self) -> &'static str {
        match self {
            Figure::Wing => "The wing: mass, spring, damper",
            Figure::Displacement => "Displacement X(t)",
            Figure::Amplitude => "Amplitude A(ω)",
            Figure::Phase => "Phase lag φ(ω)",
            Figure::PhaseTriangle => "Phase triangle of p(iω)",
            Figure::Roots => "Roots in the complex plane",
            Figure::Wings => "Five wings on one drive",
            Figure::Energy => "Energy along X(t)",
            Figure::Power => "Mean power P(ω)",
            Figure::Bode => "Bode plot: gain in dB",
            Figure::BodePhase => "Bode plot: phase lag",
            Figure::PhasePlane => "Phase plane (x, x')",
        }
    }
}

impl Field {
    /// What the value is called where the tutor reports it changing ("A", "ω_r",
    /// "damping case"), in the lesson's own symbols.
    pub fn label(self) -> &'static str {
        match self {
            Field::Mass => "m",
            Field::Stiffness => "k",
            Field::Damping => "b",
            Field::Force => "F0",
            Field::Omega => "ω",
            Field::X0 => "x0",
            Field::V0 => "v0",
            Field::P => "p",
            Field::TwoP => "2p",
            Field::Omega0 => "ω0",
            Field::Omega0Sq => "ω0²",
            Field::Zeta => "ζ",
            Field::ForceOverMass => "F0/m",
            Field::OmegaRatio => "ω/ω0",
            Field::Case => "damping case",
            Field::Disc => "p² − ω0²",
            Field::R1 => "r1",
            Field::R2 => "r2",
            Field::OmegaD => "ω_d",
            Field::PRe => "ω0² − ω²",
            Field::PIm => "2pω",
            Field::POfIOmega => "p(iω)",
            Field::PAbs => "|p(iω)|",
            Field::PPrime => "p'(iω)",
            Field::Gain => "1/|p(iω)|",
            Field::Amplitude => "A",
            Field::Phi => "φ",
            Field::PhiDeg => "φ in degrees",
            Field::ArctanPhi => "arctan(2pω/(ω0² − ω²))",
            Field::ArctanPhiDeg => "arctan(2pω/(ω0² − ω²)) in degrees",
            Field::Equation => "the equation",
            Field::NormalizedEquation => "the equation divided by m",
            Field::CharEquation => "the characteristic equation",
            Field::Xp => "x_p(t)",
            Field::XcForm => "the form of x_c",
            Field::Xc => "x_c(t)",
            Field::X => "X(t)",
            Field::OmegaR => "ω_r",
            Field::OmegaRSq => "ω0² − 2p²",
            Field::TwoPSq => "2p²",
            Field::PeakA => "A(ω_r)",
            Field::ResonanceSentence => "the peak",
            Field::Q => "Q",
            Field::Bandwidth => "the 3 dB bandwidth",
            Field::BandwidthApprox => "Δω ≈ 2p",
            Field::OmegaLower => "ω₋",
            Field::OmegaUpper => "ω₊",
            Field::BandwidthSentence => "the 3 dB points",
            Field::Xp0 => "x_p(0)",
            Field::Vp0 => "x_p'(0)",
            Field::Y0 => "x0 − x_p(0)",
            Field::Y1 => "v0 − x_p'(0)",
            Field::C1 => "c1",
            Field::C2 => "c2",
            Field::SettlingTime => "settling time",
            Field::Residual => "residual",
            Field::RelativeResidual => "relative residual",
            Field::BCritical => "critical b",
            Field::StaticDeflection => "A0 = |F0|/k",
            Field::PhaseDelay => "time lag φ/ω",
            Field::PAbsSq => "N = |p(iω)|²",
            Field::XpCos => "the cos ωt coefficient of x_p",
            Field::XpSin => "the sin ωt coefficient of x_p",
            Field::XpRational => "x_p as a·cos ωt + b·sin ωt",
            Field::CosPhi => "cos φ",
            Field::SinPhi => "sin φ",
            Field::DnBelow => "dN/dω at 0.9·ω_r",
            Field::DnAbove => "dN/dω at 1.1·ω_r",
            Field::D2nPeak => "d²N/dω² at ω_r",
            Field::Slope => "y1 + p·y0",
            Field::EnergyPerCycle => "energy lost per cycle",
            Field::MeanPower => "mean power",
            Field::PowerMax => "largest mean power",
            Field::PowerAtOmegaR => "mean power at ω_r",
            Field::KineticMax => "largest kinetic energy",
            Field::PotentialMax => "largest potential energy",
            Field::Period => "period 2π/ω",
            Field::AmplitudeAtOmega0 => "A(ω0)",
            Field::StoredAtOmega0 => "energy held at ω0",
            Field::LossAtOmega0 => "energy lost per cycle at ω0",
            Field::QEnergy => "2π × held / lost",
            Field::PowerLower => "ω₁, the lower half-power point",
            Field::PowerUpper => "ω₂, the upper half-power point",
            Field::PowerBandwidth => "the half-power bandwidth",
            Field::GainDb => "gain",
            Field::PeakDb => "gain at the peak",
            Field::GainDbOmega0 => "gain at ω0",
            Field::OmegaSq => "ω²",
            Field::ResonantD => "D at resonance",
            Field::ConstantK => "K = F0/k",
            Field::SineC => "C for a sine drive",
            Field::SineD => "D for a sine drive",
            Field::Matrix => "the matrix M",
            Field::Eigen1 => "λ1",
            Field::Eigen2 => "λ2",
            Field::Portrait => "the phase portrait",
            Field::PortraitPaths => "the portrait's paths",
            Field::EulerH => "Euler's step h",
            Field::EulerT => "the time Euler is checked at",
            Field::EulerN => "Euler's steps to it",
            Field::EulerX => "Euler's x",
            Field::EulerV => "Euler's v",
            Field::ExactX => "the exact X",
            Field::ExactV => "the exact X'",
            Field::EulerError => "Euler's percentage error",
            Field::EulerX1 => "x1",
            Field::EulerV1 => "v1",
            Field::EulerGain => "1 + ω0²h²",
            Field::EulerPeriodGain => "Euler's growth over a turn",
            Field::EulerFactor => "|1 + hλ|",
            Field::ExactFactor => "e^(Re λ·h)",
            Field::EulerStableH => "2p/ω0²",
            Field::FreePeriod => "the free period",
            Field::FreqD => "f_d",
            Field::Freq0 => "f0",
            Field::LogDec => "δ",
            Field::LogDecApprox => "2πζ",
            Field::PeakRatio => "x(n+1)/x(n)",
            Field::HalfLife => "ln 2/p",
            Field::FirstRest => "the first rest",
            Field::FirstZero => "the first x = 0",
            Field::BPeak => "√(2mk)",
            Field::FourOverP => "4/p",
            Field::Envelope2Pct => "ln 50/p",
            Field::OmegaDSq => "ω_d²",
            Field::EnergyRate => "2p",
            Field::CycleLoss => "the energy lost a cycle",
            Field::TwoPiOverQ => "2π/Q",
        }
    }

    /// The unit the lesson writes after the value, "" for none (a pure number, words or
    /// a formula).
    pub fn unit(self) -> &'static str {
        match self {
            Field::Mass => "kg",
            Field::Stiffness => "N/m",
            Field::Damping | Field::BCritical => "kg/s",
            Field::Force => "N",
            Field::Omega
            | Field::P
            | Field::TwoP
            | Field::Omega0
            | Field::OmegaD
            | Field::OmegaR
            | Field::Bandwidth
            | Field::BandwidthApprox
            | Field::OmegaLower
            | Field::OmegaUpper
            | Field::PowerLower
            | Field::PowerUpper
            | Field::PowerBandwidth
            | Field::Eigen1
            | Field::Eigen2
            | Field::EnergyRate => "s⁻¹",
            Field::Omega0Sq
            | Field::Disc
            | Field::PRe
            | Field::PIm
            | Field::OmegaRSq
            | Field::TwoPSq
            | Field::PAbs
            | Field::OmegaSq
            | Field::OmegaDSq => "s⁻²",
            Field::ForceOverMass => "N/kg",
            Field::Gain => "s²",
            Field::X0
            | Field::Amplitude
            | Field::PeakA
            | Field::Xp0
            | Field::Y0
            | Field::StaticDeflection
            | Field::XpCos
            | Field::XpSin
            | Field::AmplitudeAtOmega0
            | Field::ConstantK
            | Field::SineC
            | Field::SineD
            | Field::EulerX
            | Field::ExactX
            | Field::EulerX1 => "m",
            Field::V0
            | Field::Vp0
            | Field::Y1
            | Field::Slope
            | Field::ResonantD
            | Field::EulerV
            | Field::ExactV
            | Field::EulerV1 => "m/s",
            Field::Phi | Field::ArctanPhi => "rad",
            Field::PhiDeg | Field::ArctanPhiDeg => "°",
            Field::SettlingTime
            | Field::Period
            | Field::PhaseDelay
            | Field::EulerH
            | Field::EulerT
            | Field::EulerStableH
            | Field::FreePeriod
            | Field::HalfLife
            | Field::FirstRest
            | Field::FirstZero
            | Field::FourOverP
            | Field::Envelope2Pct => "s",
            Field::FreqD | Field::Freq0 => "Hz",
            Field::BPeak => "kg/s",
            Field::EulerError => "%",
            Field::EnergyPerCycle
            | Field::KineticMax
            | Field::PotentialMax
            | Field::StoredAtOmega0
            | Field::LossAtOmega0 => "J",
            Field::MeanPower | Field::PowerMax | Field::PowerAtOmegaR => "W",
            Field::GainDb | Field::PeakDb | Field::GainDbOmega0 => "dB",
            Field::Residual => "N",
            Field::DnBelow | Field::DnAbove => "s⁻³",
            Field::D2nPeak => "s⁻²",
            Field::PAbsSq => "s⁻⁴",
            _ => "",
        }
    }
}
