#include "runner.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "seiche/core/errors.h"
#include "seiche/core/output.h"
#include "seiche/core/state.h"

namespace seiche::app {

namespace {

using Clock = std::chrono::steady_clock;

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// Progress on stderr: simulated time and its share of the end, steps per
// second, time left. On a terminal one line is rewritten; otherwise a line
// every 10 s. The time left uses a moving average of the simulated time per
// wall second (a weight of 0.2 per line on a terminal, 0.5 off it), so that
// one slow or fast half second does not swing it.
// The water's settling before t = 0 (fluid.settle_time) has a line of its
// own, "settling: t = ...", and the run's clock starts after it.
class Progress {
 public:
  Progress(double t_end, bool quiet, double t0, long step0, std::string label = "")
      : t_end_(t_end), quiet_(quiet), tty_(isatty(STDERR_FILENO)), label_(std::move(label)), last_step_(step0),
        last_t_(t0) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() { done(); }
  /// The clock and the rates start again from now (after the settling).
  void restart() {
    start_ = last_ = Clock::now();
    avg_sim_rate_ = 0.0;
  }
  void update(double t, long step, bool force = false) {
    if (quiet_) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && (elapsed < 2.0 || since < (tty_ ? 0.5 : 10.0))) return;
    const double rate = (step - last_step_) / std::max(since, 1e-9);
    const double sim_rate = (t - last_t_) / std::max(since, 1e-9);
    const double weight = tty_ ? 0.2 : 0.5;
    avg_sim_rate_ = avg_sim_rate_ > 0.0 ? (1.0 - weight) * avg_sim_rate_ + weight * sim_rate : sim_rate;
    const double left = avg_sim_rate_ > 0 ? (t_end_ - t) / avg_sim_rate_ : INFINITY;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%st = %.4f / %.4f s (%3.0f %%)  step %ld  %.0f steps/s  elapsed %s  left %s",
                  label_.c_str(), t, t_end_, t_end_ > 0 ? 100.0 * t / t_end_ : 100.0, step, rate, clock_text(elapsed).c_str(),
                  clock_text(left).c_str());
    std::cerr << (tty_ ? "\r" : "") << buf << (tty_ ? "   " : "\n") << std::flush;
    printed_ = true;
    last_ = now;
    last_step_ = step;
    last_t_ = t;
  }
  void done() {  // ends the progress line; once
    if (!quiet_ && printed_ && tty_) std::cerr << "\n";
    printed_ = false;
  }

 private:
  double t_end_;
  bool quiet_;
  bool tty_;
  std::string label_;
  bool printed_ = false;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = Clock::now();
  long last_step_;
  double last_t_;
  double avg_sim_rate_ = 0.0;
};

