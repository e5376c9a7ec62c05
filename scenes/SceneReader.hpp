#pragma once
// Scene files (YAML, docs/scene-format.md) -> Scene. Unknown keys and bad values are
// rejected with InputError naming the file, the line, the key and the allowed range.
// Paths in a scene are relative to the scene file.
#include "scenes/SceneSettings.hpp"

#include <string>

namespace tumble {

Scene read_scene(const std::string& path);

// The same from text; base_dir resolves relative paths, file names the text in errors.
Scene parse_scene(const std::string& text, const std::string& file, const std::string& base_dir);

}  // namespace tumble
