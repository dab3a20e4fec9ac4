//! The tables halfcar reports — one row per case, the optimum per scenario, the mean over speeds —
//! built once, then written as CSV by the command line or handed to pandas by Python.

use halfcar_core::grid::{argmin, mean_along, Grid};
use halfcar_core::model::dof;
use halfcar_core::{Error as CoreError, History, Outcome};

use crate::config::Study;
use crate::node::Value;
use crate::refine::Refined;

/// The key of the battery position, whose sweep makes an optimum.
pub const POSITION_KEY: &str = "vehicle.battery.position_m";
/// The key of the speed, whose sweep makes a mean over speeds.
pub const SPEED_KEY: &str = "speed_kmh";
/// The key of the seat-offset mode.
pub const SEAT_OFFSET_KEY: &str = "model.seat_offset";

/// One value of a table.
#[derive(Clone, Debug, PartialEq)]
pub enum Cell {
    /// No value (a metric of a failed case).
    Empty,
    /// Text.
    Text(String),
    /// A real number.
    Number(f64),
    /// A whole number.
    Integer(i64),
    /// true / false.
    Bool(bool),
}

impl Cell {
    /// The cell as CSV text: numbers in their shortest exact form, so a file round-trips bit for bit.
    pub fn to_text(&self) -> String {
        match self {
            Cell::Empty => String::new(),
            Cell::Text(s) => s.clone(),
            Cell::Number(x) => x.to_string(),
            Cell::Integer(i) => i.to_string(),
            Cell::Bool(b) => b.to_string(),
        }
    }

    /// The cell as a number, if it is one.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Cell::Number(x) => Some(*x),
            Cell::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }
}

/// Named columns and rows of cells.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Rows, each as long as `columns`.
    pub rows: Vec<Vec<Cell>>,
}

/// The metric columns of `results.csv`, after `status`.
pub const METRIC_COLUMNS: [&str; 14] = [
    "seat_acc_rms_m_s2",
    "seat_acc_peak_m_s2",
    "body_pitch_acc_rms_rad_s2",
    "front_suspension_travel_max_m",
    "rear_suspension_travel_max_m",
    "front_tire_load_rms_ratio",
    "rear_tire_load_rms_ratio",
    "front_tire_lift_off_s",
    "rear_tire_lift_off_s",
    "l_cg_m",
    "pitch_inertia_kg_m2",
    "seat_arm_m",
    "solver_steps",
    "rhs_evals",
];

/// The ISO 2631-1 columns, present when any case asks for them (`metrics.iso2631`).
pub const COMFORT_COLUMNS: [&str; 5] = [
    "seat_acc_wk_rms_m_s2",
    "seat_vdv_m_s1_75",
    "seat_mtvv_m_s2",
    "seat_crest_factor",
    "comfort",
];

fn with_comfort(study: &Study) -> bool {
    study.has_comfort()
}

fn axis_cell(study: &Study, axis: usize, index: usize) -> Cell {
    let node = &study.axes[axis].values[index];
    match &node.value {
        Value::Int(i) => Cell::Integer(*i),
        Value::Float(f) => Cell::Number(*f),
        Value::Bool(b) => Cell::Bool(*b),
        _ => Cell::Text(study.axes[axis].labels[index].clone()),
    }
}

/// The seat-offset column, present when the mode is not swept (every output says which was used).
fn seat_offset_column(study: &Study) -> bool {
    study.axis(SEAT_OFFSET_KEY).is_none()
}

fn seat_offset_cell(study: &Study) -> Cell {
    Cell::Text(study.first_case().model.seat_offset.as_str().to_owned())
}

/// The column names of `results.csv`.
pub fn results_columns(study: &Study) -> Vec<String> {
    results(study, 0, &[]).columns
}

/// `results.csv`: one row per case in sweep order — the swept keys, `status`, the metrics, and the
/// seat-offset mode and method when those are not swept. `outcomes` are those of the cases from
/// flat index `first` on (a whole sweep, or one chunk of it).
pub fn results(study: &Study, first: usize, outcomes: &[Result<Outcome, CoreError>]) -> Table {
    let mut columns: Vec<String> = study.axes.iter().map(|a| a.key.clone()).collect();
    columns.push("status".into());
    columns.extend(METRIC_COLUMNS.iter().map(|c| c.to_string()));
    if with_comfort(study) {
        columns.extend(COMFORT_COLUMNS.iter().map(|c| c.to_string()));
    }
    let with_seat = seat_offset_column(study);
    let with_method = study.axis("solver.method").is_none();
    if with_seat {
        columns.push("seat_offset".into());
    }
    if with_method {
        columns.push("method".into());
    }
    let rows = outcomes
        .iter()
        .enumerate()
        .map(|(k, outcome)| result_row(study, first + k, outcome))
        .collect();
    Table { columns, rows }
}

