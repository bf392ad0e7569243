// Studies over MPI ranks: CMake builds this file when MPI is found (study_ranks_single.cpp
// otherwise).
#include "study_ranks.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "case_loader.hpp"
#include "study_jobs.hpp"
#include "launch_environment.hpp"

#include <mpi.h>

namespace granudamp {

using nlohmann::json;

// What a job's result is made of, for the messages (found by ADL in this namespace).
NLOHMANN_JSON_SERIALIZE_ENUM(SweepDirection, {{SweepDirection::Up, "up"}, {SweepDirection::Down, "down"}})
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StudyPointRecord, curve, direction, role, x, frequency, start,
                                   outcome, reused)
// (A peak's interval has the finite dof of its points: JSON has no infinity.)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Interval, value, low, high, confidence, dof)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StudyPeak, curve, direction, x, found, frequency, rms,
                                   frequencyLow, frequencyHigh, bracketed,
                                   converged, multistable, evaluations, candidates, widened)

namespace {

// MPI_THREAD_SERIALIZED: one thread of a rank in MPI at a time. While the study runs, waits
// poll with a short sleep instead of blocking, because a blocked OpenMPI call spins a core the
// simulations need (the collectives at the start are short and block).
std::mutex mpiLock;
constexpr auto kPollInterval = std::chrono::milliseconds(2);
constexpr int kRequestTag = 1;  // to rank 0
constexpr int kReplyTag = 100;  // + the asking thread's index, to a rank's thread

void waitFor(MPI_Request& request) {
  for (;;) {
    int done = 0;
    {
      const std::lock_guard lock(mpiLock);
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    }
    if (done) return;
    std::this_thread::sleep_for(kPollInterval);
  }
}

void send(const json& message, int destination, int tag) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(message);
  MPI_Request request;
  {
    const std::lock_guard lock(mpiLock);
    MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
              MPI_COMM_WORLD, &request);
  }
  waitFor(request);
}

struct Message {
  int source = 0;
  json body;
};

std::optional<Message> tryReceive(int source, int tag) {
  const std::lock_guard lock(mpiLock);
  int arrived = 0;
  MPI_Message handle;
  MPI_Status status;
  MPI_Improbe(source, tag, MPI_COMM_WORLD, &arrived, &handle, &status);
  if (!arrived) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(count));
  MPI_Mrecv(bytes.data(), count, MPI_BYTE, &handle, MPI_STATUS_IGNORE);
  return Message{status.MPI_SOURCE, json::from_cbor(bytes)};
}

Message receive(int source, int tag) {
  for (;;) {
    if (std::optional<Message> m = tryReceive(source, tag)) return std::move(*m);
    std::this_thread::sleep_for(kPollInterval);
  }
}

// CBOR carries doubles as their 8 bytes: the points reach rank 0 bit for bit.
json resultJson(const JobResult& result) {
  return {{"points", result.points}, {"peaks", result.peaks}, {"busy_seconds", result.busySeconds}};
}

JobResult resultFrom(const json& j) {
  JobResult result;
  j.at("points").get_to(result.points);
  j.at("peaks").get_to(result.peaks);
  result.busySeconds = j.at("busy_seconds");
  return result;
}

