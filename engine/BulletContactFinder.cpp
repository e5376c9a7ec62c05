#include "engine/BulletContactFinder.hpp"

#include "contact/ConvexHull.hpp"
#include "contact/SpherePair.hpp"
#include "contact/TriangleGeometry.hpp"
#include "engine/FixedOrderTransform.hpp"
#include "engine/FlatPatch.hpp"
#include "engine/ThreadOrderJoin.hpp"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

static_assert(sizeof(btScalar) == 8,
              "Tumble needs Bullet in double precision (pkg-config bullet-float64 and "
              "BT_USE_DOUBLE_PRECISION); mixing precisions corrupts memory silently");

namespace tumble {

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// Collision filter groups: beads collide with beads and walls, walls only with beads.
constexpr int kBeadGroup = 1;
constexpr int kWallGroup = 2;
// How far beyond the reach a rebuild looks at mesh triangles, in skins: the clearance it
// finds lets the next rebuilds skip the bead (see rebuild).
constexpr double kLookAhead = 8.0;

struct ProxyTag {
  bool wall = false;
  int index = 0;
};

struct Wall {
  WallShape shape;
  TriangleMesh mesh;                       // our own double copy (features, closest points)
  std::vector<TrianglePrism> prisms;       // per triangle: its plane and edge planes
  std::vector<std::uint8_t> open_edges;    // meshes, per triangle: its open edges (engine/FlatPatch.hpp)
  std::vector<int> index_storage;          // for btTriangleIndexVertexArray
  std::vector<double> vertex_storage;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_interface;
  std::unique_ptr<btCollisionShape> shape_bt;
  btBroadphaseProxy* proxy = nullptr;
  ProxyTag tag;
  Eigen::Isometry3d body_to_world = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_to_body = Eigen::Isometry3d::Identity();
  double reach = 0;
  bool exact_hull = false;  // a closed convex hull, its prisms oriented outwards
};

// Feature key of a closest point: a face (triangle), an edge (two vertex ids) or a vertex.
struct FeatureKey {
  int kind;  // 0 face, 1 edge, 2 vertex
  int a, b;
  bool operator==(const FeatureKey& o) const { return kind == o.kind && a == o.a && b == o.b; }
};

struct TriangleHit {
  FeatureKey key;
  int triangle;
  Eigen::Vector3d point;  // body frame
  double distance2;
};

FeatureKey feature_key(TriangleFeature f, int tri, const std::array<int, 3>& v) {
  switch (f) {
    case TriangleFeature::Face: return {0, tri, -1};
    case TriangleFeature::Edge01: return {1, std::min(v[0], v[1]), std::max(v[0], v[1])};
    case TriangleFeature::Edge12: return {1, std::min(v[1], v[2]), std::max(v[1], v[2])};
    case TriangleFeature::Edge20: return {1, std::min(v[2], v[0]), std::max(v[2], v[0])};
    case TriangleFeature::Vertex0: return {2, v[0], -1};
    case TriangleFeature::Vertex1: return {2, v[1], -1};
    case TriangleFeature::Vertex2: return {2, v[2], -1};
  }
  return {0, tri, -1};
}

// The contact of a sphere (centre p, body frame) with a wall whose nearest surface point is
// `point`, dist > 0 away: the normal from the surface towards the centre and the point in the
// world frame, the overlap radius - dist.
WallHit world_hit(const Wall& w, const Eigen::Vector3d& p, const Eigen::Vector3d& point, double dist, double radius) {
  const Eigen::Vector3d n_body = (p - point) / dist;
  return {rotated(w.body_to_world.linear(), n_body), transformed(w.body_to_world, point), radius - dist};
}

// The edges (bits as in open_edge_masks) a closest point's feature lies on: an edge, or the two
// edges that meet at a vertex; none for the face.
std::uint8_t feature_edges(TriangleFeature f) {
  switch (f) {
    case TriangleFeature::Face: return 0;
    case TriangleFeature::Edge01: return 0b001;
    case TriangleFeature::Edge12: return 0b010;
    case TriangleFeature::Edge20: return 0b100;
    case TriangleFeature::Vertex0: return 0b101;
    case TriangleFeature::Vertex1: return 0b011;
    case TriangleFeature::Vertex2: return 0b110;
  }
  return 0;
}

// Collects the triangles near a sphere centre (body frame). Small fixed buffer: a bead
// touches few triangles (128 at the centre of a fan, all one vertex feature).
class NearTriangles final : public btTriangleCallback {
 public:
  NearTriangles(const TriangleMesh& mesh, const TrianglePrism* prisms, const std::uint8_t* open_edges,
                const Eigen::Vector3d& p, double reach)
      : mesh_(mesh), prisms_(prisms), open_edges_(open_edges), p_(p), reach_(reach) {}
  void processTriangle(btVector3*, int, int tri) override {
    ClosestPoint cp;
    double d2;
    if (!near_point(prisms_[tri], mesh_.vertices.data(), mesh_.triangles[tri], p_, reach_, cp, d2) ||
        d2 >= reach_ * reach_)
      return;
    if (beyond_flat_edges(cp, tri, d2)) return;
    const FeatureKey key = feature_key(cp.feature, tri, mesh_.triangles[tri]);
    for (int k = 0; k < count; ++k)
      if (hits[k].key == key) return;  // the same edge or vertex seen from another triangle
    if (count < kCap) hits[count++] = {key, tri, cp.point, d2};
    else overflow = true;
  }
  static constexpr int kCap = 32;
  TriangleHit hits[kCap];
  int count = 0;
  bool overflow = false;

