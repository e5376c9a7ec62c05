#include "scenes/PlyCheck.hpp"

#include "scenes/InputError.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace tumble {
namespace {

// Byte sizes of the PLY scalar types.
const std::map<std::string, int>& type_sizes() {
  static const std::map<std::string, int> sizes = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  return sizes;
}

struct PlyProperty {
  bool list = false;
  std::string count_type;  // list only
  std::string type;        // the scalar's, or the list entries'
  int count_size = 0;      // bytes of the list count (list only)
  int size = 0;            // bytes of the scalar, or of one list entry
  bool count_signed = false;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;  // ascii | binary_little_endian | binary_big_endian
  std::vector<PlyElement> elements;
  int lines = 0;  // including 'end_header'
};

// The header, line by line: assimp picks its PLY reader by the extension alone, whatever the
// first line says (a '.ply' file starting 'pLy' hung it), and blocks for ever on an element
// line with extra fields, so anything but the vertex / face / edge elements with scalar or
// list properties is refused.
PlyHeader read_header(std::istream& in, const std::string& path) {
  const auto fail = [&](int n, const std::string& why) { throw InputError(path, n, "", "PLY header: " + why); };
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") fail(1, "a PLY file must begin with the line 'ply'");
  PlyHeader h;
  for (int n = 2; n <= 1000; ++n) {
    if (!std::getline(in, line)) fail(n, "the file ends before 'end_header'");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream s(line);
    std::vector<std::string> f;
    for (std::string w; s >> w;) f.push_back(w);
    if (f.empty()) fail(n, "empty header line");
    if (f[0] == "end_header") {
      if (h.format.empty()) fail(n, "no 'format' line before 'end_header'");
      h.lines = n;
      return h;
    }
    if (f[0] == "comment" || f[0] == "obj_info") continue;
    if (f[0] == "format") {
      if (f.size() != 3 || (f[1] != "ascii" && f[1] != "binary_little_endian" && f[1] != "binary_big_endian"))
        fail(n, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      h.format = f[1];
      continue;
    }
    if (f[0] == "element") {
      if (f.size() != 3 || (f[1] != "vertex" && f[1] != "face" && f[1] != "edge"))
        fail(n, "expected 'element vertex|face|edge COUNT', found '" + line.substr(0, 60) + "'");
      if (f[2].find_first_not_of("0123456789") != std::string::npos || f[2].size() > 10)
        fail(n, "element count must be a whole number, found '" + f[2] + "'");
      h.elements.push_back({f[1], std::stoll(f[2]), {}});
      continue;
    }
    if (f[0] == "property") {
      if (h.elements.empty()) fail(n, "property before any element");
      const auto& types = type_sizes();
      const bool list = f.size() == 5 && f[1] == "list" && types.count(f[2]) && types.count(f[3]);
      const bool scalar = f.size() == 3 && types.count(f[1]);
      if (!list && !scalar) fail(n, "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
      if (list && (f[2] == "float" || f[2] == "float32" || f[2] == "double" || f[2] == "float64"))
        fail(n, "a list's count type must be an integer type, found '" + f[2] + "'");
      PlyProperty p;
      p.list = list;
      p.count_type = list ? f[2] : "";
      p.type = list ? f[3] : f[1];
      p.size = types.at(p.type);
      if (list) {
        p.count_size = types.at(p.count_type);
        p.count_signed = p.count_type == "char" || p.count_type == "int8" || p.count_type == "short" ||
                         p.count_type == "int16" || p.count_type == "int" || p.count_type == "int32";
      }
      h.elements.back().properties.push_back(p);
      continue;
    }
    fail(n, "unknown header line '" + line.substr(0, 60) + "'");
  }
  fail(1000, "no 'end_header' within 1000 lines");
  return h;
}

// A list count read from a binary body (an integer type of 1, 2 or 4 bytes).
long long binary_count(const unsigned char* p, int size, bool is_signed, bool big_endian) {
  std::uint32_t u = 0;
  for (int b = 0; b < size; ++b) u |= static_cast<std::uint32_t>(p[big_endian ? b : size - 1 - b]) << (8 * (size - 1 - b));
  if (!is_signed) return static_cast<long long>(u);
  if (size == 1) return static_cast<std::int8_t>(u);
  if (size == 2) return static_cast<std::int16_t>(u);
  return static_cast<std::int32_t>(u);
}

}  // namespace

void check_ply_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const PlyHeader h = read_header(in, path);
  const auto list_too_long = [&](int line, const PlyElement& e, long long record, const std::string& count) {
    throw InputError(path, line, "",
                     "PLY body: " + e.name + " " + std::to_string(record) + " lists " + count +
                         " entries; a list holds 0 to " + std::to_string(kMaxPlyListEntries));
  };
  if (h.format == "ascii") {
    // One record per line.
    int line = h.lines;
    std::string text;
    for (const PlyElement& e : h.elements)
      for (long long r = 0; r < e.count; ++r) {
        ++line;
        if (!std::getline(in, text))
          throw InputError(path, line, "", "PLY body: the file ends before " + e.name + " " + std::to_string(r) +
                                               " (the header promises " + std::to_string(e.count) + ")");
        std::istringstream s(text);
        for (const PlyProperty& p : e.properties) {
          std::string value;
          if (!(s >> value))
            throw InputError(path, line, "", "PLY body: " + e.name + " " + std::to_string(r) + " has too few values");
          if (!p.list) continue;
          if (value.find_first_not_of("0123456789") != std::string::npos)
            throw InputError(path, line, "", "PLY body: " + e.name + " " + std::to_string(r) +
                                                 ": a list count must be a whole number, found '" +
                                                 value.substr(0, 20) + "'");
          const long long count = value.size() > 6 ? kMaxPlyListEntries + 1 : std::stoll(value);
          if (count > kMaxPlyListEntries)
            list_too_long(line, e, r, value.substr(0, 20) + (value.size() > 20 ? "..." : ""));
          for (long long k = 0; k < count; ++k)
            if (!(s >> value))
              throw InputError(path, line, "", "PLY body: " + e.name + " " + std::to_string(r) + " lists " +
                                                   std::to_string(count) + " entries but holds fewer");
        }
      }
    return;
  }
  // Binary: walk the records' bytes.
  const bool big = h.format == "binary_big_endian";
  const std::vector<char> body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* bytes = reinterpret_cast<const unsigned char*>(body.data());
  std::size_t at = 0;
  const auto ends = [&](const PlyElement& e, long long r) {
    throw InputError(path, 0, "", "PLY body: the file ends inside " + e.name + " " + std::to_string(r) +
                                      " (the header promises " + std::to_string(e.count) + ")");
  };
  for (const PlyElement& e : h.elements)
    for (long long r = 0; r < e.count; ++r)
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          at += static_cast<std::size_t>(p.size);
          if (at > body.size()) ends(e, r);
          continue;
        }
        const std::size_t count_size = static_cast<std::size_t>(p.count_size);
        if (at + count_size > body.size()) ends(e, r);
        const long long count = binary_count(bytes + at, p.count_size, p.count_signed, big);
        at += count_size;
        if (count < 0 || count > kMaxPlyListEntries) list_too_long(0, e, r, std::to_string(count));
        at += static_cast<std::size_t>(count) * static_cast<std::size_t>(p.size);
        if (at > body.size()) ends(e, r);
      }
}

}  // namespace tumble
