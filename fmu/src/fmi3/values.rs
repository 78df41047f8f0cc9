//! The FMI 3.0 getters and setters of every type, the clocks, and the variable dependencies.
//! The models have Float64 and Boolean variables only: the other types answer fmi3OK for no
//! value reference, else fmi3Error naming the first.

use super::types::*;
use crate::instance::exports::export;
use crate::instance::host::{check_len, non_null, slice, slice_mut};
use crate::instance::values::{
    declared_dependencies, get_float64s, get_values, no_variables, set_float64s, set_values,
};
use crate::instance::{Status, mask};
use crate::model::variables::Kind;

export! {
    [fmi3Instance, fmi3Status]

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3GetFloat64(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64,
        n_values: usize) in mask::GET => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        let (vr, out) = (slice(vr, nvr, "valueReferences")?, slice_mut(values, nvr, "values")?);
        get_float64s(inst, FUNCTION, vr, out)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3SetFloat64(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64,
        n_values: usize) in mask::SET_REAL => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        let (vr, vals) = (slice(vr, nvr, "valueReferences")?, slice(values, nvr, "values")?);
        set_float64s(inst, FUNCTION, vr, vals)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3GetBoolean(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean,
        n_values: usize) in mask::GET => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        get_values(inst, FUNCTION, Kind::Boolean, (vr, values), nvr, |x| x != 0.0)
    }

    /// # Safety
    /// `vr` points to `nvr` elements, `values` to `n_values`.
    unsafe fn fmi3SetBoolean(vr: *const fmi3ValueReference, nvr: usize,
        values: *const fmi3BooleanByte, n_values: usize) in mask::SET_DISCRETE => |inst| unsafe {
        check_len("nValues", n_values, nvr)?;
        set_values(inst, FUNCTION, Kind::Boolean, (vr, values), nvr, |x| if x != 0 { 1.0 } else { 0.0 })
    }
}

/// The getters and setters of the types the models have no variable of.
macro_rules! no_variables_of {
    ($($get:ident $set:ident $ty:ty, $what:literal;)*) => {
        export! {
            [fmi3Instance, fmi3Status]
            $(
                /// # Safety
                /// `vr` points to `nvr` elements.
                unsafe fn $get(vr: *const fmi3ValueReference, nvr: usize, _values: *mut $ty,
                    _n_values: usize) in mask::GET => |_| unsafe { no_variables(vr, nvr, $what) }

                /// # Safety
                /// `vr` points to `nvr` elements.
                unsafe fn $set(vr: *const fmi3ValueReference, nvr: usize, _values: *const $ty,
                    _n_values: usize) in mask::SET_REAL => |_| unsafe {
                    no_variables(vr, nvr, $what)
                }
            )*
        }
    };
}

no_variables_of! {
    fmi3GetFloat32 fmi3SetFloat32 fmi3Float32, "Float32";
    fmi3GetInt8 fmi3SetInt8 fmi3Int8, "Int8";
    fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8, "UInt8";
    fmi3GetInt16 fmi3SetInt16 fmi3Int16, "Int16";
    fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16, "UInt16";
    fmi3GetInt32 fmi3SetInt32 fmi3Int32, "Int32";
    fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32, "UInt32";
    fmi3GetInt64 fmi3SetInt64 fmi3Int64, "Int64";
    fmi3GetUInt64 fmi3SetUInt64 fmi3UInt64, "UInt64";
    fmi3GetString fmi3SetString fmi3String, "String";
}

export! {
    [fmi3Instance, fmi3Status]

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetBinary(vr: *const fmi3ValueReference, nvr: usize, _sizes: *mut usize,
        _values: *mut fmi3Binary, _n_values: usize) in mask::GET => |_| unsafe {
        no_variables(vr, nvr, "Binary")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetBinary(vr: *const fmi3ValueReference, nvr: usize, _sizes: *const usize,
        _values: *const fmi3Binary, _n_values: usize) in mask::SET_REAL => |_| unsafe {
        no_variables(vr, nvr, "Binary")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetClock(vr: *const fmi3ValueReference, nvr: usize, _values: *mut fmi3Clock)
    in mask::GET => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetClock(vr: *const fmi3ValueReference, nvr: usize, _values: *const fmi3Clock)
    in mask::SET_REAL => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier)
    in mask::ANY => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64,
        _qualifiers: *mut fmi3IntervalQualifier) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _shifts: *mut fmi3Float64) in mask::ANY => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _intervals: *const fmi3Float64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize,
        _shifts: *const fmi3Float64) in mask::ANY => |_| unsafe { no_variables(vr, nvr, "Clock") }

    /// # Safety
    /// `vr` points to `nvr` elements.
    unsafe fn fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize,
        _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) in mask::ANY => |_| unsafe {
        no_variables(vr, nvr, "Clock")
    }

    /// # Safety
    /// `n` points to a size_t.
    unsafe fn fmi3GetNumberOfVariableDependencies(dependent: fmi3ValueReference, n: *mut usize)
    in mask::ANY => |inst| {
        non_null(n, "nDependencies")?;
        let d = declared_dependencies(inst, dependent)?;
        unsafe { *n = d.len() };
        Ok(Status::Ok)
    }

    /// # Safety
    /// The four arrays point to `n` elements.
    unsafe fn fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        element_of_dependent: *mut usize,
        independents: *mut fmi3ValueReference,
        element_of_independents: *mut usize,
        kinds: *mut fmi3DependencyKind,
        n: usize,
    ) in mask::ANY => |inst| unsafe {
        let d = declared_dependencies(inst, dependent)?;
        check_len("nDependencies", n, d.len())?;
        let e = slice_mut(element_of_dependent, n, "elementIndicesOfDependent")?;
        let i = slice_mut(independents, n, "independents")?;
        let ei = slice_mut(element_of_independents, n, "elementIndicesOfIndependents")?;
        let k = slice_mut(kinds, n, "dependencyKinds")?;
        for (j, &vr) in d.iter().enumerate() {
            // Scalars: element index 0; every dependency declared "dependent".
            (e[j], i[j], ei[j], k[j]) = (0, vr as u32, 0, fmi3DependencyKind::fmi3Dependent);
        }
        Ok(Status::Ok)
    }
}
