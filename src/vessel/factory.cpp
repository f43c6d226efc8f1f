// Which vessel model a scenario (or `usvplan vessel --model`) asks for.
#include <memory>

#include "usvplan/core/error.hpp"
#include "usvplan/vessel/model.hpp"
#include "usvplan/vessel/three_dof.hpp"

namespace usvplan {

std::unique_ptr<VesselModel> makeVesselModel(const VesselSpec& spec) {
  if (spec.model.enabled) return std::make_unique<ThreeDofModel>(threeDofPreset(spec.model.preset), spec);
  return makeKinematicModel(spec);
}

std::unique_ptr<VesselModel> makeVesselModel(const std::string& name, const VesselSpec& spec) {
  if (name == "kinematic") return makeKinematicModel(spec);
  if (name == "3dof") return std::make_unique<ThreeDofModel>(threeDofPreset(spec.model.preset), spec);
  throw InputError("", "--model", "unknown vessel model '" + name + "' (known: kinematic, 3dof)");
}

}  // namespace usvplan
