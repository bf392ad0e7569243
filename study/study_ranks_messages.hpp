#pragma once
// The messages of a study over MPI ranks (study_ranks_mpi.cpp): JSON sent as CBOR, which
// carries doubles as their 8 bytes, so that the points reach rank 0 bit for bit.
// MPI_THREAD_SERIALIZED: one thread of a rank in MPI at a time. While the study runs, waits
// poll with a short sleep instead of blocking, because a blocked OpenMPI call spins a core the
// simulations need (the collectives at the start are short and block).
#include <mpi.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "study_jobs.hpp"

namespace granudamp {

inline constexpr auto kPollInterval = std::chrono::milliseconds(2);
inline constexpr int kRequestTag = 1;  // to rank 0
inline constexpr int kStopTag = 2;     // from rank 0: a stop signal was heard, {"signal": N}
inline constexpr int kReplyTag = 100;  // + the asking thread's index, to a rank's thread

void waitFor(MPI_Request& request);
void send(const nlohmann::json& message, int destination, int tag);

struct Message {
  int source = 0;
  nlohmann::json body;
};
std::optional<Message> tryReceive(int source, int tag);
Message receive(int source, int tag);

nlohmann::json resultJson(const JobResult& result);
JobResult resultFrom(const nlohmann::json& j);
nlohmann::json bytesJson(const std::vector<unsigned char>& bytes);

}  // namespace granudamp