 private:
  // A closest point on flat edges only (an edge, or a vertex between two, with a coplanar
  // neighbour beyond each; engine/FlatPatch.hpp) that p does not project onto: a neighbour
  // beyond is nearer and stands for the surface there, whose closest point is a face, an open
  // edge or vertex, or p's projection, and is kept. Kept, this point would be a second contact
  // of one flat surface, tilted towards the edge (beyond the merge angle for a bead pressed
  // deep into thin triangles).
  bool beyond_flat_edges(const ClosestPoint& cp, int tri, double d2) const {
    const std::uint8_t edges = feature_edges(cp.feature);
    if (edges == 0 || (open_edges_[tri] & edges) != 0) return false;
    return off_the_normal(p_ - cp.point, prisms_[tri].normal, d2);
  }
  const TriangleMesh& mesh_;
  const TrianglePrism* prisms_;
  const std::uint8_t* open_edges_;
  Eigen::Vector3d p_;
  double reach_;
};

// Collects the indices of the triangles within reach of a point (body frame) into a buffer.
// Also records a lower bound of the smallest squared distance of any triangle the query visits.
class NearTriangleList final : public btTriangleCallback {
 public:
  NearTriangleList(const TriangleMesh& mesh, const TrianglePrism* prisms, const Eigen::Vector3d& p, double reach,
                   std::vector<int>& out)
      : mesh_(mesh), prisms_(prisms), p_(p), reach_(reach), out_(out) {}
  void processTriangle(btVector3*, int, int tri) override {
    ClosestPoint cp;
    double d2;
    const bool within = near_point(prisms_[tri], mesh_.vertices.data(), mesh_.triangles[tri], p_, reach_, cp, d2);
    min_distance2 = std::min(min_distance2, d2);
    if (!within || d2 >= reach_ * reach_) return;
    out_.push_back(tri);
    ++added;
  }
  int added = 0;
  double min_distance2 = std::numeric_limits<double>::infinity();

