// Checkpoints in-process: the file round-trips, bad files are refused naming the file and
// the fault, a run stopped and resumed (twice) ends bit for bit as the uninterrupted run,
// and unwritable folders are reported without destroying the previous checkpoint.
#include "scenes/Checkpoint.hpp"
#include "scenes/InputError.hpp"
#include "scenes/RunFolder.hpp"
#include "scenes/SceneReader.hpp"
#include "scenes/Simulation.hpp"
#include "test_checkpoint_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

using namespace tumble;
using namespace tumble::test;
namespace fs = std::filesystem;

namespace {

Checkpoint checkpoint_of(const Simulation& sim) {
  Checkpoint c;
  c.tumble_version = TUMBLE_VERSION;
  c.scene_hash = scene_hash(sim.scene());
  c.scene_file = sim.scene().file;
  c.world = sim.world().export_state();
  c.rotation_started = sim.rotating();
  c.rotation_start_s = sim.rotation_start_s();
  c.run.snapshot_index = 3;
  c.run.timeseries_bytes = 1234;
  return c;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

void expect_same_run_folder(const std::string& a, const std::string& b) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(a) / "snapshots")) names.push_back(e.path().filename().string());
  ASSERT_GE(names.size(), 3u);
  for (const auto& n : names)
    EXPECT_EQ(read_bytes(a + "/snapshots/" + n), read_bytes(b + "/snapshots/" + n)) << n;
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(b) / "snapshots"), fs::directory_iterator{}),
            static_cast<long>(names.size()));
  EXPECT_EQ(read_bytes(a + "/timeseries.csv"), read_bytes(b + "/timeseries.csv"));
  // The final checkpoints agree in every bead, contact and counter.
  Checkpoint ca = read_checkpoint(a + "/checkpoint.bin"), cb = read_checkpoint(b + "/checkpoint.bin");
  EXPECT_EQ(encode_checkpoint(ca), encode_checkpoint(cb));
}

}  // namespace

TEST(Checkpoint, EncodeDecodeRoundTripsEveryField) {
  const std::string dir = fresh_dir("roundtrip");
  Simulation sim(read_scene(write_text(dir + "/tiny.yaml", tiny_scene_text())));
  for (int s = 0; s < 400; ++s) ASSERT_FALSE(sim.settle_step().result.problem);
  sim.start_rotation();
  for (int s = 0; s < 50; ++s) ASSERT_FALSE(sim.world().step());
  const Checkpoint c = checkpoint_of(sim);
  ASSERT_GT(c.world.pairs.size(), 20u);
  ASSERT_GT(c.world.walls.size(), 5u);
  const std::string bytes = encode_checkpoint(c);
  const Checkpoint d = decode_checkpoint(bytes, "x");
  EXPECT_EQ(encode_checkpoint(d), bytes);
  EXPECT_TRUE(d.rotation_started);
  EXPECT_EQ(d.run.snapshot_index, 3);
  EXPECT_EQ(d.world.beads.force.size(), 100u);
  EXPECT_EQ(std::memcmp(d.world.beads.force.data(), c.world.beads.force.data(), 100 * sizeof(Eigen::Vector3d)), 0);
}

TEST(Checkpoint, CorruptTruncatedAndForeignFilesAreRefusedNamingTheFile) {
  const std::string dir = fresh_dir("corrupt");
  Simulation sim(read_scene(write_text(dir + "/tiny.yaml", tiny_scene_text())));
  for (int s = 0; s < 100; ++s) ASSERT_FALSE(sim.world().step());
  const std::string good = encode_checkpoint(checkpoint_of(sim));
  const std::string path = dir + "/c.bin";
  const auto refused = [&](const std::string& bytes) {
    write_text(path, bytes);
    return error_of([&] { read_checkpoint(path); });
  };
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  EXPECT_NE(refused(flipped).find(path + ": corrupt checkpoint: the checksum"), std::string::npos) << refused(flipped);
  EXPECT_NE(refused(good.substr(0, good.size() - 100)).find("truncated checkpoint"), std::string::npos);
  EXPECT_NE(refused(good.substr(0, 10)).find("truncated checkpoint"), std::string::npos);
  EXPECT_NE(refused(good + "xx").find("bytes after the end"), std::string::npos);
  EXPECT_NE(refused("format: tumble-snapshot/1\n").find("not a Tumble checkpoint"), std::string::npos);
  EXPECT_NE(refused("").find("not a Tumble checkpoint"), std::string::npos);
  std::string other_format = good;
  other_format[8] = 9;
  EXPECT_NE(refused(other_format).find("checkpoint format 9"), std::string::npos);
  EXPECT_NE(error_of([&] { read_checkpoint(dir + "/none.bin"); }).find("does not exist"), std::string::npos);
}

