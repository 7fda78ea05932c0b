#pragma once
// A JSON value together with its path in the document (`world.walls[2].b`), so that every error
// a reader of a run's JSON files throws names the file, the field and the value it found:
// `run/scene.json: robot.radius = "big": expected a number`, `... world.walls[1].b: missing`.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cbfstl::io::internal {

class JsonNode {
 public:
  /// The root of `document`; `file` names it in messages and must outlive the node.
  JsonNode(const nlohmann::ordered_json& document, const std::string& file)
      : JsonNode(&document, "", &file) {}

  /// The key is absent (a null value is present).
  [[nodiscard]] bool missing() const { return value_ == nullptr; }
  /// Absent or null.
  [[nodiscard]] bool null() const { return value_ == nullptr || value_->is_null(); }

  /// The member `key` (missing() if absent); fails unless this is an object.
  [[nodiscard]] JsonNode operator[](const char* key) const;
  /// The elements; fails unless this is an array.
  [[nodiscard]] std::vector<JsonNode> items() const;
  /// The members in file order, with their keys; fails unless this is an object.
  [[nodiscard]] std::vector<std::pair<std::string, JsonNode>> members() const;
  [[nodiscard]] bool is_string() const { return value_ != nullptr && value_->is_string(); }

  /// A finite number.
  [[nodiscard]] double number() const;
  /// A number, or none for null or a missing key (the writers write non-finite values as null).
  [[nodiscard]] std::optional<double> optional_number() const;
  [[nodiscard]] double positive() const;      ///< a number > 0
  [[nodiscard]] double non_negative() const;  ///< a number >= 0
  /// An integer in [lo, hi].
  [[nodiscard]] long long integer(long long lo, long long hi) const;
  [[nodiscard]] std::string text() const;
  [[nodiscard]] bool boolean() const;
  /// [x, y], two finite numbers.
  [[nodiscard]] std::array<double, 2> point() const;
  [[nodiscard]] std::vector<std::array<double, 2>> points() const;

  /// Throws cbfstl::Error `FILE: PATH: what`, or `FILE: PATH = VALUE: rule` when `what` starts
  /// with " = " (see value_text()).
  [[noreturn]] void fail(const std::string& what) const;
  /// `" = " + the value as JSON text`, to start a fail() message.
  [[nodiscard]] std::string value_text() const;

 private:
  JsonNode(const nlohmann::ordered_json* value, std::string path, const std::string* file)
      : value_(value), path_(std::move(path)), file_(file) {}
  const nlohmann::ordered_json& require(nlohmann::ordered_json::value_t type,
                                        const char* expected) const;

  const nlohmann::ordered_json* value_;
  std::string path_;
  const std::string* file_;
};

}  // namespace cbfstl::io::internal
