//! Units at the edges: input values are read and human output is printed in SI or US
//! customary; everything between is SI. JSON output is always SI.

use sagittal_model::units::{KG_PER_LB, M_PER_IN, NM_PER_FTLBF, N_PER_LBF};

/// A system of units for input and human output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Units {
    Si,
    Us,
}

/// One physical quantity's conversion: SI value = user value × `to_si`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    pub to_si: f64,
    pub symbol: &'static str,
}

impl Quantity {
    pub fn from_user(&self, value: f64) -> f64 {
        value * self.to_si
    }
    pub fn to_user(&self, si: f64) -> f64 {
        si / self.to_si
    }
}

impl Units {
    pub fn length(self) -> Quantity {
        match self {
            Units::Si => Quantity {
                to_si: 1.0,
                symbol: "m",
            },
            Units::Us => Quantity {
                to_si: M_PER_IN,
                symbol: "in",
            },
        }
    }
    pub fn mass(self) -> Quantity {
        match self {
            Units::Si => Quantity {
                to_si: 1.0,
                symbol: "kg",
            },
            Units::Us => Quantity {
                to_si: KG_PER_LB,
                symbol: "lb",
            },
        }
    }
    pub fn force(self) -> Quantity {
        match self {
            Units::Si => Quantity {
                to_si: 1.0,
                symbol: "N",
            },
            Units::Us => Quantity {
                to_si: N_PER_LBF,
                symbol: "lbf",
            },
        }
    }
    pub fn moment(self) -> Quantity {
        match self {
            Units::Si => Quantity {
                to_si: 1.0,
                symbol: "N·m",
            },
            Units::Us => Quantity {
                to_si: NM_PER_FTLBF,
                symbol: "ft·lbf",
            },
        }
    }
    /// Moment of inertia: kg·m² or lb·ft².
    pub fn inertia(self) -> Quantity {
        match self {
            Units::Si => Quantity {
                to_si: 1.0,
                symbol: "kg·m²",
            },
            Units::Us => Quantity {
                to_si: KG_PER_LB * (12.0 * M_PER_IN).powi(2),
                symbol: "lb·ft²",
            },
        }
    }
}
