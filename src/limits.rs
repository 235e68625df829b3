//! Deterministic bounds of the library: every iteration and every loop whose length the
//! user's input decides has its bound here, with the reason for its value. Bounds count work
//! (iterations, sub-steps), never wall time, so that results never depend on machine load.

/// Largest number of Newton iterations of one sub-step of the time stepper
/// ([`crate::solver::stepper`]), for every machine.
///
/// Why 30: with a tangent taken at the current iterate the iteration converges quadratically
/// from the generalized-α predictor (2–4 iterations on the machines of this product, whose
/// nonlinear laws are smooth on the scale of one sub-step); the frozen (modified-Newton)
/// tangent converges linearly at the ratio of the tangent's error to the effective matrix,
/// and one law is not in any tangent (the Maxwell-stress remainder of the rigid machine: its
/// stiffness beyond −e²K_m), so the bound must admit a slow linear contraction: a ratio of
/// 0.45 reaches the tolerance [`NEWTON_RTOL`] from a correction of the size of the
/// acceleration in 29 iterations. A failing sub-step then costs 30 residuals and at most two
/// factorisations before it is discarded with the reason. (The flexible rim formerly stopped
/// at 12 and the rigid machines at 30. Measured over the machine and FMU tests of the suite,
/// every preset, the tilting-pad and Maxwell laws included: no sub-step needs more than 4
/// iterations, none is accepted by the stagnation clause of [`NEWTON_STAGNATION`].)
pub const NEWTON_MAX_ITERATIONS: usize = 30;

/// Relative tolerance of the Newton iteration: per group of unknowns (the structural
/// accelerations, the rotor's acceleration Ω̇, the first-order rates), the largest
/// correction — or, from the second iteration on, the error left in the unknowns as the
/// contraction of the corrections predicts it (η_k|dx_k| with η_k = θ_k/(1 − θ_k),
/// θ_k = |dx_k|/|dx_{k−1}| < 1 [HW96, §IV.8]) — must be below this fraction of the group's
/// largest value (plus [`NEWTON_ATOL`]): either way a bound on the error of the accepted
/// unknowns (`solver::stepper`, its module documentation).
///
/// Why 1e-10: six orders above the double-precision round-off of a residual evaluated on
/// well-scaled equations, four below any accuracy the integrator itself reaches
/// (second-order error ≈ (ωh)²/12 ≥ 1e-7 for the resolved modes at the default 1 ms step).
/// It is the tighter of the two former values (rigid machines 1e-10, flexible rim 1e-9).
pub const NEWTON_RTOL: f64 = 1e-10;

/// Absolute floor of the Newton correction [m/s², rad/s², or the first-order state's unit
/// per second].
///
/// Why 1e-9: a correction this small moves the positions by (1 − α_f)βh² · 1e-9 ≤ 2.5e-16 m
/// per 1 ms sub-step, far below any displacement of interest, and it sits above the round-off
/// floor of the accelerations of a stiff structure at rest (ε|K||q|/m ≈ 1e-10 m/s² on the
/// default flexible rim), which a purely relative test would chase forever.
pub const NEWTON_ATOL: f64 = 1e-9;

/// An iteration whose correction stops contracting (it shrinks by less than half) is accepted
/// as converged when the correction is already below this fraction of the unknowns' size
/// (plus 10 [`NEWTON_ATOL`]): it has reached the round-off floor of the residual.
pub const NEWTON_STAGNATION: f64 = 1e-7;

/// Largest number of sub-steps of one communication step (`fmi2DoStep`, a CLI step, an
/// initial pre-roll): a step that would need more is refused with the reason before any work
/// is done.
///
/// Why 100 000: the slowest machine of the product costs ≈ 50 µs per sub-step (the flexible
/// rim of the default machine, before the performance work), so one call stays within ≈ 5 s;
/// at the default `solver.max_step` = 1 ms it admits communication steps of 100 s, far beyond
/// any co-simulation step, and a pre-roll of 40 revolutions at 480 sub-steps each in one call
/// (19 200: the rigid machine on tilting pads; the rig's pre-roll calls once a revolution).
/// Without the bound, `fmi2DoStep(0, 1e6)` with no stop time ran 10⁹ sub-steps (≈ 4 h).
pub const MAX_SUBSTEPS_PER_STEP: usize = 100_000;

