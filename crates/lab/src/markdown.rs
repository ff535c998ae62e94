//! Markdown tables padded into columns, so the same text reads well printed on a terminal and
//! rendered on a page; and the number formats the performance tables share.

/// How a column's cells line up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    Left,
    Right,
}

/// A table with a header row; every row has one cell per column.
pub fn table(columns: &[(&str, Align)], rows: &[Vec<String>]) -> String {
    let widths: Vec<usize> = columns
        .iter()
        .enumerate()
        .map(|(i, (head, _))| {
            rows.iter().map(|r| r[i].chars().count()).chain([head.chars().count(), 3]).max().unwrap_or(3)
        })
        .collect();
    let line = |cells: Vec<String>| {
        let padded: Vec<String> = cells
            .iter()
            .zip(columns)
            .zip(&widths)
            .map(|((c, (_, align)), &w)| match align {
                Align::Left => format!("{c:<w$}"),
                Align::Right => format!("{c:>w$}"),
            })
            .collect();
        format!("| {} |\n", padded.join(" | "))
    };
    let mut out = line(columns.iter().map(|(h, _)| h.to_string()).collect());
    let rule: Vec<String> = columns
        .iter()
        .zip(&widths)
        .map(|((_, align), &w)| match align {
            Align::Left => "-".repeat(w),
            Align::Right => format!("{}:", "-".repeat(w - 1)),
        })
        .collect();
    out.push_str(&format!("| {} |\n", rule.join(" | ")));
    for r in rows {
        out.push_str(&line(r.clone()));
    }
    out
}

/// A relative error as a signed percentage with one decimal (`+12.3 %`), `n/a` when not finite.
pub fn signed_percent(x: f64) -> String {
    if x.is_finite() {
        format!("{:+.1} %", 100.0 * x)
    } else {
        "n/a".into()
    }
}

/// A count with thousands separators: `110,468`.
pub fn count(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, d) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(d);
    }
    out
}

/// A rate with an SI prefix and three significant digits: `334 k`, `43.1 M`.
pub fn rate(per_s: f64) -> String {
    let (value, prefix) = match per_s.abs() {
        v if v >= 1e9 => (per_s / 1e9, " G"),
        v if v >= 1e6 => (per_s / 1e6, " M"),
        v if v >= 1e3 => (per_s / 1e3, " k"),
        _ => (per_s, ""),
    };
    format!("{}{prefix}", significant(value))
}

/// Three significant digits, no exponent: `1234` stays `1234`, `12.345` is `12.3`.
pub fn significant(v: f64) -> String {
    match v.abs() {
        a if a >= 100.0 => format!("{v:.0}"),
        a if a >= 10.0 => format!("{v:.1}"),
        _ => format!("{v:.2}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_padded_and_numbers_align_right() {
        let t = table(&[("dp", Align::Left), ("particles", Align::Right)], &[vec!["20mm".into(), "21,000".into()]]);
        assert_eq!(t, "| dp   | particles |\n| ---- | --------: |\n| 20mm |    21,000 |\n");
    }

    #[test]
    fn counts_get_thousands_separators_and_rates_a_prefix() {
        assert_eq!(count(110_468), "110,468");
        assert_eq!(count(999), "999");
        assert_eq!(count(1_000_000), "1,000,000");
        assert_eq!(rate(334_000.0), "334 k");
        assert_eq!(rate(43_120_000.0), "43.1 M");
        assert_eq!(rate(5.0), "5.00");
    }
}
