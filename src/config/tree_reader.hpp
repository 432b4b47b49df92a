#pragma once
// Reading the TOML tree of a configuration file: the type names of its nodes, and TreeReader,
// which reads numbers, arrays, tables and joint coordinates and fails with the source, the
// line and the key (ReadError, caught in parse_config). Internal to the config library.

#include <cmath>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "tmbs/model/notation.hpp"

namespace tmbs::config::detail {

/// An error raised while reading the TOML tree, caught in parse_config.
struct ReadError {
  std::string message;
};

inline const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

/// Reads the TOML tree, prefixing each message with the source and line.
class TreeReader {
 public:
  explicit TreeReader(std::string_view source_name) : source_name_(source_name) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& key,
                         const std::string& problem) const {
    std::string message(source_name_);
    if (node != nullptr && node->source().begin.line > 0) {
      message += ":" + std::to_string(node->source().begin.line);
    }
    message += ": ";
    if (!key.empty()) {
      message += "key '" + key + "': ";
    }
    message += problem;
    throw ReadError{message};
  }

  /// Refuses keys of `table` not in `allowed`.
  void check_keys(const toml::table& table, const std::string& path,
                  std::initializer_list<std::string_view> allowed) const {
    check_keys(table, path, std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  void check_keys(const toml::table& table, const std::string& path,
                  std::span<const std::string_view> allowed) const {
    for (const auto& [key, node] : table) {
      bool known = false;
      for (const std::string_view name : allowed) {
        known = known || key.str() == name;
      }
      if (!known) {
        std::string list;
        for (const std::string_view name : allowed) {
          list += (list.empty() ? "" : ", ") + std::string(name);
        }
        fail(&node, join(path, std::string(key.str())),
             "unknown key (expected one of: " + list + ")");
      }
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const toml::table* optional_table(const toml::table& parent, const std::string& path,
                                    std::string_view key) const {
    const toml::node* node = parent.get(key);
    if (node == nullptr) {
      return nullptr;
    }
    if (!node->is_table()) {
      fail(node, join(path, std::string(key)),
           std::string("expected a table, found ") + type_name(*node));
    }
    return node->as_table();
  }

  const toml::table& table(const toml::table& parent, const std::string& path, std::string_view key,
                           const toml::node* where) const {
    const toml::table* found = optional_table(parent, path, key);
    if (found == nullptr) {
      fail(where, join(path, std::string(key)), "missing table");
    }
    return *found;
  }

  double number_of(const toml::node& node, const std::string& key) const {
    double value = 0.0;
    if (node.is_floating_point() || node.is_integer()) {
      // value<double>() converts an integer exactly where it can, else gives nothing.
      value = node.value<double>().value_or(std::numeric_limits<double>::quiet_NaN());
    } else {
      fail(&node, key, std::string("expected a number, found ") + type_name(node));
    }
    if (!std::isfinite(value)) {
      fail(&node, key, "the number must be finite");
    }
    return value;
  }

  double number(const toml::table& parent, const std::string& path, std::string_view key) const {
    const toml::node* node = parent.get(key);
    const std::string full_key = join(path, std::string(key));
    if (node == nullptr) {
      fail(&parent, full_key, "missing");
    }
    return number_of(*node, full_key);
  }

  const toml::array& array_of_size(const toml::node& node, const std::string& key,
                                   std::size_t size) const {
    const toml::array* array = node.as_array();
    if (array == nullptr) {
      fail(&node, key, std::string("expected an array, found ") + type_name(node));
    }
    if (array->size() != size) {
      fail(&node, key,
           "expected an array of " + std::to_string(size) + " elements, found " +
               std::to_string(array->size()));
    }
    return *array;
  }

  Eigen::Vector3d vector3(const toml::node& node, const std::string& key) const {
    const toml::array& array = array_of_size(node, key, 3);
    Eigen::Vector3d vector;
    for (int k = 0; k < 3; ++k) {
      vector(k) =
          number_of(array[static_cast<std::size_t>(k)], key + "[" + std::to_string(k) + "]");
    }
    return vector;
  }

  Matrix36d joints(const toml::table& parent, const std::string& path, std::string_view key) const {
    const toml::node* node = parent.get(key);
    const std::string full_key = join(path, std::string(key));
    if (node == nullptr) {
      fail(&parent, full_key, "missing");
    }
    const toml::array& array = array_of_size(*node, full_key, kActuatorCount);
    Matrix36d joints;
    for (int i = 0; i < kActuatorCount; ++i) {
      joints.col(i) =
          vector3(array[static_cast<std::size_t>(i)], full_key + "[" + std::to_string(i) + "]");
    }
    return joints;
  }

 private:
  std::string_view source_name_;
};

}  // namespace tmbs::config::detail
