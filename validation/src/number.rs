//! How numbers are written in the printouts and the CSV: no `-0.000` (a value that rounds to
//! zero has no sign worth printing) and no digits below the model's round-off in a CSV column.
//! Rendering rules only; the values themselves are the model's.

/// `value` rounded to `decimals` places and written in the fewest digits that read back as
/// that rounded value (`1.7590000000000001` → `1.759`, `5.000000000000001` → `5`): for a
/// value that carries the rounding of arithmetic on what the user typed (a unit conversion,
/// a product with 100), the figure the user would have typed. No negative zero.
pub fn trimmed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" {
        "0".into()
    } else {
        text
    }
}

/// `value` as the input that made it carried it: the shortest decimal of at most 12
/// significant digits that lies within 4 ulps of `value`, where there is one (a preset's
/// 175.9 cm / 100 = 1.7590000000000001 m prints `1.759`; 1 ms / 4 = 2.500000000000002e-4
/// prints `0.00025`), else the shortest round-trip of `value` itself (a random draw keeps every
/// digit). 4 ulps is the rounding of a few operations on a short decimal; a figure that
/// comes back 4 ulps off changes nothing a printout shows.
pub fn carried(value: f64) -> String {
    if value.is_finite() && value != 0.0 {
        let ulp = f64::EPSILON * value.abs();
        let exponent = value.abs().log10().floor() as i32;
        for digits in 1..=12i32 {
            // `value` rounded to `digits` significant digits, as decimals after the point:
            // the number printed is `value` written to those decimals (no text read back).
            let decimals = digits - 1 - exponent;
            let rounded = if decimals >= 0 {
                let scale = 10f64.powi(decimals);
                (value * scale).round() / scale
            } else {
                let scale = 10f64.powi(-decimals);
                (value / scale).round() * scale
            };
            if (rounded - value).abs() <= 4.0 * ulp {
                return trimmed(value, decimals.max(0) as usize);
            }
        }
    }
    format!("{value}")
}

/// `text` with every negative zero (`-0`, `-0.00`, `-0.0e0`) written without its sign. A
/// column padded on the left keeps its width: the `-` becomes a space; elsewhere it is
/// dropped. This is applied to a whole printout, after formatting, so that every number in
/// it is covered, whichever format string wrote it.
pub fn without_negative_zeros(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'-' {
            if let Some(len) = zero_after_minus(bytes, i) {
                // A space before and a number or another space before that: a table's
                // column, whose width is kept. After a word ("shear -0.0 N"): prose.
                let padded = i > 0
                    && bytes[i - 1] == b' '
                    && (i == 1 || bytes[i - 2] == b' ' || bytes[i - 2].is_ascii_digit());
                if padded {
                    out.push(' ');
                }
                out.push_str(&text[i + 1..i + 1 + len]);
                i += 1 + len;
                continue;
            }
        }
        let ch = text[i..].chars().next().expect("inside the text");
        out.push(ch);
        i += ch.len_utf8();
    }
    out
}

/// The length of the zero (`0`, `0.000`, `0.00e0`, `0e-3`) that follows the `-` at `minus`,
/// when it is a number of its own: not after a letter or digit (`x-0` in a name) and not
/// followed by a non-zero digit.
fn zero_after_minus(bytes: &[u8], minus: usize) -> Option<usize> {
    if minus > 0 && (bytes[minus - 1].is_ascii_alphanumeric() || bytes[minus - 1] == b'-') {
        return None;
    }
    let rest = &bytes[minus + 1..];
    let mut n = 0;
    let mut digits = 0;
    while n < rest.len() && (rest[n] == b'0' || rest[n] == b'.') {
        if rest[n] == b'0' {
            digits += 1;
        }
        n += 1;
    }
    if digits == 0 || rest.get(n).is_some_and(u8::is_ascii_digit) {
        return None;
    }
    // An exponent after a zero mantissa changes nothing: `-0.00e0`, `-0e-3`.
    if rest.get(n).is_some_and(|&c| c == b'e' || c == b'E') {
        let mut m = n + 1;
        if rest.get(m).is_some_and(|&c| c == b'-' || c == b'+') {
            m += 1;
        }
        let start = m;
        while rest.get(m).is_some_and(u8::is_ascii_digit) {
            m += 1;
        }
        if m > start {
            n = m;
        }
    }
    // A trailing `.` is punctuation ("shear -0."), not part of the number.
    while n > 0 && rest[n - 1] == b'.' {
        n -= 1;
    }
    Some(n)
}

