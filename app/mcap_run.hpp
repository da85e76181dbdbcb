// A run as MCAP for Foxglove and ROS 2 tools (docs/tools.md).
#pragma once

#include <filesystem>
#include <memory>

#include "pedgait/sim/run_log.hpp"

namespace pedgait::cli {

// Writes `file` (complete or absent): /tf, /scene, /command, /limited, /legs, /events and, from
// the physics simulation, /physics; one message per cycle per channel at the run's time; the
// robot's URDF as an attachment.
void write_run_mcap(const RunLog& log, const std::filesystem::path& file);

// The same as the run goes, in constant memory: made once the run's header (robot, gait,
// scenario, simulator, extra columns) is known, one add() per cycle, commit() at the end; the
// file is complete or absent (a stream dropped before commit() leaves none).
class RunMcapStream {
 public:
  RunMcapStream(const RunLog& run, const std::filesystem::path& file);
  ~RunMcapStream();
  RunMcapStream(const RunMcapStream&) = delete;
  RunMcapStream& operator=(const RunMcapStream&) = delete;
  // `run` is the run of the cycle (its gait names, extra columns)
  void add(const RunLog& run, const CycleRecord& r);
  void commit();
  // bytes written so far (about, before the summary)
  std::uint64_t size() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pedgait::cli
