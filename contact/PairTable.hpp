#pragma once
// Material-pair properties (friction, restitution, rolling friction): they belong to the
// *pair*, not to either material (CONTACT.md; Table 3 of the paper has this shape).
#include <cstddef>
#include <optional>
#include <vector>

namespace tumble {

struct PairProperties {
  double sliding_friction = 0;  // mu_s, 1, >= 0
  double restitution = 0.5;     // e, 1, in (0, 1]
  double rolling_friction = 0;  // mu_r, 1, >= 0
};

// A symmetric table over material indices. Entries are optional until set; the scene
// reader checks that every pair that can touch has one.
class PairTable {
 public:
  explicit PairTable(std::size_t materials = 0) : n_(materials), cells_(materials * materials) {}
  std::size_t materials() const { return n_; }
  void set(std::size_t a, std::size_t b, const PairProperties& p) {
    cells_[a * n_ + b] = p;
    cells_[b * n_ + a] = p;
  }
  bool has(std::size_t a, std::size_t b) const { return cells_[a * n_ + b].has_value(); }
  const PairProperties& get(std::size_t a, std::size_t b) const { return *cells_[a * n_ + b]; }

 private:
  std::size_t n_;
  std::vector<std::optional<PairProperties>> cells_;
};

}  // namespace tumble
