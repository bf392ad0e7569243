#include "study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "case_loader.hpp"
#include "checkpoint_file.hpp"
#include "drive_signal.hpp"
#include "parallel_for.hpp"
#include "peak_search.hpp"
#include "run_driver.hpp"
#include "simulation_error.hpp"
#include "study_jobs.hpp"
#include "study_ranks.hpp"
#include "study_session.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

// Where a point starts: fresh (empty key) or from a finished point's end state, read only
// when a point that continues from it actually runs.
struct StudyExecution::ChainLink {
  std::string key;
  std::optional<ContinuationState> state;
};

StudyExecution::StudyExecution(const StudyPlan& plan, PointStore& store, long stopAfterRuns,
                               int startThreads)
    : plan_(plan), store_(store), stopAfterRuns_(stopAfterRuns), startThreads_(startThreads) {}

JobResult StudyExecution::runJob(const Job& job) {
  const auto begin = std::chrono::steady_clock::now();
  JobResult result =
      sweepsPoints(plan_.kind) && !plan_.refinePeaks ? runSweep(job) : runPeakSearch(job);
  result.busySeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

JobResult StudyExecution::runSweep(const Job& job) {
  JobResult result;
  ChainLink link;
  for (const double x : job.xs) {
    StudyPointRecord& r = result.points.emplace_back();
    r.curve = job.curve;
    r.direction = job.direction;
    r.role = "sweep";
    r.x = x;
    r.frequency = pointFrequency(plan_, x);
    r.start = job.start;
    std::optional<ChainLink> next;
    try {
      next = evaluate(r, plan_.continuation ? link : ChainLink{});
    } catch (const RunStopped&) {
      result.points.pop_back();
      result.stopped = true;
      return result;
    }
    if (!next) {
      result.points.pop_back();
      continue;
    }
    link = std::move(*next);
  }
  return result;
}

namespace {

// One start of a peak search's point at frequency f (a frequency response's x is f).
StudyPointRecord peakSearchRecord(const StudyPlan& plan, const Job& job, double f, int start) {
  StudyPointRecord r;
  r.curve = job.curve;
  r.direction = job.direction;
  r.x = plan.kind == StudyKind::PeakOverFrequency ? job.xs.front() : f;
  r.frequency = f;
  r.start = start;
  return r;
}

// The link of a start's chain (frequency -> its end state there) nearest f: where a point at
// f continues from.
template <class Link>
Link nearestLink(const std::vector<std::pair<double, Link>>& chain, double f) {
  return std::min_element(chain.begin(), chain.end(), [f](const auto& a, const auto& b) {
           return std::abs(a.first - f) < std::abs(b.first - f);
         })->second;
}

// The peak the search found; pooled: each frequency's starts pooled (failed: the search is void).
StudyPeak foundPeak(const Job& job, const PeakSearchResult& found, bool failed,
                    const std::vector<std::pair<double, PointOutcome>>& pooled) {
  StudyPeak peak;
  peak.curve = job.curve;
  peak.direction = job.direction;
  peak.x = job.xs.size() == 1 ? job.xs.front() : found.frequency;
  peak.found = !failed;
  peak.frequency = found.frequency;
  peak.frequencyLow = found.bracketLow;
  peak.frequencyHigh = found.bracketHigh;
  peak.rms = found.value;
  peak.bracketed = found.bracketed;
  peak.candidates = found.candidates;
  peak.widened = found.widened;
  peak.runnerUp = found.runnerUp;
  peak.evaluations = found.evaluations;
  for (const auto& [f, o] : pooled) {
    if (failed || f != found.frequency) continue;
    peak.converged = o.converged;
    peak.multistable = o.multistable;
  }
  return peak;
}

}  // namespace

// A peak study's search at one x, or a frequency response's curve with its peak refined: its
// grid (job.xs, in sweep order) is the coarse pass, each start chained along it as a sweep
// chains it (the same points, the same keys), and a failed grid point ends the refinement,
// not the grid.
JobResult StudyExecution::runPeakSearch(const Job& job) {
  JobResult result;
  std::vector<StudyPointRecord>& records = result.points;
  const bool curveOfResponse = plan_.kind != StudyKind::PeakOverFrequency;
  std::vector<double> coarse = curveOfResponse ? job.xs : plan_.frequency.coarse;
  if (!curveOfResponse && job.direction == SweepDirection::Down) {
    std::reverse(coarse.begin(), coarse.end());
  }
  // Each start keeps its own chain: frequency -> its end state there.
  std::vector<std::vector<std::pair<double, ChainLink>>> evaluated(plan_.steadyState.starts);
  std::vector<std::pair<double, PointOutcome>> pooled;  // frequency, its starts pooled
  bool failed = false;
  std::vector<int> evaluationOf;  // of each record: which call of the search made it
  int calls = 0;
  const auto response = [&](double f) {
    // A void search runs nothing more, but a response's grid is run whole.
    const bool onGrid = curveOfResponse && calls < static_cast<int>(coarse.size());
    if (failed && !onGrid) return Interval{};
    const int call = calls++;
    // The starts are independent chains: they run side by side on the threads this job has
    // to itself, and are taken in order after (the same records whatever the thread count).
    std::vector<StudyPointRecord> runs(static_cast<std::size_t>(plan_.steadyState.starts));
    std::vector<char> ran(runs.size(), 0);
    parallelFor(static_cast<int>(runs.size()), startThreads_, [&](int j) {
      const std::size_t s = static_cast<std::size_t>(j);
      runs[s] = peakSearchRecord(plan_, job, f, j);
      // Continue from the nearest frequency this start has done (the previous one).
      std::vector<std::pair<double, ChainLink>>& chain = evaluated[s];
      const ChainLink from = plan_.continuation && !chain.empty() ? nearestLink(chain, f) : ChainLink{};
      std::optional<ChainLink> end = evaluate(runs[s], from);
      if (!end) return;  // a deterministic scene runs one start
      chain.emplace_back(f, std::move(*end));
      ran[s] = 1;
    });
    std::vector<PointOutcome> starts;
    bool thisFailed = false;
    for (std::size_t j = 0; j < runs.size() && ran[j]; ++j) {
      thisFailed = thisFailed || runs[j].outcome.failed();
      starts.push_back(runs[j].outcome);
      // A response's grid is known before the search ends (a stopped study reports it so).
      if (curveOfResponse) runs[j].role = onGrid ? "sweep" : "refine";
      records.push_back(std::move(runs[j]));
      evaluationOf.push_back(call);
    }
    failed = failed || thisFailed;
    if (thisFailed) return Interval{};
    pooled.emplace_back(f, pooledOutcome(starts));
    return pooled.back().second.rms;
  };
  PeakSearchResult found;
  try {
    found = findPeak(coarse, plan_.frequency.tolerance, response, plan_.frequency.start);
  } catch (const RunStopped&) {  // the points so far are kept; the search is not done
    result.stopped = true;
    return result;
  }
  if (!curveOfResponse) {
    for (std::size_t k = 0; k < records.size(); ++k) {
      records[k].role = evaluationOf[k] < found.coarseEvaluations ? "coarse" : "refine";
    }
  }
  result.peaks.push_back(foundPeak(job, found, failed, pooled));
  return result;
}

namespace {

// The case of one start of a point: start k > 0 on particles.seed + k, and a random drive's
// signal on excitation.random.seed + k (a start is another realization of the drive too).
// A random signal lasts the longest the steady-state rule may run without repeating.
LoadedCase startCase(const StudyPlan& plan, const StudyPointRecord& record) {
  const StudyCurve& curve = plan.curves[record.curve];
  json document = pointCase(plan, curve, record.x, record.frequency);
  const bool random = document.contains("excitation") &&
                      document["excitation"].value("signal", "harmonic") == "random";
  if (record.start > 0) {
    json& particles = document["particles"];
    particles["seed"] = particles.value("seed", 1) + record.start;
    if (random) {
      json& signal = document["excitation"]["random"];
      signal["seed"] = signal.value("seed", 1) + record.start;
    }
  }
  LoadedCase loaded = resolveCase(document, plan.source + " (curve '" + curve.label + "')");
  RandomDrive& drive = loaded.scene.excitation.random;
  if (random) {
    drive.period =
        randomSignalPeriod(std::max(loaded.scene.time.duration, plan.steadyState.maxTime));
  }
  return loaded;
}

// The checkpoint a point's earlier run left at path, when there is a sound one of this key.
std::optional<CheckpointFile> resumableCheckpoint(const std::optional<std::string>& path,
                                                  const std::string& key) {
  if (!path || !fs::exists(*path)) return std::nullopt;
  try {
    return readCheckpointFor(*path, key);
  } catch (const CheckpointError& e) {  // a damaged one: the point starts again
    std::cerr << "granudamp: " << e.what() << "\n";
  }
  return std::nullopt;
}

// A point's run stops once `stop` is set; with a path, it checkpoints there at the case's
// interval and on the stop (without: a rank of an MPI job other than 0, whose points in flight
// start again).
RunCheckpoints pointCheckpoints(const LoadedCase& loaded, const std::string& key,
                                const std::optional<std::string>& path,
                                const std::optional<CheckpointFile>& resumed,
                                const std::atomic<bool>* stop) {
  RunCheckpoints checkpoints;
  checkpoints.stop = stop;
  checkpoints.write = [](const std::vector<unsigned char>&) {};  // nowhere to keep it
  if (!path) return checkpoints;
  checkpoints.intervalSteps = checkpointIntervalSteps(loaded);
  checkpoints.write = [&path, key](const std::vector<unsigned char>& state) {
    writeCheckpoint(*path, CheckpointFile{checkpointCode(), key, json::object(), state});
  };
  if (resumed) checkpoints.resume = resumed->runState;
  return checkpoints;
}

}  // namespace

// Runs one start of a point (or reuses its file) and returns where the next point may start.
std::optional<StudyExecution::ChainLink> StudyExecution::evaluate(StudyPointRecord& record,
                                                                  ChainLink start) {
  const LoadedCase loaded = startCase(plan_, record);
  const int starts = independentStarts(plan_, loaded);
  if (record.start >= starts) return std::nullopt;
  // Without particles the closed-form steady state is a better start than any neighbour; a
  // free decay starts from its own settled bed.
  if (startsOnClosedForm(loaded.scene) || loaded.scene.excitation.mode == ExcitationMode::Free) {
    start = ChainLink{};
  }
  const SteadyStateSettings settings = perStartSettings(plan_.steadyState, starts);
  const std::string key = pointKey(loaded.resolved, settings, start.key);
  if (std::optional<PointOutcome> cached = store_.finished(key)) {
    record.outcome = std::move(*cached);
    record.reused = true;
    store_.done(key, record.outcome, nullptr, describe(record), true);
    return ChainLink{key, std::nullopt};
  }
  if (stop_ && *stop_) throw RunStopped("stopped before the point started");
  if (!start.key.empty() && !start.state) {
    start.state = ContinuationState::fromBytes(store_.endState(start.key));
  }
  PointOutcome outcome;
  ChainLink next;
  std::vector<unsigned char> endBytes;
  const std::optional<std::string> checkpointPath = store_.checkpointPath(key);
  const std::optional<CheckpointFile> resumed = resumableCheckpoint(checkpointPath, key);
  const RunCheckpoints checkpoints = pointCheckpoints(loaded, key, checkpointPath, resumed, stop_);
  try {
    const SteadyRun run = runSteadyState(loaded.scene, settings,
                                         start.state ? &*start.state : nullptr, &checkpoints);
    outcome = measuredOutcome(run, loaded);
    endBytes = run.end.toBytes();
    next = ChainLink{key, run.end};
  } catch (const SimulationError& e) {
    outcome = failedOutcome(e.what());
  } catch (const std::invalid_argument& e) {  // e.g. placement: the particles do not fit
    outcome = failedOutcome(e.what());
  }
  outcome.key = key;
  outcome.continuedFrom = start.key;
  record.outcome = outcome;
  store_.done(key, outcome, endBytes.empty() ? nullptr : &endBytes,
              describe(record) + (resumed ? " (resumed from its checkpoint)" : ""), false);
  if (checkpointPath) fs::remove(*checkpointPath);  // the point file holds it all now
  if (stopAfterRuns_ > 0 && ++ranHere_ >= stopAfterRuns_) {
    std::fflush(stderr);
    std::_Exit(3);  // the test hook: as abrupt as a kill
  }
  return next;
}

std::string StudyExecution::describe(const StudyPointRecord& r) const {
  std::string text = "'" + plan_.curves[r.curve].label + "'";
  if (plan_.directions.size() > 1) text += std::string(" ") + directionName(r.direction);
  if (plan_.steadyState.starts > 1) text += " start " + std::to_string(r.start + 1);
  if (!sweepsFrequency(plan_.kind)) {
    text += ", " + plan_.xKey + " = " + formatValue(r.x, 4);
  }
  text += plan_.kind == StudyKind::Sweep ? std::string(": ")
                                         : ", f = " + formatValue(r.frequency, 5) + " Hz: ";
  const PointOutcome& o = r.outcome;
  if (o.failed()) return text + "FAILED: " + *o.error;
  if (o.decay) {
    const DecayAnalysis& d = *o.decay;
    text += "decay of " + std::to_string(d.peakTime.size()) + " peaks";
    if (!d.equivalentDampingRatio.empty()) {
      const auto [lo, hi] =
          std::minmax_element(d.equivalentDampingRatio.begin(), d.equivalentDampingRatio.end());
      text += ", zeta " + formatValue(*lo, 3) + " to " + formatValue(*hi, 3);
    }
    if (std::isfinite(d.stickAmplitude)) {
      text += ", the bed sticks below " + formatValue(1e3 * d.stickAmplitude, 3) + " mm";
    }
    return text + " (" + formatValue(o.wallSeconds, 3) + " s wall)";
  }
  if (o.damper) {
    const DamperResponse& d = *o.damper;
    return text + "m_eff / m_bed " + formatValue(d.effectiveMass.value / d.bedMass, 3) + " +- " +
           formatValue(d.effectiveMass.halfWidth() / d.bedMass, 2) + ", c_eff " +
           formatValue(d.effectiveDamping.value, 3) + " +- " +
           formatValue(d.effectiveDamping.halfWidth(), 2) + " N s/m, " +
           (o.converged ? "precise after " : "NOT precise after ") +
           formatValue(o.excitedTime, 3) + " s (" + formatValue(o.wallSeconds, 3) + " s wall)";
  }
  text += "rms " + formatValue(1e3 * o.rms.value, 4) + " mm +- " +
          formatFixed(100.0 * o.rms.relativeHalfWidth(), 1) + "%, " +
          (o.converged ? "precise after " : "NOT precise after ") +
          formatValue(o.excitedTime, 3) + " s (" + formatValue(o.wallSeconds, 3) + " s wall)";
  return text;
}

StudyOutcome runStudy(const StudyPlan& plan, const StudyOptions& options) {
  if (options.ranks && options.ranks->size() > 1) return runStudyOverRanks(plan, options);
  StudySession session(plan, options);
  const std::vector<int>& order = session.order();
  std::vector<JobResult> results(session.jobs().size());
  parallelFor(static_cast<int>(order.size()), options.jobs, [&](int slot) {
    results[order[slot]] = session.execution().runJob(session.jobs()[order[slot]]);
  });
  RankLoad self;
  self.host = hostName();
  self.threads = options.jobs;
  return session.finish(std::move(results), {self});
}

}  // namespace granudamp
