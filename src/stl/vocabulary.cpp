#include "cbfstl/stl/vocabulary.hpp"

#include <cmath>
#include <limits>

#include "cbfstl/error.hpp"

namespace cbfstl::stl {
namespace {

bool is_identifier(const std::string& name) {
  if (name.empty()) return false;
  const auto is_start = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  if (!is_start(name[0])) return false;
  for (char c : name) {
    if (!is_start(c) && !(c >= '0' && c <= '9')) return false;
  }
  return true;
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) noexcept {
  const Eigen::Vector2d ab = b - a;
  const double length_squared = ab.squaredNorm();
  double s = length_squared > 0.0 ? (p - a).dot(ab) / length_squared : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

}  // namespace

double signed_distance(const Region& region, const Eigen::Vector2d& p) noexcept {
  const auto& v = region.vertices;
  double distance = std::numeric_limits<double>::infinity();
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    distance = std::min(distance, segment_distance(p, v[j], v[i]));
    // Even-odd crossing test on a ray towards +x.
    if ((v[i].y() > p.y()) != (v[j].y() > p.y())) {
      const double x_cross =
          v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside ? distance : -distance;
}

Vocabulary::Vocabulary() : entities_{"robot", "user"} {}

void Vocabulary::check_new_name(const std::string& name) const {
  if (!is_identifier(name)) {
    throw Error("vocabulary name '" + name + "': must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
  }
  if (places_.count(name) != 0 || regions_.count(name) != 0 || entities_.count(name) != 0) {
    throw Error("vocabulary name '" + name + "': already defined");
  }
}

void Vocabulary::add_place(const std::string& name, const Place& place) {
  check_new_name(name);
  if (!place.position.allFinite() || (place.heading && !std::isfinite(*place.heading))) {
    throw Error("place " + name + ": position and heading must be finite");
  }
  places_.emplace(name, place);
}

void Vocabulary::add_region(const std::string& name, const Region& region) {
  check_new_name(name);
  if (region.vertices.size() < 3) {
    throw Error("region " + name + ".vertices has " + std::to_string(region.vertices.size()) +
                " vertices: must have >= 3");
  }
  for (const auto& vertex : region.vertices) {
    if (!vertex.allFinite()) throw Error("region " + name + ": vertices must be finite");
  }
  regions_.emplace(name, region);
}

void Vocabulary::add_entity(const std::string& name) {
  check_new_name(name);
  entities_.insert(name);
}

void Vocabulary::set_signals(const std::vector<std::string>& names) {
  signals_ = std::set<std::string>(names.begin(), names.end());
  signals_closed_ = true;
}

const Place* Vocabulary::find_place(const std::string& name) const {
  const auto it = places_.find(name);
  return it == places_.end() ? nullptr : &it->second;
}

const Region* Vocabulary::find_region(const std::string& name) const {
  const auto it = regions_.find(name);
  return it == regions_.end() ? nullptr : &it->second;
}

bool Vocabulary::is_entity(const std::string& name) const { return entities_.count(name) != 0; }

bool Vocabulary::accepts_signal(const std::string& name) const {
  return !signals_closed_ || signals_.count(name) != 0;
}

std::vector<std::string> Vocabulary::known_names() const {
  std::vector<std::string> names = point_names();
  for (const auto& [name, region] : regions_) names.push_back(name);
  for (const auto& name : signals_) names.push_back(name);
  return names;
}

std::vector<std::string> Vocabulary::point_names() const {
  std::vector<std::string> names;
  for (const auto& [name, place] : places_) names.push_back(name);
  for (const auto& name : entities_) names.push_back(name);
  return names;
}

std::vector<std::string> Vocabulary::region_names() const {
  std::vector<std::string> names;
  for (const auto& [name, region] : regions_) names.push_back(name);
  return names;
}

}  // namespace cbfstl::stl
