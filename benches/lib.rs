//! benchmark fixtures
