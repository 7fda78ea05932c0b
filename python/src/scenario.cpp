// Scenarios (load, run with the GIL released, trace and summary) and suites (run in process,
// the results table of `cbfstl batch`).

#include "cbfstl/io/scenario/scenario.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cbfstl/io/outputs/batch_results.hpp"
#include "cbfstl/io/outputs/summary_json.hpp"
#include "cbfstl/io/run/run.hpp"
#include "cbfstl/io/scenario/scenario_json.hpp"
#include "cbfstl/io/scenario/suite.hpp"
#include "common.hpp"

namespace cbfstl::python {
namespace {

using ScenarioPtr = std::shared_ptr<const io::Scenario>;

py::dict trace_dict(const stl::Trace& trace) {
  py::dict d;
  if (trace.empty() && trace.names().empty()) return d;
  d["time"] = copy_array(trace.times().data(), trace.size());
  for (std::size_t c = 0; c < trace.names().size(); ++c) {
    d[py::str(trace.names()[c])] = copy_array(trace.column(c).data(), trace.size());
  }
  return d;
}

struct PyRunResult {
  io::RunOutcome outcome;
};

PyRunResult run(const io::Scenario& scenario, std::optional<std::uint32_t> seed,
                std::optional<double> duration, const py::object& out_dir, bool profile) {
  io::RunOptions options;
  options.seed = seed;
  options.duration = duration;
  options.step_time_column = profile;
  options.write_files = !out_dir.is_none();
  if (options.write_files) options.out_dir = py::str(out_dir).cast<std::string>();
  PyRunResult result;
  py::gil_scoped_release release;
  result.outcome = io::run_scenario(scenario, options);
  return result;
}

std::filesystem::path base_directory(const py::object& base_dir) {
  if (base_dir.is_none()) return {};
  return py::str(base_dir).cast<std::string>();
}

struct PySuiteResult {
  std::string suite;
  std::string fingerprint;
  std::vector<io::EpisodeResult> results;
};

// One episode as `cbfstl batch` runs it (apps/cbfstl/batch_runner.cpp), without the files.
io::EpisodeResult run_episode(const io::Episode& episode) {
  io::EpisodeResult result;
  try {
    const io::Scenario scenario = io::load_episode(episode);
    io::RunOptions options;
    options.step_time_column = false;
    options.write_files = false;
    const io::RunOutcome outcome = io::run_scenario(scenario, options);
    result.id = episode.id;
    result.group = episode.group;
    result.parameters = episode.parameters;
    result.summary = nlohmann::ordered_json::parse(io::summary_json(outcome.summary));
    result.preflight = outcome.preflight;
  } catch (const std::exception& e) {
    result = io::failed_episode(episode, e.what());
  }
  return result;
}

PySuiteResult run_suite(const io::Suite& suite, int jobs, const py::object& ids) {
  std::vector<const io::Episode*> selected;
  if (ids.is_none()) {
    for (const io::Episode& e : suite.episodes) selected.push_back(&e);
  } else {
    for (const std::string& id : ids.cast<std::vector<std::string>>()) {
      const auto it = std::find_if(suite.episodes.begin(), suite.episodes.end(),
                                   [&](const io::Episode& e) { return e.id == id; });
      if (it == suite.episodes.end()) {
        throw py::value_error("episodes: no episode '" + id + "' in suite '" + suite.name + "'");
      }
      selected.push_back(&*it);
    }
  }
  if (jobs < 1) throw py::value_error("jobs: expected >= 1, got " + std::to_string(jobs));
  PySuiteResult out;
  out.suite = suite.name;
  out.fingerprint = suite.fingerprint;
  out.results.resize(selected.size());
  {
    py::gil_scoped_release release;
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      for (std::size_t i = next++; i < selected.size(); i = next++) {
        out.results[i] = run_episode(*selected[i]);
      }
    };
    const int threads = std::max(1, std::min(jobs, static_cast<int>(selected.size())));
    std::vector<std::thread> pool;
    for (int j = 1; j < threads; ++j) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  }
  std::sort(out.results.begin(), out.results.end(),
            [](const io::EpisodeResult& a, const io::EpisodeResult& b) { return a.id < b.id; });
  return out;
}

// The results table: the columns of results.csv (id, group, error, the parameters, every
// summary metric flattened), as name -> list of Python values (None where missing).
py::dict results_table(const PySuiteResult& r) {
  const std::set<std::string> ragged = io::ragged_arrays(r.results);
  std::vector<std::string> names = {"id", "group", "error"};
  std::vector<std::vector<std::pair<std::string, py::object>>> rows;
  const auto add_name = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const io::EpisodeResult& result : r.results) {
    std::vector<std::pair<std::string, py::object>> row;
    row.emplace_back("id", py::str(result.id));
    row.emplace_back("group", py::str(result.group));
    row.emplace_back("error", py::str(result.error));
    for (const auto& [name, value] : result.parameters) {
      add_name(name);
      row.emplace_back(name, py::str(value));
    }
    if (!result.summary.is_null()) {
      for (const auto& [name, value] : io::flatten_metrics(result.summary, ragged)) {
        add_name(name);
        row.emplace_back(name, from_json(value));
      }
    }
    rows.push_back(std::move(row));
  }
  py::dict table;
  for (const std::string& name : names) table[py::str(name)] = py::list();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (const std::string& name : names) {
      const auto& row = rows[i];
      const auto it = std::find_if(row.begin(), row.end(),
                                   [&](const auto& cell) { return cell.first == name; });
      table[py::str(name)].cast<py::list>().append(it == row.end() ? py::none() : it->second);
    }
  }
  return table;
}

