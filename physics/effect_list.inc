// The registry: every effect, one line each, in the order of the step (MODEL.md section 10),
// which is the order in which effects are created and so the order within each stage. Included
// by physics/registry.cpp with RHEO_EFFECT(name) standing for `name_spec()`, defined in the
// effect's own file.
//
// Pre-force order matters: density, then RK moments (they need volumes), then P, then the wall
// state (needs fluid P), gradients, T from e, surface, surface tension's curvature (needs the
// surface particles and normals), the oxide skin's bonds (needs the surface particles), viscosity (needs grad v). Force effects
// run after every pre-force one. Continuity joins the drift after shifting, whose gradient pass
// it reads; phase change after shifting (MODEL.md step 4); bonds after phase change, to react to
// what froze or melted in the step. RHEO_WITH_THERMAL_SOLIDS=0 (CMake RHEO_WITH_THERMAL_SOLIDS=OFF)
// leaves the heat and solid effects out: a fluid-only rheo, for docs/accuracy-cost.md.
RHEO_EFFECT(summation)
RHEO_EFFECT(rk)
RHEO_EFFECT(pressure)
RHEO_EFFECT(walls)
RHEO_EFFECT(gradients)
#if RHEO_WITH_THERMAL_SOLIDS
RHEO_EFFECT(temperature)
#endif
RHEO_EFFECT(surface)
RHEO_EFFECT(surface_tension)
RHEO_EFFECT(oxide_skin)
RHEO_EFFECT(viscosity)
RHEO_EFFECT(artificial_viscosity)
RHEO_EFFECT(fluid_forces)
RHEO_EFFECT(gravity)
RHEO_EFFECT(body_force)
#if RHEO_WITH_THERMAL_SOLIDS
RHEO_EFFECT(buoyancy)
RHEO_EFFECT(heat_conduction)
RHEO_EFFECT(heating)
RHEO_EFFECT(surface_heat)
#endif
RHEO_EFFECT(shifting)
RHEO_EFFECT(continuity)
#if RHEO_WITH_THERMAL_SOLIDS
RHEO_EFFECT(phase_change)
RHEO_EFFECT(bonds)
RHEO_EFFECT(rheo_solid)
#endif
