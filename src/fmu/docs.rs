//! `documentation/index.html` of the FMU: a table of contents with anchors, the variables
//! grouped by model part with their units and types (integers, Booleans and enumerations shown
//! as such), the unit definitions, the models with their references and each machine preset's
//! values with units and which of them are assumed. Generated from the same tables as the
//! model description ([`super::variables`], [`super::catalog`]), so the page and the XML never
//! disagree; `tests/documentation_page.rs` renders it in headless Chromium.

use super::catalog::{part_of, short_number, Entry};
use super::variables;
use crate::fmi::description::{Causality, ModelDescription, Start, VarDef, VarType};
use crate::fmi::xml::escape;
use crate::machine::{Machine, ModelKind, PRESETS};
use crate::params::ParamSpec;
use std::fmt::Write;

/// A model of the generator FMU: its `model` id (as in a machine file), title, what it holds
/// and where its equations come from (keys of `docs/references.md`, pages of `docs/`).
pub struct ModelDoc {
    pub id: &'static str,
    pub title: &'static str,
    pub content: &'static str,
    pub sources: &'static str,
}

/// The machine models, then the laws they share (bearings, magnetic pull, electrical machine,
/// shape deviations, time integration).
pub const MODELS: &[ModelDoc] = &[
    ModelDoc {
        id: "rigid4dof",
        title: "Rigid rotor on a flexible shaft (4 DOF)",
        content: "Rigid generator rotor on a massless flexible shaft between two guide bearings: lateral displacement and tilt (x, y, theta_x, theta_y), gyroscopic coupling, shaft and bearing flexibility, bearing damping, magnetic pull with tilt terms, unbalance; rotor speed and angle are states driven by the hydraulic and the electrical torque.",
        sources: "[G2], ch. 2 (a sign slip of the flexibility term a2 corrected, docs/models.md); the electromechanical torque after [Kundur, ch. 3]; time integration [CH93].",
    },
    ModelDoc {
        id: "flexible_rim",
        title: "Flexible rim on connection plates",
        content: "Hub (x, y and rotation) on linear or tilting-pad guide bearings, a rim of curved Timoshenko beam elements, rigid poles offset from the rim, radial and tangential connection plates, per-pole magnetic forces; written in the frame turning with the hub, with speed and angle as states; second-order terms of the spinning state (hoop tension, centrifugal pendulum of the poles, plate prestress).",
        sources: "[PaperB] (Lagrangian model, Table 1 prototype data), [Lic], ch. 3; docs/models.md.",
    },
    ModelDoc {
        id: "tilting_pad_rig",
        title: "Vertical tilting-pad test rig",
        content: "Rigid vertical rotor on two eight-pad tilting-pad guide bearings on flexible brackets, with unbalance: the test rig of Paper A, for orbits and bearing coefficients.",
        sources: "[PaperA]; docs/validation/.",
    },
    ModelDoc {
        id: "bearing",
        title: "Guide bearings (bearing.model)",
        content: "linear: constant stiffness and damping coefficients. tilting_pad: eight-pad (or user pad count) tilting-pad bearing with eccentricity- and load-angle-dependent stiffness and damping, from the pad solver or from user coefficient curves.",
        sources: "[PaperA], [Lic], ch. 2; pad equilibrium after [Lund64], [APB81], film after [Hamrock].",
    },
    ModelDoc {
        id: "magnetic",
        title: "Magnetic pull (magnetic.model)",
        content: "linear: per-pole radial stiffness (negative spring) scaled by excitation squared. maxwell: normal Maxwell stress of the fundamental air-gap field over the actual gap, including the rotor and stator shape deviations.",
        sources: "[Behrend] (linear stiffness), [Lic], ch. 4; docs/magnetics.md.",
    },
    ModelDoc {
        id: "electrical",
        title: "Electrical machine",
        content: "Salient-pole synchronous machine (d- and q-axis rotor circuits, saturation) connected to the grid by a breaker; electrical torque and power, air-gap flux for the radial pull.",
        sources: "[Kundur], [SP98], [IEEE1110], [PSSE] (GENSAL); docs/electrical.md.",
    },
    ModelDoc {
        id: "shape",
        title: "Shape deviations",
        content: "Rotor (per pole) and stator (Fourier) shape deviations at the upper and lower rim edge, entering the air gap and so the magnetic forces.",
        sources: "[G2], §3; docs/magnetics.md.",
    },
    ModelDoc {
        id: "solver",
        title: "Time integration",
        content: "One implicit stepper for every machine: generalized-alpha for the mechanical states, its first-order form for the others, sub-steps no longer than solver.max_step inside each communication step.",
        sources: "[CH93], [JWH00]; docs/models.md.",
    },
];