/// Most revolutions of the Paper A rig's steady start (`init.steady_state`,
/// [`crate::sim::rig`]): the pre-roll stops at the first revolution after which the state is
/// periodic to [`PREROLL_PERIODIC_TOLERANCE`], else after this many.
///
/// Why 40: the former fixed pre-roll, which decayed the start transient of the preset far
/// below round-off (measured: the state one revolution apart differs by 4.2, 8e-5, 8e-10
/// and then ≈ 2e-12 of the clearance after revolutions 1, 2, 3, 4 at 1500 rpm, 4.2, 2e-4,
/// 5e-9, 3e-12 at 2000 rpm: the film damps the start by ~1e-4 a revolution), so a rig that
/// needs all 40 is ten times less damped than the preset. Each revolution is one call of
/// `rig.steps_per_revolution` ≤ [`MAX_SUBSTEPS_PER_STEP`] sub-steps.
pub const PREROLL_MAX_REVOLUTIONS: usize = 40;

/// The rig's pre-roll ([`PREROLL_MAX_REVOLUTIONS`]) stops when the state after a revolution
/// equals the state one revolution earlier to this tolerance, in units of the bearing
/// clearance (positions; velocities over Ω, accelerations over Ω²:
/// [`crate::sim::rig::periodic_distance`]), and the estimated distance to the periodic
/// orbit, d·r/(1 − r) with r the ratio of the last two distances (a contraction's remaining
/// sum), is below it too.
///
/// Why 1e-7: the remaining start transient is then below 1e-7 of the clearance (ε to 1e-7),
/// two orders below the time discretisation's own error at the default 480 sub-steps a
/// revolution (2e-5 of ε, `docs/models.md#rig-time-step`), and four orders above the round-off
/// floor of the distance (≤ 1e-11 over 40 revolutions, the Newton tolerance
/// [`NEWTON_RTOL`] on the accelerations), so that the test cannot chase round-off.
pub const PREROLL_PERIODIC_TOLERANCE: f64 = 1e-7;

// ---- user files ----
//
// Files the user names (machine files, their coefficient tables) are read only when they are
// regular files no larger than these limits, so that a wrong path (a FIFO, a device, a huge
// file) is refused with a message instead of blocking or exhausting the host process's
// memory; messages quote user text only as short excerpts (`docs/machine-files.md`,
// "Limits").

/// Largest machine file (TOML) read [bytes]: 2 MiB.
///
/// The largest preset is 6.3 kB; 2 MiB hold ≈ 170 000 shape values written with seven
/// significant digits (a measured stator bore of a few thousand points per edge is
/// ≈ 50 kB). Parsing holds about eighteen times the text at its peak (a 4.1 MB file of
/// 285 000 numbers: 77 MB peak resident memory, 0.3 s, measured with the CLI), so this limit
/// keeps a machine file below ≈ 40 MB and 0.2 s inside the host process.
pub const MACHINE_FILE_MAX_BYTES: u64 = 2 << 20;

/// Largest coefficient-table text file (`[bearing.<pos>.coefficients] file = …`) read
/// [bytes]: 1 MiB.
///
/// A row of the 17 columns is ≈ 250 bytes, so the limit holds ≈ 4 000 rows; a pad-solver map
/// has 20 eccentricities and digitised curves a few hundred points.
pub const COEFFICIENT_FILE_MAX_BYTES: u64 = 1 << 20;

/// Longest excerpt of user text (a line of a file, a key, a value, a path) quoted in an error
/// message [characters]; longer text is cut in the middle and marked with "…".
pub const MESSAGE_EXCERPT_CHARS: usize = 80;

/// Longest message of the TOML parser quoted in an error [characters] (the parser's own
/// text, e.g. "invalid type: string …, expected f64", may quote a value of the file).
pub const PARSER_MESSAGE_CHARS: usize = 240;

// ---- electrical model ----

/// Bisection steps of the electrical model's steady start for the terminal angle
/// (`electrical::steady`): the bracket (< 2π wide) is halved until adjacent doubles or this
/// many steps (2⁻¹⁰⁰ of the bracket is far below one ulp).
pub const ELECTRICAL_START_BISECTION_STEPS: usize = 100;

// ---- tilting-pad coefficient maps ----

/// Largest precomputed coefficient-map file (`resources/bearing-maps/*.hgmap`) read [bytes]:
/// 16 MiB.
///
/// A map file holds 112 + 8N bytes per grid point (local K, C, static force, N pad forces,
/// each with its length prefix): the shipped maps (20 × 16 points, 8 pads) are 56 kB, and the
/// largest map the parameter ranges admit (`bearing.*.map_n_eps` = `map_n_alpha` = 200,
/// `pads` = 32) is 14.7 MB, so every admissible map fits and no file can make the library
/// read more.
pub const BEARING_MAP_FILE_MAX_BYTES: u64 = 16 << 20;

