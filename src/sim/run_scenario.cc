#include "sim/run_scenario.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/output_error.h"
#include "io/output_folder.h"
#include "mission/mission_metrics.h"
#include "mission/track_output.h"
#include "sim/environment_summary.h"
#include "sim/interrupt.h"
#include "sim/run_metrics.h"
#include "sim/sample.h"
#include "sim/scenario_run.h"

namespace stratosat {

namespace {

constexpr const char* kCsv = "timeseries.csv";
constexpr const char* kSummary = "summary.json";
constexpr const char* kPartialCsv = "timeseries.partial.csv";
constexpr const char* kPartialSummary = "summary.partial.json";
constexpr const char* kTrackJson = "track.geojson";
constexpr const char* kTrackKml = "track.kml";
constexpr const char* kPartialTrackJson = "track.partial.geojson";
constexpr const char* kPartialTrackKml = "track.partial.kml";

bool IsRegular(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// true when the summary at path is known to be a failed run's (it parses and its status is not
// "completed"): results that may be replaced by another failed run's
bool RecordsFailedRun(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object()) return false;
  const auto status = j.find("status");
  return status != j.end() && status->is_string() && *status != "completed";
}

// a row every `every` steps: sample_interval / dt rounded, computed in double so no value of the
// two overflows the count
long SampleEvery(const Scenario& sc) {
  const double ratio = std::round(sc.sample_interval / sc.dt);
  return ratio >= 1e18 ? static_cast<long>(1e18) : std::max(1L, static_cast<long>(ratio));
}

std::string Mib(double bytes) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f MiB", bytes / 1048576.0);
  return buf;
}

}  // namespace

double EstimatedCsvBytes(long total_steps, long every, bool geodetic, bool chain) {
  // rows at steps 0, every, 2 every, ... below total_steps, and the final row; plus the header
  const double rows = std::ceil(static_cast<double>(total_steps) / static_cast<double>(every)) + 1;
  const double row = (geodetic ? kMaxMissionRowBytes : kMaxRowBytes) + (chain ? 6 * 25 : 0);
  return rows * row + static_cast<double>(TimeseriesHeader(geodetic, chain).size() + 1);
}

