#pragma once
// The PNG tEXt chunks every Tumble image carries: time, layer, scene, Tumble version.
#include "render/ImageIO.hpp"
#include "scenes/Snapshot.hpp"

#include <cstdio>
#include <string>

namespace tumble::render {

inline TextChunks image_text(const Snapshot& s, const std::string& layer, const std::string& style) {
  auto num = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return std::string(b);
  };
  return {{"Title", s.scene_name + " " + layer + " t=" + num(s.time_s) + " s"},
          {"Software", "Tumble " TUMBLE_VERSION},
          {"tumble_version", TUMBLE_VERSION},
          {"scene", s.scene_name},
          {"time_s", num(s.time_s)},
          {"rotation_time_s", num(s.rotation_time_s)},
          {"step", std::to_string(s.step)},
          {"layer", layer},
          {"style", style}};
}

}  // namespace tumble::render
