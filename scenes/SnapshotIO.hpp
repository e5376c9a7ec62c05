#pragma once
// Reading and writing snapshot files (format: docs/snapshot-format.md) and ParaView VTK files.
// Writes go to a temporary file that is flushed and renamed, so a crash never leaves a torn file.
#include "scenes/Snapshot.hpp"

#include <string>

namespace tumble {

void write_snapshot(const Snapshot& s, const std::string& path);
Snapshot read_snapshot(const std::string& path);   // throws InputError naming file and line
void write_snapshot_vtk(const Snapshot& s, const std::string& path);

// Writes text to path atomically (temporary file in the same folder, fsync, rename).
// Throws std::runtime_error naming the path on any failure.
void write_file_atomic(const std::string& path, const std::string& text);

std::string colour_to_hex(const std::array<std::uint8_t, 3>& c);
bool parse_hex_colour(const std::string& text, std::array<std::uint8_t, 3>& out);

}  // namespace tumble