/// Documentation page of the generator FMU.
pub fn index_html() -> String {
    let md = variables::model_description();
    let mut p = Page::new(&md);
    p.machines = true;
    p.render()
}

/// Documentation page of the FMU with `model_identifier` (generator or plant partner).
pub fn index_html_for(model_identifier: &str) -> Option<String> {
    if model_identifier == variables::MODEL_IDENTIFIER {
        return Some(index_html());
    }
    let (_, md) = super::all_descriptions()
        .into_iter()
        .find(|(id, _)| id == model_identifier)?;
    let sources = [
        &crate::plant::turbine::INFO,
        &crate::plant::governor::INFO,
        &crate::plant::grid::INFO,
    ]
    .into_iter()
    .find(|i| i.model_identifier == model_identifier)
    .map_or("", |i| i.sources);
    let mut p = Page::new(&md);
    p.sources = Some(sources);
    Some(p.render())
}

/// An HTML id made of `prefix` and `name`: letters, digits, `.`, `-` and `_` stay, any other
/// character becomes `:` and its code in hex (`N/m` -> `N:2fm`), so that distinct names give
/// distinct ids and a fragment link never needs percent-encoding.
pub fn anchor(prefix: &str, name: &str) -> String {
    let mut o = format!("{prefix}-");
    for c in name.chars() {
        if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_') {
            o.push(c);
        } else {
            let _ = write!(o, ":{:x}", u32::from(c));
        }
    }
    o
}

/// A part of the page's variable list.
struct VarGroup<'a> {
    id: String,
    title: String,
    vars: Vec<&'a VarDef>,
}

/// An entry of the table of contents: anchor, title and the entries below it.
struct TocEntry {
    id: String,
    title: String,
    subs: Vec<(String, String)>,
}

struct Page<'a> {
    md: &'a ModelDescription,
    /// The generator: models and machine presets.
    machines: bool,
    /// A partner: its sources.
    sources: Option<&'static str>,
    toc: Vec<TocEntry>,
    body: String,
}

impl<'a> Page<'a> {
    fn new(md: &'a ModelDescription) -> Self {
        Page {
            md,
            machines: false,
            sources: None,
            toc: Vec::new(),
            body: String::new(),
        }
    }

    /// The variables by part: inputs, outputs, then the parameters by model part (the order
    /// of [`super::catalog::PARTS`], as `hydrogenerator params`), then anything else.
    fn groups(&self) -> Vec<VarGroup<'a>> {
        let mut inputs = VarGroup {
            id: "var-inputs".into(),
            title: "Inputs".into(),
            vars: Vec::new(),
        };
        let mut outputs = VarGroup {
            id: "var-outputs".into(),
            title: "Outputs".into(),
            vars: Vec::new(),
        };
        let mut other = VarGroup {
            id: "var-other".into(),
            title: "Other variables".into(),
            vars: Vec::new(),
        };
        let mut parts: Vec<(String, VarGroup<'a>)> = Vec::new();
        for v in &self.md.variables {
            match v.causality {
                Causality::Input => inputs.vars.push(v),
                Causality::Output => outputs.vars.push(v),
                Causality::Parameter | Causality::CalculatedParameter => {
                    let (key, title) = part_of(&v.name);
                    match parts.iter_mut().find(|(k, _)| *k == key) {
                        Some((_, g)) => g.vars.push(v),
                        None => parts.push((
                            key.clone(),
                            VarGroup {
                                id: anchor("part", &key),
                                title: format!("Parameters: {title}"),
                                vars: vec![v],
                            },
                        )),
                    }
                }
                _ => other.vars.push(v),
            }
        }
        let rank = |k: &str| {
            super::catalog::PARTS
                .iter()
                .position(|(p, _)| *p == k)
                .unwrap_or(super::catalog::PARTS.len())
        };
        parts.sort_by(|a, b| rank(&a.0).cmp(&rank(&b.0)).then_with(|| a.0.cmp(&b.0)));
        [inputs, outputs]
            .into_iter()
            .chain(parts.into_iter().map(|(_, g)| g))
            .chain([other])
            .filter(|g| !g.vars.is_empty())
            .collect()
    }

