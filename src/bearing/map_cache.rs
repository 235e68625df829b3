//! Coefficient maps computed once per bearing geometry per process, and read from files
//! where they were precomputed (the FMU's `resources/bearing-maps/` for the shipped
//! presets).
//!
//! A map ([`CoefficientMap`]) is a function of its [`MapKey`] alone — the bearing geometry, the
//! lubricant, the pad solver's mesh and cavitation model, the (ε, α) grid, the speed ω_ref and
//! the reduction ratio — so every instance of every machine with that key shares one:
//! [`shared_map`] looks it up in a process-wide cache (thread-safe: two threads asking for the
//! same key compute it once, the second waits), else reads `<dir>/<key>.hgmap` when a folder of
//! precomputed maps is given, else runs the pad solver on all cores
//! ([`CoefficientMap::generate_parallel`]) with progress messages. The cache is emptied by
//! [`clear`] (the FMU library calls it from its unload destructor, so that loading and
//! unloading the library does not accumulate maps in the host).
//!
//! # File format (`.hgmap`)
//! Little-endian ([`crate::bytes`]): the magic `HGMAP\0\0\0`, the format version, the key's
//! bytes, the map (grid, per-point local K, C, static force and pad forces), and a CRC-32 of
//! everything before it. A file is read only when it is a regular file no larger than
//! [`limits::BEARING_MAP_FILE_MAX_BYTES`], its CRC holds, its key equals the requested key
//! byte for byte and its sizes are those of the key; any other file is ignored with the
//! reason and the map computed.

use super::map::CoefficientMap;
use super::BearingError;
use crate::bytes::{BytesError, Reader, Writer};
use crate::limits;
use nalgebra::Matrix2;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Instant;

const MAGIC: &[u8; 8] = b"HGMAP\0\0\0";
/// 1: local K, C, static force and pad-force magnitudes on the (ε, α) grid.
const VERSION: u64 = 1;

/// What the cache needs of a bearing (implemented by [`super::spec::BearingParams`]; a
/// trait so that the cache does not depend on the parameter layer that uses it).
pub trait MapSource {
    /// Everything the map depends on except the speed, as canonical bytes (exact f64 bits):
    /// geometry, lubricant, mesh, cavitation model, (ε, α) grid, reduction ratio.
    fn write_key(&self, w: &mut Writer);
    /// The eccentricity grid ε_i of the map.
    fn map_eps(&self) -> Vec<f64>;
    /// Load angles per pad pitch.
    fn map_n_alpha(&self) -> usize;
    /// Pads.
    fn map_pads(&self) -> usize;
    /// Run the pad solver over the map at ω_ref on `threads` threads (`progress(done, total)`).
    fn solve_map(
        &self,
        omega_ref: f64,
        threads: usize,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<CoefficientMap, BearingError>;
}

/// Everything a coefficient map depends on, as canonical bytes (exact f64 bits).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapKey(Vec<u8>);

impl MapKey {
    /// The key of the map of bearing `b` at the speed `omega_ref`.
    pub fn new(b: &dyn MapSource, omega_ref: f64) -> Self {
        let mut w = Writer::default();
        b.write_key(&mut w);
        w.f64(omega_ref);
        MapKey(w.0)
    }

    /// File name of the map: a 64-bit FNV-1a hash of the key, `<16 hex digits>.hgmap` (the
    /// file holds the whole key, which is what is compared).
    pub fn file_name(&self) -> String {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in &self.0 {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        format!("{h:016x}.hgmap")
    }
}

/// Where maps come from and where messages about them go.
pub struct MapContext<'a> {
    /// Folder of precomputed maps (`resources/bearing-maps` of the FMU), if any.
    pub dir: Option<&'a Path>,
    /// Provenance and progress messages (the FMU forwards them to its logger).
    pub log: &'a mut dyn FnMut(&str),
}

impl MapContext<'_> {
    /// No folder of precomputed maps, messages dropped.
    pub fn none() -> MapContext<'static> {
        // a zero-sized closure: leaking it allocates nothing
        MapContext {
            dir: None,
            log: Box::leak(Box::new(|_: &str| {})),
        }
    }
}

type Slot = Arc<OnceLock<Result<Arc<CoefficientMap>, BearingError>>>;

/// The process-wide cache: one slot per key (a handful per process: one per bearing geometry),
/// at most [`limits::BEARING_MAP_CACHE_ENTRIES`], the oldest evicted first.
static CACHE: Mutex<Vec<(MapKey, Slot)>> = Mutex::new(Vec::new());

/// Empty the cache (maps held by live force laws stay alive with them). Never blocks: if
/// another thread holds the lock, the cache is left as it is.
pub fn clear() {
    let taken = match CACHE.try_lock() {
        Ok(mut c) => std::mem::take(&mut *c),
        Err(std::sync::TryLockError::Poisoned(p)) => std::mem::take(&mut *p.into_inner()),
        Err(std::sync::TryLockError::WouldBlock) => Vec::new(),
    };
    drop(taken);
}

