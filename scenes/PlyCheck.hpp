#pragma once
// A PLY file is checked before assimp reads it, since assimp's PLY reader blocks for ever on
// some malformed headers and allocates without bound on some bodies (all found by fuzz_mesh):
// - the header: the magic line 'ply', a known format, only vertex / face / edge elements with
//   scalar or list properties of the PLY types, and 'end_header' within 1000 lines;
// - the body: every record of every element is there, and every list (a face's vertex
//   indices) holds at most kMaxPlyListEntries entries. A 274-byte ASCII file whose face claimed
//   2.2e35 indices made assimp grow to 2.2 GB before this check.
// Throws InputError naming the file, the line (ASCII files: header lines and records are one per
// line) and the cause.
#include <string>

namespace tumble {

inline constexpr long long kMaxPlyListEntries = 1000;

void check_ply_file(const std::string& path);

}  // namespace tumble
