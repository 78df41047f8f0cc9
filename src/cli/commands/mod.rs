pub mod fit;
pub mod fmu;
pub mod law;
pub mod optimize;
pub mod paper;
pub mod simulate;
pub mod sweep;
pub mod table;
