//! Target `fmi3_calls`: a sequence of FMI 3.0 calls, in any order and with hostile arguments,
//! through the exported C functions of either model, model exchange or co-simulation (with or
//! without event mode). Decoded as [`fmi2_calls`](crate::fmi2_calls) is: the first bytes make
//! the instance, then each byte picks a call. Every call must answer a valid status, log one
//! line a message, and never answer OK with a value that is not finite.

use gannet_fmu::exports::fmi3::*;
use gannet_fmu::fmi3::*;

use crate::bytes::Bytes;
use crate::fmi2_calls::{MOST_CALLS, len, vrs};
use crate::fmi3_host::{Host3, Kind};
use crate::fmu::{Model, model};
use crate::state_calls::states;

type Call = fn(&mut Host3, &Model, &mut Bytes) -> Option<()>;

const CALLS: [Call; 22] = [
    enter_init,
    |h, _, _| Some(_ = h.ok("exit init", fmi3ExitInitializationMode(h.c))),
    set_floats,
    get_floats,
    do_step,
    |h, _, b| Some(_ = h.ok("set time", fmi3SetTime(h.c, b.real()?))),
    set_states,
    |h, m, b| array(h, m, b, fmi3GetContinuousStateDerivatives, "derivatives"),
    |h, m, b| array(h, m, b, fmi3GetEventIndicators, "event indicators"),
    |h, m, b| array(h, m, b, fmi3GetContinuousStates, "states"),
    |h, m, b| array(h, m, b, fmi3GetNominalsOfContinuousStates, "nominals"),
    completed_step,
    |h, _, _| Some(_ = h.ok("event mode", fmi3EnterEventMode(h.c))),
    update_discrete_states,
    |h, _, _| Some(_ = h.ok("continuous", fmi3EnterContinuousTimeMode(h.c))),
    |h, _, _| Some(_ = h.ok("step mode", fmi3EnterStepMode(h.c))),
    |h, _, b| states(h, b),
    |h, m, b| derivative(h, m, b, false),
    |h, m, b| derivative(h, m, b, true),
    |h, _, _| Some(_ = h.ok("terminate", fmi3Terminate(h.c))),
    |h, _, _| Some(_ = h.ok("reset", fmi3Reset(h.c))),
    booleans,
];

pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let (Some(m), Some(flags)) = (b.byte(), b.byte()) else {
        return;
    };
    let kind = Kind {
        co_simulation: flags & 1 == 1,
        event_mode: flags & 2 == 2,
        logging: flags & 4 == 4,
    };
    let model = model(m as usize);
    let Some(mut host) = Host3::new(&model, kind) else {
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

fn enter_init(h: &mut Host3, _: &Model, b: &mut Bytes) -> Option<()> {
    let (tol_on, tol, start, stop_on, stop) =
        (b.flag()?, b.real()?, b.real()?, b.flag()?, b.real()?);
    let s = fmi3EnterInitializationMode(h.c, tol_on.into(), tol, start, stop_on.into(), stop);
    Some(_ = h.ok("enter init", s))
}

fn set_floats(h: &mut Host3, m: &Model, b: &mut Bytes) -> Option<()> {
    let vrs = vrs(m, b)?;
    let n = len(vrs.len(), b)?;
    let values = b.reals(n.max(vrs.len()))?;
    let s = unsafe { fmi3SetFloat64(h.c, vrs.as_ptr(), vrs.len(), values.as_ptr(), n) };
    Some(_ = h.ok("set floats", s))
}

fn get_floats(h: &mut Host3, m: &Model, b: &mut Bytes) -> Option<()> {
    let vrs: Vec<u32> = if b.flag()? {
        (0..m.variables as u32).collect()
    } else {
        vrs(m, b)?
    };
    let n = len(vrs.len(), b)?;
    let mut values = vec![0.0; n.max(vrs.len())];
    let s = unsafe { fmi3GetFloat64(h.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), n) };
    h.values("fmi3GetFloat64", s, &values[..n.min(vrs.len())])
}

fn do_step(h: &mut Host3, _: &Model, b: &mut Bytes) -> Option<()> {
    let (t, step, prior) = (b.real()?, b.real()?, b.flag()?);
    let (mut event, mut stop, mut early, mut last) = (false, false, false, 0.0);
    let s = unsafe {
        fmi3DoStep(
            h.c,
            t,
            step,
            prior.into(),
            &mut event,
            &mut stop,
            &mut early,
            &mut last,
        )
    };
    h.values("fmi3DoStep", s, &[last])
}

fn set_states(h: &mut Host3, m: &Model, b: &mut Bytes) -> Option<()> {
    let n = len(m.states, b)?;
    let x = b.reals(n)?;
    let s = unsafe { fmi3SetContinuousStates(h.c, x.as_ptr(), n) };
    Some(_ = h.ok("set states", s))
}

/// An ME getter of an array of the states' or indicators' length.
fn array(
    h: &mut Host3,
    m: &Model,
    b: &mut Bytes,
    get: unsafe extern "C" fn(fmi3Instance, *mut f64, usize) -> fmi3Status,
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

fn completed_step(h: &mut Host3, _: &Model, b: &mut Bytes) -> Option<()> {
    let (mut event, mut stop) = (false, false);
    let s = unsafe { fmi3CompletedIntegratorStep(h.c, b.flag()?.into(), &mut event, &mut stop) };
    Some(_ = h.ok("completed step", s))
}

fn update_discrete_states(h: &mut Host3, _: &Model, _: &mut Bytes) -> Option<()> {
    let (mut a, mut b, mut c, mut d, mut defined, mut next) =
        (false, false, false, false, false, 0.0);
    let s = unsafe {
        fmi3UpdateDiscreteStates(h.c, &mut a, &mut b, &mut c, &mut d, &mut defined, &mut next)
    };
    if h.ok("update discrete states", s) && defined {
        crate::check::finite("the next event time", &[next]);
    }
    Some(())
}

/// A directional (tangent) or adjoint derivative.
fn derivative(h: &mut Host3, m: &Model, b: &mut Bytes, adjoint: bool) -> Option<()> {
    let (unknown, known) = (vrs(m, b)?, vrs(m, b)?);
    let (n_seed, n_out) = if adjoint {
        (unknown.len(), known.len())
    } else {
        (known.len(), unknown.len())
    };
    let seed = b.reals(n_seed)?;
    let mut out = vec![0.0; n_out];
    let f = if adjoint {
        fmi3GetAdjointDerivative
    } else {
        fmi3GetDirectionalDerivative
    };
    let (u, k) = (
        (unknown.as_ptr(), unknown.len()),
        (known.as_ptr(), known.len()),
    );
    let s = unsafe {
        f(
            h.c,
            u.0,
            u.1,
            k.0,
            k.1,
            seed.as_ptr(),
            n_seed,
            out.as_mut_ptr(),
            n_out,
        )
    };
    h.values("a derivative", s, &out)
}

fn booleans(h: &mut Host3, m: &Model, b: &mut Bytes) -> Option<()> {
    let vrs = vrs(m, b)?;
    let s = if b.flag()? {
        let v: Vec<u8> = (0..vrs.len()).map(|i| i as u8 & 1).collect();
        unsafe { fmi3SetBoolean(h.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    } else {
        let mut v = vec![false; vrs.len()];
        unsafe { fmi3GetBoolean(h.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) }
    };
    Some(_ = h.ok("booleans", s))
}
