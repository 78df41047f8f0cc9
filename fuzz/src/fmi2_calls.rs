//! Target `fmi2_calls`: a sequence of FMI 2.0 calls, in any order and with hostile arguments,
//! through the exported C functions of either model, model exchange or co-simulation. The
//! first bytes choose the model, the interface and logging; then each byte picks a call whose
//! arguments the next bytes give ([`Bytes`]). Every call must answer a valid status, log one
//! line a message, and never answer OK with a value that is not finite.

use gannet_fmu::exports::*;
use gannet_fmu::fmi2::*;

use crate::bytes::Bytes;
use crate::fmi2_host::Host2;
use crate::fmu::{Model, model};
use crate::state_calls::states;

/// The most calls of one sequence, and the most values of one call's arrays.
pub const MOST_CALLS: usize = 256;
pub const MOST_VALUES: usize = 8;

/// A call: its arguments read from the bytes (`None`: the bytes ended).
type Call = fn(&mut Host2, &Model, &mut Bytes) -> Option<()>;

const CALLS: [Call; 22] = [
    setup,
    |h, _, _| Some(_ = h.ok("enter init", fmi2EnterInitializationMode(h.c))),
    |h, _, _| Some(_ = h.ok("exit init", fmi2ExitInitializationMode(h.c))),
    set_reals,
    get_reals,
    do_step,
    |h, _, b| Some(_ = h.ok("set time", fmi2SetTime(h.c, b.real()?))),
    set_states,
    |h, m, b| array(h, m, b, fmi2GetDerivatives, "derivatives"),
    |h, m, b| array(h, m, b, fmi2GetEventIndicators, "event indicators"),
    |h, m, b| array(h, m, b, fmi2GetContinuousStates, "states"),
    |h, m, b| array(h, m, b, fmi2GetNominalsOfContinuousStates, "nominals"),
    completed_step,
    |h, _, _| Some(_ = h.ok("event mode", fmi2EnterEventMode(h.c))),
    new_discrete_states,
    |h, _, _| Some(_ = h.ok("continuous", fmi2EnterContinuousTimeMode(h.c))),
    |h, _, b| states(h, b),
    directional,
    |h, _, _| Some(_ = h.ok("terminate", fmi2Terminate(h.c))),
    |h, _, _| Some(_ = h.ok("reset", fmi2Reset(h.c))),
    booleans,
    status,
];

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let (Some(m), Some(kind), Some(logging)) = (b.byte(), b.below(2), b.flag()) else {
        return;
    };
    let model = model(m as usize);
    let Some(mut host) = Host2::new(&model, kind as i32, logging) else {
        return;
    };
    for _ in 0..MOST_CALLS {
        let Some(call) = b.below(CALLS.len()) else {
            break;
        };
        if CALLS[call](&mut host, &model, &mut b).is_none() {
            break;
        }
    }
}

/// A value reference: mostly one of the model's, sometimes just past them or far off.
pub fn vr(m: &Model, b: &mut Bytes) -> Option<u32> {
    Some(match b.byte()? {
        255 => u32::MAX,
        254 => m.variables as u32,
        v => (v as usize % m.variables) as u32,
    })
}

/// A few value references.
pub fn vrs(m: &Model, b: &mut Bytes) -> Option<Vec<u32>> {
    let n = b.below(MOST_VALUES + 1)?;
    (0..n).map(|_| vr(m, b)).collect()
}

/// An array's length: mostly the model's own `n`, sometimes one off or none.
pub fn len(n: usize, b: &mut Bytes) -> Option<usize> {
    Some(match b.below(8)? {
        0 => 0,
        1 => n + 1,
        2 => n.saturating_sub(1),
        _ => n,
    })
}

fn setup(h: &mut Host2, _: &Model, b: &mut Bytes) -> Option<()> {
    let (tol_on, tol, start, stop_on, stop) =
        (b.flag()?, b.real()?, b.real()?, b.flag()?, b.real()?);
    let s = fmi2SetupExperiment(h.c, tol_on.into(), tol, start, stop_on.into(), stop);
    Some(_ = h.ok("setup", s))
}

