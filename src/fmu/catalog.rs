//! The catalogue of the generator's inputs and parameters, grouped by the part of the model
//! they describe — read by `hydrogenerator params` and the FMU's documentation page.
//!
//! Everything comes from the declaration tables ([`super::variables::INPUTS`],
//! [`super::variables::BOOLEAN_INPUTS`] and the models' [`ParamSpec`]s): a parameter added to a
//! model appears here without an edit. Its part is the longest matching name prefix in
//! [`PARTS`]; a name with an unknown prefix forms a part of its own, titled by the prefix.

use super::variables::{BOOLEAN_INPUTS, INPUTS};
use crate::params::{ParamKind, ParamSpec};

/// Name prefixes of the model parts and their titles, in display order. A name belongs to
/// the part with the longest prefix `p` such that the name is `p` or starts with `p.`.
pub const PARTS: &[(&str, &str)] = &[
    ("machine", "Machine selection"),
    ("solver", "Solver"),
    ("init", "Initialisation"),
    ("electrical", "Electrical machine"),
    ("rotor", "Rotor"),
    ("shaft", "Shaft"),
    ("hub", "Hub"),
    ("rim", "Rim"),
    ("pole", "Poles"),
    ("plates", "Connection plates"),
    ("stator", "Stator"),
    ("magnetic", "Magnetic pull"),
    ("shape", "Shape deviations"),
    ("unbalance", "Unbalance"),
    ("bearing", "Guide bearings"),
    ("bearing.upper", "Upper tilting-pad bearing"),
    ("bearing.lower", "Lower tilting-pad bearing"),
    ("rig", "Tilting-pad rig"),
    ("probe_pole", "Outputs of one pole"),
];

/// Key (the prefix, or the first name segment) and title of the part `name` belongs to.
pub fn part_of(name: &str) -> (String, String) {
    PARTS
        .iter()
        .filter(|(p, _)| name == *p || name.strip_prefix(p).is_some_and(|r| r.starts_with('.')))
        .max_by_key(|(p, _)| p.len())
        .map_or_else(
            || {
                let first = name.split('.').next().unwrap_or(name);
                (first.to_string(), first.to_string())
            },
            |(p, t)| ((*p).to_string(), (*t).to_string()),
        )
}

/// Base type of an entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EntryType {
    Real,
    Integer,
    Boolean,
    /// Integer codes 0… with these labels.
    Enumeration(&'static [&'static str]),
}

impl EntryType {
    pub fn name(self) -> &'static str {
        match self {
            EntryType::Real => "Real",
            EntryType::Integer => "Integer",
            EntryType::Boolean => "Boolean",
            EntryType::Enumeration(_) => "Enumeration",
        }
    }
}

/// One input or parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub name: &'static str,
    /// "input" or "parameter".
    pub causality: &'static str,
    pub ty: EntryType,
    pub unit: &'static str,
    pub min: f64,
    pub max: f64,
    pub default: f64,
    pub description: &'static str,
}

impl Entry {
    pub fn of_spec(s: &ParamSpec) -> Entry {
        Entry {
            name: s.name,
            causality: "parameter",
            ty: match s.kind {
                ParamKind::Real => EntryType::Real,
                ParamKind::Integer => EntryType::Integer,
                ParamKind::Boolean => EntryType::Boolean,
                ParamKind::Enumeration(l) => EntryType::Enumeration(l.labels),
            },
            unit: s.unit,
            min: s.min,
            max: s.max,
            default: s.default,
            description: s.description,
        }
    }

    /// A value as the user writes it: enumeration label, true/false, integer or number.
    pub fn show(&self, v: f64) -> String {
        match self.ty {
            EntryType::Boolean => (if v == 0.0 { "false" } else { "true" }).to_string(),
            EntryType::Enumeration(l) => {
                let i = v as usize;
                if v >= 0.0 && v.fract() == 0.0 && i < l.len() {
                    format!("{} ({i})", l[i])
                } else {
                    short_number(v)
                }
            }
            EntryType::Integer => format!("{}", v as i64),
            EntryType::Real => short_number(v),
        }
    }
}

/// A number in its shortest round-trip form, with an exponent outside [1e-3, 1e6).
pub fn short_number(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-3..1e6).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The inputs (real, then Boolean).
pub fn inputs() -> Vec<Entry> {
    INPUTS
        .iter()
        .map(|(_, name, unit, start, min, max, desc)| Entry {
            name,
            causality: "input",
            ty: EntryType::Real,
            unit,
            min: *min,
            max: *max,
            default: *start,
            description: desc,
        })
        .chain(BOOLEAN_INPUTS.iter().map(|(_, name, start, desc)| Entry {
            name,
            causality: "input",
            ty: EntryType::Boolean,
            unit: "",
            min: 0.0,
            max: 1.0,
            default: if *start { 1.0 } else { 0.0 },
            description: desc,
        }))
        .collect()
}

/// A part of the model and its entries.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    pub key: String,
    pub title: String,
    pub entries: Vec<Entry>,
}

/// Entries grouped by part: the inputs first, then the parts in the order of [`PARTS`], then
/// unknown prefixes alphabetically; entries keep their order within a part.
pub fn grouped(params: &[ParamSpec]) -> Vec<Group> {
    let mut groups = vec![Group {
        key: "inputs".into(),
        title: "Inputs".into(),
        entries: inputs(),
    }];
    let mut rest: Vec<Group> = Vec::new();
    for s in params {
        let (key, title) = part_of(s.name);
        match rest.iter_mut().find(|g| g.key == key) {
            Some(g) => g.entries.push(Entry::of_spec(s)),
            None => rest.push(Group {
                key,
                title,
                entries: vec![Entry::of_spec(s)],
            }),
        }
    }
    let rank = |k: &str| PARTS.iter().position(|(p, _)| *p == k).unwrap_or(PARTS.len());
    rest.sort_by(|a, b| rank(&a.key).cmp(&rank(&b.key)).then_with(|| a.key.cmp(&b.key)));
    groups.extend(rest);
    groups
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_by_longest_prefix() {
        assert_eq!(part_of("bearing.upper.pads").0, "bearing.upper");
        assert_eq!(part_of("bearing.k").0, "bearing");
        assert_eq!(part_of("bearing.model").0, "bearing");
        assert_eq!(part_of("rim.E").1, "Rim");
        // a new prefix forms its own part
        assert_eq!(
            part_of("turbine.inertia"),
            ("turbine".to_string(), "turbine".to_string())
        );
        // "rigx.y" is not in "rig"
        assert_eq!(part_of("rigx.y").0, "rigx");
    }

    #[test]
    fn every_parameter_of_the_fmu_is_in_one_group() {
        let specs = super::super::variables::all_param_specs();
        let g = grouped(&specs);
        let n: usize = g.iter().skip(1).map(|g| g.entries.len()).sum();
        assert_eq!(n, specs.len());
        assert_eq!(g[0].entries.len(), INPUTS.len() + BOOLEAN_INPUTS.len());
        let keys: Vec<&str> = g.iter().map(|g| g.key.as_str()).collect();
        let mut dedup = keys.clone();
        dedup.dedup();
        assert_eq!(keys, dedup, "each part once");
    }

    #[test]
    fn values_are_shown_as_the_user_writes_them() {
        let e = Entry::of_spec(&crate::specs::BEARING_MODEL);
        assert_eq!(e.show(1.0), "tilting_pad (1)");
        let b = inputs().into_iter().find(|e| e.name == "breaker").unwrap();
        assert_eq!(b.show(1.0), "true");
    }
}
