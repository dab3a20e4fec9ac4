//! The command line's output side: the files of a run and what a person reads on the terminal.

pub mod design_memo;
pub mod directory;
pub mod figures;
pub mod history;
pub mod partial;
pub mod progress;
pub mod report;
pub mod run_json;
pub mod summary;
pub mod write;
