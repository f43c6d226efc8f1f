#pragma once
// What the scenario's `vessel:` block says about the own ship (docs/scenario-format.md). The
// vessel models are built from it (vessel/model.hpp); it sits in the vessel module, below the
// scenario that carries it, so the models need not know what a scenario is.

#include <string>

namespace usvplan {

/// Parameters of the 3-DOF model (eq. 3); see vessel/three_dof.hpp for their source.
struct ThreeDofSpec {
  bool enabled{false};
  std::string preset{"telemetron"};
};

struct VesselSpec {
  double speed{10};          ///< still-water forward speed u, m/s
  double max_yaw_rate{0.8};  ///< rad/s
  double max_accel{2.0};     ///< m/s^2
  double max_yaw_accel{1.6}; ///< rad/s^2
  double radius{3.0};        ///< hull collision radius, m
  ThreeDofSpec model;
};

}  // namespace usvplan
