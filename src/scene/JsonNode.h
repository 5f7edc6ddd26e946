// Checked reading of a parsed JSON document: every accessor knows its object path
// (e.g. `meshes[2].transform`) and the file, and throws SceneError with both when the
// value is missing, of the wrong type or has keys nobody asked for. Internal to src/scene.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace svo::detail {

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  [[nodiscard]] const nlohmann::json& value() const { return *value_; }
  // The object path, "" for the document itself.
  [[nodiscard]] const std::string& path() const { return path_; }
  // The path for messages: "top level" for the document itself.
  [[nodiscard]] std::string where() const;
  [[nodiscard]] const std::string& file() const { return *file_; }

  // Throws "<file>: <path>: <what>, expected <expected>".
  [[noreturn]] void fail(const std::string& what, const std::string& expected) const;
  // Throws "<file>: <path>: got <a type>, expected <expected>".
  [[noreturn]] void failType(const std::string& expected) const;

  // Objects. allowKeys() requires an object whose keys are all in `keys`.
  void expectObject(const std::string& expected) const;
  void allowKeys(std::initializer_list<const char*> keys) const;
  [[nodiscard]] bool has(const char* key) const;
  [[nodiscard]] JsonNode get(const char* key) const;  // throws when the key is missing
  [[nodiscard]] std::optional<JsonNode> find(const char* key) const;
  [[nodiscard]] std::vector<std::pair<std::string, JsonNode>> members() const;

  // Arrays: the elements, after checking that this is an array of `size` elements (any
  // size when 0) and otherwise failing with `expected`.
  [[nodiscard]] std::vector<JsonNode> items(const std::string& expected,
                                            std::size_t size = 0) const;

  // Scalars. Numbers must be finite (and fit a float for asFloat()).
  [[nodiscard]] std::string asString() const;
  [[nodiscard]] bool asBool() const;
  [[nodiscard]] double asNumber() const;
  [[nodiscard]] float asFloat() const;
  [[nodiscard]] int asInt() const;
  [[nodiscard]] glm::vec3 asVec3() const;  // [x, y, z]

 private:
  const nlohmann::json* value_;
  std::string path_;
  const std::string* file_;
};

// A number for messages: "0", "0.5", "1e+30" (not std::to_string's "0.000000").
std::string formatNumber(double value);

// "a string", "an array", ... for messages.
std::string describeType(const nlohmann::json& value);

}  // namespace svo::detail
