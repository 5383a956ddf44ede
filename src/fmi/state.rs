//! The serialized FMU state: a versioned, checksummed byte format.
//!
//! Layout (little endian): magic `MFMUSTAT`, format version u32, GUID (u32 length + UTF-8), FMI
//! state u16 (its [`State`] bit), dirty u8, time f64, start time f64, the variable values (u32 count, then per value a
//! type tag u8 and its payload: f64, i32, u8, or u32 length + UTF-8), the model's internal state
//! (u32 count + f64s), and an FNV-1a 64 checksum of everything before it. Decoding checks every
//! length, tag, type and the checksum, and that the state belongs to this model's interface (GUID),
//! before it returns anything.
//!
//! This module knows only the [`Snapshot`] struct, not the instance it was taken from.

use super::machine::State;
use crate::hash::{fnv1a64, FNV_BASIS};
use crate::variables::{check_value, Value, Values, VarType, Variable};

const MAGIC: &[u8; 8] = b"MFMUSTAT";
/// 2: the FMI state is a u16 (model exchange's modes joined co-simulation's states).
const VERSION: u32 = 2;
/// Upper bound on any count in a state, so corrupt lengths cannot ask for huge allocations.
const MAX_COUNT: usize = 1 << 24;

/// Everything an FMU state holds, as plain data.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    /// The GUID of the model interface that saved it.
    pub guid: String,
    pub state: State,
    /// Inputs or parameters had changed since the outputs were computed.
    pub dirty: bool,
    pub time: f64,
    pub start_time: f64,
    pub values: Values,
    /// The model's internal state ([`crate::model::Model::save_state`]).
    pub internal: Vec<f64>,
}