fn set_reals(h: &mut Host2, m: &Model, b: &mut Bytes) -> Option<()> {
    let vrs = vrs(m, b)?;
    let values = b.reals(vrs.len())?;
    let s = unsafe { fmi2SetReal(h.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
    Some(_ = h.ok("set reals", s))
}

fn get_reals(h: &mut Host2, m: &Model, b: &mut Bytes) -> Option<()> {
    // Every variable, or a few.
    let vrs: Vec<u32> = if b.flag()? {
        (0..m.variables as u32).collect()
    } else {
        vrs(m, b)?
    };
    let mut values = vec![0.0; vrs.len()];
    let s = unsafe { fmi2GetReal(h.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
    h.values("fmi2GetReal", s, &values)
}

fn do_step(h: &mut Host2, _: &Model, b: &mut Bytes) -> Option<()> {
    let (t, step) = (b.real()?, b.real()?);
    let s = fmi2DoStep(h.c, t, step, b.flag()?.into());
    Some(_ = h.ok("fmi2DoStep", s))
}

fn set_states(h: &mut Host2, m: &Model, b: &mut Bytes) -> Option<()> {
    let n = len(m.states, b)?;
    let x = b.reals(n)?;
    let s = unsafe { fmi2SetContinuousStates(h.c, x.as_ptr(), n) };
    Some(_ = h.ok("set states", s))
}

/// An ME getter of an array of the states' or indicators' length.
fn array(
    h: &mut Host2,
    m: &Model,
    b: &mut Bytes,
    get: unsafe extern "C" fn(fmi2Component, *mut f64, usize) -> fmi2Status,
    what: &str,
) -> Option<()> {
    let own = if what == "event indicators" {
        m.indicators
    } else {
        m.states
    };
    let n = len(own, b)?;
    let mut v = vec![0.0; n];
    let s = unsafe { get(h.c, v.as_mut_ptr(), n) };
    h.values(what, s, &v)
}

fn completed_step(h: &mut Host2, _: &Model, b: &mut Bytes) -> Option<()> {
    let (mut event, mut stop) = (0, 0);
    let s = unsafe { fmi2CompletedIntegratorStep(h.c, b.flag()?.into(), &mut event, &mut stop) };
    Some(_ = h.ok("completed step", s))
}

fn new_discrete_states(h: &mut Host2, _: &Model, _: &mut Bytes) -> Option<()> {
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let s = unsafe { fmi2NewDiscreteStates(h.c, &mut info) };
    if h.ok("new discrete states", s) && info.nextEventTimeDefined != 0 {
        crate::check::finite("the next event time", &[info.nextEventTime]);
    }
    Some(())
}

fn directional(h: &mut Host2, m: &Model, b: &mut Bytes) -> Option<()> {
    let (unknown, known) = (vrs(m, b)?, vrs(m, b)?);
    let seed = b.reals(known.len())?;
    let mut out = vec![0.0; unknown.len()];
    let s = unsafe {
        fmi2GetDirectionalDerivative(
            h.c,
            unknown.as_ptr(),
            unknown.len(),
            known.as_ptr(),
            known.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    h.values("fmi2GetDirectionalDerivative", s, &out)
}

fn booleans(h: &mut Host2, m: &Model, b: &mut Bytes) -> Option<()> {
    let vrs = vrs(m, b)?;
    let mut v: Vec<fmi2Boolean> = (0..vrs.len()).map(|i| i as fmi2Boolean & 1).collect();
    let s = if b.flag()? {
        unsafe { fmi2SetBoolean(h.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    } else {
        unsafe { fmi2GetBoolean(h.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }
    };
    Some(_ = h.ok("booleans", s))
}

fn status(h: &mut Host2, _: &Model, b: &mut Bytes) -> Option<()> {
    let kind = b.below(4)? as std::ffi::c_int;
    let mut t = 0.0;
    let s = unsafe { fmi2GetRealStatus(h.c, kind, &mut t) };
    h.values("fmi2GetRealStatus", s, &[t])
}
