//! The mathematics, checked against independent methods: closed forms against the
//! equation itself, X(t) against a double-double reference (`common`), and every lesson's
//! text and plots in the edge regimes (`regimes`).

mod common;
mod energy;
mod model;
mod reference;
mod regimes;
mod sweep;
mod wings;
