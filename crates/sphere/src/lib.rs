//! empiq-sphere (under construction).
