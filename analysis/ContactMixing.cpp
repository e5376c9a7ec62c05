#include "analysis/ContactMixing.hpp"

#include "analysis/SegregationIndex.hpp"

#include <limits>
#include <unordered_map>

namespace tumble::analysis {

ContactMixing contact_mixing(const Snapshot& s) {
  ContactMixing m;
  const double p = whole_bed_fraction(s);
  m.random_share = 2 * p * (1 - p);
  std::unordered_map<std::int64_t, int> cls;
  cls.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) cls[s.id[i]] = s.cls[i];
  long unlike = 0;
  for (const auto& [a, b] : s.contacts) {
    const auto ia = cls.find(a), ib = cls.find(b);
    if (ia == cls.end() || ib == cls.end()) continue;
    ++m.contacts;
    unlike += (ia->second != ib->second);
  }
  m.unlike_share = m.contacts ? static_cast<double>(unlike) / m.contacts
                              : std::numeric_limits<double>::quiet_NaN();
  return m;
}

}  // namespace tumble::analysis