pub fn encode(snap: &Snapshot) -> Vec<u8> {
    let mut out = Vec::with_capacity(64 + 16 * snap.values.len() + 8 * snap.internal.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    put_str(&mut out, &snap.guid);
    out.extend_from_slice(&(snap.state as u16).to_le_bytes());
    out.push(snap.dirty as u8);
    out.extend_from_slice(&snap.time.to_le_bytes());
    out.extend_from_slice(&snap.start_time.to_le_bytes());
    out.extend_from_slice(&(snap.values.len() as u32).to_le_bytes());
    for v in snap.values.as_slice() {
        match v {
            Value::Real(x) => {
                out.push(0);
                out.extend_from_slice(&x.to_le_bytes());
            }
            Value::Integer(i) => {
                out.push(1);
                out.extend_from_slice(&i.to_le_bytes());
            }
            Value::Boolean(b) => {
                out.push(2);
                out.push(*b as u8);
            }
            Value::String(s) => {
                out.push(3);
                put_str(&mut out, s);
            }
        }
    }
    out.extend_from_slice(&(snap.internal.len() as u32).to_le_bytes());
    for x in &snap.internal {
        out.extend_from_slice(&x.to_le_bytes());
    }
    let sum = fnv1a64(FNV_BASIS, &out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

/// Reads a state, checking it against the expected GUID and variable table.
pub fn decode(bytes: &[u8], guid: &str, table: &[Variable]) -> Result<Snapshot, String> {
    if bytes.len() < MAGIC.len() + 12 || &bytes[..8] != MAGIC {
        return Err(format!(
            "{} bytes that do not start with an FMU state header",
            bytes.len()
        ));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    if fnv1a64(FNV_BASIS, body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
        return Err("checksum mismatch: the bytes are corrupt or truncated".into());
    }
    let mut r = Reader { bytes: body, at: 8 };
    let version = r.u32()?;
    if version != VERSION {
        return Err(format!("format version {version}; this FMU reads version {VERSION}"));
    }
    let saved_guid = r.string()?;
    if saved_guid != guid {
        return Err(format!("saved by a model with GUID {saved_guid}, this one is {guid}"));
    }
    let state = State::from_bits(r.u16()?).ok_or("unknown FMI state code")?;
    if state == State::Fatal {
        // fmi2GetFMUstate is refused in Fatal: no genuine state holds it, and restoring it would
        // leave an instance that no call, not even fmi2FreeInstance, may touch.
        return Err("the FMI state Fatal, which no FMU state can hold".into());
    }
    let dirty = r.u8()? != 0;
    let time = r.f64()?;
    let start_time = r.f64()?;
    if !(time.is_finite() && start_time.is_finite()) {
        return Err(format!(
            "time {time} s, start time {start_time} s: expected finite numbers"
        ));
    }
    let n = r.count()?;
    if n != table.len() {
        return Err(format!("{n} variables; this model has {}", table.len()));
    }
    let mut values = Values::from_table(table);
    for (vr, var) in table.iter().enumerate() {
        let value = match r.u8()? {
            0 => Value::Real(r.f64()?),
            1 => Value::Integer(i32::from_le_bytes(r.take(4)?.try_into().expect("4 bytes"))),
            2 => Value::Boolean(r.u8()? != 0),
            3 => Value::String(r.string()?),
            t => return Err(format!("unknown value tag {t} at variable {}", var.name)),
        };
        let ty = match value {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        };
        if ty != var.var_type() {
            return Err(format!(
                "variable {} saved as {}, declared {}",
                var.name,
                ty.name(),
                var.var_type().name()
            ));
        }
        // Inputs and parameters must satisfy their declared range; outputs are whatever the model
        // made, which is finite (no non-finite value is ever kept after a step or an evaluation).
        if var.has_start() {
            check_value(var, &value)?;
        } else if let Value::Real(x) = value {
            if !x.is_finite() {
                return Err(format!("{} = {x}: expected a finite number", var.name));
            }
        }
        *values.get_mut(vr as u32).expect("same length") = value;
    }
    let m = r.count()?;
    let mut internal = Vec::with_capacity(m);
    for _ in 0..m {
        internal.push(r.f64()?);
    }
    if r.at != body.len() {
        return Err(format!("{} trailing bytes", body.len() - r.at));
    }
    Ok(Snapshot {
        guid: saved_guid,
        state,
        dirty,
        time,
        start_time,
        values,
        internal,
    })
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| format!("truncated at byte {}", self.at))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u16(&mut self) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.take(2)?.try_into().expect("2 bytes")))
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn count(&mut self) -> Result<usize, String> {
        let n = self.u32()? as usize;
        if n > MAX_COUNT {
            return Err(format!("implausible count {n}"));
        }
        Ok(n)
    }
    fn string(&mut self) -> Result<String, String> {
        let n = self.count()?;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| "a string that is not UTF-8".to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    static TABLE: &[Variable] = &[
        Variable::real_input("u", 0.0).range(-10.0, 10.0),
        Variable::real_output("y"),
        Variable::integer_parameter("n", 3),
        Variable::boolean_parameter("flag", false),
        Variable::string_parameter("file", "a.csv"),
    ];
    const GUID: &str = "{11111111-2222-3333-4444-555555555555}";

    fn snapshot() -> Snapshot {
        let mut values = Values::from_table(TABLE);
        *values.get_mut(0).unwrap() = Value::Real(-2.5);
        *values.get_mut(1).unwrap() = Value::Real(f64::MIN_POSITIVE);
        *values.get_mut(2).unwrap() = Value::Integer(-7);
        *values.get_mut(3).unwrap() = Value::Boolean(true);
        *values.get_mut(4).unwrap() = Value::String("b \u{e9}.csv".into());
        Snapshot {
            guid: GUID.into(),
            state: State::StepComplete,
            dirty: true,
            time: 12.5,
            start_time: -1.0,
            values,
            internal: vec![1.0, -0.0, 1e-300, 42.0],
        }
    }

    /// Replaces the checksum so that a deliberate change reaches the check behind it.
    fn reseal(bytes: &mut Vec<u8>) {
        bytes.truncate(bytes.len() - 8);
        let sum = fnv1a64(FNV_BASIS, bytes);
        bytes.extend_from_slice(&sum.to_le_bytes());
    }

    #[test]
    fn round_trip_is_exact() {
        let snap = snapshot();
        let bytes = encode(&snap);
        assert_eq!(decode(&bytes, GUID, TABLE).unwrap(), snap);
        assert_eq!(&bytes[..8], MAGIC);
    }

    /// Found by the deserialize fuzz target: a state with a NaN output (cplane's v) was restored
    /// and then handed out with fmi2OK. No genuine state holds a non-finite Real, a non-finite
    /// time or the Fatal state.
    #[test]
    fn non_finite_values_times_and_the_fatal_state_are_refused() {
        let mut snap = snapshot();
        *snap.values.get_mut(1).unwrap() = Value::Real(f64::NAN);
        let e = decode(&encode(&snap), GUID, TABLE).unwrap_err();
        assert!(e.contains("y = NaN"), "{e}");
        let mut snap = snapshot();
        snap.time = f64::INFINITY;
        assert!(decode(&encode(&snap), GUID, TABLE).unwrap_err().contains("finite"));
        let mut snap = snapshot();
        snap.start_time = f64::NAN;
        assert!(decode(&encode(&snap), GUID, TABLE).unwrap_err().contains("finite"));
        let mut snap = snapshot();
        snap.state = State::Fatal;
        assert!(decode(&encode(&snap), GUID, TABLE).unwrap_err().contains("Fatal"));
    }

    #[test]
    fn truncated_bytes_are_refused() {
        let bytes = encode(&snapshot());
        for n in [0, 7, 8, 19, bytes.len() / 2, bytes.len() - 1] {
            assert!(decode(&bytes[..n], GUID, TABLE).is_err(), "{n} bytes");
        }
        // Cut inside the body with a valid checksum: caught by the length checks.
        let mut cut = bytes[..bytes.len() - 8 - 5].to_vec();
        cut.extend_from_slice(&[0; 8]);
        reseal(&mut cut);
        let e = decode(&cut, GUID, TABLE).unwrap_err();
        assert!(e.contains("truncated"), "{e}");
    }

    #[test]
    fn a_corrupt_checksum_or_body_is_refused() {
        let bytes = encode(&snapshot());
        let mut bad = bytes.clone();
        *bad.last_mut().unwrap() ^= 1;
        assert!(decode(&bad, GUID, TABLE).unwrap_err().contains("checksum"));
        let mut bad = bytes.clone();
        bad[30] ^= 0x40;
        assert!(decode(&bad, GUID, TABLE).unwrap_err().contains("checksum"));
    }

    #[test]
    fn a_foreign_guid_is_refused() {
        let bytes = encode(&snapshot());
        let e = decode(&bytes, "{other}", TABLE).unwrap_err();
        assert!(e.contains(GUID) && e.contains("{other}"), "{e}");
    }

    #[test]
    fn another_format_version_is_refused() {
        let mut bytes = encode(&snapshot());
        bytes[8..12].copy_from_slice(&(VERSION + 1).to_le_bytes());
        reseal(&mut bytes);
        let e = decode(&bytes, GUID, TABLE).unwrap_err();
        assert!(e.contains(&format!("format version {}", VERSION + 1)), "{e}");
    }

    #[test]
    fn values_that_break_the_table_are_refused() {
        // An input outside its declared range.
        let mut snap = snapshot();
        *snap.values.get_mut(0).unwrap() = Value::Real(11.0);
        assert!(decode(&encode(&snap), GUID, TABLE).unwrap_err().contains("u"));
        // A table of another length, or a value of another type.
        assert!(decode(&encode(&snapshot()), GUID, &TABLE[..4]).is_err());
        let mut swapped = TABLE.to_vec();
        swapped.swap(2, 3);
        let e = decode(&encode(&snapshot()), GUID, &swapped).unwrap_err();
        assert!(e.contains("saved as"), "{e}");
        // An unknown FMI state code.
        let mut bytes = encode(&snapshot());
        let at = 12 + 4 + GUID.len();
        bytes[at] = 3;
        reseal(&mut bytes);
        assert!(decode(&bytes, GUID, TABLE).unwrap_err().contains("state code"));
    }
}
