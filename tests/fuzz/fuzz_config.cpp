// The strict YAML config reader, on the two largest typed configs (datagen and GAN training) and
// the planner's, each followed by its own range checks.
#include "cganrrt/core/config.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "fuzz_target.hpp"

namespace {
struct PlanFile {
  cganrrt::planner::PlannerConfig planner;
  template <class A>
  void serialize(A& a) {
    a.visit("planner", planner);
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using cganrrt::core::ConfigReader;
  const std::string text = cganrrt::fuzz::as_text(data, size);
  cganrrt::fuzz::expect_clean([&] {
    ConfigReader::read_string<cganrrt::datagen::DatagenConfig>(text, "fuzz").validate("fuzz");
  });
  cganrrt::fuzz::expect_clean([&] {
    ConfigReader::read_string<cganrrt::gan::GanConfig>(text, "fuzz").model.validate("fuzz");
  });
  cganrrt::fuzz::expect_clean([&] { ConfigReader::read_string<PlanFile>(text, "fuzz"); });
  return 0;
}
