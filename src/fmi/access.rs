//! Checks shared by the FMI 2.0 and FMI 3.0 variable setters: type, finiteness and range of
//! a value against its [`VarDef`].

use super::description::{format_real, VarDef, VarType};
use super::error::FmiError;
use super::model::Value;

/// Refuse a non-finite Real and any value outside the variable's `[min, max]`.
pub fn check_range(v: &VarDef, value: &Value) -> Result<(), FmiError> {
    match (&v.ty, value) {
        (VarType::Real { min, max, unit, .. }, Value::Real(x)) => {
            if !x.is_finite() {
                return Err(FmiError::invalid(format!("value {x} of '{}' is not finite", v.name)));
            }
            if min.is_some_and(|m| *x < m) || max.is_some_and(|m| *x > m) {
                return Err(FmiError::invalid(format!(
                    "value {x} {unit} of '{}' is outside its range [{}, {}]",
                    v.name,
                    min.map_or("-inf".into(), format_real),
                    max.map_or("inf".into(), format_real)
                )));
            }
            Ok(())
        }
        (VarType::Integer { min, max } | VarType::Enumeration { min, max, .. }, Value::Integer(x)) => {
            if min.is_some_and(|m| *x < m) || max.is_some_and(|m| *x > m) {
                let labels = match &v.ty {
                    VarType::Enumeration { ty, .. } => format!(
                        " ({})",
                        ty.items()
                            .map(|(i, l, _)| format!("{i} = {l}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                    _ => String::new(),
                };
                return Err(FmiError::invalid(format!(
                    "value {x} of '{}' is outside its range [{}, {}]{labels}",
                    v.name,
                    min.map_or("-inf".into(), |m| m.to_string()),
                    max.map_or("inf".into(), |m| m.to_string())
                )));
            }
            Ok(())
        }
        (VarType::Boolean, Value::Boolean(_)) | (VarType::String, Value::String(_)) => Ok(()),
        (ty, value) => Err(FmiError::invalid(format!(
            "'{}' is a {} variable, not {}",
            v.name,
            ty.base(),
            value.base()
        ))),
    }
}

/// Validate a model just restored from a serialized FMU state, as the setters would have
/// validated its values: every scalar parameter and input within its variable's range, and
/// when the instance is past initialisation (`running`) every scalar Real output finite and
/// the model's time equal to the last successful time of the state (`last_time`).
pub fn check_restored(
    desc: &super::description::ModelDescription,
    model: &mut dyn super::model::FmuModel,
    running: bool,
    last_time: f64,
) -> Result<(), FmiError> {
    use super::description::Causality;
    let bad = |m: String| FmiError::invalid(format!("serialized FMU state is not valid: {m}"));
    for (i, v) in desc.variables.iter().enumerate() {
        if !v.dimensions.is_empty() || v.name == "time" {
            continue;
        }
        match v.causality {
            Causality::Parameter | Causality::Input => {
                let x = model.get(i).map_err(|e| bad(e.to_string()))?;
                check_range(v, &x).map_err(|e| bad(e.to_string()))?;
            }
            Causality::Output if running => match model.get(i).map_err(|e| bad(e.to_string()))? {
                Value::Real(x) if !x.is_finite() => return Err(bad(format!("output '{}' = {x}", v.name))),
                _ => {}
            },
            _ => {}
        }
    }
    if running {
        let t = model.time();
        if !(t.is_finite() && (t - last_time).abs() <= 1e-9 * t.abs().max(1.0)) {
            return Err(bad(format!(
                "the model's time {t} s is not the state's last successful time {last_time} s"
            )));
        }
    }
    Ok(())
}
