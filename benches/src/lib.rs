//! Benchmarks live in benches/; the work-precision study in src/bin/, with its charts here.

pub mod svg_chart;
