//! empiq-emd (under construction).
