#include "cbfstl/io/analysis/trace_columns.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "cbfstl/error.hpp"
#include "io/analysis/task_entries.hpp"

namespace cbfstl::io {
namespace {

constexpr double kMissing = -std::numeric_limits<double>::infinity();
constexpr std::size_t kTaskFields = 4;  // active, gamma, robustness, done

// Which columns a trace has; the row order is fixed by fill_row (checked against the names).
struct Layout {
  int inputs = 0;
  std::size_t tasks = 0;
  bool step_time = true;
};

void check_task_name(const std::string& name) {
  const auto bad = [&](const char* why) { throw Error("task name '" + name + "': " + why); };
  if (name.empty()) bad("must not be empty");
  if (name.front() == ' ' || name.front() == '\t' || name.back() == ' ' || name.back() == '\t') {
    bad("must not begin or end with a blank");
  }
  for (const char c : name) {
    if (c == ',' || c == '"') bad("must not contain ',' or '\"' (it is a CSV column name)");
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      bad("must not contain control characters");
    }
  }
}

Layout layout_of(std::span<const sim::TraceRecord> trace, std::span<const std::string> task_names,
                 const TraceColumnsOptions& options) {
  Layout layout;
  layout.inputs = trace.empty() ? 0 : static_cast<int>(trace.front().input.size());
  layout.tasks = task_names.size();
  layout.step_time = options.step_time;
  return layout;
}

double flag(bool b) { return b ? 1.0 : 0.0; }

// The values of record k after its time, in trace_columns() order (before trace_value()).
void fill_row(std::size_t k, const sim::TraceRecord& r, const Layout& layout,
              std::vector<double>& row) {
  row.clear();
  row.insert(row.end(), {r.robot(0), r.robot(1), r.robot(2), r.planar_speed, r.twist(0), r.twist(1),
                         r.twist(2)});
  if (r.input.size() != layout.inputs) {
    throw Error(internal::record_name(k, r) + ": the command has " +
                std::to_string(r.input.size()) + " entries, the first record's has " +
                std::to_string(layout.inputs));
  }
  for (int i = 0; i < layout.inputs; ++i) row.push_back(r.input(i));
  row.insert(row.end(), {r.user_position.x(), r.user_position.y(), r.user_velocity.x(),
                         r.user_velocity.y(), r.user_heading, r.user_distance, flag(r.detected),
                         flag(r.user_view == sim::UserView::kInView)});
  for (const double h : r.min_barrier) row.push_back(h);
  for (const int rows : r.term_rows) row.push_back(rows);
  row.insert(row.end(),
             {r.fov_h1, r.fov_h2, r.stl_slack, r.fov_slack, r.anticipation_slack, r.people_slack,
              static_cast<double>(static_cast<int>(r.status)),
              static_cast<double>(static_cast<int>(r.fallback)), flag(r.escaping),
              static_cast<double>(r.num_active), static_cast<double>(r.iterations),
              static_cast<double>(r.people_observed), static_cast<double>(r.people_dropped)});
  if (layout.step_time) row.push_back(r.step_time_us);
  row.push_back(r.spec_clock);

  const std::size_t first_task = row.size();
  for (std::size_t t = 0; t < layout.tasks; ++t) {
    row.insert(row.end(), {0.0, kMissing, kMissing, 0.0});
  }
  for (const sim::TaskEntry& entry : internal::task_entries(k, r, layout.tasks)) {
    double* slot =
        row.data() + first_task + kTaskFields * static_cast<std::size_t>(entry.name_index);
    slot[0] = flag(entry.active);
    slot[1] = entry.gamma;
    slot[2] = entry.robustness;
    slot[3] = flag(entry.done);
  }
  for (double& value : row) value = trace_value(value);
}

}  // namespace

double trace_value(double x) noexcept { return std::isnan(x) ? kMissing : x; }

std::vector<std::string> trace_columns(int inputs, std::span<const std::string> task_names,
                                       const TraceColumnsOptions& options) {
  std::vector<std::string> names = {"robot.x",  "robot.y",  "robot.theta", "robot.speed",
                                    "robot.vx", "robot.vy", "robot.omega"};
  // Built by appending: GCC 12 reports a false -Wrestrict on `"u" + std::to_string(i)`.
  for (int i = 0; i < inputs; ++i) names.emplace_back("u").append(std::to_string(i));
  names.insert(names.end(), {"user.x", "user.y", "user.vx", "user.vy", "user.heading",
                             "user.distance", "user.detected", "user.in_view"});
  for (int i = 0; i < control::kNumTermKinds; ++i) {
    names.push_back("barrier." +
                    std::string(control::to_string(static_cast<control::TermKind>(i))));
  }
  for (int i = 0; i < control::kNumTermKinds; ++i) {
    names.push_back("rows." + std::string(control::to_string(static_cast<control::TermKind>(i))));
  }
  names.insert(names.end(), {"fov.h1", "fov.h2", "slack.stl", "slack.fov", "slack.anticipation",
                             "slack.people", "status", "fallback", "escaping", "active",
                             "qp.iterations", "people.observed", "people.dropped"});
  if (options.step_time) names.emplace_back("step_time_us");
  names.emplace_back("spec_clock");

  std::set<std::string> seen;
  for (const std::string& task : task_names) {
    check_task_name(task);
    if (!seen.insert(task).second) throw Error("task name '" + task + "': repeated");
    for (const char* field : {"active", "gamma", "robustness", "done"}) {
      names.push_back("task." + task + "." + field);
    }
  }
  return names;
}

stl::Trace to_stl_trace(std::span<const sim::TraceRecord> trace,
                        std::span<const std::string> task_names,
                        const TraceColumnsOptions& options) {
  const Layout layout = layout_of(trace, task_names, options);
  std::vector<std::string> names = trace_columns(layout.inputs, task_names, options);
  std::vector<double> times;
  times.reserve(trace.size());
  std::vector<std::vector<double>> columns(names.size());
  for (auto& column : columns) column.reserve(trace.size());

  std::vector<double> row;
  row.reserve(names.size());
  for (std::size_t k = 0; k < trace.size(); ++k) {
    fill_row(k, trace[k], layout, row);
    times.push_back(trace[k].time);
    for (std::size_t c = 0; c < row.size(); ++c) columns[c].push_back(row[c]);
  }
  return stl::Trace(std::move(names), std::move(times), std::move(columns));
}

}  // namespace cbfstl::io