py::dict episode_dict(const io::EpisodeResult& e) {
  py::dict d;
  d["id"] = e.id;
  d["group"] = e.group;
  py::dict parameters;
  for (const auto& [k, v] : e.parameters) parameters[py::str(k)] = v;
  d["parameters"] = parameters;
  d["summary"] = from_json(e.summary);
  d["error"] = e.error;
  d["preflight"] = e.preflight;
  return d;
}

}  // namespace

void bind_scenarios(py::module_& m) {
  py::class_<io::Scenario, std::shared_ptr<io::Scenario>>(
      m, "Scenario",
      "A scenario (docs/scenario.md): world, robot, user, crowd, specification, controller "
      "and simulation settings. Load it with Scenario.load(path), Scenario.from_yaml(text) or "
      "Scenario.from_dict(dict); errors raise cbfstl.Error with the file, line, column, key "
      "path and value.")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string file = py::str(path).cast<std::string>();
            py::gil_scoped_release release;
            return std::make_shared<io::Scenario>(io::load_scenario(file));
          },
          py::arg("path"), "Loads a scenario file (relative paths resolve against its directory).")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name, const py::object& base_dir) {
            return std::make_shared<io::Scenario>(
                io::load_scenario_text(text, name, base_directory(base_dir)));
          },
          py::arg("text"), py::arg("name") = "scenario", py::arg("base_dir") = py::none(),
          "Loads a scenario from YAML text; name stands for the file in messages; relative "
          "paths resolve against base_dir (default: the current directory).")
      .def_static(
          "from_dict",
          [](const py::dict& scenario, const std::string& name, const py::object& base_dir) {
            // JSON is YAML: one key per line, so that positions in messages point at a key.
            const std::string text =
                py::module_::import("json")
                    .attr("dumps")(scenario, py::arg("indent") = 1, py::arg("allow_nan") = true)
                    .cast<std::string>();
            return std::make_shared<io::Scenario>(
                io::load_scenario_text(text, name, base_directory(base_dir)));
          },
          py::arg("scenario"), py::arg("name") = "dict", py::arg("base_dir") = py::none(),
          "Loads a scenario from a dict with the keys of a scenario file (it may `extends:` a "
          "file). Messages name the key path and value; their line:column count in the dict "
          "written as JSON with one key per line.")
      .def_property_readonly(
          "name", [](const io::Scenario& s) { return s.name; }, "`name:`.")
      .def_property_readonly("description", [](const io::Scenario& s) { return s.description; })
      .def_property_readonly(
          "source", [](const io::Scenario& s) { return s.source.string(); },
          "The file it was loaded from ('' for text and dicts).")
      .def_property_readonly(
          "specification", [](const io::Scenario& s) { return s.specification.text; },
          "The specification's text ('' when none).")
      .def_property_readonly(
          "warnings", [](const io::Scenario& s) { return s.warnings; },
          "What the loader found valid but probably not meant, one line each "
          "(FILE:LINE:COL: FIELD.PATH = VALUE: message), as `cbfstl validate` prints them.")
      .def_property_readonly(
          "settings",
          [](const io::Scenario& s) { return from_json(io::scenario_settings_json(s)); },
          "The effective settings (robot, user, controller, specification.barrier, sim) with "
          "every default, as a dict that loads back with Scenario.from_dict.")
      .def("run", &run, py::arg("seed") = py::none(), py::arg("duration") = py::none(),
           py::arg("out_dir") = py::none(), py::arg("profile") = false,
           "Simulates the scenario, monitors the executed trace and summarises it (the GIL is "
           "released meanwhile). out_dir: also write trace.csv, events.json, summary.json, "
           "scene.json and people.csv there (as `cbfstl run`, without report.html). profile: "
           "measure each step's wall-clock time (trace column step_time_us and the summary's "
           "percentiles; the only non-reproducible output), as `cbfstl run --profile`. "
           "Returns a RunResult.");

  py::class_<PyRunResult>(m, "RunResult", "The outcome of Scenario.run.")
      .def_property_readonly(
          "summary",
          [](const PyRunResult& r) {
            return from_json(io::summary_document(r.outcome.data.summary));
          },
          "summary.json as a dict (docs/outputs.md).")
      .def_property_readonly(
          "trace", [](const PyRunResult& r) { return trace_dict(r.outcome.data.trace); },
          "trace.csv's columns as a dict of float64 arrays (docs/outputs.md), 'time' first.")
      .def_property_readonly(
          "passed", [](const PyRunResult& r) { return r.outcome.passed(); },
          "The specification is satisfied and no safety check failed (cbfstl run's exit 0).")
      .def_property_readonly(
          "preflight", [](const PyRunResult& r) { return r.outcome.preflight; },
          "The pre-flight report's lines (errors first).")
      .def_property_readonly("preflight_ok",
                             [](const PyRunResult& r) { return r.outcome.preflight_ok; })
      .def_property_readonly(
          "written",
          [](const PyRunResult& r) {
            std::vector<std::string> files;
            for (const auto& f : r.outcome.written) files.push_back(f.string());
            return files;
          },
          "The files written (with out_dir).");

  py::class_<io::Suite, std::shared_ptr<io::Suite>>(
      m, "Suite",
      "An episode suite (docs/suite.md): a base scenario crossed with a grid of variations. "
      "Suite.run() is `cbfstl batch` in process.")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string file = py::str(path).cast<std::string>();
            py::gil_scoped_release release;
            return std::make_shared<io::Suite>(io::load_suite(file));
          },
          py::arg("path"), "Loads a suite file, expands its grid and checks every episode.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name, const py::object& base_dir) {
            py::gil_scoped_release release;
            return std::make_shared<io::Suite>(
                io::load_suite_text(text, name, base_directory(base_dir)));
          },
          py::arg("text"), py::arg("name") = "suite", py::arg("base_dir") = py::none())
      .def_property_readonly("name", [](const io::Suite& s) { return s.name; })
      .def_property_readonly("description", [](const io::Suite& s) { return s.description; })
      .def_property_readonly(
          "fingerprint", [](const io::Suite& s) { return s.fingerprint; },
          "16 hex digits identifying the episodes' texts.")
      .def_property_readonly(
          "episodes",
          [](const io::Suite& s) {
            py::list list;
            for (const io::Episode& e : s.episodes) {
              py::dict d;
              d["id"] = e.id;
              d["group"] = e.group;
              py::dict parameters;
              for (const auto& [k, v] : e.parameters) parameters[py::str(k)] = v;
              d["parameters"] = parameters;
              d["yaml"] = e.yaml;
              list.append(d);
            }
            return list;
          },
          "The episodes (id, group, parameters, yaml: the complete scenario text), by id.")
      .def(
          "scenario",
          [](const io::Suite& s, const std::string& id) {
            for (const io::Episode& e : s.episodes) {
              if (e.id == id) return std::make_shared<io::Scenario>(io::load_episode(e));
            }
            throw py::value_error("id: no episode '" + id + "' in suite '" + s.name + "'");
          },
          py::arg("id"), "The episode's scenario.")
      .def("run", &run_suite, py::arg("jobs") = 1, py::arg("episodes") = py::none(),
           "Runs the episodes (all, or the ids given) on `jobs` threads with the GIL released, "
           "as `cbfstl batch` does without files; an episode that cannot run is a row with "
           "its error, not an exception. Returns a SuiteResult.");

  py::class_<PySuiteResult>(m, "SuiteResult", "The results of Suite.run, by episode id.")
      .def_property_readonly(
          "episodes",
          [](const PySuiteResult& r) {
            py::list list;
            for (const io::EpisodeResult& e : r.results) list.append(episode_dict(e));
            return list;
          },
          "Per episode: id, group, parameters, summary (dict, None if it could not run), "
          "error, preflight.")
      .def_property_readonly("table", &results_table,
                             "results.csv's columns as a dict name -> list (None = empty).")
      .def(
          "results_csv", [](const PySuiteResult& r) { return io::results_csv(r.results); },
          "results.csv's text, byte for byte what `cbfstl batch` writes.")
      .def(
          "summary",
          [](const PySuiteResult& r) {
            return from_json(nlohmann::ordered_json::parse(
                io::batch_summary_json(r.suite, r.fingerprint, r.results)));
          },
          "summary.json of the batch (per group: rates, medians, percentiles) as a dict.");
}

}  // namespace cbfstl::python
