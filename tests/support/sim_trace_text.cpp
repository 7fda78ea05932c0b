#include "support/sim_trace_text.hpp"

#include <cstdio>

namespace cbfstl::test {
namespace {

void put(std::string& out, double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%a ", value);
  out += buffer;
}

void put(std::string& out, int value) {
  out += std::to_string(value);
  out += ' ';
}

template <class Vector>
void put_all(std::string& out, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) put(out, static_cast<double>(v(i)));
}

}  // namespace

std::string trace_text(const sim::Trace& trace) {
  std::string out;
  for (const sim::TraceRecord& r : trace) {
    put(out, r.time);
    put_all(out, r.robot);
    put(out, static_cast<int>(r.input.size()));
    put_all(out, r.input);
    put_all(out, r.twist);
    put(out, r.planar_speed);
    put_all(out, r.user_position);
    put_all(out, r.user_velocity);
    put(out, r.user_heading);
    put(out, r.detected ? 1 : 0);
    put(out, r.spec_clock);
    for (double b : r.min_barrier) put(out, b);
    for (int n : r.term_rows) put(out, n);
    put(out, r.fov_h1);
    put(out, r.fov_h2);
    put(out, r.user_distance);
    put(out, r.stl_slack);
    put(out, r.fov_slack);
    put(out, r.anticipation_slack);
    put(out, r.people_slack);
    put(out, static_cast<int>(r.status));
    put(out, static_cast<int>(r.fallback));
    put(out, r.escaping ? 1 : 0);
    put(out, r.num_active);
    out += r.active();
    out += " | ";
    put(out, r.iterations);
    put(out, r.people_observed);
    put(out, r.people_dropped);
    put(out, r.num_tasks);
    for (int i = 0; i < r.num_tasks; ++i) {
      const sim::TaskEntry& task = r.tasks[static_cast<std::size_t>(i)];
      put(out, task.name_index);
      put(out, task.active ? 1 : 0);
      put(out, task.gamma);
      put(out, task.robustness);
      put(out, task.done ? 1 : 0);
    }
    out += '\n';
  }
  return out;
}

}  // namespace cbfstl::test