/// Every map in the cache that was computed or read successfully, with its key (for
/// writing the precomputed files).
pub fn cached() -> Vec<(MapKey, Arc<CoefficientMap>)> {
    let c = CACHE.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    c.iter()
        .filter_map(|(k, s)| match s.get() {
            Some(Ok(m)) => Some((k.clone(), m.clone())),
            _ => None,
        })
        .collect()
}

/// The map of bearing `b` at `omega_ref`: from the cache, else from `ctx.dir`, else computed
/// (and cached; errors too, they are deterministic). `name` prefixes the messages
/// (`bearing.upper`).
pub fn shared_map(
    b: &dyn MapSource,
    omega_ref: f64,
    name: &str,
    ctx: &mut MapContext,
) -> Result<Arc<CoefficientMap>, BearingError> {
    let key = MapKey::new(b, omega_ref);
    let slot = {
        let mut c = CACHE.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        match c.iter().find(|(k, _)| *k == key) {
            Some((_, s)) => s.clone(),
            None => {
                let s: Slot = Arc::default();
                if c.len() >= limits::BEARING_MAP_CACHE_ENTRIES {
                    // bounded: the oldest map leaves the cache (the force laws holding it
                    // keep it alive; a thread computing it finishes it for its own instance)
                    c.remove(0);
                }
                c.push((key.clone(), s.clone()));
                s
            }
        }
    };
    slot.get_or_init(|| {
        if let Some(dir) = ctx.dir {
            let path = dir.join(key.file_name());
            match read_file(&path, &key, b) {
                Ok(m) => {
                    (ctx.log)(&format!(
                        "{name}: coefficient map read from {} (precomputed)",
                        path.display()
                    ));
                    return Ok(Arc::new(m));
                }
                Err(ReadMapError::Missing) => {}
                Err(e) => (ctx.log)(&format!("{name}: ignoring {}: {e}", path.display())),
            }
        }
        compute(b, omega_ref, name, ctx.log).map(Arc::new)
    })
    .clone()
}

/// Run the pad solver over the map of `b` on all available cores, with progress messages.
pub fn compute(
    b: &dyn MapSource,
    omega_ref: f64,
    name: &str,
    log: &mut dyn FnMut(&str),
) -> Result<CoefficientMap, BearingError> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads = threads.min(limits::BEARING_MAP_THREADS);
    let t0 = Instant::now();
    log(&format!(
        "{name}: computing the coefficient map ({} eccentricities x {} load angles, {} pads) with the pad solver on {threads} threads (no precomputed map for this geometry)",
        b.map_eps().len(),
        b.map_n_alpha(),
        b.map_pads()
    ));
    let mut next = 0.25;
    let map = b.solve_map(omega_ref, threads, &mut |done, total| {
        let f = done as f64 / total as f64;
        if f >= next && done < total {
            log(&format!("{name}: coefficient map {:.0} % done", 100.0 * f));
            while next <= f {
                next += 0.25;
            }
        }
    })?;
    log(&format!(
        "{name}: coefficient map computed in {:.2} s",
        t0.elapsed().as_secs_f64()
    ));
    Ok(map)
}

/// The bytes of a map file for `key`.
pub fn encode(key: &MapKey, m: &CoefficientMap) -> Vec<u8> {
    let mut w = Writer::default();
    w.0.extend_from_slice(MAGIC);
    w.u64(VERSION);
    w.u64(key.0.len() as u64);
    w.0.extend_from_slice(&key.0);
    w.f64s(&m.eps);
    w.f64s(&m.alpha);
    w.u64(m.pads as u64);
    w.f64(m.first_pivot);
    w.f64(m.omega);
    for ie in 0..m.eps.len() {
        for ia in 0..m.alpha.len() {
            w.f64s(m.k[ie][ia].as_slice());
            w.f64s(m.c[ie][ia].as_slice());
            w.f64s(&m.force[ie][ia]);
            w.f64s(&m.pad_force[ie][ia]);
        }
    }
    let crc = crc32fast::hash(&w.0);
    w.u64(u64::from(crc));
    w.0
}

/// Why a map file was not used.
#[derive(Debug, thiserror::Error)]
pub enum ReadMapError {
    #[error("no such file")]
    Missing,
    #[error("{0}")]
    Io(String),
    #[error("not a coefficient map file of this version")]
    Format,
    #[error("checksum mismatch (corrupted file)")]
    Checksum,
    #[error("made for another bearing geometry, solver setting or speed")]
    Key,
    #[error("inconsistent contents: {0}")]
    Contents(String),
}

