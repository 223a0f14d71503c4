//! The robot's and sensors' numbers (khepera.md), as data: the classic simulators disagree,
//! so each calibration is a preset rather than constants in code.

use serde::{Deserialize, Serialize};

/// How reflected IR falls off with the distance to an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProximityCurve {
    /// Saturated (1023) at or below this distance, mm.
    pub saturate_mm: f64,
    /// Exponential decay length beyond saturation, mm.
    pub decay_mm: f64,
    /// Zero beyond this distance, mm; also the rays' length.
    pub range_mm: f64,
}

impl ProximityCurve {
    /// The noise-free reading at distance `d` (mm), 0..=1023.
    pub fn response(&self, d: f64) -> f64 {
        if d <= self.saturate_mm {
            1023.0
        } else if d <= self.range_mm {
            1023.0 * (-(d - self.saturate_mm) / self.decay_mm).exp()
        } else {
            0.0
        }
    }
}

/// Motor noise: KSim scales translation and rotation; Enki scales each wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum MotorNoise {
    /// Uniform factors on translation (`+-translation`) and rotation (`+-rotation`).
    TranslationRotation { translation: f64, rotation: f64 },
    /// A uniform factor `+-share` on each wheel.
    PerWheel { share: f64 },
}

/// Everything that differs between calibrations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Preset {
    pub name: String,
    pub radius_mm: f64,
    pub wheel_base_mm: f64,
    /// One speed unit in mm/s.
    pub unit_mm_s: f64,
    pub max_units: f64,
    /// Sensor positions in the robot frame (x forward, y left), mm.
    pub sensor_pos: [[f64; 2]; 8],
    /// Sensor directions, degrees counter-clockwise from forward.
    pub sensor_dir_deg: [f64; 8],
    pub rays_per_sensor: usize,
    /// Angle between neighbouring rays of one sensor, degrees.
    pub ray_spread_deg: f64,
    pub proximity: ProximityCurve,
    pub motor_noise: MotorNoise,
    /// Ambient light: dark level, maximum drop per lamp, lamp range (mm), half-angle (deg),
    /// floor, and multiplicative noise share.
    pub light_dark: f64,
    pub light_drop: f64,
    pub light_range_mm: f64,
    pub light_half_angle_deg: f64,
    pub light_floor: f64,
    pub light_noise: f64,
}

const POS: [[f64; 2]; 8] = [
    [10.0, 24.0],
    [19.0, 17.0],
    [25.0, 6.0],
    [25.0, -6.0],
    [19.0, -17.0],
    [10.0, -24.0],
    [-24.0, -10.0],
    [-24.0, 10.0],
];

impl Preset {
    /// KSim's calibration (the default): front sensors straight ahead, wheel base 50 mm.
    pub fn ksim() -> Preset {
        Preset {
            name: "ksim".into(),
            radius_mm: 27.5,
            wheel_base_mm: 50.0,
            unit_mm_s: 8.0,
            max_units: 10.0,
            sensor_pos: POS,
            sensor_dir_deg: [90.0, 45.0, 0.0, 0.0, -45.0, -90.0, 180.0, 180.0],
            rays_per_sensor: 3,
            ray_spread_deg: 15.0,
            proximity: ProximityCurve {
                saturate_mm: 25.0,
                decay_mm: 7.5,
                range_mm: 60.0,
            },
            motor_noise: MotorNoise::TranslationRotation {
                translation: 0.1,
                rotation: 0.05,
            },
            light_dark: 500.0,
            light_drop: 450.0,
            light_range_mm: 250.0,
            light_half_angle_deg: 60.0,
            light_floor: 50.0,
            light_noise: 0.05,
        }
    }

    /// Enki's calibration: front sensors at +-10 degrees, wheel base 52 mm, a long proximity
    /// tail to 10 cm and +-5 % noise on each wheel.
    pub fn enki() -> Preset {
        Preset {
            name: "enki".into(),
            wheel_base_mm: 52.0,
            sensor_dir_deg: [90.0, 45.0, 10.0, -10.0, -45.0, -90.0, 180.0, 180.0],
            proximity: ProximityCurve {
                saturate_mm: 20.0,
                decay_mm: 20.0,
                range_mm: 100.0,
            },
            motor_noise: MotorNoise::PerWheel { share: 0.05 },
            ..Preset::ksim()
        }
    }

    /// The preset called `name`.
    pub fn by_name(name: &str) -> Option<Preset> {
        match name {
            "ksim" => Some(Preset::ksim()),
            "enki" => Some(Preset::enki()),
            _ => None,
        }
    }
}
