//! aeropad-worker (placeholder).
