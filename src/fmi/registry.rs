//! The models a binary provides, with their descriptions, GUIDs and prototype instances
//! built once per process and freed when the library is unloaded.
//!
//! Building a model description (and hashing its XML into the GUID) takes about a
//! millisecond; doing it in every `fmi2Instantiate` made instantiation slow, and building it
//! once into a never-freed static would leak it every time a master unloads the library
//! (fmpy unloads on every free). A [`Registry`] keeps the prepared models in a
//! `Mutex<Option<…>>` that [`free_at_unload!`](crate::free_at_unload) empties from the
//! library's ELF destructor (`.fini_array`, run by `dlclose` and at exit); instances hold
//! their own `Arc`, so clearing the cache never invalidates a live instance.

use super::description::{BaseType, ModelDescription};
use super::model::{FmuModel, InstantiateArgs, ModelError, ModelFactory};
use std::sync::{Arc, Mutex};

/// One model, prepared for instantiation.
pub struct Prepared {
    pub desc: ModelDescription,
    /// FMI 2.0 GUID (hash of the FMI 2.0 model description).
    pub guid: String,
    /// FMI 3.0 instantiation token (hash of the FMI 3.0 model description).
    pub token: String,
    /// FMI 2.0 value reference → variable index, per value-reference space
    /// ([`BaseType::fmi2_space`]).
    fmi2_index: [Vec<Option<usize>>; 4],
    /// Every instance starts as a copy of this one.
    prototype: Mutex<Box<dyn FmuModel>>,
}

impl Prepared {
    /// Describe and build the prototype of `factory`.
    pub fn new(factory: &dyn ModelFactory) -> Result<Prepared, ModelError> {
        let desc = factory.description();
        let prototype = factory.prototype(&desc)?;
        let guid = super::xml::guid(&desc);
        let token = super::fmi3::xml::instantiation_token(&desc);
        let mut fmi2_index: [Vec<Option<usize>>; 4] = Default::default();
        for (i, v) in desc.variables.iter().enumerate().filter(|(_, v)| v.in_fmi2()) {
            let t = &mut fmi2_index[v.base_type().fmi2_space()];
            let vr = v.value_reference as usize;
            if t.len() <= vr {
                t.resize(vr + 1, None);
            }
            t[vr] = Some(i);
        }
        Ok(Prepared {
            desc,
            guid,
            token,
            fmi2_index,
            prototype: Mutex::new(prototype),
        })
    }

    /// Index of the FMI 2.0 variable `vr` accessed with the functions of `ty`.
    #[must_use]
    pub fn fmi2_variable(&self, ty: BaseType, vr: u32) -> Option<usize> {
        self.fmi2_index[ty.fmi2_space()].get(vr as usize).copied().flatten()
    }

    /// A new instance in the start state, with its own context.
    pub fn new_instance(&self, args: &InstantiateArgs) -> Box<dyn FmuModel> {
        let mut m = self
            .prototype
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clone_box();
        m.set_context(args);
        m
    }
}

/// The models of one binary and their per-process cache.
pub struct Registry {
    factories: &'static [&'static dyn ModelFactory],
    cache: Mutex<Option<Vec<Arc<Prepared>>>>,
}

impl Registry {
    #[must_use]
    pub const fn new(factories: &'static [&'static dyn ModelFactory]) -> Self {
        Registry {
            factories,
            cache: Mutex::new(None),
        }
    }

    #[must_use]
    pub fn factories(&self) -> &'static [&'static dyn ModelFactory] {
        self.factories
    }

    /// All prepared models (built on first use).
    pub fn prepared(&self) -> Result<Vec<Arc<Prepared>>, ModelError> {
        let mut cache = self.cache.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(p) = cache.as_ref() {
            return Ok(p.clone());
        }
        let built = self
            .factories
            .iter()
            .map(|f| Prepared::new(*f).map(Arc::new))
            .collect::<Result<Vec<_>, _>>()?;
        *cache = Some(built.clone());
        Ok(built)
    }

    /// The model whose FMI 2.0 GUID is `guid`.
    pub fn by_guid(&self, guid: &str) -> Result<Option<Arc<Prepared>>, ModelError> {
        Ok(self.prepared()?.into_iter().find(|p| p.guid == guid))
    }

    /// The model whose FMI 3.0 instantiation token is `token`.
    pub fn by_token(&self, token: &str) -> Result<Option<Arc<Prepared>>, ModelError> {
        Ok(self.prepared()?.into_iter().find(|p| p.token == token))
    }

    /// Drop the cache (instances keep their own references). Never blocks: if another
    /// thread holds the lock (only possible while it is instantiating during process
    /// exit), the cache is left to the process teardown.
    pub fn clear(&self) {
        let taken = match self.cache.try_lock() {
            Ok(mut c) => c.take(),
            Err(std::sync::TryLockError::Poisoned(p)) => p.into_inner().take(),
            Err(std::sync::TryLockError::WouldBlock) => None,
        };
        drop(taken);
    }
}

/// Register an ELF destructor (`.fini_array`) that empties `$registry`'s cache when the
/// shared library is unloaded (`dlclose`) or the process exits, so that loading and
/// unloading the FMU binary repeatedly does not accumulate memory in the host.
///
/// `free_at_unload!(REGISTRY; f, g)` also calls the functions `f`, `g` (other process-wide
/// caches of the models, e.g. their precomputed data).
///
/// On targets without `.fini_array` (Windows, macOS) the cache is simply kept until the
/// process ends.
#[macro_export]
macro_rules! free_at_unload {
    ($registry:path $(; $($also:path),+)?) => {
        #[cfg(any(target_os = "linux", target_os = "android", target_os = "freebsd"))]
        #[used]
        #[link_section = ".fini_array"]
        static FREE_AT_UNLOAD: extern "C" fn() = {
            extern "C" fn free_at_unload() {
                // No panic may leave an `extern "C"` function; clearing cannot panic, but
                // a destructor that did would only leave the memory to the teardown.
                let _ = ::std::panic::catch_unwind(|| {
                    $registry.clear();
                    $($($also();)+)?
                });
            }
            free_at_unload
        };
    };
}