 private:
  const TriangleMesh& mesh_;
  const TrianglePrism* prisms_;
  Eigen::Vector3d p_;
  double reach_;
  std::vector<int>& out_;
};

bool triangle_has_vertex(const std::array<int, 3>& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }
bool triangle_has_edge(const std::array<int, 3>& t, int a, int b) {
  return triangle_has_vertex(t, a) && triangle_has_vertex(t, b);
}

struct GjkResult : public btDiscreteCollisionDetectorInterface::Result {
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3& normal_on_b, const btVector3& point_on_b, btScalar depth) override {
    normal = normal_on_b;
    point = point_on_b;
    distance = depth;
    has = true;
  }
  btVector3 normal{0, 0, 0};
  btVector3 point{0, 0, 0};
  btScalar distance = 0;
  bool has = false;
};

// Bullet's GJK (EPA when the centre is inside) for a sphere at p (body frame) and a convex hull
// of margin 0: one contact when the gap is below max_gap.
void gjk_contact(const Wall& w, const Eigen::Vector3d& p, double radius, double max_gap, WallHits& out) {
  out.count = 0;
  const double reach = radius + max_gap;
  btSphereShape sphere(radius);
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  const auto* hull = static_cast<const btConvexShape*>(w.shape_bt.get());
  btGjkPairDetector gjk(&sphere, hull, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA.setIdentity();
  input.m_transformA.setOrigin(bt(p));
  input.m_transformB.setIdentity();
  input.m_maximumDistanceSquared = reach * reach * 4;
  GjkResult result;
  gjk.getClosestPoints(input, result, nullptr);
  if (!result.has || result.distance >= max_gap) return;
  Eigen::Vector3d normal = eig(result.normal);
  const double len = normal.norm();
  if (!(len > 0)) return;
  normal /= len;
  out.hit[0] = {rotated(w.body_to_world.linear(), normal), transformed(w.body_to_world, eig(result.point)), -result.distance};
  out.count = 1;
}

}  // namespace

struct BulletContactFinder::Impl {
  ContactFinderSettings settings;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  std::vector<std::unique_ptr<Wall>> walls;
  std::vector<btBroadphaseProxy*> bead_proxies;
  std::vector<ProxyTag> bead_tags;
  double cos_merge = 1;
  // Rebuild scratch, reused (no allocation once warm).
  std::vector<std::pair<int, int>> wall_scratch;
  // Per thread, the bead-wall candidates it kept, each one's end in its triangles; a cache line
  // each, as the threads append at once (CellGridPairFinder::ThreadPairs).
  struct alignas(64) WallPart {
    std::vector<std::pair<int, int>> pair;
    std::vector<int> triangle_end;
    std::vector<int> triangles;
    WallQueries queries;
  };
  std::vector<WallPart> parts;
  std::vector<std::size_t> pair_offset, triangle_offset;  // per thread, where its part starts
  CellGridPairFinder grid;
  // Per (bead, wall body), from the last query that looked beyond the reach (see rebuild):
  // where the bead's centre was in the body's frame, and a lower bound of its distance from
  // the body's surface then, m (-infinity: none known).
  struct Clearance {
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    double distance = -std::numeric_limits<double>::infinity();
  };
  std::vector<Clearance> clearance;
  std::vector<double> reach;                   // per bead: radius + its own skin (per-bead skins), m
  std::vector<std::pair<btVector3, btVector3>> wall_boxes;

  // Whether the clearance bookkeeping describes these n beads (else it starts afresh).
  bool clearances_known(std::size_t n) const { return clearance.size() == n * walls.size(); }
  void drop_bead_proxies() {
    for (auto* p : bead_proxies) broadphase.destroyProxy(p, &dispatcher);
    bead_proxies.clear();
    bead_tags.clear();
  }

  ~Impl() {
    drop_bead_proxies();
    for (auto& w : walls)
      if (w->proxy) broadphase.destroyProxy(w->proxy, &dispatcher);
  }