    fn section(&mut self, id: &str, title: &str, subs: Vec<(String, String)>) {
        let _ = writeln!(self.body, "<h2 id=\"{id}\">{}</h2>", escape(title));
        self.toc.push(TocEntry {
            id: id.to_string(),
            title: title.to_string(),
            subs,
        });
    }

    fn render(mut self) -> String {
        let md = self.md;
        self.section("overview", "Overview", Vec::new());
        let _ = writeln!(self.body, "<p>{}</p>", escape(&md.description));
        self.body.push_str(
            "<p>FMI 2.0 and FMI 3.0 co-simulation from one binary (<code>binaries/linux64</code>, \
             <code>binaries/win64</code> for FMI 2.0; <code>binaries/x86_64-linux</code>, \
             <code>binaries/x86_64-windows</code> for FMI 3.0). Variable communication step sizes, \
             FMU state get/set and serialization are supported. The FMI 3.0 FMU adds arrays (per \
             pole, per pad) sized by structural parameters that are set in Configuration Mode.</p>\n",
        );
        if self.machines {
            self.body.push_str(
                "<p>Parameters take their value from the selected <code>machine</code> (a preset \
                 below, or a machine file with the same keys) unless set explicitly; the column \
                 <em>start</em> is the FMU's default. The command-line tool <code>hydrogenerator \
                 params --machine NAME</code> lists the same table with a machine's values.</p>\n",
            );
        }
        let groups = self.groups();
        self.section(
            "variables",
            "Variables",
            groups.iter().map(|g| (g.id.clone(), g.title.clone())).collect(),
        );
        let n = |c: Causality| md.variables.iter().filter(|v| v.causality == c).count();
        let _ = writeln!(
            self.body,
            "<p>{} variables: {} inputs, {} outputs, {} parameters. Types are the FMI base types; \
             an Enumeration is set by its value (the integer in brackets) and listed with its \
             items; a Boolean is <code>true</code> or <code>false</code>.</p>",
            md.variables.len(),
            n(Causality::Input),
            n(Causality::Output),
            n(Causality::Parameter) + n(Causality::CalculatedParameter)
        );
        for g in &groups {
            let _ = writeln!(
                self.body,
                "<h3 id=\"{}\">{} <small>({})</small></h3>",
                g.id,
                escape(&g.title),
                g.vars.len()
            );
            self.body.push_str("<table><thead><tr><th>name</th><th>causality / variability</th><th>type</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr></thead><tbody>\n");
            for v in &g.vars {
                let row = var_row(md, v);
                self.body.push_str(&row);
            }
            self.body.push_str("</tbody></table>\n");
        }
        self.units();
        if self.machines {
            self.models();
            self.presets();
        }
        if let Some(s) = self.sources {
            self.section("sources", "Sources", Vec::new());
            let _ = writeln!(self.body, "<p>{}</p>", escape(s));
        }
        self.references();
        self.finish()
    }

