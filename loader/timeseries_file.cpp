#include "timeseries_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "drive_frame.hpp"

namespace granudamp {

TimeSeriesWriter::TimeSeriesWriter(const std::string& dir)
    : path_((std::filesystem::path(dir) / "timeseries.csv").string()) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot create: " + std::strerror(errno));
  writeLine(std::string(kTimeSeriesHeader) + "\n");
}

TimeSeriesWriter::TimeSeriesWriter(const std::string& dir, const nlohmann::json& position)
    : path_((std::filesystem::path(dir) / "timeseries.csv").string()) {
  bytes_ = position.at("bytes").get<off_t>();
  lastTime_ = position.at("last_time").get<double>();
  lastWallWork_ = position.at("last_wall_work").get<double>();
  first_ = position.at("first").get<bool>();
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  struct stat file {};
  if (fd_ < 0 || ::fstat(fd_, &file) != 0 || file.st_size < bytes_ ||
      ::ftruncate(fd_, bytes_) != 0 || ::lseek(fd_, bytes_, SEEK_SET) != bytes_) {
    throw std::runtime_error(path_ + ": missing or shorter than its checkpoint says (" +
                             std::to_string(bytes_) + " bytes): cannot resume");
  }
}

nlohmann::json TimeSeriesWriter::position() const {
  return {{"bytes", bytes_},
          {"last_time", lastTime_},
          {"last_wall_work", lastWallWork_},
          {"first", first_}};
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void TimeSeriesWriter::writeLine(const std::string& line) {
  // One write a row: what a kill leaves is whole rows. A full disk may take part of a row:
  // it is cut off again, so the file still ends with a whole one.
  const ssize_t written = ::write(fd_, line.data(), line.size());
  if (written != static_cast<ssize_t>(line.size())) {
    const std::string reason =
        written < 0 ? std::strerror(errno) : "the disk is full or a file-size limit reached";
    if (written > 0 && ::ftruncate(fd_, bytes_) != 0) {
      throw std::runtime_error(path_ + ": write failed (" + reason + ") and its last row is cut");
    }
    throw std::runtime_error(path_ + ": write failed: " + reason);
  }
  bytes_ += written;
}

void TimeSeriesWriter::append(const World& world) {
  const PrimaryState& primary = world.primary();
  const ParticleStore& particles = world.particles();
  const double t = world.driveTime();
  const double wallWork = world.ledger().wallWork;
  // The mean power into the bed since the previous row: the ledger's exact wall work, so the
  // rows' powers average to result.json's power_input over any span of rows.
  const double power = first_ || t <= lastTime_ ? 0.0 : (wallWork - lastWallWork_) / (t - lastTime_);
  const EnergyState energy = world.energyState();
  const DriveFrame frame = DriveFrame::ofEngineScene(world.scene());
  int onFloor = 0;  // overlapping the floor (the user's y = 0 wall)
  for (int i = 0; i < particles.size(); ++i) {
    onFloor += frame.heightAboveFloor(particles.position.col(i), world.cavityPosition()) <
               particles.radius(i);
  }
  char row[320];
  const int length = std::snprintf(row, sizeof row, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g\n",
                                   t, primary.position, primary.velocity, primary.support,
                                   -primary.wallForceX, power,
                                   energy.translational + energy.rotational, onFloor, wallWork,
                                   primary.drivingForce);
  writeLine(std::string(row, static_cast<std::size_t>(length)));
  lastTime_ = t;
  lastWallWork_ = wallWork;
  first_ = false;
}

}  // namespace granudamp
