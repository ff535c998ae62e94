//! Words for people: the nearest known name to a misspelt one, for the hints of every error
//! that names something (a unit, a scenario key, a plugin, a probe).

/// "did you mean `x`?" for a misspelt name, when one of `candidates` is close enough.
pub fn did_you_mean<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let lower = word.to_lowercase();
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(&lower, &c.to_lowercase()), c))
        .filter(|&(d, c)| d <= (c.chars().count() / 3).max(1) || c.eq_ignore_ascii_case(word))
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| format!("did you mean `{c}`?"))
}
