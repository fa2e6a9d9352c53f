// The built `stratosat` program end to end, in a subprocess: every bad input on the command line
// ends with exit code 2, a message on stderr naming the file, key or option and what is accepted,
// and no output left behind; SIGINT and SIGTERM end a long run with exit code 4, summary.json
// saying "interrupted" and the CSV rows written so far.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/netcdf_test_file.h"
#include "support/scenario_test_support.h"
#include "support/video_probe.h"

namespace stratosat {
namespace {

namespace fs = std::filesystem;

const std::string kParamsPath = std::string(STRATOSAT_MODELS_DIR) + "/params.toml";

struct CliResult {
  int exit_code = -1;    // the program's exit status, or -1 when a signal ended it
  int term_signal = 0;   // the signal that ended it, if any
  std::string out, err;  // what it wrote to stdout and stderr
};

// how the program is started, beyond its arguments
struct CliEnv {
  std::vector<std::string> env;            // NAME=value entries set (or replaced) for it
  rlim_t file_size_limit = RLIM_INFINITY;  // ulimit -f [bytes]
  bool own_process_group = false;  // it leads a process group; signals go to the whole group
  std::string stdout_path;         // its standard output instead of a capture file
  int blocked_signal = 0;          // blocked when it starts (a signal sent is pending until main)
  std::vector<int> closed_fds;     // standard streams closed when it starts (`>&-`)
};

// a started program, its output captured in files of a separate temporary folder (so cwd holds
// only what the program writes)
struct CliProcess {
  pid_t pid = -1;
  fs::path capture;
  bool group = false;
};

CliProcess StartCli(const std::vector<std::string>& args, const fs::path& cwd,
                    const CliEnv& how = {}) {
  CliProcess p;
  p.capture = TempDir("cli_capture");
  p.group = how.own_process_group;
  const std::string out_file =
                        how.stdout_path.empty() ? (p.capture / "stdout").string() : how.stdout_path,
                    err_file = (p.capture / "stderr").string();
  std::vector<std::string> argv_s = {STRATOSAT_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  // the environment: this process's, with how.env set
  std::vector<std::string> env_s;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const std::string& set : how.env) {
      replaced |= entry.substr(0, entry.find('=') + 1) == set.substr(0, set.find('=') + 1);
    }
    if (!replaced) env_s.push_back(entry);
  }
  env_s.insert(env_s.end(), how.env.begin(), how.env.end());
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);

