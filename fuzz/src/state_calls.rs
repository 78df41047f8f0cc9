//! The FMU-state calls of a call sequence, once for both FMI versions: get, set, serialise and
//! deserialise, free. Each version's host says how it makes each call ([`StateCalls`]); the
//! sequence of them and what is checked of them is here.

use crate::bytes::Bytes;

/// The most FMU states a sequence holds at once.
const MOST_STATES: usize = 4;

/// The most bytes a serialised state may take: a state of the largest model a harness makes
/// is a few hundred bytes, so more is a size the FMU got wrong.
const MOST_STATE_BYTES: usize = 1 << 20;

/// One FMI version's state functions on one instance, each call's status checked by the host.
pub trait StateCalls {
    /// The version's `fmi2FMUstate` or `fmi3FMUState`.
    type State: Copy;
    /// The states the instance handed out and the sequence holds.
    fn held(&mut self) -> &mut Vec<Self::State>;
    /// NULL, a state the host never got.
    fn none() -> Self::State;
    /// fmiGetFMUState: the state, if OK.
    fn get(&mut self) -> Option<Self::State>;
    /// fmiSetFMUState.
    fn set(&mut self, st: Self::State);
    /// fmiFreeFMUState.
    fn free(&mut self, st: Self::State);
    /// fmiSerializedFMUStateSize, if OK.
    ///
    /// # Safety
    /// `st` is NULL or a state of this instance, not freed.
    unsafe fn size(&self, st: Self::State) -> Option<usize>;
    /// fmiSerializeFMUState into `bytes`: whether OK.
    ///
    /// # Safety
    /// As [`Self::size`].
    unsafe fn write(&self, st: Self::State, bytes: &mut [u8]) -> bool;
    /// fmiDeserializeFMUState: the state, if OK.
    fn read(&mut self, bytes: &[u8]) -> Option<Self::State>;
}

/// Get, set, serialise and deserialise, or free an FMU state, as the next bytes choose.
pub fn states<H: StateCalls>(h: &mut H, b: &mut Bytes) -> Option<()> {
    match b.below(4)? {
        0 if h.held().len() < MOST_STATES => {
            if let Some(st) = h.get() {
                h.held().push(st);
            }
        }
        1 => {
            let st = h.held().get(b.below(4)?).copied().unwrap_or(H::none());
            h.set(st);
        }
        2 if !h.held().is_empty() => {
            let n = h.held().len();
            let st = h.held()[b.below(n)?];
            let bytes = unsafe { serialize(h, st) }?;
            deserialize(h, &bytes);
        }
        _ => {
            if let Some(st) = h.held().pop() {
                h.free(st);
            }
        }
    }
    Some(())
}

/// State `st` serialised; `None` if the FMU refused.
///
/// # Safety
/// `st` is NULL or a state of `h`'s instance, not freed.
pub unsafe fn serialize<H: StateCalls>(h: &H, st: H::State) -> Option<Vec<u8>> {
    let size = unsafe { h.size(st) }?;
    assert!(
        size <= MOST_STATE_BYTES,
        "a serialised state of {size} bytes"
    );
    let mut bytes = vec![0u8; size];
    unsafe { h.write(st, &mut bytes) }.then_some(bytes)
}

/// `bytes` deserialised and set; its own serialisation, if the FMU gives one.
pub fn deserialize<H: StateCalls>(h: &mut H, bytes: &[u8]) -> Option<Vec<u8>> {
    let st = h.read(bytes)?;
    h.set(st);
    let again = unsafe { serialize(h, st) };
    h.free(st);
    again
}
