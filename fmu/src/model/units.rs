//! The physical units the models' variables use, for the modelDescription's UnitDefinitions.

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

/// Every unit the models use: name, exponents of kg, m, s and rad, and the factor to SI.
pub const UNITS: &[UnitDef] = &[
    unit("m", [0, 1, 0, 0], 1.0),
    unit("m/s", [0, 1, -1, 0], 1.0),
    unit("m/s2", [0, 1, -2, 0], 1.0),
    unit("m2", [0, 2, 0, 0], 1.0),
    unit("m3", [0, 3, 0, 0], 1.0),
    unit("kg", [1, 0, 0, 0], 1.0),
    unit("kg/m", [1, -1, 0, 0], 1.0),
    unit("kg/m3", [1, -3, 0, 0], 1.0),
    unit("N", [1, 1, -2, 0], 1.0),
    unit("N/m", [1, 0, -2, 0], 1.0),
    unit("N.s/m", [1, 0, -1, 0], 1.0),
    unit("J", [1, 2, -2, 0], 1.0),
    unit("W", [1, 2, -3, 0], 1.0),
    unit("s", [0, 0, 1, 0], 1.0),
    unit("deg", [0, 0, 0, 1], std::f64::consts::PI / 180.0),
    unit("1", [0, 0, 0, 0], 1.0),
];

const fn unit(name: &'static str, [kg, m, s, rad]: [i32; 4], factor: f64) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        rad,
        factor,
    }
}
