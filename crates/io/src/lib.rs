//! empiq-io (under construction).