// SIGINT and SIGTERM during a run: the first is noted and the time loop
// stops after the step it is in, writes everything and exits 128 + signal;
// a second one takes the system's default action (the process ends at once).
// The handler blocks both signals while it runs, and the first is claimed
// with one atomic exchange, so two signals on two threads cannot both count
// as the first.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void note_stop_signal(int sig) {
  int none = 0;
  if (!g_stop_signal.compare_exchange_strong(none, sig)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = note_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    // A signal ignored on entry (SIGINT of a background job) stays ignored.
    sigaction(SIGINT, nullptr, &old_int_);
    sigaction(SIGTERM, nullptr, &old_term_);
    if (old_int_.sa_handler != SIG_IGN) sigaction(SIGINT, &sa, nullptr);
    if (old_term_.sa_handler != SIG_IGN) sigaction(SIGTERM, &sa, nullptr);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  int received() const { return g_stop_signal; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

void record_row(RunWriter& writer, const Scene& scene, double t) {
  writer.begin_row(t);
  if (scene.has_excitation) {
    const Excitation& e = *scene.common.body_force.excitation;
    writer.put("table_acceleration", "m/s^2", e.acceleration(t));
    writer.put("table_velocity", "m/s", e.velocity(t));
    writer.put("table_displacement", "m", e.displacement(t));
  }
  scene.model->record(writer);
  writer.end_row();
}

// The results a run is made for, which the end of a run prints: the largest
// tip displacement and gauge levels and when, the measured periods,
// frequencies and damping (or why they are absent). Every other /meta entry
// (timings, counts, the fluid's constants) is in run.h5 only.
bool headline_result(const std::string& key) {
  for (const char* prefix : {"largest_", "time_of_largest_", "measured_", "sloshing_", "first_natural_frequency"})
    if (key.rfind(prefix, 0) == 0) return true;
  return false;
}

// Derived results go to /meta; the headline ones also to the terminal,
// unless the run is quiet.
class ReportingMeta final : public MetaSink {
 public:
  ReportingMeta(RunWriter& w, bool quiet) : w_(w), quiet_(quiet) {}
  void put(const std::string& key, double value, const std::string& units) override {
    w_.put(key, value, units);
    if (shown(key)) std::cout << key << " = " << value << (units.empty() || units == "1" ? "" : " " + units) << "\n";
  }
  void put_text(const std::string& key, const std::string& value) override {
    w_.put_text(key, value);
    if (shown(key)) std::cout << key << " = " << value << "\n";
  }

 private:
  bool shown(const std::string& key) const { return !quiet_ && headline_result(key); }
  RunWriter& w_;
  bool quiet_;
};

}  // namespace

namespace {
// At most this many steps (a step count that also fits the counters).
constexpr double kMaxSteps = 1e12;

double checked_steps(const Scene& scene, double dt) {
  const double steps = scene.common.t_end / dt;
  if (!(steps <= kMaxSteps)) {
    std::ostringstream os;
    os << "needs " << steps << " steps of " << dt << " s; at most " << kMaxSteps << " are allowed";
    scene.root.child("time").fail("end", os.str());
  }
  return dt;
}
}  // namespace

double initial_dt(const Scene& scene, bool& fixed) {
  const double limit = scene.model->stable_dt();
  fixed = scene.common.dt > 0.0;
  if (!(limit > 0.0))
    throw InputError(scene.root.where() + ": the scene's stable time step is " + std::to_string(limit) +
                     " s (" + scene.kind + "): its sizes or material leave no step to take");
  if (fixed) {
    if (scene.common.dt > limit * (1.0 + 1e-12)) {
      // Named where the value was given: the file's line, or --set.
      std::ostringstream os;
      os << "exceeds the stable time step " << limit << " s of this scene; allowed: (0, " << limit
         << "], or 0 for automatic";
      scene.root.child("time").fail("dt", os.str());
    }
    return checked_steps(scene, scene.common.dt);
  }
  if (!std::isfinite(limit))
    throw InputError(scene.root.where() + ": time.dt: this scene sets no stable time step limit (" + scene.kind +
                     "); give time.dt > 0");
  return checked_steps(scene, scene.common.dt_safety * limit);
}

void print_check(const Scene& scene, std::ostream& out) {
  out << "# scene '" << scene.common.name << "' (" << scene.kind << "), as resolved:\n"
      << scene.root.resolved_yaml() << "\n# derived\n";
  out << "tank: " << scene.common.tank.length << " m x " << scene.common.tank.height << " m\n";
  out << "excitation: " << scene.common.body_force.excitation->describe() << "\n";
  scene.model->describe(out);
  bool fixed = false;
  const double dt = initial_dt(scene, fixed);
  out << "time step: " << dt << " s (" << (fixed ? "fixed" : "automatic, at start") << ")\n";
  out << "end time: " << scene.common.t_end << " s, number of steps: "
      << static_cast<long>(std::ceil(scene.common.t_end / dt - 1e-9)) << (fixed ? "" : " (estimate)") << "\n";
}

void run_scene(Scene& scene, const RunOptions& options) {
  bool fixed = false;
  double dt = initial_dt(scene, fixed);
  const StateArchive* resume = options.resume;
  // Stop signals are noted from before run.h5 exists: one that comes while
  // it is made is acted on at the settling's first step, or before the
  // run's first step.
  const StopSignals signals;
  const OutputFolder folder(options.output_dir, resume ? OutputFolder::Mode::resume
                                                       : options.overwrite ? OutputFolder::Mode::overwrite
                                                                           : OutputFolder::Mode::fresh);
  Model& model = *scene.model;
  const double t_end = scene.common.t_end;

  // The loop's state: all a checkpoint needs beside the model's and the writer's.
  double t = 0.0;
  long step = 0;
  double next_series = 0.0;
  double next_snapshot = 0.0;
  double wall_before = 0.0;  // of the run's earlier parts (s)
  std::string resumed;       // where it was resumed, "at t = ..." for each
  if (resume) {
    // A checkpoint that does not fit the scene is refused before run.h5 is touched.
    try {
      t = resume->scalar("loop.t");
      step = static_cast<long>(resume->scalar("loop.step"));
      next_series = resume->scalar("loop.next_series");
      next_snapshot = resume->scalar("loop.next_snapshot");
      wall_before = resume->scalar("loop.wall_time");
      resumed = resume->text("loop.resumed");
      resume->scalar("writer.rows");  // the writer's keys, read when it reopens run.h5
      resume->text("writer.series");
      resume->text("writer.snapshots");
      model.restore_state(*resume, "model.");
    } catch (const RunError& e) {
      throw InputError("resume: " + std::string(e.what()));
    }
    std::ostringstream os;
    os << (resumed.empty() ? "" : "; ") << "at t = " << t << " s, step " << step << " (" << now_iso8601() << ")";
    resumed += os.str();
  }
  RunWriter writer = resume ? RunWriter(options.output_dir, scene.output.flush_interval_s, *resume)
                            : RunWriter(options.output_dir, scene.root.resolved_yaml(), scene.output.flush_interval_s);
  if (!dealii_version().empty()) writer.put_text("dealii_version", dealii_version());
  writer.put_text("scene_kind", scene.kind);
  if (resume) {
    writer.put_text("resumed", resumed);
    writer.put_text("scene", scene.root.resolved_yaml());  // a later time.end
  }
  const auto wall_start = Clock::now();
  const double eps = 1e-12 * t_end;
  const auto maybe_output = [&](bool last) {
    if (t >= next_series - eps || last) {
      record_row(writer, scene, t);
      next_series = t + scene.output.timeseries_interval;
    }
    if (scene.output.snapshot_interval > 0.0 && (t >= next_snapshot - eps || (last && t > next_snapshot - 0.5 * scene.output.snapshot_interval))) {
      writer.snapshot(model.snapshots(), t);
      next_snapshot += scene.output.snapshot_interval;
      while (next_snapshot <= t + eps) next_snapshot += scene.output.snapshot_interval;
    }
  };

  // Checkpoints (output.checkpoint_interval of wall time, and at the end):
  // the loop, the writer (flushed first) and the model, between two steps.
  // One that cannot be written does not stop the run: a warning says so
  // once, and no more are tried.
  double checkpoint_interval = scene.output.checkpoint_interval_s;
  auto last_checkpoint = Clock::now();
  const auto write_loop_checkpoint = [&] {
    StateArchive cp;
    cp.put("loop.t", t);
    cp.put("loop.step", static_cast<double>(step));
    cp.put("loop.next_series", next_series);
    cp.put("loop.next_snapshot", next_snapshot);
    cp.put("loop.wall_time", wall_before + std::chrono::duration<double>(Clock::now() - wall_start).count());
    cp.put_text("loop.resumed", resumed);
    cp.put_text("scene.file", options.scene_file);
    std::string overrides;
    for (const std::string& o : options.overrides) overrides += o + "\n";
    cp.put_text("scene.overrides", overrides);
    cp.put_text("scene.resolved", scene.root.resolved_yaml());
    writer.save_state(cp);
    model.save_state(cp, "model.");
    write_checkpoint(checkpoint_file(options.output_dir), previous_checkpoint_file(options.output_dir), cp);
  };
  const auto save_checkpoint = [&] {
    try {
      write_loop_checkpoint();
    } catch (const std::exception& e) {
      std::cerr << "\nseiche: warning: no checkpoint at t = " << t << " s: " << e.what()
                << "; the run goes on without checkpoints\n";
      checkpoint_interval = 0.0;
    }
    last_checkpoint = Clock::now();
  };

  Progress progress(t_end, options.quiet, t, step);
  const long first_step = step;
  // A failure marks the run failed in /meta, flushes, and leaves as a
  // RunError (what, where, when); a failure in the time loop also puts what
  // the end-of-run analysis can say about the rows so far. A full disk may
  // refuse these writes too; the run's own error is the one to report.
  const auto record_failure = [&](const std::string& what, bool analyse) {
    progress.done();
    try {
      writer.put_text("status", "failed: " + what);
      writer.flush();
    } catch (...) {
    }
    if (!analyse) return;
    try {
      ReportingMeta meta(writer, options.quiet);
      model.finish(meta, writer.times(), writer.series());
    } catch (...) {
    }
  };
  // Runs one phase of the run; anything it throws, not only RunError, fails
  // the run that way (a library's std::exception names no place or time: the
  // phase and the step give them).
  const auto guarded = [&](const char* phase, bool analyse, const auto& body) {
    try {
      body();
    } catch (const RunError& e) {
      record_failure(e.what(), analyse);
      throw;
    } catch (const std::exception& e) {
      const std::string where = std::string(phase) + ", after step " + std::to_string(step);
      const RunError error(std::string("unexpected error: ") + e.what(), where, t);
      record_failure(error.what(), analyse);
      throw error;
    }
  };
  // A stop signal while the water settles ends the settling at its next step:
  // the half-settled water is no state to resume from, so the run then ends
  // with its scene and no row or checkpoint (`seiche resume` refuses it).
  struct StopWhileSettling {  // thrown by the settling's progress callback, caught round model.start()
    double done, total;           // s of fluid.settle_time
  };
  std::optional<StopWhileSettling> stopped_settling;
  guarded("time loop", true, [&] {
    if (!resume) {
      {
        std::optional<Progress> settling;  // made at the settling's first step, which knows its length
        // The model forgets the callback however start() ends: it refers to `settling`.
        struct Forget {
          Model& m;
          ~Forget() { m.set_start_progress({}); }
        } forget{model};
        model.set_start_progress([&](double done, double total, long steps) {
          if (!settling) settling.emplace(total, options.quiet, 0.0, 0, "settling: ");
          const bool stop = signals.received() && done < total;
          settling->update(done, steps, done >= total || stop);
          if (stop) throw StopWhileSettling{done, total};
        });
        try {
          model.start();  // settles the water (fluid.settle_time) before the first row
        } catch (const StopWhileSettling& s) {
          stopped_settling = s;
        }
      }
      if (stopped_settling) return;
      progress.restart();
      maybe_output(false);
    }
    while (t < t_end - eps && !signals.received()) {
      if (!fixed) dt = scene.common.dt_safety * model.stable_dt();
      if (!(dt > 0.0) || !std::isfinite(dt))
        throw RunError("the stable time step became " + std::to_string(dt) + " s", "time loop", t);
      const double h = std::min(dt, t_end - t);
      model.step(t, h);
      t = (t_end - (t + h) < eps) ? t_end : t + h;
      ++step;
      maybe_output(t >= t_end - eps);
      progress.update(t, step);
      if (checkpoint_interval > 0.0 &&
          std::chrono::duration<double>(Clock::now() - last_checkpoint).count() >= checkpoint_interval)
        save_checkpoint();
    }
    // The run's last state, so that an interrupted run goes on from where it
    // stopped and a completed one can be extended (`seiche resume --set time.end=`).
    if (checkpoint_interval > 0.0) save_checkpoint();
  });
  // A stopped run: its status says where, and main exits with 128 + signal.
  const auto end_interrupted = [&](int sig, const std::string& where, const std::string& held) {
    const std::string name = sig == SIGINT ? "SIGINT" : "SIGTERM";
    guarded("end of run", false, [&] {
      writer.put_text("status", "interrupted: " + name + " " + where);
      writer.flush();
    });
    throw Interrupted(sig, "interrupted by " + name + " " + where + "; " + writer.file_path() + held);
  };
  if (stopped_settling) {
    std::ostringstream where;
    where << "while the water settled, at " << stopped_settling->done
          << " s of fluid.settle_time = " << stopped_settling->total << " s, before t = 0";
    progress.done();
    end_interrupted(signals.received(), where.str(), " holds the scene and no rows, and no checkpoint was written");
  }
  const int stop_signal = signals.received();  // one arriving after the loop does not relabel a finished run
  progress.update(t, step, true);
  progress.done();
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (!options.quiet && resume)
    std::cerr << "resumed at " << resume->scalar("loop.t") << " s, step " << static_cast<long>(resume->scalar("loop.step"))
              << "\n";
  guarded("end-of-run analysis", false, [&] {
    writer.put("n_steps", static_cast<double>(step), "1");
    writer.put("wall_time_loop_s", wall_before + wall, "s");
    writer.put("wall_seconds_per_simulated_second", t > 0.0 ? (wall_before + wall) / t : 0.0, "1");
    ReportingMeta meta(writer, options.quiet);
    model.finish(meta, writer.times(), writer.series());
  });
  if (const int sig = stop_signal) {
    std::ostringstream where;
    where << "at t = " << t << " s of " << t_end << " s, step " << step;
    end_interrupted(sig, where.str(), " holds the run until then");
  }
  guarded("end of run", false, [&] {
    writer.put_text("status", "completed");
    writer.flush();
  });
  if (!options.quiet)
    std::cerr << "completed " << step - first_step << " steps to t = " << t << " s in " << clock_text(wall) << " ("
              << (wall > 0 ? (step - first_step) / wall : 0.0) << " steps/s); output " << writer.file_path() << "\n";
}

void resume_run(const std::string& dir, const std::vector<std::string>& overrides, bool quiet) {
  for (const std::string& o : overrides)
    if (o.rfind("time.end=", 0) != 0)
      throw InputError("resume: --set " + o + ": only time.end may be changed when a run is resumed");
  namespace fs = std::filesystem;
  const std::string last = checkpoint_file(dir), previous = previous_checkpoint_file(dir);
  if (!fs::exists(last) && !fs::exists(previous))
    throw InputError("resume: '" + dir + "' holds no checkpoint (checkpoint.h5): the run stopped before its first "
                     "(output.checkpoint_interval of wall time), or had output.checkpoint_interval: 0");
  StateArchive cp;
  try {
    cp = read_checkpoint(last);
  } catch (const RunError& e) {
    if (!fs::exists(previous)) throw InputError("resume: " + std::string(e.what()));
    std::cerr << "seiche: warning: " << e.what() << "; resuming from the one before it\n";
    try {
      cp = read_checkpoint(previous);
    } catch (const RunError& e2) {
      throw InputError("resume: " + std::string(e2.what()));
    }
  }
  std::string file, resolved;
  std::vector<std::string> given;
  double t = 0.0;
  try {
    file = cp.text("scene.file");
    resolved = cp.text("scene.resolved");
    std::stringstream ss(cp.text("scene.overrides"));
    for (std::string line; std::getline(ss, line);) given.push_back(line);
    t = cp.scalar("loop.t");
  } catch (const RunError& e) {
    throw InputError("resume: " + std::string(e.what()));
  }
  if (!fs::is_regular_file(file))
    throw InputError("resume: the run's scene file '" + file + "' is not there any more; resume needs it as it was");
  std::vector<std::string> all = given;
  all.insert(all.end(), overrides.begin(), overrides.end());
  Scene scene = load_scene(file, given);
  if (scene.root.resolved_yaml() != resolved)
    throw InputError("resume: the scene file '" + file + "' has changed since the run started; resume needs it as it was");
  if (!overrides.empty()) {
    scene.model.reset();  // the model built to check the file goes before the run's is built
    scene = load_scene(file, all);
  }
  if (!(scene.common.t_end > t * (1.0 + 1e-12))) {
    std::ostringstream os;
    os << "resume: the run in '" << dir << "' is at t = " << t << " s and its time.end is " << scene.common.t_end
       << " s: " << (overrides.empty() ? "it is complete; give --set time.end=T with T > t to extend it"
                                        : "give a time.end after it");
    throw InputError(os.str());
  }
  bool fixed = false;
  initial_dt(scene, fixed);
  RunOptions options;
  options.output_dir = dir;
  options.quiet = quiet;
  options.scene_file = file;
  options.overrides = all;
  options.resume = &cp;
  run_scene(scene, options);
}

}  // namespace seiche::app
