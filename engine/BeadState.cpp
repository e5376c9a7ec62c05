#include "engine/BeadState.hpp"

#include <cmath>

namespace tumble {

void BeadState::add(const BeadSpec& b) {
  x.push_back(b.position);
  v.push_back(b.velocity);
  w.push_back(b.spin);
  force.push_back(Eigen::Vector3d::Zero());
  torque.push_back(Eigen::Vector3d::Zero());
  radius.push_back(b.radius_m);
  const double m = b.density_kg_m3 * 4.0 / 3.0 * M_PI * b.radius_m * b.radius_m * b.radius_m;
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(b.spin_locked ? 0.0 : 1.0 / (0.4 * m * b.radius_m * b.radius_m));
  material.push_back(b.material);
  id.push_back(b.id);
  cls.push_back(b.cls);
  first_wall_contact_s.push_back(std::numeric_limits<double>::quiet_NaN());
}

namespace {
template <class T>
void keep_only(std::vector<T>& a, const std::vector<std::uint8_t>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (keep[i]) a[k++] = a[i];
  a.resize(k);
}
template <class T>
void gather(std::vector<T>& a, const std::vector<int>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}

}  // namespace

void BeadState::permute(const std::vector<int>& order) {
  gather(x, order); gather(v, order); gather(w, order);
  gather(force, order); gather(torque, order);
  gather(radius, order); gather(mass, order); gather(inv_mass, order);
  gather(inv_inertia, order); gather(material, order);
  gather(id, order); gather(cls, order); gather(first_wall_contact_s, order);
}

std::vector<int> BeadState::compact(const std::vector<std::uint8_t>& keep) {
  std::vector<int> map(size(), -1);
  int k = 0;
  for (std::size_t i = 0; i < size(); ++i)
    if (keep[i]) map[i] = k++;
  keep_only(x, keep); keep_only(v, keep); keep_only(w, keep);
  keep_only(force, keep); keep_only(torque, keep);
  keep_only(radius, keep); keep_only(mass, keep); keep_only(inv_mass, keep);
  keep_only(inv_inertia, keep); keep_only(material, keep);
  keep_only(id, keep); keep_only(cls, keep); keep_only(first_wall_contact_s, keep);
  return map;
}

}  // namespace tumble
