#include "cganrrt/core/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "cganrrt/core/files.hpp"

namespace cganrrt::core {

std::string Limits::describe() const {
  std::ostringstream out;
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    out << "a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  } else if (has_lo) {
    out << "a number " << (lo_open ? "> " : ">= ") << lo;
  } else if (has_hi) {
    out << "a number <= " << hi;
  } else {
    out << "a number";
  }
  return out.str();
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  std::string message = "unknown key";
  if (!best.empty()) message += " (did you mean '" + best + "'?)";
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return message + "; known keys here: " + list;
}

struct ConfigReader::Impl {
  struct Frame {
    YAML::Node node;
    std::string path;
    std::vector<std::string> known;
  };
  std::string source;
  std::vector<Frame> stack;

  std::string key_path(const char* key) const {
    const std::string& base = stack.back().path;
    return base.empty() ? std::string(key) : base + "." + key;
  }
};

ConfigReader::ConfigReader(const std::string& yaml_text, const std::string& source)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = source;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": line " + std::to_string(e.mark.line + 1) +
                      ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw ConfigError(source + ": expected a mapping of keys to values at the top level");
  }
  impl_->stack.push_back({root, "", {}});
}

ConfigReader::~ConfigReader() = default;

std::string ConfigReader::load_text(const std::string& path) {
  return ::cganrrt::core::read_file(path);
}

void ConfigReader::fail(const char* key, const std::string& message) const {
  throw ConfigError(impl_->source + ": " + impl_->key_path(key) + ": " + message);
}

bool ConfigReader::read_scalar_text(const char* key, std::string& out) {
  auto& frame = impl_->stack.back();
  frame.known.emplace_back(key);
  const YAML::Node node = frame.node[key];
  if (!node.IsDefined()) return false;
  if (!node.IsScalar()) fail(key, "expected a single value, got a list or mapping");
  out = node.Scalar();
  return true;
}

