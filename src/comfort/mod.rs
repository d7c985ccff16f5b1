//! Comfort metrics for vertical seat vibration and seat pressure maps
//! (Verver 2004, "Numerical tools for comfort analyses of automotive seating",
//! §6.2.3 and §6.3.2).
//!
//! * [`weighting`]: ISO 2631-1 / BS 6841 frequency weightings as analog
//!   responses W(f), and [`filter`]: their time-domain IIR realisation;
//! * [`metrics`]: a_w,rms, VDV, crest factor, running r.m.s. and MTVV, and the
//!   ratios that call for the additional ISO 2631-1 methods;
//! * [`class`]: the discomfort classes of thesis Table 6.1;
//! * [`psd`] and [`seat`]: Welch auto and cross spectra, SEAT% (spectral and time-domain);
//! * [`spd`]: SPD% of a seat pressure map;
//! * [`monitor`]: a streaming [`ComfortMonitor`] for live FMU outputs.
//!
//! Units are SI: accelerations in m/s², frequencies in Hz, times in s. Every
//! stateful struct is `Clone + Debug + PartialEq` and saves its state as plain
//! `f64` values (`save_state`/`load_state`); a restored struct continues
//! bit-identically.

pub mod class;
pub mod filter;
pub mod live;
pub mod metrics;
pub mod monitor;
pub mod psd;
pub mod seat;
pub mod spd;
mod state;
#[cfg(test)]
pub(crate) mod test_signals;
pub mod weighting;

pub use class::{ComfortClass, ComfortClasses};
pub use filter::WeightingFilter;
pub use metrics::{
    crest_factor, maximum_transient_vibration_value, running_rms, vibration_dose_value,
    weighted_rms, EvaluationRatios, RunningRms, WeightedStatistics,
};
pub use monitor::ComfortMonitor;
pub use psd::{welch_cross_psd, welch_psd, CrossSpectralDensity, Overlap, PowerSpectralDensity};
pub use seat::{seat_percent_spectral, seat_percent_time_domain, SEAT_WEIGHTING};
pub use spd::seat_pressure_distribution_percent;
pub use weighting::{Weighting, WeightingParameters};
