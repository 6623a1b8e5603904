//! The one line editor: the parameter value box and the Practice answer line both type
//! into a [`LineEdit`], so a key edits the same way in each, as it does in a shell.

/// An edit the line takes: a character typed, or one of a shell's line-editing keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EditKey {
    Insert(char),
    /// The character before the cursor (Backspace, Ctrl-H).
    Backspace,
    /// The character under the cursor (Delete, Ctrl-D).
    Delete,
    /// The cursor a character left or right (← →, Ctrl-B Ctrl-F).
    Left,
    Right,
    /// The cursor to the start or the end (Home End, Ctrl-A Ctrl-E).
    Home,
    End,
    /// Ctrl-U: everything before the cursor.
    KillToStart,
    /// Ctrl-K: everything from the cursor on.
    KillToEnd,
    /// Ctrl-W (Alt-Backspace): the word before the cursor, and the spaces after it.
    KillWord,
    /// Alt-D: the word after the cursor.
    KillWordForward,
    /// Alt-B Alt-F (Ctrl-← Ctrl-→): the cursor to the start of this or the last word, or
    /// to the end of this or the next.
    WordLeft,
    WordRight,
}

/// A line of text and a cursor in it, counted in characters.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct LineEdit {
    chars: Vec<char>,
    cursor: usize,
}

/// A character refused because the line is full.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Full;

impl LineEdit {
    pub fn new() -> LineEdit {
        LineEdit::default()
    }

    /// `text`, with the cursor at its end.
    pub fn with_text(text: &str) -> LineEdit {
        let chars: Vec<char> = text.chars().collect();
        let cursor = chars.len();
        LineEdit { chars, cursor }
    }

    pub fn text(&self) -> String {
        self.chars.iter().collect()
    }

    /// Where the cursor is: 0 before the first character, `len` after the last.
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    pub fn len(&self) -> usize {
        self.chars.len()
    }

    pub fn is_empty(&self) -> bool {
        self.chars.is_empty()
    }

    pub fn clear(&mut self) {
        self.chars.clear();
        self.cursor = 0;
    }

    /// The text, leaving the line empty.
    pub fn take(&mut self) -> String {
        let text = self.text();
        self.clear();
        text
    }

    /// The characters before the cursor, the one under it (None at the end) and those
    /// after it.
    pub fn split(&self) -> (&[char], Option<char>, &[char]) {
        let (before, rest) = self.chars.split_at(self.cursor.min(self.chars.len()));
        match rest.split_first() {
            Some((&under, after)) => (before, Some(under), after),
            None => (before, None, &[]),
        }
    }

    /// Makes the edit; a character typed into a line of `max` characters is refused.
    pub fn apply(&mut self, key: EditKey, max: usize) -> Result<(), Full> {
        let chars = &mut self.chars;
        let cursor = &mut self.cursor;
        *cursor = (*cursor).min(chars.len());
        match key {
            EditKey::Insert(c) => {
                if chars.len() >= max {
                    return Err(Full);
                }
                chars.insert(*cursor, c);
                *cursor += 1;
            }
            EditKey::Backspace => {
                if *cursor > 0 {
                    *cursor -= 1;
                    chars.remove(*cursor);
                }
            }
            EditKey::Delete => {
                if *cursor < chars.len() {
                    chars.remove(*cursor);
                }
            }
            EditKey::Left => *cursor = cursor.saturating_sub(1),
            EditKey::Right => *cursor = (*cursor + 1).min(chars.len()),
            EditKey::Home => *cursor = 0,
            EditKey::End => *cursor = chars.len(),
            EditKey::KillToStart => {
                chars.drain(..*cursor);
                *cursor = 0;
            }
            EditKey::KillToEnd => chars.truncate(*cursor),
            EditKey::KillWord => {
                // As in a shell: the spaces before the cursor, then the word before them.
                let mut start = *cursor;
                while start > 0 && chars[start - 1].is_whitespace() {
                    start -= 1;
                }
                while start > 0 && !chars[start - 1].is_whitespace() {
                    start -= 1;
                }
                chars.drain(start..*cursor);
                *cursor = start;
            }
            EditKey::KillWordForward => {
                let end = word_end(chars, *cursor);
                chars.drain(*cursor..end);
            }
            EditKey::WordLeft => *cursor = word_start(chars, *cursor),
            EditKey::WordRight => *cursor = word_end(chars, *cursor),
        }
        Ok(())
    }

    /// Types `text` at the cursor, as a paste is: control characters left out, and as
    /// much as fits in `max` characters. Err when some of it did not fit.
    pub fn insert_str(&mut self, text: &str, max: usize) -> Result<(), Full> {
        for c in text.chars().filter(|c| !c.is_control()) {
            self.apply(EditKey::Insert(c), max)?;
        }
        Ok(())
    }
}