/// The `results.csv` row of case `flat`.
pub fn result_row(study: &Study, flat: usize, outcome: &Result<Outcome, CoreError>) -> Vec<Cell> {
    let index = study.grid.unravel(flat);
    let mut row: Vec<Cell> = (0..study.axes.len())
        .map(|a| axis_cell(study, a, index[a]))
        .collect();
    match outcome {
        Ok(o) => {
            row.push(Cell::Text("ok".into()));
            let c = &o.metrics.chassis;
            row.extend([
                Cell::Number(o.metrics.seat_acc_rms_m_s2),
                Cell::Number(o.metrics.seat_acc_peak_m_s2),
                Cell::Number(c.body_pitch_acc_rms_rad_s2),
                Cell::Number(c.front_suspension_travel_max_m),
                Cell::Number(c.rear_suspension_travel_max_m),
                Cell::Number(c.front_tire_load_rms_ratio),
                Cell::Number(c.rear_tire_load_rms_ratio),
                Cell::Number(c.front_tire_lift_off_s),
                Cell::Number(c.rear_tire_lift_off_s),
                Cell::Number(o.body.cg_m),
                Cell::Number(o.body.pitch_inertia_kg_m2),
                Cell::Number(o.seat_arm_m),
                Cell::Integer(o.stats.steps as i64),
                Cell::Integer(o.stats.rhs_evals as i64),
            ]);
        }
        Err(e) => {
            row.push(Cell::Text(e.status().into()));
            row.extend(METRIC_COLUMNS.iter().map(|_| Cell::Empty));
        }
    }
    if with_comfort(study) {
        match outcome.as_ref().ok().and_then(|o| o.metrics.comfort) {
            Some(c) => row.extend([
                Cell::Number(c.wk_rms_m_s2),
                Cell::Number(c.vdv_m_s1_75),
                Cell::Number(c.mtvv_m_s2),
                Cell::Number(c.crest_factor),
                Cell::Text(c.comfort().into()),
            ]),
            None => row.extend(COMFORT_COLUMNS.iter().map(|_| Cell::Empty)),
        }
    }
    if seat_offset_column(study) {
        row.push(seat_offset_cell(study));
    }
    // Present only when not swept, so every case has the first one's method.
    if study.axis("solver.method").is_none() {
        row.push(Cell::Text(study.first_case().solver.method.as_str().into()));
    }
    row
}

/// The seat-acceleration RMS of each case; `None` for a failed one.
pub fn rms_values(outcomes: &[Result<Outcome, CoreError>]) -> Vec<Option<f64>> {
    outcomes
        .iter()
        .map(|o| o.as_ref().ok().map(|o| o.metrics.seat_acc_rms_m_s2))
        .collect()
}

/// `optimum.csv` when the battery position is swept: for every combination of the other swept keys
/// (in sweep order), the position with the lowest seat-acceleration RMS. Failed cases never win;
/// `failed_cases` counts them.
/// `rms` holds one value per case, `None` where the case failed; `refined`, when given, the
/// continuous optimum of each line (`battery_opt_refined_m`, `seat_acc_rms_refined_m_s2`).
pub fn optimum(
    study: &Study,
    rms: &[Option<f64>],
    refined: Option<&[Option<Refined>]>,
) -> Option<Table> {
    let position = study.axis(POSITION_KEY)?;
    let others: Vec<usize> = (0..study.axes.len()).filter(|&a| a != position).collect();
    let mut columns: Vec<String> = others.iter().map(|&a| study.axes[a].key.clone()).collect();
    columns.extend(["battery_opt_m", "seat_acc_rms_min_m_s2", "failed_cases"].map(String::from));
    if refined.is_some() {
        columns.extend(["battery_opt_refined_m", "seat_acc_rms_refined_m_s2"].map(String::from));
    }
    let with_seat = seat_offset_column(study);
    if with_seat {
        columns.push("seat_offset".into());
    }
    let rows = study
        .grid
        .lines_along(position)
        .iter()
        .enumerate()
        .map(|(k, line)| {
            let index = study.grid.unravel(line[0]);
            let mut row: Vec<Cell> = others
                .iter()
                .map(|&a| axis_cell(study, a, index[a]))
                .collect();
            let values: Vec<Option<f64>> = line.iter().map(|&i| rms[i]).collect();
            match argmin(&values) {
                Some((best, min)) => {
                    row.push(Cell::Number(study.battery_position_m(line[best])));
                    row.push(Cell::Number(min));
                }
                None => row.extend([Cell::Empty, Cell::Empty]),
            }
            row.push(Cell::Integer(
                values.iter().filter(|v| v.is_none()).count() as i64
            ));
            if let Some(refined) = refined {
                match refined.get(k).copied().flatten() {
                    Some(r) => row.extend([Cell::Number(r.position_m), Cell::Number(r.rms_m_s2)]),
                    None => row.extend([Cell::Empty, Cell::Empty]),
                }
            }
            if with_seat {
                row.push(seat_offset_cell(study));
            }
            row
        })
        .collect();
    Some(Table { columns, rows })
}

