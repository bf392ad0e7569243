#include "study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "case_loader.hpp"
#include "checkpoint_file.hpp"
#include "code_version.hpp"
#include "parallel_for.hpp"
#include "peak_search.hpp"
#include "progress.hpp"
#include "run_driver.hpp"
#include "simulation_error.hpp"
#include "stop_signals.hpp"
#include "study_jobs.hpp"
#include "study_ranks.hpp"
#include "study_schema.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

std::string contentKey(const json& identity) {
  const std::string text = json{{"identity", identity}, {"code", GRANUDAMP_CODE_VERSION}}.dump();
  const std::uint64_t hash = fnv1a(text.data(), text.size());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

int independentStarts(const StudyPlan& plan, const LoadedCase& point) {
  return point.derived.particleCount > 0 ? plan.steadyState.starts : 1;
}

SteadyStateSettings perStartSettings(const SteadyStateSettings& study, int starts) {
  SteadyStateSettings one = study;
  one.precision = std::min(0.5, study.precision * std::sqrt(static_cast<double>(starts)));
  one.starts = 1;
  return one;
}

std::string pointKey(const json& resolvedCase, const SteadyStateSettings& s,
                     const std::string& startKey) {
  return contentKey({{"case", resolvedCase},
                     {"steady_state", steadyStateJson(s)},
                     {"start", startKey}});
}

std::string studyFingerprint(const StudyPlan& plan) {
  return contentKey({{"study", plan.resolved}, {"base", plan.baseCase}});
}

// Where a point starts: fresh (empty key) or from a finished point's end state, read only
// when a point that continues from it actually runs.
struct StudyExecution::ChainLink {
  std::string key;
  std::optional<ContinuationState> state;
};

DirectoryStore::DirectoryStore(const std::string& outDir, Progress& progress)
    : points_(fs::path(outDir) / "points"), progress_(progress) {}

std::optional<PointOutcome> DirectoryStore::finished(const std::string& key) {
  if (!points_.hasState(key)) return std::nullopt;
  if (std::optional<json> cached = points_.record(key)) {
    try {
      return cached->get<PointOutcome>();
    } catch (const json::exception&) {
    }
  }
  return std::nullopt;  // an unreadable or foreign point file is run again (and rewritten)
}

std::vector<unsigned char> DirectoryStore::endState(const std::string& key) {
  std::vector<unsigned char> bytes = points_.state(key);
  try {
    (void)ContinuationState::fromBytes(bytes);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(points_.statePath(key).string() + ": " + e.what() +
                             "; delete it and its .json to run that point again");
  }
  return bytes;
}

void DirectoryStore::done(const std::string& key, const PointOutcome& outcome,
                          const std::vector<unsigned char>* endState,
                          const std::string& description, bool reused) {
  if (!reused && !outcome.failed()) {
    // The state first: a point file promises that its state is there.
    if (endState) points_.writeState(key, *endState);
    points_.writeRecord(key, outcome);
  }
  ++(reused ? reused_ : ran_);
  progress_.pointDone(description, reused);
}

StudyExecution::StudyExecution(const StudyPlan& plan, PointStore& store, long stopAfterRuns,
                               int startThreads)
    : plan_(plan), store_(store), stopAfterRuns_(stopAfterRuns), startThreads_(startThreads) {}

JobResult StudyExecution::runJob(const Job& job) {
  const auto begin = std::chrono::steady_clock::now();
  JobResult result =
      plan_.kind == StudyKind::FrequencyResponse ? runSweep(job) : runPeakSearch(job);
  result.busySeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

JobResult StudyExecution::runSweep(const Job& job) {
  JobResult result;
  ChainLink link;
  for (const double f : job.xs) {
    StudyPointRecord& r = result.points.emplace_back();
    r.curve = job.curve;
    r.direction = job.direction;
    r.role = "sweep";
    r.x = r.frequency = f;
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

JobResult StudyExecution::runPeakSearch(const Job& job) {
  JobResult result;
  std::vector<StudyPointRecord>& records = result.points;
  std::vector<double> coarse = plan_.frequency.coarse;
  if (job.direction == SweepDirection::Down) std::reverse(coarse.begin(), coarse.end());
  // Each start keeps its own chain: frequency -> its end state there.
  std::vector<std::vector<std::pair<double, ChainLink>>> evaluated(plan_.steadyState.starts);
  std::vector<std::pair<double, PointOutcome>> pooled;  // frequency, its starts pooled
  bool failed = false;
  std::vector<int> evaluationOf;  // of each record: which call of the search made it
  int calls = 0;
  const auto response = [&](double f) {
    if (failed) return IntervalValue{};  // the search is already void; run nothing more
    const int call = calls++;
    // The starts are independent chains: they run side by side on the threads this job has
    // to itself, and are taken in order after (the same records whatever the thread count).
    std::vector<StudyPointRecord> runs(static_cast<std::size_t>(plan_.steadyState.starts));
    std::vector<char> ran(runs.size(), 0);
    parallelFor(static_cast<int>(runs.size()), startThreads_, [&](int j) {
      StudyPointRecord& r = runs[static_cast<std::size_t>(j)];
      r.curve = job.curve;
      r.direction = job.direction;
      r.x = job.xs.front();
      r.frequency = f;
      r.start = j;
      // Continue from the nearest frequency this start has done (the previous one).
      std::vector<std::pair<double, ChainLink>>& chain = evaluated[static_cast<std::size_t>(j)];
      ChainLink from;
      if (plan_.continuation && !chain.empty()) {
        from = std::min_element(chain.begin(), chain.end(), [f](const auto& a, const auto& b) {
                 return std::abs(a.first - f) < std::abs(b.first - f);
               })->second;
      }
      std::optional<ChainLink> end = evaluate(r, from);
      if (!end) return;  // a deterministic scene runs one start
      chain.emplace_back(f, std::move(*end));
      ran[static_cast<std::size_t>(j)] = 1;
    });
    std::vector<PointOutcome> starts;
    for (std::size_t j = 0; j < runs.size() && ran[j]; ++j) {
      failed = failed || runs[j].outcome.failed();
      starts.push_back(runs[j].outcome);
      records.push_back(std::move(runs[j]));
      evaluationOf.push_back(call);
    }
    if (failed) return IntervalValue{};
    pooled.emplace_back(f, pooledOutcome(starts, plan_.steadyState.confidence));
    const PointOutcome& o = pooled.back().second;
    return IntervalValue{o.rmsDisplacement, o.rmsCiLow, o.rmsCiHigh};
  };
  PeakSearchResult found;
  try {
    found = findPeak(coarse, plan_.frequency.tolerance, response, plan_.frequency.start);
  } catch (const RunStopped&) {  // the points so far are kept; the search is not done
    result.stopped = true;
    return result;
  }
  for (std::size_t k = 0; k < records.size(); ++k) {
    records[k].role = evaluationOf[k] < found.coarseEvaluations ? "coarse" : "refine";
  }
  StudyPeak& peak = result.peaks.emplace_back();
  peak.curve = job.curve;
  peak.direction = job.direction;
  peak.x = job.xs.front();
  peak.found = !failed;
  peak.frequency = found.frequency;
  peak.frequencyLow = found.bracketLow;
  peak.frequencyHigh = found.bracketHigh;
  peak.rms = found.value;
  peak.rmsCiLow = found.valueLow;
  peak.rmsCiHigh = found.valueHigh;
  peak.bracketed = found.bracketed;
  peak.candidates = found.candidates;
  peak.widened = found.widened;
  peak.evaluations = found.evaluations;
  for (const auto& [f, o] : pooled) {
    if (failed || f != found.frequency) continue;
    peak.converged = o.converged;
    peak.multistable = o.multistable;
  }
  return result;
}

// Runs one start of a point (or reuses its file) and returns where the next point may start.
std::optional<StudyExecution::ChainLink> StudyExecution::evaluate(StudyPointRecord& record,
                                                                  ChainLink start) {
  const StudyCurve& curve = plan_.curves[record.curve];
  json document = pointCase(plan_, curve, record.x, record.frequency);
  if (record.start > 0) {
    json& particles = document["particles"];
    particles["seed"] = particles.value("seed", 1) + record.start;
  }
  const LoadedCase loaded =
      resolveCase(document, plan_.source + " (curve '" + curve.label + "')");
  const int starts = independentStarts(plan_, loaded);
  if (record.start >= starts) return std::nullopt;
  // Without particles the closed-form steady state is a better start than any neighbour.
  if (startsOnClosedForm(loaded.scene)) start = ChainLink{};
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
  std::optional<CheckpointFile> resumed;
  if (checkpointPath && fs::exists(*checkpointPath)) {
    try {
      resumed = readCheckpointFor(*checkpointPath, key);
    } catch (const CheckpointError& e) {  // a damaged one: the point starts again
      std::cerr << "granudamp: " << e.what() << "\n";
    }
  }
  RunCheckpoints checkpoints;
  checkpoints.intervalSteps = checkpointIntervalSteps(loaded);
  checkpoints.stop = stop_;
  checkpoints.write = [&](const std::vector<unsigned char>& state) {
    writeCheckpoint(*checkpointPath, CheckpointFile{checkpointCode(), key, json::object(), state});
  };
  if (resumed) checkpoints.resume = resumed->runState;
  try {
    const SteadyRun run = runSteadyState(loaded.scene, settings,
                                         start.state ? &*start.state : nullptr,
                                         checkpointPath ? &checkpoints : nullptr);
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
  if (plan_.kind == StudyKind::PeakOverFrequency) {
    text += ", " + plan_.xKey + " = " + formatValue(r.x, 4);
  }
  text += ", f = " + formatValue(r.frequency, 5) + " Hz: ";
  const PointOutcome& o = r.outcome;
  if (o.failed()) return text + "FAILED: " + *o.error;
  text += "rms " + formatValue(1e3 * o.rmsDisplacement, 4) + " mm +- " +
          formatFixed(100.0 * o.rmsCiRel, 1) + "%, " +
          (o.converged ? "precise after " : "NOT precise after ") +
          formatValue(o.excitedTime, 3) + " s (" + formatValue(o.wallSeconds, 3) + " s wall)";
  return text;
}

namespace {
// A curve's first point, resolved: what its particle count and starts are judged by.
LoadedCase firstPoint(const StudyPlan& plan, int curve) {
  return resolveCase(
      pointCase(plan, plan.curves[curve], plan.xValues.front(),
                plan.kind == StudyKind::PeakOverFrequency ? plan.frequency.coarse.front()
                                                          : plan.xValues.front()),
      plan.source);
}
}  // namespace

std::vector<Job> planJobs(const StudyPlan& plan) {
  std::vector<Job> jobs;
  for (int c = 0; c < static_cast<int>(plan.curves.size()); ++c) {
    const LoadedCase first = firstPoint(plan, c);
    const double particles = 10.0 + first.derived.particleCount;
    const int starts = independentStarts(plan, first);
    for (const SweepDirection d : plan.directions) {
      std::vector<double> xs = plan.xValues;
      if (d == SweepDirection::Down) std::reverse(xs.begin(), xs.end());
      if (plan.kind == StudyKind::PeakOverFrequency) {
        const double cost =
            particles * static_cast<double>(plan.frequency.coarse.size()) * starts;
        for (const double x : xs) jobs.push_back(Job{c, d, {x}, cost});
        continue;
      }
      // The starts of a sweep are chains of their own, run side by side.
      for (int j = 0; j < starts; ++j) {
        if (plan.continuation) {
          jobs.push_back(Job{c, d, xs, particles * static_cast<double>(xs.size()), j});
        } else {
          for (const double f : xs) jobs.push_back(Job{c, d, {f}, particles, j});
        }
      }
    }
  }
  return jobs;
}

int expectedRuns(const StudyPlan& plan) {
  const int perCurve =
      plan.kind == StudyKind::FrequencyResponse
          ? static_cast<int>(plan.xValues.size())
          : static_cast<int>(plan.xValues.size()) *
                (static_cast<int>(plan.frequency.coarse.size()) +
                 refinementEvaluations(
                     (plan.frequency.coarse.back() - plan.frequency.coarse.front()) * 2.0 /
                         static_cast<double>(plan.frequency.coarse.size() - 1),
                     plan.frequency.tolerance));
  int runs = 0;  // a point of S starts is S runs
  for (int c = 0; c < static_cast<int>(plan.curves.size()); ++c) {
    runs += perCurve * static_cast<int>(plan.directions.size()) *
            independentStarts(plan, firstPoint(plan, c));
  }
  return runs;
}

std::vector<int> jobOrder(const std::vector<Job>& jobs) {
  std::vector<int> order(jobs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return jobs[a].cost > jobs[b].cost; });
  return order;
}

StudyOutcome assembleOutcome(const StudyPlan& plan, std::vector<JobResult> results,
                             const DirectoryStore& store, std::vector<RankLoad> ranks,
                             std::chrono::steady_clock::time_point begin) {
  StudyOutcome outcome;
  // The starts of each point, in start order, by where the point's first start was seen.
  std::vector<std::vector<StudyPointRecord>> starts;
  for (JobResult& job : results) {
    RankLoad& load = ranks.at(job.rank);
    ++load.jobs;
    load.points += static_cast<int>(job.points.size());
    load.busySeconds += job.busySeconds;
    for (StudyPointRecord& r : job.points) {
      if (!r.reused && !r.outcome.failed()) {
        outcome.time.settle += r.outcome.settleWallSeconds;
        outcome.time.warmup += r.outcome.warmupWallSeconds;
        outcome.time.measured += r.outcome.measuredWallSeconds;
      }
      const auto same = std::find_if(starts.begin(), starts.end(), [&](const auto& point) {
        const StudyPointRecord& p = point.front();
        return p.curve == r.curve && p.direction == r.direction && p.x == r.x &&
               p.frequency == r.frequency;
      });
      (same == starts.end() ? starts.emplace_back() : *same).push_back(std::move(r));
    }
    for (const StudyPeak& p : job.peaks) outcome.peaks.push_back(p);
  }
  for (std::vector<StudyPointRecord>& point : starts) {
    std::sort(point.begin(), point.end(),
              [](const auto& a, const auto& b) { return a.start < b.start; });
    std::vector<PointOutcome> outcomes;
    bool reused = true;
    for (const StudyPointRecord& r : point) {
      outcomes.push_back(r.outcome);
      reused = reused && r.reused;
    }
    StudyPointRecord& r = outcome.points.emplace_back(std::move(point.front()));
    r.start = 0;
    r.reused = reused;
    r.outcome = pooledOutcome(outcomes, plan.steadyState.confidence);
    if (r.outcome.failed()) {
      outcome.failures.push_back("curve '" + plan.curves[r.curve].label + "', " + plan.xKey +
                                 " = " + formatValue(r.x) + ", f = " +
                                 formatValue(r.frequency) + " Hz: " + *r.outcome.error);
    }
  }
  outcome.ran = store.ran();
  outcome.reused = store.reused();
  outcome.ranks = std::move(ranks);
  outcome.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  for (const RankLoad& r : outcome.ranks) outcome.time.cores += r.threads * outcome.wallSeconds;
  return outcome;
}

std::string hostName() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return host;
}

std::vector<const StudyPointRecord*> sortedPoints(const StudyOutcome& outcome, int curve,
                                                  SweepDirection direction) {
  std::vector<const StudyPointRecord*> points;
  for (const StudyPointRecord& r : outcome.points) {
    if (r.curve == curve && r.direction == direction) points.push_back(&r);
  }
  std::sort(points.begin(), points.end(),
            [](const auto* a, const auto* b) { return a->x < b->x; });
  return points;
}

int widenedPeaks(const StudyOutcome& outcome) {
  return static_cast<int>(std::count_if(outcome.peaks.begin(), outcome.peaks.end(),
                                        [](const StudyPeak& p) { return p.widened; }));
}

std::vector<StudyPeak> sortedPeaks(const StudyOutcome& outcome, int curve,
                                   SweepDirection direction) {
  std::vector<StudyPeak> peaks;
  for (const StudyPeak& p : outcome.peaks) {
    if (p.curve == curve && p.direction == direction) peaks.push_back(p);
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const StudyPeak& a, const StudyPeak& b) { return a.x < b.x; });
  return peaks;
}

StudyOutcome runStudy(const StudyPlan& plan, const StudyOptions& options) {
  if (options.ranks && options.ranks->size() > 1) return runStudyOverRanks(plan, options);
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<Job> jobs = planJobs(plan);
  Progress progress(expectedRuns(plan), options.progressBar);
  DirectoryStore store(options.outDir, progress);
  // Threads the jobs leave idle (a design's one peak search) go to each search's starts.
  const int startThreads = plan.kind == StudyKind::PeakOverFrequency
                               ? std::max(1, options.jobs / std::max(1, static_cast<int>(jobs.size())))
                               : 1;
  StudyExecution execution(plan, store, options.stopAfterRuns, startThreads);
  const StopSignals signals;
  execution.stopOn(&StopSignals::requested());
  const std::vector<int> order = jobOrder(jobs);
  std::vector<JobResult> results(jobs.size());
  try {
    parallelFor(static_cast<int>(order.size()), options.jobs, [&](int slot) {
      results[order[slot]] = execution.runJob(jobs[order[slot]]);
    });
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  RankLoad self;
  self.host = hostName();
  self.threads = options.jobs;
  const bool stopped = std::any_of(results.begin(), results.end(),
                                   [](const JobResult& r) { return r.stopped; });
  StudyOutcome outcome = assembleOutcome(plan, std::move(results), store, {self}, begin);
  if (stopped) outcome.stoppedBy = StopSignals::signal();
  return outcome;
}

}  // namespace granudamp
