// Determinism regression: a fixed small scene, a fixed number of steps, an FNV-1a hash of
// the bits of every position, compared with a recorded constant, on 1 and 2 threads.
#include "scenes/Checkpoint.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"
#include "test_checkpoint_scene.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cinttypes>
#include <cstdio>

using namespace tumble;
using namespace tumble::test;

namespace {

// THE recorded hash. It changes whenever the engine's arithmetic changes (a reordered sum,
// a new contact law term, a different integrator): that is expected after such a change and
// nothing else. To update it, run
//   OMP_NUM_THREADS=1 build/tests/test_scenes --gtest_filter='DeterminismHash.*'
// read the "position hash" line it prints, check the physics tests still pass, and paste it here.
// gcc and clang do not produce the same bits (both agree between 1 and 2 threads): one hash
// per compiler; the clang one is from the sanitized build (scripts/check-sanitized.sh, the
// same test in build-check/tests/test_scenes).
#if defined(__clang__)
constexpr std::uint64_t kRecordedPositionHash = 0x30ea8855160d475aull;  // clang 14, -O1, ASan + UBSan: second sides summed in the sweep (own force, then the second sides, then gravity)
#else
constexpr std::uint64_t kRecordedPositionHash = 0xe3a877d068a0a706ull;  // gcc 12, -O3: second sides summed in the sweep (own force, then the second sides, then gravity)
#endif
constexpr int kSteps = 1500;  // settling from the insertion lattice, then rotation

std::uint64_t position_hash(int threads) {
  omp_set_num_threads(threads);
  const std::string dir = fresh_dir("hash");
  Simulation sim(read_scene(write_text(dir + "/tiny.yaml", tiny_scene_text())), threads);
  for (int s = 0; s < kSteps / 2; ++s) EXPECT_FALSE(sim.world().step());
  sim.start_rotation();
  for (int s = 0; s < kSteps / 2; ++s) EXPECT_FALSE(sim.world().step());
  EXPECT_GT(sim.world().diagnostics().bead_contacts, 50);  // a bed, not a gas
  const std::vector<Eigen::Vector3d> x = sim.snapshot(false).position;  // id order
  return fnv1a64(x.data(), x.size() * sizeof(x[0]));
}

}  // namespace

TEST(DeterminismHash, OneAndTwoThreadsGiveTheRecordedPositionHash) {
  const int threads_before = omp_get_max_threads();
  const std::uint64_t one = position_hash(1);
  const std::uint64_t two = position_hash(2);
  omp_set_num_threads(threads_before);
  std::printf("position hash after %d steps: 0x%016" PRIx64 "ull (1 thread), 0x%016" PRIx64 "ull (2 threads)\n", kSteps, one, two);
  EXPECT_EQ(one, two) << "1 and 2 threads differ";
  EXPECT_EQ(one, kRecordedPositionHash) << "the engine's result changed; if intended, update kRecordedPositionHash (see above)";
}
