//! What a result says, as values: the views a case report is rendered from (the header, an
//! instant's figures, the notes where the model stops describing the body), the static
//! document (`static --json`) and the NIOSH equation's JSON. Built by [`crate::cases`] from
//! the model's results (or a probe's); the application prints them and writes them, the
//! Python package hands them to Python, so that both say the same thing.

pub mod case;
pub mod niosh;
pub mod static_case;
