// Where the coupled step's wall time goes, by part: the water's kicks and
// drift, the structures' solves, detection, the invader blocks, and the rest
// (corrections, barriers, bookkeeping). CoupledModel::step times each phase's
// calls with `time` and the whole step with `Step`; "other" is what the whole
// step took beyond its timed parts.
#pragma once

#include <chrono>
#include <utility>

namespace seiche::coupling {

struct StepTiming {
  double fluid = 0.0;      ///< begin_step, end_step, redo_final_pass of the particle system (s)
  double structure = 0.0;  ///< solve_step and accept_step of the structures (s)
  double detection = 0.0;  ///< ContactDetector::detect, all passes (s)
  double block = 0.0;      ///< invader blocks, with their compliance calls (s)
  double other = 0.0;      ///< the rest of the step (s)

  /// Runs f and adds its wall time to `part` (one of the fields above).
  template <class F>
  static decltype(auto) time(double& part, F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    struct Add {
      double& part;
      std::chrono::steady_clock::time_point t0;
      ~Add() { part += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
    } add{part, t0};
    return std::forward<F>(f)();
  }

  /// Times one whole step: on destruction, adds to `other` what the step
  /// took beyond the parts timed within it.
  class Step {
   public:
    explicit Step(StepTiming& t) : t_(t), parts0_(t.parts()), t0_(std::chrono::steady_clock::now()) {}
    ~Step() {
      const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
      t_.other += whole - (t_.parts() - parts0_);
    }
    Step(const Step&) = delete;
    Step& operator=(const Step&) = delete;

   private:
    StepTiming& t_;
    double parts0_;
    std::chrono::steady_clock::time_point t0_;
  };

 private:
  double parts() const { return fluid + structure + detection + block; }
};

}  // namespace seiche::coupling
