//! The floating platform: rigid-body kinematics and mass properties, and its Morison members
//! (docs/theory.md sections 2 and 4).

pub mod frequency;
pub mod linear;
pub mod mass;
pub mod members;
pub mod model;
pub mod nrel5mw;
pub mod potential;
pub mod rigid_body;
pub mod strips;
