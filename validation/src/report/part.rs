//! The partial result of one shard (`critical --shard K/N`, `validate --shard K/N`): what the
//! shard found, with what `sagittal merge` needs to check that N parts are the shards of one
//! run — the shard, the command's arguments (without `--shard`) and the program's version —
//! and to write what one unsharded run writes. Figures are written with serde_json's
//! round-trip formatting and read back with its exact parser, so a merged figure is the bit
//! pattern the shard computed; ±∞ (a largest safe load that is unlimited or none) as text.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The JSON schema identifier of a part.
pub const SCHEMA: &str = "sagittal/part/1";

/// A part: the envelope and the command's own partial result.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Part<T> {
    pub schema: String,
    /// `sagittal`'s version that wrote it.
    pub version: String,
    /// `critical` or `validate`.
    pub command: String,
    pub shard: ShardJson,
    /// The command line after the program's name, `--shard` removed.
    pub arguments: Vec<String>,
    pub elapsed_seconds: f64,
    pub result: T,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardJson {
    pub index: u32,
    pub count: u32,
}

/// Just the envelope, to check parts before reading what they carry.
#[derive(Debug, Clone, Deserialize)]
pub struct Envelope {
    pub schema: String,
    pub version: String,
    pub command: String,
    pub shard: ShardJson,
    pub arguments: Vec<String>,
    pub elapsed_seconds: f64,
}

/// This program's version, as parts record it.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The process's command line after the program's name without `--shard K/N` (or
/// `--shard=K/N`): the arguments every shard of one run shares.
pub fn arguments_without_shard(args: impl IntoIterator<Item = String>) -> Vec<String> {
    let mut out = Vec::new();
    let mut args = args.into_iter().skip(1);
    while let Some(a) = args.next() {
        if a == "--shard" {
            args.next();
        } else if !a.starts_with("--shard=") {
            out.push(a);
        }
    }
    out
}

/// An f64 that may be ±∞: a JSON number when finite, `"inf"` or `"-inf"` otherwise.
pub mod extended {
    use super::*;

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        if *v == f64::INFINITY {
            s.serialize_str("inf")
        } else if *v == f64::NEG_INFINITY {
            s.serialize_str("-inf")
        } else {
            s.serialize_f64(*v)
        }
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Repr {
        Number(f64),
        Text(String),
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        match Repr::deserialize(d)? {
            Repr::Number(v) => Ok(v),
            Repr::Text(t) if t == "inf" => Ok(f64::INFINITY),
            Repr::Text(t) if t == "-inf" => Ok(f64::NEG_INFINITY),
            Repr::Text(t) => Err(serde::de::Error::custom(format!(
                "'{t}' where a number, \"inf\" or \"-inf\" was expected"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_is_removed_in_both_spellings() {
        let args = [
            "sagittal",
            "critical",
            "--shard",
            "1/4",
            "--range",
            "x",
            "--shard=2/4",
        ];
        let a = arguments_without_shard(args.map(String::from));
        assert_eq!(a, ["critical", "--range", "x"]);
    }

    #[test]
    fn extended_numbers_round_trip_bit_for_bit() {
        #[derive(Serialize, Deserialize)]
        struct W(#[serde(with = "extended")] f64);
        for v in [
            0.1 + 0.2,
            1e-300,
            -2.5e17,
            f64::INFINITY,
            f64::NEG_INFINITY,
            4444.123456789,
        ] {
            let text = serde_json::to_string(&W(v)).unwrap();
            let back: W = serde_json::from_str(&text).unwrap();
            assert_eq!(back.0.to_bits(), v.to_bits(), "{text}");
        }
    }
}
