//! The full-screen tutor through `update` and the view: keys, the Practice screen,
//! snapshots of every lesson, random and extreme input, and the bytes sent per step.

mod figure_labels;
mod keys;
mod line;
mod parts;
mod practice;
mod robust_extremes;
mod robust_keys;
mod robust_wire;
mod snapshots;
