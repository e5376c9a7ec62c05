#pragma once
// Reader for LAMMPS / LIGGGHTS custom text dumps (dump custom ... id type radius x y z ...):
// ITEM: TIMESTEP, optional ITEM: TIME, ITEM: NUMBER OF ATOMS, ITEM: BOX BOUNDS (orthogonal or
// triclinic), ITEM: ATOMS with any column order; many timesteps per file. Columns used:
// id, type (required); x y z, or xu yu zu, or xs ys zs (scaled by the box); radius or
// diameter (optional, else from the class); vx vy vz, omegax omegay omegaz (optional).
// Others are ignored. Class from type (ForeignSettings::classes).
#include "analysis/RawFrame.hpp"

#include <string>
#include <vector>

namespace tumble::analysis {

bool looks_like_lammps_dump(const std::string& path);   // first line starts "ITEM:"

std::vector<RawFrame> read_lammps_frames(const std::string& path);   // InputError file:line

std::vector<Snapshot> read_lammps_dump(const std::string& path, const ForeignSettings& settings);

}  // namespace tumble::analysis