/// Significant digits a CSV value keeps, counted from the largest magnitude of its kind of
/// quantity in the file (every force, every position, …). The
/// model's figures are sums of a few hundred f64 products; their round-off, measured against
/// the rapier inverse probe, is at most ~5e-15 of the channel's scale (`validate`'s
/// inverse-static section). Twelve digits keep three orders of magnitude above that and drop
/// what lies below (a joint's `fx` of 2.6e-17 N in an upright posture whose forces are
/// ~1e3 N is round-off of zero and is written `0`).
pub const CSV_DIGITS: i32 = 12;

/// `value` written with [`CSV_DIGITS`] significant digits relative to `scale` (the largest
/// magnitude of its kind of quantity, [`kind_scales`]), trailing zeros dropped, never `-0`.
pub fn csv_number(value: f64, scale: f64) -> String {
    let scale = scale.abs();
    if !value.is_finite() || !scale.is_finite() {
        return value.to_string();
    }
    if scale == 0.0 {
        return "0".into();
    }
    // The decimals that reach the CSV_DIGITS-th significant digit of the scale; at most
    // 300, where f64's range ends anyway.
    let decimals = (CSV_DIGITS - 1 - scale.log10().floor() as i32).clamp(0, 300) as usize;
    let text = format!("{value:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text.as_str()
    };
    if text == "-0" {
        "0".into()
    } else {
        text.to_string()
    }
}

/// The scale of each column of `rows` (all of one length): the largest magnitude over every
/// column of the same kind (`kinds[c]`, e.g. all forces). A column of one kind alone is not
/// enough: the knee's x in an upright lift is round-off of zero (2.6e-17 m) in every row, and
/// only the body's other positions say so.
pub fn kind_scales(rows: &[Vec<f64>], kinds: &[usize]) -> Vec<f64> {
    let column = |c: usize| rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
    let per_column: Vec<f64> = (0..kinds.len()).map(column).collect();
    kinds
        .iter()
        .map(|&k| {
            kinds
                .iter()
                .zip(&per_column)
                .filter(|(&other, _)| other == k)
                .map(|(_, &v)| v)
                .fold(0.0, f64::max)
        })
        .collect()
}

/// An f64 that may be ±∞: a JSON number when finite, `"inf"` or `"-inf"` otherwise.
pub mod extended {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        if *v == f64::INFINITY {
            s.serialize_str("inf")
        } else if *v == f64::NEG_INFINITY {
            s.serialize_str("-inf")
        } else {
            s.serialize_f64(*v)
        }
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Repr {
        Number(f64),
        Text(String),
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        match Repr::deserialize(d)? {
            Repr::Number(v) => Ok(v),
            Repr::Text(t) if t == "inf" => Ok(f64::INFINITY),
            Repr::Text(t) if t == "-inf" => Ok(f64::NEG_INFINITY),
            Repr::Text(t) => Err(serde::de::Error::custom(format!(
                "'{t}' where a number, \"inf\" or \"-inf\" was expected"
            ))),
        }
    }
}

