#pragma once
// The paper's three layers (Figs. 3, 6, 8): slabs one large-bead diameter thick, against the
// front panel, centred on the mid-plane, against the rear panel. A bead belongs to the layer
// that holds its centre. Boundary rule: each slab is half-open, [z_lo, z_hi), except that the
// front slab also holds z = front panel (z_hi) itself; so a bead exactly on the inner face
// of the front slab (z = depth/2 - thickness) is in the front layer, and one exactly on the
// inner face of the rear slab (z = -depth/2 + thickness) is not in the rear layer.
// Frame: see Snapshot.hpp (front panel at z = +depth/2).
#include "scenes/Snapshot.hpp"

#include <algorithm>
#include <string>

namespace tumble {

enum class Layer { Front, Centre, Rear, Whole };

struct LayerSlab {
  double z_lo = 0;  // m
  double z_hi = 0;  // m
  bool contains(double z) const { return z >= z_lo && (z < z_hi || (z == z_hi && closed_top)); }
  bool closed_top = false;
};

// Thickness of a layer: the largest class diameter of the snapshot (one large-bead diameter).
inline double layer_thickness(const Snapshot& s) {
  double d = 0;
  for (const auto& c : s.classes) d = std::max(d, c.diameter_m);
  return d;
}

inline LayerSlab layer_slab(Layer layer, double depth_m, double thickness_m) {
  const double h = 0.5 * depth_m;
  switch (layer) {
    case Layer::Front: return {h - thickness_m, h, true};
    case Layer::Centre: return {-0.5 * thickness_m, 0.5 * thickness_m, false};
    case Layer::Rear: return {-h, -h + thickness_m, false};
    case Layer::Whole: break;
  }
  return {-h, h, true};
}

inline const char* layer_name(Layer l) {
  switch (l) {
    case Layer::Front: return "front";
    case Layer::Centre: return "centre";
    case Layer::Rear: return "rear";
    case Layer::Whole: return "whole";
  }
  return "?";
}

inline bool parse_layer(const std::string& s, Layer& out) {
  if (s == "front") out = Layer::Front;
  else if (s == "centre" || s == "center") out = Layer::Centre;
  else if (s == "rear") out = Layer::Rear;
  else if (s == "whole") out = Layer::Whole;
  else return false;
  return true;
}

// Default colours (the paper's palette): bi-size small orange, large black; bi-density
// dense CA orange, light PP green.
inline constexpr std::array<std::uint8_t, 3> kOrange{0xe8, 0x73, 0x1c};
inline constexpr std::array<std::uint8_t, 3> kBlack{0x1c, 0x1c, 0x1c};
inline constexpr std::array<std::uint8_t, 3> kGreen{0x2e, 0x9e, 0x3f};

}  // namespace tumble