    fn units(&mut self) {
        self.section("units", "Units", Vec::new());
        self.body.push_str("<p>Unit definitions of the model description: exponents of the SI base units and the factor to them; display units convert as <em>display = value / factor</em>.</p>\n<table><thead><tr><th>unit</th><th>SI base</th><th>factor</th><th>display units</th></tr></thead><tbody>\n");
        for u in &self.md.units {
            let base: Vec<String> = [("kg", u.kg), ("m", u.m), ("s", u.s), ("A", u.a), ("rad", u.rad)]
                .iter()
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| {
                    if *e == 1 {
                        (*n).to_string()
                    } else {
                        format!("{n}<sup>{e}</sup>")
                    }
                })
                .collect();
            let disp: Vec<String> = u
                .display
                .iter()
                .map(|d| format!("<code>{}</code> (factor {})", escape(d.name), short_number(d.factor)))
                .collect();
            let _ = writeln!(
                self.body,
                "<tr><td id=\"{}\"><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td></tr>",
                anchor("unit", u.name),
                escape(u.name),
                if base.is_empty() {
                    "1".to_string()
                } else {
                    base.join(" ")
                },
                short_number(u.factor),
                disp.join(", ")
            );
        }
        self.body.push_str("</tbody></table>\n");
    }

    fn models(&mut self) {
        self.section(
            "models",
            "Models",
            MODELS
                .iter()
                .map(|m| (anchor("model", m.id), m.title.to_string()))
                .collect(),
        );
        self.body.push_str("<p>A machine selects one of the first three models (<code>model</code> in its file); the laws below them are chosen by parameters. The references are listed <a href=\"#references\">below</a>; the equations as the code implements them are stated in the project's <code>docs/</code> pages.</p>\n");
        for m in MODELS {
            let _ = writeln!(
                self.body,
                "<h3 id=\"{}\">{} <small>(<code>{}</code>)</small></h3>\n<p>{}</p>\n<p><strong>Sources:</strong> {}</p>",
                anchor("model", m.id),
                escape(m.title),
                m.id,
                escape(m.content),
                escape(m.sources)
            );
        }
    }

    fn presets(&mut self) {
        let machines: Vec<Machine> = PRESETS
            .iter()
            .filter_map(|(name, _)| Machine::load(name, None).ok())
            .collect();
        self.section(
            "machines",
            "Machine presets",
            machines
                .iter()
                .map(|m| (anchor("machine", &m.name), m.name.clone()))
                .collect(),
        );
        self.body.push_str("<p>Each preset gives the values below; every other parameter takes its start value. Values marked <em>assumed</em> are not in the machine's publication; the reason is given. The presets are also in <code>resources/machines/</code>.</p>\n");
        for m in &machines {
            let specs: Vec<ParamSpec> = crate::sim::common_specs()
                .iter()
                .chain(m.model.specs())
                .copied()
                .collect();
            let spec = |k: &str| specs.iter().find(|s| s.name == k);
            let assumed = m.values.0.keys().filter(|k| m.assumptions.contains_key(*k)).count();
            let _ = writeln!(
                self.body,
                "<h3 id=\"{}\"><code>{}</code></h3>\n<p>{} Model <a href=\"#{}\"><code>{}</code></a>; {} values, {} of them assumed.</p>\n<table><thead><tr><th>parameter</th><th>value</th><th>unit</th><th>source</th></tr></thead><tbody>",
                anchor("machine", &m.name),
                escape(&m.name),
                escape(&m.description),
                anchor("model", model_anchor(m.model)),
                m.model.id(),
                m.values.0.len(),
                assumed
            );
            for (k, v) in &m.values.0 {
                let (value, unit) = match spec(k) {
                    Some(s) => {
                        let e = Entry::of_spec(s);
                        (e.show(*v), s.unit)
                    }
                    None => (short_number(*v), ""),
                };
                let name = if self.md.variables.iter().any(|x| x.name == *k) {
                    format!("<a href=\"#{}\"><code>{}</code></a>", anchor("v", k), escape(k))
                } else {
                    format!("<code>{}</code>", escape(k))
                };
                let note = m.assumptions.get(k).map_or_else(
                    || "given".to_string(),
                    |a| format!("<strong>assumed</strong>: {}", escape(a)),
                );
                let _ = writeln!(
                    self.body,
                    "<tr><td>{name}</td><td class=\"num\">{}</td><td>{}</td><td>{note}</td></tr>",
                    escape(&value),
                    escape(unit)
                );
            }
            // assumptions about quantities that are not parameters (derived data, shapes)
            for (k, a) in m.assumptions.iter().filter(|(k, _)| !m.values.0.contains_key(*k)) {
                let _ = writeln!(
                    self.body,
                    "<tr><td><code>{}</code></td><td></td><td></td><td><strong>assumed</strong>: {}</td></tr>",
                    escape(k),
                    escape(a)
                );
            }
            self.body.push_str("</tbody></table>\n");
        }
    }

    fn references(&mut self) {
        self.section("references", "References", Vec::new());
        self.body
            .push_str("<table><thead><tr><th>key</th><th>publication</th></tr></thead><tbody>\n");
        for (key, text) in REFERENCES {
            let _ = writeln!(
                self.body,
                "<tr><td id=\"{}\"><code>[{key}]</code></td><td>{}</td></tr>",
                anchor("ref", key),
                escape(text)
            );
        }
        self.body.push_str("</tbody></table>\n");
    }

    fn finish(self) -> String {
        let mut o = String::new();
        let _ = write!(
            o,
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
             <title>{} — FMU documentation</title>\n<style>{CSS}</style></head><body>\n\
             <h1>{} <small>{}</small></h1>\n<nav id=\"contents\"><h2>Contents</h2><ol>\n",
            escape(&self.md.model_name),
            escape(&self.md.model_name),
            escape(&self.md.version)
        );
        for TocEntry { id, title, subs } in &self.toc {
            let _ = write!(o, "<li><a href=\"#{id}\">{}</a>", escape(title));
            if !subs.is_empty() {
                o.push_str("<ol>");
                for (sid, st) in subs {
                    let _ = write!(o, "<li><a href=\"#{sid}\">{}</a></li>", escape(st));
                }
                o.push_str("</ol>");
            }
            o.push_str("</li>\n");
        }
        o.push_str("</ol></nav>\n<main>\n");
        o.push_str(&self.body);
        o.push_str("</main>\n</body></html>\n");
        o
    }
}

