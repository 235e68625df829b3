//! The committed modelDescription.xml, the binary's runtime tables and the values an
//! instance reports must agree entry by entry.
// The unsafe blocks are calls of the exported C ABI with arguments the test owns, or with
// deliberately invalid ones the FMU must refuse; they are not annotated one by one.
#![allow(clippy::undocumented_unsafe_blocks)]

mod common;

use common::*;
use hydrogenerator::fmi::description::*;
use hydrogenerator::fmi::fmi2::types::*;
use hydrogenerator::fmi::fmi3::xml as fmi3_xml;
use hydrogenerator::fmi::xml::model_description_xml;
use hydrogenerator::fmu::exports::*;
use hydrogenerator::fmu::variables;
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::{BTreeMap, HashSet};

type Attrs = BTreeMap<String, String>;

/// (element name, attributes) of every start/empty element, in document order.
fn elements(xml: &str) -> Vec<(String, Attrs)> {
    let mut r = Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => {
                let name = e.name().as_ref().to_string();
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        (
                            a.key.as_ref().to_string(),
                            a.normalized_value(quick_xml::XmlVersion::Explicit1_0)
                                .unwrap()
                                .into_owned(),
                        )
                    })
                    .collect();
                out.push((name, attrs));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn committed_path(id: &str) -> String {
    if id == variables::MODEL_IDENTIFIER {
        "modelDescription/modelDescription.xml".into()
    } else {
        format!("modelDescription/{id}.xml")
    }
}

#[test]
fn committed_model_descriptions_are_current() {
    for (id, md) in hydrogenerator::fmu::all_descriptions() {
        let path = committed_path(&id);
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == model_description_xml(&md),
            "{path} is stale: run `make model-description`"
        );
    }
}

#[test]
fn committed_fmi3_model_descriptions_are_current() {
    for (id, md) in hydrogenerator::fmu::all_descriptions() {
        let path = format!("modelDescription/{id}-fmi3.xml");
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == fmi3_xml::model_description_xml(&md),
            "{path} is stale: run `make model-description`"
        );
    }
}

#[test]
fn fmi3_variables_match_the_runtime_table() {
    for (id, md) in hydrogenerator::fmu::all_descriptions() {
        let xml = std::fs::read_to_string(format!("modelDescription/{id}-fmi3.xml")).unwrap();
        let els = elements(&xml);
        let start = els.iter().position(|(n, _)| n == "ModelVariables").unwrap();
        let end = els.iter().position(|(n, _)| n == "ModelStructure").unwrap();
        let vars: Vec<&(String, Attrs)> = els[start + 1..end]
            .iter()
            .filter(|(n, _)| !matches!(n.as_str(), "Dimension" | "Start"))
            .collect();
        // `time` first, then every variable of the table, value reference index + 1
        assert_eq!(vars[0].1["name"], "time");
        assert_eq!(vars[0].1["causality"], "independent");
        assert_eq!(vars.len(), md.variables.len() + 1, "{id}");
        let mut seen = HashSet::new();
        for (i, (v, (ty, a))) in md
            .variables
            .iter()
            .zip(vars[1..].iter().map(|x| (&x.0, &x.1)))
            .enumerate()
        {
            assert_eq!(a["name"], v.name);
            let vr: u32 = a["valueReference"].parse().unwrap();
            assert!(seen.insert(vr), "duplicate value reference {vr}");
            assert_eq!(fmi3_xml::index_of_vr(&md, vr), Some(i), "{}", v.name);
            assert_eq!(ty.as_str(), fmi3_xml::type_name(&md, i), "{}", v.name);
            assert_eq!(a["causality"], fmi3_xml::causality(&md, i), "{}", v.name);
            // FMI 3.0 rules: a dimension is a UInt64 structural parameter, fixed or tunable
            if md.is_dimension(i) {
                assert_eq!(ty, "UInt64");
                assert_eq!(a["causality"], "structuralParameter");
                assert!(matches!(a["variability"].as_str(), "fixed" | "tunable"));
            }
        }
        // every Dimension refers to a structural parameter
        for (n, a) in &els[start + 1..end] {
            if n == "Dimension" {
                let vr: u32 = a["valueReference"].parse().unwrap();
                let d = fmi3_xml::index_of_vr(&md, vr).expect("dimension refers to a variable");
                assert_eq!(fmi3_xml::causality(&md, d), "structuralParameter");
            }
        }
        // every output in ModelStructure, by value reference, in order
        let outs: Vec<u32> = els[end..]
            .iter()
            .filter(|(n, _)| n == "Output")
            .map(|(_, a)| a["valueReference"].parse().unwrap())
            .collect();
        let expected: Vec<u32> = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| fmi3_xml::vr_of(i))
            .collect();
        assert_eq!(outs, expected, "{id}");
    }
}

#[test]
fn every_variable_matches_the_runtime_table() {
    for (id, md) in hydrogenerator::fmu::all_descriptions() {
        check_against_runtime(&md, &std::fs::read_to_string(committed_path(&id)).unwrap());
    }
}

