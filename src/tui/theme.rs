//! Colours and symbols in one place. With NO_COLOR every colour is the terminal's own, and
//! with --ascii every border and marker is plain ASCII; meaning is never carried by colour
//! alone (the selection is also bold and reversed, the case is named in words).

use super::state::Look;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::{Marker, border};

/// Borders drawn with + - | only.
pub const ASCII_BORDER: border::Set = border::Set {
    top_left: "+",
    top_right: "+",
    bottom_left: "+",
    bottom_right: "+",
    vertical_left: "|",
    vertical_right: "|",
    horizontal_top: "-",
    horizontal_bottom: "-",
};

#[derive(Debug, Clone, Copy)]
pub struct Theme {
    pub look: Look,
}

impl Theme {
    pub fn new(look: Look) -> Theme {
        Theme { look }
    }

    fn color(&self, c: Color) -> Color {
        if self.look.no_color { Color::Reset } else { c }
    }

    pub fn border(&self) -> border::Set<'static> {
        if self.look.ascii {
            ASCII_BORDER
        } else {
            border::ROUNDED
        }
    }

    /// The marker for the main curve of a figure.
    pub fn line_marker(&self) -> Marker {
        if self.look.ascii {
            Marker::Custom('*')
        } else {
            Marker::Braille
        }
    }

    /// The marker for secondary curves (x_p, envelopes, guide lines).
    pub fn dot_marker(&self) -> Marker {
        if self.look.ascii {
            Marker::Custom('.')
        } else {
            Marker::Dot
        }
    }

    pub fn text(&self) -> Style {
        Style::default()
    }

    pub fn dim(&self) -> Style {
        Style::default().fg(self.color(Color::DarkGray))
    }

    pub fn heading(&self) -> Style {
        Style::default().add_modifier(Modifier::BOLD)
    }

    pub fn bar(&self) -> Style {
        Style::default().add_modifier(Modifier::REVERSED)
    }

    pub fn selected(&self) -> Style {
        Style::default()
            .add_modifier(Modifier::BOLD | Modifier::REVERSED)
            .fg(self.color(Color::Cyan))
    }

    pub fn error(&self) -> Style {
        Style::default()
            .add_modifier(Modifier::BOLD)
            .fg(self.color(Color::Red))
    }

    pub fn accent(&self) -> Style {
        Style::default()
            .add_modifier(Modifier::BOLD)
            .fg(self.color(Color::Yellow))
    }

    /// X(t), A(ω), φ(ω): the curve the figure is about.
    pub fn curve(&self) -> Color {
        self.color(Color::Cyan)
    }

    /// x_p and other companions of the main curve.
    pub fn companion(&self) -> Color {
        self.color(Color::Yellow)
    }

    /// Plain drawing colour (the mass).
    pub fn text_color(&self) -> Color {
        Color::Reset
    }

    pub fn guide(&self) -> Color {
        self.color(Color::DarkGray)
    }

    /// A ghost kept to compare against: dimmed (and drawn with a character of its own).
    pub fn ghost(&self) -> Color {
        self.color(Color::DarkGray)
    }

    /// The current ω and the animation cursor.
    pub fn current(&self) -> Color {
        self.color(Color::Magenta)
    }
}
