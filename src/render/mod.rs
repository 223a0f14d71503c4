//! Pictures written directly as SVG text (no plotting crate: its defaults need system fonts).

pub mod charts;
pub mod labels;
pub mod network_svg;
pub mod paper_pictures;
pub mod sweep_charts;