  // a blocked signal is blocked from the fork on (the child inherits the mask), so one sent at
  // once is pending in it
  sigset_t blocked, old_mask;
  sigemptyset(&blocked);
  if (how.blocked_signal != 0) sigaddset(&blocked, how.blocked_signal);
  pthread_sigmask(SIG_BLOCK, &blocked, &old_mask);
  p.pid = fork();
  if (p.pid != 0) pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  if (p.pid == 0) {
    // child: only async-signal-safe calls until exec
    const int o = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0 || chdir(cwd.c_str()) != 0) _exit(127);
    if (how.own_process_group) setpgid(0, 0);
    for (const int fd : how.closed_fds) close(fd);
    if (how.file_size_limit != RLIM_INFINITY) {
      const rlimit lim = {how.file_size_limit, how.file_size_limit};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  // the group exists before the caller may signal it
  if (how.own_process_group && p.pid > 0) setpgid(p.pid, p.pid);
  return p;
}

// sig to the program (to its whole process group when it leads one)
void SignalCli(const CliProcess& p, int sig) { kill(p.group ? -p.pid : p.pid, sig); }

CliResult WaitCli(const CliProcess& p) {
  CliResult r;
  if (p.pid < 0) return r;
  int status = 0;
  waitpid(p.pid, &status, 0);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.term_signal = WTERMSIG(status);
  r.out = ReadText((p.capture / "stdout").string());
  r.err = ReadText((p.capture / "stderr").string());
  fs::remove_all(p.capture);
  return r;
}

// waits (at most 60 s) until started() holds or the program ends
void WaitUntil(const CliProcess& p, const std::function<bool()>& started) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto running = [&] {
    siginfo_t info = {};
    // WNOWAIT: looked at, not reaped (WaitCli reaps it)
    return waitid(P_PID, static_cast<id_t>(p.pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == 0;
  };
  while (!started() && std::chrono::steady_clock::now() < give_up && running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// runs `stratosat args...` in cwd; when signal_to_send is not 0 it is sent once `started()` holds
// (or after 60 s) and then `delay` has passed
CliResult RunCli(const std::vector<std::string>& args, const fs::path& cwd, int signal_to_send = 0,
                 const std::function<bool()>& started = {},
                 std::chrono::milliseconds delay = std::chrono::milliseconds(500),
                 const CliEnv& how = {}) {
  const CliProcess p = StartCli(args, cwd, how);
  if (p.pid > 0 && signal_to_send != 0) {
    WaitUntil(p, started);
    std::this_thread::sleep_for(delay);
    SignalCli(p, signal_to_send);
  }
  return WaitCli(p);
}

// every file and folder below dir (relative paths), to see what a failed run left behind
std::set<std::string> Tree(const fs::path& dir) {
  std::set<std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    t.insert(fs::relative(e.path(), dir).string());
  }
  return t;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "text to replace not found: " << from;
    return text;
  }
  return text.replace(pos, from.size(), to);
}

// the paper scenario cut to 10 s (a run that succeeds in well under a second)
std::string ShortScenario() {
  return Replace(PaperScenarioText(), "duration = 10000.0", "duration = 10.0");
}

std::string ParamsWith(const std::string& from, const std::string& to) {
  return Replace(ReadText(kParamsPath), from, to);
}

void Write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// "line N" of the first line of text holding `what` (1-based, as TOML messages count)
std::string LineOf(const std::string& text, const std::string& what) {
  const auto pos = text.find(what);
  EXPECT_NE(pos, std::string::npos) << what;
  return "line " + std::to_string(1 + std::count(text.begin(), text.begin() + pos, '\n'));
}

// a scenario in dir using the parameter file dir/params.toml
std::string ScenarioWithParams(const fs::path& dir, const std::string& params_text) {
  Write(dir / "params.toml", params_text);
  return WriteScenario(dir, Replace(ShortScenario(), kParamsPath, (dir / "params.toml").string()));
}

// the generated MJCF exported by the program itself into dir/name, then edited
std::string ExportMjcf(const fs::path& dir, const std::string& name) {
  const CliResult r = RunCli({"export-mjcf", "--out", (dir / name).string()}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return ReadText((dir / name).string());
}

// a scenario in dir running the MJCF file `mjcf` (relative to the scenario)
std::string ScenarioWithMjcf(const fs::path& dir, const std::string& mjcf) {
  return WriteScenario(dir, Replace(ShortScenario(), "# mjcf = ", "mjcf = \"" + mjcf + "\"  # "));
}

struct Invocation {
  std::vector<std::string> args;
  std::vector<std::string> expect;  // substrings stderr must hold
  CliEnv how = {};                  // how the program is started
};

struct CliCase {
  const char* name;
  // prepares the case's folder (the program's working folder) and returns the command line
  std::function<Invocation(const fs::path& dir)> setup;
};

std::vector<std::string> RunArgs(const std::string& scenario, const fs::path& dir) {
  return {"run", scenario, "--no-progress", "--out", (dir / "out").string()};
}

// `render` of the 10 s scenario into dir/v.mp4 at 160x120 with extra arguments
Invocation RenderCase(const fs::path& d, const std::vector<std::string>& extra,
                      const std::vector<std::string>& expect) {
  std::vector<std::string> args = {"render",       WriteScenario(d, ShortScenario()),
                                   "--out",        (d / "v.mp4").string(),
                                   "--size",       "160x120",
                                   "--no-progress"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Invocation{args, expect};
}

// the same with the tether segmented (20 segments)
Invocation RenderSegmentsCase(const fs::path& d, const std::vector<std::string>& extra,
                              const std::vector<std::string>& expect) {
  Invocation inv = RenderCase(d, extra, expect);
  inv.args[1] = WriteScenario(d, ShortScenario() + "\n[tether]\nmodel = \"segments\"\n");
  return inv;
}

const std::vector<CliCase>& Cases() {
  static const std::vector<CliCase> cases = {
      {"missing_scenario_file",
       [](const fs::path& d) {
         const std::string p = (d / "nothere.toml").string();
         return Invocation{RunArgs(p, d), {p, "cannot open file"}};
       }},
      {"unreadable_scenario_file",
       [](const fs::path& d) {
         if (geteuid() == 0) {
           // root reads a file whatever its mode: a folder in its place is unreadable as a file
           const std::string p = (d / "folder.toml").string();
           fs::create_directory(p);
           return Invocation{RunArgs(p, d), {p, "is a folder"}};
         }
         const std::string p = WriteScenario(d, ShortScenario());
         chmod(p.c_str(), 0);
         return Invocation{RunArgs(p, d), {p, "cannot open file"}};
       }},
      {"scenario_syntax_error",
       [](const fs::path& d) {
         const std::string text = Replace(ShortScenario(), "dt = 0.1", "dt = = 0.1");
         const std::string p = WriteScenario(d, text);
         return Invocation{RunArgs(p, d), {p, LineOf(text, "dt = = 0.1"), "TOML syntax error"}};
       }},
      {"scenario_unknown_key",
       [](const fs::path& d) {
         const std::string p = WriteScenario(d, Replace(ShortScenario(), "dt = 0.1", "dtt = 0.1"));
         return Invocation{RunArgs(p, d), {p, "simulation.dtt", "unknown key", "accepted: "}};
       }},
      {"scenario_nan",
       [](const fs::path& d) {
         const std::string text = Replace(ShortScenario(), "duration = 10.0", "duration = nan");
         const std::string p = WriteScenario(d, text);
         return Invocation{RunArgs(p, d),
                           {p, "simulation.duration (" + LineOf(text, "duration = nan") + ")",
                            "is NaN", "accepted: 0 <= duration <= 10000000 s"}};
       }},
      {"params_negative_mass",
       [](const fs::path& d) {
         const std::string s = ScenarioWithParams(d, ParamsWith("m_S = 90.0", "m_S = -90.0"));
         return Invocation{
             RunArgs(s, d),
             {(d / "params.toml").string(), "sail.m_S", "out of range", "1e-06 <= m_S"}};
       }},
      {"params_zero_area",
       [](const fs::path& d) {
         const std::string s = ScenarioWithParams(d, ParamsWith("S_B = 6496.3", "S_B = 0.0"));
         return Invocation{
             RunArgs(s, d),
             {(d / "params.toml").string(), "balloon.S_B", "out of range", "0 < S_B"}};
       }},
      {"params_tether_length_out_of_range",
       [](const fs::path& d) {
         const std::string s = ScenarioWithParams(d, ParamsWith("l = 15000.0", "l = 1e6"));
         return Invocation{RunArgs(s, d),
                           {(d / "params.toml").string(), "tether.l", "100 <= l <= 50000 m"}};
       }},
      {"output_folder_under_a_file",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         Write(d / "afile", "a regular file\n");
         const std::string out = (d / "afile" / "out").string();
         return Invocation{{"run", s, "--no-progress", "--out", out},
                           {out, "cannot create output folder"}};
       }},
      {"output_folder_in_proc",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         const std::string out = "/proc/stratosat_cli_test/out";
         return Invocation{{"run", s, "--no-progress", "--out", out},
                           {out, "cannot create output folder"}};
       }},
      {"unknown_engine",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         auto args = RunArgs(s, d);
         args.insert(args.end(), {"--engine", "bullet"});
         return Invocation{args, {"--engine", "\"bullet\"", "accepted: mujoco, analytic"}};
       }},
      {"unknown_subcommand",
       [](const fs::path&) {
         return Invocation{{"frobnicate"}, {"subcommand", "\"frobnicate\"", "accepted: ", "run"}};
       }},
      {"unknown_option",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         auto args = RunArgs(s, d);
         args.push_back("--bogus");
         return Invocation{args, {"--bogus"}};
       }},
      {"missing_scenario_argument",
       [](const fs::path&) {
         return Invocation{{"run"}, {"scenario is required"}};
       }},
      {"mjcf_fails_to_load",
       [](const fs::path& d) {
         // a closing tag missing: MuJoCo's own XML message must reach the user, with the line of
         // the element left open (<body>, line 3)
         Write(d / "broken.xml",
               "<mujoco>\n  <worldbody>\n    <body>\n  </worldbody>\n</mujoco>\n");
         const std::string s = ScenarioWithMjcf(d, "broken.xml");
         return Invocation{RunArgs(s, d),
                           {(d / "broken.xml").string(), "MuJoCo could not load the model",
                            "XML_ERROR_MISMATCHED_ELEMENT", "Line number=3"}};
       }},
      {"mjcf_file_missing",
       [](const fs::path& d) {
         const std::string s = ScenarioWithMjcf(d, "nothere.xml");
         return Invocation{RunArgs(s, d),
                           {s, "scenario.mjcf (" + LineOf(ReadText(s), "mjcf = ") + ")",
                            (d / "nothere.xml").string(), "accepted: an MJCF file"}};
       }},
      {"mjcf_joint_renamed",
       [](const fs::path& d) {
         // the exported model with joint sail_yaw (and the actuator driving it) renamed: it loads,
         // but its joints are not the ones the coordinate map expects
         std::string xml = ExportMjcf(d, "exported.xml");
         for (size_t p; (p = xml.find("\"sail_yaw\"")) != std::string::npos;) {
           xml.replace(p, 10, "\"sail_spin\"");
         }
         Write(d / "renamed.xml", xml);
         const std::string s = ScenarioWithMjcf(d, "renamed.xml");
         return Invocation{RunArgs(s, d),
                           {(d / "renamed.xml").string(), "joint sail_yaw", "missing",
                            "accepted: a hinge joint named sail_yaw"}};
       }},
      {"initial_state_out_of_range",
       [](const fs::path& d) {
         const std::string s =
             WriteScenario(d, Replace(ShortScenario(), "beta = 0.0", "beta = 1.5"));
         return Invocation{RunArgs(s, d),
                           {s, "initial.beta", "out of range", "-1 <= beta <= 1 rad"}};
       }},
      {"export_mjcf_bad_params",
       [](const fs::path& d) {
         Write(d / "params.toml", ParamsWith("m_T = 22.5", "m_T = 0.0"));
         const std::string p = (d / "params.toml").string();
         return Invocation{{"export-mjcf", "--params", p, "--out", (d / "out").string()},
                           {p, "tether.m_T", "1e-06 <= m_T"}};
       }},
      {"validate_missing_params",
       [](const fs::path& d) {
         const std::string p = (d / "nothere.toml").string();
         return Invocation{{"validate", "--params", p, "--out", (d / "out").string()},
                           {p, "cannot open file"}};
       }},
      // ---- output paths (issue 8, section 1): refused before anything is written ----
      {"run_out_holds_results",
       [](const fs::path& d) {
         fs::create_directory(d / "res");
         Write(d / "res" / "timeseries.csv", "an earlier run's\n");
         Write(d / "res" / "summary.json", "{}\n");
         return Invocation{
             {"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out",
              (d / "res").string()},
             {(d / "res").string(), "holds the results of an earlier run", "--overwrite"}};
       }},
      {"run_out_csv_is_a_symlink",
       [](const fs::path& d) {
         fs::create_directory(d / "res");
         Write(d / "mine.csv", "the user's own file\n");
         fs::create_symlink(d / "mine.csv", d / "res" / "timeseries.csv");
         return Invocation{{"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out",
                            (d / "res").string(), "--overwrite"},
                           {(d / "res" / "timeseries.csv").string(), "is a symbolic link"}};
       }},
      {"run_out_summary_is_a_folder",
       [](const fs::path& d) {
         fs::create_directories(d / "res" / "summary.json");
         return Invocation{{"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out",
                            (d / "res").string(), "--overwrite"},
                           {(d / "res" / "summary.json").string(), "is a folder"}};
       }},
      {"run_out_is_a_file",
       [](const fs::path& d) {
         Write(d / "afile", "a regular file\n");
         return Invocation{
             {"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out",
              (d / "afile").string()},
             {(d / "afile").string(), "cannot create output folder", "a file of that name exists"}};
       }},
      {"run_out_not_writable",
       [](const fs::path& d) {
         // sysfs: nobody, root included, creates a file there
         return Invocation{
             {"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out", "/sys/kernel"},
             {"/sys/kernel", "the output folder is not writable"}};
       }},
      {"run_output_too_large",
       [](const fs::path& d) {
         // 1e7 s at a row per 0.1 s: 1e8 rows
         std::string text = Replace(ShortScenario(), "duration = 10.0", "duration = 10000000.0");
         text = Replace(text, "sample_interval = 1.0", "sample_interval = 0.1");
         const std::string s = WriteScenario(d, text);
         return Invocation{RunArgs(s, d),
                           {s, "up to 78678 MiB of timeseries.csv", "above the limit of 2048 MiB",
                            "--allow-large-output"}};
       }},
      {"scenario_name_climbs_out",
       [](const fs::path& d) {
         const std::string text =
             Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"../escape\"");
         const std::string s = WriteScenario(d, text);
         return Invocation{{"run", s, "--no-progress"},
                           {s, "scenario.name (" + LineOf(text, "name = ") + ")", "contains '/'",
                            "accepted: one folder name"}};
       }},
      {"scenario_name_dot_dot",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"..\""));
         return Invocation{{"run", s, "--no-progress"}, {s, "scenario.name", "not a folder name"}};
       }},
      {"scenario_name_empty",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"\""));
         return Invocation{{"run", s, "--no-progress"}, {s, "scenario.name", "is empty"}};
       }},
      {"scenario_name_control_character",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"a\\nb\""));
         return Invocation{{"run", s, "--no-progress"},
                           {s, "scenario.name", "control character 0x0a"}};
       }},
      {"scenario_name_backslash",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = 'a\\b'"));
         return Invocation{{"run", s, "--no-progress"}, {s, "scenario.name", "contains '\\'"}};
       }},
      {"scenario_name_c1_control",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"a\\u0085b\""));
         return Invocation{{"run", s, "--no-progress"},
                           {s, "scenario.name", "control character 0x85"}};
       }},
      {"scenario_name_bidi_override",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"a\\u202eb\""));
         return Invocation{{"run", s, "--no-progress"},
                           {s, "scenario.name", "invisible character U+202E"}};
       }},
      {"scenario_name_option_like",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"-rf\""));
         return Invocation{{"run", s, "--no-progress"}, {s, "scenario.name", "starts with '-'"}};
       }},
      {"run_out_empty",
       [](const fs::path& d) {
         return Invocation{{"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out", ""},
                           {"--out: is empty"}};
       }},
      {"run_engine_empty",
       [](const fs::path& d) {
         auto args = RunArgs(WriteScenario(d, ShortScenario()), d);
         args.insert(args.end(), {"--engine", ""});
         return Invocation{args, {"--engine: is empty"}};
       }},
      {"run_scenario_empty",
       [](const fs::path&) {
         return Invocation{{"run", ""}, {"scenario: is empty"}};
       }},
      {"render_out_empty",
       [](const fs::path& d) {
         // RenderCase gives its own --out: this invocation has only the empty one
         return Invocation{
             {"render", WriteScenario(d, ShortScenario()), "--out", "", "--no-progress"},
             {"command line: --out: is empty"}};
       }},
      {"render_fps_empty",
       [](const fs::path& d) {
         return RenderCase(d, {"--fps", ""}, {"--fps: is empty"});
       }},
      {"validate_out_empty",
       [](const fs::path&) {
         return Invocation{{"validate", "--out", ""}, {"--out: is empty"}};
       }},
      {"export_out_empty",
       [](const fs::path&) {
         return Invocation{{"export-mjcf", "--out", ""}, {"--out: is empty"}};
       }},
      {"run_segments_analytic_bad_count",
       [](const fs::path& d) {
         const std::string sc =
             WriteScenario(d, ShortScenario() + "\n[tether]\nmodel = \"segments\"\nsegments = 0\n");
         return Invocation{
             {"run", sc, "--engine", "analytic", "--out", (d / "o").string(), "--no-progress"},
             {"tether.segments", "1"}};
       }},
      // a segmented tether renders (CliTest.RenderDrawsASegmentedTether); its bad options are
      // refused as the rigid one's
      {"render_segments_fps_zero",
       [](const fs::path& d) {
         return RenderSegmentsCase(d, {"--fps", "0"}, {"--fps", "out of range"});
       }},
      {"render_segments_too_many_frames",
       [](const fs::path& d) {
         return RenderSegmentsCase(d, {"--speed", "1e-5"},
                                   {"--speed", "above the limit of 100000 frames"});
       }},
      {"render_segments_odd_size",
       [](const fs::path& d) {
         auto inv = RenderSegmentsCase(d, {}, {"--size", "\"161x120\" is not a frame size"});
         inv.args[5] = "161x120";
         return inv;
       }},
      {"render_segments_out_not_named_mp4",
       [](const fs::path& d) {
         auto inv = RenderSegmentsCase(d, {}, {"is not named as an MP4", "ending in .mp4"});
         inv.args[3] = (d / "v.avi").string();
         return inv;
       }},
      {"render_segments_engine_analytic",
       [](const fs::path& d) {
         const std::string sc = WriteScenario(
             d, Replace(ShortScenario(), "engine = \"mujoco\"", "engine = \"analytic\"") +
                    "\n[tether]\nmodel = \"segments\"\n");
         return Invocation{{"render", sc, "--out", (d / "v.mp4").string(), "--no-progress"},
                           {"simulation.engine", "runs only in MuJoCo with RK4"}};
       }},
      // --engine as `run` takes it: the same checks, the same words
      {"render_engine_unknown",
       [](const fs::path& d) {
         return RenderCase(
             d, {"--engine", "bullet"},
             {"command line: --engine: unknown engine \"bullet\"", "accepted: mujoco, analytic"});
       }},
      {"render_engine_empty",
       [](const fs::path& d) {
         return RenderCase(d, {"--engine", ""}, {"command line: --engine: is empty"});
       }},
      {"render_segments_engine_unknown",
       [](const fs::path& d) {
         return RenderSegmentsCase(d, {"--engine", "Analytic"},
                                   {"--engine: unknown engine \"Analytic\"", "mujoco, analytic"});
       }},
      {"export_segments_negative",
       [](const fs::path&) {
         return Invocation{{"export-mjcf", "--segments", "-3"},
                           {"--segments: out of range: -3", "1 <= N <= 1000"}};
       }},
      {"export_segments_huge",
       [](const fs::path&) {
         return Invocation{{"export-mjcf", "--segments", "1001"},
                           {"--segments: out of range: 1001"}};
       }},
      {"validate_out_symlink",
       [](const fs::path& d) {
         Write(d / "mine.json", "the user's\n");
         fs::create_symlink(d / "mine.json", d / "link.json");
         return Invocation{{"validate", "--out", (d / "link.json").string()},
                           {(d / "link.json").string(), "is a symbolic link"}};
       }},
      {"validate_out_folder",
       [](const fs::path& d) {
         return Invocation{{"validate", "--out", d.string()}, {d.string(), "is a folder"}};
       }},
      {"validate_out_missing_folder",
       [](const fs::path& d) {
         const std::string out = (d / "no" / "v.json").string();
         return Invocation{{"validate", "--out", out},
                           {out, "the folder " + (d / "no").string() + " does not exist"}};
       }},
      {"export_out_symlink",
       [](const fs::path& d) {
         Write(d / "mine.xml", "the user's\n");
         fs::create_symlink(d / "mine.xml", d / "link.xml");
         return Invocation{{"export-mjcf", "--out", (d / "link.xml").string()},
                           {(d / "link.xml").string(), "is a symbolic link"}};
       }},
      {"export_out_dangling_symlink",
       [](const fs::path& d) {
         fs::create_symlink(d / "nothing.xml", d / "link.xml");
         return Invocation{{"export-mjcf", "--out", (d / "link.xml").string()},
                           {(d / "link.xml").string(), "is a symbolic link"}};
       }},
      {"export_out_trailing_slash",
       [](const fs::path& d) {
         const std::string out = (d / "new").string() + "/";
         return Invocation{{"export-mjcf", "--out", out}, {out, "names a folder, not a file"}};
       }},
      {"export_out_under_a_file",
       [](const fs::path& d) {
         Write(d / "afile", "x\n");
         const std::string out = (d / "afile" / "m.xml").string();
         return Invocation{{"export-mjcf", "--out", out},
                           {out, (d / "afile").string() + " is not a folder"}};
       }},
      {"export_out_fifo_without_reader",
       [](const fs::path& d) {
         mkfifo((d / "pipe").c_str(), 0644);
         return Invocation{{"export-mjcf", "--out", (d / "pipe").string()},
                           {(d / "pipe").string(), "is a FIFO that no program reads"}};
       }},
      {"export_out_not_writable",
       [](const fs::path&) {
         return Invocation{{"export-mjcf", "--out", "/sys/kernel/m.xml"},
                           {"/sys/kernel/m.xml", "the folder /sys/kernel is not writable"}};
       }},
      // ---- outputs that would replace an input of the command ----
      {"export_out_is_the_params",
       [](const fs::path& d) {
         Write(d / "p.toml", ReadText(kParamsPath));
         const std::string p = (d / "p.toml").string();
         return Invocation{{"export-mjcf", "--params", p, "--out", p},
                           {p + ": is the parameter file", "never replaces an input"}};
       }},
      {"export_out_is_a_hard_link_of_the_params",
       [](const fs::path& d) {
         Write(d / "p.toml", ReadText(kParamsPath));
         fs::create_hard_link(d / "p.toml", d / "same.toml");
         return Invocation{{"export-mjcf", "--params", (d / "p.toml").string(), "--out",
                            (d / "same.toml").string()},
                           {(d / "same.toml").string() + ": is the parameter file"}};
       }},
      {"validate_out_is_the_params",
       [](const fs::path& d) {
         Write(d / "p.toml", ReadText(kParamsPath));
         const std::string p = (d / "p.toml").string();
         return Invocation{{"validate", "--params", p, "--out", p},
                           {p + ": is the parameter file"}};
       }},
      {"render_out_is_the_scenario",
       [](const fs::path& d) {
         auto inv = RenderCase(d, {}, {});
         inv.args[3] = inv.args[1];
         inv.expect = {inv.args[1] + ": is the scenario file"};
         return inv;
       }},
      {"run_out_holds_the_scenario_as_summary_json",
       [](const fs::path& d) {
         // (a folder other than out/: the table checks that no out/ appears)
         fs::create_directory(d / "res");
         const std::string s = WriteScenario(d / "res", ShortScenario(), "summary.json");
         return Invocation{
             {"run", s, "--no-progress", "--overwrite", "--out", (d / "res").string()},
             {s + ": is the scenario file"}};
       }},
      {"render_out_not_named_mp4",
       [](const fs::path& d) {
         Write(d / "notes.txt", "the user's notes\n");
         auto inv = RenderCase(
             d, {}, {(d / "notes.txt").string(), "is not named as an MP4", "ending in .mp4"});
         inv.args[3] = (d / "notes.txt").string();
         return inv;
       }},
      // ---- the lock file's name taken by something that is not a stratosat lock ----
      {"run_lock_name_holds_a_users_file",
       [](const fs::path& d) {
         fs::create_directory(d / "res");
         Write(d / "res" / ".stratosat.lock", "the user's notes\n");
         return Invocation{{"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out",
                            (d / "res").string()},
                           {(d / "res" / ".stratosat.lock").string(),
                            "not a stratosat lock file and is left alone"}};
       }},
      {"run_lock_name_is_a_hard_link",
       [](const fs::path& d) {
         fs::create_directory(d / "res");
         Write(d / "precious", "precious\n");
         fs::create_hard_link(d / "precious", d / "res" / ".stratosat.lock");
         return Invocation{{"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out",
                            (d / "res").string()},
                           {".stratosat.lock", "has other names (hard links)"}};
       }},
      // ---- folders that take no files, paths too long: the user's errors, nothing left ----
      {"run_out_in_procfs",
       [](const fs::path& d) {
         return Invocation{
             {"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out", "/proc/self"},
             // root: "no file can be created in the folder" (ENOENT), others: "not writable"
             {"/proc/self", "(accepted: a folder you can write to)"}};
       }},
      {"run_out_too_long_for_its_files",
       [](const fs::path& d) {
         // a new folder whose path fits PATH_MAX (4096 bytes with the NUL) but not with the
         // temporary names of its files (45 bytes more): refused, and the folder is not left behind
         std::string deep = d.string();
         while (deep.size() + 201 < 4000) deep += "/" + std::string(200, 'd');
         fs::create_directories(deep);
         const std::string out = deep + "/" + std::string(4070 - deep.size() - 1, 'o');
         return Invocation{
             {"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out", out},
             {"the name is too long"}};
       }},
      {"render_ffmpeg_on_path_is_a_folder",
       [](const fs::path& d) {
         fs::create_directories(d / "bin" / "ffmpeg");
         auto inv = RenderCase(d, {}, {"ffmpeg", "not found on PATH"});
         inv.how.env = {"PATH=" + (d / "bin").string()};
         return inv;
       }},
      // ---- render: every check before the first frame (issue 8, section 2) ----
      {"render_fps_zero",
       [](const fs::path& d) {
         return RenderCase(d, {"--fps", "0"}, {"--fps", "out of range"});
       }},
      {"render_fps_negative",
       [](const fs::path& d) {
         return RenderCase(d, {"--fps", "-30"}, {"--fps", "1 <= fps"});
       }},
      {"render_fps_nan",
       [](const fs::path& d) {
         return RenderCase(d, {"--fps", "nan"}, {"--fps", "nan"});
       }},
      {"render_fps_too_high",
       [](const fs::path& d) {
         return RenderCase(d, {"--fps", "1e9"}, {"--fps", "<= 240"});
       }},
      {"render_speed_zero",
       [](const fs::path& d) {
         return RenderCase(d, {"--speed", "0"}, {"--speed", "out of range: 0"});
       }},
      {"render_speed_negative",
       [](const fs::path& d) {
         return RenderCase(d, {"--speed", "-250"}, {"--speed", "0 < speed"});
       }},
      {"render_speed_infinite",
       [](const fs::path& d) {
         return RenderCase(d, {"--speed", "inf"}, {"--speed", "inf"});
       }},
      {"render_speed_huge",
       [](const fs::path& d) {
         return RenderCase(d, {"--speed", "1e300"}, {"--speed", "<= 1e9"});
       }},
      {"render_too_many_frames",
       [](const fs::path& d) {
         // 10 s at 1e-5 simulated s per video s, 30 fps: 3e7 frames
         return RenderCase(d, {"--speed", "1e-5"},
                           {"--speed", "3e+07 frames", "above the limit of 100000 frames",
                            "--allow-large-output"});
       }},
      {"render_frame_count_overflows",
       [](const fs::path& d) {
         // 3e302 frames: more than an int holds, with or without the flag
         return RenderCase(d, {"--speed", "1e-300", "--allow-large-output"},
                           {"--speed", "more than can be rendered"});
       }},
      {"render_size_overflows",
       [](const fs::path& d) {
         auto inv = RenderCase(d, {}, {"--size", "\"99999999999x720\" is not a frame size"});
         inv.args[5] = "99999999999x720";
         return inv;
       }},
      {"render_out_folder",
       [](const fs::path& d) {
         fs::create_directory(d / "v.mp4");
         return RenderCase(d, {}, {(d / "v.mp4").string(), "is a folder"});
       }},
      {"render_out_missing_folder",
       [](const fs::path& d) {
         auto inv = RenderCase(d, {}, {});
         inv.args[3] = (d / "no" / "v.mp4").string();
         inv.expect = {inv.args[3], "the folder " + (d / "no").string() + " does not exist"};
         return inv;
       }},
      {"render_out_symlink",
       [](const fs::path& d) {
         Write(d / "mine.mp4", "the user's\n");
         fs::create_symlink(d / "mine.mp4", d / "v.mp4");
         return RenderCase(d, {}, {(d / "v.mp4").string(), "is a symbolic link"});
       }},
      {"render_out_device",
       [](const fs::path& d) {
         auto inv = RenderCase(d, {}, {"/dev/null", "is a character device, not a regular file"});
         inv.args[3] = "/dev/null";
         return inv;
       }},
      {"render_out_not_writable",
       [](const fs::path& d) {
         auto inv = RenderCase(d, {}, {"the folder /sys/kernel is not writable"});
         inv.args[3] = "/sys/kernel/v.mp4";
         return inv;
       }},
      {"render_without_ffmpeg",
       [](const fs::path& d) {
         auto inv = RenderCase(d, {}, {"ffmpeg", "not found on PATH", "apt-get install ffmpeg"});
         inv.how.env = {"PATH=/nonexistent_stratosat_test"};
         return inv;
       }},
      // the scenario's world (io/scenario_environment.h): the scenario's key and line
      {"scenario_wind_file_missing",
       [](const fs::path& d) {
         const std::string text =
             ShortScenario() + "\n[wind]\nkind = \"profile\"\nfile = \"nothere.csv\"\n";
         const std::string s = WriteScenario(d, text);
         return Invocation{RunArgs(s, d),
                           {s + ": wind.file (" + LineOf(text, "nothere.csv") + "): ",
                            (d / "nothere.csv").string() + ": cannot open file",
                            "(accepted: the profile file, relative to the scenario file)"}};
       }},
      {"scenario_origin_outside_the_gridded_file",
       [](const fs::path& d) {
         const std::string text = ShortScenario() + "\n[wind]\nkind = \"gridded\"\nfile = \"" +
                                  std::string(STRATOSAT_SOURCE_DIR) +
                                  "/scenarios/data/synthetic_era5_winter.nc\"\n[origin]\n"
                                  "latitude = 50.0\nlongitude = 117.5\n"
                                  "start_time = \"2024-01-15T00:00:00Z\"\n";
         const std::string s = WriteScenario(d, text);
         return Invocation{RunArgs(s, d),
                           {s + ": origin.latitude (" + LineOf(text, "latitude = 50.0") + "): ",
                            "(accepted: an origin inside the file's area: 35 <= latitude <= 45 "
                            "deg)"}};
       }},
      {"scenario_params_override_out_of_range",
       [](const fs::path& d) {
         const std::string text = ShortScenario() + "\n[params.sail]\nrho_S = -1\n";
         const std::string s = WriteScenario(d, text);
         return Invocation{RunArgs(s, d),
                           {s + ": params.sail.rho_S (" + LineOf(text, "rho_S = -1") +
                            "): out of range: -1 (accepted: 0 <= rho_S <= 1.5 kg/m^3)"}};
       }},
  };
  return cases;
}

