//! Data for effectc's integration tests lives beside this crate: `acceptance/` (classic shaders
//! that must compile), `bad/` (inputs that must fail with a given diagnostic) and the snapshot
//! driver in `suite/`. The library itself is empty.
