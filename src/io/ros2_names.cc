#include "io/ros2_names.h"

#include <fmt/format.h>

#include "common/input_error.h"

namespace slipstream::ros2 {
namespace {

bool IsTokenChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

std::string TopicNameError(std::string_view name) {
  if (name.empty()) return "is empty";
  if (name.front() != '/') return "must be absolute (start with '/')";
  if (name.size() == 1) return "names no topic (only '/')";
  if (name.back() == '/') return "must not end with '/'";
  bool token_start = true;
  for (std::size_t i = 1; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '/') {
      if (token_start) return "has an empty token ('//')";
      token_start = true;
      continue;
    }
    if (!IsTokenChar(c)) return fmt::format("has '{}' (only letters, digits, '_' and '/')", c);
    if (token_start && c >= '0' && c <= '9') return "has a token that starts with a digit";
    token_start = false;
  }
  return "";
}

std::string DdsTopicName(std::string_view ros_name, std::string_view field) {
  const std::string error = TopicNameError(ros_name);
  if (!error.empty()) {
    throw InputError(fmt::format("{}: topic '{}' {}", field, ros_name, error));
  }
  return fmt::format("rt{}", ros_name);
}

std::string DdsTypeName(std::string_view ros_type) {
  const std::size_t first = ros_type.find('/');
  const std::size_t last = ros_type.rfind('/');
  if (first == std::string_view::npos || first == 0 || last == ros_type.size() - 1 ||
      ros_type.substr(first, last - first + 1) != "/msg/") {
    throw InputError(fmt::format("message type '{}' is not PACKAGE/msg/TYPE", ros_type));
  }
  return fmt::format("{}::msg::dds_::{}_", ros_type.substr(0, first), ros_type.substr(last + 1));
}

}  // namespace slipstream::ros2
