//! Test-only helpers shared by the analyses' tests against the time domain
//! (`analysis_time_domain`, `analysis_floquet`).
#![allow(dead_code)]

use hydrogenerator::analysis::modal::Mode;

/// The oscillating structural modes (not overdamped, not neutral, not a rigid-body zero,
/// f > 1 mHz), least damped first, at most `count`.
pub fn least_damped(ms: &[Mode], count: usize) -> Vec<Mode> {
    let mut osc: Vec<Mode> = ms
        .iter()
        .filter(|m| !m.overdamped && !m.neutral && m.frequency_hz > 1e-3 && m.kind != "rigid_body")
        .cloned()
        .collect();
    osc.sort_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio));
    osc.truncate(count);
    osc
}