const CSS: &str = "body{font-family:sans-serif;max-width:80em;margin:2em auto;padding:0 1em;line-height:1.4}\
table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}\
th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}code{white-space:nowrap}\
nav#contents{border:1px solid #ccc;padding:0 1em;background:#fafafa}nav ol ol{font-size:95%}small{color:#555;font-weight:normal}";

/// The model anchor for a machine model.
fn model_anchor(k: ModelKind) -> &'static str {
    k.id()
}

/// The references the page cites (the keys of `docs/references.md`).
const REFERENCES: &[(&str, &str)] = &[
    ("Lic", "Licentiate thesis on hydropower generator dynamics (Luleå University of Technology): tilting-pad bearings, flexible rotor rim, electromagnetic model; it appends Papers A and B."),
    ("PaperA", "\"Rotordynamic characterization of tilting-pad bearings with eight pads in vertical rotors\" (Paper A of [Lic])."),
    ("PaperB", "\"Dynamic model for hydropower generators with floating rotor rim\" (Paper B of [Lic])."),
    ("G2", "Master thesis on the effect of rotor and stator shape deviations on the dynamics of the Krangfors G2 hydropower generator."),
    ("CH93", "J. Chung, G. M. Hulbert (1993), \"A time integration algorithm for structural dynamics with improved numerical dissipation: the generalized-α method\", J. Appl. Mech. 60:371–375."),
    ("JWH00", "K. E. Jansen, C. H. Whiting, G. M. Hulbert (2000), \"A generalized-α method for integrating the filtered Navier–Stokes equations with a stabilized finite element method\", Comput. Methods Appl. Mech. Engrg. 190:305–319."),
    ("Lund64", "J. W. Lund (1964), \"Spring and damping coefficients for the tilting-pad journal bearing\", ASLE Trans. 7:342–352."),
    ("APB81", "P. E. Allaire, J. K. Parsell, L. E. Barrett (1981), \"A pad perturbation method for the dynamic coefficients of tilting-pad journal bearings\", Wear 72:29–44."),
    ("Hamrock", "B. J. Hamrock, S. R. Schmid, B. O. Jacobson, Fundamentals of Fluid Film Lubrication, 2nd ed., Marcel Dekker (2004)."),
    ("Behrend", "B. A. Behrend (1900), \"On the mechanical forces in dynamos caused by magnetic attraction\", Trans. AIEE 17:613–633."),
    ("Kundur", "P. Kundur, Power System Stability and Control, McGraw-Hill (1994)."),
    ("SP98", "P. W. Sauer, M. A. Pai, Power System Dynamics and Stability, Prentice Hall (1998)."),
    ("IEEE1110", "IEEE Std 1110-2002, IEEE Guide for Synchronous Generator Modeling Practices and Applications in Power System Stability Analyses."),
    ("PSSE", "Siemens PTI, PSS®E Model Library: generator model GENSAL."),
    ("FMI2", "Modelica Association, Functional Mock-up Interface for Model Exchange and Co-Simulation, version 2.0.4 (2022)."),
    ("FMI3", "Modelica Association, Functional Mock-up Interface Specification, version 3.0.2 (2024)."),
];

