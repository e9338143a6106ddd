//! numpy arrays in and out: inputs of any shape and dtype numpy can cast, read in C order;
//! outputs in the input's shape.

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{
    AllowTypeChange, Element, IntoPyArray, PyArrayLikeDyn, PyReadonlyArrayDyn,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::borrow::Cow;

/// An input array: its shape and its elements in C order.
pub struct Input<'a, T: Clone> {
    /// The shape.
    pub shape: Vec<usize>,
    /// The elements, borrowed when the array is C-contiguous.
    pub data: Cow<'a, [T]>,
}

/// Reads an array-like argument in C order. An array that is not aligned (numpy allows it,
/// e.g. after unpickling out-of-band buffers) is first copied by numpy: Rust must not read
/// it in place.
pub fn input<'a, T: Element + Copy>(
    a: &'a PyArrayLikeDyn<'_, T, AllowTypeChange>,
) -> PyResult<Input<'a, T>> {
    let shape = a.shape().to_vec();
    let data = if !a.is_aligned() {
        let copy = a.as_any().call_method1("copy", ("C",))?;
        let copy: PyReadonlyArrayDyn<'_, T> = copy.extract()?;
        match copy.as_slice() {
            Ok(s) => Cow::Owned(s.to_vec()),
            Err(e) => return Err(PyValueError::new_err(format!("cannot read the array: {e}"))),
        }
    } else if a.is_c_contiguous() {
        match a.as_slice() {
            Ok(s) => Cow::Borrowed(s),
            Err(_) => Cow::Owned(a.as_array().iter().copied().collect()),
        }
    } else {
        Cow::Owned(a.as_array().iter().copied().collect())
    };
    Ok(Input { shape, data })
}

/// A numpy array of the given shape holding `v` (no copy).
pub fn output<'py, T: Element>(
    py: Python<'py>,
    shape: &[usize],
    v: Vec<T>,
) -> PyResult<Bound<'py, PyAny>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), v)
        .map_err(|e| PyValueError::new_err(format!("cannot shape the result: {e}")))?;
    Ok(a.into_pyarray(py).into_any())
}

/// The first error in input order (rayon's `collect` into a `Result` would report any one).
pub fn first_err<T, E>(v: Vec<Result<T, E>>) -> Result<Vec<T>, E> {
    v.into_iter().collect()
}
