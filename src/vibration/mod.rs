//! Human–seat vibration models (thesis Chapters 2–4). No FMI knowledge here.

pub mod analytical;
pub mod contact;
pub mod linear;
pub mod multibody;
pub mod occupant;
pub mod planar;
pub mod seat;
pub mod simulation;
pub mod verlet;
