//! Reading and writing rule bases. YAML (serde_yaml) is our own format; all YAML code lives in
//! [`yaml`], so the backend can change in one place.

pub mod yaml;
