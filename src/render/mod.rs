//! Pictures written directly as SVG text (no plotting crate: its defaults need system fonts).

pub mod network_svg;
