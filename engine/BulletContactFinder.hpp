#pragma once
// The single Bullet adapter (nothing else includes Bullet). Bullet only finds candidate
// contacts; the engine computes forces in double precision from its own geometry.
//
// - Broadphase (btDbvtBroadphase) as a Verlet-list builder: every bead's AABB is fattened by
//   skin/2, every wall body's by skin/2, and the candidate pairs are copied into flat lists
//   that the force loop runs over until the next rebuild. The engine rebuilds before the two
//   largest bead moves since the last build, or the largest bead move and the largest move of
//   a wall point, add up to the skin, so no contact is missed (engine/LargestMoves.hpp).
// - Wall bodies: triangle meshes (btBvhTriangleMeshShape, the drum shell and panels) and
//   convex hulls (btConvexHullShape, margin 0, the baffles), kinematic: their transform is
//   set every step.
// - Narrowphase for a bead and a wall body, in the body frame: for meshes, triangles from
//   processAllTriangles with our own closest-point test and feature de-duplication (one
//   contact per face, edge or vertex region; a closest point on flat edges that the centre
//   does not project onto dropped; near-parallel contacts merged), and a candidate whose
//   triangles are one flat patch kept as its plane (engine/FlatPatch.hpp); for hulls,
//   Bullet's GJK (EPA when the centre is inside) narrows the candidates at list builds, and
//   the contact of every step is our exact closest point over the hull's faces.
#include "engine/CellGridPairFinder.hpp"
#include "engine/TriangleMesh.hpp"

#include <Eigen/Geometry>
#include <memory>
#include <utility>
#include <vector>

namespace tumble {

enum class WallShape { TriangleMesh, ConvexHull };

struct WallHit {
  Eigen::Vector3d normal;  // unit, world frame, from the wall towards the bead centre
  Eigen::Vector3d point;   // world frame, on the wall surface, m
  double overlap = 0;      // m, > 0 when touching (radius minus centre distance)
};

// Up to kMaxHits contacts of one bead with one wall body.
struct WallHits {
  static constexpr int kMaxHits = 4;
  WallHit hit[kMaxHits];
  int count = 0;
};

// Bead-wall candidates from a rebuild: (bead, body) sorted, and per candidate the triangles of
// a mesh body near the bead (CSR: triangles[triangle_start[k] .. triangle_start[k + 1])), or
// the one entry flat_patch_entry(t) where they are a flat patch in the plane of triangle t
// (engine/FlatPatch.hpp).
struct WallCandidates {
  std::vector<std::pair<int, int>> pair;
  std::vector<int> triangle_start{0};
  std::vector<int> triangles;
};

// How bead-bead candidates are found. Both give the identical pair list (tested); walls always
// go through Bullet's BVH meshes and convex hulls.
enum class BeadPairMethod {
  CellGrid,         // a cell-grid Verlet builder (engine/CellGridPairFinder), the fast default
  BulletBroadphase  // every bead a proxy in Bullet's DBVT broadphase
};

struct ContactFinderSettings {
  BeadPairMethod bead_pairs = BeadPairMethod::CellGrid;
  double skin_m = 3e-4;             // Verlet skin, m: candidates are kept within this gap
  // Convex hull bodies (baffles) that are closed and convex: the contact geometry of every
  // step and every query is our own exact closest point over the hull's faces
  // (contact/ConvexHull.hpp); Bullet's GJK/EPA narrows the candidates at list builds. false:
  // GJK/EPA for every hull query (what the exact one is tested against). A hull that is not
  // closed and convex always goes through GJK.
  bool exact_hulls = true;
  // A mesh candidate whose triangles within the reach are one flat patch (engine/FlatPatch.hpp:
  // one plane, no open edge within the reach; a bead on an end panel away from its rim) keeps
  // the plane alone, and its contact at every step is the projection on it, the same contact
  // as the triangles give. false: the triangles always (what the plane is tested against).
  bool flat_patches = true;
  double merge_angle_deg = 15.0;    // contacts of one bead with one mesh whose normals are
                                    // closer than this are merged (the deepest kept): the
                                    // concave seam between two shell facets gives one contact
};

class BulletContactFinder {
 public:
  explicit BulletContactFinder(const ContactFinderSettings& settings);
  ~BulletContactFinder();
  BulletContactFinder(const BulletContactFinder&) = delete;
  BulletContactFinder& operator=(const BulletContactFinder&) = delete;

  // Adds a kinematic wall body; returns its index. Mesh vertices in the body frame, m.
  int add_wall(const TriangleMesh& mesh, WallShape shape);
  int wall_count() const;
  // Largest distance of the body's vertices from the origin of its frame, m.
  double wall_reach(int body) const;
  // Whether a convex hull body's contacts of every step are the exact closest point (a closed
  // convex hull with exact_hulls set); false for meshes and for hulls that go through GJK/EPA.
  bool exact_hull(int body) const;
  void set_wall_transform(int body, const Eigen::Isometry3d& body_to_world);

  // Rebuilds the candidate lists from the broadphase. Bead pairs (i < j, sorted) whose gap
  // is below the skin; bead-wall candidates (bead, body), sorted, whose gap is below the skin,
  // each with the mesh triangles within the skin (in the body frame: they stay valid while
  // the bead's move and the wall's add up to less than the skin, which is when the engine
  // rebuilds).
  // bead_skin (per bead, m; engine/BeadSkins.hpp) replaces the one skin for bead pairs: a pair
  // is kept when its gap is below bead_skin[i] + bead_skin[j], a bead-wall candidate when its
  // gap is below bead_skin[i] + the settings' skin (the walls' allowance).
  void rebuild(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& radius,
               std::vector<std::pair<int, int>>& bead_pairs, WallCandidates& walls,
               const std::vector<double>* bead_skin = nullptr);
  // The last rebuild's bead-wall queries: those its clearances skipped, and those it ran.
  struct WallQueries {
    std::size_t skipped = 0, run = 0;
  };
  WallQueries last_wall_queries() const;
  // Drops all bead proxies (after beads were removed); the next rebuild recreates them.
  void reset_beads();
  // A new skin (m, > 0) for the next rebuilds; the present lists stay as they are, and the
  // caller rebuilds before it relies on the new skin.
  void set_skin(double skin_m);
  // The beads were put in a new order (order[k]: the old index of new bead k): keeps what the
  // finder knows of each bead (its wall clearances) under the new index, and drops the proxies.
  void permute_beads(const std::vector<int>& order);

  // Contacts (overlap > -max_gap) of a sphere with one wall body, searching the whole body.
  // Thread-safe.
  void wall_contacts(int body, const Eigen::Vector3d& centre, double radius, double max_gap,
                     WallHits& out) const;
  // The same (max_gap 0) over a candidate's cached triangles (for a hull: all of it). Thread-safe.
  void wall_contacts(int body, const Eigen::Vector3d& centre, double radius, const int* triangles,
                     int triangle_count, WallHits& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  template <class ForEachTriangle>
  void mesh_contacts(int body, const Eigen::Vector3d& centre, double radius, double max_gap,
                     ForEachTriangle&& for_each, WallHits& out) const;
};

}  // namespace tumble
