#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

// "unknown key (did you mean 'x'?); known keys here: a, b" for a key that is not among `known`.
std::string unknown_key_message(const std::string& key, const std::vector<std::string>& known);

// Typed configuration. A config struct lists its fields once:
//   template <class A> void serialize(A& a) {
//     a.visit("step_size", step_size, positive());
//     a.visit("sampler", sampler);          // a nested config struct
//   }
// ConfigReader fills it from YAML strictly (an unknown key, a wrong type or a value out of its
// limits is a ConfigError naming the file and the dotted key path); ConfigWriter writes it back, so
// every run can save its resolved configuration. Keys missing from the file keep their defaults.

// Accepted range of a numeric field; a value is always finite (no field takes inf or nan).
struct Limits {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  std::string describe() const;
  bool accepts(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  }
};
inline Limits any_number() { return {}; }
inline Limits positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
inline Limits non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
inline Limits between(double lo, double hi) { return {lo, hi, false}; }
inline Limits at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false}; }

class ConfigReader {
 public:
  ~ConfigReader();
  ConfigReader(const ConfigReader&) = delete;
  ConfigReader& operator=(const ConfigReader&) = delete;

  // `source` names the input in messages (usually the file path).
  template <class T>
  static T read_string(const std::string& yaml_text, const std::string& source) {
    ConfigReader reader(yaml_text, source);
    T value{};
    value.serialize(reader);
    reader.finish();
    return value;
  }
  template <class T>
  static T read_file(const std::string& path) {
    return read_string<T>(load_text(path), path);
  }
  // Reads only the mapping under `key` (e.g. "planner") of a larger file.
  template <class T>
  static T read_section(const std::string& yaml_text, const std::string& source, const char* key) {
    ConfigReader reader(yaml_text, source);
    T value{};
    reader.visit(key, value);
    reader.finish();
    return value;
  }

  void visit(const char* key, double& value, Limits limits = {});
  void visit(const char* key, int& value, Limits limits = {});
  void visit(const char* key, std::int64_t& value, Limits limits = {});
  void visit(const char* key, std::uint64_t& value, Limits limits = {});
  void visit(const char* key, bool& value);
  void visit(const char* key, std::string& value);
  void visit(const char* key, std::vector<double>& value, Limits limits = {});
  void visit(const char* key, std::vector<std::string>& value);

  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void visit(const char* key, E& value) {
    std::string name;
    if (!read_scalar_text(key, name)) return;
    if (auto parsed = parse_enum<E>(name)) {
      value = *parsed;
    } else {
      fail(key, "expected one of " + enum_choices<E>() + ", got '" + name + "'");
    }
  }

  template <class T, class = decltype(std::declval<T&>().serialize(std::declval<ConfigReader&>()))>
  void visit(const char* key, T& value) {
    if (!push(key)) return;
    value.serialize(*this);
    pop();
  }

  // Throws ConfigError "source: path.key: message".
  [[noreturn]] void fail(const char* key, const std::string& message) const;

 private:
  struct Impl;
  ConfigReader(const std::string& yaml_text, const std::string& source);
  static std::string load_text(const std::string& path);
  bool read_scalar_text(const char* key, std::string& out);
  bool push(const char* key);
  void pop();
  void finish();
  std::unique_ptr<Impl> impl_;
};

class ConfigWriter {
 public:
  ConfigWriter();
  ~ConfigWriter();
  ConfigWriter(const ConfigWriter&) = delete;
  ConfigWriter& operator=(const ConfigWriter&) = delete;

  template <class T>
  static std::string to_yaml(T& value) {
    ConfigWriter writer;
    value.serialize(writer);
    return writer.str();
  }
  // Writes `value` under `key` into this writer (for files with several sections).
  template <class T>
  void section(const char* key, T& value) {
    visit(key, value);
  }

  void visit(const char* key, double& value, Limits = {});
  void visit(const char* key, int& value, Limits = {});
  void visit(const char* key, std::int64_t& value, Limits = {});
  void visit(const char* key, std::uint64_t& value, Limits = {});
  void visit(const char* key, bool& value);
  void visit(const char* key, std::string& value);
  void visit(const char* key, std::vector<double>& value, Limits = {});
  void visit(const char* key, std::vector<std::string>& value);

  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void visit(const char* key, E& value) {
    std::string name(enum_name(value));
    visit(key, name);
  }

  template <class T, class = decltype(std::declval<T&>().serialize(std::declval<ConfigWriter&>()))>
  void visit(const char* key, T& value) {
    begin_map(key);
    value.serialize(*this);
    end_map();
  }

  // The YAML text; ends the writer.
  std::string str();

 private:
  struct Impl;
  void begin_map(const char* key);
  void end_map();
  std::unique_ptr<Impl> impl_;
};

// Checks a config struct built in code (a front end's arguments, not a file) against the limits
// its serialize() declares: throws InputError "key: expected a number > 0, got -5", with nested
// structs' keys dotted ("vehicle.turning_radius"). The same words for the same bad value whatever
// the front end: the command line, Python or a C++ caller.
class LimitChecker {
 public:
  template <class T>
  static void check(T& value) {
    LimitChecker checker;
    value.serialize(checker);
  }

  void visit(const char* key, double& value, Limits limits = {});
  void visit(const char* key, int& value, Limits limits = {}) { check_integer(key, value, limits); }
  void visit(const char* key, std::int64_t& value, Limits limits = {}) {
    check_integer(key, static_cast<double>(value), limits);
  }
  void visit(const char* key, std::uint64_t& value, Limits limits = {}) {
    check_integer(key, static_cast<double>(value), limits);
  }
  void visit(const char*, bool&) {}
  void visit(const char*, std::string&) {}
  void visit(const char* key, std::vector<double>& value, Limits limits = {});
  void visit(const char*, std::vector<std::string>&) {}
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void visit(const char*, E&) {}
  // An optional field is checked when it is set.
  template <class T>
  void visit(const char* key, std::optional<T>& value, Limits limits = {}) {
    if (value) visit(key, *value, limits);
  }
  template <class T, class = decltype(std::declval<T&>().serialize(std::declval<LimitChecker&>()))>
  void visit(const char* key, T& value) {
    const std::size_t size = prefix_.size();
    prefix_ += key;
    prefix_ += '.';
    value.serialize(*this);
    prefix_.resize(size);
  }

 private:
  void check_integer(const char* key, double value, const Limits& limits);
  std::string prefix_;
};

}  // namespace cganrrt::core
