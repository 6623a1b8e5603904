//! Which front end the student is using: the full screen, driven by keys, or the line
//! mode, driven by typed commands. The state and its messages are shared; a message that
//! tells the student what to do next names the key or the command through [`Front::how`],
//! so neither front end's messages send the student to the other's controls.

/// The front end in use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Front {
    /// The full-screen tutor: keys.
    #[default]
    Screen,
    /// The line mode: one typed command a line.
    Line,
}

/// What a message tells the student to do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Do {
    /// Go back to the lesson and setup saved last time.
    Resume,
    /// Put the Airplane W values back, for a checkpoint that needs them.
    AirplaneW,
    /// Return from a question's lesson to Practice.
    BackToPractice,
    /// From a marked round back to practice, then to a question's lesson.
    SheetThenLesson,
    /// Give up and see the worked solution.
    Solution,
    /// A question on the weakest topic.
    Weakest,
    /// Review the topics that are due.
    Review,
    /// Abandon the running exam round.
    Abandon,
    /// Euler's next, smaller step h.
    EulerStep,
    /// Another time to check Euler's points at.
    EulerCheck,
}

impl Front {
    /// The key, or the command, that does `what`: "Ctrl-G", "weakest".
    pub fn key(self, what: Do) -> &'static str {
        match (self, what) {
            (Front::Screen, Do::Resume) => "R",
            (Front::Line, Do::Resume) => "resume",
            (Front::Screen, Do::AirplaneW) => "s",
            (Front::Line, Do::AirplaneW) => "setup airplane",
            (Front::Screen, Do::BackToPractice) => "x",
            (Front::Line, Do::BackToPractice) => "practice",
            (Front::Screen, Do::SheetThenLesson) => "Enter",
            (Front::Line, Do::SheetThenLesson) => "next",
            (Front::Screen, Do::Solution) => "Ctrl-S",
            (Front::Line, Do::Solution) => "solution",
            (Front::Screen, Do::Weakest) => "Ctrl-G",
            (Front::Line, Do::Weakest) => "type weakest",
            (Front::Screen, Do::Review) => "Ctrl-R",
            (Front::Line, Do::Review) => "type review",
            (Front::Screen, Do::Abandon) => "Esc",
            (Front::Line, Do::Abandon) => "abandon",
            (Front::Screen, Do::EulerStep) => "e",
            (Front::Line, Do::EulerStep) => "euler",
            (Front::Screen, Do::EulerCheck) => "E",
            (Front::Line, Do::EulerCheck) => "euler t",
        }
    }

    /// The words, ready to go into a sentence, that tell the student how to do `what`
    /// here.
    pub fn how(self, what: Do) -> &'static str {
        match (self, what) {
            (Front::Screen, Do::Resume) => "press R to go back there",
            (Front::Line, Do::Resume) => "type resume to go back there",
            (Front::Screen, Do::AirplaneW) => "press s and choose Airplane W",
            (Front::Line, Do::AirplaneW) => "type setup airplane",
            (Front::Screen, Do::BackToPractice) => "x returns to practice",
            (Front::Line, Do::BackToPractice) => "type practice to return to it",
            (Front::Screen, Do::SheetThenLesson) => {
                "Enter goes back to practice first; Ctrl-L then opens a question's lesson"
            }
            (Front::Line, Do::SheetThenLesson) => {
                "type next to go back to practice first; lesson then opens a question's lesson"
            }
            (Front::Screen, Do::Solution) => "Ctrl-S shows the worked solution",
            (Front::Line, Do::Solution) => "type solution for the worked solution",
            (Front::Screen, Do::Weakest) => "Ctrl-G works in practice",
            (Front::Line, Do::Weakest) => "the weakest command works in practice",
            (Front::Screen, Do::Review) => "Ctrl-R works in practice",
            (Front::Line, Do::Review) => "the review command works in practice",
            (Front::Screen, Do::Abandon) => "Esc to abandon it",
            (Front::Line, Do::Abandon) => "type abandon to give it up",
            (Front::Screen, Do::EulerStep) => "e: next",
            (Front::Line, Do::EulerStep) => "euler again for the next",
            (Front::Screen, Do::EulerCheck) => "E: next",
            (Front::Line, Do::EulerCheck) => "euler t and a time for another.",
        }
    }
}
