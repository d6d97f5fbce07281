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

/// Longest user-supplied name kept and served again (bytes): an uploaded file's name is listed
/// to every client by `GET /api/traces`, so its size is everyone's cost.
pub const MAX_STORED_NAME_BYTES: usize = 255;

/// `name` as it is kept and served again: control characters (line breaks, escapes a terminal
/// would act on) replaced by U+FFFD, cut to [`MAX_STORED_NAME_BYTES`] at a character boundary
/// with "…" where it was cut, and "upload" for an empty one.
pub fn stored_name(name: &str) -> String {
    let cleaned: String = name
        .trim()
        .chars()
        .map(|c| if c.is_control() { '\u{fffd}' } else { c })
        .collect();
    if cleaned.is_empty() {
        return "upload".to_owned();
    }
    if cleaned.len() <= MAX_STORED_NAME_BYTES {
        return cleaned;
    }
    let mut end = MAX_STORED_NAME_BYTES - '…'.len_utf8();
    while !cleaned.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}…", &cleaned[..end])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stored_name_is_bounded_printable_and_cut_at_a_character() {
        assert_eq!(stored_name("  set1.csv "), "set1.csv");
        assert_eq!(stored_name("a\nb\u{1b}[2J"), "a\u{fffd}b\u{fffd}[2J");
        assert_eq!(stored_name(""), "upload");
        let long = "é".repeat(1_000_000);
        let kept = stored_name(&long);
        assert!(kept.len() <= MAX_STORED_NAME_BYTES, "{}", kept.len());
        assert!(kept.ends_with('…') && kept.starts_with("éé"));
    }
}
