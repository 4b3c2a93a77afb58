#include "checkpoint.hpp"

#include <algorithm>
#include <sstream>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"

namespace cganrrt::gan {
namespace fs = std::filesystem;

namespace {

torch::serialize::InputArchive open_archive(const fs::path& file, const torch::Device& device) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(file.string(), device);
  } catch (const c10::Error& e) {
    const std::string what = e.what_without_backtrace();
    throw core::InputError(file.string() +
                           ": not a readable checkpoint: " + what.substr(0, what.find('\n')));
  }
  return archive;
}

// "ngf (checkpoint 16, config 32), ..." for the model keys whose values differ.
std::string model_differences(ModelConfig a, ModelConfig b) {
  std::istringstream ya(core::ConfigWriter::to_yaml(a));
  std::istringstream yb(core::ConfigWriter::to_yaml(b));
  std::string la, lb, out;
  // "key: value" -> key, value
  const auto split = [](const std::string& line) {
    const std::size_t c = line.find(':');
    if (c == std::string::npos) return std::make_pair(line, std::string());
    return std::make_pair(line.substr(0, c), line.substr(std::min(line.size(), c + 2)));
  };
  while (std::getline(ya, la) && std::getline(yb, lb)) {
    if (la == lb) continue;
    const auto [key, theirs] = split(la);
    out += (out.empty() ? "" : ", ") + key + " (checkpoint " + theirs + ", config " +
           split(lb).second + ")";
  }
  return out;
}

}  // namespace

void save_checkpoint(const fs::path& file, Networks nets, const CheckpointState& state) {
  const Position& pos = state.position;
  torch::serialize::OutputArchive archive;
  torch::serialize::OutputArchive g, d, og, od;
  nets.g->save(g);
  nets.d->save(d);
  nets.opt_g.save(og);
  nets.opt_d.save(od);
  archive.write("generator", g);
  archive.write("discriminator", d);
  archive.write("opt_generator", og);
  archive.write("opt_discriminator", od);
  archive.write("position",
                torch::tensor({static_cast<double>(pos.epoch), static_cast<double>(pos.step),
                               pos.sum_d, pos.sum_gan, pos.sum_l1, pos.seconds},
                              torch::kFloat64));
  archive.write("best_score", torch::tensor(state.best_score, torch::kFloat64));
  archive.write("world_size", torch::tensor(static_cast<std::int64_t>(state.world_size)));
  archive.write("rng", at::detail::getDefaultCPUGenerator().get_state());
  archive.write("config", c10::IValue(state.config_yaml));
  archive.write("history", c10::IValue(state.history_csv));
  std::ostringstream bytes;
  archive.save_to(bytes);
  core::write_file_atomic(file.string(), bytes.str());
}

void load_weights(const fs::path& file, UNetGenerator& g_, Discriminator& d_,
                  const torch::Device& device_, const ModelConfig& model,
                  const std::string& source) {
  if (!fs::is_regular_file(file)) {
    throw core::InputError(file.string() +
                           ": no such checkpoint (--init takes a run's "
                           "checkpoint.pt or best.pt)");
  }
  torch::serialize::InputArchive archive = open_archive(file, device_);
  c10::IValue config_text;
  if (!archive.try_read("config", config_text) || !config_text.isString()) {
    throw core::InputError(file.string() +
                           ": not a cganrrt training checkpoint (an exported gen.pt holds the "
                           "generator only; use the run's checkpoint.pt or best.pt)");
  }
  GanConfig theirs;
  try {
    theirs = core::ConfigReader::read_string<GanConfig>(config_text.toStringRef(),
                                                        file.string() + " (its config)");
  } catch (const core::ConfigError& e) {
    throw core::InputError(std::string(e.what()) + " (written by another cganrrt version?)");
  }
  const std::string diff = model_differences(theirs.model, model);
  if (!diff.empty()) {
    throw core::InputError(file.string() + ": its model differs from " + source + " in " + diff +
                           "; --init needs the same model section");
  }
  torch::serialize::InputArchive g, d;
  archive.read("generator", g);
  archive.read("discriminator", d);
  g_->load(g);
  d_->load(d);
}

CheckpointState load_checkpoint(const fs::path& file, Networks nets, const torch::Device& device,
                                const std::string& config_yaml, int world_size) {
  torch::serialize::InputArchive archive = open_archive(file, device);
  c10::IValue config_text;
  archive.read("config", config_text);
  // Compared as read back, so that a key added since (with its default) is no difference.
  std::string theirs;
  try {
    GanConfig read = core::ConfigReader::read_string<GanConfig>(config_text.toStringRef(),
                                                                file.string() + " (its config)");
    theirs = core::ConfigWriter::to_yaml(read);
  } catch (const core::ConfigError& e) {
    throw core::InputError(std::string(e.what()) + " (written by another cganrrt version?)");
  }
  if (theirs != config_yaml) {
    throw core::InputError(file.string() +
                           ": was written with a different config (see config.yaml in the run "
                           "directory); resume with the same config or use a new --out");
  }
  torch::serialize::InputArchive g, d, og, od;
  archive.read("generator", g);
  archive.read("discriminator", d);
  archive.read("opt_generator", og);
  archive.read("opt_discriminator", od);
  nets.g->load(g);
  nets.d->load(d);
  nets.opt_g.load(og);
  nets.opt_d.load(od);
  torch::Tensor pos_t, best_t, rng;
  archive.read("position", pos_t);
  if (!archive.try_read("best_score", best_t)) archive.read("best_iou", best_t);  // older runs
  torch::Tensor world_t;
  const std::int64_t written_by =
      archive.try_read("world_size", world_t) ? world_t.item<std::int64_t>() : 1;
  if (written_by != world_size) {
    throw core::InputError(
        file.string() + ": was written by a run of " + std::to_string(written_by) +
        " rank(s); resume it with WORLD_SIZE=" + std::to_string(written_by) +
        " (its position counts steps of that many shares), or start a new run from its "
        "weights with --init");
  }
  archive.read("rng", rng);
  at::Generator generator = at::detail::getDefaultCPUGenerator();
  generator.set_state(rng);
  CheckpointState state;
  state.best_score = best_t.item<double>();
  c10::IValue history;
  archive.read("history", history);
  state.history_csv = history.toStringRef();
  state.config_yaml = config_yaml;
  state.world_size = world_size;
  const auto p = pos_t.accessor<double, 1>();
  state.position = {static_cast<int>(p[0]), static_cast<int>(p[1]), p[2], p[3], p[4], p[5]};
  return state;
}

}  // namespace cganrrt::gan