  void wall_aabb(const Wall& w, btVector3& lo, btVector3& hi) const {
    btTransform t;
    t.setIdentity();
    const Eigen::Matrix3d& r = w.body_to_world.linear();
    t.setBasis(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)));
    t.setOrigin(bt(w.body_to_world.translation()));
    w.shape_bt->getAabb(t, lo, hi);
    const btVector3 pad(settings.skin_m / 2, settings.skin_m / 2, settings.skin_m / 2);
    lo -= pad;
    hi += pad;
  }
};

BulletContactFinder::BulletContactFinder(const ContactFinderSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->cos_merge = std::cos(settings.merge_angle_deg * M_PI / 180.0);
  // Bullet grows every moved DBVT leaf by this global (5 cm by default, which puts every pair
  // of millimetre beads in the cache). We fatten our own AABBs by the skin instead.
  gDbvtMargin = 0;
}

BulletContactFinder::~BulletContactFinder() = default;

int BulletContactFinder::add_wall(const TriangleMesh& mesh, WallShape shape) {
  if (mesh.triangles.empty()) throw std::invalid_argument("wall mesh '" + mesh.name + "' has no triangles");
  auto w = std::make_unique<Wall>();
  w->shape = shape;
  w->mesh = mesh;
  for (const auto& t : mesh.triangles)
    w->prisms.push_back(triangle_prism(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  for (const auto& v : mesh.vertices) w->reach = std::max(w->reach, v.norm());
  if (shape == WallShape::ConvexHull && impl_->settings.exact_hulls)
    w->exact_hull = orient_closed_convex(w->mesh.vertices, w->mesh.triangles, w->prisms);
  if (shape == WallShape::TriangleMesh) {
    w->open_edges = open_edge_masks(w->mesh, w->prisms);
    for (const auto& t : mesh.triangles) w->index_storage.insert(w->index_storage.end(), t.begin(), t.end());
    for (const auto& v : mesh.vertices) w->vertex_storage.insert(w->vertex_storage.end(), {v.x(), v.y(), v.z()});
    w->mesh_interface = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), w->index_storage.data(), 3 * static_cast<int>(sizeof(int)),
        static_cast<int>(mesh.vertices.size()), w->vertex_storage.data(), 3 * static_cast<int>(sizeof(double)));
    auto s = std::make_unique<btBvhTriangleMeshShape>(w->mesh_interface.get(), true, true);
    s->setMargin(0);
    w->shape_bt = std::move(s);
  } else {
    auto s = std::make_unique<btConvexHullShape>();
    for (const auto& v : mesh.vertices) s->addPoint(bt(v), false);
    s->recalcLocalAabb();
    s->setMargin(0);  // the default 4 cm margin would round the baffle by far more than a bead
    w->shape_bt = std::move(s);
  }
  const int index = static_cast<int>(impl_->walls.size());
  w->tag = {true, index};
  btVector3 lo, hi;
  impl_->wall_aabb(*w, lo, hi);
  w->proxy = impl_->broadphase.createProxy(lo, hi, w->shape_bt->getShapeType(), &w->tag, kWallGroup,
                                           kBeadGroup, &impl_->dispatcher);
  impl_->walls.push_back(std::move(w));
  return index;
}

int BulletContactFinder::wall_count() const { return static_cast<int>(impl_->walls.size()); }
double BulletContactFinder::wall_reach(int body) const { return impl_->walls[body]->reach; }
bool BulletContactFinder::exact_hull(int body) const { return impl_->walls[body]->exact_hull; }

BulletContactFinder::WallQueries BulletContactFinder::last_wall_queries() const {
  WallQueries all;
  for (const auto& part : impl_->parts) {
    all.skipped += part.queries.skipped;
    all.run += part.queries.run;
  }
  return all;
}

void BulletContactFinder::set_wall_transform(int body, const Eigen::Isometry3d& body_to_world) {
  Wall& w = *impl_->walls[body];
  w.body_to_world = body_to_world;
  w.world_to_body = rigid_inverse(body_to_world);
}

