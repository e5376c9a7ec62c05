#pragma once
// A scene as settings structs, with units: what a scene file (docs/scene-format.md) says,
// validated. The scene reader fills it; build_world turns it into an engine World.
#include "contact/ContactModel.hpp"
#include "contact/Material.hpp"
#include "contact/PairTable.hpp"
#include "engine/BeadSkins.hpp"
#include "scenes/DrumMeshGenerator.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tumble {

struct WallMaterials {       // material names per wall body (paper: steel, glass, steel, steel)
  std::string shell = "steel";
  std::string front = "glass";
  std::string rear = "steel";
  std::string baffles = "steel";
};

struct DrumFiles {           // meshes from files (paths already resolved against the scene)
  std::string shell, front, rear, baffles;  // baffles may be empty
  double metres_per_unit = 0.001;           // files in mm by default
};

struct DrumSettings {
  std::optional<DrumMeshSettings> generate;  // generated meshes, or
  std::optional<DrumFiles> files;            // meshes from files
  WallMaterials materials;
  // Derived at set-up (from the generator or the loaded shell): for containment, snapshots.
  double inner_diameter_m = 0;
  double depth_m = 0;
  int baffles = 0;
  double baffle_height_m = 0;
  double baffle_thickness_m = 0;
};

struct BeadClass {
  std::string name;
  double diameter_m = 0;          // m, nominal (mean) diameter
  double diameter_spread = 0;     // 1: diameters uniform in d (1 +- spread), in [0, 0.5)
  std::string material;
  std::array<std::uint8_t, 3> colour{};
};

enum class InitialState { Mixed, SideBySide };

struct FillSettings {
  // Either a fill ratio (bed volume over drum volume, at a packing fraction, split between
  // the classes by solid volume), or exact counts per class (the paper's Table 1).
  std::optional<double> ratio;           // 1, in (0, 0.6]
  double packing = 0.6;                  // 1, solid fraction of the bed, in (0, 0.74]
  std::vector<double> volume_shares;     // per class, sums to 1; empty = equal shares
  std::vector<std::int64_t> counts;      // per class; used when ratio is not given
  InitialState initial = InitialState::Mixed;
  double lattice_spacing = 1.05;         // 1: insertion lattice spacing over the largest diameter
  // Or the beads of a Tumble snapshot file (resolved path; empty: the lattice above): their
  // classes (by name), radii, positions, velocities and spins are the start, e.g. a bed settled
  // once for many runs, or another code's start converted to a snapshot. counts are then the
  // snapshot's beads per class.
  std::string from_snapshot;
};

struct SettlingSettings {
  double max_time_s = 2.0;                // s
  double min_time_s = 0.1;                // s
  double kinetic_energy_per_bead_j = 1e-9;  // J: settled when mean KE per bead is below
  double gravity_ramp_s = 0;  // s: gravity grows linearly from 0 over this time while settling,
                              // for a gentler compaction of tall beds of soft beads; 0 = at once
};

struct RotationSettings {
  double speed_rpm = 3;   // rev/min, > 0 counter-clockwise seen from the front
  double ramp_s = 0;      // s
  // Drop the bead-wall contact histories (tangential and rolling springs) once, when the
  // rotation starts, as a LIGGGHTS deck does that re-creates its wall fixes at that moment
  // (bench/peers/README.md, difference 3). Off: the settled bed keeps them.
  bool reset_wall_history = false;
};

struct TimeStepSettings {
  double rayleigh_fraction = 0.4;       // 1
  std::optional<double> fixed_s;        // s: a fixed step instead
  bool force = false;                   // accept a fixed step above the Rayleigh bound
  // 1: cut the step whenever the contact stability bound (dt omega_max / 2 over the present
  // contacts, engine/ContactStability.hpp) exceeds this, checked every 0.01 s of simulated
  // time while settling and rotating; the step is never raised again. None: the step is fixed.
  std::optional<double> stability_limit;
};

struct DurationSettings {
  std::optional<double> revolutions;  // of the drum after the rotation starts
  std::optional<double> seconds;      // s of rotation
};

struct OutputSettings {
  double snapshot_interval_s = 1.0;     // s of simulated time
  double timeseries_interval_s = 0.05;  // s
  bool vtk = true;
  bool contacts = true;                 // bead-bead contact list in snapshots
  std::optional<double> checkpoint_interval_s;  // s of simulated time between checkpoints (none: by wall time only)
  double checkpoint_wall_interval_s = 600;      // s of wall-clock time between checkpoints
};

struct Scene {
  std::string file;                  // the scene file
  std::string name;
  std::vector<Material> materials;
  PairTable pairs;
  ContactModel model;
  DrumSettings drum;
  std::vector<BeadClass> classes;
  int index_class = 0;
  FillSettings fill;
  SettlingSettings settling;
  RotationSettings rotation;
  TimeStepSettings time_step;
  DurationSettings duration;
  OutputSettings output;
  double skin_m = 3e-4;              // m, Verlet skin (not used with per-bead skins)
  PerBeadSkinSettings per_bead_skin;  // skin_per_bead: each bead's skin from its speed
  // 1: the run stops (StepProblem::ExcessiveOverlap) once an overlap exceeds this fraction of
  // the smaller diameter. A pour of soft beads can reach 5 % by impact alone (the paper bed
  // at 0.9 m/s, docs/reliability.md), so a scene may raise it; above about 10 % Hertz's law no
  // longer describes the contact.
  double max_overlap_ratio = 0.05;
  std::uint64_t seed = 1;
  int reorder_every_rebuilds = 50;  // beads sorted by grid cell at every this many list builds; 0 = never
  int threads = 0;
  std::string resolved_text;         // the scene as read, includes merged (for the run folder)

  int material_index(const std::string& name) const;  // -1 if unknown
  int class_index(const std::string& name) const;     // -1 if unknown
};

}  // namespace tumble
