//! Unit definitions (SI base-unit exponents and display units) for every unit the FMUs use.

use crate::fmi::description::{DisplayUnitDef, ModelDescription, UnitDef, VarType};

/// All units known to the product; a model description lists the ones its variables use.
pub fn all_units() -> Vec<UnitDef> {
    let u = |name, kg, m, s, rad, display: Vec<DisplayUnitDef>| UnitDef {
        name,
        kg,
        m,
        s,
        rad,
        a: 0,
        factor: 1.0,
        display,
    };
    let d = |name, factor| DisplayUnitDef {
        name,
        factor,
        offset: 0.0,
    };
    vec![
        u("1", 0, 0, 0, 0, vec![]),
        u("s", 0, 0, 1, 0, vec![d("ms", 1e3)]),
        u("1/s", 0, 0, -1, 0, vec![]),
        u("Hz", 0, 0, -1, 0, vec![]),
        u("m", 0, 1, 0, 0, vec![d("mm", 1e3), d("um", 1e6)]),
        u("m4", 0, 4, 0, 0, vec![]),
        u("rad", 0, 0, 0, 1, vec![d("deg", 180.0 / std::f64::consts::PI)]),
        u("rad/s", 0, 0, -1, 1, vec![d("rpm", 30.0 / std::f64::consts::PI)]),
        u("kg", 1, 0, 0, 0, vec![d("t", 1e-3)]),
        u("kg.m2", 1, 2, 0, 0, vec![]),
        u("kg/m3", 1, -3, 0, 0, vec![]),
        u("N", 1, 1, -2, 0, vec![d("kN", 1e-3)]),
        u("N.m", 1, 2, -2, 0, vec![d("kN.m", 1e-3), d("MN.m", 1e-6)]),
        u("N.m/rad", 1, 2, -2, -1, vec![]),
        u("N.m.s/rad", 1, 2, -1, -1, vec![]),
        u("N/m", 1, 0, -2, 0, vec![d("MN/m", 1e-6)]),
        u("N.s/m", 1, 0, -1, 0, vec![d("kN.s/m", 1e-3)]),
        u("Pa", 1, -1, -2, 0, vec![d("GPa", 1e-9), d("MPa", 1e-6)]),
        u("Pa.s", 1, -1, -1, 0, vec![d("mPa.s", 1e3)]),
        u("W", 1, 2, -3, 0, vec![d("kW", 1e-3), d("MW", 1e-6)]),
        // reactive and apparent power: the dimension of the watt, their own names as in IEC 60050
        u("var", 1, 2, -3, 0, vec![d("kvar", 1e-3), d("Mvar", 1e-6)]),
        u("VA", 1, 2, -3, 0, vec![d("kVA", 1e-3), d("MVA", 1e-6)]),
        // volt = kg m^2 s^-3 A^-1
        UnitDef {
            a: -1,
            ..u("V", 1, 2, -3, 0, vec![d("kV", 1e-3)])
        },
        // tesla = kg s^-2 A^-1
        UnitDef {
            a: -1,
            ..u("T", 1, 0, -2, 0, vec![])
        },
    ]
}

impl ModelDescription {
    /// Fill `units` with the definitions of exactly the units the variables use.
    #[must_use]
    pub fn with_units(mut self) -> Self {
        let used: Vec<&str> = self
            .variables
            .iter()
            .filter_map(|v| match v.ty {
                VarType::Real { unit, .. } if !unit.is_empty() => Some(unit),
                _ => None,
            })
            .collect();
        self.units = all_units().into_iter().filter(|u| used.contains(&u.name)).collect();
        self
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn unit_names_unique() {
        let u = super::all_units();
        for (i, a) in u.iter().enumerate() {
            assert!(u[i + 1..].iter().all(|b| b.name != a.name), "{}", a.name);
        }
    }
}