fn check_against_runtime(md: &ModelDescription, xml: &str) {
    let els = elements(xml);
    let units: HashSet<String> = els
        .iter()
        .filter(|(n, _)| n == "Unit")
        .map(|(_, a)| a["name"].clone())
        .collect();
    // ScalarVariable followed by its type element
    let mut vars = Vec::new();
    for (i, (n, a)) in els.iter().enumerate() {
        if n == "ScalarVariable" {
            vars.push((a.clone(), els[i + 1].0.clone(), els[i + 1].1.clone()));
        }
    }
    let fmi2: Vec<&VarDef> = md.fmi2_variables().collect();
    assert_eq!(vars.len(), fmi2.len());
    let types: HashSet<String> = els
        .iter()
        .filter(|(n, _)| n == "SimpleType")
        .map(|(_, a)| a["name"].clone())
        .collect();
    for ((sv, ty, ta), v) in vars.iter().zip(fmi2.iter().copied()) {
        assert_eq!(sv["name"], v.name);
        assert_eq!(sv["valueReference"], v.value_reference.to_string(), "{}", v.name);
        assert_eq!(sv["causality"], v.causality.as_str(), "{}", v.name);
        assert_eq!(sv["variability"], v.variability.as_str(), "{}", v.name);
        assert_eq!(
            sv.get("initial").map(String::as_str),
            v.initial.map(|i| i.as_str()),
            "{}",
            v.name
        );
        assert_eq!(sv["description"], v.description, "{}", v.name);
        assert_eq!(ty, v.type_name(), "{}", v.name);
        match (&v.ty, &v.start) {
            (VarType::Real { unit, min, max, .. }, start) => {
                assert_eq!(ta.get("unit").map(String::as_str).unwrap_or(""), *unit, "{}", v.name);
                if !unit.is_empty() {
                    assert!(units.contains(*unit), "unit {unit} of {} not defined", v.name);
                }
                let num = |k: &str| ta.get(k).map(|s| s.parse::<f64>().unwrap());
                assert_eq!(num("min"), *min, "{}", v.name);
                assert_eq!(num("max"), *max, "{}", v.name);
                assert_eq!(
                    num("start"),
                    start
                        .as_ref()
                        .map(|s| if let Start::Real(x) = s { *x } else { f64::NAN }),
                    "{}",
                    v.name
                );
            }
            (VarType::Enumeration { ty, min, max }, start) => {
                assert_eq!(ta["declaredType"], ty.name, "{}", v.name);
                assert!(types.contains(ty.name), "type {} of {} not declared", ty.name, v.name);
                let num = |k: &str| ta.get(k).map(|s| s.parse::<i32>().unwrap());
                assert_eq!(num("min"), *min);
                assert_eq!(num("max"), *max);
                assert_eq!(
                    num("start"),
                    start
                        .as_ref()
                        .map(|s| if let Start::Integer(x) = s { *x } else { i32::MIN })
                );
            }
            (VarType::Integer { min, max }, start) => {
                let num = |k: &str| ta.get(k).map(|s| s.parse::<i32>().unwrap());
                assert_eq!(num("min"), *min);
                assert_eq!(num("max"), *max);
                assert_eq!(
                    num("start"),
                    start
                        .as_ref()
                        .map(|s| if let Start::Integer(x) = s { *x } else { i32::MIN })
                );
            }
            (VarType::Boolean, Some(Start::Boolean(b))) => assert_eq!(ta["start"], b.to_string()),
            (VarType::String, Some(Start::String(s))) => assert_eq!(&ta["start"], s),
            (_, None) => assert!(!ta.contains_key("start")),
            other => panic!("unexpected {other:?}"),
        }
        // FMI 2.0 rules: inputs and exact parameters carry a start value, calculated outputs none
        match v.causality {
            Causality::Input | Causality::Parameter => assert!(v.start.is_some(), "{} needs a start", v.name),
            Causality::Output => assert!(v.start.is_none(), "{} must not have a start", v.name),
            _ => {}
        }
    }
    // unique value references per base type
    let mut seen = HashSet::new();
    for v in &fmi2 {
        assert!(
            seen.insert((v.base_type().fmi2_space(), v.value_reference)),
            "duplicate vr {} {}",
            v.type_name(),
            v.value_reference
        );
    }
    // ModelStructure: every output listed once in Outputs and in InitialUnknowns, in order
    let idx = |section: &str| -> Vec<usize> {
        let start = els.iter().position(|(n, _)| n == section).unwrap();
        els[start + 1..]
            .iter()
            .take_while(|(n, _)| n == "Unknown")
            .map(|(_, a)| a["index"].parse().unwrap())
            .collect()
    };
    let outputs: Vec<usize> = fmi2
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(idx("Outputs"), outputs);
    // InitialUnknowns: the outputs and the calculated parameters (FMI 2.0 section 2.2.8)
    let initial: Vec<usize> = fmi2
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.causality, Causality::Output | Causality::CalculatedParameter))
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(idx("InitialUnknowns"), initial);
    let de = els.iter().find(|(n, _)| n == "DefaultExperiment").unwrap();
    assert!(de.1.contains_key("stepSize") && de.1.contains_key("stopTime"));
}

#[test]
fn instance_reports_the_start_values() {
    // Every parameter and input read from a fresh instance (initialization mode, nothing set)
    // equals its start value in the model description.
    let md = variables::model_description();
    let f = Fmu::new("starts");
    assert_eq!(f.setup(0.0, None), FMI2_OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, FMI2_OK);
    for v in &md.variables {
        let r = v.value_reference;
        match &v.start {
            Some(Start::Real(x)) => {
                let mut got = f64::NAN;
                assert_eq!(unsafe { fmi2GetReal(f.c, &r, 1, &mut got) }, FMI2_OK);
                assert_eq!(got.to_bits(), x.to_bits(), "{}", v.name);
            }
            Some(Start::Integer(x)) => {
                let mut got = 0;
                assert_eq!(unsafe { fmi2GetInteger(f.c, &r, 1, &mut got) }, FMI2_OK);
                assert_eq!(got, *x, "{}", v.name);
            }
            Some(Start::Boolean(x)) => {
                let mut got = 7;
                assert_eq!(unsafe { fmi2GetBoolean(f.c, &r, 1, &mut got) }, FMI2_OK);
                assert_eq!(got != 0, *x, "{}", v.name);
            }
            Some(Start::String(x)) => assert_eq!(&f.get_string(&v.name), x),
            None => {}
        }
    }
}
