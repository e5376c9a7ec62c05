#pragma once
// Bead state, struct of arrays. Hot data (position, velocity, spin, force, torque) is apart
// from per-bead constants and from cold data (id, class, first wall-contact time).
// Frame: the lab frame of Snapshot.hpp (drum axis z, front panel at +depth/2, gravity -y).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace tumble {

struct BeadSpec {
  std::int64_t id = 0;
  int cls = 0;            // bead class (index into the scene's classes)
  int material = 0;       // material index
  double radius_m = 0;    // m
  double density_kg_m3 = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
  Eigen::Vector3d spin = Eigen::Vector3d::Zero();      // rad/s
  bool spin_locked = false;  // the bead cannot rotate (tests, clumps later)
};

struct BeadState {
  // hot
  std::vector<Eigen::Vector3d> x;       // position, m
  std::vector<Eigen::Vector3d> v;       // velocity, m/s
  std::vector<Eigen::Vector3d> w;       // spin, rad/s
  std::vector<Eigen::Vector3d> force;   // N, total incl. gravity
  std::vector<Eigen::Vector3d> torque;  // N m
  // constants
  std::vector<double> radius;       // m
  std::vector<double> mass;         // kg
  std::vector<double> inv_mass;     // 1/kg
  std::vector<double> inv_inertia;  // 1/(kg m^2), I = 2/5 m R^2; 0 when spin is locked
  std::vector<int> material;
  // cold
  std::vector<std::int64_t> id;
  std::vector<int> cls;
  std::vector<double> first_wall_contact_s;  // s, NaN until the first peripheral-wall contact

  std::size_t size() const { return x.size(); }
  void add(const BeadSpec& b);
  // Keeps the beads with keep[i] true, in order; returns old index -> new index (-1 removed).
  std::vector<int> compact(const std::vector<std::uint8_t>& keep);
  // Reorders the beads: bead order[k] moves to index k (order is a permutation).
  void permute(const std::vector<int>& order);
};

}  // namespace tumble
