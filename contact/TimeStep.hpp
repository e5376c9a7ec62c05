#pragma once
// Time-step bounds (CONTACT.md "Time step").
#include <cmath>

namespace tumble {

// Rayleigh time step of a bead: T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), s.
inline double rayleigh_time_step(double radius_m, double density_kg_m3, double shear_modulus_pa,
                                 double poisson_ratio) {
  return M_PI * radius_m * std::sqrt(density_kg_m3 / shear_modulus_pa) /
         (0.1631 * poisson_ratio + 0.8766);
}

// Hertz contact duration for e -> 1: t_c = 2.87 (m*^2 / (R* E*^2 v0))^(1/5), s.
inline double hertz_contact_time(double mass_star, double radius_star, double youngs_star,
                                 double impact_speed) {
  return 2.87 * std::pow(mass_star * mass_star / (radius_star * youngs_star * youngs_star * impact_speed), 0.2);
}

}  // namespace tumble
