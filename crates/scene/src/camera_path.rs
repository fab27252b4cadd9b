//! Camera paths: keys (time, position, yaw, pitch, optional fov) a camera follows through
//! a scene. Positions follow a centripetal Catmull-Rom spline (Yuksel et al. 2011: no cusps
//! or self-intersections within a segment); yaw takes the shortest arc between keys; time
//! maps onto the spline's knots through a monotone cubic (Fritsch–Carlson), so the camera
//! passes through every key at its time and position, yaw, pitch and fov are C1 in time.

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// One key of a path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraKey {
    /// Scene time in seconds.
    pub time: f64,
    /// World position.
    pub position: [f64; 3],
    /// Degrees (required: a key without one would silently look along 0).
    pub yaw: f64,
    /// Degrees (required, as `yaw`).
    pub pitch: f64,
    /// Vertical field of view in degrees (on every key or on none: then the camera's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov: Option<f64>,
}

/// How time runs along the path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Easing {
    /// Keys' times as given.
    #[default]
    None,
    /// Ease in at the first key and out at the last (the time map's end slopes are 0); every
    /// key is still reached at its time.
    Ends,
    /// Come to rest at every key (smoothstep within each segment).
    Keys,
}

/// Why keys do not make a path; `key` is its index (0-based).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PathError {
    /// No keys: no path.
    #[error("a camera path needs at least two keys (it has none)")]
    NoKeys,
    /// One key cannot be interpolated.
    #[error("a camera path needs at least two keys (it has one); add a key or remove it")]
    OneKey,
    /// Times must grow.
    #[error(
        "key {key}: time {time} is not after the previous key's {previous}; keys are in time order"
    )]
    Order {
        /// The key.
        key: usize,
        /// Its time.
        time: f64,
        /// The previous key's.
        previous: f64,
    },
    /// NaN or infinite.
    #[error("key {key}: {what} is not a finite number")]
    NotFinite {
        /// The key.
        key: usize,
        /// Which value.
        what: &'static str,
    },
    /// Some keys give a fov, others not.
    #[error("key {key}: {}; give fov on every key or on none", if *.has { "gives a fov the first key does not" } else { "gives no fov and the first key does" })]
    FovMixed {
        /// The key.
        key: usize,
        /// Whether it has one.
        has: bool,
    },
    /// Outside 1..179 degrees.
    #[error("key {key}: fov {fov} is not a field of view; use 1..179 degrees")]
    Fov {
        /// The key.
        key: usize,
        /// The value.
        fov: f64,
    },
}

/// A camera on the path at one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPose {
    /// World position.
    pub position: DVec3,
    /// Degrees (unwrapped: may leave 0..360).
    pub yaw: f64,
    /// Degrees.
    pub pitch: f64,
    /// Degrees, when the keys give one.
    pub fov: Option<f64>,
}

/// A checked path.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraPath {
    keys: Vec<CameraKey>,
    easing: Easing,
    /// Yaw of each key, unwrapped so consecutive keys differ by at most 180 degrees.
    yaws: Vec<f64>,
    /// Centripetal knots: k(i+1) = k(i) + |P(i+1) - P(i)|^0.5 (never equal).
    knots: Vec<f64>,
    /// Slope of the time-to-knot map at each key.
    slopes: Vec<f64>,
}

impl CameraPath {
    /// Check `keys` and build the path.
    pub fn new(keys: Vec<CameraKey>, easing: Easing) -> Result<Self, PathError> {
        check(&keys)?;
        let mut yaws = vec![keys[0].yaw];
        for k in &keys[1..] {
            let prev = yaws[yaws.len() - 1];
            yaws.push(prev + (k.yaw - prev + 180.0).rem_euclid(360.0) - 180.0);
        }
        let mut knots = vec![0.0];
        for w in keys.windows(2) {
            let step = (DVec3::from(w[1].position) - DVec3::from(w[0].position))
                .length()
                .sqrt();
            // Keys at one place (turning on the spot) still need distinct knots.
            let last = knots[knots.len() - 1];
            knots.push(last + step.max(1e-3));
        }
        let times: Vec<f64> = keys.iter().map(|k| k.time).collect();
        let mut slopes = monotone_slopes(&times, &knots);
        if easing == Easing::Ends {
            // At rest at the first and last key, each key still at its time: the end
            // slopes of the time-to-knot map are 0 (0 keeps the cubic monotone).
            let n = slopes.len();
            slopes[0] = 0.0;
            slopes[n - 1] = 0.0;
        }
        Ok(Self {
            keys,
            easing,
            yaws,
            knots,
            slopes,
        })
    }

    /// The keys.
    pub fn keys(&self) -> &[CameraKey] {
        &self.keys
    }

    /// The easing.
    pub fn easing(&self) -> Easing {
        self.easing
    }

    /// First and last key time.
    pub fn span(&self) -> (f64, f64) {
        (self.keys[0].time, self.keys[self.keys.len() - 1].time)
    }