namespace {
template <class Int>
bool parse_integer(const std::string& text, Int& out) {
  std::istringstream in(text);
  long double v = 0;
  if (!(in >> v) || !(in >> std::ws).eof()) return false;
  if (v != std::floor(v)) return false;
  if (v < static_cast<long double>(std::numeric_limits<Int>::min()) ||
      v > static_cast<long double>(std::numeric_limits<Int>::max())) {
    return false;
  }
  out = static_cast<Int>(v);
  return true;
}

bool parse_double(const std::string& text, double& out) {
  if (text == ".inf" || text == "inf") {
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  std::istringstream in(text);
  double v = 0;
  if (!(in >> v) || !(in >> std::ws).eof()) return false;
  out = v;
  return true;
}
}  // namespace

void ConfigReader::visit(const char* key, double& value, Limits limits) {
  std::string text;
  if (!read_scalar_text(key, text)) return;
  double v = 0;
  if (!parse_double(text, v) || std::isnan(v)) fail(key, "expected a number, got '" + text + "'");
  if (!limits.accepts(v)) fail(key, "expected " + limits.describe() + ", got " + text);
  value = v;
}

namespace {
template <class Int>
void read_integer(ConfigReader& reader, const char* key, const std::string& text, Int& value,
                  const Limits& limits) {
  Int v{};
  if (!parse_integer(text, v)) {
    reader.fail(key, "expected an integer" + std::string(std::is_unsigned_v<Int> ? " >= 0" : "") +
                         ", got '" + text + "'");
  }
  if (!limits.accepts(static_cast<double>(v))) {
    reader.fail(key, "expected " + limits.describe() + ", got " + text);
  }
  value = v;
}
}  // namespace

void ConfigReader::visit(const char* key, int& value, Limits limits) {
  std::string text;
  if (read_scalar_text(key, text)) read_integer(*this, key, text, value, limits);
}
void ConfigReader::visit(const char* key, std::int64_t& value, Limits limits) {
  std::string text;
  if (read_scalar_text(key, text)) read_integer(*this, key, text, value, limits);
}
void ConfigReader::visit(const char* key, std::uint64_t& value, Limits limits) {
  std::string text;
  if (read_scalar_text(key, text)) read_integer(*this, key, text, value, limits);
}

void ConfigReader::visit(const char* key, bool& value) {
  std::string text;
  if (!read_scalar_text(key, text)) return;
  if (text == "true" || text == "True" || text == "yes" || text == "on") {
    value = true;
  } else if (text == "false" || text == "False" || text == "no" || text == "off") {
    value = false;
  } else {
    fail(key, "expected true or false, got '" + text + "'");
  }
}

void ConfigReader::visit(const char* key, std::string& value) {
  std::string text;
  if (read_scalar_text(key, text)) value = text;
}

namespace {
YAML::Node sequence_node(ConfigReader& reader, const YAML::Node& parent, const char* key) {
  const YAML::Node node = parent[key];
  if (node.IsDefined() && !node.IsSequence()) reader.fail(key, "expected a list like [1, 2]");
  return node;
}
}  // namespace

void ConfigReader::visit(const char* key, std::vector<double>& value, Limits limits) {
  auto& frame = impl_->stack.back();
  frame.known.emplace_back(key);
  const YAML::Node node = sequence_node(*this, frame.node, key);
  if (!node.IsDefined()) return;
  std::vector<double> out;
  for (const auto& item : node) {
    double v = 0;
    if (!item.IsScalar() || !parse_double(item.Scalar(), v) || std::isnan(v)) {
      fail(key, "expected a list of numbers");
    }
    if (!limits.accepts(v)) {
      fail(key, "expected every item to be " + limits.describe() + ", got " + item.Scalar());
    }
    out.push_back(v);
  }
  value = std::move(out);
}

void ConfigReader::visit(const char* key, std::vector<std::string>& value) {
  auto& frame = impl_->stack.back();
  frame.known.emplace_back(key);
  const YAML::Node node = sequence_node(*this, frame.node, key);
  if (!node.IsDefined()) return;
  std::vector<std::string> out;
  for (const auto& item : node) {
    if (!item.IsScalar()) fail(key, "expected a list of strings");
    out.push_back(item.Scalar());
  }
  value = std::move(out);
}

bool ConfigReader::push(const char* key) {
  auto& frame = impl_->stack.back();
  frame.known.emplace_back(key);
  const YAML::Node node = frame.node[key];
  if (!node.IsDefined() || node.IsNull()) return false;
  if (!node.IsMap()) fail(key, "expected a mapping of keys to values");
  impl_->stack.push_back({node, impl_->key_path(key), {}});
  return true;
}

void ConfigReader::pop() {
  const Impl::Frame& frame = impl_->stack.back();
  for (const auto& item : frame.node) {
    if (!item.first.IsScalar()) fail("?", "a key must be a plain name, not a list or mapping");
    const std::string name = item.first.Scalar();
    if (std::find(frame.known.begin(), frame.known.end(), name) != frame.known.end()) continue;
    const std::string message = unknown_key_message(name, frame.known);
    fail(name.c_str(), message);
  }
  impl_->stack.pop_back();
}

void ConfigReader::finish() { pop(); }

struct ConfigWriter::Impl {
  YAML::Emitter out;
  bool closed = false;
};

ConfigWriter::ConfigWriter() : impl_(std::make_unique<Impl>()) { impl_->out << YAML::BeginMap; }
ConfigWriter::~ConfigWriter() = default;

namespace {
// The shortest text that reads back as the same double.
std::string shortest(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}
}  // namespace

void ConfigWriter::visit(const char* key, double& value, Limits) {
  impl_->out << YAML::Key << key << YAML::Value << shortest(value);
}
void ConfigWriter::visit(const char* key, int& value, Limits) {
  impl_->out << YAML::Key << key << YAML::Value << value;
}
void ConfigWriter::visit(const char* key, std::int64_t& value, Limits) {
  impl_->out << YAML::Key << key << YAML::Value << value;
}
void ConfigWriter::visit(const char* key, std::uint64_t& value, Limits) {
  impl_->out << YAML::Key << key << YAML::Value << value;
}
void ConfigWriter::visit(const char* key, bool& value) {
  impl_->out << YAML::Key << key << YAML::Value << value;
}
void ConfigWriter::visit(const char* key, std::string& value) {
  impl_->out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << value;
}
void ConfigWriter::visit(const char* key, std::vector<double>& value, Limits) {
  std::vector<std::string> text;
  for (const double v : value) text.push_back(shortest(v));
  impl_->out << YAML::Key << key << YAML::Value << YAML::Flow << text;
}
void ConfigWriter::visit(const char* key, std::vector<std::string>& value) {
  impl_->out << YAML::Key << key << YAML::Value << YAML::Flow << value;
}
void ConfigWriter::begin_map(const char* key) {
  impl_->out << YAML::Key << key << YAML::Value << YAML::BeginMap;
}
void ConfigWriter::end_map() { impl_->out << YAML::EndMap; }

std::string ConfigWriter::str() {
  if (!impl_->closed) {
    impl_->out << YAML::EndMap;
    impl_->closed = true;
  }
  return std::string(impl_->out.c_str()) + "\n";
}

namespace {
std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

void LimitChecker::visit(const char* key, double& value, Limits limits) {
  if (std::isnan(value) || !limits.accepts(value)) {
    throw InputError(prefix_ + key + ": expected " + limits.describe() + ", got " +
                     number_text(value));
  }
}

void LimitChecker::check_integer(const char* key, double value, const Limits& limits) {
  if (!limits.accepts(value)) {
    throw InputError(prefix_ + key + ": expected " + limits.describe() + ", got " +
                     number_text(value));
  }
}

void LimitChecker::visit(const char* key, std::vector<double>& value, Limits limits) {
  for (double v : value) {
    if (std::isnan(v) || !limits.accepts(v)) {
      throw InputError(prefix_ + key + ": expected every item to be " + limits.describe() +
                       ", got " + number_text(v));
    }
  }
}

}  // namespace cganrrt::core
