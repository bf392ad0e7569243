// Studies over MPI ranks: CMake builds this file when MPI is found (study_ranks_single.cpp
// otherwise). Rank 0 runs the study's session (study_session.hpp) as one process does: on a
// stop signal its points in flight checkpoint and stop, the other ranks are told to stop
// theirs, and the jobs come back with what is done, so the report holds it.
#include "study_ranks.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "case_loader.hpp"
#include "launch_environment.hpp"
#include "stop_signals.hpp"
#include "study_ranks_messages.hpp"
#include "study_session.hpp"

namespace granudamp {

using nlohmann::json;

namespace {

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
    JobResult result = resultFrom(q.at("result"));
    // A rank that heard a signal itself stops the whole job, as rank 0's own would.
    if (result.stopped && !StopSignals::requested()) StopSignals::request(q.at("signal"));
    dispatcher.finished(m.source, q.at("job"), std::move(result));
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

namespace {

// Rank 0's threads: jobs from the dispatcher until there are none.
void startPrimaryThreads(std::vector<std::thread>& pool, StudySession& session,
                         Dispatcher& dispatcher, int threads) {
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&session, &dispatcher, t] {
      for (int job; (job = dispatcher.next(0, t)) >= 0;) {
        try {
          dispatcher.finished(0, job, session.execution().runJob(session.jobs()[job]));
        } catch (const std::exception& e) {
          dispatcher.failed(0, job, e.what());
        }
      }
    });
  }
}

// Once, on a stop signal (rank 0's, or one another rank heard): what was in flight, and the
// other ranks told, whose points then stop as rank 0's do.
void announceStop(Dispatcher& dispatcher, const StudyOptions& options) {
  const int signal = StopSignals::signal();
  std::fprintf(stderr,
               "\ngranudamp: stopped by signal %d; finished points are kept in %s/points, rank "
               "0's points in flight checkpointed there (the same command resumes, on any number "
               "of ranks); jobs in flight:%s\n",
               signal, options.outDir.c_str(), dispatcher.inFlight().c_str());
  for (int rank = 1; rank < options.ranks->size(); ++rank) send({{"signal", signal}}, rank, kStopTag);
}

// The other ranks' requests served until every rank has greeted rank 0, every thread of every
// rank has been told there is no job left, and none is in flight.
void serveRanks(Dispatcher& dispatcher, DirectoryStore& store, const StudyOptions& options) {
  int threadsLeft = 0, ranksGreeted = 0;
  bool stopAnnounced = false;
  while (ranksGreeted < options.ranks->size() - 1 || threadsLeft > 0 || !dispatcher.over()) {
    if (!stopAnnounced && StopSignals::requested()) {
      announceStop(dispatcher, options);
      stopAnnounced = true;
    }
    std::optional<Message> m = tryReceive(MPI_ANY_SOURCE, kRequestTag);
    if (!m) {
      std::this_thread::sleep_for(kPollInterval);
      continue;
    }
    ranksGreeted += m->body.at("op") == "hello";
    serve(*m, dispatcher, store, threadsLeft);
  }
}

// A worker rank's threads: jobs from rank 0 until there are none, each result sent back with
// the signal this rank heard (0: none).
void runWorkerJobs(StudyExecution& execution, const std::vector<Job>& jobs) {
  for (int job; (job = callPrimary({{"op", "job"}}).at("job").get<int>()) >= 0;) {
    try {
      const JobResult result = execution.runJob(jobs[job]);
      send({{"op", "result"}, {"job", job}, {"result", resultJson(result)}, {"signal", StopSignals::signal()}},
           0, kRequestTag);
    } catch (const std::exception& e) {
      send({{"op", "failed"}, {"job", job}, {"error", e.what()}}, 0, kRequestTag);
    }
  }
}

// Rank 0's word that the job stops, heard while this rank's threads run.
void listenForStop(const std::atomic<bool>& over) {
  while (!over) {
    if (const std::optional<Message> m = tryReceive(0, kStopTag)) {
      StopSignals::request(m->body.at("signal").get<int>());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

StudyOutcome runStudyOverRanks(const StudyPlan& plan, const StudyOptions& options) {
  std::optional<StudySession> session;
  std::optional<Dispatcher> dispatcher;
  std::vector<std::thread> pool;
  // Whatever stops rank 0 before the other ranks are told there is no more work must end them
  // too: they would wait for it for ever.
  try {
    session.emplace(plan, options);
    dispatcher.emplace(plan, session->jobs(), options.ranks->size());
    dispatcher->setRank(0, hostName(), options.jobs);
    startPrimaryThreads(pool, *session, *dispatcher, options.jobs);
    serveRanks(*dispatcher, session->store(), options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granudamp rank 0: %s\n", e.what());
    options.ranks->abortAll(1);
  }
  for (std::thread& t : pool) t.join();
  if (!dispatcher->failure().empty()) throw std::runtime_error(dispatcher->failure());
  return session->finish(dispatcher->takeResults(), dispatcher->ranks());
}

void runStudyWorker(const StudyPlan& plan, const StudyOptions& options) {
  const std::vector<Job> jobs = planJobs(plan);
  PrimaryStore store;
  StudyExecution execution(plan, store, options.stopAfterRuns);
  const StopSignals signals;
  execution.stopOn(&StopSignals::requested());
  send({{"op", "hello"}, {"host", hostName()}, {"threads", options.jobs}}, 0, kRequestTag);
  std::atomic<bool> over{false};
  std::thread listener([&over] { listenForStop(over); });
  std::vector<std::thread> pool;
  for (int t = 0; t < options.jobs; ++t) {
    pool.emplace_back([&execution, &jobs, t] {
      threadIndex = t;
      runWorkerJobs(execution, jobs);
    });
  }
  for (std::thread& t : pool) t.join();
  over = true;
  listener.join();
}

}  // namespace granudamp