json bytesJson(const std::vector<unsigned char>& bytes) {
  return json::binary(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
}

// The index of this thread among its rank's, which picks the tag its replies come with.
thread_local int threadIndex = 0;

json callPrimary(json request) {
  request["thread"] = threadIndex;
  send(request, 0, kRequestTag);
  return receive(0, kReplyTag + threadIndex).body;
}

// A worker rank's view of rank 0's DIR/points.
class PrimaryStore final : public PointStore {
 public:
  std::optional<PointOutcome> finished(const std::string& key) override {
    const json reply = callPrimary({{"op", "finished"}, {"key", key}});
    if (reply.contains("error")) throw std::runtime_error(reply["error"].get<std::string>());
    if (reply.at("point").is_null()) return std::nullopt;
    return reply.at("point").get<PointOutcome>();
  }
  std::vector<unsigned char> endState(const std::string& key) override {
    const json reply = callPrimary({{"op", "state"}, {"key", key}});
    if (reply.contains("error")) throw std::runtime_error(reply["error"].get<std::string>());
    const auto& bytes = reply.at("state").get_binary();
    return {bytes.begin(), bytes.end()};
  }
  void done(const std::string& key, const PointOutcome& outcome,
            const std::vector<unsigned char>* endState, const std::string& description,
            bool reused) override {
    const json reply = callPrimary({{"op", "done"},
                                    {"key", key},
                                    {"outcome", outcome},
                                    {"state", endState ? bytesJson(*endState) : json(nullptr)},
                                    {"description", description},
                                    {"reused", reused}});
    if (reply.contains("error")) throw std::runtime_error(reply["error"].get<std::string>());
  }
};

// Set by a signal handler, read by rank 0's watcher thread.
std::atomic<int> stopSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");
extern "C" void noteStopSignal(int signal) { stopSignal = signal; }

// Rank 0's record of the jobs: which are handed out to whom, their results, the first failure.
class Dispatcher {
 public:
  Dispatcher(const StudyPlan& plan, const std::vector<Job>& jobs, int ranks)
      : plan_(plan), jobs_(jobs), order_(jobOrder(jobs)), results_(jobs.size()),
        ranks_(static_cast<std::size_t>(ranks)) {
    for (int r = 0; r < ranks; ++r) ranks_[r].rank = r;
  }

  // The next job for a thread of a rank, or -1 when none is left (or one failed).
  int next(int rank, int thread) {
    const std::lock_guard lock(mutex_);
    if (!failure_.empty() || handedOut_ == static_cast<int>(order_.size())) return -1;
    const int job = order_[handedOut_++];
    inFlight_.push_back({rank, thread, job});
    return job;
  }
  void finished(int rank, int job, JobResult result) {
    const std::lock_guard lock(mutex_);
    result.rank = rank;
    results_[job] = std::move(result);
    settle(job);
  }
  void failed(int rank, int job, const std::string& why) {
    const std::lock_guard lock(mutex_);
    if (failure_.empty()) failure_ = "rank " + std::to_string(rank) + ", " + describe(job) + ": " + why;
    settle(job);
  }
  // Nothing more to hand out and nothing in flight.
  bool over() {
    const std::lock_guard lock(mutex_);
    return inFlight_.empty() &&
           (!failure_.empty() || handedOut_ == static_cast<int>(order_.size()));
  }
  void setRank(int rank, const std::string& host, int threads) {
    const std::lock_guard lock(mutex_);
    ranks_.at(rank).host = host;
    ranks_.at(rank).threads = threads;
  }
  std::string inFlight() {
    const std::lock_guard lock(mutex_);
    std::string text;
    for (const InFlight& f : inFlight_) {
      text += "\n  rank " + std::to_string(f.rank) + ", thread " + std::to_string(f.thread) +
              ": " + describe(f.job);
    }
    return text.empty() ? " none" : text;
  }
  const std::string& failure() const { return failure_; }
  std::vector<JobResult> takeResults() { return std::move(results_); }
  std::vector<RankLoad> ranks() const { return ranks_; }

 private:
  struct InFlight {
    int rank, thread, job;
  };
  void settle(int job) {
    const auto f = std::find_if(inFlight_.begin(), inFlight_.end(),
                                [job](const InFlight& g) { return g.job == job; });
    if (f == inFlight_.end()) {
      throw std::logic_error("rank 0: job " + std::to_string(job) + " came back but was not out");
    }
    inFlight_.erase(f);
  }
  std::string describe(int job) const {
    const Job& j = jobs_[job];
    std::string text = "curve '" + curveLabel(plan_, j.curve, j.direction) + "'";
    if (plan_.kind == StudyKind::PeakOverFrequency) {
      return text + ", peak search at " + plan_.xKey + " = " + formatValue(j.xs.front());
    }
    if (j.xs.size() == 1) return text + ", f = " + formatValue(j.xs.front()) + " Hz";
    return text + ", sweep of " + std::to_string(j.xs.size()) + " frequencies from " +
           formatValue(j.xs.front()) + " Hz";
  }

  const StudyPlan& plan_;
  const std::vector<Job>& jobs_;
  std::vector<int> order_;
  std::mutex mutex_;
  int handedOut_ = 0;
  std::vector<InFlight> inFlight_;
  std::vector<JobResult> results_;
  std::vector<RankLoad> ranks_;
  std::string failure_;
};

// Rank 0's answer to one request of another rank's thread. A request that waits for an answer
// gets the error as its answer when rank 0 cannot serve it (its job then fails, cleanly).
void serve(const Message& m, Dispatcher& dispatcher, DirectoryStore& store, int& threadsLeft) {
  const json& q = m.body;
  const std::string op = q.at("op");
  const auto reply = [&](const json& answer) {
    send(answer, m.source, kReplyTag + q.at("thread").get<int>());
  };
  if (op == "hello") {
    dispatcher.setRank(m.source, q.at("host").get<std::string>(), q.at("threads").get<int>());
    threadsLeft += q.at("threads").get<int>();
  } else if (op == "result") {
    dispatcher.finished(m.source, q.at("job"), resultFrom(q.at("result")));
  } else if (op == "failed") {
    dispatcher.failed(m.source, q.at("job"), q.at("error"));
  } else if (op == "job") {
    const int job = dispatcher.next(m.source, q.at("thread"));
    if (job < 0) --threadsLeft;
    reply({{"job", job}});
  } else {
    json answer = json::object();
    try {
      if (op == "finished") {
        const std::optional<PointOutcome> point = store.finished(q.at("key"));
        answer["point"] = point ? json(*point) : json(nullptr);
      } else if (op == "state") {
        answer["state"] = bytesJson(store.endState(q.at("key")));
      } else if (op == "done") {
        std::optional<std::vector<unsigned char>> state;
        if (q.at("state").is_binary()) {
          state.emplace(q["state"].get_binary().begin(), q["state"].get_binary().end());
        }
        store.done(q.at("key"), q.at("outcome").get<PointOutcome>(), state ? &*state : nullptr,
                   q.at("description"), q.at("reused"));
      } else {
        throw std::logic_error("unknown request '" + op + "'");
      }
    } catch (const std::exception& e) {  // e.g. a full disk
      answer = {{"error", std::string(e.what())}};
    }
    reply(answer);
  }
}

// This rank's cores, shared with the ranks of its node that may use exactly the same ones:
// unbound ranks share the node, ranks bound to a socket share it, ranks bound to cores don't.
int threadsPerRank(MPI_Comm node) {
  cpu_set_t mine;
  CPU_ZERO(&mine);
  if (sched_getaffinity(0, sizeof mine, &mine) != 0) return 1;
  int ranks = 1;
  MPI_Comm_size(node, &ranks);
  std::vector<cpu_set_t> all(static_cast<std::size_t>(ranks));
  MPI_Allgather(&mine, sizeof mine, MPI_BYTE, all.data(), sizeof mine, MPI_BYTE, node);
  const long sharing = std::count_if(all.begin(), all.end(),
                                     [&](const cpu_set_t& s) { return CPU_EQUAL(&s, &mine); });
  return std::max(1, CPU_COUNT(&mine) / static_cast<int>(sharing));
}

}  // namespace