// gtest prints a parameter in failure messages: the case's name rather than its bytes
void PrintTo(const CliCase& c, std::ostream* os) { *os << c.name; }

class CliBadInput : public ::testing::TestWithParam<CliCase> {};

TEST_P(CliBadInput, ExitCode2ClearMessageNoOutput) {
  const CliCase& c = GetParam();
  const fs::path dir = TempDir("cli_bad");
  const Invocation inv = c.setup(dir);
  const std::set<std::string> before = Tree(dir);
  const CliResult r = RunCli(inv.args, dir, 0, {}, std::chrono::milliseconds(0), inv.how);
  std::cout << "[" << c.name << "] " << r.err;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& want : inv.expect) {
    EXPECT_NE(r.err.find(want), std::string::npos) << "expected \"" << want << "\" in: " << r.err;
  }
  EXPECT_TRUE(r.out.empty()) << r.out;
  // nothing left behind: no output folder, no temporary file, nothing in the working folder
  EXPECT_EQ(Tree(dir), before);
  EXPECT_FALSE(fs::exists(dir / "out"));
  chmod((dir / "scenario.toml").c_str(), 0644);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, CliBadInput, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<CliCase>& i) {
                           return std::string(i.param.name);
                         });

// ISSUE8 section 2, bad input the controller or the time grid cannot use: a table of its own
// (the same checks as the table above: exit 2, the file and key named, nothing left behind)
std::string ShortScenarioWith(const fs::path& d, const std::string& from, const std::string& to) {
  return WriteScenario(d, Replace(ShortScenario(), from, to));
}

