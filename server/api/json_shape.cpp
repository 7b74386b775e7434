#include "server/api/json_shape.h"

#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"

namespace luxbound::api {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using json = nlohmann::ordered_json;  // keeps document order

// Deeper documents are left to protobuf, whose parser refuses them.
constexpr int kMaxDepth = 100;

struct TooDeep {};

std::string kind_of(const json& value) {
  if (value.is_array()) return "an array";
  if (value.is_object()) return "an object";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "a boolean";
  return "a number";
}

std::optional<std::string> message_problem(const json& value, const Descriptor& message,
                                           const std::string& path);

// One value (a singular field or one element of a repeated one).
std::optional<std::string> element_problem(const json& value, const FieldDescriptor& field,
                                           const std::string& path) {
  if (value.is_null()) return std::nullopt;
  if (field.type() == FieldDescriptor::TYPE_MESSAGE) {
    const Descriptor& type = *field.message_type();
    // Well-known types have JSON forms of their own (strings, numbers, lists).
    if (type.file()->package() == "google.protobuf") return std::nullopt;
    if (!value.is_object()) {
      return absl::StrCat(path, ": is ", kind_of(value), ", but a ", type.full_name(),
                          " is a JSON object");
    }
    return message_problem(value, type, path);
  }
  if (value.is_array() || value.is_object()) {
    return absl::StrCat(path, ": is ", kind_of(value), ", but the field holds a single value");
  }
  return std::nullopt;
}

std::optional<std::string> message_problem(const json& value, const Descriptor& message,
                                           const std::string& path) {
  for (const auto& [key, member] : value.items()) {
    const FieldDescriptor* field = message.FindFieldByName(key);
    if (field == nullptr) field = message.FindFieldByCamelcaseName(key);
    if (field == nullptr || field->is_map() || member.is_null()) continue;
    const std::string field_path = path.empty() ? field->name() : path + "." + field->name();
    if (!field->is_repeated()) {
      if (auto problem = element_problem(member, *field, field_path)) return problem;
      continue;
    }
    if (!member.is_array()) {
      return absl::StrCat(field_path, ": is ", kind_of(member),
                          ", but the field is a list (a JSON array)");
    }
    for (size_t i = 0; i < member.size(); ++i) {
      if (auto problem =
              element_problem(member[i], *field, absl::StrCat(field_path, "[", i, "]"))) {
        return problem;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> json_shape_problem(std::string_view text, const Descriptor& message) {
  json value;
  try {
    value = json::parse(
        text.begin(), text.end(),
        [](int depth, json::parse_event_t, json&) {
          if (depth > kMaxDepth) throw TooDeep{};
          return true;
        },
        /*allow_exceptions=*/false);
  } catch (const TooDeep&) {
    return std::nullopt;
  }
  if (!value.is_object()) return std::nullopt;  // malformed (discarded) or not an object
  return message_problem(value, message, "");
}

}  // namespace luxbound::api
