//! The mathematics, checked against independent methods: closed forms against the
//! equation itself, and X(t) against a double-double reference (`common`).

mod common;
mod model;
mod reference;
