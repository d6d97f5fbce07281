//! Fuzzes the RTDE codec: any bytes, decoded in either direction, give a package or an error,
//! never a panic; whatever decodes re-encodes to bytes that decode to the same package; data
//! packages decode against any recipe without panicking.
//!
//! The codec is compiled in directly (it depends on nothing of ours but `thiserror`), so that
//! fuzz builds do not instrument the whole project (burn, axum, clarabel).

#![no_main]

#[path = "../../server/link/rtde/codec.rs"]
#[allow(dead_code)]
mod codec;

use codec::{DataType, Direction, Package, Recipe, decode};
use libfuzzer_sys::fuzz_target;

fn payload(package: Package) -> Vec<u8> {
    match package {
        Package::DataPackage { payload, .. } => payload,
        other => panic!("a data package, not {other:?}"),
    }
}

fuzz_target!(|data: &[u8]| {
    for direction in [Direction::ToController, Direction::FromController] {
        if let Ok((package, used)) = decode(data, direction) {
            assert!(used >= codec::HEADER_LEN && used <= data.len());
            if let Ok(bytes) = package.encode() {
                let (again, _) = decode(&bytes, direction).expect("an encoded package decodes");
                assert_eq!(again.encode().ok(), Some(bytes), "{package:?}");
            }
        }
    }
    // The first bytes choose a recipe, the rest is its payload.
    if let Some((&n, rest)) = data.split_first() {
        let n = usize::from(n % 8).min(rest.len());
        let types: Vec<DataType> = rest[..n]
            .iter()
            .map(|b| DataType::ALL[usize::from(*b) % DataType::ALL.len()])
            .collect();
        let recipe = Recipe { id: 1, types };
        if let Ok(values) = recipe.decode(&rest[n..]) {
            // Booleans other than 0 and 1 read as true, so compare after one normalisation.
            let first = payload(recipe.encode(&values).expect("decoded values re-encode"));
            let again = recipe.decode(&first).expect("an encoded payload decodes");
            assert_eq!(payload(recipe.encode(&again).expect("re-encodes")), first);
        }
    }
});
