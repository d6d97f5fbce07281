//! Range checks for numbers that come from outside (parameter and scene files, requests): each
//! failure names the field and says what was expected, so a refused file says how to fix it.
//! Parameter structs validate themselves with these next to their definitions.

use std::ops::RangeInclusive;

/// A value refused: which field, what it was, what it must be.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field} = {value} {expected}")]
pub struct OutOfRange {
    pub field: String,
    pub value: String,
    pub expected: String,
}

/// `value` must be finite and within `range`.
pub fn within(field: &str, value: f64, range: RangeInclusive<f64>) -> Result<(), OutOfRange> {
    if value.is_finite() && range.contains(&value) {
        Ok(())
    } else {
        Err(OutOfRange {
            field: field.to_owned(),
            value: format!("{value:?}"),
            expected: format!("must be a finite number from {} to {}", range.start(), range.end()),
        })
    }
}

/// `value` must be finite and above zero, at most `max`.
pub fn positive(field: &str, value: f64, max: f64) -> Result<(), OutOfRange> {
    if value.is_finite() && value > 0.0 && value <= max {
        Ok(())
    } else {
        Err(OutOfRange {
            field: field.to_owned(),
            value: format!("{value:?}"),
            expected: format!("must be a finite number above 0 and at most {max}"),
        })
    }
}

/// A count within `range`.
pub fn count(field: &str, value: usize, range: RangeInclusive<usize>) -> Result<(), OutOfRange> {
    if range.contains(&value) {
        Ok(())
    } else {
        Err(OutOfRange {
            field: field.to_owned(),
            value: value.to_string(),
            expected: format!("must be from {} to {}", range.start(), range.end()),
        })
    }
}
