// Several scenes run at once in one process (scenes/RunBatch.hpp, tumble run A B --jobs 2):
// each run folder is what the scene gives run alone, byte for byte; clashing folders and a stop
// before the start are handled; the program runs a batch and says how each run ended.
#include "scenes/InputError.hpp"
#include "scenes/RunBatch.hpp"
#include "scenes/SceneReader.hpp"
#include "test_checkpoint_scene.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <string>

using namespace tumble;
using namespace tumble::test;
namespace fs = std::filesystem;

namespace {

Scene tiny(const std::string& dir, const std::string& name, int seed) {
  std::string text = tiny_scene_text(0.05, name);
  text.replace(text.find("seed: 7"), 7, "seed: " + std::to_string(seed));
  return read_scene(write_text(dir + "/" + name + ".yaml", text));
}

}  // namespace

TEST(RunBatch, TwoScenesAtOnceWriteWhatEachWritesAlone) {
  const std::string dir = fresh_dir("batch_same");
  const Scene a = tiny(dir, "a", 7), b = tiny(dir, "b", 8);
  RunOptions alone;
  alone.threads = 1;
  alone.out_dir = dir + "/alone-a";
  ASSERT_TRUE(run_scene(a, alone).ok);
  alone.out_dir = dir + "/alone-b";
  ASSERT_TRUE(run_scene(b, alone).ok);
  BatchOptions options;
  options.jobs = 2;
  options.threads_per_run = 1;
  const std::vector<BatchOutcome> done = run_batch({{a, dir + "/batch/a"}, {b, dir + "/batch/b"}}, options);
  ASSERT_EQ(done.size(), 2u);
  for (const BatchOutcome& d : done) {
    EXPECT_TRUE(d.started);
    EXPECT_TRUE(d.error.empty()) << d.error;
    EXPECT_TRUE(d.outcome.ok) << d.outcome.message;
    EXPECT_GT(d.outcome.snapshots, 1);
  }
  for (const char* name : {"a", "b"}) {
    const std::string at_once = final_snapshot(dir + "/batch/" + name), by_itself = final_snapshot(dir + "/alone-" + name);
    ASSERT_FALSE(at_once.empty());
    EXPECT_EQ(fs::path(at_once).filename(), fs::path(by_itself).filename());
    EXPECT_EQ(read_bytes(at_once), read_bytes(by_itself)) << name;
  }
  // (the two seeds give two different beds: the runs did not write each other's folders)
  EXPECT_NE(read_bytes(final_snapshot(dir + "/batch/a")), read_bytes(final_snapshot(dir + "/batch/b")));
}

TEST(RunBatch, ScenesWhoseFoldersWouldClashAreRefusedNamingBoth) {
  try {
    batch_folders({"x/drum.yaml", "y/drum.yml"}, "out");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("x/drum.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("y/drum.yml"), std::string::npos) << m;
  }
  EXPECT_EQ(batch_folders({"x/a.yaml", "y/b.yaml"}, "out"), (std::vector<std::string>{"out/a", "out/b"}));
}

TEST(RunBatch, AStopBeforeTheStartStartsNoRunAndBadOptionsAreRefused) {
  const std::string dir = fresh_dir("batch_stop");
  const Scene a = tiny(dir, "a", 7);
  std::atomic<int> stop{SIGTERM};
  BatchOptions options;
  options.stop = &stop;
  const std::vector<BatchOutcome> done = run_batch({{a, dir + "/a"}, {a, dir + "/a2"}}, options);
  for (const BatchOutcome& d : done) EXPECT_FALSE(d.started);
  EXPECT_FALSE(fs::exists(dir + "/a"));
  options.stop = nullptr;
  options.jobs = 0;
  EXPECT_THROW(run_batch({{a, dir + "/a"}}, options), std::invalid_argument);
  options.jobs = 1;
  options.threads_per_run = 0;
  EXPECT_THROW(run_batch({{a, dir + "/a"}}, options), std::invalid_argument);
}

TEST(RunBatch, TheProgramRunsTwoScenesAtOnceAndSaysHowEachEnded) {
  const std::string dir = fresh_dir("batch_cli");
  tiny(dir, "a", 7);
  tiny(dir, "b", 8);
  const std::string log = dir + "/stderr.txt";
  const std::string cmd = std::string(TUMBLE_BINARY) + " run " + dir + "/a.yaml " + dir + "/b.yaml --out " + dir +
                          "/runs --jobs 2 --threads 1 2> " + log;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_bytes(log);
  const std::string err = read_bytes(log);
  EXPECT_NE(err.find("2 runs, 2 at once, 1 threads each"), std::string::npos) << err;
  EXPECT_NE(err.find("[a] finished"), std::string::npos) << err;
  EXPECT_NE(err.find("[b] finished"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir + "/runs/a/run.log"));
  EXPECT_TRUE(fs::exists(dir + "/runs/b/checkpoint.bin"));
  // --resume takes one folder and at most one scene.
  const std::string bad = std::string(TUMBLE_BINARY) + " run --resume " + dir + "/runs/a " + dir + "/a.yaml " + dir +
                          "/b.yaml 2> " + log;
  EXPECT_NE(std::system(bad.c_str()), 0);
  EXPECT_NE(read_bytes(log).find("--resume takes one run folder"), std::string::npos) << read_bytes(log);
}
