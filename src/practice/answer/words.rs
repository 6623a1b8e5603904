//! Damping cases and `none` typed as words.

use super::key::Category;

pub(super) enum WordMatch {
    One(Category),
    Ambiguous(Vec<&'static str>),
    NoWord,
}

/// Names a student may type for each category, with separators removed.
const WORDS: &[(&str, Category)] = &[
    ("undamped", Category::Undamped),
    ("underdamped", Category::Underdamped),
    ("lightdamping", Category::Underdamped),
    ("lightlydamped", Category::Underdamped),
    ("light", Category::Underdamped),
    ("criticallydamped", Category::CriticallyDamped),
    ("criticaldamping", Category::CriticallyDamped),
    ("critical", Category::CriticallyDamped),
    ("overdamped", Category::Overdamped),
    ("heavydamping", Category::Overdamped),
    ("heavilydamped", Category::Overdamped),
    ("heavy", Category::Overdamped),
    ("none", Category::None),
    ("nopeak", Category::None),
    ("noresonance", Category::None),
    ("doesnotexist", Category::None),
];

/// Phrases matched whole, never by a prefix (so that `no` stays `none`): b = 0 in the
/// words of a mechanics course.
const PHRASES: &[(&str, Category)] = &[
    ("nodamping", Category::Undamped),
    ("zerodamping", Category::Undamped),
    ("notdamped", Category::Undamped),
    ("simpleharmonic", Category::Undamped),
    ("simpleharmonicmotion", Category::Undamped),
    ("simpleharmonicoscillation", Category::Undamped),
    ("simpleharmonicoscillations", Category::Undamped),
    ("shm", Category::Undamped),
    ("itisundamped", Category::Undamped),
    ("itisunderdamped", Category::Underdamped),
    ("itisoverdamped", Category::Overdamped),
    ("itiscriticallydamped", Category::CriticallyDamped),
];

pub(super) fn word(text: &str) -> WordMatch {
    let squashed: String = text
        .chars()
        .filter(|c| !matches!(c, ' ' | '-' | '_' | '\t'))
        .flat_map(char::to_lowercase)
        .collect();
    if squashed.is_empty() || !squashed.chars().all(|c| c.is_ascii_lowercase()) {
        return WordMatch::NoWord;
    }
    if let Some(&(_, c)) = WORDS.iter().chain(PHRASES).find(|(w, _)| *w == squashed) {
        return WordMatch::One(c);
    }
    if squashed.len() < 2 {
        return WordMatch::NoWord;
    }
    let mut found: Vec<Category> = Vec::new();
    for &(w, c) in WORDS {
        if w.starts_with(&squashed) && !found.contains(&c) {
            found.push(c);
        }
    }
    match found.as_slice() {
        [] => WordMatch::NoWord,
        [one] => WordMatch::One(*one),
        many => WordMatch::Ambiguous(many.iter().map(|c| c.label()).collect()),
    }
}
