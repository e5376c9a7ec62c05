// World::contact_stability: the Gershgorin bound of ContactStability.hpp over the contacts
// at the present positions, found in the candidate lists (serial, deterministic; called with
// the diagnostics, so it needs nothing that a checkpoint does not hold).
#include "engine/ContactStability.hpp"
#include "contact/EffectiveProperties.hpp"
#include "engine/World.hpp"

#include <cmath>
#include <vector>

namespace tumble {

ContactStability World::contact_stability() const {
  const auto& b = beads_;
  const std::size_t n = b.size();
  std::vector<double> stiffness(n, 0.0);  // S_i, N/m
  // S_n + S_t (1 + m r^2 / I) of one contact, as seen by bead i with lever arm r.
  const auto share = [&](std::size_t i, double normal, double tangential, double arm) {
    const double mobility = b.inv_inertia[i] > 0 ? 1.0 + b.mass[i] * arm * arm * b.inv_inertia[i] : 1.0;
    stiffness[i] += normal + tangential * mobility;
  };
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const auto [i, j] = pairs_.pair[k];
    const double overlap = b.radius[i] + b.radius[j] - (b.x[i] - b.x[j]).norm();
    if (!(overlap > 0)) continue;
    const ContactConstants& c = coefficients(b.material[i], b.material[j]);
    const double normal = 2.0 * c.youngs_star * std::sqrt(effective_radius(b.radius[i], b.radius[j]) * overlap);
    const double tangential = c.tangential_stiffness_ratio * normal;
    share(i, normal, tangential, b.radius[i] - 0.5 * overlap);
    share(j, normal, tangential, b.radius[j] - 0.5 * overlap);
  }
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const auto [i, body] = walls_.pair[k];
    const ContactConstants& c = coefficients(b.material[i], wall_bodies_[body].material);
    WallHits hits;  // the force stage's query: the candidate's triangles
    const int tri0 = walls_.triangle_start[k];
    finder_->wall_contacts(body, b.x[i], b.radius[i], walls_.triangles.data() + tri0,
                           walls_.triangle_start[k + 1] - tri0, hits);
    for (int h = 0; h < hits.count; ++h) {
      const double overlap = hits.hit[h].overlap;
      if (!(overlap > 0)) continue;
      const double normal = 2.0 * c.youngs_star * std::sqrt(b.radius[i] * overlap);
      share(i, normal, c.tangential_stiffness_ratio * normal, b.radius[i] - overlap);
    }
  }
  ContactStability out;
  double worst = 0;  // max 2 S_i / m_i, 1/s^2
  for (std::size_t i = 0; i < n; ++i) {
    const double omega2 = 2.0 * stiffness[i] * b.inv_mass[i];
    if (omega2 > worst) {
      worst = omega2;
      out.bead_id = b.id[i];
    }
  }
  if (worst > 0) {
    const double omega = std::sqrt(worst);
    out.bound = settings_.time_step_s * omega / 2.0;
    out.step_limit_s = 2.0 / omega;
  }
  return out;
}

}  // namespace tumble
