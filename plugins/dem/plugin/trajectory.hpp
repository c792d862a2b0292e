// Trajectories of dem.device for ParaView: an HDF5 file with one group per frame (positions,
// velocities, angular velocities, orientations, body axes; species and radii once) and an XDMF
// file that describes it as a temporal collection of point clouds (open the .xdmf in ParaView,
// "Xdmf3 Reader"). All SI; times after the field's switch-on.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/system.hpp"

namespace maic::dem_plugin {

class TrajectoryWriter {
 public:
  // Creates base.h5 and base.xdmf, or, resuming a restarted run, reopens base.h5: its frames
  // stay, and those after the checkpoint are replaced as the run writes them again.
  TrajectoryWriter(const std::filesystem::path& base, const dem::System& sys, double t_on,
                   bool resume);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  // Writes frame `index` (replacing a frame of that index left by an interrupted run) and
  // rewrites the XDMF file so that it lists frames 0..index.
  void write(std::size_t index, const dem::System& sys);

  std::filesystem::path h5_path() const { return h5_; }
  std::filesystem::path xdmf_path() const { return xdmf_; }

 private:
  void write_xdmf(std::size_t frames) const;
  std::filesystem::path h5_, xdmf_;
  long long file_ = -1;  // hid_t
  int n_ = 0;
  double t_on_ = 0.0;
  std::vector<double> times_;  // per frame [s after switch-on]
};

}  // namespace maic::dem_plugin
