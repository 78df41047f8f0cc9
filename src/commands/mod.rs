pub mod fmu;
pub mod law;
pub mod paper;
pub mod simulate;
pub mod sweep;
pub mod table;
