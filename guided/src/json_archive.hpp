#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/enum.hpp"

namespace cganrrt::guided::detail {

// (Not installed.) Writes a config struct (see core/config.hpp) as a JSON object, so reports carry
// the resolved configuration of their run.
class JsonArchive {
 public:
  template <class T>
  static nlohmann::json to_json(T value) {
    JsonArchive a;
    value.serialize(a);
    return a.json_;
  }

  template <class T, std::enable_if_t<!std::is_enum_v<T> && !std::is_class_v<T>, int> = 0>
  void visit(const char* key, T& value, core::Limits = {}) {
    json_[key] = value;
  }
  void visit(const char* key, std::string& value) { json_[key] = value; }
  template <class T>
  void visit(const char* key, std::vector<T>& value, core::Limits = {}) {
    json_[key] = value;
  }
  template <class T>
  void visit(const char* key, std::optional<T>& value, core::Limits limits = {}) {
    if (!value) {
      json_[key] = nullptr;
      return;
    }
    visit(key, *value, limits);
  }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void visit(const char* key, E& value) {
    json_[key] = std::string(core::enum_name(value));
  }
  template <class T, class = decltype(std::declval<T&>().serialize(std::declval<JsonArchive&>()))>
  void visit(const char* key, T& value) {
    json_[key] = to_json(value);
  }

 private:
  nlohmann::json json_ = nlohmann::json::object();
};

}  // namespace cganrrt::guided::detail