void BulletContactFinder::set_skin(double skin_m) {
  if (!(skin_m > 0) || !std::isfinite(skin_m)) throw std::invalid_argument("skin must be finite and > 0");
  impl_->settings.skin_m = skin_m;  // the bead and wall boxes take it at the next rebuild
}

void BulletContactFinder::reset_beads() {
  impl_->drop_bead_proxies();
  impl_->clearance.clear();  // bead indices change: no bound is known
}

void BulletContactFinder::permute_beads(const std::vector<int>& order) {
  Impl& m = *impl_;
  const std::size_t n = order.size(), bodies = m.walls.size();
  if (!m.clearances_known(n)) {
    reset_beads();
    return;
  }
  m.drop_bead_proxies();
  std::vector<Impl::Clearance> clearance(n * bodies);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t old = static_cast<std::size_t>(order[k]);
    std::copy_n(m.clearance.begin() + static_cast<std::ptrdiff_t>(old * bodies), bodies,
                clearance.begin() + static_cast<std::ptrdiff_t>(k * bodies));
  }
  m.clearance.swap(clearance);
}

void BulletContactFinder::rebuild(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& bead_radius,
                                  std::vector<std::pair<int, int>>& bead_pairs, WallCandidates& walls,
                                  const std::vector<double>* bead_skin) {
  Impl& m = *impl_;
  const double half_skin = m.settings.skin_m / 2;
  const double skin = m.settings.skin_m;
  const std::size_t n = x.size();
  // With per-bead skins, every test below sees each bead as a sphere fattened by its own skin
  // (its reach), pairs get no skin beyond that, and walls keep the settings' skin.
  double pair_skin = skin;
  if (bead_skin) {
    if (bead_skin->size() != n) throw std::invalid_argument("rebuild: one skin per bead");
    m.reach.resize(n);
    for (std::size_t i = 0; i < n; ++i) m.reach[i] = bead_radius[i] + (*bead_skin)[i];
    pair_skin = 0;
  }
  const std::vector<double>& radius = bead_skin ? m.reach : bead_radius;
  bead_pairs.clear();
  auto& cand = m.wall_scratch;
  cand.clear();
  const bool grid = m.settings.bead_pairs == BeadPairMethod::CellGrid;
  if (grid) {
    m.grid.find(x, radius, pair_skin, bead_pairs);
    // Bead-wall candidates come from a box test in the narrowing loop below.
    m.wall_boxes.resize(m.walls.size());
    for (std::size_t b = 0; b < m.walls.size(); ++b) m.wall_aabb(*m.walls[b], m.wall_boxes[b].first, m.wall_boxes[b].second);
  } else {
    if (m.bead_proxies.size() != n) {
      reset_beads();
      m.bead_tags.resize(n);
      m.bead_proxies.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        m.bead_tags[i] = {false, static_cast<int>(i)};
        const double e = radius[i] + half_skin;
        m.bead_proxies[i] = m.broadphase.createProxy(bt(x[i]) - btVector3(e, e, e), bt(x[i]) + btVector3(e, e, e),
                                                     SPHERE_SHAPE_PROXYTYPE, &m.bead_tags[i], kBeadGroup,
                                                     kBeadGroup | kWallGroup, &m.dispatcher);
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const double e = radius[i] + half_skin;
        m.broadphase.setAabb(m.bead_proxies[i], bt(x[i]) - btVector3(e, e, e), bt(x[i]) + btVector3(e, e, e),
                             &m.dispatcher);
      }
    }
    for (auto& w : m.walls) {
      btVector3 lo, hi;
      m.wall_aabb(*w, lo, hi);
      m.broadphase.setAabb(w->proxy, lo, hi, &m.dispatcher);
    }
    m.broadphase.calculateOverlappingPairs(&m.dispatcher);
    const btBroadphasePairArray& pairs = m.broadphase.getOverlappingPairCache()->getOverlappingPairArray();
    for (int k = 0; k < pairs.size(); ++k) {
      const auto* a = static_cast<const ProxyTag*>(pairs[k].m_pProxy0->m_clientObject);
      const auto* b = static_cast<const ProxyTag*>(pairs[k].m_pProxy1->m_clientObject);
      if (a->wall && b->wall) continue;
      if (!a->wall && !b->wall) {
        // The pair cache keeps stale pairs for a while: always test the true distance.
        const int i = std::min(a->index, b->index), j = std::max(a->index, b->index);
        const double reach = radius[i] + radius[j] + pair_skin;
        const Eigen::Vector3d d = x[i] - x[j];
        if (spheres_within(d.x(), d.y(), d.z(), reach)) bead_pairs.emplace_back(i, j);
      } else {
        const int bead = a->wall ? b->index : a->index;
        const int body = a->wall ? a->index : b->index;
        cand.emplace_back(bead, body);
      }
    }
    // The DBVT's pair cache is unordered (the grid's lists come out sorted).
    std::sort(bead_pairs.begin(), bead_pairs.end());
    std::sort(cand.begin(), cand.end());
  }

  // Narrow the bead-wall candidates to those within the skin of the body's surface, and keep
  // the triangles within the skin. Each thread appends to its own buffers over a contiguous
  // run of the candidates (beads, for the grid), and the buffers are joined in thread order,
  // so the lists come out sorted by (bead, body) whatever the thread count.
  // Clearance: a query that looks further than the reach leaves a lower bound of the distance
  // from the bead's centre to the body's surface, and where the centre was in the body's
  // frame. The body is rigid, so in its frame the surface stands still, and the distance has
  // shrunk since by at most how far the centre has moved in that frame (the distance to a
  // fixed surface changes no faster than the point). While the bound minus that move stays
  // above the reach, nothing of the body is within the skin and the query is skipped: the
  // lists are those every query would give. A bead carried round with the drum barely moves
  // in the shell's and the end panels' frames, so most are not queried again for many builds.
  // (Until 20 December the bound subtracted the bead's path in the lab plus the most any
  // point of the body had moved since: a drum turning at 10 rpm used up the look-ahead within
  // a few dozen builds, and the queries were 43 % of drum100's list build.)
  const std::size_t bodies = m.walls.size();
  if (!m.clearances_known(n)) m.clearance.assign(n * bodies, Impl::Clearance{});
  // Keeps (bead, body) with its triangles appended to part.triangles, or drops it.
  const auto narrow = [&](int bead, int body, Impl::WallPart& part) {
    const Wall& w = *m.walls[body];
    Impl::Clearance& clear = m.clearance[static_cast<std::size_t>(bead) * bodies + body];
    const double reach = radius[bead] + skin;
    const Eigen::Vector3d p = transformed(w.world_to_body, x[bead]);
    if (clear.distance - (p - clear.at).norm() > reach) {
      ++part.queries.skipped;
      return;
    }
    ++part.queries.run;
    bool keep = false;
    if (w.shape == WallShape::ConvexHull) {
      WallHits hits;
      const double look_gap = skin + kLookAhead * skin;
      gjk_contact(w, p, radius[bead], look_gap, hits);  // Bullet finds the candidates
      const double centre_distance = hits.count > 0 ? radius[bead] - hits.hit[0].overlap : radius[bead] + look_gap;
      clear = {p, 0.999 * centre_distance};
      keep = hits.count > 0 && -hits.hit[0].overlap < skin;
    } else {
      const double look = reach + kLookAhead * skin;
      const std::size_t first = part.triangles.size();
      NearTriangleList near(w.mesh, w.prisms.data(), p, reach, part.triangles);
      const btVector3 e(look, look, look);
      static_cast<const btBvhTriangleMeshShape*>(w.shape_bt.get())->processAllTriangles(&near, bt(p) - e, bt(p) + e);
      // Nothing within the query box (an AABB of half-width look): at least look away.
      clear = {p, 0.999 * std::min(look, std::sqrt(near.min_distance2))};
      keep = near.added > 0;
      // Every triangle within the reach in one plane, no open edge within it: the plane alone.
      if (keep && m.settings.flat_patches &&
          flat_patch_around(w.mesh, w.prisms, w.open_edges, part.triangles.data() + first, near.added, p, reach)) {
        part.triangles[first] = flat_patch_entry(part.triangles[first]);
        part.triangles.resize(first + 1);
      }
    }
    if (!keep) return;
    part.pair.emplace_back(bead, body);
    part.triangle_end.push_back(static_cast<int>(part.triangles.size()));
  };
