cmake_minimum_required(VERSION 3.20)
project(rheo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)

set(RHEO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
# std::sqrt need not set errno (the solver never reads it): a bare square-root instruction, and
# loops over square roots can be vectorised.
set(RHEO_MATH -fno-math-errno)
# OFF builds a fluid-only rheo (no heat or solid effects compiled in), for the cost comparison
# of docs/accuracy-cost.md; the default build has everything.
option(RHEO_WITH_THERMAL_SOLIDS "compile the heat and solid effects" ON)

# ON builds every target with AddressSanitizer and UndefinedBehaviorSanitizer (any report stops
# the program), for the `sanitize` test label (tests/CMakeLists.txt). Use a separate folder:
# cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRHEO_SANITIZE=ON
option(RHEO_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(RHEO_SANITIZE)
  set(RHEO_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${RHEO_SANITIZE_FLAGS} -O1)
  add_link_options(${RHEO_SANITIZE_FLAGS})
endif()

# ON builds rheo for several ranks (mpirun -np P rheo run SCENE); the default build is serial
# and needs no MPI. Use a separate folder: cmake -S . -B build-mpi -DRHEO_WITH_MPI=ON
option(RHEO_WITH_MPI "run on several ranks through MPI" OFF)
if(RHEO_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# The library holds everything but main(), so tests drive the real solver in-process.
add_library(rheo_core
  solver/comm.cpp
  solver/decomposition.cpp
  solver/particles.cpp
  solver/neighbors.cpp
  solver/kernels.cpp
  solver/simulation.cpp
  solver/thread_governor.cpp
  physics/registry.cpp
  physics/fluid_declarations.cpp
  physics/rk.cpp
  physics/eos.cpp
  physics/fluid.cpp
  physics/walls.cpp
  physics/surface.cpp
  physics/surface_tension.cpp
  physics/oxide_skin.cpp
  physics/shifting.cpp
  physics/body_force.cpp
  physics/thermal.cpp
  physics/solids.cpp
  io/reader.cpp
  io/scene.cpp
  io/expression.cpp
  io/generate.cpp
  io/setup.cpp
  io/vtk_output.cpp
  io/hdf5_output.cpp
  io/checkpoint.cpp
  io/fileio.cpp
  io/sweep.cpp
  io/run_output.cpp
  io/help.cpp
)
# What this build is, for `rheo --version`, log.txt and scene.resolved.yaml: regenerated at every
# build by scripts/build_info.cmake (rewritten only when the commit or an option changes).
if(RHEO_WITH_THERMAL_SOLIDS)
  set(RHEO_PHYSICS_OPTION "heat and solids")
else()
  set(RHEO_PHYSICS_OPTION "fluid only")
endif()
if(RHEO_SANITIZE)
  set(RHEO_SANITIZE_OPTION "AddressSanitizer and UBSan")
else()
  set(RHEO_SANITIZE_OPTION "no sanitizers")
endif()
if(RHEO_WITH_MPI)
  set(RHEO_MPI_OPTION "MPI ${MPI_CXX_VERSION}")
else()
  set(RHEO_MPI_OPTION "no MPI")
endif()
set(RHEO_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(rheo_build_info
  BYPRODUCTS ${RHEO_BUILD_INFO}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${RHEO_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DOPTIONS=${RHEO_PHYSICS_OPTION}, OpenMP ${OpenMP_CXX_VERSION}, ${RHEO_MPI_OPTION}, ${RHEO_SANITIZE_OPTION}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/build_info.cmake
  COMMENT "build info")
target_sources(rheo_core PRIVATE ${RHEO_BUILD_INFO})
add_dependencies(rheo_core rheo_build_info)
target_include_directories(rheo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rheo_core PRIVATE RHEO_WITH_THERMAL_SOLIDS=$<BOOL:${RHEO_WITH_THERMAL_SOLIDS}>)
target_compile_options(rheo_core PRIVATE ${RHEO_WARNINGS} ${RHEO_MATH})
target_link_libraries(rheo_core PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX fmt::fmt
                      ${VTK_LIBRARIES} HDF5::HDF5)
vtk_module_autoinit(TARGETS rheo_core MODULES ${VTK_LIBRARIES})
if(RHEO_WITH_MPI)
  target_compile_definitions(rheo_core PUBLIC RHEO_WITH_MPI=1)
  target_link_libraries(rheo_core PUBLIC MPI::MPI_CXX)
endif()

add_executable(rheo io/main.cpp)
target_compile_options(rheo PRIVATE ${RHEO_WARNINGS} ${RHEO_MATH})
target_link_libraries(rheo PRIVATE rheo_core CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
