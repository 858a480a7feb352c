#pragma once
// From a scene to a ready Simulation: particles generated, effects created (physics/registry),
// fields allocated and given their initial values.
#include <memory>

#include "io/scene.hpp"
#include "solver/simulation.hpp"

namespace rheo {

// setup() not yet run.
std::unique_ptr<Simulation> make_simulation(const Scene& scene);

}  // namespace rheo
