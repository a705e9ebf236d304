//! Unit constants. The model works in SI throughout (m, kg, N, N·m, s, radians inside,
//! degrees at its interfaces); US customary units exist only at the edges — Table 1's pound
//! regression here, the CLI's `--units us` in `validation`.

/// Gravitational acceleration, m/s², as docs/model.md fixes it.
pub const GRAVITY: f64 = 9.81;
/// Kilograms per avoirdupois pound (exact by definition).
pub const KG_PER_LB: f64 = 0.453_592_37;
/// Metres per inch (exact by definition).
pub const M_PER_IN: f64 = 0.0254;
/// Newtons per pound-force (exact: 1 lb × standard gravity 9.80665 m/s²).
pub const N_PER_LBF: f64 = KG_PER_LB * 9.806_65;
/// Newton-metres per foot pound-force (exact: 12 in × 1 lbf).
pub const NM_PER_FTLBF: f64 = N_PER_LBF * 12.0 * M_PER_IN;
