#pragma once
/// \file
/// The navigation vocabulary a specification is resolved against: named places (points),
/// named regions (simple polygons) and entities (`robot`, `user`) whose fields are trace
/// columns. See docs/specification.md, "Names".

#include <Eigen/Core>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cbfstl::stl {

/// A named 2-D place, e.g. `Home`. Fields in a specification: `Home.x`, `Home.y`,
/// `Home.heading`.
struct Place {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< world position [m]
  std::optional<double> heading;                       ///< optional heading [rad]
};

/// A named region, e.g. `Corridor`: a simple (non-self-intersecting) polygon, vertices in
/// order (either orientation). `in(robot, Corridor)` is the signed distance [m] to its
/// boundary, positive inside.
struct Region {
  std::vector<Eigen::Vector2d> vertices;  ///< >= 3 vertices [m]
};

/// Signed distance [m] from p to the boundary of the polygon, positive inside (even-odd
/// rule). O(number of vertices). Never throws; the region must have been validated.
[[nodiscard]] double signed_distance(const Region& region, const Eigen::Vector2d& p) noexcept;

/// Names known to the parser. Entities are points whose coordinates are the trace columns
/// `<entity>.x` and `<entity>.y`; any `<entity>.<field>` is the column of that name.
class Vocabulary {
 public:
  /// The default vocabulary: entities `robot` and `user`, no places, no regions, signals open
  /// (any identifier that is not otherwise known is a trace column).
  Vocabulary();

  /// Throws cbfstl::Error if the name is not an identifier, already used, or the place is not
  /// finite.
  void add_place(const std::string& name, const Place& place);
  /// Throws cbfstl::Error if the name is taken or the polygon has fewer than 3 vertices or a
  /// non-finite vertex.
  void add_region(const std::string& name, const Region& region);
  /// Throws cbfstl::Error if the name is taken.
  void add_entity(const std::string& name);
  /// Closes the set of signal names: afterwards an unknown identifier is a parse error (with
  /// a suggestion) instead of a reference to a trace column that is checked later.
  void set_signals(const std::vector<std::string>& names);

  [[nodiscard]] const Place* find_place(const std::string& name) const;
  [[nodiscard]] const Region* find_region(const std::string& name) const;
  [[nodiscard]] bool is_entity(const std::string& name) const;
  /// True if signals are open or `name` is one of the closed set.
  [[nodiscard]] bool accepts_signal(const std::string& name) const;
  [[nodiscard]] bool signals_closed() const noexcept { return signals_closed_; }

  /// Every name a reference could be a misspelling of (for "did you mean" suggestions).
  [[nodiscard]] std::vector<std::string> known_names() const;
  /// Place and entity names (the points `dist()` and `in()` accept).
  [[nodiscard]] std::vector<std::string> point_names() const;
  [[nodiscard]] std::vector<std::string> region_names() const;

 private:
  void check_new_name(const std::string& name) const;

  std::map<std::string, Place> places_;
  std::map<std::string, Region> regions_;
  std::set<std::string> entities_;
  std::set<std::string> signals_;
  bool signals_closed_ = false;
};

}  // namespace cbfstl::stl
