//! A loaded [`Machine`] as bytes, for the serialized FMU state: everything a simulation is
//! built from (model kind, parameter values, shape profiles, user bearing curves), so that a
//! restored state never re-reads a machine file (which may have changed or gone since).
//!
//! Layout (little-endian, [`crate::bytes`]): `str name` · `str model id` · `str source` ·
//! `str description` · `u64 n, n × (str name, f64 value)` · `u64 n, n × (str key, str text)`
//! assumptions · four profiles (rotor upper, rotor lower, stator upper, stator lower) ·
//! `4 × f64` shape weights · two optional curve sets (upper, lower bearing).
//! Profile: `u8 0` zero | `u8 1, u64 n, n × (u64 k, f64 a, f64 b)` Fourier |
//! `u8 2, f64s angles, f64s values` table. Curve set: `bool present` · `f64 ω_ref` ·
//! `f64 ε_max` · `str source` · `u64 n, n ×` curve; curve: `u8 0, f64s ε, f64s k` table |
//! `u8 1, 4 × f64` exponential fit.
//!
//! Reading validates what the machine-file reader validates: every parameter is one of the
//! model kind's, finite and within its range; profiles and curves go through their own
//! constructors (finite values, increasing angles and ε, orders within
//! [`MAX_HARMONIC_ORDER`]).

use super::{Machine, ModelKind};
use crate::bearing::fit::{Curve, ExpFit, Pchip};
use crate::bearing::map::CurveSet;
use crate::bytes::{BytesError, Reader, Writer};
use crate::magnetics::shapes::{EdgePair, Profile, ShapeSet, MAX_HARMONIC_ORDER};
use crate::params::{check, ParamValues};
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// Most entries of any list in a machine snapshot (parameters, harmonics, table points,
/// curves): far above what a machine file of [`crate::limits::MACHINE_FILE_MAX_BYTES`] can
/// give; the reader's length checks already bound every list by the bytes that remain.
const MAX_ENTRIES: usize = 1 << 22;

/// Why saved machine bytes are refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SnapshotError {
    #[error(transparent)]
    Bytes(#[from] BytesError),
    #[error("{0}")]
    Invalid(String),
}

fn invalid<T>(m: impl Into<String>) -> Result<T, SnapshotError> {
    Err(SnapshotError::Invalid(m.into()))
}

fn save_profile(w: &mut Writer, p: &Profile) {
    match p {
        Profile::Zero => w.0.push(0),
        Profile::Fourier(h) => {
            w.0.push(1);
            w.u64(h.len() as u64);
            for &(k, a, b) in h {
                w.u64(u64::from(k));
                w.f64(a);
                w.f64(b);
            }
        }
        Profile::Table { angles, values } => {
            w.0.push(2);
            w.f64s(angles);
            w.f64s(values);
        }
    }
}

fn load_profile(r: &mut Reader) -> Result<Profile, SnapshotError> {
    match r.bytes(1)?[0] {
        0 => Ok(Profile::Zero),
        1 => {
            let n = r.count(24, MAX_ENTRIES)?;
            let mut rows = Vec::with_capacity(n);
            for _ in 0..n {
                let k = r.u64()?;
                if k > u64::from(MAX_HARMONIC_ORDER) {
                    return invalid(format!("harmonic order {k} above {MAX_HARMONIC_ORDER}"));
                }
                rows.push((k as f64, r.f64()?, r.f64()?));
            }
            Profile::harmonics(&rows).or_else(|(_, m)| invalid(m))
        }
        2 => {
            let angles = r.f64s()?;
            let values = r.f64s()?;
            if angles.is_empty()
                || angles.len() != values.len()
                || angles.iter().chain(&values).any(|v| !v.is_finite())
                || angles.windows(2).any(|w| w[1] <= w[0])
                || angles[0] < 0.0
                || angles[angles.len() - 1] >= 2.0 * PI
            {
                return invalid("a shape table needs as many finite values as angles, increasing within [0, 2π)");
            }
            Ok(Profile::Table { angles, values })
        }
        t => invalid(format!("unknown shape profile kind {t}")),
    }
}

fn save_curves(w: &mut Writer, c: Option<&CurveSet>) {
    w.bool(c.is_some());
    let Some(c) = c else { return };
    w.f64(c.omega_ref);
    w.f64(c.eps_max);
    w.str(&c.source);
    w.u64(c.curves.len() as u64);
    for curve in &c.curves {
        match curve {
            Curve::Table(t) => {
                w.0.push(0);
                let (x, y) = t.nodes();
                w.f64s(x);
                w.f64s(y);
            }
            Curve::Exp(f) => {
                w.0.push(1);
                for v in [f.a, f.b, f.c, f.d] {
                    w.f64(v);
                }
            }
        }
    }
}

