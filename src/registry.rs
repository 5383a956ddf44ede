//! Every FMU this library holds, found by GUID (at fmi2Instantiate) or by modelIdentifier (in the
//! build step). One binary serves all models; each archive carries a copy under its own name.

use crate::hash::{fnv1a64, FNV_BASIS};
use crate::model::{Constructor, ModelInfo};
use crate::models;
use crate::variables::Start;

/// One FMU: its static description and how to make an instance.
pub struct Entry {
    pub info: &'static ModelInfo,
    pub construct: Constructor,
}

/// All models, in the order the build step writes them.
pub static MODELS: &[Entry] = &[
    Entry {
        info: &models::ocean::INFO,
        construct: models::ocean::construct,
    },
    Entry {
        info: &models::yacht_pid::INFO,
        construct: models::yacht_pid::construct,
    },
    Entry {
        info: &models::cplane::INFO,
        construct: models::cplane::construct,
    },
    Entry {
        info: &models::catamaran::INFO,
        construct: models::catamaran::construct,
    },
    Entry {
        info: &models::flying_yacht::INFO,
        construct: models::flying_yacht::construct,
    },
    Entry {
        info: &models::cplane_depth::INFO,
        construct: models::cplane_depth::construct,
    },
];

pub fn by_identifier(identifier: &str) -> Option<&'static Entry> {
    MODELS.iter().find(|e| e.info.identifier == identifier)
}

pub fn by_guid(guid: &str) -> Option<&'static Entry> {
    guids().iter().position(|g| g == guid).map(|i| &MODELS[i])
}

/// The GUID of each entry of [`MODELS`], in order: computed once per process (a pure function of
/// the static tables), as instantiation looks the GUID up on every call.
pub fn guids() -> &'static [String] {
    static GUIDS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    GUIDS.get_or_init(|| MODELS.iter().map(|e| guid_of(e.info)).collect())
}

/// The GUID of a model's interface: a hash of everything the modelDescription declares about its
/// variables (names, types, value references, causality, variability, units, ranges, start values)
/// and of its identifier and version, so any change to the interface gives a new GUID.
pub fn guid_of(info: &ModelInfo) -> String {
    let mut text = format!("{}|{}|", info.identifier, info.version);
    for (vr, v) in info.variables.iter().enumerate() {
        let start = match v.start {
            Start::Real(s) => format!("R{:?}", s.map(f64::to_bits)),
            Start::Integer(s) => format!("I{s:?}"),
            Start::Boolean(s) => format!("B{s:?}"),
            Start::String(s) => format!("S{s:?}"),
        };
        text += &format!(
            "{vr}:{}:{:?}:{:?}:{start}:{:?}:{:?}:{}:{};",
            v.name,
            v.causality,
            v.variability,
            v.min.map(f64::to_bits),
            v.max.map(f64::to_bits),
            v.unit,
            v.display_unit
        );
        if let Some(state) = v.derivative_of {
            text += &format!("der{state};");
        }
    }
    text += &format!("events{};", info.event_indicators.len());
    uuid_text(&text)
}

/// The FMI 3.0 `instantiationToken` of a model: its GUID's text with the arrays FMI 3.0 adds (names
/// and elements), so an FMI 2.0 GUID (or FMU state) is never taken for an FMI 3.0 one.
pub fn token_of(info: &ModelInfo) -> String {
    let mut text = format!("fmi3|{}|", guid_of(info));
    for a in info.arrays {
        text += &format!("{}={};", a.name, a.elements.join(","));
    }
    uuid_text(&text)
}

pub fn by_token(token: &str) -> Option<&'static Entry> {
    static TOKENS: std::sync::OnceLock<Vec<String>> = std::sync::OnceLock::new();
    let tokens = TOKENS.get_or_init(|| MODELS.iter().map(|e| token_of(e.info)).collect());
    tokens.iter().position(|t| t == token).map(|i| &MODELS[i])
}

/// `text` hashed into the 8-4-4-4-12 form of a GUID.
fn uuid_text(text: &str) -> String {
    let a = fnv1a64(FNV_BASIS, text.as_bytes());
    let b = fnv1a64(a ^ 0x9e37_79b9_7f4a_7c15, text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::validate_table;

    #[test]
    fn every_model_has_a_valid_table_and_a_distinct_guid() {
        let mut guids = Vec::new();
        for e in MODELS {
            validate_table(e.info.variables).unwrap_or_else(|m| panic!("{}: {m}", e.info.identifier));
            crate::variables::grouped(e.info.variables, e.info.arrays)
                .unwrap_or_else(|m| panic!("{}: {m}", e.info.identifier));
            let t = token_of(e.info);
            assert!(by_token(&t).is_some_and(|f| std::ptr::eq(f, e)) && by_guid(&t).is_none());
            let g = guid_of(e.info);
            assert_eq!(g.len(), 38, "{g}");
            assert!(by_guid(&g).is_some());
            guids.push(g);
        }
        guids.sort();
        guids.dedup();
        assert_eq!(guids.len(), MODELS.len());
    }
}
