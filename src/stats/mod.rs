//! Extreme-value and fatigue statistics of tension records:
//! ASTM E1049 rainflow counting, Miner damage on a T-N curve, and Gumbel fits of maxima.

pub mod fatigue;
pub mod gumbel;
pub mod rainflow;
