#include "io/outputs/json_node.hpp"

#include <cmath>

#include "cbfstl/error.hpp"

namespace cbfstl::io::internal {

using Json = nlohmann::ordered_json;

JsonNode JsonNode::operator[](const char* key) const {
  std::string path = path_.empty() ? key : path_ + "." + key;
  const Json& object = require(Json::value_t::object, "an object");
  const auto it = object.find(key);
  return {it == object.end() ? nullptr : &*it, std::move(path), file_};
}

std::vector<JsonNode> JsonNode::items() const {
  const Json& array = require(Json::value_t::array, "an array");
  std::vector<JsonNode> out;
  out.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    out.push_back(JsonNode(&array[i], path_ + "[" + std::to_string(i) + "]", file_));
  }
  return out;
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  const Json& object = require(Json::value_t::object, "an object");
  std::vector<std::pair<std::string, JsonNode>> out;
  out.reserve(object.size());
  for (const auto& [key, value] : object.items()) {
    out.emplace_back(key, JsonNode(&value, path_.empty() ? key : path_ + "." + key, file_));
  }
  return out;
}

double JsonNode::number() const {
  if (missing()) fail("missing");
  if (!value_->is_number()) fail(value_text() + ": expected a number");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail(value_text() + ": expected a finite number");
  return x;
}

std::optional<double> JsonNode::optional_number() const {
  if (null()) return std::nullopt;
  return number();
}

double JsonNode::positive() const {
  const double x = number();
  if (!(x > 0.0)) fail(value_text() + ": must be > 0");
  return x;
}

double JsonNode::non_negative() const {
  const double x = number();
  if (!(x >= 0.0)) fail(value_text() + ": must be >= 0");
  return x;
}

long long JsonNode::integer(long long lo, long long hi) const {
  if (missing()) fail("missing");
  if (!value_->is_number_integer()) fail(value_text() + ": expected an integer");
  const bool negative =
      value_->is_number_integer() && !value_->is_number_unsigned() && value_->get<long long>() < 0;
  if (!negative && value_->get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    fail(value_text() + ": must be <= " + std::to_string(hi));
  }
  const long long x = value_->get<long long>();
  if (x < lo) fail(value_text() + ": must be >= " + std::to_string(lo));
  return x;
}

std::string JsonNode::text() const {
  if (missing()) fail("missing");
  if (!value_->is_string()) fail(value_text() + ": expected a string");
  return value_->get<std::string>();
}

bool JsonNode::boolean() const {
  if (missing()) fail("missing");
  if (!value_->is_boolean()) fail(value_text() + ": expected true or false");
  return value_->get<bool>();
}

std::array<double, 2> JsonNode::point() const {
  const std::vector<JsonNode> xy = items();
  if (xy.size() != 2) fail(value_text() + ": expected [x, y]");
  return {xy[0].number(), xy[1].number()};
}

std::vector<std::array<double, 2>> JsonNode::points() const {
  std::vector<std::array<double, 2>> out;
  for (const JsonNode& item : items()) out.push_back(item.point());
  return out;
}

void JsonNode::fail(const std::string& what) const {
  const std::string sep = what.starts_with(" = ") ? "" : ": ";
  throw Error(*file_ + ": " + (path_.empty() ? "document" : path_) + sep + what);
}

std::string JsonNode::value_text() const {
  return " = " + (value_ == nullptr ? std::string("(missing)") : value_->dump());
}

const Json& JsonNode::require(Json::value_t type, const char* expected) const {
  if (missing()) fail("missing");
  if (value_->type() != type) fail(value_text() + ": expected " + expected);
  return *value_;
}

}  // namespace cbfstl::io::internal
