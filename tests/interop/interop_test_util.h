// Shared by the interop tests: import a file through the whole chain (import,
// write the YAML, load it back with the real loader) and compare poses.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli/run_pathcast.h"
#include "interop/importer.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "path/camera_path.h"
#include "path/quaternion.h"

namespace pathcast::testing {

struct Loaded {
  interop::Imported imported;
  std::string yaml;
  path::PathSpec spec;  // as the loader reads the written file
};

inline Loaded import_and_load(const std::string& file, const interop::ImportOptions& options = {}) {
  Loaded out{interop::import_camera_path(file, options), "", {}};
  out.yaml = interop::write_path_yaml(out.imported.path);
  io::Diagnostics d;
  out.spec = io::parse_camera_path(out.yaml, file + ".yaml", d);
  return out;
}

// Rotation distance, sign-blind (atan2-based: acos near 1 would add ~1e-8 of noise).
inline double angle_between(const glm::dquat& a, const glm::dquat& b) {
  return path::rotation_angle_between(glm::normalize(a), glm::normalize(b));
}

inline void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol, const std::string& what = "") {
  EXPECT_LE(glm::length(a - b), tol) << what << " (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x
                                     << ", " << b.y << ", " << b.z << ")";
}

// The error an import raises, or a failure when none is raised.
inline Error import_error(const std::string& file, const interop::ImportOptions& options = {}) {
  try {
    interop::import_camera_path(file, options);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error importing " << file;
  return Error(ExitCode::Ok, "");
}

inline std::string scratch(const std::string& sub) { return scratch_dir() + "/" + sub; }

}  // namespace pathcast::testing
