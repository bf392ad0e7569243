#pragma once
// DIR/timeseries.csv of `granudamp run`: the excited phase sampled every
// output.timeseries.interval, one row a sample, written as the run goes. Each row goes out in
// one write, so a killed run leaves whole rows (docs/results.md has the columns).
#include <sys/types.h>

#include <nlohmann/json.hpp>
#include <string>

#include "world.hpp"

namespace granudamp {

inline constexpr const char* kTimeSeriesHeader =
    "t,x,v,u,force,power,bed_kinetic,floor_contacts,wall_work,drive_force";

class TimeSeriesWriter {
 public:
  // Creates (or empties) DIR/timeseries.csv and writes the header; throws std::runtime_error
  // naming the file when it cannot.
  explicit TimeSeriesWriter(const std::string& dir);
  // Continues DIR/timeseries.csv from a checkpoint's position(): cut back to its rows.
  TimeSeriesWriter(const std::string& dir, const nlohmann::json& position);
  ~TimeSeriesWriter();
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;

  void append(const World& world);
  // Where the file stands (a checkpoint's record of it).
  nlohmann::json position() const;
  const std::string& path() const { return path_; }

 private:
  void writeLine(const std::string& line);

  std::string path_;
  int fd_ = -1;
  off_t bytes_ = 0;  // written so far: whole rows
  double lastTime_ = 0.0, lastWallWork_ = 0.0;
  bool first_ = true;
};

}  // namespace granudamp
