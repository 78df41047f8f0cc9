//! A model's variables, declared once: the FMI layer checks `fmi2Set*` against them and the
//! modelDescription.xml is generated from them.

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Continuous,
}

/// FMI 2.0 initial.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// The variable's type: the FMI layer stores every value as f64, a Boolean as 0 or 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Boolean,
}

/// One scalar variable. Its value reference is its index in the model's list.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Option<f64>,
    pub unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Strict bounds: the value must lie strictly inside (min, max).
    pub exclusive: bool,
    pub description: String,
    /// For a derivative: the value reference of its state.
    pub derivative_of: Option<usize>,
}

impl Variable {
    fn new(
        name: impl Into<String>,
        kind: Kind,
        causality: Causality,
        variability: Variability,
    ) -> Self {
        Variable {
            name: name.into(),
            kind,
            causality,
            variability,
            initial: None,
            start: None,
            unit: None,
            min: None,
            max: None,
            exclusive: false,
            description: String::new(),
            derivative_of: None,
        }
    }

    /// A fixed parameter with a start value.
    pub fn parameter(name: impl Into<String>, start: f64) -> Self {
        Variable {
            start: Some(start),
            ..Self::new(name, Kind::Real, Causality::Parameter, Variability::Fixed)
        }
    }

    /// A fixed Boolean parameter.
    pub fn boolean_parameter(name: impl Into<String>, start: bool) -> Self {
        Variable {
            start: Some(if start { 1.0 } else { 0.0 }),
            ..Self::new(
                name,
                Kind::Boolean,
                Causality::Parameter,
                Variability::Fixed,
            )
        }
    }

    /// A continuous input with a start value.
    pub fn input(name: impl Into<String>, start: f64) -> Self {
        Variable {
            start: Some(start),
            ..Self::new(name, Kind::Real, Causality::Input, Variability::Continuous)
        }
    }

    /// A continuous output, calculated.
    pub fn output(name: impl Into<String>) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            ..Self::new(name, Kind::Real, Causality::Output, Variability::Continuous)
        }
    }

    /// A continuous state, calculated at initialisation.
    pub fn state(name: impl Into<String>) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            ..Self::new(name, Kind::Real, Causality::Local, Variability::Continuous)
        }
    }

    /// The derivative of the state with value reference `of`.
    pub fn derivative(name: impl Into<String>, of: usize) -> Self {
        Variable {
            initial: Some(Initial::Calculated),
            derivative_of: Some(of),
            ..Self::new(name, Kind::Real, Causality::Local, Variability::Continuous)
        }
    }

    pub fn unit(mut self, u: &'static str) -> Self {
        self.unit = Some(u);
        self
    }

    pub fn describe(mut self, d: impl Into<String>) -> Self {
        self.description = d.into();
        self
    }

    /// Allowed range `[min, max]` (either may be open).
    pub fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }

    /// Allowed range strictly inside `(min, max)`.
    pub fn open_range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self.exclusive = true;
        self
    }

    /// Why `v` is not allowed, if it is not.
    pub fn check(&self, v: f64) -> Result<(), String> {
        if self.kind == Kind::Boolean {
            return Ok(());
        }
        let range = || {
            let (lo, hi) = (
                self.min.map_or("-inf".into(), |m| m.to_string()),
                self.max.map_or("inf".into(), |m| m.to_string()),
            );
            if self.exclusive {
                format!("({lo}, {hi})")
            } else {
                format!("[{lo}, {hi}]")
            }
        };
        let unit = self.unit.map_or(String::new(), |u| format!(" {u}"));
        let bad = !v.is_finite()
            || self
                .min
                .is_some_and(|m| if self.exclusive { v <= m } else { v < m })
            || self
                .max
                .is_some_and(|m| if self.exclusive { v >= m } else { v > m });
        if bad {
            Err(format!(
                "{} = {v} is out of range: allowed {}{unit}, finite",
                self.name,
                range()
            ))
        } else {
            Ok(())
        }
    }
}

/// A physical unit for the UnitDefinitions: name and SI base exponents (kg, m, s, rad).
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    /// Factor to SI (deg is pi/180 rad).
    pub factor: f64,
}

/// Every unit the models use.
pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "m2",
        kg: 0,
        m: 2,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "m3",
        kg: 0,
        m: 3,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "kg/m",
        kg: 1,
        m: -1,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "kg/m3",
        kg: 1,
        m: -3,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "N.s/m",
        kg: 1,
        m: 0,
        s: -1,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "J",
        kg: 1,
        m: 2,
        s: -2,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "W",
        kg: 1,
        m: 2,
        s: -3,
        rad: 0,
        factor: 1.0,
    },
    UnitDef {
        name: "deg",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
        factor: std::f64::consts::PI / 180.0,
    },
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        factor: 1.0,
    },
];
