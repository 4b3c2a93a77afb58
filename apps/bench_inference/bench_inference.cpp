// The generator's forward pass on the CPU as exported (transposed convolutions in the decoder) and
// with decoder blocks rewritten as 3x3 convolution + pixel shuffle (gan::inference_module), side
// by side in one process, at each thread count: the whole rewrite, then each block rewritten
// alone, with the largest difference between the outputs. The modules take turns pass by pass.
// --records FILE also writes each thread count's figures as cganrrt.timing/1 records.
#include <spdlog/spdlog.h>
#include <torch/csrc/jit/api/module.h>
#include <torch/script.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/memory.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/gan/predictor.hpp"
#include "cganrrt/gan/torchscript.hpp"
#include "cganrrt/planner/run_record.hpp"

namespace {

using cganrrt::gan::ModelConfig;

// Median milliseconds of `reps` forward passes of each module, the modules taking turns on every
// pass so that a slow spell of the machine falls on all of them alike; a few untimed passes first.
std::vector<double> median_ms(std::vector<torch::jit::Module*> modules, const torch::Tensor& x,
                              int reps) {
  torch::NoGradGuard no_grad;
  for (int i = 0; i < 5; ++i) {
    for (torch::jit::Module* m : modules) m->forward({x});
  }
  std::vector<std::vector<double>> ms(modules.size());
  for (int i = 0; i < reps; ++i) {
    for (std::size_t k = 0; k < modules.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      modules[k]->forward({x});
      ms[k].push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::vector<double> medians;
  for (auto& v : ms) medians.push_back(cganrrt::core::median(std::move(v)));
  return medians;
}

int run(const std::string& path, const std::vector<int>& threads, int reps,
        const std::string& records) {
  std::vector<nlohmann::ordered_json> lines;
  // Loading through the Predictor validates the file and sets up LibTorch as `plan` does.
  const ModelConfig config = cganrrt::gan::Predictor::load(path).config();
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", ""}};
  torch::jit::Module exported = torch::jit::load(path, torch::kCPU, extra);
  // Deterministic, so that the outputs can be compared; the timing is the same either way.
  exported.setattr("dropout_active", false);
  exported.setattr("batch_stats", false);
  const auto levels = static_cast<std::size_t>(config.levels);
  torch::jit::Module all =
      cganrrt::gan::inference_module(exported, config, std::vector<bool>(levels, true));
  torch::jit::Module chosen =
      cganrrt::gan::inference_module(exported, config, cganrrt::gan::multi_threaded_blocks(config));
  std::vector<torch::jit::Module> single;
  for (std::size_t i = 0; i < levels; ++i) {
    std::vector<bool> blocks(levels, false);
    blocks[i] = true;
    single.push_back(cganrrt::gan::inference_module(exported, config, blocks));
  }
  torch::manual_seed(1);
  const torch::Tensor x =
      torch::rand({1, config.in_channels(), config.image_size, config.image_size}) * 2 - 1;
  double diff = 0;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor a = exported.forward({x}).toTensor();
    diff = (a - all.forward({x}).toTensor()).abs().max().item<double>();
  }
  std::printf("model: %s (%d px, ngf %d, %d levels), %d timed passes per figure (median)\n",
              path.c_str(), config.image_size, config.ngf, config.levels, reps);
  std::printf("largest |output difference|, all blocks rewritten: %.2e (outputs in [-1, 1])\n",
              diff);
  for (const int t : threads) {
    cganrrt::gan::Predictor::set_threads(t);
    std::vector<torch::jit::Module*> modules{&exported, &all, &chosen};
    for (auto& m : single) modules.push_back(&m);
    const std::vector<double> ms = median_ms(modules, x, reps);
    const double base = ms[0];
    std::printf(
        "\n%d thread(s): transposed %.2f ms; all blocks rewritten %.2f ms (%.2fx); blocks "
        "of >= 16 px input rewritten (the Predictor's choice from 2 threads on) %.2f ms "
        "(%.2fx)\n",
        t, base, ms[1], base / ms[1], ms[2], base / ms[2]);
    nlohmann::ordered_json blocks;
    for (std::size_t i = levels; i-- > 0;) {
      const int side = config.image_size >> (i + 1);
      std::printf("  only up%zu rewritten (%d px in): %.2f ms (%+.2f ms)\n", i, side, ms[3 + i],
                  ms[3 + i] - base);
      blocks["up" + std::to_string(i) + " (" + std::to_string(side) + " px in)"] = ms[3 + i];
    }
    const nlohmann::ordered_json fields = {
        {"model", path}, {"threads", t}, {"reps", reps}, {"max_output_difference", diff}};
    const std::string row = std::to_string(t) + " thread" + (t == 1 ? "" : "s");
    lines.push_back(
        cganrrt::planner::timing_record("cganrrt-bench-inference", row, fields,
                                        {{"as exported", base},
                                         {"all blocks rewritten", ms[1]},
                                         {"the Predictor's blocks (>= 16 px in) rewritten", ms[2]}},
                                        nlohmann::ordered_json::object()));
    lines.push_back(cganrrt::planner::timing_record(
        "cganrrt-bench-inference", row + ", one block rewritten", fields, std::move(blocks),
        nlohmann::ordered_json::object()));
  }
  if (!records.empty()) cganrrt::planner::write_json_lines(records, lines);
  return 0;
}

// One new process's first forward pass against its warm ones, under one graph executor setting:
// "fixed" (the profiling executor's optimisation off, as the Predictor loads a model), "profiling"
// (LibTorch's default) or "frozen" (torch::jit::freeze, the dropout switches kept as attributes).
// Prints one JSON line: {"executor", "first_ms", "second_ms", "third_ms", "warm_ms"} (warm: the
// median of the 10 passes after the third); with `records`, also appends it there as a
// cganrrt.timing/1 record (one line per process, so that a loop of processes adds up).
int first_pass(const std::string& path, const std::string& executor, const std::string& records) {
  // Nothing runs before: a new process, as plan is.
  torch::jit::setGraphExecutorOptimize(executor != "profiling");
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", ""}};
  torch::jit::Module module = torch::jit::load(path, torch::kCPU, extra);
  const ModelConfig config = cganrrt::gan::parse_generator_metadata(extra["cganrrt.json"], path);
  module.eval();
  if (executor == "frozen")
    module = torch::jit::freeze(module, {{"dropout_active", "batch_stats"}});
  torch::manual_seed(1);
  const torch::Tensor x =
      torch::rand({1, config.in_channels(), config.image_size, config.image_size}) * 2 - 1;
  torch::NoGradGuard no_grad;
  const auto ms = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    module.forward({x});
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  const double first = ms();
  const double second = ms();
  const double third = ms();
  std::vector<double> warm;
  for (int i = 0; i < 10; ++i) warm.push_back(ms());
  const double warm_ms = cganrrt::core::median(warm);
  std::printf(
      "{\"executor\": \"%s\", \"first_ms\": %.3f, \"second_ms\": %.3f, \"third_ms\": %.3f, "
      "\"warm_ms\": %.3f}\n",
      executor.c_str(), first, second, third, warm_ms);
  if (!records.empty()) {
    std::ofstream out(records, std::ios::app);
    out << cganrrt::planner::timing_record(
               "cganrrt-bench-inference --first-pass", executor, {{"model", path}},
               {{"1st pass", first}, {"2nd", second}, {"3rd", third}, {"warm", warm_ms}},
               nlohmann::ordered_json::object())
               .dump()
        << "\n";
    if (!out) throw cganrrt::core::InputError(records + ": cannot append the record");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  cganrrt::core::keep_large_buffers_mapped();  // as the cganrrt executable does
  CLI::App app{
      "Generator inference: transposed convolutions against the 3x3 + pixel shuffle rewrite"};
  std::string model;
  std::vector<int> threads{1, 2};
  int reps = 30;
  app.add_option("--model", model, "gen.pt")->required()->check(CLI::ExistingFile);
  app.add_option("--threads", threads, "LibTorch thread counts")->delimiter(',');
  app.add_option("--reps", reps, "Timed passes per figure")->check(CLI::PositiveNumber);
  std::string executor;
  app.add_option("--first-pass", executor,
                 "Instead: this process's first pass against its warm ones, with the graph "
                 "executor fixed (as plan loads a model), profiling (LibTorch's default) or frozen")
      ->check(CLI::IsMember({"fixed", "profiling", "frozen"}));
  std::string records;
  app.add_option("--records", records,
                 "Also write each thread count's figures as cganrrt.timing/1 records (JSON Lines); "
                 "with --first-pass, append the process's record");
  CLI11_PARSE(app, argc, argv);
  try {
    if (!records.empty()) cganrrt::core::check_writable(records);
    if (!executor.empty()) return first_pass(model, executor, records);
    return run(model, threads, reps, records);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
