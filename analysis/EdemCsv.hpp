#pragma once
// Reader for an EDEM CSV export: one row per bead and time, columns named by the export; which
// header holds which quantity comes from ForeignSettings::edem (settings file, key edem).
// Rows are grouped into frames by the time column (rows of one time need not be adjacent);
// without a time column the file is one frame. Quoted fields ("Position X") are unquoted.
#include "analysis/RawFrame.hpp"

#include <string>
#include <vector>

namespace tumble::analysis {

std::vector<RawFrame> read_edem_frames(const std::string& path, const EdemColumns& columns);

std::vector<Snapshot> read_edem_csv(const std::string& path, const ForeignSettings& settings);

}  // namespace tumble::analysis
