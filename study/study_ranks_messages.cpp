#include "study_ranks_messages.hpp"

#include <mutex>
#include <thread>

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
                                   converged, multistable, evaluations, candidates, widened,
                                   runnerUp)

namespace {

std::mutex mpiLock;

}  // namespace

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

json resultJson(const JobResult& result) {
  return {{"points", result.points},
          {"peaks", result.peaks},
          {"busy_seconds", result.busySeconds},
          {"stopped", result.stopped}};
}

JobResult resultFrom(const json& j) {
  JobResult result;
  j.at("points").get_to(result.points);
  j.at("peaks").get_to(result.peaks);
  result.busySeconds = j.at("busy_seconds");
  result.stopped = j.at("stopped");
  return result;
}

json bytesJson(const std::vector<unsigned char>& bytes) {
  return json::binary(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
}

}  // namespace granudamp
