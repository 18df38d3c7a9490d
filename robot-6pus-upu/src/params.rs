//! The robot's parameters (MODEL.md sections 1 and 5), read from YAML and validated.

use crate::error::{Error, Result};
use nalgebra::Vector3;

/// Geometry of the six PUS legs and the UPU leg.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Radius of the column axes on the base (m).
    pub base_radius: f64,
    /// Azimuths of the six columns (degrees).
    pub column_azimuths_deg: [f64; 6],
    /// Radius of the S-joint circle on the platform (m).
    pub platform_radius: f64,
    /// Azimuths of the six S joints in the platform frame (degrees).
    pub joint_azimuths_deg: [f64; 6],
    /// Link length from slider U joint to platform S joint (m).
    pub link_length: f64,
    /// Height of O_B above O_A at home (m).
    pub home_height: f64,
}

/// Lumped masses and inertia.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Masses {
    /// Platform mass (kg), COM at O_B.
    pub platform: f64,
    /// Diagonal platform inertia about O_B in {B} (kg m^2).
    pub platform_inertia: [f64; 3],
    /// Slider carriage mass (kg).
    pub slider: f64,
    /// Link mass (kg), lumped half to the slider and half to O_B.
    pub link: f64,
    /// Gravity (m/s^2), along -z.
    pub gravity: f64,
}

impl Masses {
    /// Effective platform mass `m_p + 6 m_l / 2`.
    pub fn platform_effective(&self) -> f64 {
        self.platform + 3.0 * self.link
    }
    /// Effective slider mass `m_s + m_l / 2`.
    pub fn slider_effective(&self) -> f64 {
        self.slider + 0.5 * self.link
    }
}

/// The robot's mechanical parameters.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotParams {
    /// Geometry.
    pub geometry: Geometry,
    /// Masses.
    pub masses: Masses,
}

/// The shipped default parameters (`config/robot.yaml`).
pub const DEFAULT_YAML: &str = include_str!("../config/robot.yaml");

impl RobotParams {
    /// The shipped defaults.
    pub fn default_model() -> Result<RobotParams> {
        RobotParams::from_yaml(DEFAULT_YAML)
    }

    /// The mechanical part of a configuration file (`config/robot.yaml`), validated.
    pub fn from_yaml(text: &str) -> Result<RobotParams> {
        Ok(crate::config::Config::from_yaml(text)?.robot)
    }

    /// Checks every parameter: finite, positive where it must be.
    pub fn validate(&self) -> Result<()> {
        let g = &self.geometry;
        let m = &self.masses;
        let positive = [
            ("geometry.base_radius", g.base_radius),
            ("geometry.platform_radius", g.platform_radius),
            ("geometry.link_length", g.link_length),
            ("geometry.home_height", g.home_height),
            ("masses.platform", m.platform),
            ("masses.platform_inertia[0]", m.platform_inertia[0]),
            ("masses.platform_inertia[1]", m.platform_inertia[1]),
            ("masses.platform_inertia[2]", m.platform_inertia[2]),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::Config(format!(
                    "{name} must be finite and > 0, got {v}"
                )));
            }
        }
        let non_negative = [
            ("masses.slider", m.slider),
            ("masses.link", m.link),
            ("masses.gravity", m.gravity),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::Config(format!(
                    "{name} must be finite and >= 0, got {v}"
                )));
            }
        }
        for (i, a) in g
            .column_azimuths_deg
            .iter()
            .chain(&g.joint_azimuths_deg)
            .enumerate()
        {
            if !a.is_finite() {
                return Err(Error::Config(format!(
                    "azimuth {i} must be finite, got {a}"
                )));
            }
        }
        Ok(())
    }

    /// Column base points `a_i` (world, z = 0).
    pub fn column_points(&self) -> [Vector3<f64>; 6] {
        let g = &self.geometry;
        core::array::from_fn(|i| {
            let phi = g.column_azimuths_deg[i].to_radians();
            Vector3::new(g.base_radius * phi.cos(), g.base_radius * phi.sin(), 0.0)
        })
    }

    /// S-joint centres `b_i` in the platform frame.
    pub fn joint_points(&self) -> [Vector3<f64>; 6] {
        let g = &self.geometry;
        core::array::from_fn(|i| {
            let psi = g.joint_azimuths_deg[i].to_radians();
            Vector3::new(
                g.platform_radius * psi.cos(),
                g.platform_radius * psi.sin(),
                0.0,
            )
        })
    }
}