Ranks::Ranks(int& argc, char**& argv) {
  const int announced = announcedRanks();
  if (announced == 0) {
    threads_ = usableCores();
    return;
  }
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  joined_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ < announced) {  // each process alone: it would run the whole study N times
    MPI_Finalize();
    joined_ = false;
    throw std::runtime_error(
        "the launcher started " + std::to_string(announced) +
        " processes, but MPI sees each alone; under Slurm use srun --mpi=pmix (or the "
        "plugin for the MPI library granudamp was built with: srun --mpi=list), or mpirun");
  }
  if (provided < MPI_THREAD_SERIALIZED) {
    if (primary()) std::fprintf(stderr, "granudamp: this MPI library cannot serve threads\n");
    abortAll(1);
  }
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  threads_ = threadsPerRank(node);
  MPI_Comm_free(&node);
}

Ranks::~Ranks() {
  if (joined_) MPI_Finalize();
}

StartAgreement Ranks::agreeToStart(int code, const std::string& fingerprint) const {
  char primaryPrint[17] = {};
  if (primary()) fingerprint.copy(primaryPrint, 16);
  MPI_Bcast(primaryPrint, sizeof primaryPrint, MPI_CHAR, 0, MPI_COMM_WORLD);
  if (!primary() && code == 0 && primaryPrint[0] != '\0' && fingerprint != primaryPrint) {
    std::fprintf(stderr,
                 "granudamp rank %d (%s): the study resolves differently here than on rank 0; "
                 "every rank must read the same study and case files with the same granudamp\n",
                 rank_, hostName().c_str());
    code = 2;
  }
  const int mine[2] = {code, primary() ? code : 0};
  int all[2] = {0, 0};
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return {all[0], all[1] != 0};
}

