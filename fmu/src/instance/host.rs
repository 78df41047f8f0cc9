//! The host's pointers and arrays, checked: a NULL where a value or `n > 0` elements are due
//! is refused with its name (the version's own, which each shell passes).

use std::ffi::{CStr, c_char};

use super::handles::{Checked, fail};

/// Refuses a null pointer to one value.
pub fn non_null<T>(p: *const T, what: &str) -> Checked<()> {
    if p.is_null() {
        return fail(format!("{what} is NULL"));
    }
    Ok(())
}

/// Refuses a null host array of `n > 0` elements: the check of [`slice()`] and [`slice_mut`].
fn check_array<T>(p: *const T, n: usize, what: &str) -> Checked<()> {
    if n > 0 && p.is_null() {
        return fail(format!("{what} is NULL for {n} elements"));
    }
    Ok(())
}

/// The slice behind a host array of `n` elements.
///
/// # Safety
/// A non-null `p` points to `n` elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Checked<&'a [T]> {
    check_array(p, n, what)?;
    match n {
        0 => Ok(&[]),
        // SAFETY: the host promises `n` elements at `p`, which is not null (FMI 2.0, 3.0).
        _ => Ok(unsafe { std::slice::from_raw_parts(p, n) }),
    }
}

/// The slice behind a host array of `n` elements that the function writes.
///
/// # Safety
/// As [`slice()`].
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Checked<&'a mut [T]> {
    check_array(p, n, what)?;
    match n {
        0 => Ok(&mut []),
        // SAFETY: as in `slice`.
        _ => Ok(unsafe { std::slice::from_raw_parts_mut(p, n) }),
    }
}

/// Refuses a count `got` (named `what`) that is not this model's `want`.
pub fn check_len(what: &str, got: usize, want: usize) -> Checked<()> {
    if got != want {
        return fail(format!("{what} = {got}, this model has {want}"));
    }
    Ok(())
}

/// Refuses an array length that is not the count it must equal (the variables are scalars).
pub fn counts((what, got): (&str, usize), (of, want): (&str, usize)) -> Checked<()> {
    if got != want {
        return fail(format!(
            "{what} = {got}, but {of} = {want} (every variable is a scalar)"
        ));
    }
    Ok(())
}

/// The host's C string, if not NULL.
pub(crate) fn text(p: *const c_char) -> Option<String> {
    // SAFETY: a non-null string of the host is NUL-terminated (FMI 2.0, 3.0).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The host's `n` C strings at `p`.
///
/// # Safety
/// As [`slice()`]; each non-null string is NUL-terminated.
pub unsafe fn texts(p: *const *const c_char, n: usize, what: &str) -> Checked<Vec<Option<String>>> {
    Ok(unsafe { slice(p, n, what)? }
        .iter()
        .map(|&s| text(s))
        .collect())
}

/// Writes `v` through an optional out-pointer of the host.
///
/// # Safety
/// A non-null `p` points to a `T`.
pub unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: a non-null out-pointer of the host.
        unsafe { *p = v };
    }
}
