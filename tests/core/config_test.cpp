#include <gtest/gtest.h>

#include <string>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"

namespace cganrrt::core {
namespace {

enum class Mode { kFast, kSlow };
constexpr std::array<std::pair<Mode, std::string_view>, 2> enum_names(Mode) {
  return {{{Mode::kFast, "fast"}, {Mode::kSlow, "slow"}}};
}

struct Inner {
  double step_size = 6.0;
  int count = 3;
  template <class A>
  void serialize(A& a) {
    a.visit("step_size", step_size, positive());
    a.visit("count", count, non_negative());
  }
};

struct Outer {
  Inner planner;
  Mode mode = Mode::kFast;
  std::string name = "x";
  bool flag = false;
  std::uint64_t seed = 1;
  std::vector<double> weights{0.5, 0.5};
  template <class A>
  void serialize(A& a) {
    a.visit("planner", planner);
    a.visit("mode", mode);
    a.visit("name", name);
    a.visit("flag", flag);
    a.visit("seed", seed);
    a.visit("weights", weights, non_negative());
  }
};

std::string error_of(const std::string& yaml) {
  try {
    ConfigReader::read_string<Outer>(yaml, "configs/x.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Config, ReadsValuesAndKeepsDefaults) {
  const Outer c = ConfigReader::read_string<Outer>(
      "planner:\n  step_size: 4.5\nmode: slow\nseed: 42\nweights: [1, 2]\n", "t");
  EXPECT_DOUBLE_EQ(c.planner.step_size, 4.5);
  EXPECT_EQ(c.planner.count, 3);
  EXPECT_EQ(c.mode, Mode::kSlow);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.weights, (std::vector<double>{1, 2}));
  EXPECT_EQ(c.name, "x");
}

TEST(Config, EmptyDocumentGivesDefaults) {
  const Outer c = ConfigReader::read_string<Outer>("", "t");
  EXPECT_DOUBLE_EQ(c.planner.step_size, 6.0);
}

TEST(Config, UnknownKeyNamesDottedPathAndSuggestion) {
  const std::string e = error_of("planner:\n  step_sise: 3\n");
  EXPECT_NE(e.find("configs/x.yaml: planner.step_sise: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'step_size'"), std::string::npos) << e;
}

TEST(Config, OutOfRangeValueSaysExpectedAndGot) {
  EXPECT_EQ(error_of("planner:\n  step_size: -3\n"),
            "configs/x.yaml: planner.step_size: expected a number > 0, got -3");
}

TEST(Config, WrongTypes) {
  EXPECT_NE(error_of("planner:\n  step_size: fast\n").find("expected a number, got 'fast'"),
            std::string::npos);
  EXPECT_NE(error_of("planner:\n  count: 2.5\n").find("expected an integer"), std::string::npos);
  EXPECT_NE(error_of("seed: -1\n").find("expected an integer >= 0"), std::string::npos);
  EXPECT_NE(error_of("mode: medium\n").find("expected one of fast, slow, got 'medium'"),
            std::string::npos);
  EXPECT_NE(error_of("flag: maybe\n").find("expected true or false"), std::string::npos);
  EXPECT_NE(error_of("planner: 3\n").find("planner: expected a mapping"), std::string::npos);
  EXPECT_NE(error_of("weights: 3\n").find("expected a list"), std::string::npos);
  EXPECT_NE(error_of("weights: [1, -1]\n").find("expected every item"), std::string::npos);
}

TEST(Config, InvalidYamlNamesLine) {
  const std::string e = error_of("planner:\n  step_size: [1,\n");
  EXPECT_NE(e.find("configs/x.yaml: line"), std::string::npos) << e;
}

TEST(Config, WriterRoundTrips) {
  Outer c;
  c.planner.step_size = 0.1;
  c.mode = Mode::kSlow;
  c.name = "a: b";
  c.seed = 18446744073709551615ull;
  c.weights = {0.25, 3};
  const std::string yaml = ConfigWriter::to_yaml(c);
  const Outer back = ConfigReader::read_string<Outer>(yaml, "round trip");
  EXPECT_DOUBLE_EQ(back.planner.step_size, 0.1);
  EXPECT_EQ(back.mode, Mode::kSlow);
  EXPECT_EQ(back.name, "a: b");
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.weights, c.weights);
}

TEST(Config, MissingFileIsInputError) {
  EXPECT_THROW(ConfigReader::read_file<Outer>("/nonexistent/x.yaml"), InputError);
}

}  // namespace
}  // namespace cganrrt::core