TEST(Checkpoint, OtherVersionOrOtherSceneIsRefused) {
  const std::string dir = fresh_dir("foreign");
  const Scene scene = read_scene(write_text(dir + "/tiny.yaml", tiny_scene_text()));
  Simulation sim(scene);
  Checkpoint c = checkpoint_of(sim);
  EXPECT_NO_THROW(require_resumable(c, scene, "c.bin"));
  c.tumble_version = "0.0.1-other";
  EXPECT_NE(error_of([&] { require_resumable(c, scene, "c.bin"); }).find("c.bin: checkpoint written by Tumble 0.0.1-other"),
            std::string::npos);
  c.tumble_version = TUMBLE_VERSION;
  const Scene other = read_scene(write_text(dir + "/other.yaml", tiny_scene_text(0.2)));
  EXPECT_NE(error_of([&] { require_resumable(c, other, "c.bin"); }).find("another scene"), std::string::npos);
  // Through resume_run: a checkpoint from another version in a run folder.
  fs::create_directories(dir + "/run");
  c.tumble_version = "0.0.1-other";
  write_checkpoint(c, dir + "/run");
  RunOptions opt;
  opt.out_dir = dir + "/run";
  EXPECT_NE(error_of([&] { resume_run(opt); }).find("Tumble 0.0.1-other"), std::string::npos);
  opt.out_dir = dir + "/nothing";
  EXPECT_NE(error_of([&] { resume_run(opt); }).find("no such run folder"), std::string::npos);
}

TEST(Checkpoint, StoppedAndResumedRunEqualsUninterruptedBitForBit) {
  const std::string dir = fresh_dir("resume");
  const Scene scene = read_scene(write_text(dir + "/tiny.yaml", tiny_scene_text()));
  RunOptions straight;
  straight.out_dir = dir + "/straight";
  const RunOutcome a = run_scene(scene, straight);
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_GT(a.checkpoints, 20);

  // Stop at the end of settling (the step that starts the rotation), resume, stop again one
  // step after the resume, resume to the end.
  std::atomic<int> stop{0};
  RunOptions part;
  part.out_dir = dir + "/parts";
  part.stop = &stop;
  part.log = [&](const std::string& line) {
    if (line.rfind("settled", 0) == 0 || line.rfind("resumed", 0) == 0) stop = 15;
  };
  const RunOutcome b = run_scene(scene, part);
  EXPECT_EQ(b.stopped_by_signal, 15);
  stop = 0;
  const RunOutcome c = resume_run(part);
  EXPECT_EQ(c.stopped_by_signal, 15);
  EXPECT_EQ(c.steps, b.steps + 1);
  stop = 0;
  part.log = {};
  const RunOutcome d = resume_run(part, dir + "/tiny.yaml");
  ASSERT_TRUE(d.ok) << d.message;
  EXPECT_EQ(d.stopped_by_signal, 0);
  EXPECT_TRUE(d.resumed);
  EXPECT_EQ(d.steps, a.steps);
  EXPECT_EQ(d.snapshots, a.snapshots);
  expect_same_run_folder(straight.out_dir, part.out_dir);
}

TEST(Checkpoint, UnwritableFolderIsReportedAndTheLastCheckpointKept) {
  const std::string dir = fresh_dir("unwritable");
  const Scene scene = read_scene(write_text(dir + "/tiny.yaml", tiny_scene_text()));
  // An output folder under a regular file (root ignores permission bits).
  RunOptions opt;
  opt.out_dir = write_text(dir + "/a_file", "x") + "/out";
  try {
    run_scene(scene, opt);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/a_file/out"), std::string::npos) << e.what();
  }
  // A checkpoint that cannot be written (its temporary path is taken by a folder): the error
  // names the path, checkpoint.bin and checkpoint.prev.bin are as before.
  Simulation sim(scene);
  const Checkpoint first = checkpoint_of(sim);
  write_checkpoint(first, dir);
  ASSERT_FALSE(sim.world().step());
  const Checkpoint second = checkpoint_of(sim);
  write_checkpoint(second, dir);
  EXPECT_EQ(read_bytes(dir + "/checkpoint.prev.bin"), encode_checkpoint(first));
  EXPECT_EQ(read_bytes(dir + "/checkpoint.bin"), encode_checkpoint(second));
  fs::create_directories(dir + "/checkpoint.bin.tmp/x");
  ASSERT_FALSE(sim.world().step());
  try {
    write_checkpoint(checkpoint_of(sim), dir);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/checkpoint.bin.tmp"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_bytes(dir + "/checkpoint.prev.bin"), encode_checkpoint(first));
  EXPECT_EQ(read_bytes(dir + "/checkpoint.bin"), encode_checkpoint(second));
  // /proc cannot hold files.
  EXPECT_THROW(write_checkpoint(second, "/proc"), std::runtime_error);
}

TEST(Checkpoint, SceneKeysAreRangeChecked) {
  const std::string dir = fresh_dir("keys");
  std::string text = tiny_scene_text();
  const auto at = text.find("checkpoint_interval_s: 0.005");
  text.replace(at, 28, "checkpoint_interval_s: 0");
  EXPECT_NE(error_of([&] { read_scene(write_text(dir + "/bad.yaml", text)); }).find("output.checkpoint_interval_s"),
            std::string::npos);
  const Scene s = read_scene(write_text(dir + "/good.yaml", tiny_scene_text()));
  EXPECT_EQ(*s.output.checkpoint_interval_s, 0.005);
  EXPECT_EQ(s.output.checkpoint_wall_interval_s, 600);
}
