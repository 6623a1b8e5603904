//! The checkpoint in `lesson N --print`: the question and its choices, a fold line, then
//! the answer, the change with its values before and after, and the explanation.

use super::Out;
use crate::lessons::Lesson;
use crate::lessons::checkpoint::{Ask, label, letter, one_line, opening};
use crate::model::{Analysis, Curves};

/// The line to fold the handout along: the answer is printed below it.
pub const FOLD: &str = "- - - - - - - - fold here: the answer is below - - - - - - - -";

pub(super) fn print(out: &mut Out, lesson: &Lesson, a: &Analysis, c: &Curves) {
    let Some(cp) = &lesson.checkpoint else {
        return;
    };
    out.blank();
    out.heading("Checkpoint", '-');
    if let Some(why) = cp.not_for(a, c) {
        let mut why = format!("{why}; print it for Airplane W");
        if let Some(first) = why.get(..1) {
            why = first.to_uppercase() + &why[1..];
        }
        out.para(&format!("{why}."));
        return;
    }
    let (question, choices) = cp.asked(a, c);
    out.para(&question);
    for choice in &choices {
        out.hanging(&format!("  {choice}"), 5);
    }
    if let Ask::Number { .. } = cp.ask {
        out.para("  Your prediction (a number): ______");
    }
    out.blank();
    out.para(FOLD);
    out.blank();
    out.para(&format!("Answer: {}", cp.right_answer(a, c)));
    let after = cp.changed(a).ok().map(|p| {
        let a2 = Analysis::new(&p);
        let c2 = Curves::new(&a2);
        (a2, c2)
    });
    let (a2, c2) = match &after {
        Some((a2, c2)) => (a2, c2),
        None => (a, c),
    };
    if let Some(change) = &cp.change {
        out.para(&one_line(&change.render(a2, c2)));
    } else if !cp.watch.is_empty() && after.is_some() {
        let what: Vec<String> = cp
            .watch
            .iter()
            .map(|(n, f)| format!("{} {} → {}", label(n), f.value(a, c), f.value(a2, c2)))
            .collect();
        out.para(&format!("What happens: {}.", what.join("; ")));
    }
    out.para(&one_line(&cp.explain.render(a2, c2)));
    if let Ask::Choices(choices) = &cp.ask {
        // What each choice that is wrong for this wing reveals.
        let right = cp.right_choices(a, a2, c2);
        for (i, ch) in choices.iter().enumerate() {
            if right.get(i).copied().unwrap_or(false) {
                continue;
            }
            if let (Some(idea), Some(n)) = (ch.idea, ch.see) {
                let see = opening(lesson, n, a, c)
                    .map(|(w, shown)| {
                        let note = if shown {
                            ""
                        } else {
                            ", not printed for this wing"
                        };
                        format!(" See the paragraph “{w}”{note}.")
                    })
                    .unwrap_or_default();
                out.hanging(
                    &format!(
                        "  {}) {}: {}{see}",
                        letter(i),
                        idea.id(),
                        crate::practice::marking::checkpoint::explanation(idea)
                    ),
                    5,
                );
            }
        }
    }
}
