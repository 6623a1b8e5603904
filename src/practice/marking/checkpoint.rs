//! Lesson checkpoints, where they meet Practice: a prediction marked with Practice's
//! answer reader, and each misconception explained and tied to the Practice topic whose
//! review it brings back.

use crate::lessons::checkpoint::{Ask, Checkpoint, Idea, Outcome, letter, quantity};
use crate::model::Analysis;
use crate::practice::answer::{Typed, parse as parse_answer};
use crate::practice::question::{Misconception, Topic};

/// The idea in one line, as the student is told it.
pub fn explanation(idea: Idea) -> &'static str {
    match idea {
        Idea::Practice(id) => Misconception::from_id(id).map_or("", Misconception::explanation),
        own => own.own_explanation().unwrap_or(""),
    }
}

/// The Practice topic behind the idea, brought back for review when a checkpoint reveals it.
pub fn topic(idea: Idea) -> Option<Topic> {
    Some(match idea {
        Idea::Practice(id) => return Misconception::from_id(id).map(Misconception::topic),
        Idea::DampedPeakInfinite
        | Idea::PeakRisesWithDamping
        | Idea::PeakVanishesEarly
        | Idea::PeakOutlivesDamping => Topic::ResonantFrequency,
        Idea::SteadyAtNatural | Idea::ForcedMotionDies => Topic::SteadyState,
        Idea::InstantResonance => Topic::PureResonance,
        Idea::PowerInPhase => Topic::AveragePower,
        Idea::SuperpositionBreaks => Topic::GeneralSolution,
        Idea::ConstantsFromStart => Topic::IvpSolution,
        Idea::StifferSlower => Topic::NaturalFrequency,
        Idea::EulerKeepsEnergy => Topic::EulerStep,
    })
}

/// Marks a choice key (`a`…) or a typed number (read as Practice reads answers).
pub fn mark(cp: &Checkpoint, input: &str, a: &Analysis) -> Result<Outcome, String> {
    let input = input.trim();
    match &cp.ask {
        Ask::Choices(choices) => {
            let mut cs = input.chars();
            let (Some(c), None) = (cs.next(), cs.next()) else {
                return Err(format!(
                    "press a letter, a to {}",
                    letter(choices.len().saturating_sub(1))
                ));
            };
            let c = c.to_ascii_lowercase();
            let i = (0..choices.len())
                .find(|&i| letter(i) == c)
                .ok_or_else(|| {
                    format!(
                        "press a letter, a to {}",
                        letter(choices.len().saturating_sub(1))
                    )
                })?;
            let ch = &choices[i];
            let (after, curves) = cp.after(a);
            let right = cp
                .right_choices(a, &after, &curves)
                .get(i)
                .copied()
                .unwrap_or(false);
            Ok(Outcome {
                right,
                given: c.to_string(),
                // A choice right for this wing reveals nothing, whatever it would elsewhere.
                idea: ch.idea.filter(|_| !right),
                see: ch.see.filter(|_| !right),
            })
        }
        Ask::Number { answer, tolerance } => {
            let typed = parse_answer(input).map_err(|e| e.message)?;
            let value = match typed {
                Typed::Values(v) if v.len() == 1 && v[0].im == 0.0 => v[0].re,
                _ => return Err("type one number".to_string()),
            };
            let want = quantity(answer, a).ok_or_else(|| {
                "this wing has no such value: the checkpoint does not apply".to_string()
            })?;
            let right = (value - want).abs() <= tolerance * want.abs().max(f64::MIN_POSITIVE);
            Ok(Outcome {
                right,
                given: crate::format::num(value),
                idea: None,
                see: None,
            })
        }
    }
}
