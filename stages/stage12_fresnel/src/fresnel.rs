//! How much light a smooth glass surface reflects: the Fresnel equations, and
//! Schlick's approximation of them.

/// The fractions of light a surface reflects, for light polarised across the plane
/// of incidence (`s`) and along it (`p`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reflectance {
    /// Across the plane of incidence (German *senkrecht*, perpendicular).
    pub s: f64,
    /// Along the plane of incidence (parallel).
    pub p: f64,
}

impl Reflectance {
    /// The fraction reflected of unpolarised light, such as the lamp's: the mean of
    /// the two.
    pub fn unpolarised(&self) -> f64 {
        (self.s + self.p) / 2.0
    }
}

// ANCHOR: fresnel
/// The Fresnel reflectance of a smooth surface between two transparent media, for
/// light that arrives from the side of index `n1` at an angle of cosine `cos_i` to
/// the normal (from 0 to 1), where `eta = n1 / n2`. Past the critical angle there
/// is no refracted light: everything is reflected, `R = 1` (total internal
/// reflection).
pub fn fresnel(cos_i: f64, eta: f64) -> Reflectance {
    let sin2_t = eta * eta * (1.0 - cos_i * cos_i); // Snell: sin(t) = eta sin(i)
    if sin2_t >= 1.0 {
        return Reflectance { s: 1.0, p: 1.0 };
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    // The amplitudes, n1 cos_i - n2 cos_t over n1 cos_i + n2 cos_t and its twin,
    // divided by n2.
    let r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    let r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    Reflectance {
        s: r_s * r_s,
        p: r_p * r_p,
    }
}
// ANCHOR_END: fresnel

// ANCHOR: schlick
/// Schlick's approximation of the unpolarised reflectance: `R0 + (1 - R0) (1 -
/// cos)^5`, with `R0 = ((n1 - n2) / (n1 + n2))^2` the reflectance at normal
/// incidence and `cos` the cosine on the side of the lower index (inside glass,
/// that of the refracted ray; past the critical angle, there is none and the
/// reflectance is 1).
pub fn schlick(cos_i: f64, eta: f64) -> f64 {
    let r0 = ((eta - 1.0) / (eta + 1.0)) * ((eta - 1.0) / (eta + 1.0));
    let cos = if eta <= 1.0 {
        cos_i // arriving from air: the angle of arrival is the larger one
    } else {
        let sin2_t = eta * eta * (1.0 - cos_i * cos_i);
        if sin2_t >= 1.0 {
            return 1.0;
        }
        (1.0 - sin2_t).sqrt()
    };
    let m = 1.0 - cos;
    r0 + (1.0 - r0) * m * m * m * m * m
}
// ANCHOR_END: schlick