#pragma omp parallel
  {
#pragma omp single
    {
      if (static_cast<int>(m.parts.size()) < omp_get_num_threads()) m.parts.resize(omp_get_num_threads());
      for (auto& p : m.parts) p.queries = {};  // (a smaller team than before leaves parts unused)
    }
    Impl::WallPart& part = m.parts[omp_get_thread_num()];
    part.pair.clear();
    part.triangle_end.clear();
    part.triangles.clear();
    if (grid) {
      // Candidates: the bead's box (fattened by half the skin) against each wall body's.
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        const double e = radius[i] + half_skin;
        for (std::size_t b = 0; b < bodies; ++b) {
          const auto& [lo, hi] = m.wall_boxes[b];
          if (x[i].x() + e < lo.x() || x[i].x() - e > hi.x() || x[i].y() + e < lo.y() || x[i].y() - e > hi.y() ||
              x[i].z() + e < lo.z() || x[i].z() - e > hi.z())
            continue;
          narrow(static_cast<int>(i), static_cast<int>(b), part);
        }
      }
    } else {
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < cand.size(); ++k) narrow(cand[k].first, cand[k].second, part);
    }
    join_in_thread_order([&](int t) -> const auto& { return m.parts[t].pair; }, walls.pair, m.pair_offset);
    join_in_thread_order([&](int t) -> const auto& { return m.parts[t].triangles; }, walls.triangles, m.triangle_offset);
    // triangle_start[1..] from each thread's ends, shifted by where its triangles start.
