// The real program killed at random moments (SIGKILL, at least 20 times) and resumed from
// its last checkpoint until the run completes: the final state equals the uninterrupted
// run's byte for byte. And SIGTERM: exit status 143, a checkpoint, a resumable run.
#include "test_checkpoint_scene.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

using namespace tumble::test;
namespace fs = std::filesystem;

namespace {

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, TUMBLE_BINARY, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// Waits for pid; the raw status.
//
// A child killed by a signal cannot unregister its OpenMP runtime: LLVM's libomp keeps one
// registration file per process in /dev/shm, named by pid and uid, and removes it at exit. A
// later process that is given the same pid finds the file and may abort ("OMP: Error #15:
// Initializing libomp.so.5, but found unknown library already initialized"; CI hit it once in
// a sanitized test, after this test's kills had left hundreds of files over many runs). So the
// killed child's file is removed while the child is still a zombie, whose pid no other process
// can have, and only then is the child reaped.
int wait_for(pid_t pid) {
  siginfo_t info{};
  while (waitid(P_PID, pid, &info, WEXITED | WNOWAIT) < 0 && errno == EINTR) {}
  if (info.si_code == CLD_KILLED || info.si_code == CLD_DUMPED)
    std::remove(("/dev/shm/__KMP_REGISTERED_LIB_" + std::to_string(pid) + "_" + std::to_string(getuid())).c_str());
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  return status;
}

std::vector<std::string> start_or_resume(const std::string& scene, const std::string& out) {
  if (fs::exists(out + "/checkpoint.bin") || fs::exists(out + "/checkpoint.prev.bin"))
    return {TUMBLE_BINARY, "run", "--resume", out};
  return {TUMBLE_BINARY, "run", scene, "--out", out};
}

}  // namespace

TEST(CheckpointKill, TwentyFourRandomKillsThenResumeEqualsUninterruptedRun) {
  const std::string dir = fresh_dir("kill");
  const std::string scene = write_text(dir + "/tiny.yaml", tiny_scene_text());
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  ASSERT_EQ(wait_for(spawn({TUMBLE_BINARY, "run", scene, "--out", dir + "/straight"})), 0);
  const double run_s = std::chrono::duration<double>(clock::now() - t0).count();

  // Kill moments uniform in [0, run_s / 6]: a run survives, on average, a twelfth of its length
  // between kills, so at least 20 kills land before it completes.
  std::mt19937 rng(12345);
  double max_delay = run_s / 6;
  const std::string out = dir + "/killed";
  int kills = 0, completed = 0;
  for (int attempt = 0; attempt < 300 && kills < 24; ++attempt) {
    const pid_t pid = spawn(start_or_resume(scene, out));
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(std::uniform_real_distribution<double>(0, max_delay)(rng)));
    kill(pid, SIGKILL);
    const int status = wait_for(pid);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
      ++kills;
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      // Finished before 24 kills (the machine got faster than when run_s was measured):
      // start the chain again with shorter delays, so the kills counted are of one run.
      ++completed;
      fs::remove_all(out);
      kills = 0;
      max_delay /= 2;
    } else {
      FAIL() << "unexpected status " << status;
    }
  }
  EXPECT_GE(kills, 20);
  // Resume to the end without further kills.
  ASSERT_EQ(wait_for(spawn(start_or_resume(scene, out))), 0);
  const std::string last = final_snapshot(dir + "/straight");
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(fs::path(final_snapshot(out)).filename(), fs::path(last).filename());
  EXPECT_EQ(read_bytes(final_snapshot(out)), read_bytes(last)) << kills << " kills";
  for (const auto& e : fs::directory_iterator(fs::path(dir + "/straight") / "snapshots"))
    EXPECT_EQ(read_bytes(out + "/snapshots/" + e.path().filename().string()), read_bytes(e.path().string())) << e.path();
  EXPECT_EQ(read_bytes(out + "/timeseries.csv"), read_bytes(dir + "/straight/timeseries.csv"));
  RecordProperty("kills", kills);
  std::printf("uninterrupted run %.2f s wall; %d kills of one run; %d restarts of the chain\n", run_s, kills, completed);
}

TEST(CheckpointKill, SigtermWritesACheckpointAndExits143ThenResumes) {
  const std::string dir = fresh_dir("term");
  const std::string scene = write_text(dir + "/tiny.yaml", tiny_scene_text(0.05));
  ASSERT_EQ(wait_for(spawn({TUMBLE_BINARY, "run", scene, "--out", dir + "/straight"})), 0);
  const std::string out = dir + "/term";
  const pid_t pid = spawn({TUMBLE_BINARY, "run", scene, "--out", out});
  // Wait until the run is under way (its time series has rows), then ask it to stop.
  for (int i = 0; i < 2000 && (!fs::exists(out + "/timeseries.csv") || fs::file_size(out + "/timeseries.csv") < 300); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGTERM);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 143);
  ASSERT_TRUE(fs::exists(out + "/checkpoint.bin"));
  EXPECT_NE(read_bytes(out + "/run.log").find("stopped by signal 15"), std::string::npos);
  ASSERT_EQ(wait_for(spawn({TUMBLE_BINARY, "run", "--resume", out})), 0);
  EXPECT_EQ(read_bytes(final_snapshot(out)), read_bytes(final_snapshot(dir + "/straight")));
}
