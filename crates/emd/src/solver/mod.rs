//! The machinery behind the biharmonic engines, apart from the engines themselves
//! (which live in `envelope/`): sparse kernels, the multigrid, the renumbering of
//! unknowns and the Green's-function cache. Private to the crate: none of it is a
//! way to use the library, and all of it may change without changing an envelope.

pub(crate) mod green;
pub(crate) mod multilevel;
pub(crate) mod renumber;
pub(crate) mod sparse;
