#include "scene/JsonNode.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "scene/Validate.h"

namespace svo::detail {

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string describeType(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array of " + std::to_string(value.size()) + " element" +
             (value.size() == 1 ? "" : "s");
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number (" + value.dump() + ")";
    default:
      return "an unsupported value";
  }
}

std::string JsonNode::where() const {
  return path_.empty() ? "top level" : path_;
}

void JsonNode::fail(const std::string& what, const std::string& expected) const {
  throwError(*file_, where(), what, expected);
}

void JsonNode::failType(const std::string& expected) const {
  fail("got " + describeType(*value_), expected);
}

void JsonNode::expectObject(const std::string& expected) const {
  if (!value_->is_object()) failType(expected);
}

void JsonNode::allowKeys(std::initializer_list<const char*> keys) const {
  expectObject("an object");
  for (const auto& [key, unused] : value_->items()) {
    bool known = false;
    for (const char* allowed : keys) known = known || key == allowed;
    if (!known) {
      std::string list;
      for (const char* allowed : keys)
        list += std::string(list.empty() ? "" : ", ") + '"' + allowed + '"';
      fail("unknown key \"" + key + "\"", "one of " + list);
    }
  }
}

bool JsonNode::has(const char* key) const {
  return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::get(const char* key) const {
  expectObject("an object");
  if (!value_->contains(key)) fail("the key \"" + std::string(key) + "\" is missing", "it here");
  return JsonNode(value_->at(key), path_.empty() ? key : path_ + "." + key, *file_);
}

std::optional<JsonNode> JsonNode::find(const char* key) const {
  if (!has(key)) return std::nullopt;
  return get(key);
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  expectObject("an object");
  std::vector<std::pair<std::string, JsonNode>> out;
  for (const auto& [key, value] : value_->items()) {
    out.emplace_back(key, JsonNode(value, path_.empty() ? key : path_ + "." + key, *file_));
  }
  return out;
}

std::vector<JsonNode> JsonNode::items(const std::string& expected, std::size_t size) const {
  if (!value_->is_array() || (size != 0 && value_->size() != size)) failType(expected);
  std::vector<JsonNode> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    out.emplace_back((*value_)[i], path_ + "[" + std::to_string(i) + "]", *file_);
  }
  return out;
}

std::string JsonNode::asString() const {
  if (!value_->is_string()) failType("a string");
  return value_->get<std::string>();
}

bool JsonNode::asBool() const {
  if (!value_->is_boolean()) failType("true or false");
  return value_->get<bool>();
}

double JsonNode::asNumber() const {
  if (!value_->is_number()) failType("a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("the number is not finite", "a finite number");
  return v;
}

float JsonNode::asFloat() const {
  const double v = asNumber();
  if (std::abs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
    fail("the number " + value_->dump() + " is too large", "a number within float range");
  }
  return static_cast<float>(v);
}

int JsonNode::asInt() const {
  if (!value_->is_number()) failType("an integer");
  const double v = value_->get<double>();
  if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e9) {
    fail("got " + value_->dump(), "an integer");
  }
  return static_cast<int>(v);
}

glm::vec3 JsonNode::asVec3() const {
  const std::vector<JsonNode> xyz = items("an array of 3 numbers [x, y, z]", 3);
  return glm::vec3(xyz[0].asFloat(), xyz[1].asFloat(), xyz[2].asFloat());
}

}  // namespace svo::detail
