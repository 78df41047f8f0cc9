//! Target `fmu_state`: bytes handed to `fmi2DeSerializeFMUstate` or `fmi3DeserializeFMUState`
//! (the first byte chooses the version and interface, the second the model; the second half of
//! the first byte whether the instance is initialised first). A state that is accepted is set;
//! every value the instance then answers OK with is finite; and its own serialisation
//! deserialises and serialises again to the same bytes.

use gannet_fmu::exports::*;
use gannet_fmu::fmi2::fmi2Status;

use crate::bytes::Bytes;
use crate::fmi2_host::Host2;
use crate::fmi3_host::{Host3, Kind};
use crate::fmu::{Model, model};
use crate::state_calls;

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let (Some(how), Some(m)) = (b.byte(), b.byte()) else {
        return;
    };
    let model = model(m as usize);
    let (init, bytes) = (how & 16 == 16, b.rest());
    match how % 4 {
        v @ (0 | 1) => fmi2(&model, v as i32, init, bytes),
        v => fmi3(&model, v == 3, init, bytes),
    }
}

fn fmi2(model: &Model, kind: i32, init: bool, bytes: &[u8]) {
    let Some(mut h) = Host2::new(model, kind, false) else {
        return;
    };
    if init {
        h.ok("setup", fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0));
        h.ok("enter init", fmi2EnterInitializationMode(h.c));
        h.ok("exit init", fmi2ExitInitializationMode(h.c));
    }
    let Some(once) = state_calls::deserialize(&mut h, bytes) else {
        return;
    };
    every_value_2(&h, model);
    let twice = state_calls::deserialize(&mut h, &once);
    assert_eq!(
        twice.as_deref(),
        Some(&once[..]),
        "a state's serialisation changed"
    );
}

/// Every variable: finite if the instance answers OK.
fn every_value_2(h: &Host2, model: &Model) {
    let vrs: Vec<u32> = (0..model.variables as u32).collect();
    let mut v = vec![0.0; vrs.len()];
    let s = unsafe { fmi2GetReal(h.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
    h.values("fmi2GetReal after a state", s as fmi2Status, &v);
}

fn fmi3(model: &Model, co_simulation: bool, init: bool, bytes: &[u8]) {
    let kind = Kind {
        co_simulation,
        event_mode: false,
        logging: false,
    };
    let Some(mut h) = Host3::new(model, kind) else {
        return;
    };
    if init {
        h.ok(
            "enter init",
            fmi3::fmi3EnterInitializationMode(h.c, 0, 0.0, 0.0, 0, 0.0),
        );
        h.ok("exit init", fmi3::fmi3ExitInitializationMode(h.c));
    }
    let Some(once) = state_calls::deserialize(&mut h, bytes) else {
        return;
    };
    let vrs: Vec<u32> = (0..model.variables as u32).collect();
    let mut v = vec![0.0; vrs.len()];
    let s = unsafe { fmi3::fmi3GetFloat64(h.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) };
    h.values("fmi3GetFloat64 after a state", s, &v);
    let twice = state_calls::deserialize(&mut h, &once);
    assert_eq!(
        twice.as_deref(),
        Some(&once[..]),
        "a state's serialisation changed"
    );
}