fn load_curves(r: &mut Reader) -> Result<Option<CurveSet>, SnapshotError> {
    if !r.bool()? {
        return Ok(None);
    }
    let omega_ref = r.f64()?;
    let eps_max = r.f64()?;
    let source = r.str()?;
    if !(omega_ref.is_finite() && omega_ref > 0.0 && eps_max > 0.0 && eps_max < 1.0) {
        return invalid(format!(
            "bearing curves at speed {omega_ref} rad/s up to ε = {eps_max} (need a finite speed > 0, ε in (0, 1))"
        ));
    }
    let n = r.count(1, 16)?;
    if n != 16 {
        return invalid(format!("a bearing curve set has 16 curves, not {n}"));
    }
    let mut curves = Vec::with_capacity(16);
    for _ in 0..n {
        curves.push(match r.bytes(1)?[0] {
            0 => {
                let (x, y) = (r.f64s()?, r.f64s()?);
                Curve::Table(Pchip::new(&x, &y).or_else(|e| invalid(e.to_string()))?)
            }
            1 => {
                let f = ExpFit {
                    a: r.f64()?,
                    b: r.f64()?,
                    c: r.f64()?,
                    d: r.f64()?,
                };
                if ![f.a, f.b, f.c, f.d].iter().all(|v| v.is_finite()) {
                    return invalid("an exponential bearing fit has a non-finite coefficient");
                }
                Curve::Exp(f)
            }
            t => return invalid(format!("unknown bearing curve kind {t}")),
        });
    }
    Ok(Some(CurveSet {
        curves,
        omega_ref,
        eps_max,
        source,
    }))
}

impl Machine {
    /// Write everything a simulation of this machine is built from.
    pub fn save_bytes(&self, w: &mut Writer) {
        w.str(&self.name);
        w.str(self.model.id());
        w.str(&self.source);
        w.str(&self.description);
        w.u64(self.values.0.len() as u64);
        for (k, v) in &self.values.0 {
            w.str(k);
            w.f64(*v);
        }
        w.u64(self.assumptions.len() as u64);
        for (k, v) in &self.assumptions {
            w.str(k);
            w.str(v);
        }
        let s = &self.shapes;
        for p in [&s.rotor.upper, &s.rotor.lower, &s.stator.upper, &s.stator.lower] {
            save_profile(w, p);
        }
        for x in s.weights().iter().flatten() {
            w.f64(*x);
        }
        for c in &self.bearing_coefficients {
            save_curves(w, c.as_ref());
        }
    }

    /// Read what [`Machine::save_bytes`] wrote, validating it as a machine file is validated.
    pub fn load_bytes(r: &mut Reader) -> Result<Machine, SnapshotError> {
        let name = r.str()?;
        let id = r.str()?;
        let model = ModelKind::from_id(&id)
            .ok_or_else(|| SnapshotError::Invalid(format!("unknown model kind '{}'", crate::userfile::clip(&id))))?;
        let source = r.str()?;
        let description = r.str()?;
        let specs = model.specs();
        let mut values = ParamValues::default();
        for _ in 0..r.count(16, MAX_ENTRIES)? {
            let k = r.str()?;
            let v = r.f64()?;
            let spec = specs.iter().find(|s| s.name == k).ok_or_else(|| {
                SnapshotError::Invalid(format!(
                    "'{}' is not a parameter of model '{}'",
                    crate::userfile::clip(&k),
                    model.id()
                ))
            })?;
            check(spec, v).map_err(|e| SnapshotError::Invalid(e.to_string()))?;
            values.set(&k, v);
        }
        let mut assumptions = BTreeMap::new();
        for _ in 0..r.count(16, MAX_ENTRIES)? {
            let k = r.str()?;
            assumptions.insert(k, r.str()?);
        }
        let [ru, rl, su, sl] = [load_profile(r)?, load_profile(r)?, load_profile(r)?, load_profile(r)?];
        let mut weights = [[0.0; 2]; 2];
        for x in weights.iter_mut().flatten() {
            *x = r.f64()?;
        }
        let shapes = ShapeSet::with_weights(
            EdgePair { upper: ru, lower: rl },
            EdgePair { upper: su, lower: sl },
            weights,
        )
        .ok_or_else(|| SnapshotError::Invalid("shape weights must be finite".into()))?;
        let bearing_coefficients = [load_curves(r)?, load_curves(r)?];
        Ok(Machine {
            name,
            model,
            description,
            values,
            assumptions,
            shapes,
            bearing_coefficients,
            source,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_and_the_all_features_file_round_trip() {
        let mut machines: Vec<Machine> = super::super::PRESETS
            .iter()
            .map(|(n, _)| Machine::load(n, None).unwrap())
            .collect();
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
        machines.push(Machine::load(dir.join("machine_all_features.toml").to_str().unwrap(), None).unwrap());
        assert!(machines
            .iter()
            .any(|m| m.bearing_coefficients.iter().any(Option::is_some)));
        assert!(machines.iter().any(|m| !m.shapes.is_zero()));
        for m in machines {
            let mut w = Writer::default();
            m.save_bytes(&mut w);
            let mut r = Reader::new(&w.0);
            assert_eq!(Machine::load_bytes(&mut r).unwrap(), m, "{}", m.name);
            r.finish().unwrap();
            // every truncation is refused, never a panic
            for n in 0..w.0.len() {
                let mut r = Reader::new(&w.0[..n]);
                assert!(Machine::load_bytes(&mut r).is_err() || r.finish().is_err() || n == w.0.len());
            }
        }
    }

    #[test]
    fn out_of_range_parameter_refused() {
        let mut m = Machine::load("prototype", None).unwrap();
        m.values.set("shaft.alpha", 2.0);
        let mut w = Writer::default();
        m.save_bytes(&mut w);
        let e = Machine::load_bytes(&mut Reader::new(&w.0)).unwrap_err();
        assert!(e.to_string().contains("shaft.alpha"), "{e}");
    }
}
