//! The paper (Boom, Truscott, Fish & Habtour): its prototypes as measured ([`prototypes`]), the
//! chains made from them ([`presets`]), and its reported numbers with the study that reproduces
//! them ([`numbers`]: Table 3 and the claims of sections 5.3 and 6, docs/model.md section 8).
//! The paper's fits of the law are part of the force model ([`crate::model::fits`]).

pub mod numbers;
pub mod presets;
pub mod prototypes;

pub use numbers::{
    Claims, PaperValue, TABLE3, TABLE3_CHECKED, TABLE3_SPEED, TABLE3_TRANSITION, Table3Result,
    Table3Row, claims, paper_value, prototype, run_prototype, table3,
};