/// Largest number of threads a coefficient map is computed on (its load angles split
/// between them; at most `map_n_alpha`, at most the cores available).
///
/// Why 16: the pad solver's columns are independent and the speed-up is close to linear in
/// the cores; beyond 16 the threads' start-up and each thread's copy of the pad grids (≈ 1 MB
/// for the finest admissible mesh) buy little for a map of 16 load angles by default.
pub const BEARING_MAP_THREADS: usize = 16;

/// Largest pad-solver work of one coefficient map computed in the library (an FMU's
/// initialisation, `hydrogenerator bearing`, `bearing-maps`), in units of the multiply-adds of
/// the pad solver's banded Cholesky factorisation summed over the map's pad equilibria
/// ([`crate::bearing::map::map_work`]): W = n_ε · n_α · pads · (n_θ + 1)(n_z + 1) · (n_z + 1)²
/// (n_θ, n_z the mesh intervals, n_z + 1 the band's half width).
///
/// Why 32 default maps (7.4·10⁹): the default map (20 × 16 points, 8 pads, 40 × 12 mesh:
/// W = 2.3·10⁸) takes ≈ 1.5 s on one core of the reference machine (2 cores, Xeon), so the
/// bound admits ≈ 50 s on one core (≈ 25 s on two) with a progress message at every quarter.
/// The parameter ranges alone admitted maps of ≈ 10⁷ times the default work (200 × 200
/// points, 32 pads, a 400 × 200 mesh: years); measured scaling: a 80 × 24 mesh (W = 14
/// default maps) took 12 times the default map's time. Maps precomputed into a folder
/// (`hydrogenerator bearing-maps`, the FMU's `resources/bearing-maps`) are read, not
/// computed, and need no budget. A map above the bound is refused before any work is done,
/// with the parameters that set it.
pub const BEARING_MAP_WORK_MAX: f64 = 32.0 * DEFAULT_BEARING_MAP_WORK;

/// The pad-solver work W ([`BEARING_MAP_WORK_MAX`]) of the default coefficient map:
/// 20 · 16 · 8 · (41 · 13) · 13².
pub const DEFAULT_BEARING_MAP_WORK: f64 = 20.0 * 16.0 * 8.0 * (41.0 * 13.0) * 169.0;

/// Most coefficient maps kept in the process-wide cache (`bearing::map_cache`); beyond it the
/// oldest leaves the cache.
///
/// Why 16: a map of the default grid is ≈ 60 kB (the largest admissible ≈ 15 MB); a process
/// runs a handful of bearing geometries (two per machine, often one), so 16 keeps every
/// geometry of a sweep over a few machines while bounding the cache at 16 maps whatever a
/// master instantiates.
pub const BEARING_MAP_CACHE_ENTRIES: usize = 16;

/// Most buckets of a tilting-pad law's segment index (`bearing::table_bank::TableBank`): one
/// bucket per smallest segment of the ε grid, so that a lookup passes one or two nodes.
///
/// Why 4096: the pad solver's maps are on an even ε grid (`map_n_eps` nodes, one bucket per
/// segment); a machine file's table may be graded, and 4096 buckets serve a segment 4096
/// times narrower than the range, while the index stays at 32 kB per law. A grid graded more
/// finely still is searched exactly, with a longer scan from the bucket's first segment
/// (never more than the grid's nodes).
pub const TABLE_BANK_MAX_BUCKETS: usize = 4096;

/// Passes of the study's balanced start (`study::frequency_regulation::Plant::new`): the
/// turbine torque for P_el = P_0 is found by a fixed-point iteration on the stator loss, which
/// contracts by the loss's share of the power (below 1 %) per pass, so a handful reach 1e-12.
pub const STUDY_START_ITERATIONS: usize = 8;

// ---- analyses of the linearised equations (`crate::analysis`) ----

/// Largest state-space dimension (2·DOFs + first-order states) of a dense eigenanalysis, a
/// harmonic solve or a Campbell point.
///
/// Why 2000: the dense nonsymmetric eigendecomposition costs ≈ 25 n³ flops, ≈ 2·10¹¹ at
/// n = 2000 — about 10 s on one core of the reference machine (2 cores, 2.2 GHz), and 64 MB for
/// the matrix and its eigenvectors. The largest preset (the 52-pole rim, 159 DOFs) needs 318;
/// a 200-pole rim at the automatic mesh (one element per pole, 603 DOFs) 1206.
pub const EIGEN_MAX_DIMENSION: usize = 2000;

/// Newton iterations of the static operating point of an analysis
/// (`analysis::operating`): the rotor-angle mean of the residual set to zero.
///
/// Why 40: the iteration starts from the state `initialize` found (the same equilibrium for
/// linear laws: one iteration) and uses the exact (finite-difference) tangent, so it converges
/// quadratically; the tilting-pad and Maxwell laws of the presets converge in 3–6 iterations.
/// Each iteration may halve its step up to [`LINE_SEARCH_HALVINGS`] times to stay inside the
/// bearing map and the air gap. A point not found within the bound is refused with the last
/// correction.
pub const OPERATING_POINT_MAX_ITERATIONS: usize = 40;

