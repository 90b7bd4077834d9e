#pragma once
// The JSON report posable-rig writes with --report.

#include <string>
#include <vector>

#include <rigging/rig.h>
#include <scene/model.h>
#include <nlohmann/json.hpp>

namespace posable::cli {

struct PhaseTimes {
  double preprocessing = 0.0;  // load, preparation and the collapse history
  double rig_generation = 0.0;
  double skinning = 0.0;
  double post_processing = 0.0;  // top-4 skin and export
  double load = 0.0;             // reading the file (part of preprocessing)
  double save = 0.0;             // writing the GLB (part of post_processing)
  double total = 0.0;            // start to finish, wall clock
};

nlohmann::json rig_report(const std::string& input, const scene::Model& model,
                          const rigging::PreparationReport& preparation,
                          const rigging::RigReport& rig, const PhaseTimes& times,
                          const std::vector<std::string>& warnings);

/// Writes text to `path` through a temporary file and a rename; returns an error or "".
std::string write_file_atomically(const std::string& path, const std::string& text);

}  // namespace posable::cli