impl From<BytesError> for ReadMapError {
    fn from(e: BytesError) -> Self {
        ReadMapError::Contents(e.to_string())
    }
}

/// Read and check a map file for `key` (module doc).
pub fn read_file(path: &Path, key: &MapKey, b: &dyn MapSource) -> Result<CoefficientMap, ReadMapError> {
    let meta = match std::fs::metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(ReadMapError::Missing),
        Err(e) => return Err(ReadMapError::Io(e.to_string())),
        Ok(m) => m,
    };
    if !meta.is_file() {
        return Err(ReadMapError::Io("not a regular file".into()));
    }
    if meta.len() > limits::BEARING_MAP_FILE_MAX_BYTES {
        return Err(ReadMapError::Io(format!(
            "{} bytes, more than the {} a map may have (limits::BEARING_MAP_FILE_MAX_BYTES)",
            meta.len(),
            limits::BEARING_MAP_FILE_MAX_BYTES
        )));
    }
    let bytes = read_bounded(path, limits::BEARING_MAP_FILE_MAX_BYTES).map_err(|e| ReadMapError::Io(e.to_string()))?;
    decode(&bytes, key, b)
}

fn read_bounded(path: &Path, max: u64) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let f = std::fs::File::open(path)?;
    let mut out = Vec::new();
    f.take(max + 1).read_to_end(&mut out)?;
    if out.len() as u64 > max {
        return Err(std::io::Error::other("file grew beyond the limit while read"));
    }
    Ok(out)
}

/// Parse and check the bytes of a map file for `key`.
pub fn decode(bytes: &[u8], key: &MapKey, b: &dyn MapSource) -> Result<CoefficientMap, ReadMapError> {
    if bytes.len() < MAGIC.len() + 16 || &bytes[..MAGIC.len()] != MAGIC {
        return Err(ReadMapError::Format);
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    let crc = u64::from_le_bytes(tail.try_into().map_err(|_| ReadMapError::Format)?);
    if crc != u64::from(crc32fast::hash(body)) {
        return Err(ReadMapError::Checksum);
    }
    let mut r = Reader::new(&body[MAGIC.len()..]);
    if r.u64()? != VERSION {
        return Err(ReadMapError::Format);
    }
    let kl = usize::try_from(r.u64()?).map_err(|_| ReadMapError::Format)?;
    if r.bytes(kl)? != key.0.as_slice() {
        return Err(ReadMapError::Key);
    }
    let bad = |m: &str| ReadMapError::Contents(m.into());
    let eps = r.f64s()?;
    let alpha = r.f64s()?;
    let pads = usize::try_from(r.u64()?).map_err(|_| bad("pad count"))?;
    let first_pivot = r.f64()?;
    let omega = r.f64()?;
    // the key fixes the grid: the sizes must be its own
    if eps != b.map_eps() || alpha.len() != b.map_n_alpha() || pads != b.map_pads() {
        return Err(bad("grid sizes differ from the key's"));
    }
    let (ne, na) = (eps.len(), alpha.len());
    let mut k = vec![vec![Matrix2::zeros(); na]; ne];
    let mut c = k.clone();
    let mut force = vec![vec![[0.0; 2]; na]; ne];
    let mut pad_force = vec![vec![Vec::new(); na]; ne];
    let m2 = |v: Vec<f64>| -> Result<Matrix2<f64>, ReadMapError> {
        if v.len() != 4 {
            return Err(bad("a 2x2 matrix"));
        }
        Ok(Matrix2::from_column_slice(&v))
    };
    for ie in 0..ne {
        for ia in 0..na {
            k[ie][ia] = m2(r.f64s()?)?;
            c[ie][ia] = m2(r.f64s()?)?;
            let f = r.f64s()?;
            force[ie][ia] = f.try_into().map_err(|_| bad("a force"))?;
            let p = r.f64s()?;
            if p.len() != pads {
                return Err(bad("pad forces"));
            }
            pad_force[ie][ia] = p;
        }
    }
    r.finish()?;
    let finite = |x: &f64| x.is_finite();
    if !eps.iter().chain(&alpha).chain([&first_pivot, &omega]).all(finite)
        || !k.iter().chain(&c).flatten().all(|m| m.iter().all(finite))
        || !force.iter().flatten().flatten().all(finite)
        || !pad_force.iter().flatten().flatten().all(finite)
    {
        return Err(bad("a value that is not a finite number"));
    }
    Ok(CoefficientMap {
        eps,
        alpha,
        pads,
        first_pivot,
        omega,
        k,
        c,
        force,
        pad_force,
    })
}

/// Write `map` for `key` into `dir` (creating it); returns the path.
pub fn write_file(dir: &Path, key: &MapKey, map: &CoefficientMap) -> std::io::Result<PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(key.file_name());
    std::fs::write(&path, encode(key, map))?;
    Ok(path)
}
