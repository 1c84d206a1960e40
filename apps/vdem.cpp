// The vdem command line: list and run verification cases, run scene files.
#include "data_root.hpp"
#include "harness/case_config.hpp"
#include "harness/registry.hpp"
#include "harness/runner.hpp"
#include "harness/stability_map.hpp"
#include "harness/study.hpp"
#include "harness/suite.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/progress.hpp"
#include "io/scene_outputs.hpp"
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace {

// Exit codes: 0 success / verdict PASS, 1 verdict FAIL, 2 bad input, 3 unstable run.
constexpr int kFail = 1, kBadInput = 2, kUnstable = 3;

using namespace vdem;
using namespace vdem::verification;

int list_cases(const Registry& reg, const std::string& data_root) {
  for (const auto& c : reg.cases()) {
    fmt::print("{}\n  {}\n  source: {}\n", c->name(), c->requirement(), c->source());
    for (const std::string& v : c->variants())
      fmt::print("  variant {}: {} points\n", v, c->points(v).size());
  }
  fmt::print("data root: {}\n", data_root);
  return 0;
}

// Writes a CTest script with one test per case, variant and point (and one per sweep), so that
// the test list always follows the registry and its YAML files. Every case is audited first (each
// point prepared, every key of its YAML read), so a build whose cases leave a key unread fails.
int write_ctest_script(const Registry& reg, const std::string& path, const std::string& exe,
                       const std::string& root) {
  for (const auto& c : reg.cases())
    audit_case(*c);
  std::ostringstream out; // written whole or not at all, below
  for (const auto& c : reg.cases()) {
    const auto test = [&](const std::string& name, const std::string& args) {
      out << fmt::format("add_test([=[{}]=] \"{}\" --data-root \"{}\" verify {})\n", name, exe,
                         root, args);
      out << fmt::format("set_tests_properties([=[{}]=] PROPERTIES LABELS \"{}\")\n", name,
                         fmt::join(c->labels(), ";"));
    };
    const auto variants = c->variants();
    for (const std::string& v : variants) {
      const std::string prefix = v == variants.front() ? c->name() : c->name() + "." + v;
      for (const Point& p : c->points(v))
        test(prefix + "." + p.label,
             fmt::format("{} --variant {} --point {}", c->name(), v, p.label));
    }
    for (const StudySpec& st : c->studies())
      for (const auto& [integ, order] : st.expected_order) {
        const std::string prefix =
            st.variant == variants.front() ? c->name() : c->name() + "." + st.variant;
        const std::string name = prefix + ".order." + integ;
        out << fmt::format("add_test([=[{}]=] \"{}\" --data-root \"{}\" study {} --variant {} "
                           "--check-order {} --csv \"{}.csv\")\n",
                           name, exe, root, c->name(), st.variant, integ, name);
        out << fmt::format("set_tests_properties([=[{}]=] PROPERTIES LABELS verification)\n", name);
      }
    if (c->has_sweep_checks())
      test(c->name() + ".sweep",
           fmt::format("{} --variant {} --sweep-only", c->name(), variants.front()));
  }
  write_file_atomically(path, out.str());
  return 0;
}

// vdem verify --all: every selected case audited, then all their points on `jobs` workers; one
// table on stdout, the summary, per-point and per-case CSV files beside `csv`.
int verify_suite(const Registry& reg, const std::vector<std::string>& only_cases, int jobs,
                 const std::string& csv, bool quiet) {
  SuiteOptions options;
  options.cases = only_cases;
  options.jobs = jobs;
  options.progress = quiet ? nullptr : stderr;
  for (const auto& c : reg.cases())
    if (only_cases.empty() ||
        std::find(only_cases.begin(), only_cases.end(), c->name()) != only_cases.end())
      audit_case(*c); // every key of every YAML read, before anything runs
  const SuiteResult r = run_suite(reg, options);
  std::fflush(stderr);
  print_suite(r, stdout);
  const std::filesystem::path summary = csv.empty() ? "out/verification/summary.csv" : csv;
  std::filesystem::path points = summary;
  points.replace_filename(summary.stem().string() + "-points" + summary.extension().string());
  write_suite_csv(summary.string(), points.string(), r);
  // Each case variant's own CSV as `vdem verify CASE` writes it, in the same folder.
  for (const SuiteRow& row : r.rows) {
    SweepResult sr;
    for (const SuitePoint& p : r.points)
      if (p.c->name() == row.case_name && p.variant == row.variant)
        sr.points.push_back(p.result);
    sr.sweep_checks = row.sweep;
    write_csv(
        (summary.parent_path() / fmt::format("{}-{}.csv", row.case_name, row.variant)).string(),
        *reg.find(row.case_name), row.variant, sr);
  }
  fmt::print("CSV written to {} and {} (and a CSV per case variant beside them)\n",
             summary.string(), points.string());
  return r.passed() ? 0 : kFail;
}

// The energy balance of a scene with `energy: true` (doc/physics.md section 15): the start,
// the end, what each part dissipated, and what does not close.
void print_energy(const EnergyBalance& start, const EnergyBalance& end) {
  fmt::print("energy (J; potential -m g . x, zero with the centres at the origin):\n");
  for (const auto* b : {&start, &end})
    fmt::print("  {}  kinetic {:.9g} + rotational {:.9g} + potential {:.9g} + stored {:.9g} = "
               "{:.9g}\n",
               b == &start ? "start     " : "end       ", b->kinetic_translational,
               b->kinetic_rotational, b->potential, b->stored, b->mechanical());
  fmt::print("  dissipated normal {:.9g} + tangential {:.9g} + sliding {:.9g} + rolling {:.9g} + "
             "stiffness {:.9g} = {:.9g}\n",
             end.normal, end.tangential, end.sliding, end.rolling, end.stiffness, end.dissipated());
  if (end.removed != 0.0)
    fmt::print("  taken out by outlets {:.9g}\n", end.removed);
  if (end.boundary_work != 0.0) {
    fmt::print("  fed in by moving wall surfaces {:.9g}\n", end.boundary_work);
    fmt::print("  balance   end + dissipated{} - start - fed in = {:.3g} J ({:.3g} of the initial "
               "energy)\n",
               end.removed != 0.0 ? " + taken out" : "", end.error(),
               end.error() / std::abs(end.initial));
    return;
  }
  fmt::print("  balance   end + dissipated{} - start = {:.3g} J ({:.3g} of the initial energy)\n",
             end.removed != 0.0 ? " + taken out" : "", end.error(),
             end.error() / std::abs(end.initial));
}

template <class Engine> void print_summary(const Engine& e, double seconds) {
  const Particles& p = e.particles();
  fmt::print("finished at t = {:.6g} s after {} steps of {:.6g} s ({}), {:.3f} s wall\n", e.time(),
             e.steps(), e.dt(), e.integrator_name(), seconds);
  for (std::size_t i = 0; i < std::min<std::size_t>(p.size(), 10); ++i)
    fmt::print("  particle {}: x = [{:.9g}, {:.9g}, {:.9g}] m, v = [{:.6g}, {:.6g}, {:.6g}] m/s\n",
               p.id[i], p.position[i].x(), p.position[i].y(), p.position[i].z(), p.velocity[i].x(),
               p.velocity[i].y(), p.velocity[i].z());
  if (p.size() > 10)
    fmt::print("  ... and {} more particles\n", p.size() - 10);
  for (std::size_t k = 0; k < e.outlets().size(); ++k)
    fmt::print("  outlet '{}': {} particles, {:.9g} kg left\n", e.outlets()[k].name,
               e.outlet_tallies()[k].count, e.outlet_tallies()[k].mass);
  if constexpr (requires { e.integrator().unlocated_switches; })
    if (const long n = e.integrator().unlocated_switches; n > 0)
      fmt::print("warning: event_rk4 took the rest of {} step{} without locating a contact's "
                 "stick/slip switch, which recurred at once after every substep (first order "
                 "there)\n",
                 n, n == 1 ? "" : "s");
  if (const std::optional<EnergyBalance> b = e.energy())
    print_energy(*e.energy_at_start(), *b);
  else if (e.forces().energy_accounting())
    fmt::print("energy: no balance for a resumed run (the contacts' energies at the resumed state "
               "are not in the checkpoint)\n");
}

// Scene state -> a new Scene starting from it (positions, velocities, spins), so that every timed
// configuration starts from the same settled state. Contact history is not carried over.
Scene scene_from_state(const Scene& base, const Particles& p) {
  Scene s = base;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.particles[i].position = p.position[i];
    s.particles[i].velocity = p.velocity[i];
    if (p.rotates()) // a frictional bed's spins; its contacts' tangential springs restart at zero
      s.particles[i].angular_velocity = p.angular_velocity[i];
  }
  s.allow_initial_overlap = true; // a settled bed touches its walls, its particles each other
  return s;
}

