//! Unit text to (SI factor, dimension): `mm`, `kg/m^3`, `Pa*s`, `Pa·s`, `m/s^2`.

use super::Dim;

/// Why a unit could not be read; `at` is a byte offset into the unit text.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitError {
    pub at: usize,
    pub message: String,
    pub hint: Option<String>,
}

/// (symbol, factor to SI, dimension). Symbols are case-sensitive, as in SI (`ms` vs `Ms`).
const UNITS: &[(&str, f64, Dim)] = &[
    ("m", 1.0, Dim::LENGTH),
    ("cm", 1e-2, Dim::LENGTH),
    ("mm", 1e-3, Dim::LENGTH),
    ("um", 1e-6, Dim::LENGTH),
    ("km", 1e3, Dim::LENGTH),
    ("s", 1.0, Dim::TIME),
    ("ms", 1e-3, Dim::TIME),
    ("us", 1e-6, Dim::TIME),
    ("min", 60.0, Dim::TIME),
    ("kg", 1.0, Dim::MASS),
    ("g", 1e-3, Dim::MASS),
    ("N", 1.0, Dim::FORCE),
    ("kN", 1e3, Dim::FORCE),
    ("Pa", 1.0, Dim::PRESSURE),
    ("kPa", 1e3, Dim::PRESSURE),
    ("MPa", 1e6, Dim::PRESSURE),
    ("bar", 1e5, Dim::PRESSURE),
    // Angles are plain numbers in radians: `phase = 90 deg`.
    ("rad", 1.0, Dim::NONE),
    ("deg", std::f64::consts::PI / 180.0, Dim::NONE),
    // A share: `density_warning = 1 %`.
    ("%", 0.01, Dim::NONE),
];

/// Symbols known to the unit parser, for "did you mean" hints.
pub fn known_symbols() -> impl Iterator<Item = &'static str> {
    UNITS.iter().map(|u| u.0)
}

/// Parse a product/quotient of unit symbols with integer powers into (factor to SI, dimension).
/// Everything after the first `/` divides, as engineers write `kg/m^3` or `m/s^2`.
pub fn parse_unit(text: &str) -> Result<(f64, Dim), UnitError> {
    // A share stands alone: `1 %`, never `%/s`.
    if let Some(&(_, f, d)) = UNITS.iter().find(|u| u.0 == "%" && text == "%") {
        return Ok((f, d));
    }
    let mut factor = 1.0;
    let mut dim = Dim::NONE;
    let mut dividing = false;
    let mut expect_atom = true;
    let mut chars = text.char_indices().peekable();
    while let Some(&(i, c)) = chars.peek() {
        if c.is_ascii_alphabetic() {
            if !expect_atom {
                return Err(err(i, "two units without `*` or `/` between them", None));
            }
            let start = i;
            let mut end = i;
            while let Some(&(j, c)) = chars.peek() {
                if !c.is_ascii_alphabetic() {
                    break;
                }
                end = j + c.len_utf8();
                chars.next();
            }
            let symbol = &text[start..end];
            let Some(&(_, f, d)) = UNITS.iter().find(|u| u.0 == symbol) else {
                let hint = crate::text::did_you_mean(symbol, known_symbols())
                    .or_else(|| Some(format!("known units: {}", known_symbols().collect::<Vec<_>>().join(", "))));
                return Err(err(start, &format!("unknown unit `{symbol}`"), hint));
            };
            let mut power: i32 = 1;
            if let Some(&(k, '^')) = chars.peek() {
                chars.next();
                let mut digits = String::new();
                while let Some(&(_, c)) = chars.peek() {
                    if c.is_ascii_digit() || (c == '-' && digits.is_empty()) {
                        digits.push(c);
                        chars.next();
                    } else {
                        break;
                    }
                }
                power = match digits.parse::<i32>() {
                    Ok(p) if (-9..=9).contains(&p) => p,
                    _ => return Err(err(k, "`^` needs a small whole power, as in `m^3`", None)),
                };
            }
            let power = if dividing { -power } else { power };
            factor *= f.powi(power);
            dim = dim.times(d.pow(power as i8));
            expect_atom = false;
        } else if c == '*' || c == '·' || c == '/' {
            if expect_atom {
                return Err(err(i, &format!("`{c}` needs a unit on each side"), None));
            }
            if c == '/' {
                dividing = true;
            }
            expect_atom = true;
            chars.next();
        } else {
            return Err(err(i, &format!("`{c}` cannot appear in a unit"), None));
        }
    }
    if expect_atom {
        return Err(err(text.len(), "the unit is incomplete", None));
    }
    Ok((factor, dim))
}

fn err(at: usize, message: &str, hint: Option<String>) -> UnitError {
    UnitError { at, message: message.to_string(), hint }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compound_units_convert_to_si() {
        let (f, d) = parse_unit("kg/m^3").unwrap();
        assert_eq!((f, d), (1.0, Dim::DENSITY));
        let (f, d) = parse_unit("mm").unwrap();
        assert!((f - 1e-3).abs() < 1e-18 && d == Dim::LENGTH);
        assert_eq!(parse_unit("Pa*s").unwrap().1, Dim::DYNAMIC_VISCOSITY);
        assert_eq!(parse_unit("Pa·s").unwrap().1, Dim::DYNAMIC_VISCOSITY);
        assert_eq!(parse_unit("m/s^2").unwrap().1, Dim::ACCELERATION);
        let (f, d) = parse_unit("g/cm^3").unwrap();
        assert!((f - 1000.0).abs() < 1e-9 && d == Dim::DENSITY);
    }

    #[test]
    fn a_percent_is_a_hundredth_and_stands_alone() {
        assert_eq!(parse_unit("%").unwrap(), (0.01, Dim::NONE));
        assert!(parse_unit("%/s").is_err());
        assert!(parse_unit("m*%").is_err());
    }

    #[test]
    fn bad_units_are_errors_with_position() {
        let e = parse_unit("kg/mm^x").unwrap_err();
        assert_eq!(e.at, 5);
        let e = parse_unit("kg/Paa").unwrap_err();
        assert_eq!(e.at, 3);
        assert!(e.hint.unwrap().contains("`Pa`"));
        assert!(parse_unit("m/").is_err());
        assert!(parse_unit("/s").is_err());
    }
}