    /// The camera at `time` (held at the first or last key outside the path).
    pub fn at(&self, time: f64) -> PathPose {
        let (t0, t1) = self.span();
        let time = time.clamp(t0, t1);
        let i = self.segment(time);
        let (a, b) = (self.keys[i].time, self.keys[i + 1].time);
        let mut s = (time - a) / (b - a);
        if self.easing == Easing::Keys {
            s = smoothstep(s);
        }
        let u = self.knot_at(i, s);
        let position = DVec3::new(
            self.spline(i, u, |k| k.position[0]),
            self.spline(i, u, |k| k.position[1]),
            self.spline(i, u, |k| k.position[2]),
        );
        let yaws = &self.yaws;
        let yaw = self.spline_values(i, u, |j| yaws[j]);
        let pitch = self.spline(i, u, |k| k.pitch);
        let fov = self.keys[0]
            .fov
            .map(|_| self.spline(i, u, |k| k.fov.unwrap_or(60.0)));
        PathPose {
            position,
            yaw,
            pitch,
            fov,
        }
    }

    /// The segment holding `time` (keys i and i + 1).
    fn segment(&self, time: f64) -> usize {
        let n = self.keys.len();
        (0..n - 1)
            .find(|&i| time <= self.keys[i + 1].time)
            .unwrap_or(n - 2)
    }

    /// The knot at fraction `s` of segment i's time: the monotone cubic Hermite map.
    fn knot_at(&self, i: usize, s: f64) -> f64 {
        let (k0, k1) = (self.knots[i], self.knots[i + 1]);
        let h = self.keys[i + 1].time - self.keys[i].time;
        let (m0, m1) = (self.slopes[i] * h, self.slopes[i + 1] * h);
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * k0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * k1
            + (s3 - s2) * m1
    }

    fn spline(&self, i: usize, u: f64, value: impl Fn(&CameraKey) -> f64) -> f64 {
        self.spline_values(i, u, |j| value(&self.keys[j]))
    }

    /// Centripetal Catmull-Rom (Barry–Goldman) of segment i at knot u; the end keys are
    /// mirrored to make the missing neighbours.
    fn spline_values(&self, i: usize, u: f64, value: impl Fn(usize) -> f64) -> f64 {
        let n = self.keys.len();
        let (p1, p2) = (value(i), value(i + 1));
        let (k1, k2) = (self.knots[i], self.knots[i + 1]);
        let (p0, k0) = if i > 0 {
            (value(i - 1), self.knots[i - 1])
        } else {
            (2.0 * p1 - p2, k1 - (k2 - k1))
        };
        let (p3, k3) = if i + 2 < n {
            (value(i + 2), self.knots[i + 2])
        } else {
            (2.0 * p2 - p1, k2 + (k2 - k1))
        };
        let lerp = |a: f64, b: f64, ka: f64, kb: f64| a + (b - a) * (u - ka) / (kb - ka);
        let a1 = lerp(p0, p1, k0, k1);
        let a2 = lerp(p1, p2, k1, k2);
        let a3 = lerp(p2, p3, k2, k3);
        let b1 = lerp(a1, a2, k0, k2);
        let b2 = lerp(a2, a3, k1, k3);
        lerp(b1, b2, k1, k2)
    }
}

fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

fn check(keys: &[CameraKey]) -> Result<(), PathError> {
    match keys.len() {
        0 => return Err(PathError::NoKeys),
        1 => return Err(PathError::OneKey),
        _ => {}
    }
    for (i, k) in keys.iter().enumerate() {
        let values = [
            ("time", k.time),
            ("position", k.position[0]),
            ("position", k.position[1]),
            ("position", k.position[2]),
            ("yaw", k.yaw),
            ("pitch", k.pitch),
            ("fov", k.fov.unwrap_or(60.0)),
        ];
        if let Some((what, _)) = values.iter().find(|(_, v)| !v.is_finite()) {
            return Err(PathError::NotFinite { key: i, what });
        }
        if k.fov.is_some() != keys[0].fov.is_some() {
            return Err(PathError::FovMixed {
                key: i,
                has: k.fov.is_some(),
            });
        }
        if let Some(fov) = k.fov.filter(|f| !(1.0..=179.0).contains(f)) {
            return Err(PathError::Fov { key: i, fov });
        }
        if i > 0 && k.time <= keys[i - 1].time {
            return Err(PathError::Order {
                key: i,
                time: k.time,
                previous: keys[i - 1].time,
            });
        }
    }
    Ok(())
}

/// Fritsch–Carlson slopes of the monotone cubic through (x_i, y_i), both increasing.
fn monotone_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let d: Vec<f64> = (0..n - 1)
        .map(|i| (y[i + 1] - y[i]) / (x[i + 1] - x[i]))
        .collect();
    let mut m = vec![0.0; n];
    m[0] = d[0];
    m[n - 1] = d[n - 2];
    for i in 1..n - 1 {
        // The weighted harmonic mean keeps the map monotone (y rises on every segment).
        let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        let (w0, w1) = (2.0 * h1 + h0, h1 + 2.0 * h0);
        m[i] = (w0 + w1) / (w0 / d[i - 1] + w1 / d[i]);
    }
    m
}

#[cfg(test)]
#[path = "camera_path_tests.rs"]
mod tests;