/// Where the word at or before `at` starts (past any spaces before `at`).
fn word_start(chars: &[char], at: usize) -> usize {
    let mut i = at.min(chars.len());
    while i > 0 && !chars[i - 1].is_alphanumeric() {
        i -= 1;
    }
    while i > 0 && chars[i - 1].is_alphanumeric() {
        i -= 1;
    }
    i
}

/// Where the word at or after `at` ends (past any spaces after `at`).
fn word_end(chars: &[char], at: usize) -> usize {
    let mut i = at.min(chars.len());
    while i < chars.len() && !chars[i].is_alphanumeric() {
        i += 1;
    }
    while i < chars.len() && chars[i].is_alphanumeric() {
        i += 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(text: &str, cursor: usize) -> LineEdit {
        let mut l = LineEdit::with_text(text);
        l.cursor = cursor;
        l
    }

    #[test]
    fn typing_goes_in_at_the_cursor() {
        let mut l = line("0.354cos(2.65t - 1.21)", 5);
        l.apply(EditKey::Insert('*'), 128).unwrap();
        assert_eq!(
            (l.text().as_str(), l.cursor()),
            ("0.354*cos(2.65t - 1.21)", 6)
        );
        l.insert_str("2 ", 128).unwrap();
        assert_eq!(l.text(), "0.354*2 cos(2.65t - 1.21)");
    }

    #[test]
    fn kill_word_takes_the_word_before_the_cursor_and_its_spaces() {
        let mut l = line("c1 = 0.1 c2 = -1.58  ", 21);
        l.apply(EditKey::KillWord, 128).unwrap();
        assert_eq!(l.text(), "c1 = 0.1 c2 = ");
        let mut l = line("c1 = 0.1 c2 = -1.58", 8);
        l.apply(EditKey::KillWord, 128).unwrap();
        assert_eq!((l.text().as_str(), l.cursor()), ("c1 =  c2 = -1.58", 5));
    }

    #[test]
    fn kills_to_either_end_keep_the_other_part() {
        let mut l = line("12005", 3);
        l.apply(EditKey::KillToStart, 128).unwrap();
        assert_eq!((l.text().as_str(), l.cursor()), ("05", 0));
        let mut l = line("12005", 3);
        l.apply(EditKey::KillToEnd, 128).unwrap();
        assert_eq!((l.text().as_str(), l.cursor()), ("120", 3));
    }

    #[test]
    fn delete_and_backspace_take_the_character_on_either_side() {
        let mut l = line("abc", 1);
        l.apply(EditKey::Delete, 128).unwrap();
        assert_eq!((l.text().as_str(), l.cursor()), ("ac", 1));
        l.apply(EditKey::Backspace, 128).unwrap();
        assert_eq!((l.text().as_str(), l.cursor()), ("c", 0));
        // Nothing to take: nothing happens.
        l.apply(EditKey::Backspace, 128).unwrap();
        l.apply(EditKey::End, 128).unwrap();
        l.apply(EditKey::Delete, 128).unwrap();
        assert_eq!((l.text().as_str(), l.cursor()), ("c", 1));
    }

    #[test]
    fn a_full_line_refuses_a_character_and_keeps_its_text() {
        let mut l = LineEdit::with_text("ab");
        assert_eq!(l.apply(EditKey::Insert('c'), 2), Err(Full));
        assert_eq!(l.insert_str("xyz", 3), Err(Full));
        assert_eq!(l.text(), "abx");
    }

    #[test]
    fn words_are_jumped_and_deleted_forward_as_in_a_shell() {
        let mut l = line("0.354 cos(2.65t - 1.21)", 23);
        l.apply(EditKey::WordLeft, 128).unwrap();
        assert_eq!(l.cursor(), 20);
        l.apply(EditKey::WordLeft, 128).unwrap();
        assert_eq!(l.cursor(), 18);
        l.apply(EditKey::Home, 128).unwrap();
        l.apply(EditKey::WordRight, 128).unwrap();
        assert_eq!(l.cursor(), 1);
        l.apply(EditKey::KillWordForward, 128).unwrap();
        assert_eq!(l.text(), "0 cos(2.65t - 1.21)");
    }

    #[test]
    fn the_cursor_splits_the_line_in_characters_not_bytes() {
        let l = line("ω0²", 1);
        assert_eq!(l.split(), (&['ω'][..], Some('0'), &['²'][..]));
        let l = LineEdit::with_text("√7");
        assert_eq!(l.split(), (&['√', '7'][..], None, &[][..]));
    }
}
