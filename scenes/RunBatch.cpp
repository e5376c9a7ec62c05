#include "scenes/RunBatch.hpp"

#include "scenes/InputError.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

namespace tumble {

std::vector<BatchOutcome> run_batch(const std::vector<BatchRun>& runs, const BatchOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("run_batch: jobs must be >= 1, got " + std::to_string(options.jobs));
  if (options.threads_per_run < 1)
    throw std::invalid_argument("run_batch: threads_per_run must be >= 1, got " + std::to_string(options.threads_per_run));
  std::vector<BatchOutcome> outcomes(runs.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t k = next++; k < runs.size(); k = next++) {
      if (options.stop && options.stop->load()) return;  // (the others are not started either)
      RunOptions opt;
      opt.out_dir = runs[k].out_dir;
      opt.threads = options.threads_per_run;
      opt.until_s = options.until_s;
      opt.stop = options.stop;
      if (options.progress) opt.progress = [&options, k](const RunProgress& p) { options.progress(k, p); };
      if (options.log) opt.log = [&options, k](const std::string& line) { options.log(k, line); };
      outcomes[k].started = true;
      try {
        outcomes[k].outcome = run_scene(runs[k].scene, opt);
      } catch (const std::exception& e) {
        outcomes[k].error = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t jobs = std::min(runs.size(), static_cast<std::size_t>(options.jobs));
  for (std::size_t j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  return outcomes;
}

std::vector<std::string> batch_folders(const std::vector<std::string>& scene_files, const std::string& out_dir) {
  std::vector<std::string> folders;
  std::map<std::string, std::string> first_of;  // folder -> the scene file that took it
  for (const std::string& file : scene_files) {
    const std::string folder = (std::filesystem::path(out_dir) / std::filesystem::path(file).stem()).string();
    const auto [at, fresh] = first_of.emplace(folder, file);
    if (!fresh)
      throw InputError(file, 0, "", "its run folder " + folder + " is also " + at->second +
                                        "'s: give the scene files different names, or run them apart");
    folders.push_back(folder);
  }
  return folders;
}

}  // namespace tumble