Invocation ParamsCase(const fs::path& d, const std::string& from, const std::string& to,
                      const std::string& key, const std::string& detail) {
  const std::string s = ScenarioWithParams(d, ParamsWith(from, to));
  return Invocation{RunArgs(s, d),
                    {(d / "params.toml").string() + ": " + key, detail,
                     "runs the hierarchical controller", "accepted: "}};
}

const std::vector<CliCase>& FailureCases() {
  static const std::vector<CliCase> cases = {
      {"closed_loop_rho_S_zero",
       [](const fs::path& d) {
         return ParamsCase(d, "rho_S = 0.00846", "rho_S = 0.0", "sail.rho_S",
                           "no dynamic pressure");
       }},
      {"closed_loop_C_SC_zero",
       [](const fs::path& d) {
         return ParamsCase(d, "C_SC = 6.283185307179586", "C_SC = 0.0", "sail.C_SC",
                           "no side force");
       }},
      {"closed_loop_S_R_zero",
       [](const fs::path& d) {
         return ParamsCase(d, "S_R = 2.0", "S_R = 0.0", "rudder.S_R", "no yaw moment");
       }},
      {"closed_loop_x_OR_zero",
       [](const fs::path& d) {
         return ParamsCase(d, "x_OR = -3.43", "x_OR = 0.0", "rudder.x_OR", "no yaw moment");
       }},
      {"closed_loop_V20_equals_V35",
       [](const fs::path& d) {
         return ParamsCase(d, "V20 = 5.0", "V20 = 30.0", "wind.V20",
                           "|V35 - V20| = |30 - 30| = 0 m/s");
       }},
      {"closed_loop_sail_centre_at_rudder",
       [](const fs::path& d) {
         return ParamsCase(d, "x_OA = -0.686", "x_OA = -3.43", "rudder.x_OR", "net lateral force");
       }},
      {"t_s_below_dt",
       [](const fs::path& d) {
         const std::string s = ShortScenarioWith(d, "t_s = 10000.0", "t_s = 0.05");
         return Invocation{RunArgs(s, d),
                           {s, "trajectory.t_s", "100 control periods", "accepted: t_s >= 100 dt"}};
       }},
      {"no_initial_airspeed_at_the_sail",
       [](const fs::path& d) {
         const std::string s = ShortScenarioWith(d, "xd = 30.0 ", "xd = 5.0 ");
         return Invocation{RunArgs(s, d), {s, "initial.xd", "V_S = 0 m/s"}};
       }},
      {"duration_not_whole_steps",
       [](const fs::path& d) {
         const std::string s = ShortScenarioWith(d, "duration = 10.0", "duration = 10.05");
         return Invocation{RunArgs(s, d),
                           {s, "simulation.duration", "not a whole number of time steps",
                            "nearest: 10 or 10.1 s"}};
       }},
      {"sample_interval_not_whole_steps",
       [](const fs::path& d) {
         const std::string s =
             ShortScenarioWith(d, "sample_interval = 1.0", "sample_interval = 0.25");
         return Invocation{RunArgs(s, d), {s, "output.sample_interval", "nearest: 0.2 or 0.3 s"}};
       }},
      {"sample_interval_below_dt",
       [](const fs::path& d) {
         const std::string s =
             ShortScenarioWith(d, "sample_interval = 1.0", "sample_interval = 0.01");
         return Invocation{RunArgs(s, d), {s, "output.sample_interval", "nearest: 0.1 s"}};
       }},
      {"dt_below_a_microsecond",
       [](const fs::path& d) {
         const std::string s = ShortScenarioWith(d, "dt = 0.1", "dt = 1e-9");
         return Invocation{RunArgs(s, d), {s, "simulation.dt", "1e-06 <= dt <= 0.5 s"}};
       }},
      {"dt_at_or_beyond_the_yaw_loops_stability_limit",
       [](const fs::path& d) {
         // k_d3 = 8 puts the held yaw loop's limit near 2/k_d3 = 0.25 s (control/step_stability.h;
         // 0.249 s with the sail's yaw stiffness)
         const std::string s =
             WriteScenario(d, Replace(Replace(ShortScenario(), "dt = 0.1 ", "dt = 0.5 "),
                                      "k_d3 = 4.0", "k_d3 = 8.0"));
         return Invocation{RunArgs(s, d),
                           {s, "simulation.dt (line", "stability limit 0.248963 s of the yaw loop",
                            "accepted: simulation.dt < 0.248963 s"}};
       }},
      {"dt_beyond_a_near_massless_sails_yaw_loop",
       [](const fs::path& d) {
         // J_z = 1e-9 kg m^2: the sail's yaw stiffness 1.8e11 1/s^2 puts the held yaw loop's
         // limit at 8e-6 s
         Write(d / "params.toml", ParamsWith("J_z = 226.9", "J_z = 1e-9"));
         const std::string s =
             WriteScenario(d, Replace(ShortScenario(), kParamsPath, (d / "params.toml").string()));
         return Invocation{RunArgs(s, d), {s, "simulation.dt (line", "yaw stiffness 1.829e+11"}};
       }},
      {"converge_tolerance_not_positive",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--tolerance-tracking", "0"},
                           {"--tolerance-tracking", "must be a finite number > 0"}};
       }},
      {"converge_tolerance_not_a_number",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--tolerance-rudder", "nan"}, {"--tolerance-rudder"}};
       }},
      {"converge_reference_not_dividing_the_interval",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--reference-dt", "0.03"},
                           {"--reference-dt", "does not divide", "e.g. 0.0125 s"}};
       }},
      {"converge_steps_not_dividing_the_interval",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--steps", "0.25,0.3"},
                           {"--steps", "the step 0.3 s", "does not divide"}};
       }},
      {"converge_steps_at_or_below_the_reference",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--steps", "0.0125"},
                           {"--steps", "is not above the reference step 0.0125 s"}};
       }},
      {"converge_steps_twice",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--steps", "0.25,0.25"}, {"--steps", "given twice"}};
       }},
      {"converge_steps_not_a_number",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--steps", "0.25,abc"}, {"--steps"}};
       }},
      {"converge_reference_zero",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--reference-dt", "0"},
                           {"--reference-dt", "must be a step > 0"}};
       }},
      {"converge_reference_at_the_stability_limit",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--reference-dt", "0.5"},
                           {"--reference-dt", "stability limit 0.491944 s"}};
       }},
      {"converge_unknown_engine",
       [](const fs::path& d) {
         const std::string s = WriteScenario(d, ShortScenario());
         return Invocation{{"converge", s, "--engine", "bullet"}, {"--engine", "unknown engine"}};
       }},
      {"step_count_beyond_1e9",
       [](const fs::path& d) {
         std::string text = Replace(PaperScenarioText(), "duration = 10000.0", "duration = 1e7");
         const std::string s = WriteScenario(d, Replace(text, "dt = 0.1", "dt = 0.001"));
         return Invocation{RunArgs(s, d), {s, "simulation.duration", "more than 1e9 steps"}};
       }},
  };
  return cases;
}

INSTANTIATE_TEST_SUITE_P(ControllerAndTimeGrid, CliBadInput, ::testing::ValuesIn(FailureCases()),
                         [](const ::testing::TestParamInfo<CliCase>& i) {
                           return std::string(i.param.name);
                         });

