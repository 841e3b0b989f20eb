//! Case input: the TOML file ([`spec`]), a MoorDyn input deck ([`deck`]) or an OpenFAST model
//! ([`openfast`]), `--set` overrides
//! ([`overrides`]), and the checks that turn it into a resolved [`Case`] (SI parameters, stable
//! mooring step, motion, the floating system) with messages that name the file, the key and the
//! fix.
//!
//! - [`load`]: reading a case (TOML, deck or `.fst`) and `vfmoor convert`; [`model`]: the resolved
//!   case;
//! - [`validate`]: the tables of a case, each by its own function, and the mooring step;
//! - [`network`]: `[[points]]` and `[[lines]]` into the mooring system;
//! - [`sea`]: the sea of `[waves]`; [`platform`]: the floating system of a coupled case;
//! - [`motion`]: prescribed motion, sinusoids or a table;
//! - [`ensemble`]: `[ensemble]` and `[fatigue]`, and the inputs a realization draws;
//! - [`output`]: `[output]`, the line shapes and the MoorDyn-style columns a run writes;
//! - [`describe`]: what `vfmoor check` prints; [`plausibility`]: the warnings on a valid case
//!   that is unlikely to be meant, from its static equilibrium.

pub mod checks;
pub mod deck;
pub mod describe;
pub mod ensemble;
pub mod load;
pub mod members;
pub mod model;
pub mod motion;
pub mod motion_table;
pub mod network;
pub mod openfast;
pub mod output;
pub mod overrides;
pub mod platform;
pub mod plausibility;
pub mod potential;
pub mod rao;
pub mod rao_csv;
pub mod sea;
pub mod spec;
pub mod validate;

pub use describe::describe;
pub use ensemble::{validate_ensemble_record, Input, VARY_KEYS};
pub use load::{convert, convert_to};
pub use model::{Case, Coupled, MooringStep};
pub use motion_table::read_motion_table;
pub use validate::choose_mooring_step;
