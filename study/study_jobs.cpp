#include "study_jobs.hpp"

#include <algorithm>
#include <numeric>

#include "case_loader.hpp"
#include "number_format.hpp"
#include "peak_search.hpp"

namespace granudamp {

using nlohmann::json;

namespace {
// A curve's first point, resolved: what its particle count and starts are judged by.
LoadedCase firstPoint(const StudyPlan& plan, int curve) {
  return resolveCase(
      pointCase(plan, plan.curves[curve], plan.xValues.front(),
                pointFrequency(plan, plan.xValues.front())),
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
      if (plan.refinePeaks) {  // the curve's grid, then its peak: every start in one job
        jobs.push_back(Job{c, d, xs, particles * static_cast<double>(xs.size()) * starts});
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
  // A search from a bracket of two coarse spacings.
  const auto searched = [&plan](const std::vector<double>& coarse) {
    return static_cast<int>(coarse.size()) +
           refinementEvaluations((coarse.back() - coarse.front()) * 2.0 /
                                     static_cast<double>(coarse.size() - 1),
                                 plan.frequency.tolerance);
  };
  const int perCurve = !sweepsPoints(plan.kind)
                           ? static_cast<int>(plan.xValues.size()) * searched(plan.frequency.coarse)
                       : plan.refinePeaks && plan.xValues.size() > 1
                           ? searched(plan.xValues)
                           : static_cast<int>(plan.xValues.size());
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
    r.outcome = pooledOutcome(outcomes);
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

}  // namespace granudamp