/// `position_mean.csv` when both the battery position and the speed are swept: for every combination
/// of the remaining keys (a road, say) and every position, the RMS averaged over the swept speeds —
/// the thesis' "Average" column — with the best position of each combination marked. A position with
/// a failed case at any speed has no mean and is never best.
/// `rms` holds one value per case, `None` where the case failed.
pub fn position_mean(study: &Study, rms: &[Option<f64>]) -> Option<Table> {
    let position = study.axis(POSITION_KEY)?;
    let speed = study.axis(SPEED_KEY)?;
    let means = mean_along(&study.grid, speed, rms);
    let reduced: Grid = study.grid.without(speed);
    let reduced_axes: Vec<usize> = (0..study.axes.len()).filter(|&a| a != speed).collect();
    let reduced_position = reduced_axes.iter().position(|&a| a == position)?;
    let mut columns: Vec<String> = reduced_axes
        .iter()
        .filter(|&&a| a != position)
        .map(|&a| study.axes[a].key.clone())
        .collect();
    columns.extend([POSITION_KEY, "seat_acc_rms_mean_m_s2", "best"].map(String::from));
    let with_seat = seat_offset_column(study);
    if with_seat {
        columns.push("seat_offset".into());
    }
    let mut rows = Vec::new();
    for line in reduced.lines_along(reduced_position) {
        let values: Vec<Option<f64>> = line.iter().map(|&i| means[i]).collect();
        let best = argmin(&values).map(|(b, _)| b);
        for (k, &flat) in line.iter().enumerate() {
            let index = reduced.unravel(flat);
            let mut row: Vec<Cell> = reduced_axes
                .iter()
                .zip(&index)
                .filter(|(&a, _)| a != position)
                .map(|(&a, &i)| axis_cell(study, a, i))
                .collect();
            row.push(axis_cell(study, position, index[reduced_position]));
            row.push(values[k].map_or(Cell::Empty, Cell::Number));
            row.push(Cell::Bool(best == Some(k)));
            if with_seat {
                row.push(seat_offset_cell(study));
            }
            rows.push(row);
        }
    }
    Some(Table { columns, rows })
}

/// `history.csv`: time, the 14 states, the 7 accelerations and both road inputs at every output point.
pub fn history(history: &History) -> Table {
    let mut columns = vec!["t_s".to_string()];
    columns.extend(dof::NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::VELOCITY_NAMES.iter().map(|c| c.to_string()));
    columns.extend(dof::ACCELERATION_NAMES.iter().map(|c| c.to_string()));
    columns.extend(
        [
            "u_front_m",
            "u_rear_m",
            "u_front_rate_m_s",
            "u_rear_rate_m_s",
        ]
        .map(String::from),
    );
    let rows = (0..history.t.len())
        .map(|k| {
            let mut row = vec![Cell::Number(history.t[k])];
            row.extend(history.states[k].iter().map(|&x| Cell::Number(x)));
            row.extend(history.accelerations[k].iter().map(|&x| Cell::Number(x)));
            let r = history.road[k];
            row.extend([r.front, r.rear, r.front_rate, r.rear_rate].map(Cell::Number));
            row
        })
        .collect();
    Table { columns, rows }
}

/// `modes.csv`: for every case (swept keys first), each mode's number, natural frequency, damping
/// ratio and dominant coordinate; a case without an equilibrium has one row with `status`.
pub fn modes(study: &Study) -> Table {
    let mut columns: Vec<String> = study.axes.iter().map(|a| a.key.clone()).collect();
    columns.extend(
        [
            "status",
            "mode",
            "frequency_hz",
            "damping_ratio",
            "dominant",
        ]
        .map(String::from),
    );
    let mut rows = Vec::new();
    for flat in 0..study.case_count() {
        let case = study.case(flat);
        let index = study.grid.unravel(flat);
        let keys: Vec<Cell> = (0..study.axes.len())
            .map(|a| axis_cell(study, a, index[a]))
            .collect();
        match halfcar_core::modes::modes(&case.model()) {
            Ok(modes) => {
                for (i, m) in modes.iter().enumerate() {
                    let mut row = keys.clone();
                    row.extend([
                        Cell::Text("ok".into()),
                        Cell::Integer(i as i64 + 1),
                        Cell::Number(m.frequency_hz),
                        Cell::Number(m.damping_ratio),
                        Cell::Text(m.dominant.into()),
                    ]);
                    rows.push(row);
                }
            }
            Err(e) => {
                let mut row = keys;
                row.extend([
                    Cell::Text(e.status().into()),
                    Cell::Empty,
                    Cell::Empty,
                    Cell::Empty,
                    Cell::Empty,
                ]);
                rows.push(row);
            }
        }
    }
    Table { columns, rows }
}
