//! Every output of the law and of a projectile at one instant, declared once with how it is
//! computed. A time series' columns, the FMUs' outputs and the documentation read these tables;
//! a value is always taken by its [`Output`], never by its position in a list.

use crate::declare::quantity::Quantity;
use crate::model::law::HydroForces;
use crate::model::projectile::{Energy, Projectile};

/// An output of the law: its quantity and how to read it from the law's forces.
pub struct LawOutput {
    pub quantity: Quantity,
    pub value: fn(&HydroForces) -> f64,
}

/// An output of a projectile at one instant: its quantity and how to read it.
pub struct Output {
    pub quantity: Quantity,
    pub value: fn(&Instant<'_>) -> f64,
}

/// An output given per element (segment or link): its quantity and how to read element `i`.
pub struct Indexed {
    pub quantity: Quantity,
    pub value: fn(&Instant<'_>, usize) -> f64,
}

const fn law_out(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    description: &'static str,
    value: fn(&HydroForces) -> f64,
) -> LawOutput {
    LawOutput {
        quantity: Quantity::output(name, name, symbol, unit, description),
        value,
    }
}

const fn indexed(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    description: &'static str,
    value: fn(&Instant<'_>, usize) -> f64,
) -> Indexed {
    Indexed {
        quantity: Quantity::output(name, name, symbol, unit, description),
        value,
    }
}

const fn out(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    description: &'static str,
    value: fn(&Instant<'_>) -> f64,
) -> Output {
    Output {
        quantity: Quantity::output(name, name, symbol, unit, description),
        value,
    }
}

/// The law's outputs at one depth and velocity (forces up positive, docs/model.md section 1).
pub mod law {
    use super::*;

    pub static ADDED_MASS: LawOutput =
        law_out("added_mass", "m_a", "kg", "added mass m_a(S)", |f| {
            f.added_mass
        });
    pub static DM_DS: LawOutput =
        law_out("dm_dS", "dm/dS", "kg/m", "slope of the added mass", |f| {
            f.dm_ds
        });
    pub static F_UNSTEADY: LawOutput = law_out(
        "F_unsteady",
        "F_u",
        "N",
        "dm/dS v max(v, 0), up positive",
        |f| f.unsteady,
    );
    pub static F_DRAG: LawOutput = law_out(
        "F_drag",
        "F_d",
        "N",
        "0.5 rho C_ds A_b v |v|, up positive",
        |f| f.drag,
    );
    pub static F_BUOYANCY: LawOutput =
        law_out("F_buoyancy", "F_b", "N", "rho g V_s, up positive", |f| {
            f.buoyancy
        });
    pub static F_HYDRO: LawOutput = law_out(
        "F_hydro",
        "F_h",
        "N",
        "F_unsteady + F_drag + F_buoyancy, up positive",
        |f| f.hydro,
    );
    pub static DRAG_COEFFICIENT: LawOutput = law_out(
        "Cd",
        "C_d",
        "1",
        "total drag coefficient 2 dm/dS / (rho A_b) + C_ds, 0 out of the water",
        |f| f.drag_coefficient,
    );
    pub static WETTED_AREA: LawOutput = law_out(
        "wetted_area",
        "A_b",
        "m2",
        "projected wetted area A_b(S)",
        |f| f.wetted_area,
    );
    pub static SUBMERGED_VOLUME: LawOutput = law_out(
        "submerged_volume",
        "V_s",
        "m3",
        "submerged volume V_s(S)",
        |f| f.submerged_volume,
    );

    /// The added mass's inertia `m_a d2S/dt2`, up positive: what a host that applies the
    /// whole water force explicitly adds to `F_hydro`.
    pub static F_ADDED_INERTIA: Quantity = Quantity::output(
        "F_added_inertia",
        "F_added_inertia",
        "m_a a",
        "N",
        "added_mass * acceleration, up positive",
    );
    /// `F_hydro + m_a d2S/dt2`.
    pub static F_TOTAL: Quantity = Quantity::output(
        "F_total",
        "F_total",
        "F_h + m_a a",
        "N",
        "F_hydro + F_added_inertia: the whole water force as an explicit force (unstable once added_mass exceeds the body's mass)",
    );

    /// Every output of the law, in the order of a time series.
    pub static ALL: [&LawOutput; 9] = [
        &F_UNSTEADY,
        &F_DRAG,
        &F_BUOYANCY,
        &F_HYDRO,
        &ADDED_MASS,
        &DM_DS,
        &DRAG_COEFFICIENT,
        &WETTED_AREA,
        &SUBMERGED_VOLUME,
    ];
}

/// A projectile at one instant: the state, its derivative and what follows from them, computed
/// once for all the outputs read from it.
pub struct Instant<'a> {
    pub projectile: &'a Projectile,
    /// Impact speed (m/s), for the coefficients and `t*`.
    pub u0: f64,
    /// Time since impact (s).
    pub t: f64,
    pub y: &'a [f64],
    pub dy: &'a [f64],
    pub forces: HydroForces,
    pub energy: Energy,
    /// `q = 0.5 rho A U0^2` (N).
    pub force_scale: f64,
}

impl<'a> Instant<'a> {
    pub fn new(projectile: &'a Projectile, u0: f64, t: f64, y: &'a [f64], dy: &'a [f64]) -> Self {
        Instant {
            projectile,
            u0,
            t,
            y,
            dy,
            forces: projectile.hydro(y),
            energy: projectile.energy(y),
            force_scale: projectile.force_scale(u0),
        }
    }

    fn e0(&self) -> f64 {
        self.projectile.initial_energy(self.u0)
    }
}

/// The projectile's outputs at one instant (docs/model.md sections 4 and 5).
pub mod projectile {
    use super::*;

    pub static TIME: Output = out("t", "t", "s", "time since impact", |o| o.t);
    pub static T_STAR: Output = out("t_star", "t*", "1", "non-dimensional time t U0 / h", |o| {
        o.t * o.u0 / o.projectile.law().cone_height()
    });
    pub static DEPTH: Output = out("S", "S", "m", "nose depth x[N]", |o| {
        o.projectile.depth(o.y)
    });
    pub static C_BODY: Output = out("C_body", "C_body", "1", "m_1 f_1 / (0.5 rho A U0^2)", |o| {
        o.projectile.body_force(o.dy) / o.force_scale
    });
    pub static C_NOSE: Output = out(
        "C_nose",
        "C_nose",
        "1",
        "(m_N f_N - L_(N-1)) / (0.5 rho A U0^2)",
        |o| o.projectile.nose_force(o.y, o.dy) / o.force_scale,
    );
    pub static E_KINETIC: Output = out("E_kinetic", "E_k", "J", "sum 0.5 m_i v_i^2", |o| {
        o.energy.kinetic
    });
    pub static E_KINETIC_BODY: Output = out(
        "E_kinetic_body",
        "E_k,1",
        "J",
        "0.5 m_1 v_1^2, the rear body's kinetic energy",
        |o| o.energy.kinetic_body,
    );
    pub static E_KINETIC_NECK: Output = out(
        "E_kinetic_neck",
        "E_k,neck",
        "J",
        "sum 0.5 m_i v_i^2 over the neck segments i = 2 .. N-1 (0 for N <= 2)",
        |o| o.energy.kinetic_neck,
    );
    pub static E_KINETIC_HEAD: Output = out(
        "E_kinetic_head",
        "E_k,N",
        "J",
        "0.5 m_N v_N^2, the head's (nose's) kinetic energy (0 for N = 1, whose one segment is the body)",
        |o| o.energy.kinetic_head,
    );
    pub static E_SPRING: Output = out("E_spring", "E_s", "J", "sum 0.5 k_j e_j^2", |o| {
        o.energy.spring
    });
    pub static E_WATER: Output = out("E_water", "E_w", "J", "0.5 m_a v_N^2", |o| o.energy.water);
    pub static W_DRAG: Output = out("W_drag", "W_d", "J", "work against the steady drag", |o| {
        o.energy.work_drag
    });
    pub static W_BUOYANCY: Output = out("W_buoyancy", "W_b", "J", "work against buoyancy", |o| {
        o.energy.work_buoyancy
    });
    pub static W_DAMPERS: Output = out(
        "W_dampers",
        "W_c",
        "J",
        "energy dissipated in the dampers",
        |o| o.energy.dissipated_dampers,
    );
    pub static D_UNSTEADY: Output = out(
        "D_unsteady",
        "D_u",
        "J",
        "energy dissipated by the unsteady term, int 0.5 dm/dS v^2 |v| dt",
        |o| o.energy.dissipated_unsteady,
    );
    pub static W_GRAVITY: Output = out(
        "W_gravity",
        "W_g",
        "J",
        "work of gravity sum m_i g x_i",
        |o| o.energy.work_gravity,
    );
    pub static LEDGER_RESIDUAL: Output = out(
        "E_ledger_residual",
        "R",
        "J",
        "kinetic + spring + water + work and dissipation - E0 - W_gravity (0 for an exact solution)",
        |o| o.energy.ledger_residual(o.e0()),
    );

    /// Segment `i`'s displacement since impact.
    pub static POSITION: Indexed = indexed(
        "x",
        "x_i",
        "m",
        "displacement of a segment since impact, down positive",
        |o, i| o.y[i],
    );
    pub static VELOCITY: Indexed = indexed(
        "v",
        "v_i",
        "m/s",
        "velocity of a segment, down positive",
        |o, i| o.y[o.projectile.segments() + i],
    );
    pub static ACCELERATION: Indexed = indexed(
        "a",
        "a_i",
        "m/s2",
        "acceleration of a segment, down positive",
        |o, i| o.dy[o.projectile.segments() + i],
    );
    pub static SPECIFIC_FORCE: Indexed = indexed(
        "f",
        "f_i",
        "m/s2",
        "specific force g - a of a segment, what an accelerometer reads",
        |o, i| o.projectile.specific_force(o.dy, i),
    );
    pub static LINK_FORCE: Indexed = indexed(
        "L",
        "L_j",
        "N",
        "force k_j e_j + c_j de_j/dt of a link, tension positive",
        |o, j| o.projectile.link_force(o.y, j),
    );

    /// Link `j`'s compression, the shortening of its spring.
    pub static COMPRESSION: Indexed = indexed(
        "compression",
        "-e_j",
        "m",
        "shortening x_j - x_(j+1) of a link, positive when shortened (max_compression is its largest value)",
        |o, j| o.projectile.compression(o.y, j),
    );

    /// The scalar outputs of a time series before the law's, in order.
    pub static HEAD: [&Output; 5] = [&TIME, &T_STAR, &DEPTH, &C_BODY, &C_NOSE];
    /// The outputs given per segment (N each), in order.
    pub static PER_SEGMENT: [&Indexed; 4] = [&POSITION, &VELOCITY, &ACCELERATION, &SPECIFIC_FORCE];
    /// The outputs given per link (N - 1 each), in order.
    pub static PER_LINK: [&Indexed; 2] = [&LINK_FORCE, &COMPRESSION];
    /// The energy terms after the law's outputs, in order.
    pub static ENERGY: [&Output; 12] = [
        &E_KINETIC,
        &E_KINETIC_BODY,
        &E_KINETIC_NECK,
        &E_KINETIC_HEAD,
        &E_SPRING,
        &E_WATER,
        &W_DRAG,
        &W_BUOYANCY,
        &W_DAMPERS,
        &D_UNSTEADY,
        &W_GRAVITY,
        &LEDGER_RESIDUAL,
    ];
}

/// One column of a time series of a projectile of N segments.
pub enum Column {
    Scalar(&'static Output),
    Law(&'static LawOutput),
    Element(&'static Indexed, usize),
}

impl Column {
    /// The column's quantity.
    pub fn quantity(&self) -> &'static Quantity {
        match self {
            Column::Scalar(o) => &o.quantity,
            Column::Law(o) => &o.quantity,
            Column::Element(o, _) => &o.quantity,
        }
    }

    /// Its header: the name (with the element, from 1) and the unit, `F_drag [N]`.
    pub fn header(&self) -> String {
        let q = self.quantity();
        let name = match self {
            Column::Element(_, i) => q.indexed_name(*i),
            _ => q.name.to_string(),
        };
        format!("{name} [{}]", q.unit)
    }

    /// Its name without the unit, `x[1]`.
    pub fn name(&self) -> String {
        match self {
            Column::Element(o, i) => o.quantity.indexed_name(*i),
            _ => self.quantity().name.to_string(),
        }
    }

    pub fn value(&self, o: &Instant) -> f64 {
        match self {
            Column::Scalar(c) => (c.value)(o),
            Column::Law(c) => (c.value)(&o.forces),
            Column::Element(c, i) => (c.value)(o, *i),
        }
    }
}

/// Every column of a projectile's time series: time, depth and coefficients, then per segment
/// its position, velocity, acceleration and specific force, per link its force and compression,
/// the law's outputs and the energy terms.
pub fn columns(segments: usize) -> Vec<Column> {
    use projectile::{ENERGY, HEAD, PER_LINK, PER_SEGMENT};
    let mut c: Vec<Column> = HEAD.iter().map(|o| Column::Scalar(o)).collect();
    for o in PER_SEGMENT {
        c.extend((0..segments).map(|i| Column::Element(o, i)));
    }
    for o in PER_LINK {
        c.extend((0..segments.saturating_sub(1)).map(|j| Column::Element(o, j)));
    }
    c.extend(law::ALL.iter().map(|o| Column::Law(o)));
    c.extend(ENERGY.iter().map(|o| Column::Scalar(o)));
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::law::{Water, WaterEntryLaw};
    use crate::model::nose::Nose;
    use crate::paper::presets::{self, Spring};

    #[test]
    fn a_neck_series_has_each_links_compression_and_the_kinetic_energy_by_part() {
        let law = WaterEntryLaw::paper(Nose::paper(60.0), Water::default()).unwrap();
        let chain = presets::neck(60.0, Spring::Firm, 10.0, 4, 0.03).unwrap();
        let p = Projectile::new(chain, law).unwrap();
        let n = p.segments();
        // Positions: the nose pushed 1 mm up its chain, each segment moving at its own speed.
        let mut y = p.state_at(0.01, 3.0);
        y[n - 1] -= 1e-3;
        y[n..2 * n].copy_from_slice(&[3.0, 2.9, 2.8, 2.5]);
        let mut dy = vec![0.0; y.len()];
        p.derivatives(&y, &mut dy);
        let at = Instant::new(&p, 3.0, 0.0, &y, &dy);
        let cols = columns(n);
        let value = |name: &str| {
            let c = cols.iter().find(|c| c.name() == name).expect(name);
            c.value(&at)
        };
        assert_eq!(value("compression[1]"), 0.0);
        assert!((value("compression[3]") - 1e-3).abs() < 1e-15);
        assert!(cols.iter().any(|c| c.header() == "compression[3] [m]"));
        assert!(!cols.iter().any(|c| c.name() == "compression[4]"));
        let parts = value("E_kinetic_body") + value("E_kinetic_neck") + value("E_kinetic_head");
        assert!((parts - value("E_kinetic")).abs() < 1e-15 * value("E_kinetic"));
        let m = &p.chain().masses;
        assert!((value("E_kinetic_head") - 0.5 * m[3] * 2.5 * 2.5).abs() < 1e-15);
    }
}
