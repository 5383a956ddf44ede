//! FMI 3.0 arrays: table variables that are one quantity (the C-Plane's eigenvalues, the yacht's six
//! appendage forces), served by FMI 3.0 as one variable with a `<Dimension>`. The variable table
//! stays scalar (FMI 2.0 has no arrays); a model names its arrays in [`crate::model::ModelInfo`] and
//! this module turns the table and those names into the FMI 3.0 variable list, which the FMI 3.0
//! layer and the modelDescription writer both read.

use super::Variable;

/// One FMI 3.0 array: its name and description, and the table variables that are its elements, in
/// order. The elements share type, causality, variability, unit and range; the array takes the value
/// reference of its first element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Array {
    pub name: &'static str,
    pub description: &'static str,
    pub elements: &'static [&'static str],
}

/// One variable as FMI 3.0 sees it: a scalar of the table, or an array of several.
#[derive(Clone, Debug, PartialEq)]
pub struct Grouped {
    /// Its FMI 3.0 value reference: the table's value reference of its (first) element.
    pub vr: u32,
    /// The table's value references of its elements (one for a scalar).
    pub elements: Vec<u32>,
    /// The array it is, or `None` for a scalar.
    pub array: Option<&'static Array>,
}

impl Grouped {
    /// Its name: the array's, or the scalar's in the table.
    pub fn name(&self, table: &[Variable]) -> &'static str {
        self.array.map_or(table[self.vr as usize].name, |a| a.name)
    }
}

/// The FMI 3.0 variables of `table` with `arrays`, in the order of their value references; an
/// error names what makes an array inconsistent (an unknown element, elements that differ in type,
/// causality, variability, unit or range, a variable in two arrays, a continuous state or
/// derivative in one, an array name that is a variable's).
pub fn grouped(table: &[Variable], arrays: &'static [Array]) -> Result<Vec<Grouped>, String> {
    let mut owner: Vec<Option<&'static Array>> = vec![None; table.len()];
    let derivatives: Vec<u32> = super::states(table).into_iter().flat_map(|(s, d)| [s, d]).collect();
    for a in arrays {
        if a.elements.len() < 2 {
            return Err(format!("array {}: expected two or more elements", a.name));
        }
        if table.iter().any(|v| v.name == a.name) {
            return Err(format!("array {}: a variable of the table has this name", a.name));
        }
        let first = &table[element(table, a, a.elements[0])? as usize];
        for name in a.elements {
            let vr = element(table, a, name)?;
            let v = &table[vr as usize];
            let same = v.var_type() == first.var_type()
                && v.causality == first.causality
                && v.variability == first.variability
                && v.unit == first.unit
                && v.display_unit == first.display_unit
                && v.min.map(f64::to_bits) == first.min.map(f64::to_bits)
                && v.max.map(f64::to_bits) == first.max.map(f64::to_bits)
                && v.has_start() == first.has_start();
            if !same {
                return Err(format!(
                    "array {}: {name} differs from {} in type, causality, variability, unit, range or start",
                    a.name, first.name
                ));
            }
            if derivatives.contains(&vr) {
                return Err(format!("array {}: {name} is a continuous state or derivative", a.name));
            }
            if let Some(other) = owner[vr as usize].replace(a) {
                return Err(format!("{name} is an element of both {} and {}", other.name, a.name));
            }
        }
    }
    let mut out = Vec::new();
    for (vr, _) in table.iter().enumerate() {
        match owner[vr] {
            None => out.push(Grouped {
                vr: vr as u32,
                elements: vec![vr as u32],
                array: None,
            }),
            Some(a) if table[vr].name == a.elements[0] => out.push(Grouped {
                vr: vr as u32,
                elements: a
                    .elements
                    .iter()
                    .map(|n| element(table, a, n).expect("checked"))
                    .collect(),
                array: Some(a),
            }),
            Some(_) => {} // a later element: reached through its array
        }
    }
    Ok(out)
}

/// FMI 3.0's independent variable `time`: a value reference after the table's (the table declares no
/// time; FMI 2.0 needs none).
pub fn time_reference(table: &[Variable]) -> u32 {
    table.len() as u32
}

/// FMI 3.0 declares each event indicator as a variable (`<EventIndicator valueReference=..>`):
/// indicator `i` (from 0) is served at this value reference, after [`time_reference`].
pub fn indicator_reference(table: &[Variable], i: usize) -> u32 {
    table.len() as u32 + 1 + i as u32
}

fn element(table: &[Variable], a: &Array, name: &str) -> Result<u32, String> {
    table
        .iter()
        .position(|v| v.name == name)
        .map(|vr| vr as u32)
        .ok_or_else(|| format!("array {}: no variable {name} in the table", a.name))
}

#[cfg(test)]
mod tests {
    use super::*;

    static TABLE: &[Variable] = &[
        Variable::real_output("f1").unit("N").describe("force 1"),
        Variable::real_input("u", 0.0).unit("m/s").describe("speed"),
        Variable::real_output("f2").unit("N").describe("force 2"),
        Variable::real_output("m").unit("N.m").describe("moment"),
    ];

    #[test]
    fn an_array_takes_its_first_elements_reference_and_hides_the_others() {
        static A: &[Array] = &[Array {
            name: "force",
            description: "both forces",
            elements: &["f1", "f2"],
        }];
        let g = grouped(TABLE, A).unwrap();
        let shape: Vec<(u32, Vec<u32>)> = g.iter().map(|x| (x.vr, x.elements.clone())).collect();
        assert_eq!(shape, [(0, vec![0, 2]), (1, vec![1]), (3, vec![3])]);
        assert_eq!(g[0].name(TABLE), "force");
        assert_eq!(g[2].name(TABLE), "m");
    }

    #[test]
    fn inconsistent_arrays_are_refused_with_a_reason() {
        static UNITS: &[Array] = &[Array {
            name: "load",
            description: "",
            elements: &["f1", "m"],
        }];
        assert!(grouped(TABLE, UNITS).unwrap_err().contains("differs"));
        static UNKNOWN: &[Array] = &[Array {
            name: "load",
            description: "",
            elements: &["f1", "f9"],
        }];
        assert!(grouped(TABLE, UNKNOWN).unwrap_err().contains("no variable f9"));
        static TWICE: &[Array] = &[
            Array {
                name: "a",
                description: "",
                elements: &["f1", "f2"],
            },
            Array {
                name: "b",
                description: "",
                elements: &["f2", "f1"],
            },
        ];
        assert!(grouped(TABLE, TWICE).unwrap_err().contains("both a and b"));
    }
}
