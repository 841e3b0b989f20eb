//! The small checks every part of the validation shares: a value that must be positive or not
//! negative, named by its key, with the fix that says what to give.

use crate::Error;
use std::path::Path;

/// `v` must be positive and finite; `what` completes "give the ..." in the fix.
pub fn positive(file: &Path, key: &str, v: f64, what: &str) -> Result<(), Error> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(Error::input(
            file,
            key,
            format!("= {v} must be positive"),
            format!("give the {what}"),
        ))
    }
}

/// `v` must be zero or positive, and finite.
pub fn non_negative(file: &Path, key: &str, v: f64, what: &str) -> Result<(), Error> {
    if v >= 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(Error::input(
            file,
            key,
            format!("= {v} must be zero or positive"),
            format!("give the {what}"),
        ))
    }
}

/// " at line L, column C" of a byte offset into `text`.
pub fn line_col(text: &str, offset: usize) -> String {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
    format!(" at line {line}, column {col}")
}
