#include "cganrrt/datagen/dataset.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/render.hpp"
#include "dataset_internal.hpp"

namespace cganrrt::datagen {
namespace fs = std::filesystem;

using detail::Clock;
using detail::read_manifest;
using detail::since;
using detail::split_name;
using detail::write_manifest;

namespace {

void prepare_directory(const DatagenConfig& config, const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    throw core::InputError(out.string() + ": cannot create the output directory: " + ec.message());
  }
  std::vector<fs::path> dirs;
  for (const Split split : kSplits) {
    dirs.push_back(out / split_name(split));
    if (config.ground_truth.headings) dirs.push_back((out / headings_file(0, split)).parent_path());
  }
  for (const fs::path& dir : dirs) {
    fs::create_directories(dir, ec);
    if (ec) throw core::InputError(dir.string() + ": cannot create: " + ec.message());
  }
  core::check_writable((out / "datagen.yaml").string());
  DatagenConfig copy = config;
  const std::string yaml = core::ConfigWriter::to_yaml(copy);
  const fs::path resolved = out / "datagen.yaml";
  if (fs::exists(resolved)) {
    // Compared as configs: a key added since, at its default, does not refuse an older dataset.
    DatagenConfig existing = core::ConfigReader::read_file<DatagenConfig>(resolved.string());
    if (core::ConfigWriter::to_yaml(existing) != yaml) {
      throw core::InputError(out.string() +
                             ": holds a dataset made with a different configuration "
                             "(see its datagen.yaml); use a new --out or the same settings");
    }
  } else {
    core::write_file_atomic(resolved.string(), yaml);
  }
  // Temporary files of a killed run are never read; remove them.
  core::remove_stale_temporaries(out.string());
  for (const fs::path& dir : dirs) core::remove_stale_temporaries(dir.string());
}

class Appender {
 public:
  explicit Appender(const fs::path& file) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw core::InputError(file.string() +
                             ": cannot open for appending: " + std::strerror(errno));
    }
  }
  ~Appender() {
    if (fd_ >= 0) ::close(fd_);
  }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;
  // One write per line, so a kill leaves at most one torn last line.
  void append(const std::string& line) {
    const std::string text = line + "\n";
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n != static_cast<ssize_t>(text.size())) {
      throw core::InputError(std::string("manifest write failed: ") + std::strerror(errno));
    }
  }

 private:
  int fd_ = -1;
};

}  // namespace

RunReport run_datagen(const DatagenConfig& config, const RunOptions& options) {
  const auto t0 = Clock::now();
  config.validate("datagen config");
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw core::InputError("--shard: expected I/K with 0 <= I < K, got " +
                           std::to_string(options.shard_index) + "/" +
                           std::to_string(options.shard_count));
  }
  if (options.threads < 1) throw core::InputError("--threads: expected at least 1");
  const fs::path out(options.out);
  prepare_directory(config, out);

  const fs::path manifest = out / manifest_name(options.shard_index, options.shard_count);
  std::map<std::size_t, std::string> done = read_manifest(manifest, out);
  write_manifest(manifest, done);  // drops torn or orphaned lines before appending

  RunReport report;
  std::vector<std::size_t> todo;
  const std::size_t total = total_samples(config);
  const auto wanted = [&](std::size_t i) {
    return options.splits.empty() || std::find(options.splits.begin(), options.splits.end(),
                                               split_of(config, i).split) != options.splits.end();
  };
  for (std::size_t i = static_cast<std::size_t>(options.shard_index); i < total;
       i += static_cast<std::size_t>(options.shard_count)) {
    if (!wanted(i)) continue;
    ++report.total;
    if (!done.count(i)) todo.push_back(i);
  }
  report.skipped = report.total - todo.size();

  Appender appender(manifest);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::size_t finished = report.skipped;
  const auto worker = [&] {
    try {
      for (;;) {
        if (failed || (options.should_stop && options.should_stop())) return;
        const std::size_t k = next++;
        if (k >= todo.size()) return;
        StageTimes times;
        const Sample s = make_sample(config, todo[k], &times);
        const auto te = Clock::now();
        const auto png =
            core::encode_png(core::hconcat(s.input, s.target), config.render.png_compression);
        const double encode = since(te);
        core::write_file_atomic(
            (out / sample_file(s.index, s.split)).string(),
            std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        if (s.headings.size() > 0) {
          core::save_gray_png((out / headings_file(s.index, s.split)).string(), s.headings.width(),
                              s.headings.height(), s.headings.cells());
        }
        const std::string line = manifest_line(s, png.size());
        std::lock_guard<std::mutex> lock(mutex);
        appender.append(line);
        done[s.index] = line;
        ++report.written;
        report.times.add(times);
        report.encode_seconds += encode;
        if (options.sample_written) options.sample_written(s, times, encode);
        ++finished;
        if (options.progress) options.progress(finished, report.total);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < options.threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  report.complete = report.skipped + report.written == report.total;
  if (report.complete) write_manifest(manifest, done);  // sorted: the same bytes every time
  report.seconds = since(t0);
  return report;
}

std::string describe(const GroundTruthConfig& truth) {
  const std::string runs = std::to_string(truth.rrt_runs) + " RRT runs each";
  if (truth.source == TruthSource::kRrt) return runs;
  char buf[64];
  std::snprintf(buf, sizeof buf, "the lattice corridor at slack %g", truth.lattice_slack);
  return truth.source == TruthSource::kLattice ? buf : runs + " and " + buf;
}

DatagenConfig read_dataset_config(const std::string& dir) {
  const fs::path resolved = fs::path(dir) / "datagen.yaml";
  if (!fs::exists(resolved)) {
    throw core::InputError(dir + ": no datagen.yaml; is this a dataset directory?");
  }
  return core::ConfigReader::read_file<DatagenConfig>(resolved.string());
}

std::size_t merge_shards(const std::string& out_dir) {
  const fs::path out(out_dir);
  const DatagenConfig config = read_dataset_config(out_dir);
  std::map<std::size_t, std::string> all;
  int shards = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("manifest-", 0) != 0) continue;
    ++shards;
    for (auto& [index, line] : read_manifest(entry.path(), out)) {
      if (!all.emplace(index, line).second) {
        throw core::InputError(out_dir + ": sample " + std::to_string(index) +
                               " appears in two shard manifests");
      }
    }
  }
  if (shards == 0) throw core::InputError(out_dir + ": no shard manifests (manifest-I-of-K.jsonl)");
  const std::size_t total = total_samples(config);
  if (all.size() != total) {
    throw core::InputError(out_dir + ": the shards hold " + std::to_string(all.size()) + " of " +
                           std::to_string(total) +
                           " samples; finish every shard (rerun it with the same --shard) first");
  }
  write_manifest(out / "manifest.jsonl", all);
  return all.size();
}

}  // namespace cganrrt::datagen
