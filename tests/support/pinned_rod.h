#pragma once
// The exact motion of the paper's rigid pendulum before its impact: a solid cylinder
// (mass m, length L, diameter D) pinned at one end, released at rest horizontally.
// With theta the angle below the horizontal,
//     J theta'' = m g (L/2) cos(theta),      J = m (L^2/3 + D^2/16)   (about the pin),
// and energy conservation gives theta'^2 = k sin(theta) with k = m g L / J, hence
//     t(theta) = integral_0^theta d(theta) / sqrt(k sin theta).
// The integrand is singular like theta^-1/2 at the release; the substitution
// theta = u^2 turns it into the smooth
//     t = integral_0^sqrt(theta) 2 / sqrt(k sin(u^2)/u^2) du,
// integrated by 30-point Gauss-Legendre (Boost.Math): the integrand is analytic and
// nearly constant on [0, sqrt(pi/2)], so that rule is exact to rounding (an adaptive
// rule cannot certify 1e-15 on such a flat function and recurses to its depth limit).  theta(t) inverts t(theta) by
// Newton's method (dt/dtheta = 1/sqrt(k sin theta) is known exactly).  The tests check
// this closed form against an RK4 solution of the ODE (tests/support/ode_rk4.h).
//
// The model frame of the paper (Fig. 5): x down, y right, z out of the screen; the pin at
// the origin; the rod starts along +y and falls towards +x (a negative rotation about z).

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <boost/math/quadrature/gauss.hpp>

namespace bondsim::testing {

struct PinnedRod {
  double m = 1.0;        // kg
  double L = 1.0;        // m
  double D = 0.02184;    // m
  double g = 9.81;       // m/s^2

  double inertia_about_pin() const { return m * (L * L / 3.0 + D * D / 16.0); }
  double k() const { return m * g * L / inertia_about_pin(); }

  // theta'' as a function of theta (the ODE's right-hand side).
  double angular_acceleration(double theta) const {
    return m * g * (L / 2.0) * std::cos(theta) / inertia_about_pin();
  }
  // theta' at angle theta (>= 0), from energy.
  double angular_velocity(double theta) const { return std::sqrt(k() * std::sin(theta)); }

  // Time to fall from the horizontal to theta, 0 <= theta <= pi/2.
  double time_to_angle(double theta) const {
    if (!(theta >= 0.0 && theta <= std::numbers::pi / 2.0))
      throw std::domain_error("PinnedRod::time_to_angle: theta outside [0, pi/2]");
    if (theta == 0.0) return 0.0;
    const double kk = k();
    auto integrand = [kk](double u) {
      const double s = u * u;
      // sin(s)/s, accurate for small s too (nodes never sit at u = 0, but be safe).
      const double sinc = s < 1e-4 ? 1.0 - s * s / 6.0 : std::sin(s) / s;
      return 2.0 / std::sqrt(kk * sinc);
    };
    return boost::math::quadrature::gauss<double, 30>::integrate(integrand, 0.0, std::sqrt(theta));
  }

  // theta at time t (up to the time the rod reaches the vertical).
  double angle_at(double t) const {
    if (t <= 0.0) return 0.0;
    if (t >= time_to_angle(std::numbers::pi / 2.0))
      throw std::domain_error("PinnedRod::angle_at: t beyond the quarter swing");
    // Start from the small-angle solution theta ~ (g-ish) t^2 / 2 scaled: theta'' ~ k/2
    // near the release, so theta ~ k t^2 / 4; Newton on t(theta) - t = 0.
    double theta = std::min(k() * t * t / 4.0, std::numbers::pi / 2.0 - 1e-9);
    for (int it = 0; it < 100; ++it) {
      const double f = time_to_angle(theta) - t;
      const double step = f * angular_velocity(theta);  // f / (dt/dtheta)
      double next = theta - step;
      if (next <= 0.0) next = 0.5 * theta;
      if (next > std::numbers::pi / 2.0) next = 0.5 * (theta + std::numbers::pi / 2.0);
      if (std::abs(next - theta) <= 1e-15 * std::max(1.0, theta)) return next;
      theta = next;
    }
    return theta;
  }

  // First contact with the ground plane x = ground_x, for the point on the rod axis at
  // the tip (rim = false: L sin theta = ground_x) or the lowest point of the rim of the
  // tip's end face (rim = true: L sin theta + (D/2) cos theta = ground_x).
  double contact_angle(double ground_x, bool rim) const {
    if (!rim) return std::asin(ground_x / L);
    // Solve by bisection on [0, pi/2]: the left side grows monotonically there while
    // tan(theta) > D/(2L), and starts at D/2 < ground_x.
    double lo = 0.0, hi = std::numbers::pi / 2.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double x = L * std::sin(mid) + 0.5 * D * std::cos(mid);
      (x < ground_x ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double contact_time(double ground_x, bool rim) const {
    return time_to_angle(contact_angle(ground_x, rim));
  }

  // Energies with the pin as the zero of potential energy (x down: V = -m g x_com).
  double kinetic_energy(double theta_dot) const {
    return 0.5 * inertia_about_pin() * theta_dot * theta_dot;
  }
  double potential_energy(double theta) const { return -m * g * (L / 2.0) * std::sin(theta); }
};

}  // namespace bondsim::testing