/// What a limit check expects of a value whose `estimate` units of `what` are above `limit`:
/// "at most 1e5 instants (this would be 100001)" — the one wording of the application's and
/// the Python package's limits. A count just over a limit is shown whole (100001, not
/// 1.00e5, which reads as the limit); so is a limit that is no power of ten (64000, not 6e4).
pub fn at_most(what: &str, estimate: f64, limit: f64) -> String {
    let whole = |x: f64| x.fract() == 0.0 && x < 1e7;
    let estimate = if whole(estimate) {
        format!("{estimate}")
    } else {
        format!("{estimate:.2e}")
    };
    let limit = if whole(limit) && limit != 10f64.powf(limit.log10().round()) {
        format!("{limit}")
    } else {
        format!("{limit:.0e}")
    };
    format!("at most {limit} {what} (this would be {estimate})")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn carried_drops_the_rounding_of_arithmetic_not_a_random_draws_digits() {
        assert_eq!(carried(175.9 / 100.0), "1.759");
        assert_eq!(carried(1e-3 / 4.0), "0.00025");
        assert_eq!(carried(2.500000000000002e-4), "0.00025");
        assert_eq!(carried(78.9), "78.9");
        assert_eq!(carried(0.05), "0.05");
        assert_eq!(carried(-90.0), "-90");
        assert_eq!(carried(1.607700864058583), "1.607700864058583");
        assert_eq!(carried(65.19081237828085), "65.19081237828085");
        assert_eq!(carried(0.0), "0");
        assert_eq!(carried(1e-9), "0.000000001");
    }

    #[test]
    fn trimmed_writes_the_rounded_value_in_its_fewest_digits() {
        assert_eq!(trimmed(1.7590000000000001, 6), "1.759");
        assert_eq!(trimmed(0.05 * 100.0, 6), "5");
        assert_eq!(trimmed(2.500000000000002e-4, 9), "0.00025");
        assert_eq!(trimmed(-0.0000001, 3), "0");
        assert_eq!(trimmed(120.0, 0), "120");
        assert_eq!(trimmed(-2.50, 2), "-2.5");
    }

    #[test]
    fn negative_zeros_lose_their_sign_and_nothing_else_does() {
        assert_eq!(
            without_negative_zeros("shear -0.0 N, x -0.0001, y -0.000, 0.4327 -0.0000"),
            "shear 0.0 N, x -0.0001, y 0.000, 0.4327  0.0000"
        );
        assert_eq!(without_negative_zeros("(-0.000, 0.46)"), "(0.000, 0.46)");
        assert_eq!(
            without_negative_zeros("   -0.00\n-0 -0.00e0 -0e-3 -0.05 -10"),
            "    0.00\n0  0.00e0  0e-3 -0.05 -10"
        );
        // Not numbers of their own: a name, an option, a range's dash.
        assert_eq!(
            without_negative_zeros("l5s1-0 --0 5-0 θ -0."),
            "l5s1-0 --0 5-0 θ 0."
        );
        assert_eq!(
            without_negative_zeros("−90 → -90.00 -0.5"),
            "−90 → -90.00 -0.5"
        );
    }

    #[test]
    fn csv_numbers_keep_twelve_digits_of_their_column() {
        assert_eq!(csv_number(2.649e-17, 1000.0), "0");
        assert_eq!(csv_number(-2.649e-17, 1000.0), "0");
        assert_eq!(csv_number(0.30000000000000004, 3.2), "0.3");
        assert_eq!(csv_number(836.0123456789012, 836.1), "836.012345679");
        assert_eq!(csv_number(-0.1234567890123456, 0.2), "-0.123456789012");
        assert_eq!(csv_number(5.0, 0.0), "0");
        assert_eq!(csv_number(1e-3, 1e-3), "0.001");
        assert_eq!(csv_number(90.0, 90.0), "90");
        assert_eq!(
            kind_scales(&[vec![1.0, -3.0, 0.1], vec![-2.0, 0.5, 0.0]], &[0, 1, 0]),
            vec![2.0, 3.0, 2.0]
        );
    }

    #[test]
    fn extended_numbers_round_trip_bit_for_bit() {
        #[derive(serde::Serialize, serde::Deserialize)]
        struct W(#[serde(with = "extended")] f64);
        for v in [
            0.1 + 0.2,
            1e-300,
            -2.5e17,
            f64::INFINITY,
            f64::NEG_INFINITY,
            4444.123456789,
        ] {
            let text = serde_json::to_string(&W(v)).unwrap();
            let back: W = serde_json::from_str(&text).unwrap();
            assert_eq!(back.0.to_bits(), v.to_bits(), "{text}");
        }
    }
}
