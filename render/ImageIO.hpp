#pragma once
// PNG through libpng (8-bit RGB, tEXt chunks for provenance) and optional JPEG (libjpeg, when
// the build found it: jpeg_available()).
#include "render/Image.hpp"

#include <string>
#include <utility>
#include <vector>

namespace tumble::render {

using TextChunks = std::vector<std::pair<std::string, std::string>>;  // keyword (1-79 Latin-1 chars), text

// Writes atomically (temporary file + rename). Throws std::runtime_error naming the path.
void write_png(const Image& img, const std::string& path, const TextChunks& text = {});
// Reads an 8-bit RGB or RGBA PNG (alpha dropped); fills text with its tEXt chunks if given.
Image read_png(const std::string& path, TextChunks* text = nullptr);

bool jpeg_available();
// quality 1..100. Throws std::runtime_error if !jpeg_available() or on failure.
void write_jpeg(const Image& img, const std::string& path, int quality);
}  // namespace tumble::render
