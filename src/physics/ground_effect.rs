//! A wing with endplates in extreme ground effect (gap below about a tenth of the chord):
//! Rozhdestvensky's (2000) one-dimensional channel-flow theory as paper 001 uses it for the tunnel of
//! a racing catamaran (eqs. 12-13): the air under the wing is a channel whose height varies along
//! the chord, with leakage through the gaps under the endplates.

/// The channel flow's integrals, from the trailing edge (xi = 0) forward to the leading edge.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelFlow {
    /// `int_0^c p dxi` (N/m): the normal force per unit span.
    pub pressure_integral: f64,
    /// `int_0^c p xi dxi` (N): its moment about the trailing edge, per unit span.
    pub pressure_moment: f64,
    /// Air speed (m/s, aft positive) entering under the leading edge.
    pub inlet_velocity: f64,
    /// Gap (m) at the leading edge.
    pub inlet_gap: f64,
    /// Pressure (Pa) just inside the leading edge.
    pub inlet_pressure: f64,
}

/// Rate of change of the aft volume flux per unit span `Q = -h u_s` along the chord, paper 001 eq.
/// (12): `dQ/dxi = (2 kappa h_e / l) sign(U^2 - w^2) sqrt(|U^2 - w^2|)` with `w = Q/h` the local
/// channel speed: outflow under the endplates where the channel pressure is above ambient, inflow
/// where below (reading A.3). `kappa` is the gaps' discharge coefficient.
pub fn leakage_rate(u: f64, w: f64, endplate_gap: f64, span: f64, kappa: f64) -> f64 {
    let d = u * u - w * w;
    2.0 * kappa * endplate_gap / span * d.signum() * d.abs().sqrt()
}

/// Bernoulli's pressure under the wing, paper 001 eq. (13): `p = 0.5 rho (U^2 - w^2)`.
pub fn channel_pressure(rho: f64, u: f64, w: f64) -> f64 {
    0.5 * rho * (u * u - w * w)
}

/// Integrates eq. (12) from `start` (0: the trailing edge, where the air leaves at ambient pressure:
/// `w = U`, the condition printed as `u_s(0) = -U`) to the leading edge at `chord`, by the
/// classical Runge-Kutta method in `steps` steps, with the gap `gap(xi)` under the wing and the gap
/// `endplate_gap(xi) >= 0` under each endplate. `u` is the air speed relative to the wing. The flux
/// starts at `gap(start) U`: where the wing's trailing edge is in the water, `start` is the end of
/// its wetted length, the gap there is 0 and so is the flux (the tunnel is blocked; the pressure
/// is stagnation, less what leaks under the endplates).
#[allow(clippy::too_many_arguments)]
pub fn channel_flow(
    rho: f64,
    u: f64,
    chord: f64,
    span: f64,
    kappa: f64,
    steps: usize,
    start: f64,
    gap: &dyn Fn(f64) -> f64,
    endplate_gap: &dyn Fn(f64) -> f64,
) -> ChannelFlow {
    let steps = steps.max(2);
    let start = start.clamp(0.0, chord);
    let dx = (chord - start) / steps as f64;
    // Local channel speed; where the gap closes (a wetted trailing edge) the flux is 0 too and the
    // air is at rest.
    let speed = |xi: f64, q: f64| {
        let h = gap(xi);
        if h > 0.0 {
            q / h
        } else {
            0.0
        }
    };
    let rate = |xi: f64, q: f64| leakage_rate(u, speed(xi, q), endplate_gap(xi), span, kappa);
    let mut q = gap(start).max(0.0) * u;
    let pressure = |xi: f64, q: f64| channel_pressure(rho, u, speed(xi, q));
    // Simpson's rule over each Runge-Kutta step (end and mid points).
    let (mut int_p, mut int_pm) = (0.0, 0.0);
    let mut p0 = pressure(start, q);
    for k in 0..steps {
        let xi = start + k as f64 * dx;
        let k1 = rate(xi, q);
        let k2 = rate(xi + 0.5 * dx, q + 0.5 * dx * k1);
        let k3 = rate(xi + 0.5 * dx, q + 0.5 * dx * k2);
        let k4 = rate(xi + dx, q + dx * k3);
        let q1 = q + dx / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        // Cubic Hermite value at the midpoint for the quadrature.
        let q_mid = 0.5 * (q + q1) + dx / 8.0 * (k1 - rate(xi + dx, q1));
        q = q1;
        let pm = pressure(xi + 0.5 * dx, q_mid);
        let p1 = pressure(xi + dx, q);
        int_p += dx / 6.0 * (p0 + 4.0 * pm + p1);
        int_pm += dx / 6.0 * (p0 * xi + 4.0 * pm * (xi + 0.5 * dx) + p1 * (xi + dx));
        p0 = p1;
    }
    let h_le = gap(chord);
    ChannelFlow {
        pressure_integral: int_p,
        pressure_moment: int_pm,
        inlet_velocity: speed(chord, q),
        inlet_gap: h_le,
        inlet_pressure: p0,
    }
}

