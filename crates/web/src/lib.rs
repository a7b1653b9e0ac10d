//! aeropad-web (placeholder).
