//! What an FMU state keeps of an instance, and its serialization: written once, for FMI 2.0's
//! FMUstate and FMI 3.0's FMUState alike.

use super::instance::Instance;
use super::state::ModelState;
use crate::model::Model;

/// What a snapshot (fmi2GetFMUstate) keeps.
pub struct Snapshot {
    /// The state machine's state.
    pub state: ModelState,
    /// The time.
    pub time: f64,
    /// The value vector.
    pub values: Vec<f64>,
    /// The model, with its internal state.
    pub model: Box<dyn Model>,
    /// Whether the outputs need evaluating when restored.
    pub dirty: bool,
}

impl Instance {
    /// The instance's state, for fmiGetFMUstate.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            state: self.state,
            time: self.time,
            values: self.values.clone(),
            model: self.model.box_clone(),
            // A snapshot with stale outputs evaluates everything again when restored.
            dirty: self.dirty || self.outputs_stale,
        }
    }

    /// Back to a snapshot, for fmiSetFMUstate.
    pub fn restore(&mut self, s: &Snapshot) {
        self.state = s.state;
        self.time = s.time;
        self.values.clone_from(&s.values);
        self.model = s.model.box_clone();
        self.dirty = s.dirty;
        self.outputs_stale = false;
        // Values restored as computed are checked again: a state saved with no number to hand
        // out must not come back as one whose NaN or inf the getters answer with OK.
        self.not_finite = if s.dirty || self.state == ModelState::Instantiated {
            None
        } else {
            self.find_not_finite(false)
        };
    }

    /// The snapshot as bytes (JSON; every f64 of the value vector as its bit pattern).
    pub fn serialize(s: &Snapshot, identifier: &str) -> Vec<u8> {
        let v = serde_json::json!({
            "format": "gannet-fmu-state-1",
            "model": identifier,
            "state": s.state,
            "time": s.time.to_bits(),
            "values": s.values.iter().map(|x| x.to_bits()).collect::<Vec<u64>>(),
            "dirty": s.dirty,
            "internal": s.model.save(),
        });
        serde_json::to_vec(&v).unwrap_or_default()
    }

    /// A snapshot of this model read back from [`Instance::serialize`]'s bytes.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, String> {
        let v: serde_json::Value =
            serde_json::from_slice(bytes).map_err(|e| format!("not a gannet FMU state: {e}"))?;
        let id = self.model.info().identifier;
        if v["format"] != "gannet-fmu-state-1" || v["model"] != id {
            return Err(format!("the serialized state is not a state of {id}"));
        }
        let values: Vec<u64> =
            serde_json::from_value(v["values"].clone()).map_err(|e| e.to_string())?;
        if values.len() != self.values.len() {
            return Err(format!(
                "the serialized state has {} values, this model {}",
                values.len(),
                self.values.len()
            ));
        }
        let mut model = self.pristine.box_clone();
        model.restore(&v["internal"])?;
        Ok(Snapshot {
            state: serde_json::from_value(v["state"].clone()).map_err(|e| e.to_string())?,
            time: f64::from_bits(v["time"].as_u64().ok_or("time missing")?),
            values: values.into_iter().map(f64::from_bits).collect(),
            model,
            dirty: v["dirty"].as_bool().unwrap_or(true),
        })
    }
}