struct BenchRow {
  std::string search;
  int threads;
  long steps;
  double seconds;
  Particles end;
};

BenchRow time_segment(const Scene& s, long steps) {
  BenchRow row{"", resolve_threads(s), steps, 0.0, {}};
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        row.search = e.forces().search() ? e.forces().search()->name() : "none";
        const auto start = std::chrono::steady_clock::now();
        e.run(static_cast<double>(steps) * e.dt() * (1.0 + 1e-12));
        row.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        row.end = e.particles();
      },
      sim);
  return row;
}

// Settles a scene for `settle` steps, then times `steps` more from that state for each search
// and thread count. Prints one line per configuration; JSON lines with --json.
int bench_scene(const std::string& file, long settle, long steps,
                const std::vector<std::string>& searches, const std::vector<int>& threads,
                long all_pairs_steps, bool json) {
  Scene scene = load_scene(file);
  Particles state = make_particles(scene);
  if (settle > 0) {
    Scene s = scene;
    s.neighbor_search.method = NeighborMethod::VerletList;
    const BenchRow r = time_segment(s, settle);
    state = r.end;
    if (!json)
      fmt::print("settled {} steps in {:.2f} s ({} threads)\n", settle, r.seconds, r.threads);
  }
  const Scene start = scene_from_state(scene, state);
  const double n = static_cast<double>(state.size());
  std::optional<Particles> one_thread;
  for (const std::string& name : searches) {
    for (int t : threads) {
      Scene s = start;
      s.threads = t;
      const auto method = neighbor_method_from_string(name);
      if (!method)
        throw std::invalid_argument("vdem bench: --search: unknown search '" + name +
                                    "' (known: " + neighbor_method_names() + ")");
      s.neighbor_search.method = *method; // none: what a one-particle scene gets anyway
      const long k = name == "all_pairs" ? std::min(steps, all_pairs_steps) : steps;
      const BenchRow r = time_segment(s, k);
      double diff = 0.0; // largest position difference from the one-thread Verlet run
      if (name == "verlet_list" && t == 1)
        one_thread = r.end;
      if (name == "verlet_list" && one_thread && t != 1)
        for (std::size_t i = 0; i < r.end.size(); ++i)
          diff =
              std::max(diff, (r.end.position[i] - one_thread->position[i]).cwiseAbs().maxCoeff());
      const double per_step = r.seconds / static_cast<double>(k);
      if (json)
        fmt::print("{{\"search\": \"{}\", \"threads\": {}, \"steps\": {}, \"seconds\": {:.6g}, "
                   "\"seconds_per_step\": {:.6g}, \"particle_steps_per_second\": {:.6g}, "
                   "\"max_position_difference_vs_1_thread\": {:.3g}, \"particles\": {}}}\n",
                   r.search, r.threads, k, r.seconds, per_step, n / per_step, diff, state.size());
      else
        fmt::print(
            "{:<12} {} thread(s): {:>7} steps {:8.3f} s  {:.4g} s/step  {:.4g} particle-steps/s"
            "{}\n",
            r.search, r.threads, k, r.seconds, per_step, n / per_step,
            diff > 0 ? fmt::format("  (max |dx| vs 1 thread {:.2g} m)", diff) : "");
    }
  }
  // Threads change only the order of a few sums: over a few steps the runs agree to round-off
  // (over thousands, a granular flow's chaos amplifies that difference).
  if (std::find(threads.begin(), threads.end(), 1) != threads.end() && threads.size() > 1) {
    Scene s = start;
    s.neighbor_search.method = NeighborMethod::VerletList;
    s.threads = 1;
    const BenchRow a = time_segment(s, 20);
    s.threads = *std::max_element(threads.begin(), threads.end());
    const BenchRow b = time_segment(s, 20);
    double diff = 0.0;
    for (std::size_t i = 0; i < a.end.size(); ++i)
      diff = std::max(diff, (a.end.position[i] - b.end.position[i]).cwiseAbs().maxCoeff());
    if (json)
      fmt::print("{{\"round_off_check_steps\": 20, \"threads\": {}, \"max_position_difference\": "
                 "{:.3g}}}\n",
                 s.threads, diff);
    else
      fmt::print("after 20 steps, {} threads vs 1: largest position difference {:.3g} m\n",
                 s.threads, diff);
  }
  return 0;
}

