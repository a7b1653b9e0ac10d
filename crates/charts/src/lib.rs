//! Aeropad charts (placeholder).