/// Step halvings of one Newton iteration of the analyses' static point and periodic orbit.
///
/// Why 30: 2⁻³⁰ ≈ 1e-9 of the Newton step; a step that small and still inadmissible means the
/// start itself is at the edge of the model's validity.
pub const LINE_SEARCH_HALVINGS: usize = 30;

/// Iterations of the harmonic balance of the periodic orbit (`analysis::periodic`): Newton
/// on the harmonics with the rotor-angle mean of the tangent (each harmonic's dynamic
/// stiffness), i.e. a linearly converging iteration for the nonlinear laws.
///
/// Why 60: exact in one iteration for linear laws; the contraction ratio is the size of the
/// tangent's variation over the orbit against the dynamic stiffness, ≈ 0.1–0.4 on the
/// tilting-pad presets (the Paper A rig at ε ≈ 0.3: 14 iterations to 1e-10); 60 iterations
/// reach 1e-10 from a ratio of 0.68.
pub const HARMONIC_BALANCE_MAX_ITERATIONS: usize = 60;

/// Most harmonics of the rotation a periodic orbit is expanded in.
pub const HARMONIC_BALANCE_MAX_ORDER: usize = 256;

/// Most speeds of one Campbell sweep (`hydrogenerator campbell --speed-rpm FROM:TO:N`).
///
/// Why 2001: a sweep is one linearisation and one eigenanalysis per speed (≈ 0.05 s for the
/// 52-pole rim), so 2001 speeds stay within ≈ 2 min; finer sweeps are not needed for the
/// crossings, which are interpolated between neighbouring speeds.
pub const CAMPBELL_MAX_SPEEDS: usize = 2001;

// ---- stability of the running orbit (`crate::analysis::floquet`) ----

/// Newton (shooting) iterations that close the periodic orbit of a Floquet analysis: the
/// start x₀ of one period is corrected by (Φ(T) − I) δx₀ = −(x(T) − x₀), Φ(T) the monodromy
/// matrix computed at every iteration.
///
/// Why 8: the iteration starts from the harmonic-balance orbit (closed to its truncation,
/// ≈ 1e-6 of the clearance on the Paper A rig at 16 harmonics) and converges quadratically
/// with the exact (finite-difference) monodromy: 1–3 iterations on the presets. Each costs
/// 2d + 1 periods of the time domain (d the state dimension), so the bound also bounds the
/// work: 8 (2d + 1) periods.
pub const FLOQUET_SHOOTING_MAX_ITERATIONS: usize = 8;

/// Largest state dimension d (2·DOFs + first-order states) of a Floquet analysis.
///
/// Why 400: the monodromy matrix costs 2d + 1 periods of the time domain per shooting
/// iteration; the largest preset (the 52-pole rim, d = 318 + its electrical states) at 400
/// sub-steps per period and ≈ 50 µs per sub-step is ≈ 13 s per iteration on the reference
/// machine (2 cores, 2.2 GHz). Larger machines are refused with the reason.
pub const FLOQUET_MAX_DIMENSION: usize = 400;

/// Most sub-steps per period of a Floquet analysis (`modes --floquet --floquet-steps N` or the
/// automatic choice).
///
/// Why 20 000: 400 steps per period of a mode 50 times faster than the rotation; with
/// [`FLOQUET_MAX_DIMENSION`] the monodromy is then at most 801 · 20 000 = 1.6e7 sub-steps, the
/// same order as 160 calls of [`MAX_SUBSTEPS_PER_STEP`].
pub const FLOQUET_MAX_STEPS_PER_PERIOD: usize = 20_000;

/// The flexible rim splits its geometric stiffness at the grid speed Ω_ref (exact there and
/// at standstill) when f_grid is at least this [Hz], else at the 50 Hz speed, as at
/// f_grid = 0.
///
/// Why 1 Hz: the split's difference quotient (K_g(Ω_ref) − K_g(0))/Ω_ref² loses digits as
/// 1/Ω_ref²: at 1 Hz 2500 times more than at 50 Hz (≈ 3.4 of the 16), a still exact-enough
/// operator, while the centrifugal terms at 1 Hz are 4e-4 of the rated ones, so either split
/// is exact to that order; at a subnormal f_grid the quotient overflowed (a singular
/// effective matrix, found by the FMI call-sequence property test with f_grid = 5e-324).
pub const SPLIT_MIN_GRID_FREQUENCY: f64 = 1.0;