int Ranks::fromPrimary(int value) const {
  MPI_Request request;
  MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  waitFor(request);
  return value;
}

void Ranks::abortAll(int code) const {
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this says so to the compiler
}

StudyOutcome runStudyOverRanks(const StudyPlan& plan, const StudyOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<Job> jobs = planJobs(plan);
  Progress progress(expectedRuns(plan), options.progressBar);
  Dispatcher dispatcher(plan, jobs, options.ranks->size());
  dispatcher.setRank(0, hostName(), options.jobs);
  std::optional<DirectoryStore> store;
  std::optional<StudyExecution> execution;
  std::vector<std::thread> pool;
  std::atomic<bool> over{false};
  // Slurm's scancel and time limit, and mpirun or srun when another rank dies, send SIGTERM:
  // say what was running before going. A thread of its own, so that it is heard whatever rank
  // 0's other threads are doing.
  const auto previousTerm = std::signal(SIGTERM, noteStopSignal);
  const auto previousInt = std::signal(SIGINT, noteStopSignal);
  std::thread watcher([&] {
    while (!over) {
      if (const int signal = stopSignal) {
        std::fprintf(stderr,
                     "\ngranudamp: stopped by signal %d; finished points are kept in %s/points "
                     "(the same command resumes, on any number of ranks); jobs in flight:%s\n",
                     signal, options.outDir.c_str(), dispatcher.inFlight().c_str());
        std::fflush(stderr);
        std::_Exit(128 + signal);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  // Whatever stops rank 0 before the other ranks are told there is no more work must end them
  // too: they would wait for it for ever.
  try {
    store.emplace(options.outDir, progress);
    execution.emplace(plan, *store, options.stopAfterRuns);
    for (int t = 0; t < options.jobs; ++t) {
      pool.emplace_back([&, t] {
        for (int job; (job = dispatcher.next(0, t)) >= 0;) {
          try {
            dispatcher.finished(0, job, execution->runJob(jobs[job]));
          } catch (const std::exception& e) {
            dispatcher.failed(0, job, e.what());
          }
        }
      });
    }
    int threadsLeft = 0, ranksGreeted = 0;
    while (ranksGreeted < options.ranks->size() - 1 || threadsLeft > 0 || !dispatcher.over()) {
      std::optional<Message> m = tryReceive(MPI_ANY_SOURCE, kRequestTag);
      if (!m) {
        std::this_thread::sleep_for(kPollInterval);
        continue;
      }
      ranksGreeted += m->body.at("op") == "hello";
      serve(*m, dispatcher, *store, threadsLeft);
    }
  } catch (const std::exception& e) {
    progress.finish();
    std::fprintf(stderr, "granudamp rank 0: %s\n", e.what());
    options.ranks->abortAll(1);
  }
  for (std::thread& t : pool) t.join();
  over = true;
  watcher.join();
  std::signal(SIGTERM, previousTerm);
  std::signal(SIGINT, previousInt);
  progress.finish();
  if (!dispatcher.failure().empty()) throw std::runtime_error(dispatcher.failure());
  return assembleOutcome(plan, dispatcher.takeResults(), *store, dispatcher.ranks(), begin);
}

void runStudyWorker(const StudyPlan& plan, const StudyOptions& options) {
  const std::vector<Job> jobs = planJobs(plan);
  PrimaryStore store;
  StudyExecution execution(plan, store, options.stopAfterRuns);
  send({{"op", "hello"}, {"host", hostName()}, {"threads", options.jobs}}, 0, kRequestTag);
  std::vector<std::thread> pool;
  for (int t = 0; t < options.jobs; ++t) {
    pool.emplace_back([&, t] {
      threadIndex = t;
      for (int job; (job = callPrimary({{"op", "job"}}).at("job").get<int>()) >= 0;) {
        try {
          const JobResult result = execution.runJob(jobs[job]);
          send({{"op", "result"}, {"job", job}, {"result", resultJson(result)}}, 0, kRequestTag);
        } catch (const std::exception& e) {
          send({{"op", "failed"}, {"job", job}, {"error", e.what()}}, 0, kRequestTag);
        }
      }
    });
  }
  for (std::thread& t : pool) t.join();
}

}  // namespace granudamp
