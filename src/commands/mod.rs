pub mod fmu;
pub mod paper;
pub mod simulate;
pub mod sweep;
pub mod table;
