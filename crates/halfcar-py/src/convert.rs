//! Conversions between Python objects and the loader's and tables' types.

use halfcar_study::config::depth::{too_deep, MAX_DEPTH};
use halfcar_study::config::node::{Key, Node, Value};
use halfcar_study::table::{Cell, Table};
use halfcar_study::ConfigError;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// A Python configuration (dicts, lists, numbers, strings, booleans, None) as a document tree,
/// so that it goes through exactly the loader a YAML file does. `path` names the position for errors.
pub fn to_node(value: &Bound<'_, PyAny>, path: &str) -> Result<Node, ConfigError> {
    to_node_at(value, path, 0)
}

/// [`to_node`] of a value `depth` levels down: deeper than the loader's bound is refused before
/// going further, so that a dict that contains itself, or one nested ten thousand deep, is an
/// error and never exhausts the stack.
fn to_node_at(value: &Bound<'_, PyAny>, path: &str, depth: usize) -> Result<Node, ConfigError> {
    let nests = value.is_instance_of::<PyDict>()
        || value.is_instance_of::<PyList>()
        || value.is_instance_of::<PyTuple>();
    if nests && depth >= MAX_DEPTH {
        return Err(too_deep(path, None));
    }
    let node = if value.is_none() {
        Value::Null
    } else if let Ok(b) = value.cast::<PyBool>() {
        Value::Bool(b.is_true())
    } else if value.is_instance_of::<PyInt>() {
        Value::Int(value.extract::<i64>().map_err(|_| {
            ConfigError::new(path, None, "this whole number does not fit in 64 bits")
        })?)
    } else if let Ok(f) = value.cast::<PyFloat>() {
        Value::Float(f.value())
    } else if let Ok(s) = value.cast::<PyString>() {
        Value::Str(s.to_string())
    } else if let Ok(dict) = value.cast::<PyDict>() {
        let mut entries = Vec::with_capacity(dict.len());
        for (k, v) in dict.iter() {
            let Ok(name) = k.extract::<String>() else {
                return Err(ConfigError::new(
                    path,
                    None,
                    format!("a key must be text, not `{k}`"),
                ));
            };
            let child = if path.is_empty() {
                name.clone()
            } else {
                format!("{path}.{name}")
            };
            entries.push((
                Key {
                    name,
                    location: None,
                },
                to_node_at(&v, &child, depth + 1)?,
            ));
        }
        Value::Map(entries)
    } else if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in value
            .try_iter()
            .map_err(|e| ConfigError::new(path, None, e.to_string()))?
            .enumerate()
        {
            let item = item.map_err(|e| ConfigError::new(path, None, e.to_string()))?;
            items.push(to_node_at(&item, &format!("{path}[{i}]"), depth + 1)?);
        }
        Value::Seq(items)
    } else if let Ok(i) = value.extract::<i64>() {
        // numpy integers and other objects with __index__
        Value::Int(i)
    } else if let Ok(f) = value.extract::<f64>() {
        Value::Float(f)
    } else {
        let kind = value
            .get_type()
            .name()
            .map(|n| n.to_string())
            .unwrap_or_default();
        return Err(ConfigError::new(
            path,
            None,
            format!("a configuration value must be a dict, list, number, text, bool or None, not {kind}"),
        ));
    };
    Ok(Node::new(node))
}

/// A table as `{column: values}`: an int64 array when every cell is a whole number, a bool array for
/// booleans, a float64 array for numbers (NaN where empty, even if all are), otherwise a list of str.
pub fn columns<'py>(py: Python<'py>, table: &Table) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    for (j, name) in table.columns.iter().enumerate() {
        let cells: Vec<&Cell> = table.rows.iter().map(|r| &r[j]).collect();
        let all = |f: fn(&Cell) -> bool| cells.iter().all(|c| f(c));
        if !cells.is_empty() && all(|c| matches!(c, Cell::Integer(_))) {
            let v: Vec<i64> = cells
                .iter()
                .map(|c| if let Cell::Integer(i) = c { *i } else { 0 })
                .collect();
            out.set_item(name, PyArray1::from_vec(py, v))?;
        } else if !cells.is_empty() && all(|c| matches!(c, Cell::Bool(_))) {
            let v: Vec<bool> = cells
                .iter()
                .map(|c| matches!(c, Cell::Bool(true)))
                .collect();
            out.set_item(name, PyArray1::from_vec(py, v))?;
        } else if all(|c| matches!(c, Cell::Number(_) | Cell::Integer(_) | Cell::Empty)) {
            // Empty cells are the metrics of failed cases: a column of them is still numeric.
            let v: Vec<f64> = cells
                .iter()
                .map(|c| c.as_f64().unwrap_or(f64::NAN))
                .collect();
            out.set_item(name, PyArray1::from_vec(py, v))?;
        } else {
            let v: Vec<String> = cells.iter().map(|c| c.to_text()).collect();
            out.set_item(name, PyList::new(py, v)?)?;
        }
    }
    Ok(out)
}

/// Row-major `rows × width` data as a 2-D float64 array.
pub fn matrix<'py>(py: Python<'py>, data: Vec<f64>, width: usize) -> PyResult<Bound<'py, PyAny>> {
    let rows = data.len() / width.max(1);
    let flat = PyArray1::from_vec(py, data);
    Ok(flat.reshape([rows, width])?.into_any())
}
