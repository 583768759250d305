//! empiq-render (under construction).
