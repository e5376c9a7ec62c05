#pragma once
// One batch of bead-wall contacts through the contact laws at once (contact/Lanes.hpp), as
// engine/PairBatch.hpp does for bead pairs. The force stage finds a block's wall contacts one
// at a time (the mesh query, the slot that keeps each contact's history, and the relative
// motion at the contact point, in the scalar arithmetic they always had), queues them in a
// WallLawQueue, and then runs the laws kLanes contacts at a time: each lane's history goes
// back into its slot and its force and torque on the bead into the caller's arrays, which the
// caller sums per bead in the order the contacts were queued. Every lane runs the scalar
// law's operations in the same order, so the bits are those of one contact at a time
// (tests/engine/test_wall_batch.cpp). A batch of fewer than kLanes contacts fills its spare
// lanes with its first contact and drops their results.
//
// Why: a wall contact is the same chain of dependent square roots and divisions as a pair
// (Hertz root, damping, spin norm). One at a time, the laws of a bead's wall contacts were
// the largest scalar cost left in the force stage (add_wall_contacts, 13.9 % of drum100's
// 1-thread step on 20 December; docs/performance.md).
#include "contact/ContactModel.hpp"
#include "engine/LaneConstants.hpp"

#include <Eigen/Core>

#include <cstring>
#include <vector>

namespace tumble {

// A block's wall contacts whose laws are still to run, one array per field (struct of
// arrays: a batch loads each field of its kLanes contacts with one vector load). Body 1 is the
// bead, body 2 the wall (arm2 = 0, no inverse inertia). Grows a few times, then never.
class WallLawQueue {
 public:
  enum Field { kNormalX, kNormalY, kNormalZ, kOverlap, kArm1, kVelocityX, kVelocityY, kVelocityZ,
               kSpinX, kSpinY, kSpinZ, kRadiusStar, kMassStar, kInvInertia, kFields };

  int size() const { return size_; }
  // Empties the queue and makes room for contacts more (and a batch's spare lanes).
  void clear(std::size_t contacts) {
    size_ = 0;
    const std::size_t room = contacts + kLanes;
    if (capacity_ >= room) return;
    capacity_ = room + room / 4;
    for (auto& f : field_) f.resize(capacity_);
    constants_.resize(capacity_);
    history_.resize(capacity_);
  }
  // constants: the bead's and the body's material pair; radius_star and mass_star: the bead's
  // radius (m) and mass (kg); inv_inertia: the bead's, 1/(kg m^2); g: normal from the wall to
  // the bead; m: the bead's contact point against the wall's; history: the contact's slot,
  // read and then written by the batch.
  void push(const ContactConstants* constants, double radius_star, double mass_star, double inv_inertia,
            const ContactGeometry& g, const RelativeMotion& m, ContactHistory* history) {
    const int k = size_++;
    const double values[kFields] = {g.normal.x(),   g.normal.y(),   g.normal.z(),   g.overlap,  g.arm1,
                                    m.velocity.x(), m.velocity.y(), m.velocity.z(), m.spin.x(), m.spin.y(),
                                    m.spin.z(),     radius_star,    mass_star,      inv_inertia};
    for (int f = 0; f < kFields; ++f) field_[f][k] = values[f];
    constants_[k] = constants;
    history_[k] = history;
  }
  // The batch from contact first: count of them, the spare lanes up to kLanes holding contact
  // first again (written here: they may lie past the queue's end).
  void pad_batch(int first, int count) {
    for (int l = count; l < kLanes; ++l) {
      for (auto& f : field_) f[first + l] = f[first];
      constants_[first + l] = constants_[first];
      history_[first + l] = history_[first];
    }
  }
  const double* field(Field f) const { return field_[f].data(); }
  const ContactConstants* constants(int k) const { return constants_[k]; }
  ContactHistory* history(int k) const { return history_[k]; }

 private:
  std::vector<double> field_[kFields];
  std::vector<const ContactConstants*> constants_;
  std::vector<ContactHistory*> history_;
  int size_ = 0;
  std::size_t capacity_ = 0;
};

// The queue's contacts [first, first + count), count in 1..kLanes. force_on_bead,
// torque_on_bead: count entries (N, N m).
template <class Rolling, class Cohesion>
TUMBLE_INLINE void evaluate_wall_batch(const Rolling& rolling, const Cohesion& cohesion, const LawOptions& options,
                                       double dt, WallLawQueue& queue, int first, int count,
                                       Eigen::Vector3d* force_on_bead, Eigen::Vector3d* torque_on_bead) {
  if (count < kLanes) queue.pad_batch(first, count);
  const auto load = [&](WallLawQueue::Field f) {
    Lanes v;
    std::memcpy(&v.v, queue.field(f) + first, sizeof v.v);
    return v;
  };
  using Q = WallLawQueue;
  const ContactConstants* pc[kLanes];  // (engine/LaneConstants.hpp)
  for (int l = 0; l < kLanes; ++l) pc[l] = queue.constants(first + l);
  ContactConstantsOf<Lanes> c = lane_constants(pc);
  c.radius_star = load(Q::kRadiusStar);
  c.mass_star = load(Q::kMassStar);

  ContactGeometryOf<Lanes> g;
  g.normal = {load(Q::kNormalX), load(Q::kNormalY), load(Q::kNormalZ)};
  g.overlap = load(Q::kOverlap);
  g.arm1 = load(Q::kArm1);
  g.arm2 = Lanes(0.0);
  RelativeMotionOf<Lanes> m;
  m.velocity = {load(Q::kVelocityX), load(Q::kVelocityY), load(Q::kVelocityZ)};
  m.spin = {load(Q::kSpinX), load(Q::kSpinY), load(Q::kSpinZ)};
  const BodyInertiaOf<Lanes> inertia{load(Q::kInvInertia), Lanes(0.0)};

  ContactHistory* h[kLanes];
  for (int l = 0; l < kLanes; ++l) h[l] = queue.history(first + l);
  const auto vec = [&](Eigen::Vector3d ContactHistory::*member) {
    return Vec3<Lanes>{Lanes([&](int l) { return (h[l]->*member).x(); }),
                       Lanes([&](int l) { return (h[l]->*member).y(); }),
                       Lanes([&](int l) { return (h[l]->*member).z(); })};
  };
  ContactHistoryOf<Lanes> history;
  history.tangential_spring = vec(&ContactHistory::tangential_spring);
  if constexpr (keeps_rolling_spring<Rolling>) history.rolling_spring = vec(&ContactHistory::rolling_spring);

  const ContactForcesOf<Lanes> f = evaluate_contact_laws<Lanes>(rolling, cohesion, options, c, g, m, inertia, dt, history);

  const auto at = [](const Vec3<Lanes>& v, int l) { return Eigen::Vector3d(v.x[l], v.y[l], v.z[l]); };
  for (int l = 0; l < count; ++l) {
    h[l]->tangential_spring = at(history.tangential_spring, l);
    h[l]->rolling_spring = at(history.rolling_spring, l);  // (zero for a law without one)
    force_on_bead[l] = at(f.force_on_1, l);
    torque_on_bead[l] = at(f.torque_on_1, l);
  }
}

}  // namespace tumble
