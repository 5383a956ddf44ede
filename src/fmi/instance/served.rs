//! The variables as the host's standard serves them. FMI 2.0 sees the table: one value reference,
//! one scalar. FMI 3.0 sees the table's arrays as one variable each (the value reference of the
//! first element, all elements' values in one block), the independent variable `time`, and the
//! event indicators as variables (see [`crate::variables::arrays`]).

use super::*;
use crate::variables::{grouped, indicator_reference, time_reference};

/// What one FMI 3.0 value reference stands for.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Served {
    /// Table variables: one scalar, or an array's elements in order.
    Table(Vec<u32>),
    /// A later element of an array, not a variable of its own: the array's value reference.
    ElementOf(u32),
    Time,
    Indicator(usize),
}

/// The FMI 3.0 meaning of every value reference of a model, indexed by value reference.
pub(super) fn layout(info: &'static crate::model::ModelInfo) -> Result<Vec<Served>, String> {
    let table = info.variables;
    let mut served: Vec<Served> = vec![Served::Time; table.len()];
    for g in grouped(table, info.arrays)? {
        for &e in &g.elements[1..] {
            served[e as usize] = Served::ElementOf(g.vr);
        }
        served[g.vr as usize] = Served::Table(g.elements);
    }
    debug_assert_eq!(served.len() as u32, time_reference(table));
    served.push(Served::Time);
    for i in 0..info.event_indicators.len() {
        debug_assert_eq!(served.len() as u32, indicator_reference(table, i));
        served.push(Served::Indicator(i));
    }
    Ok(served)
}

/// One requested value reference, resolved: where its values come from.
enum Part {
    Table(usize, usize), // a range of the table references gathered for the call
    Time,
    Indicator(usize),
}

impl Instance {
    /// Resolves FMI 3.0 value references into the table references they stand for (arrays
    /// expanded) and what else they ask for; checks the count of values the host passed.
    fn resolve(&self, call: &str, vrs: &[u32], n_values: usize) -> Result<(Vec<u32>, Vec<Part>), Refused> {
        let mut table = Vec::with_capacity(n_values);
        let mut parts = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.served.get(vr as usize) {
                None => {
                    let last = self.served.len() - 1;
                    let text = format!("unknown value reference {vr}: this model has references 0 to {last}");
                    return Err(self.refuse(call, &text));
                }
                Some(Served::ElementOf(array)) => {
                    let (name, first) = (self.table()[vr as usize].name, self.table()[*array as usize].name);
                    let text = format!(
                        "value reference {vr} ({name}) is an element of the array at value reference \
                         {array} (first element {first}), not a variable of its own in FMI 3.0"
                    );
                    return Err(self.refuse(call, &text));
                }
                Some(Served::Table(elements)) => {
                    parts.push(Part::Table(table.len(), table.len() + elements.len()));
                    table.extend_from_slice(elements);
                }
                Some(Served::Time) => parts.push(Part::Time),
                Some(Served::Indicator(i)) => parts.push(Part::Indicator(*i)),
            }
        }
        let count: usize = parts
            .iter()
            .map(|p| match p {
                Part::Table(a, b) => b - a,
                _ => 1,
            })
            .sum();
        if count != n_values {
            let text = format!(
                "nValues = {n_values}: the {} value references hold {count} values (arrays count their elements)",
                vrs.len()
            );
            return Err(self.refuse(call, &text));
        }
        Ok((table, parts))
    }

    /// Values of the host's value references, in its standard's sense.
    pub fn get_served(&mut self, call: &str, ty: VarType, vrs: &[u32], n_values: usize) -> Result<Vec<Value>, Refused> {
        self.unchanged_on_refusal(Result::is_err, |i| i.served_values(call, ty, vrs, n_values))
    }

    fn served_values(&mut self, call: &str, ty: VarType, vrs: &[u32], n_values: usize) -> Result<Vec<Value>, Refused> {
        if self.standard == Standard::Fmi2 {
            return self.get(call, ty, vrs);
        }
        let (table, parts) = self.resolve(call, vrs, n_values)?;
        let extra = parts.iter().any(|p| !matches!(p, Part::Table(..)));
        if extra && ty != VarType::Real {
            return Err(self.refuse(call, "time and the event indicators are Float64 variables"));
        }
        let values = self.get(call, ty, &table)?;
        if !extra {
            return Ok(values);
        }
        let mut indicators = vec![0.0; self.model.info().event_indicators.len()];
        if parts.iter().any(|p| matches!(p, Part::Indicator(_))) {
            match self.get_event_indicators(call, &mut indicators) {
                Status::Ok => {}
                status => return Err(status),
            }
        }
        let mut out = Vec::with_capacity(n_values);
        for p in parts {
            match p {
                Part::Table(a, b) => out.extend_from_slice(&values[a..b]),
                Part::Time => out.push(Value::Real(self.time)),
                Part::Indicator(i) => out.push(Value::Real(indicators[i])),
            }
        }
        Ok(out)
    }

    /// Sets the host's value references, in its standard's sense; time and the event indicators
    /// are the FMU's to compute.
    pub fn set_served(&mut self, call: &str, ty: VarType, vrs: &[u32], values: Vec<Value>) -> Status {
        if self.standard == Standard::Fmi2 {
            return self.set(call, ty, vrs, values);
        }
        let (table, parts) = match self.resolve(call, vrs, values.len()) {
            Ok(r) => r,
            Err(s) => return s,
        };
        if let Some(p) = parts.iter().find(|p| !matches!(p, Part::Table(..))) {
            let what = match p {
                Part::Time => "time is the independent variable (fmi3SetTime sets it in model exchange)",
                _ => "an event indicator is computed by the FMU",
            };
            return self.refuse(call, &format!("{what}: not settable"));
        }
        self.set(call, ty, &table, values)
    }

    /// Table value references of the host's Float64 references, arrays expanded, for directional
    /// derivatives; `n` is the count of seeds or sensitivities the host passed.
    pub fn table_references(&self, call: &str, vrs: &[u32], n: usize) -> Result<Vec<u32>, Refused> {
        if self.standard == Standard::Fmi2 {
            return Ok(vrs.to_vec());
        }
        let (table, parts) = self.resolve(call, vrs, n)?;
        if parts.iter().any(|p| !matches!(p, Part::Table(..))) {
            return Err(self.refuse(call, "time and event indicators have no directional derivatives here"));
        }
        Ok(table)
    }

    /// The FMI 3.0 name of a value reference's type for the typed calls this model has no variable
    /// of (fmi3GetUInt8, fmi3SetBinary, ...): always refused, naming what the reference is.
    pub fn refuse_type(&self, call: &str, vrs: &[u32], ty: &str) -> Refused {
        let Some(&vr) = vrs.first() else {
            return Status::Ok; // nothing asked
        };
        let what = match (self.served.get(vr as usize), self.table().get(vr as usize)) {
            (Some(Served::Time), None) => "time, of type Float64".to_string(),
            (Some(Served::Indicator(i)), _) => format!("event indicator {}, of type Float64", i + 1),
            (Some(_), Some(v)) => format!("{} of type {}", v.name, fmi3_type(v.var_type())),
            _ => "unknown".into(),
        };
        self.refuse(
            call,
            &format!("value reference {vr} is {what}, not {ty}: this model has no {ty} variables"),
        )
    }
}

/// FMI 3.0's name of a table type.
pub fn fmi3_type(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}
