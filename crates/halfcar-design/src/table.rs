//! `design.csv` and `pareto.csv`: a column per variable key, per objective (the aggregated value,
//! named as the `results.csv` column) and per constrained column (its worst case, `<name>_worst`
//! where the column is also an objective), then
//! `feasible`, `failed_cases` and `generation`.

use halfcar_study::table::{Cell, Table};

use crate::evaluate::Evaluated;
use crate::settings::DesignSettings;

/// The columns after the variables and values.
pub const STATUS_COLUMNS: [&str; 3] = ["feasible", "failed_cases", "generation"];

/// The columns of `design.csv` and `pareto.csv`.
pub fn design_columns(settings: &DesignSettings) -> Vec<String> {
    let mut columns: Vec<String> = settings.variables.iter().map(|v| v.key.clone()).collect();
    columns.extend(settings.objectives.iter().cloned());
    columns.extend(
        settings
            .constraints
            .iter()
            .map(|c| constraint_column(settings, &c.column)),
    );
    columns.extend(STATUS_COLUMNS.iter().map(|c| c.to_string()));
    columns
}

/// The column holding a constrained column's worst case: its own name, or `<name>_worst` where
/// it is also an objective (whose column holds the aggregate), so that no two columns share a name.
pub fn constraint_column(settings: &DesignSettings, column: &str) -> String {
    if settings.objectives.iter().any(|o| o == column) {
        format!("{column}_worst")
    } else {
        column.to_owned()
    }
}

/// The row of design `e`.
pub fn design_row(e: &Evaluated) -> Vec<Cell> {
    let number = |v: &Option<f64>| v.map_or(Cell::Empty, Cell::Number);
    let mut row: Vec<Cell> = e.values.iter().map(|&x| Cell::Number(x)).collect();
    row.extend(e.objectives.iter().map(number));
    row.extend(e.constraints.iter().map(number));
    row.extend([
        Cell::Bool(e.feasible),
        Cell::Integer(e.failed_cases as i64),
        Cell::Integer(e.generation as i64),
    ]);
    row
}

/// The table of `designs` (every evaluated design: `design.csv`; the result: `pareto.csv`).
pub fn design_table<'a>(
    settings: &DesignSettings,
    designs: impl IntoIterator<Item = &'a Evaluated>,
) -> Table {
    Table {
        columns: design_columns(settings),
        rows: designs.into_iter().map(design_row).collect(),
    }
}

/// Reads rows of `design.csv` back (an interrupted search's), given as text cells under
/// `columns`; `None` for a file written for other settings (other columns) or a malformed row.
pub fn read_designs(
    settings: &DesignSettings,
    columns: &[String],
    rows: &[Vec<String>],
) -> Option<Vec<Evaluated>> {
    if columns != design_columns(settings).as_slice() {
        return None;
    }
    let n = settings.variables.len();
    let m = settings.objectives.len();
    let k = settings.constraints.len();
    let optional = |s: &str| -> Option<Option<f64>> {
        if s.is_empty() {
            Some(None)
        } else {
            s.parse::<f64>().ok().map(Some)
        }
    };
    rows.iter()
        .map(|row| {
            if row.len() != n + m + k + 3 {
                return None;
            }
            let values: Option<Vec<f64>> = row[..n].iter().map(|s| s.parse().ok()).collect();
            let objectives: Option<Vec<Option<f64>>> =
                row[n..n + m].iter().map(|s| optional(s)).collect();
            let constraints: Option<Vec<Option<f64>>> =
                row[n + m..n + m + k].iter().map(|s| optional(s)).collect();
            Some(Evaluated {
                values: values?,
                objectives: objectives?,
                constraints: constraints?,
                feasible: row[n + m + k].parse().ok()?,
                failed_cases: row[n + m + k + 1].parse().ok()?,
                generation: row[n + m + k + 2].parse().ok()?,
                first_failure: None,
            })
        })
        .collect()
}
