#pragma once
// A bulk material (bead or wall). Values of ../shared/paper/FACTS.md Table 2.
#include <string>

namespace tumble {

struct Material {
  std::string name;              // e.g. "CA", "steel"
  double density_kg_m3 = 0;      // kg/m^3
  double youngs_modulus_pa = 0;  // Pa
  double poisson_ratio = 0;      // 1, in [0, 0.5)
  double shear_modulus_pa = 0;   // Pa; when not given by the scene, E / (2 (1 + nu))
};

inline double shear_modulus_from(double youngs_pa, double poisson) {
  return youngs_pa / (2.0 * (1.0 + poisson));
}

}  // namespace tumble