// SIGINT and SIGTERM set this, and the run stops between steps: one load of a flag per step, no
// work in the contact loops.
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int s) {
  g_signal = s;
}
// The shell's convention: 128 + the signal (130 for SIGINT, 143 for SIGTERM).
int exit_code_of_signal(int s) {
  return 128 + s;
}

// What `vdem run` prints while it runs (on stderr): see io/progress.hpp.
struct ProgressOptions {
  bool quiet = false;          // none at all
  double line_interval = 10.0; // seconds between plain lines when stderr is not a terminal
};

// The checkpoint a scene asks for, where --output-dir puts it (its file name kept).
std::optional<std::string> checkpoint_path(const Scene& scene,
                                           const std::optional<std::string>& output_dir) {
  if (!scene.checkpoint)
    return std::nullopt;
  std::filesystem::path f = scene.checkpoint->file;
  if (output_dir)
    f = std::filesystem::path(*output_dir) / f.filename();
  return f.string();
}

int run_scene(const std::string& file, const std::optional<std::string>& output_dir,
              const ProgressOptions& progress_options, const std::optional<std::string>& resume) {
  const Scene scene = load_scene(file);
  if (scene.stability_check == Scene::StabilityPolicy::Warn)
    for (const std::string& w : stability_problems(scene))
      fmt::print(stderr, "warning: {}: {}\n", file, w);
  Simulation sim = compose(scene);
  // The engine's step (resolving it again would search the limiting contacts a second time).
  const double dt = std::visit([](const auto& e) { return e.dt(); }, sim);
  std::optional<CheckpointData> resumed;
  if (resume)
    std::visit(
        [&](auto& engine) {
          CheckpointData d;
          d.engine = engine.state(); // the arrays' sizes and the fixed particle data
          read_checkpoint(*resume, scene, engine.integrator_name(), d);
          try {
            engine.restore(d.engine);
          } catch (const std::invalid_argument& e) {
            throw InputError(*resume, "(state)", e.what());
          }
          resumed = std::move(d);
          fmt::print("resumed from {} at t = {:.9g} s (step {})\n", *resume, engine.time(),
                     engine.steps());
        },
        sim);
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const ProgressMode mode = progress_mode_for(stderr, progress_options.quiet);
  const auto make_progress = [&](const auto& engine) {
    return RunProgress(stderr, mode, engine.time(), scene.end_time, engine.steps(),
                       progress_options.line_interval);
  };
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto stopped = [&](const auto& engine) {
    fmt::print(stderr,
               "interrupted by {} at t = {:.9g} s (step {}): the run stopped between steps; "
               "the outputs hold every frame so far{}\n",
               g_signal == SIGTERM ? "SIGTERM" : "SIGINT", engine.time(), engine.steps(),
               scene.checkpoint ? fmt::format(", resume with vdem run {} --resume {}", file,
                                              *checkpoint_path(scene, output_dir))
                                : "");
    return exit_code_of_signal(g_signal);
  };
  if (!scene.outputs.any() && !scene.checkpoint) { // nothing to write: no output work at all
    return std::visit(
        [&](auto& engine) {
          if (mode == ProgressMode::Off) {
            engine.run(scene.end_time, [](const auto&) { return g_signal == 0; });
          } else {
            auto progress = make_progress(engine);
            engine.run(scene.end_time, [&](const auto& e) {
              progress.step(e.steps(), e.time());
              return g_signal == 0;
            });
            progress.finish(engine.steps(), engine.time());
          }
          print_summary(engine, seconds());
          return g_signal != 0 ? stopped(engine) : 0;
        },
        sim);
  }
  const std::optional<std::string> checkpoint = checkpoint_path(scene, output_dir);
  if (checkpoint)
    SceneOutputs::check_not_an_output(scene, output_dir, *checkpoint, "checkpoint.file");
  SceneOutputs outputs(scene, dt, output_dir, resumed ? &resumed->outputs : nullptr);
  std::optional<OutputSchedule> checkpoint_schedule;
  if (checkpoint) {
    checkpoint_schedule.emplace(scene.checkpoint->cadence, dt);
    if (resumed)
      checkpoint_schedule->set_next_time(resumed->checkpoint_next_time);
    else
      checkpoint_schedule->due(0, 0.0); // the initial state is the scene: nothing to save
  }
  fmt::print("{}", outputs.describe());
  if (checkpoint)
    fmt::print("checkpoint: {}\n", *checkpoint);
  std::fflush(stdout); // before the progress on stderr, when both go to one terminal
  const auto write_checkpoint_of = [&](const auto& e) {
    CheckpointData d{e.state(), outputs.state(),
                     checkpoint_schedule ? checkpoint_schedule->next_time() : 0.0};
    write_checkpoint(*checkpoint, scene, e.integrator_name(), e.time(), e.dt(), d);
  };
  const int code = std::visit(
      [&](auto& engine) {
        if (!resumed)
          outputs.observe(0, engine.time(), engine.particles(), &engine.forces());
        auto progress = make_progress(engine);
        long last_checkpoint = -1;
        try {
          engine.run(scene.end_time, [&](const auto& e) {
            outputs.observe(e.steps(), e.time(), e.particles(), &e.forces());
            if (!e.outlets().empty()) [[unlikely]]
              outputs.observe_outflow(e.outflow(), e.outlets());
            if (checkpoint && checkpoint_schedule->due(e.steps(), e.time())) {
              write_checkpoint_of(e);
              last_checkpoint = e.steps();
            }
            progress.step(e.steps(), e.time());
            return g_signal == 0;
          });
        } catch (const InstabilityError&) {
          outputs.finish(); // what was written is whole, under its own name
          throw;
        }
        progress.finish(engine.steps(), engine.time());
        // The last state is always checkpointed (a run may go on from it, e.g. to a later
        // end_time), before an interrupted run's last frame, which the resumed run must not list.
        if (checkpoint && last_checkpoint != engine.steps())
          write_checkpoint_of(engine);
        if (g_signal != 0)
          outputs.write_last(engine.steps(), engine.time(), engine.particles(), &engine.forces());
        outputs.finish(); // the others whole first, whatever becomes of the end state
        outputs.write_end_state(engine.steps(), engine.time(), engine.particles());
        print_summary(engine, seconds());
        return g_signal != 0 ? stopped(engine) : 0;
      },
      sim);
  if (const VtkSeriesWriter* vtk = outputs.vtk())
    fmt::print("{} VTK frames in {}\n", vtk->frames_written(), vtk->collection_path());
  return code;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"vdem: a verified discrete element method framework"};
  app.require_subcommand(1);
  std::string data_root_option;
  app.add_option("--data-root", data_root_option,
                 "folder holding data/ and verification/cases/ (default: $VDEM_DATA_ROOT, "
                 "else the program's folder/../share/vdem)");

  auto* list = app.add_subcommand("list", "list the verification cases");

  auto* verify = app.add_subcommand(
      "verify", "run a verification case and give its verdict, or every case with --all");
  std::string case_name;
  RunOptions opts;
  std::string point, csv;
  bool sweep_only = false;
  verify->add_option("case", case_name, "case name, e.g. DEM02 (or --all)");
  verify->add_option("--variant", opts.variant, "way of running it (default: the case's first)");
  verify->add_option("--point", point, "run one parameter point only, e.g. kn5e5.en0.9");
  verify->add_option("--csv", csv,
                     "CSV file for the results (default: out/verification/CASE-VARIANT.csv; "
                     "with --all the summary, default out/verification/summary.csv)");
  verify->add_flag("--sweep-only", sweep_only, "verdict of the checks across the sweep only");
  bool verify_quiet = false;
  verify->add_flag("-q,--quiet,--no-progress", verify_quiet,
                   "no progress line on stderr per point done (given when the case has several)");
  bool verify_all = false;
  std::vector<std::string> only_cases;
  int jobs = 0;
  verify->add_flag("--all", verify_all,
                   "every registered case, every variant and point: one summary table");
  verify->add_option("--case", only_cases, "with --all: only this case (repeatable)");
  verify->add_option("-j,--jobs", jobs,
                     "with --all: points run at once, each on one thread (default: the cores "
                     "this process may use)");

  auto* run = app.add_subcommand("run", "run a scene file");
  std::string scene_file, output_dir;
  run->add_option("scene", scene_file, "scene YAML file")->required();
  run->add_option("--output-dir", output_dir, "folder for the scene's outputs");
  std::string resume_file;
  run->add_option("--resume", resume_file,
                  "continue the run from this checkpoint (written by the same scene: see the "
                  "scene's checkpoint key); the result is bit-identical to an uninterrupted run");
  ProgressOptions progress_options;
  run->add_flag("-q,--quiet,--no-progress", progress_options.quiet,
                "no progress on stderr (by default: a line rewritten in place on a terminal, "
                "else a line every --progress-every seconds)");
  run->add_option("--progress-every", progress_options.line_interval,
                  "seconds between progress lines when stderr is not a terminal (at least 1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);

  auto* bench =
      app.add_subcommand("bench", "time a scene for each neighbour search and thread count");
  std::string bench_file;
  long settle = 0, bench_steps = 1000, all_pairs_steps = 50;
  std::vector<std::string> searches{"verlet_list", "cell_list", "all_pairs"};
  std::vector<int> thread_counts{1, 2};
  bool json = false;
  bench->add_option("scene", bench_file, "scene YAML file")->required();
  bench->add_option("--settle", settle, "untimed steps first (from the scene's state)");
  bench->add_option("--steps", bench_steps, "timed steps per configuration");
  bench->add_option("--all-pairs-steps", all_pairs_steps,
                    "timed steps for all_pairs (it is O(N^2))");
  bench->add_option("--search", searches, "searches to time: " + neighbor_method_names())
      ->delimiter(',');
  bench->add_option("--threads", thread_counts, "thread counts to time")->delimiter(',');
  bench->add_flag("--json", json, "one JSON object per line");

  auto* study = app.add_subcommand("study", "work-precision study of a case: every integrator "
                                            "over a range of steps; CSV with error and cost");
  std::string study_case, study_csv, expect_integrator, study_variant;
  int repeats = 3;
  study->add_option("case", study_case, "case name, e.g. DEM02")->required();
  study->add_option("--variant", study_variant,
                    "only the study of this variant (default: every study of the case)");
  study->add_option("--csv", study_csv,
                    "CSV file (default: out/study/CASE-study.csv; for another variant's study "
                    "among several, -VARIANT is added before .csv)");
  study
      ->add_option("--repeats", repeats,
                   "timed repeats per run (median), after a warm-up; 0: one run, no warm-up")
      ->capture_default_str();
  bool study_quiet = false;
  study->add_flag("-q,--quiet,--no-progress", study_quiet,
                  "no line on stderr per run done (its errors, elapsed and time left)");
  study->add_option("--check-order", expect_integrator,
                    "only this integrator; exit 1 unless its observed order is the expected one");

  auto* map = app.add_subcommand("stability-map",
                                 "run the stability map of every integrator and write it as CSV");
  std::string map_csv = "out/stability/stability_map.csv";
  map->add_option("--csv", map_csv, "CSV file")->capture_default_str();

  auto* ctest = app.add_subcommand("ctest-script", "write the CTest file of verification tests");
  ctest->group(""); // used by the build, not by people
  std::string ctest_file, exe;
  ctest->add_option("file", ctest_file)->required();
  ctest->add_option("--exe", exe)->required();

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run)
      return run_scene(
          scene_file, output_dir.empty() ? std::nullopt : std::optional<std::string>(output_dir),
          progress_options,
          resume_file.empty() ? std::nullopt : std::optional<std::string>(resume_file));
    if (*bench)
      return bench_scene(bench_file, settle, bench_steps, searches, thread_counts, all_pairs_steps,
                         json);
    // Only the commands below read the program's own data (cases, their scenes and tables).
    const std::string data_root = find_data_root(data_root_option);
    if (*map) {
      std::filesystem::create_directories(std::filesystem::path(map_csv).parent_path());
      const int disagree = write_stability_map(data_root, map_csv);
      fmt::print("stability map written to {}; runs disagreeing with the limit curve (beyond 5 % "
                 "of it): {}\n",
                 map_csv, disagree);
      return disagree == 0 ? 0 : kFail;
    }
    const Registry reg = make_registry(data_root);
    if (*list)
      return list_cases(reg, data_root);
    if (*ctest)
      return write_ctest_script(reg, ctest_file, exe, data_root);
    if (*study) {
      const Case* sc = reg.find(study_case);
      if (!sc) {
        fmt::print(stderr, "vdem study: unknown case '{}' (see vdem list)\n", study_case);
        return kBadInput;
      }
      audit_case(*sc);
      const std::vector<StudySpec> studies = select_studies(*sc, study_variant);
      bool ok = true;
      for (const StudySpec& spec : studies) {
        // The integrators the study expects an order of (a case leaves out one it asserts no
        // order for: DEM04's and DEM05's studies leave out event_rk4), else every one.
        std::vector<std::string> integs;
        for (const std::string& name : integrator_names())
          if (spec.expected_order.empty() || spec.expected_order.count(name))
            integs.push_back(name);
        if (!expect_integrator.empty())
          integs = {expect_integrator};
        // --check-order judges errors only: one run per step, no warm-up for the timing.
        const StudyResult r = run_study(*sc, spec, integs, expect_integrator.empty() ? repeats : 0,
                                        study_quiet ? nullptr : stderr);
        // One file per study: out/study/CASE-study.csv, CASE-VARIANT-study.csv for a variant
        // other than the first; --csv names a lone study's file, and the first of several (the
        // others add -VARIANT before the extension).
        const bool first = spec.variant == sc->variants().front();
        std::filesystem::path csv_path =
            !study_csv.empty() ? study_csv
            : first            ? fmt::format("out/study/{}-study.csv", sc->name())
                               : fmt::format("out/study/{}-{}-study.csv", sc->name(), spec.variant);
        if (!study_csv.empty() && studies.size() > 1 && !first)
          csv_path.replace_filename(csv_path.stem().string() + "-" + spec.variant +
                                    csv_path.extension().string());
        write_study_csv(csv_path.string(), *sc, spec, r);
        fmt::print("{} [{}] at {}:\n", sc->name(), spec.variant, spec.point);
        for (const OrderVerdict& v : judge_orders(spec, r)) {
          ok = ok && v.passed;
          fmt::print("{}: observed order {:.3f} (expected {} +- {}): {}\n", v.integrator,
                     v.observed, v.expected ? fmt::format("{}", *v.expected) : "?", v.tolerance,
                     v.passed ? "PASS" : "FAIL");
        }
        fmt::print("why: {}\nCSV written to {}\n", spec.why, csv_path.string());
      }
      return expect_integrator.empty() || ok ? 0 : kFail;
    }
    if (verify_all || case_name.empty()) {
      if (!verify_all)
        throw std::invalid_argument("vdem verify: give a case name (see vdem list) or --all");
      if (!case_name.empty())
        throw std::invalid_argument(
            fmt::format("vdem verify: give a case name or --all, not both (got '{}')", case_name));
      if (!point.empty() || !opts.variant.empty() || sweep_only)
        throw std::invalid_argument("vdem verify --all: --point, --variant and --sweep-only "
                                    "apply to one case (select cases with --case)");
      return verify_suite(reg, only_cases, verify->count("--jobs") ? jobs : available_cores(), csv,
                          verify_quiet);
    }
    if (!only_cases.empty() || verify->count("--jobs"))
      throw std::invalid_argument("vdem verify: --case and --jobs go with --all");
    const Case* c = reg.find(case_name);
    if (!c) {
      fmt::print(stderr, "vdem verify: unknown case '{}' (see vdem list)\n", case_name);
      return kBadInput;
    }
    audit_case(*c); // every key of its YAML read, before anything runs
    if (!point.empty())
      opts.point = point;
    if (!csv.empty())
      opts.csv_path = csv;
    else if (point.empty())
      opts.csv_path = fmt::format("out/verification/{}-{}.csv", c->name(),
                                  opts.variant.empty() ? c->variants().front() : opts.variant);
    if (!verify_quiet)
      opts.progress = stderr;
    const SweepResult r = run_case(*c, opts, stdout);
    bool passed = r.passed();
    if (sweep_only) {
      passed = !r.sweep_checks.empty();
      for (const Check& k : r.sweep_checks)
        passed = passed && k.passed();
    }
    return passed ? 0 : kFail;
  } catch (const DataRootError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  } catch (const InstabilityError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kUnstable;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kBadInput;
  }
}
