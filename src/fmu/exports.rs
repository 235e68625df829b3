//! The exported FMI functions of the product's shared library: all of `fmi2Functions.h`
//! (co-simulation) and all of `fmi3Functions.h`, for the models of [`crate::fmu::REGISTRY`], and the
//! destructor that frees the registry's cache and the shared bearing maps when the library is
//! unloaded. cbindgen
//! generates the C header of these prototypes; `tests/c/fmi2_signatures.c` and
//! `tests/c/fmi3_signatures.c` check them against the official `...TYPE` typedefs.

crate::export_fmi2!(crate::fmu::REGISTRY);
// the prepared models, and the tilting-pad coefficient maps shared by the instances
crate::free_at_unload!(crate::fmu::REGISTRY; crate::bearing::map_cache::clear);
crate::export_fmi3!(crate::fmu::REGISTRY);
