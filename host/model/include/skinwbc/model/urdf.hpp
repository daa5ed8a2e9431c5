// Builds a Model from URDF (urdfdom). Fixed joints are merged into their parent body and kept as
// frames. Errors throw ModelError naming the file and the offending link or joint.
#pragma once
#include <string>

#include "skinwbc/model/model.hpp"

namespace skinwbc::model {

struct UrdfOptions {
  // Add a free flyer at the root link. A root link named "world" joined to the robot by a
  // "floating" joint (MuJoCo's convention) gives a free flyer too.
  bool floating_base = false;
};

Model model_from_urdf_string(const std::string& xml, const UrdfOptions& opt = {}, const std::string& origin = "<string>");
Model model_from_urdf_file(const std::string& path, const UrdfOptions& opt = {});

}  // namespace skinwbc::model