#pragma omp single
    walls.triangle_start.assign(walls.pair.size() + 1, 0);
    const int t = omp_get_thread_num();
    const int shift = static_cast<int>(m.triangle_offset[t]);
    for (std::size_t k = 0; k < part.triangle_end.size(); ++k)
      walls.triangle_start[m.pair_offset[t] + k + 1] = part.triangle_end[k] + shift;
  }
}

void BulletContactFinder::wall_contacts(int body, const Eigen::Vector3d& centre, double radius, double max_gap,
                                        WallHits& out) const {
  const Wall& w = *impl_->walls[body];
  out.count = 0;
  const Eigen::Vector3d p = transformed(w.world_to_body, centre);
  const double reach = radius + max_gap;
  if (w.shape == WallShape::ConvexHull) {
    if (!w.exact_hull) {
      gjk_contact(w, p, radius, max_gap, out);
      return;
    }
    const HullPoint h = hull_closest(w.prisms, w.mesh.vertices, w.mesh.triangles, p, reach);
    if (!h.found || h.distance - radius >= max_gap) return;
    out.hit[0] = {rotated(w.body_to_world.linear(), h.normal), transformed(w.body_to_world, h.point), radius - h.distance};
    out.count = 1;
    return;
  }
  mesh_contacts(body, centre, radius, max_gap,
                [&](NearTriangles& near) {
                  const btVector3 e(reach, reach, reach);
                  static_cast<const btBvhTriangleMeshShape*>(w.shape_bt.get())->processAllTriangles(&near, bt(p) - e, bt(p) + e);
                },
                out);
}