/// Leading-edge suction (N) of the channel inlet, acting forward along the wing: the momentum the
/// air loses as it slows from `U` to the inlet speed `w_le` over the inlet gap,
/// `k_s 0.5 rho l h_le (U - w_le)^2` (reading A.3; `k_s` in 0..1, paper 001 adds "leading edge
/// suction" after Rozhdestvensky 2000 without a formula).
pub fn leading_edge_suction(rho: f64, u: f64, w_le: f64, h_le: f64, span: f64, k_s: f64) -> f64 {
    k_s * 0.5 * rho * span * h_le * (u - w_le) * (u - w_le)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sealed_channel_keeps_its_flux_and_pressure_follows_the_area_rule() {
        // No leakage: Q = h_te U all along, w = U h_te / h, p = 0.5 rho U^2 (1 - (h_te/h)^2).
        let (rho, u, c) = (1.225, 50.0, 7.77);
        let gap = |xi: f64| 0.2 + 0.1 * xi;
        let f = channel_flow(rho, u, c, 2.27, 1.0, 200, 0.0, &gap, &|_| 0.0);
        assert!((f.inlet_velocity - u * 0.2 / gap(c)).abs() < 1e-9);
        // Closed form: int (1 - 0.04/h^2) dxi = c - 0.04 (1/0.2 - 1/h_le)/0.1.
        let exact = 0.5 * rho * u * u * (c - 0.04 * (1.0 / 0.2 - 1.0 / gap(c)) / 0.1);
        assert!(
            (f.pressure_integral / exact - 1.0).abs() < 1e-6,
            "{} {exact}",
            f.pressure_integral
        );
    }

    #[test]
    fn leakage_lowers_the_pressure_and_never_overshoots_stagnation() {
        let (rho, u, c) = (1.225, 50.0, 7.77);
        let gap = |xi: f64| 0.2 + 0.1 * xi;
        let sealed = channel_flow(rho, u, c, 2.27, 1.0, 200, 0.0, &gap, &|_| 0.0);
        let leaky = channel_flow(rho, u, c, 2.27, 1.0, 200, 0.0, &gap, &|xi| 0.02 * xi);
        assert!(leaky.pressure_integral < sealed.pressure_integral);
        assert!(leaky.pressure_integral > 0.0);
        assert!(sealed.pressure_integral < 0.5 * rho * u * u * c);
        // More leakage, less lift, monotonically.
        let leakier = channel_flow(rho, u, c, 2.27, 1.0, 200, 0.0, &gap, &|xi| 0.05 * xi);
        assert!(leakier.pressure_integral < leaky.pressure_integral);
    }

    #[test]
    fn a_blocked_sealed_channel_is_at_stagnation_pressure() {
        let (rho, u, c) = (1.225, 40.0, 7.77);
        let gap = |xi: f64| (xi - 1.0) * 0.1;
        let f = channel_flow(rho, u, c, 2.27, 1.0, 100, 1.0, &gap, &|_| 0.0);
        let q = 0.5 * rho * u * u;
        assert!((f.pressure_integral / (q * (c - 1.0)) - 1.0).abs() < 1e-12);
        // ... and leakage lowers it.
        let g = channel_flow(rho, u, c, 2.27, 1.0, 100, 1.0, &gap, &|xi| 0.02 * xi);
        assert!(g.pressure_integral < f.pressure_integral * 0.99);
    }

    #[test]
    fn pressure_vanishes_at_the_trailing_edge() {
        assert_eq!(channel_pressure(1.2, 30.0, 30.0), 0.0);
        assert_eq!(leakage_rate(30.0, 30.0, 0.1, 2.0, 1.0), 0.0);
        assert!(leakage_rate(30.0, 10.0, 0.1, 2.0, 1.0) > 0.0);
        assert!(leakage_rate(30.0, 40.0, 0.1, 2.0, 1.0) < 0.0);
    }
}