// Found by probing the program as a hostile user would (ISSUE8 sections 2 and 3): values that
// were taken for absent, ignored, or named the wrong cause; files that made MuJoCo block
const std::vector<CliCase>& HostileCases() {
  static const std::vector<CliCase> cases = {
      // an option given with an empty value is not the option left out
      {"empty_engine",
       [](const fs::path& d) {
         auto args = RunArgs(WriteScenario(d, ShortScenario()), d);
         args.insert(args.end(), {"--engine", ""});
         return Invocation{args, {"command line: --engine: is empty"}};
       }},
      {"empty_out",
       [](const fs::path& d) {
         // formerly out/<scenario name> in the working folder
         return Invocation{{"run", WriteScenario(d, ShortScenario()), "--no-progress", "--out", ""},
                           {"command line: --out: is empty"}};
       }},
      {"empty_scenario_argument",
       [](const fs::path&) {
         return Invocation{{"run", "", "--no-progress"}, {"command line: scenario: is empty"}};
       }},
      {"export_empty_out",
       [](const fs::path&) {
         // formerly the MJCF on standard output
         return Invocation{{"export-mjcf", "--out", ""}, {"command line: --out: is empty"}};
       }},
      {"validate_empty_params",
       [](const fs::path&) {
         return Invocation{{"validate", "--params", ""}, {"command line: --params: is empty"}};
       }},
      // a NUL in a path ends the name the system sees: this named models/params.toml
      {"params_path_with_nul",
       [](const fs::path& d) {
         const std::string s = WriteScenario(
             d, Replace(ShortScenario(), kParamsPath + "\"", kParamsPath + "\\u0000x\""));
         return Invocation{RunArgs(s, d), {s, "scenario.params (line ", "NUL character"}};
       }},
      {"params_path_is_a_folder",
       [](const fs::path& d) {
         fs::create_directory(d / "folder");
         const std::string s =
             WriteScenario(d, Replace(ShortScenario(), kParamsPath, (d / "folder").string()));
         return Invocation{RunArgs(s, d), {s, "scenario.params (line ", "is a folder"}};
       }},
      // a key of the controller that does not run is still checked
      {"open_loop_gain_nan",
       [](const fs::path& d) {
         std::string text =
             Replace(ShortScenario(), "kind = \"hierarchical\"", "kind = \"open_loop\"");
         const std::string s = WriteScenario(d, Replace(text, "k_d1 = 0.02", "k_d1 = nan"));
         return Invocation{RunArgs(s, d), {s, "controller.k_d1 (line ", "is NaN"}};
       }},
      // the user's MJCF: checked with the analytic engine too, infinities never match, the
      // rudder's transmission compared
      {"mjcf_mismatch_with_the_analytic_engine",
       [](const fs::path& d) {
         Write(d / "heavier.xml",
               Replace(ExportMjcf(d, "exported.xml"), "mass=\"4430\"", "mass=\"4431\""));
         auto args = RunArgs(ScenarioWithMjcf(d, "heavier.xml"), d);
         args.insert(args.end(), {"--engine", "analytic"});
         return Invocation{args,
                           {(d / "heavier.xml").string(), "body balloon mass", "4431", "4430"}};
       }},
      {"mjcf_infinite_mass",
       [](const fs::path& d) {
         Write(d / "inf.xml",
               Replace(ExportMjcf(d, "exported.xml"), "mass=\"22.5\"", "mass=\"inf\""));
         return Invocation{RunArgs(ScenarioWithMjcf(d, "inf.xml"), d),
                           {(d / "inf.xml").string(), "body tether mass: the model has inf"}};
       }},
      {"mjcf_rudder_gear",
       [](const fs::path& d) {
         Write(d / "gear.xml",
               Replace(ExportMjcf(d, "exported.xml"), "gainprm=\"0\"", "gainprm=\"0\" gear=\"3\""));
         return Invocation{RunArgs(ScenarioWithMjcf(d, "gear.xml"), d),
                           {(d / "gear.xml").string(), "actuator rudder gear", "3 0 0 0 0 0"}};
       }},
      // a FIFO named by the MJCF blocked MuJoCo's compiler forever
      {"mjcf_texture_is_a_fifo",
       [](const fs::path& d) {
         Write(d / "tex.xml",
               Replace(ExportMjcf(d, "exported.xml"), "<asset>",
                       "<asset><texture name=\"t\" type=\"2d\" file=\"pipe.png\"/>"));
         mkfifo((d / "pipe.png").c_str(), 0644);
         return Invocation{
             RunArgs(ScenarioWithMjcf(d, "tex.xml"), d),
             {(d / "tex.xml").string(), "<texture file=\"pipe.png\">", "a FIFO (named pipe)"}};
       }},
      // a tiny mass is the parameter file's error, not "generated MJCF: MuJoCo could not load"
      {"tiny_sail_yaw_inertia",
       [](const fs::path& d) {
         const std::string s = ScenarioWithParams(d, ParamsWith("J_z = 226.9", "J_z = 1e-300"));
         return Invocation{RunArgs(s, d),
                           {(d / "params.toml").string() + ": sail.J_z", "1e-09 <= J_z"}};
       }},
      {"export_tiny_balloon_mass",
       [](const fs::path& d) {
         Write(d / "params.toml", ParamsWith("m_B = 4430.0", "m_B = 1e-300"));
         const std::string p = (d / "params.toml").string();
         return Invocation{{"export-mjcf", "--params", p}, {p + ": balloon.m_B", "1e-06 <= m_B"}};
       }},
  };
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Hostile, CliBadInput, ::testing::ValuesIn(HostileCases()),
                         [](const ::testing::TestParamInfo<CliCase>& i) {
                           return std::string(i.param.name);
                         });

// ISSUE8 section 2, runs that fail or measure nothing: what they say and write
nlohmann::json SummaryOf(const fs::path& out) {
  return nlohmann::json::parse(ReadText((out / "summary.json").string()));
}

std::vector<std::string> CsvLines(const fs::path& out) {
  std::istringstream csv(ReadText((out / "timeseries.csv").string()));
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  return lines;
}