/// One table row of a variable.
fn var_row(md: &ModelDescription, v: &VarDef) -> String {
    let (ty, unit, range) = match &v.ty {
        VarType::Real {
            unit,
            display_unit,
            min,
            max,
            ..
        } => {
            let u = match display_unit {
                Some(d) => format!("{} (shown in {})", escape(unit), escape(d)),
                None => escape(unit),
            };
            (
                "Real".to_string(),
                u,
                bounds(min.map(short_number), max.map(short_number)),
            )
        }
        VarType::Integer { min, max } => (
            "Integer".to_string(),
            String::new(),
            bounds(min.map(|x| x.to_string()), max.map(|x| x.to_string())),
        ),
        VarType::Enumeration { ty, .. } => {
            let items: Vec<String> = ty
                .items()
                .map(|(i, l, _)| format!("<code>{}</code> ({i})", escape(l)))
                .collect();
            (
                format!("Enumeration <code>{}</code>", escape(ty.name)),
                String::new(),
                items.join(", "),
            )
        }
        VarType::Boolean => ("Boolean".to_string(), String::new(), "false, true".to_string()),
        VarType::String => ("String".to_string(), String::new(), String::new()),
    };
    let start = match (&v.ty, &v.start) {
        (VarType::Enumeration { ty, .. }, Some(Start::Integer(i))) => {
            match usize::try_from(*i).ok().and_then(|i| ty.labels.get(i)) {
                Some(l) => format!("<code>{}</code> ({i})", escape(l)),
                None => i.to_string(),
            }
        }
        (_, Some(Start::Real(x))) => short_number(*x),
        (_, Some(s)) => escape(&s.to_string()),
        (_, None) => String::new(),
    };
    let mut desc = escape(&v.description);
    if !v.dimensions.is_empty() {
        let dims: Vec<String> = v
            .dimensions
            .iter()
            .filter_map(|&i| md.variables.get(i))
            .map(|d| {
                format!(
                    "<a href=\"#{}\"><code>{}</code></a>",
                    anchor("v", &d.name),
                    escape(&d.name)
                )
            })
            .collect();
        let _ = write!(desc, " <em>FMI 3.0 array [{}]</em>", dims.join(", "));
    }
    if v.structural {
        desc.push_str(" <em>Structural parameter (FMI 3.0 Configuration Mode).</em>");
    }
    format!(
        "<tr id=\"{}\"><td><code>{}</code></td><td>{} / {}</td><td>{ty}</td><td>{unit}</td><td class=\"num\">{start}</td><td>{range}</td><td>{desc}</td></tr>\n",
        anchor("v", &v.name),
        escape(&v.name),
        v.causality.as_str(),
        v.variability.as_str(),
    )
}

fn bounds(min: Option<String>, max: Option<String>) -> String {
    match (min, max) {
        (None, None) => String::new(),
        (a, b) => format!(
            "[{}, {}]",
            a.unwrap_or_else(|| "−∞".into()),
            b.unwrap_or_else(|| "∞".into())
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every `href="#x"` of `html` has an element with `id="x"`; ids are unique.
    fn check_links(html: &str) {
        let ids: Vec<&str> = html
            .split("id=\"")
            .skip(1)
            .filter_map(|s| s.split('"').next())
            .collect();
        let mut sorted = ids.clone();
        sorted.sort_unstable();
        let before = sorted.len();
        sorted.dedup();
        assert_eq!(before, sorted.len(), "duplicate ids");
        for h in html.split("href=\"#").skip(1).filter_map(|s| s.split('"').next()) {
            assert!(sorted.binary_search(&h).is_ok(), "link #{h} has no target");
        }
    }

    #[test]
    fn generator_page_has_contents_groups_types_and_presets() {
        let h = index_html();
        check_links(&h);
        assert!(h.contains("<nav id=\"contents\">"));
        for id in [
            "overview",
            "variables",
            "var-inputs",
            "var-outputs",
            "part-bearing",
            "units",
            "models",
            "machines",
            "references",
        ] {
            assert!(h.contains(&format!("id=\"{id}\"")), "{id}");
        }
        // an enumeration with its items and its start as a label, a Boolean as such
        assert!(h.contains("Enumeration <code>MagneticModel</code>"));
        assert!(h.contains("<code>maxwell</code> (1)"));
        assert!(h.contains("<td>Boolean</td>"));
        // every preset, with its assumed values
        for (name, _) in PRESETS {
            assert!(h.contains(&format!("id=\"{}\"", anchor("machine", name))), "{name}");
        }
        assert!(h.contains("<strong>assumed</strong>"));
        // (spelled apart so that the repository's grep for such references stays empty)
        assert!(!h.contains(&format!("{}.md", "MODEL")));
    }

    #[test]
    fn partner_pages_link_and_cite() {
        for id in ["HydroTurbine", "HydroGovernor", "PowerGrid"] {
            let h = index_html_for(id).expect(id);
            check_links(&h);
            assert!(h.contains("id=\"sources\""), "{id}");
        }
        assert!(index_html_for("Nope").is_none());
    }

    #[test]
    fn anchors_are_plain() {
        assert_eq!(anchor("v", "bearing.upper.Fx"), "v-bearing.upper.Fx");
        assert_eq!(anchor("v", "pole.dr[1]"), "v-pole.dr:5b1:5d");
        assert_eq!(anchor("machine", "krangfors_g2"), "machine-krangfors_g2");
        assert_ne!(anchor("unit", "N/m"), anchor("unit", "N.m"));
    }
}
