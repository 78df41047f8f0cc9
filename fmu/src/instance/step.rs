//! Co-simulation, the same in both versions: one communication step, checked before and
//! evaluated after, and FMI 3.0's step mode.

use super::events::only_for;
use super::handles::{Checked, Fail, fail};
use super::instance::Instance;
use super::state::{Interface, ModelState};
use super::status::Status;

/// Checks a step from `t` by `h` before taking it: a co-simulation instance, a positive finite
/// step from the time the FMU is at, and outputs that can be handed out.
pub fn check_step(inst: &mut Instance, function: &str, t: f64, h: f64) -> Checked<()> {
    only_for(inst, Interface::CoSimulation, function)?;
    // One step is one run of the model over h: bounded as a run's duration is, so that a
    // call's work is bounded too.
    let longest = &gannet_core::parameters::DURATION;
    if !(h.is_finite() && longest.range.contains(h)) {
        return fail(format!(
            "communicationStepSize = {h} is out of range: allowed {} s (a step is a run of the model, bounded as {} is)",
            longest.range.interval(),
            longest.key
        ));
    }
    if !t.is_finite() || (t - inst.time).abs() > 1e-9 * inst.time.abs().max(1.0) {
        let now = inst.time;
        return fail(format!(
            "currentCommunicationPoint = {t} but the FMU is at t = {now}"
        ));
    }
    past_stop(inst, t, h)?;
    inst.refresh().map_err(Fail::Why)
}

/// A step may not end past the stop time the host defined (fmi2SetupExperiment's and
/// fmi3EnterInitializationMode's `stopTime`): the standard lets the FMU refuse it, and a run
/// bounded by its stop time keeps its work bounded. The slack, 1e-9 of the stop time (of 1 s
/// below it), is wider than the rounding of a host that steps by a fixed interval towards the
/// stop time (fmpy lands within `math.isclose`'s 1e-9 relative of it), so no such host is refused.
fn past_stop(inst: &Instance, t: f64, h: f64) -> Checked<()> {
    match inst.stop_time {
        Some(stop) if t + h > stop + 1e-9 * stop.abs().max(1.0) => fail(format!(
            "the step from t = {t} by {h} ends past stopTime = {stop}: a step may end at the stop time the experiment defined, not after it"
        )),
        _ => Ok(()),
    }
}

/// Takes the step checked by [`check_step`]: the model advances its states, the outputs are
/// evaluated at `t + h`; a failure leaves the instance in StepFailed.
pub fn advance(inst: &mut Instance, function: &str, t: f64, h: f64) -> Checked<Status> {
    let Instance { model, values, .. } = inst;
    if let Err(e) = model.do_step(values, t, h) {
        inst.state = ModelState::StepFailed;
        return Err(Fail::Logged(
            inst.error(&format!("{function} from t = {t} by {h}: {e}")),
        ));
    }
    inst.time = t + h;
    inst.dirty = true;
    if let Err(e) = inst.refresh() {
        inst.state = ModelState::StepFailed;
        return fail(e);
    }
    Ok(Status::Ok)
}

/// fmiDoStep: [`check_step`], then [`advance`].
pub fn do_step(inst: &mut Instance, function: &str, t: f64, h: f64) -> Checked<Status> {
    check_step(inst, function, t, h)?;
    advance(inst, function, t, h)
}

/// fmi3EnterStepMode.
pub fn enter_step_mode(inst: &mut Instance, function: &str) -> Checked<Status> {
    only_for(inst, Interface::CoSimulation, function)?;
    inst.state = ModelState::StepComplete;
    Ok(Status::Ok)
}