void BulletContactFinder::wall_contacts(int body, const Eigen::Vector3d& centre, double radius, const int* triangles,
                                        int triangle_count, WallHits& out) const {
  const Wall& w = *impl_->walls[body];
  if (w.shape == WallShape::ConvexHull) {
    wall_contacts(body, centre, radius, 0.0, out);
    return;
  }
  if (triangle_count == 1 && is_flat_patch_entry(triangles[0])) {
    // A flat patch (engine/FlatPatch.hpp): the projection on its plane, computed as
    // near_point does over a face, so a bead over a face gets the same bits either way.
    out.count = 0;
    const TrianglePrism& plane = w.prisms[flat_patch_triangle(triangles[0])];
    const Eigen::Vector3d p = transformed(w.world_to_body, centre);
    const double d = plane.normal.dot(p) - plane.offset;
    const double d2 = d * d;
    if (!(d2 < radius * radius)) return;
    const double dist = std::sqrt(d2);
    if (!(dist > 0)) return;  // centre on the plane: no direction
    out.hit[0] = world_hit(w, p, p - d * plane.normal, dist, radius);
    out.count = 1;
    return;
  }
  mesh_contacts(body, centre, radius, 0.0,
                [&](NearTriangles& near) {
                  for (int k = 0; k < triangle_count; ++k) near.processTriangle(nullptr, 0, triangles[k]);
                },
                out);
}

template <class ForEachTriangle>
void BulletContactFinder::mesh_contacts(int body, const Eigen::Vector3d& centre, double radius, double max_gap,
                                        ForEachTriangle&& for_each, WallHits& out) const {
  const Wall& w = *impl_->walls[body];
  out.count = 0;
  const Eigen::Vector3d p = transformed(w.world_to_body, centre);
  const double reach = radius + max_gap;
  NearTriangles near(w.mesh, w.prisms.data(), w.open_edges.data(), p, reach);
  for_each(near);
  // De-duplicate features: an edge belonging to a triangle hit on its face, and a vertex
  // belonging to a face- or edge-hit, are the same contact seen from a neighbour.
  bool drop[NearTriangles::kCap] = {};
  for (int a = 0; a < near.count; ++a) {
    const FeatureKey& ka = near.hits[a].key;
    if (ka.kind == 0) continue;
    for (int b = 0; b < near.count && !drop[a]; ++b) {
      if (a == b) continue;
      const FeatureKey& kb = near.hits[b].key;
      const auto& tb = w.mesh.triangles[near.hits[b].triangle];
      if (ka.kind == 1 && kb.kind == 0 && triangle_has_edge(tb, ka.a, ka.b)) drop[a] = true;
      if (ka.kind == 2 && kb.kind == 0 && triangle_has_vertex(tb, ka.a)) drop[a] = true;
      if (ka.kind == 2 && kb.kind == 1 && (kb.a == ka.a || kb.b == ka.a)) drop[a] = true;
    }
  }
  // Deepest first; merge contacts with near-parallel normals (concave seams of a faceted shell).
  int order[NearTriangles::kCap];
  int m = 0;
  for (int a = 0; a < near.count; ++a)
    if (!drop[a]) order[m++] = a;
  std::sort(order, order + m, [&](int a, int b) {
    if (near.hits[a].distance2 != near.hits[b].distance2) return near.hits[a].distance2 < near.hits[b].distance2;
    return a < b;
  });
  for (int k = 0; k < m && out.count < WallHits::kMaxHits; ++k) {
    const TriangleHit& h = near.hits[order[k]];
    const double dist = std::sqrt(h.distance2);
    if (!(dist > 0)) continue;  // centre on the surface: no direction (overlap = radius is caught earlier)
    const WallHit hit = world_hit(w, p, h.point, dist, radius);
    bool merged = false;
    for (int q = 0; q < out.count; ++q)
      if (out.hit[q].normal.dot(hit.normal) > impl_->cos_merge) merged = true;
    if (merged) continue;
    out.hit[out.count++] = hit;
  }
}

}  // namespace tumble
