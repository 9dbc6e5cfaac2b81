//! Rust names of model variables: an enum variant and a constant per variable.

/// `frame.ux[12]` → `("frame.ux", 12)`: an element of an array variable (FMI 2.0 structured
/// naming, one index from 1).
pub fn array_element(name: &str) -> Option<(&str, usize)> {
    let open = name.strip_suffix(']')?.rfind('[')?;
    let index = name[open + 1..name.len() - 1].parse().ok()?;
    Some((&name[..open], index))
}

/// `topBeam.Ivertical` → `TopBeamIvertical`: the generated enum variant of a variable; every
/// element of an array shares its array's (`frame.ux[3]` → `FrameUx`).
pub fn variant(name: &str) -> String {
    let name = array_element(name).map_or(name, |(array, _)| array);
    words(name)
        .map(|s| {
            let mut c = s.chars();
            let first = c.next().expect("non-empty").to_ascii_uppercase();
            std::iter::once(first).chain(c).collect::<String>()
        })
        .collect()
}

/// `trolley.tStart` → `TROLLEY_T_START`: the generated constant of a variable.
pub fn constant(name: &str) -> String {
    let mut out = String::new();
    for word in words(name) {
        if !out.is_empty() {
            out.push('_');
        }
        let mut previous_lower = false;
        for c in word.chars() {
            if c.is_ascii_uppercase() && previous_lower {
                out.push('_');
            }
            previous_lower = c.is_ascii_lowercase() || c.is_ascii_digit();
            out.push(c.to_ascii_uppercase());
        }
    }
    if out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

fn words(name: &str) -> impl Iterator<Item = &str> {
    name.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|s| !s.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variants_are_camel_case_and_constants_screaming_snake_case() {
        assert_eq!(variant("topBeam.Ivertical"), "TopBeamIvertical");
        assert_eq!(variant("g"), "G");
        assert_eq!(constant("topBeam.Ivertical"), "TOP_BEAM_IVERTICAL");
        assert_eq!(constant("trolley.tStart"), "TROLLEY_T_START");
        assert_eq!(constant("payload.theta0x"), "PAYLOAD_THETA0X");
        assert_eq!(constant("damping.alphaM"), "DAMPING_ALPHA_M");
        assert_eq!(constant("trolley.s"), "TROLLEY_S");
        assert_eq!(variant("frame.ux[12]"), "FrameUx");
        assert_eq!(array_element("frame.ux[12]"), Some(("frame.ux", 12)));
        assert_eq!(array_element("frame.ux"), None);
        assert_eq!(array_element("frame.ux[x]"), None);
    }
}