TEST(CliFailureTest, DivergenceNamesMuJoCosWarningAndTheLastFiniteState) {
  // a sail yaw inertia of 1e-9 kg m^2 at a yaw of 0.5 rad: MuJoCo resets mjData at the first step
  // (scenario_run_test.cc). In open loop: closed, the scenario is refused (its yaw loop's step
  // limit is 1e-5 s, control/step_stability.h); open, the sail's 2e-5 s weathervane is only
  // warned about, the run reporting the divergence it causes
  const fs::path dir = TempDir("cli_badqacc");
  Write(dir / "params.toml", ParamsWith("J_z = 226.9", "J_z = 1e-9"));
  const std::string s = WriteScenario(
      dir, Replace(Replace(Replace(ShortScenario(), kParamsPath, (dir / "params.toml").string()),
                           "psi = 0.0 ", "psi = 0.5 "),
                   "kind = \"hierarchical\"", "kind = \"open_loop\""));
  const CliResult r = RunCli(RunArgs(s, dir), dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("warning: simulation.dt = 0.1 s is at or beyond the stability limit"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("error: diverged at t = 0.1 s: MuJoCo warning mjWARN_"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(joint "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("MuJoCo warning 6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("last finite state at t = 0 s: q = [0, 1000, -35000, 0, 0, 0.5]"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = SummaryOf(dir / "out");
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_EQ(j["last_finite_state"]["q"][5].get<double>(), 0.5);
  EXPECT_EQ(j["last_finite_state"]["q"][1].get<double>(), 1000.0);
  EXPECT_TRUE(j["max_abs_tracking_error_m"].is_null());
  const std::vector<std::string> lines = CsvLines(dir / "out");
  ASSERT_EQ(lines.size(), 2u);  // the header and the initial state
  EXPECT_EQ(lines[1].substr(0, 16), "0,0,1000,-35000,");
  fs::remove_all(dir);
}

TEST(CliFailureTest, ValidateWhoseSimulationDivergesExitsWith3) {
  // J_z = 1e-9 kg m^2: the open-loop comparison's sail yaw moment spins the near-massless sail and
  // blows up its free level hinges within two steps (mjWARN_BADQVEL; with the constrained tree
  // before the free gimbal, MuJoCo's mass matrix was near singular, mjWARN_INERTIA); validate
  // printed the figures of MuJoCo's reset state with exit 0 before
  const fs::path dir = TempDir("cli_validate_diverged");
  Write(dir / "params.toml", ParamsWith("J_z = 226.9", "J_z = 1e-9"));
  const CliResult r = RunCli(
      {"validate", "--params", (dir / "params.toml").string(), "--out", (dir / "v.json").string()},
      dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("diverged at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("MuJoCo warning mjWARN_BADQVEL"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(Tree(dir), (std::set<std::string>{"params.toml"}));  // no v.json, no MUJOCO_LOG.TXT
  fs::remove_all(dir);
}

TEST(CliFailureTest, ControllerFailureExitsWith3AndItsCause) {
  // rho_S = 1e-300 kg/m^3 passes the parameter checks (not 0) but leaves the rudder an authority
  // b2 ~ 1e-296 N m/rad: eq. (17) overflows at the first update. Never a rudder of 0 and "completed".
  const fs::path dir = TempDir("cli_ctrl_fail");
  const std::string s = ScenarioWithParams(dir, ParamsWith("rho_S = 0.00846", "rho_S = 1e-300"));
  const CliResult r = RunCli(RunArgs(s, dir), dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("error: controller failed at t = 0 s: level 4 (yaw control, eq. (17))"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = SummaryOf(dir / "out");
  EXPECT_EQ(j["status"], "controller_failed");
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_EQ(j["controller_failure"]["level"], 4);
  EXPECT_EQ(j["controller_failure"]["quantity"], "delta");
  const std::vector<std::string> lines = CsvLines(dir / "out");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1].find(",nan,"), std::string::npos) << lines[1];  // no command, not 0
  fs::remove_all(dir);
}

TEST(CliFailureTest, RunWithoutStepsWritesTheInitialStateAndNullMetrics) {
  const fs::path dir = TempDir("cli_nosteps");
  const std::string s =
      WriteScenario(dir, Replace(ShortScenario(), "duration = 10.0", "duration = 0.0"));
  const CliResult r = RunCli(RunArgs(s, dir), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = SummaryOf(dir / "out");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 0);
  for (const char* key : {"max_abs_tracking_error_m", "rudder_peak_deg", "beta_peak_rad",
                          "betaS_plus_delta_within_10deg", "altitude_excursion_m"}) {
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  }
  const std::vector<std::string> lines = CsvLines(dir / "out");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1].substr(0, 16), "0,0,1000,-35000,");
  fs::remove_all(dir);
}

TEST(CliFailureTest, OpenLoopRunsWithoutSailForceOrWindShear) {
  // the controller's preconditions are not physics: a constant rudder with no sail force (rho_S =
  // 0) and no wind shear (V20 = V35) is a valid run
  const fs::path dir = TempDir("cli_open_loop");
  std::string params = ParamsWith("rho_S = 0.00846", "rho_S = 0.0");
  params = Replace(params, "V20 = 5.0", "V20 = 30.0");
  Write(dir / "params.toml", params);
  std::string text = ReadText(std::string(STRATOSAT_SOURCE_DIR) + "/scenarios/open_loop_demo.toml");
  text = Replace(text, "params = \"../models/params.toml\"",
                 "params = \"" + (dir / "params.toml").string() + "\"");
  text = Replace(text, "duration = 2000.0", "duration = 10.0");
  const CliResult r = RunCli(RunArgs(WriteScenario(dir, text), dir), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(SummaryOf(dir / "out")["status"], "completed");
  fs::remove_all(dir);
}

TEST(CliTest, TableCoversTheIssue) {
  // the issue asks for >= 12 command-line cases (and >= 30 across all the bad-input tables)
  EXPECT_GE(Cases().size(), 12u);
}

// the controls of the table: the same set-ups, unbroken, succeed
TEST(CliTest, ShortRunAndExportedMjcfSucceed) {
  const fs::path dir = TempDir("cli_ok");
  const std::string s = WriteScenario(dir, ShortScenario());
  CliResult r = RunCli(RunArgs(s, dir), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
  // the exported MJCF, run as the scenario's mjcf, gives the same CSV as the generated one
  ExportMjcf(dir, "exported.xml");
  r = RunCli({"run", ScenarioWithMjcf(dir, "exported.xml"), "--no-progress", "--out",
              (dir / "out_mjcf").string()},
             dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadText((dir / "out" / "timeseries.csv").string()),
            ReadText((dir / "out_mjcf" / "timeseries.csv").string()));
  fs::remove_all(dir);
}

TEST(CliTest, DivergedRunExitsWith3) {
  // twice the buoyancy: the balloon leaves the 60 km bound after ~88 s (commands_test.cc)
  const fs::path dir = TempDir("cli_diverge");
  std::string params = ParamsWith("B = \"balance\"", "B = 88000.0");
  Write(dir / "params.toml", params);
  const std::string s =
      WriteScenario(dir, Replace(PaperScenarioText(), kParamsPath, (dir / "params.toml").string()));
  const CliResult r = RunCli(RunArgs(s, dir), dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("diverged at t ="), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadText((dir / "out" / "summary.json").string()));
  EXPECT_EQ(j["status"], "diverged");
  fs::remove_all(dir);
}

// ---- runs that leave the world they were given: status outside_environment, exit code 3 -------

// the summary as `run` prints it on stdout: summary.json itself
nlohmann::json Shown(nlohmann::json j) { return j; }

// field i (0-based) of a CSV line
std::string Field(const std::string& line, int i) {
  std::istringstream in(line);
  std::string cell;
  for (int k = 0; k <= i; ++k) std::getline(in, cell, ',');
  return cell;
}

// what a run outside its environment must say and write: exit 3 (not the internal error's 1),
// the cause and the last finite state on stderr, summary.json with the status, the failure's time
// and the last finite state, and the CSV ending at that state's row
void ExpectOutsideEnvironment(const CliResult& r, const fs::path& out,
                              const std::vector<std::string>& cause) {
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: outside the environment at t = "), std::string::npos) << r.err;
  for (const std::string& c : cause) {
    EXPECT_NE(r.err.find(c), std::string::npos) << "\"" << c << "\" not in: " << r.err;
  }
  EXPECT_NE(r.err.find("; last finite state at t = "), std::string::npos) << r.err;
  const nlohmann::json j = SummaryOf(out);
  EXPECT_EQ(j["status"], "outside_environment");
  EXPECT_FALSE(j["completed"].get<bool>());
  ASSERT_TRUE(j["failure_time_s"].is_number()) << j.dump();
  ASSERT_TRUE(j["last_finite_time_s"].is_number()) << j.dump();
  const double t_fail = j["failure_time_s"], t_last = j["last_finite_time_s"];
  // the refused lookup is one of the failing step's RK4 stages: within one step (dt = 0.1 s)
  // after the last finite state
  EXPECT_GE(t_fail, t_last);
  EXPECT_LE(t_fail, t_last + 0.1 + 1e-9);
  EXPECT_GT(t_last, 0.0);
  for (const std::string& c : cause) {
    EXPECT_NE(j["error"].get<std::string>().find(c), std::string::npos) << j["error"];
  }
  const std::vector<std::string> lines = CsvLines(out);
  ASSERT_GE(lines.size(), 3u);
  // the last row is the last finite state (t = k dt: the row's text reads back as t_last)
  EXPECT_EQ(std::stod(lines.back().substr(0, lines.back().find(','))), t_last);
  EXPECT_EQ(j["last_finite_state"]["q"][2].get<double>(),
            std::stod(Field(lines.back(), 3)));  // z of the row
}

TEST(CliFailureTest, SailBelowTheStandardAtmosphereExitsWith3OnBothEngines) {
  // the balloon starts at 15.2 km with a buoyancy of 10 kN, a quarter of its weight: it sinks
  // and the sail, 15 km below it, leaves the U.S. Standard Atmosphere 1976 at -5 km after 45 s
  const fs::path dir = TempDir("cli_outside_ussa76");
  std::string text = Replace(ShortScenario(), "duration = 10.0", "duration = 600.0");
  text = Replace(text, "z = -35000.0 ", "z = -15200.0 ");
  text = Replace(text, "kind = \"hierarchical\"", "kind = \"open_loop\"");
  text += "\n[environment]\natmosphere = \"ussa76\"\n[params.balloon]\nB = 10000.0\n";
  for (const std::string engine : {"mujoco", "analytic"}) {
    SCOPED_TRACE(engine);
    const std::string s =
        WriteScenario(dir, Replace(text, "engine = \"mujoco\"", "engine = \"" + engine + "\""));
    const fs::path out = dir / ("out_" + engine);
    const CliResult r = RunCli({"run", s, "--no-progress", "--out", out.string()}, dir);
    ExpectOutsideEnvironment(r, out,
                             {"StandardDensity: geometric altitude -500",
                              " m is outside the U.S. Standard Atmosphere 1976 (accepted: -5000 m "
                              "<= Z <= 86000 m)",
                              "sail at altitude -500"});
    EXPECT_EQ(SummaryOf(out)["engine"], engine);
  }
  fs::remove_all(dir);
}

TEST(CliFailureTest, LeavingAGriddedFilesAreaExitsWith3OnBothEngines) {
  // a file of 1/8 deg of latitude by 1/32 deg of longitude (2.7 km east-west at 40 N; binary
  // fractions, which the file's floats hold exactly) around the origin, the paper's winds (30 m/s
  // above 27.5 km, 5 m/s below, toward the east): the balloon, drifting east at 30 m/s, leaves it
  // after about 44 s
  const fs::path dir = TempDir("cli_outside_gridded");
  const std::string nc = (dir / "tiny_era5.nc").string();
  testing_support::Era5Spec spec;
  spec.lats = {40.0625, 39.9375};
  spec.lons = {115.984375, 116.015625};
  // geopotential heights of the levels 100 .. 5 hPa [m'] (multiples of 8, stored exactly)
  const std::vector<double> heights = {16000, 18400, 20600, 23800, 26400, 31000, 35800};
  spec.value = [heights](const std::string& var, std::size_t, std::size_t level, std::size_t,
                         std::size_t) {
    const double H = heights[level];
    if (var == "z") return 9.80665 * H;
    if (var == "v") return 0.0;
    return H > 27500.0 ? 30.0 : 5.0;
  };
  ASSERT_LT(testing_support::WriteEra5(nc, spec), 1e-9);  // stored exactly
  std::string text = Replace(ShortScenario(), "duration = 10.0", "duration = 60.0");
  text +=
      "\n[wind]\nkind = \"gridded\"\nfile = \"tiny_era5.nc\"\n[origin]\nlatitude = 40.0\n"
      "longitude = 116.0\nstart_time = \"2024-01-15T00:00:00Z\"\n";
  for (const std::string engine : {"mujoco", "analytic"}) {
    SCOPED_TRACE(engine);
    const std::string s =
        WriteScenario(dir, Replace(text, "engine = \"mujoco\"", "engine = \"" + engine + "\""));
    const fs::path out = dir / ("out_" + engine);
    const CliResult r = RunCli({"run", s, "--no-progress", "--out", out.string()}, dir);
    ExpectOutsideEnvironment(r, out,
                             {nc + ": no wind at t = ",
                              "the longitude is outside the file: the file's longitudes are "
                              "115.984375 .. 116.015625"});
    // it left through the east edge, 1/64 deg of longitude from the origin: 1334.3 m at 40 N on
    // WGS84 (N cos(40 deg) pi / 180 / 64), 44.5 s at 30 m/s; 1 s for the step and the drift's
    // small departures from 30 m/s
    const double t = SummaryOf(out)["failure_time_s"];
    EXPECT_NEAR(t, 44.5, 1.0);
  }
  fs::remove_all(dir);
}

// a run 100 times longer than the paper's (1e7 steps) interrupted ~0.5 s after it began writing
void CheckInterrupted(int sig) {
  const fs::path dir = TempDir("cli_signal");
  const std::string s = WriteScenario(
      dir, Replace(PaperScenarioText(), "duration = 10000.0", "duration = 1000000.0"));
  const fs::path out = dir / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult r = RunCli(RunArgs(s, dir), dir, sig,
                             [&] { return fs::is_directory(out) && !fs::is_empty(out); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << strsignal(sig) << ": " << r.err << "ended after " << wall << " s\n";
  EXPECT_EQ(r.term_signal, 0) << "killed by the signal instead of ending cleanly";
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;

  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(out)) files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"summary.json", "timeseries.csv"}));
  const nlohmann::json j = nlohmann::json::parse(ReadText((out / "summary.json").string()));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_FALSE(j["completed"].get<bool>());
  // the rows so far: the header, at least the first row, every row complete (33 fields)
  std::istringstream csv(ReadText((out / "timeseries.csv").string()));
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[0].substr(0, 4), "t_s,");
  for (size_t i = 1; i < lines.size(); ++i) {
    ASSERT_EQ(std::count(lines[i].begin(), lines[i].end(), ','), 32) << "row " << i;
  }
  // one row per second of simulated time, in order, ending well before the scenario's end
  // (t = k dt with k a multiple of 10: one rounding of k * 0.1, relative 1e-15, from the integer)
  const double t_last = std::stod(lines.back().substr(0, lines.back().find(',')));
  EXPECT_NEAR(t_last, static_cast<double>(lines.size() - 2), 1e-12 * (1 + t_last));
  EXPECT_LT(lines.size(), 1000000u);
  fs::remove_all(dir);
}

TEST(CliTest, SigintEndsRunCleanly) { CheckInterrupted(SIGINT); }

TEST(CliTest, SigtermEndsRunCleanly) { CheckInterrupted(SIGTERM); }

TEST(CliTest, SighupEndsRunCleanly) { CheckInterrupted(SIGHUP); }

nlohmann::json ReadJson(const fs::path& file) {
  return nlohmann::json::parse(ReadText(file.string()));
}

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

bool HaveProgram(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// the first 64 characters `sha256sum file` prints (coreutils: an implementation independent of ours)
std::string Sha256sum(const fs::path& file) {
  FILE* p = popen(("sha256sum '" + file.string() + "'").c_str(), "r");
  char buf[128] = {};
  const bool got = p && std::fgets(buf, sizeof buf, p) != nullptr;
  if (p) pclose(p);
  return got ? std::string(buf).substr(0, 64) : "";
}

TEST(CliTest, SummaryDescribesItsCsv) {
  if (!HaveProgram("sha256sum")) GTEST_SKIP() << "sha256sum not installed";
  const fs::path dir = TempDir("cli_pair");
  const std::string s = WriteScenario(dir, ShortScenario());
  const CliResult r = RunCli(RunArgs(s, dir), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path csv = dir / "out" / "timeseries.csv";
  const nlohmann::json j = ReadJson(dir / "out" / "summary.json");
  EXPECT_EQ(j["timeseries_sha256"], Sha256sum(csv));
  EXPECT_EQ(j["timeseries_bytes"].get<uintmax_t>(), fs::file_size(csv));
  const std::string text = ReadText(csv.string());
  EXPECT_EQ(j["timeseries_rows"].get<long>(), std::count(text.begin(), text.end(), '\n') - 1);
  EXPECT_EQ(j["timeseries_file"], "timeseries.csv");
  EXPECT_EQ(j["scenario"], s);
  EXPECT_EQ(j["scenario_name"], "paper_orbit_change");
  EXPECT_EQ(j["engine"], "mujoco");
  // stdout holds the same summary, but for the start profile's ~400 numbers (cli/commands.cc)
  EXPECT_EQ(nlohmann::json::parse(r.out), Shown(j));
  fs::remove_all(dir);
}

TEST(CliTest, RerunIsRefusedUnlessOverwriteAndAFailedRerunKeepsCompleteResults) {
  const fs::path dir = TempDir("cli_rerun");
  const std::string s = WriteScenario(dir, ShortScenario());
  ASSERT_EQ(RunCli(RunArgs(s, dir), dir).exit_code, 0);
  const fs::path out = dir / "out";
  const std::string csv = ReadText((out / "timeseries.csv").string()),
                    js = ReadText((out / "summary.json").string());
  // a rerun without --overwrite: refused, nothing changed
  CliResult r = RunCli(RunArgs(s, dir), dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds the results of an earlier run"), std::string::npos) << r.err;
  EXPECT_EQ(ReadText((out / "timeseries.csv").string()), csv);
  EXPECT_EQ(ReadText((out / "summary.json").string()), js);
  // a diverging rerun with --overwrite (twice the buoyancy, commands_test.cc): exit 3, the
  // complete results kept, its own beside them, and stderr says so
  Write(dir / "params.toml", ParamsWith("B = \"balance\"", "B = 88000.0"));
  const std::string diverging = WriteScenario(
      dir, Replace(PaperScenarioText(), kParamsPath, (dir / "params.toml").string()), "d.toml");
  auto args = RunArgs(diverging, dir);
  args.push_back("--overwrite");
  r = RunCli(args, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(ReadText((out / "timeseries.csv").string()), csv);
  EXPECT_EQ(ReadText((out / "summary.json").string()), js);
  EXPECT_EQ(ReadJson(out / "summary.partial.json")["status"], "diverged");
  EXPECT_NE(r.err.find("holds the complete results of an earlier run: kept"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find((out / "timeseries.partial.csv").string()), std::string::npos) << r.err;
  // a completed rerun with --overwrite replaces the results and removes the partial ones
  args = RunArgs(s, dir);
  args.push_back("--overwrite");
  r = RunCli(args, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Entries(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  fs::remove_all(dir);
}

TEST(CliTest, FileSizeLimitStopsTheRunWithExitCode5) {
  // ulimit -f 100 kB: the paper's 10000 s (~5 MB of CSV) stops at the write that crosses it
  const fs::path dir = TempDir("cli_fsize");
  const std::string s = WriteScenario(dir, PaperScenarioText());
  CliEnv how;
  how.file_size_limit = 100000;
  const CliResult r = RunCli(RunArgs(s, dir), dir, 0, {}, std::chrono::milliseconds(0), how);
  EXPECT_EQ(r.term_signal, 0) << "killed by SIGXFSZ instead of reporting the error";
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("timeseries.csv: could not be written: File too large"), std::string::npos)
      << r.err;
  const fs::path out = dir / "out";
  EXPECT_EQ(Entries(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  const nlohmann::json j = ReadJson(out / "summary.json");
  EXPECT_EQ(j["status"], "write_error");
  EXPECT_EQ(j["timeseries_bytes"].get<uintmax_t>(), fs::file_size(out / "timeseries.csv"));
  EXPECT_LT(j["steps"].get<long>(), 5000);  // noticed at ~190 rows, not at the end (100000 steps)
  fs::remove_all(dir);
}

TEST(CliTest, DevicesAreWrittenThroughAndAFullOneIsExitCode5) {
  struct stat before, after;
  ASSERT_EQ(stat("/dev/null", &before), 0);
  const fs::path dir = TempDir("cli_devices");
  CliResult r = RunCli({"export-mjcf", "--out", "/dev/null"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(stat("/dev/null", &after), 0);
  EXPECT_TRUE(S_ISCHR(after.st_mode));
  EXPECT_EQ(before.st_rdev, after.st_rdev);
  r = RunCli({"export-mjcf", "--out", "/dev/full"}, dir);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("/dev/full: could not be written: No space left on device"),
            std::string::npos)
      << r.err;
  // standard output on a full device: the MJCF is the output
  CliEnv how;
  how.stdout_path = "/dev/full";
  r = RunCli({"export-mjcf"}, dir, 0, {}, std::chrono::milliseconds(0), how);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("standard output: could not be written"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(CliTest, SecondRunIntoAFolderInUseIsRefusedNamingTheFirst) {
  const fs::path dir = TempDir("cli_lock");
  const fs::path out = dir / "out";
  // the first: 1e6 s (minutes of work), interrupted once the second has been refused
  const std::string long_run = WriteScenario(
      dir, Replace(PaperScenarioText(), "duration = 10000.0", "duration = 1000000.0"), "l.toml");
  const CliProcess first = StartCli(RunArgs(long_run, dir), dir);
  WaitUntil(first, [&] { return fs::exists(out / ".stratosat.lock"); });
  auto args = RunArgs(WriteScenario(dir, ShortScenario()), dir);
  args.push_back("--overwrite");
  const CliResult second = RunCli(args, dir);
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find(out.string() + ": another stratosat run (process " +
                            std::to_string(first.pid) + ") is writing into this folder"),
            std::string::npos)
      << second.err;
  SignalCli(first, SIGINT);
  const CliResult r = WaitCli(first);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  // one run's pair: the first's
  const nlohmann::json j = ReadJson(out / "summary.json");
  EXPECT_EQ(j["scenario"], long_run);
  EXPECT_EQ(j["timeseries_bytes"].get<uintmax_t>(), fs::file_size(out / "timeseries.csv"));
  EXPECT_EQ(Entries(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  fs::remove_all(dir);
}

TEST(CliTest, ScenarioNameCannotLeadOutOfTheOutFolder) {
  const fs::path dir = TempDir("cli_escape");
  fs::create_directory(dir / "work");
  const std::string s = WriteScenario(
      dir, Replace(ShortScenario(), "name = \"paper_orbit_change\"", "name = \"../../escape\""));
  const CliResult r = RunCli({"run", s, "--no-progress"}, dir / "work");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "escape"));
  EXPECT_TRUE(fs::is_empty(dir / "work"));
  fs::remove_all(dir);
}

// a render of the 10 s scenario at 1e-3 simulated s per video s (300000 frames, minutes of work)
// stopped by sig, sent to the whole process group (as Ctrl-C does, ffmpeg included) or to the
// program alone
void CheckRenderInterrupted(int sig, bool group) {
  if (!HaveProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  SCOPED_TRACE(std::string(strsignal(sig)) + (group ? " to the process group" : " to the program"));
  const fs::path dir = TempDir("cli_render_signal");
  const std::string s = WriteScenario(dir, ShortScenario());
  CliEnv how;
  how.own_process_group = group;
  // a temporary video in the folder: ffmpeg runs and frames flow
  const auto encoding = [&] {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().rfind(".v.mp4.stratosat-tmp-", 0) == 0) return true;
    }
    return false;
  };
  const CliResult r = RunCli({"render", s, "--out", (dir / "v.mp4").string(), "--size", "160x120",
                              "--speed", "0.001", "--allow-large-output", "--no-progress"},
                             dir, sig, encoding, std::chrono::milliseconds(500), how);
  EXPECT_EQ(r.term_signal, 0);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find(std::string("interrupted by ") + (sig == SIGINT    ? "SIGINT"
                                                         : sig == SIGTERM ? "SIGTERM"
                                                                          : "SIGHUP")),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("no video written"), std::string::npos) << r.err;
  EXPECT_EQ(Entries(dir), std::set<std::string>{"scenario.toml"});  // no video, no temporary
  fs::remove_all(dir);
}

TEST(CliTest, RenderInterruptedThroughTheProcessGroup) { CheckRenderInterrupted(SIGINT, true); }

TEST(CliTest, RenderTerminatedThroughTheProcessGroup) { CheckRenderInterrupted(SIGTERM, true); }

TEST(CliTest, RenderHungUp) { CheckRenderInterrupted(SIGHUP, false); }

// a SIGINT sent at once, while the program is still being loaded (blocked until main, as it would
// otherwise have to be sent in the few milliseconds before main): every subcommand ends with
// exit code 4 and the interrupted message, not killed by the signal; validate and export-mjcf
// write nothing, run writes its initial state (status "interrupted")
TEST(CliTest, SignalDuringStartUpEndsEverySubcommandWithExitCode4) {
  const fs::path dir = TempDir("cli_early_signal");
  const std::string s = WriteScenario(dir, ShortScenario());
  CliEnv how;
  how.blocked_signal = SIGINT;
  const std::vector<std::vector<std::string>> commands = {
      {"export-mjcf", "--out", (dir / "m.xml").string()},
      {"validate", "--out", (dir / "v.json").string()},
      {"render", s, "--out", (dir / "v.mp4").string(), "--size", "160x120", "--no-progress"},
      {"run", s, "--no-progress", "--out", (dir / "out").string()}};
  for (const auto& args : commands) {
    SCOPED_TRACE(args[0]);
    if (args[0] == "render" && !HaveProgram("ffmpeg")) continue;
    const CliProcess p = StartCli(args, dir, how);
    SignalCli(p, SIGINT);
    const CliResult r = WaitCli(p);
    EXPECT_EQ(r.term_signal, 0) << "killed by the signal";
    EXPECT_EQ(r.exit_code, 4) << r.err;
    EXPECT_NE(r.err.find("interrupted by SIGINT"), std::string::npos) << r.err;
    if (args[0] == "run") {
      EXPECT_EQ(ReadJson(dir / "out" / "summary.json")["status"], "interrupted");
      EXPECT_EQ(ReadJson(dir / "out" / "summary.json")["timeseries_rows"], 1);
    } else {
      EXPECT_EQ(Entries(dir), std::set<std::string>{"scenario.toml"});
    }
  }
  fs::remove_all(dir);
}

// a path that is not UTF-8 (Linux paths are bytes): recorded in summary.json with U+FFFD in place
// of the bytes, instead of failing the JSON after the whole run (it was "internal error", exit 1)
TEST(CliTest, PathsThatAreNotUtf8AreRecordedWithReplacementCharacters) {
  const fs::path dir = TempDir("cli_bytes");
  const std::string s = WriteScenario(dir, ShortScenario(), "s\xff.toml");
  const CliResult r = RunCli(RunArgs(s, dir), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = ReadJson(dir / "out" / "summary.json");
  EXPECT_EQ(j["scenario"], (dir / "s\xef\xbf\xbd.toml").string());
  EXPECT_EQ(nlohmann::json::parse(r.out), Shown(j));
  fs::remove_all(dir);
}

// closed standard streams (`>&-`) are not reused by the output files: the pair stays one run's,
// and a closed stdout is still an output error (exit 5) after the results are written
TEST(CliTest, ClosedStandardStreamsAreNotTakenByOutputs) {
  if (!HaveProgram("sha256sum")) GTEST_SKIP() << "sha256sum not installed";
  const fs::path dir = TempDir("cli_closed_streams");
  const std::string s = WriteScenario(dir, ShortScenario());
  CliEnv how;
  how.closed_fds = {0, 1, 2};
  const CliResult r = RunCli(RunArgs(s, dir), dir, 0, {}, std::chrono::milliseconds(0), how);
  EXPECT_EQ(r.term_signal, 0);
  EXPECT_EQ(r.exit_code, 5);  // the summary could not go to the closed stdout
  const fs::path out = dir / "out";
  EXPECT_EQ(Entries(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  EXPECT_EQ(ReadJson(out / "summary.json")["timeseries_sha256"], Sha256sum(out / "timeseries.csv"));
  EXPECT_EQ(ReadText((out / "timeseries.csv").string()).substr(0, 4), "t_s,");
  fs::remove_all(dir);
}

// a link to a device (as /dev/stdout is) is written through by export-mjcf and validate: the link
// and the device stay as they were
TEST(CliTest, LinkToADeviceIsWrittenThrough) {
  const fs::path dir = TempDir("cli_dev_link");
  fs::create_symlink("/dev/null", dir / "null.xml");
  const CliResult r = RunCli({"export-mjcf", "--out", (dir / "null.xml").string()}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir / "null.xml"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(Entries(dir), std::set<std::string>{"null.xml"});
  fs::remove_all(dir);
}

// a render into its default folder out/NAME/ that ends without a video (interrupted at once, or
// refused) leaves no empty folder behind
TEST(CliTest, RenderThatWritesNothingLeavesNoDefaultFolder) {
  if (!HaveProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  const fs::path dir = TempDir("cli_render_default");
  const std::string s = WriteScenario(dir, ShortScenario());
  CliEnv how;
  how.blocked_signal = SIGTERM;
  const CliProcess p = StartCli({"render", s, "--size", "160x120", "--no-progress"}, dir, how);
  SignalCli(p, SIGTERM);
  const CliResult r = WaitCli(p);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(Entries(dir), std::set<std::string>{"scenario.toml"});
  fs::remove_all(dir);
}

// ffmpeg that exits 0 without a whole MP4 (a stand-in that writes nothing; the real one when a
// file-size limit cuts its trailer): exit code 5, the message names the video, nothing is left
TEST(CliTest, VideoThatFfmpegLeftIncompleteIsAnOutputError) {
  if (!HaveProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg not installed";
  const fs::path dir = TempDir("cli_bad_video");
  const std::string s = WriteScenario(dir, ShortScenario());
  const std::vector<std::string> args = {
      "render", s,       "--out", (dir / "v.mp4").string(), "--size", "160x120", "--speed",
      "1",      "--fps", "10",    "--no-progress"};
  fs::create_directory(dir / "bin");
  Write(dir / "bin" / "ffmpeg", "#!/bin/sh\ncat >/dev/null\nexit 0\n");
  fs::permissions(dir / "bin" / "ffmpeg", fs::perms::owner_all);
  CliEnv fake;
  fake.env = {"PATH=" + (dir / "bin").string() + ":/usr/bin:/bin"};
  CliResult r = RunCli(args, dir, 0, {}, std::chrono::milliseconds(0), fake);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find((dir / "v.mp4").string() + ": ffmpeg reported success, but the video"),
            std::string::npos)
      << r.err;
  fs::remove_all(dir / "bin");
  // the real ffmpeg under a 4 kB file-size limit
  CliEnv limited;
  limited.file_size_limit = 4096;
  r = RunCli(args, dir, 0, {}, std::chrono::milliseconds(0), limited);
  EXPECT_EQ(r.term_signal, 0);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_EQ(Entries(dir), std::set<std::string>{"scenario.toml"});
  fs::remove_all(dir);
}

TEST(CliTest, TwoRendersIntoOneFileBothGiveADecodableVideo) {
  if (!HaveProgram("ffmpeg") || !HaveProgram("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe missing";
  const fs::path dir = TempDir("cli_two_renders");
  const std::string s = WriteScenario(dir, ShortScenario());
  // 10 s at 1 simulated s per video s and 10 fps: 100 frames
  const std::vector<std::string> args = {
      "render", s,       "--out", (dir / "v.mp4").string(), "--size", "160x120", "--speed",
      "1",      "--fps", "10",    "--no-progress"};
  const CliProcess a = StartCli(args, dir), b = StartCli(args, dir);
  const CliResult ra = WaitCli(a), rb = WaitCli(b);
  EXPECT_EQ(ra.exit_code, 0) << ra.err;
  EXPECT_EQ(rb.exit_code, 0) << rb.err;
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"scenario.toml", "v.mp4"}));
  EXPECT_EQ(VideoFrameCountOf((dir / "v.mp4").string()), 100);
  fs::remove_all(dir);
}

// `render` of the 10 s scenario with 20 segments: the video of the curved tether
TEST(CliTest, RenderDrawsASegmentedTether) {
  if (!HaveProgram("ffmpeg") || !HaveProgram("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe missing";
  const fs::path dir = TempDir("cli_render_segments");
  const std::string s = WriteScenario(dir, ShortScenario() + "\n[tether]\nmodel = \"segments\"\n");
  // 10 s at 1 simulated s per video s and 10 fps: 100 frames
  const CliResult r = RunCli({"render", s, "--out", (dir / "v.mp4").string(), "--size", "320x240",
                              "--speed", "1", "--fps", "10", "--no-progress"},
                             dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + (dir / "v.mp4").string() + " (100 frames at 320x240"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(Entries(dir), (std::set<std::string>{"scenario.toml", "v.mp4"}));
  EXPECT_EQ(VideoFrameCountOf((dir / "v.mp4").string()), 100);
  fs::remove_all(dir);
}

// every frame of an MP4 as RGB bytes (ffmpeg decodes it); empty if it cannot
std::string DecodedFrames(const fs::path& mp4) {
  FILE* p = popen(
      ("ffmpeg -v error -i '" + mp4.string() + "' -f rawvideo -pix_fmt rgb24 -").c_str(), "r");
  if (!p) return "";
  std::string bytes;
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) bytes.append(buf, n);
  return pclose(p) == 0 ? bytes : "";
}

// `render --engine analytic` of the 10 s scenario, rigid and with 20 segments: the analytic
// engines' states drawn in the MuJoCo engine's models give the MuJoCo engine's video
TEST(CliTest, RenderWithTheAnalyticEngineGivesTheMujocoVideo) {
  if (!HaveProgram("ffmpeg") || !HaveProgram("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe missing";
  const fs::path dir = TempDir("cli_render_analytic");
  for (const bool segments : {false, true}) {
    const std::string s = WriteScenario(
        dir, ShortScenario() + (segments ? "\n[tether]\nmodel = \"segments\"\n" : ""));
    std::string frames[2];
    for (int e = 0; e < 2; ++e) {
      const std::string engine = e == 0 ? "mujoco" : "analytic";
      const fs::path out = dir / (engine + ".mp4");
      // 10 s at 1 simulated s per video s and 10 fps: 100 frames
      const CliResult r = RunCli({"render", s, "--engine", engine, "--out", out.string(), "--size",
                                  "320x240", "--speed", "1", "--fps", "10", "--no-progress"},
                                 dir);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_NE(r.err.find("wrote " + out.string() + " (100 frames at 320x240"), std::string::npos)
          << r.err;
      EXPECT_NE(r.err.find(engine + " engine)"), std::string::npos) << r.err;
      EXPECT_EQ(VideoFrameCountOf(out.string()), 100);
      frames[e] = DecodedFrames(out);
      ASSERT_EQ(frames[e].size(), 100u * 320u * 240u * 3u);
      fs::remove(out);
    }
    size_t differ = 0;
    for (size_t i = 0; i < frames[0].size(); ++i) differ += frames[0][i] != frames[1][i];
    std::printf("%s: %zu of %zu decoded bytes differ between the engines' videos\n",
                segments ? "20 segments" : "rigid", differ, frames[0].size());
    // none: over these 10 s the engines' states agree to ~1e-13 m and the rendered frames are
    // the same (tests/render/analytic_display_test.cc compares them pixel by pixel over 200 s: 0
    // differ), and the encoder makes the same video of the same frames (measured: the MP4s
    // byte-identical). Where frames do differ (late in the 10000 s video, a row along the boom,
    // that test's bound) the encoder spreads it through its predictions: that is the render
    // test's to bound, on the frames themselves
    EXPECT_EQ(differ, 0u);
  }
  fs::remove_all(dir);
}

// `converge` on the 10 s scenario: the table on stderr, the JSON on stdout or in --out only
TEST(CliTest, ConvergeChoosesAStepAndWritesItsStudy) {
  const fs::path dir = TempDir("cli_converge");
  const std::string s = WriteScenario(dir, ShortScenario());
  CliResult r = RunCli({"converge", s, "--engine", "analytic"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("reference"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("chosen: dt = "), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["reference_dt_s"], 0.0125);  // dt / 8
  ASSERT_FALSE(j["candidates"].empty());
  // a step is chosen (tests/sim/step_convergence_test.cc checks its rule); the largest candidate,
  // 0.5 s, is the yaw loop's stability limit: run and reported, but refused
  EXPECT_TRUE(j["chosen_dt_s"].is_number());
  EXPECT_EQ(j["candidates"].back()["dt_s"], 0.5);
  EXPECT_TRUE(j["candidates"].back()["refused"].is_string());
  EXPECT_EQ(Tree(dir), std::set<std::string>{"scenario.toml"});  // no files of its own
  // --out: the file, nothing on stdout
  r = RunCli({"converge", s, "--engine", "analytic", "--reference-dt", "0.05", "--out",
              (dir / "study.json").string()},
             dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const nlohmann::json f = ReadJson(dir / "study.json");
  EXPECT_EQ(f["reference_dt_s"], 0.05);
  EXPECT_EQ(f["candidates"].front()["dt_s"], 0.0625);  // the first above the reference
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stratosat