RunResult RunScenario(const Scenario& sc, const std::string& engine, const RunOutput& out) {
  // first: a signal during the set-up ends the run at its first step instead of killing it
  ScopedInterruptHandler interrupt_handler;
  ScenarioRun run(sc, engine);
  const long every = SampleEvery(sc);
  const bool mission = sc.mission.enabled;
  const bool chain = sc.tether_model.segmented;
  const double csv_estimate = EstimatedCsvBytes(run.total_steps(), every, mission, chain);
  if (csv_estimate > kMaxCsvBytes && !out.allow_large_output) {
    throw InputError(sc.path, "simulation.duration, output.sample_interval",
                     "the run would write up to " + Mib(csv_estimate) + " of timeseries.csv (" +
                         std::to_string(static_cast<long long>(csv_estimate / kMaxRowBytes)) +
                         " rows of up to " + std::to_string(static_cast<int>(kMaxRowBytes)) +
                         " bytes), above the limit of " + Mib(kMaxCsvBytes),
                     "a shorter duration or a longer sample_interval, or --allow-large-output");
  }

  RunResult r;
  OutputFolder folder(out.out_dir);
  std::vector<const char*> names = {kCsv, kSummary, kPartialCsv, kPartialSummary};
  // a mission's track files too (mission/track_output.h)
  if (mission)
    names.insert(names.end(), {kTrackJson, kTrackKml, kPartialTrackJson, kPartialTrackKml});
  std::string occupied;
  for (const char* name : names) {
    const std::string path = folder.Path(name);
    for (const std::string& p : RemoveStaleTemps(path)) {
      r.notes.push_back("removed " + p + ", a temporary file left by a run that was killed");
    }
    // a link, a folder or a device in place of a result is refused (InputError), and so is one of
    // the run's own input files
    CheckNotAnInput(path, sc.path, "the scenario file");
    CheckNotAnInput(path, sc.params_path, "the parameter file");
    CheckNotAnInput(path, sc.mjcf_path, "the scenario's MJCF");
    if (CheckOutputTarget(path, WriteThrough::kRefuse) == TargetKind::kRegular) {
      occupied += (occupied.empty() ? "" : ", ") + std::string(name);
    }
  }
  if (!occupied.empty() && !out.overwrite) {
    throw InputError(out.out_dir, "", "holds the results of an earlier run (" + occupied + ")",
                     "a new or empty folder, or --overwrite to replace them; complete results are "
                     "kept if the new run fails");
  }
  // complete results of an earlier run: kept if this run fails
  const bool keep = (IsRegular(folder.Path(kCsv)) || IsRegular(folder.Path(kSummary))) &&
                    !RecordsFailedRun(folder.Path(kSummary));

  AtomicFile csv(folder.Path(kCsv), WriteThrough::kRefuse);
  // the summary's file now, with its space set aside: a disk that fills during the run still takes
  // the summary that says so (kSummaryReserve is far above a summary's size, ~2 kB)
  auto js = std::make_unique<AtomicFile>(folder.Path(kSummary), WriteThrough::kRefuse);
  js->Reserve(kSummaryReserve);
  csv.Write(TimeseriesHeader(mission, chain) + "\n");
  std::ostringstream row;
  std::vector<TrackPoint> track;  // a mission's, one point per row
  auto write_row = [&](const Sample& s) {
    row.str(std::string());
    WriteRow(row, s, mission);
    csv.Write(row.str());
    if (mission) {
      track.push_back({s.t, s.latitude_deg, s.longitude_deg, AltitudeFromPaperZ(s.s.q[kZ]),
                       s.target_latitude_deg});
    }
  };
  MissionMetrics mission_metrics(sc.params.delta_max);
  auto observe = [&](const Sample& s) {
    if (!mission) return;
    MissionPoint p;
    p.t = s.t;
    p.latitude_deg = s.latitude_deg;
    p.longitude_deg = s.longitude_deg;
    p.target_latitude_deg = s.target_latitude_deg;
    p.x = s.s.q[kX];
    p.y = s.s.q[kY];
    p.delta = s.delta;
    p.incidence = s.aero.beta_S + s.delta;
    mission_metrics.Add(p);
  };

  // a segmented tether's shape (tether_shape.csv): its nodes every kShapeInterval seconds (and at
  // the end), paper frame; written when the run completes
  std::string shape = "t_s,node,x_m,y_m,z_m\n";
  const long shape_every = std::max(1L, std::lround(kShapeInterval / sc.dt));
  const auto add_shape = [&](double t) {
    const std::vector<Vec3> nodes = run.ChainNodes();
    char line[160];
    for (size_t i = 0; i < nodes.size(); ++i) {
      std::snprintf(line, sizeof line, "%.10g,%zu,%.17g,%.17g,%.17g\n", t, i, nodes[i][0],
                    nodes[i][1], nodes[i][2]);
      shape += line;
    }
  };
  const bool bar = out.progress && isatty(STDERR_FILENO);
  RunMetrics metrics;
  std::string status = "completed";
  std::string error;
  std::optional<RunFailure> failure;
  const auto t0 = std::chrono::steady_clock::now();
  int last_pct = -1;
  try {
    while (!run.done()) {
      if (InterruptRequested()) {
        status = "interrupted";
        error = std::string(InterruptMessage()) + " at t = " + std::to_string(run.time()) + " s";
        // interrupted before the first step (during the set-up): the initial state is still the
        // first row, as for a run of no steps (the metrics stay null: nothing was simulated)
        if (run.steps_taken() == 0) write_row(run.FinalSample());
        break;
      }
      const long k = run.steps_taken();
      if (run.segmented() && k % shape_every == 0) add_shape(run.time());
      const Sample s = run.Step();
      metrics.Add(s);
      observe(s);
      if (k % every == 0) write_row(s);
      if (bar) {
        const int pct = static_cast<int>(100 * run.steps_taken() / std::max(1L, run.total_steps()));
        if (pct != last_pct) {
          last_pct = pct;
          std::fprintf(stderr, "\r%s [%-50s] %3d%%", sc.name.c_str(),
                       std::string(pct / 2, '#').c_str(), pct);
        }
      }
    }
    if (status == "completed") {
      const Sample s = run.FinalSample();
      metrics.AddFinal(s);
      observe(s);
      write_row(s);
      if (run.segmented()) {
        if (run.steps_taken() % shape_every != 0) add_shape(run.time());
        AtomicFile shape_file(folder.Path(kShapeCsv), WriteThrough::kRefuse);
        shape_file.Write(shape);
        shape_file.Finish();
        shape_file.Commit();
      }
    }
  } catch (const SimulationFailure& e) {
    status = e.failure.status;  // "diverged", "controller_failed" or "outside_environment"
    error = e.what();
    failure = e.failure;
    // the last finite state's row ends the CSV (a failure at the first step: the initial state);
    // a write error here is reported like any other (the CSV then ends at the rows before it)
    try {
      if (e.failure.has_last_sample) write_row(e.failure.last_sample);
    } catch (const OutputError& w) {
      error += "; and " + std::string(w.what());
    }
  } catch (const OutputError& e) {
    status = "write_error";
    error = std::string(e.what()) + " (at t = " + std::to_string(run.time()) +
            " s; the rows before it are kept)";
  }
  if (bar) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // the CSV finished first, so the summary can record its size and checksum; an error here (the
  // last rows, fsync) is a write error of the run too
  bool csv_usable = true;
  try {
    csv.Finish();
  } catch (const OutputError&) {
    csv_usable = false;  // csv.failed(): the status below says so
  }
  if (csv.failed() && status != "write_error") {
    status = "write_error";
    error = csv.path() + ": could not be written (at the end of the run)";
  }
  // a failed run beside complete results: its own results go under the partial names
  bool partial = status != "completed" && keep;

  r.completed = status == "completed";
  r.summary = metrics.ToJson();
  r.summary["environment"] = EnvironmentSummary(sc, run.environment());
  r.summary["scenario"] = sc.path;
  r.summary["scenario_name"] = sc.name;
  r.summary["engine"] = run.engine_name();
  r.summary["dt_s"] = sc.dt;
  // the step against the run's fast modes (control/step_stability.h): [] when it is well below
  r.summary["step_warnings"] = run.step_warnings();
  r.summary["duration_s"] = sc.duration;
  r.summary["steps"] = run.steps_taken();
  r.summary["simulated_time_s"] = run.time();
  r.summary["status"] = status;
  r.summary["completed"] = r.completed;
  if (!error.empty()) r.summary["error"] = error;
  if (failure) failure->AddTo(r.summary);
  if (mission) {
    // the mission's figures (mission/mission_metrics.h) and what it was asked
    nlohmann::json m = mission_metrics.ToJson();
    m["start_latitude_deg"] = sc.mission.origin_latitude_deg;
    m["start_longitude_deg"] = sc.mission.origin_longitude_deg;
    m["start_time"] = IsoUtc(static_cast<double>(sc.wind.start_unix_s));
    m["target_latitude_deg"] = sc.mission.target_latitude_deg;
    m["changes"] = nlohmann::json::array();
    for (const MissionChange& c : sc.mission.changes) {
      m["changes"].push_back(
          {{"at_s", c.start}, {"duration_s", c.duration}, {"latitude_deg", c.latitude_deg}});
    }
    m["track_points"] = track.size();
    r.summary["mission"] = m;
  }
  r.summary["wall_time_s"] = wall;
  // null for a run of no steps (nothing was simulated to compare with the wall time)
  r.summary["real_time_factor"] =
      wall > 0 && run.steps_taken() > 0 ? nlohmann::json(run.time() / wall) : nlohmann::json();
  // what the summary belongs to: a reader checks the CSV's size and SHA-256 against these
  const auto describe_csv = [&] {
    if (csv_usable) {
      r.summary["timeseries_file"] = partial ? kPartialCsv : kCsv;
      r.summary["timeseries_rows"] = csv.writes() > 0 ? csv.writes() - 1 : 0;
      r.summary["timeseries_bytes"] = csv.bytes();
      r.summary["timeseries_sha256"] = csv.sha256();
    } else {
      r.summary["timeseries_file"] = nullptr;
    }
  };
  // the summary written into its file (a byte of a path that is not UTF-8 becomes U+FFFD: the
  // dump would fail otherwise); false, with the error noted, when it cannot be
  const auto write_summary = [&](AtomicFile& f) {
    try {
      f.Write(r.summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      f.Finish();
      return true;
    } catch (const OutputError& e) {
      r.errors.push_back(e.what());
      return false;
    }
  };
  describe_csv();
  if (!write_summary(*js)) {
    js.reset();
    // complete results are not replaced by a CSV without its summary: this run's go beside them
    if (keep && !partial) {
      partial = true;
      describe_csv();
    }
  }

  // commits this run's pair under the names csv_to and summary_to, never leaving one run's CSV
  // beside another run's summary: the summary there before is moved aside first (and put back if
  // the CSV cannot be committed), then the CSV and this run's summary are renamed into place.
  // false, with the folder unchanged, when the pair cannot be committed under those names
  const auto commit = [&](const std::string& csv_to, const std::string& summary_to) {
    std::unique_ptr<TempFile> aside;  // the earlier summary, removed at the end unless put back
    try {
      if (IsRegular(summary_to)) {
        aside = std::make_unique<TempFile>(summary_to);
        if (std::rename(summary_to.c_str(), aside->path().c_str()) != 0) {
          throw OutputError(summary_to, "could not be moved aside for this run's results: " +
                                            std::string(std::strerror(errno)));
        }
      }
    } catch (const std::exception& e) {
      r.errors.push_back(e.what());
      return false;
    }
    const auto put_back = [&] {
      if (aside) std::rename(aside->path().c_str(), summary_to.c_str());
    };
    if (csv_usable) {
      try {
        csv.CommitAs(csv_to);
        r.csv_path = csv_to;
      } catch (const std::exception& e) {  // OutputError, or InputError: the name became a link
        r.errors.push_back(e.what());
        put_back();
        return false;
      }
    } else if (IsRegular(csv_to) && std::remove(csv_to.c_str()) != 0) {
      // this run has no CSV: an earlier one at that name must not stay beside this run's summary
      r.errors.push_back(csv_to +
                         ": an earlier run's CSV could not be removed: " + std::strerror(errno));
      put_back();
      return false;
    }
    if (js) {
      try {
        js->CommitAs(summary_to);
        r.summary_path = summary_to;
      } catch (const std::exception& e) {
        r.errors.push_back(e.what());
      }
    }
    if (aside && r.summary_path.empty()) {
      r.notes.push_back("removed " + summary_to + ": it described an earlier run's results");
    }
    return true;
  };
  bool committed = commit(folder.Path(partial ? kPartialCsv : kCsv),
                          folder.Path(partial ? kPartialSummary : kSummary));
  if (!committed && !partial) {
    // the names of the results could not be taken (the folder is as it was): this run's results
    // under the partial names instead, with a summary that names its CSV so
    partial = true;
    describe_csv();
    try {
      js = std::make_unique<AtomicFile>(folder.Path(kPartialSummary), WriteThrough::kRefuse);
      if (!write_summary(*js)) js.reset();
    } catch (const std::exception& e) {
      r.errors.push_back(e.what());
      js.reset();
    }
    committed = commit(folder.Path(kPartialCsv), folder.Path(kPartialSummary));
  }
  // a mission's track files, beside the CSV they were made from (atomically, each on its own)
  if (mission && committed) {
    const TrackInfo info{sc.name, sc.wind.start_unix_s};
    const struct {
      const char* name;
      const char* partial_name;
      std::string text;
    } files[2] = {{kTrackJson, kPartialTrackJson, TrackGeoJson(track, info)},
                  {kTrackKml, kPartialTrackKml, TrackKml(track, info)}};
    for (const auto& f : files) {
      try {
        AtomicFile out(folder.Path(partial ? f.partial_name : f.name), WriteThrough::kRefuse);
        out.Write(f.text);
        out.Commit();
        r.track_paths.push_back(out.path());
      } catch (const std::exception& e) {
        r.errors.push_back(e.what());
      }
    }
  }
  if (partial && committed) {
    r.notes.push_back(out.out_dir +
                      (keep ? " holds the complete results of an earlier run: kept"
                            : ": the results' names could not be taken (above)") +
                      "; this run's results are in " + folder.Path(kPartialCsv) +
                      (r.summary_path.empty() ? "" : " and " + r.summary_path));
  } else if (committed) {
    std::vector<const char*> partials = {kPartialCsv, kPartialSummary};
    if (mission) partials.insert(partials.end(), {kPartialTrackJson, kPartialTrackKml});
    for (const char* name : partials) {
      const std::string p = folder.Path(name);
      if (IsRegular(p) && std::remove(p.c_str()) == 0) {
        r.notes.push_back("removed " + p + ", the partial result of an earlier run");
      }
    }
  }

  if (status == "write_error" || !r.errors.empty()) {
    r.exit_code = 5;
  } else if (status == "interrupted") {
    r.exit_code = 4;
  } else if (status == "diverged" || status == "controller_failed" ||
             status == "outside_environment") {
    r.exit_code = 3;
  }
  return r;
}

}  // namespace stratosat
