//! Values between Python and Rust: plain Python data (dicts, lists, numbers, strings, None) to
//! and from JSON values, so that every serde type of the engine (configurations, reports,
//! records) crosses with the field names of its TOML and JSON forms; and numpy arrays read as
//! slices (no copy per element) and made from slices.

use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLike1, PyArrayLike2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::{Map, Number, Value};

/// Plain Python data as a JSON value; anything else is an `ArgumentError` (a `TypeError`)
/// naming `what`.
pub fn to_json(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Value> {
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if let Ok(b) = obj.cast::<PyBool>() {
        return Ok(Value::Bool(b.is_true()));
    }
    if obj.is_instance_of::<PyInt>() {
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Value::from(i));
        }
        return obj.extract::<u64>().map(Value::from).map_err(|_| {
            crate::errors::ConfigError::new_err(format!("{what}: {obj} is out of range"))
        });
    }
    if let Ok(f) = obj.cast::<PyFloat>() {
        let x = f.value();
        return Number::from_f64(x).map(Value::Number).ok_or_else(|| {
            crate::errors::ConfigError::new_err(format!("{what}: {x} is not a finite number"))
        });
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.extract::<String>()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                crate::errors::wrong_type(obj.py(), format!("{what}: keys must be strings"))
            })?;
            let inner = format!("{what}.{key}");
            map.insert(key, to_json(&v, &inner)?);
        }
        return Ok(Value::Object(map));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let items = obj.try_iter()?;
        let mut out = Vec::new();
        for item in items {
            out.push(to_json(&item?, what)?);
        }
        return Ok(Value::Array(out));
    }
    // numpy scalars and anything else that knows how to be a float.
    if let Ok(x) = obj.extract::<f64>() {
        return Number::from_f64(x).map(Value::Number).ok_or_else(|| {
            crate::errors::ConfigError::new_err(format!("{what}: {x} is not a finite number"))
        });
    }
    Err(crate::errors::wrong_type(
        obj.py(),
        format!(
            "{what}: cannot use a {} here (dicts, lists, numbers, strings and None only)",
            obj.get_type().name()?
        ),
    ))
}

/// A JSON value as plain Python data.
pub fn from_json<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u), _) => u.into_pyobject(py)?.into_any(),
            (_, _, Some(f)) => PyFloat::new(py, f).into_any(),
            _ => py.None().into_bound(py),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(from_json(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, v) in map {
                dict.set_item(k, from_json(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// A serde value of the engine as a Python dict (or list, or number).
pub fn to_python<'py>(
    py: Python<'py>,
    value: &(impl Serialize + ?Sized),
) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(value)
        .map_err(|e| crate::errors::TthError::new_err(format!("cannot encode a report: {e}")))?;
    from_json(py, &json)
}

/// A serde type of the engine from plain Python data (a dict with its TOML field names).
pub fn from_python<T: DeserializeOwned>(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<T> {
    serde_json::from_value(to_json(obj, what)?).map_err(|e| crate::errors::config(what, e))
}

/// A serde type from a base value (a dict, or nothing) with keyword `fields` set on top; serde
/// fills what neither names with its defaults.
pub fn from_fields<T: DeserializeOwned>(
    base: Option<Value>,
    fields: Option<&Bound<'_, PyDict>>,
    what: &str,
) -> PyResult<T> {
    let mut value = base.unwrap_or_else(|| Value::Object(Map::new()));
    if let Some(fields) = fields {
        let Value::Object(map) = &mut value else {
            return Err(crate::errors::ConfigError::new_err(format!(
                "{what}: must be a dict"
            )));
        };
        for (k, v) in fields.iter() {
            let key: String = k.extract()?;
            let inner = format!("{what}.{key}");
            map.insert(key, to_json(&v, &inner)?);
        }
    }
    serde_json::from_value(value).map_err(|e| crate::errors::config(what, e))
}

/// A vector argument: a float64 array is read in place as a slice (no copy per element);
/// other array-likes (lists, integer arrays) are converted by numpy first.
pub type Vector<'py> = PyArrayLike1<'py, f64, AllowTypeChange>;

/// A matrix argument (steps by values), read as `Vector` is.
pub type Matrix<'py> = PyArrayLike2<'py, f64, AllowTypeChange>;

/// Runs `f` on the values of `v` as one contiguous slice: in place when the array is
/// contiguous, else on a copy.
pub fn with_slice<R>(v: &Vector<'_>, f: impl FnOnce(&[f64]) -> R) -> R {
    match v.as_slice() {
        Ok(s) => f(s),
        Err(_) => f(&v.as_array().to_vec()),
    }
}

/// A numpy vector made from a slice.
pub fn array1<'py>(py: Python<'py>, values: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, values)
}

/// A numpy matrix of `rows` (all of one length; an empty list gives shape `(0, width)`).
pub fn array2<'py>(
    py: Python<'py>,
    rows: &[Vec<f64>],
    width: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([rows.len(), width])
}
