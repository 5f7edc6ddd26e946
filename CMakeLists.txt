cmake_minimum_required(VERSION 3.25)
project(svo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SVO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SVO_WERROR "Treat warnings as errors (on: the README's commands and CI build warning-free)" ON)
option(SVO_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SVO_FUZZ "Build the libFuzzer harnesses in fuzz/ (Clang; see docs/robustness.md)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Glad.cmake)
include(cmake/Embed.cmake)

find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)  # Debian's libembree-dev (3.13.5): the reference path tracer
find_library(EGL_LIBRARY NAMES EGL REQUIRED)
find_library(STB_LIBRARY NAMES stb REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
# Debian's libopenvdb-dev ships FindOpenVDB.cmake (needs TBB, Imath, Blosc, Boost iostreams).
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB
  /usr/lib/cmake/OpenVDB /usr/local/lib/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

# Shaders are read at run time, when a program is built, from $SVO_SHADER_DIR or else this
# source tree's shaders/ (compiled in below): the binary needs the tree, and a changed shader
# takes effect on the next run, not while one runs. Only the default scene is embedded. The
# shared scenes (../shared/scenes) are found at run time (src/app/SharedScenes.h), not compiled in.
set(SVO_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")

# The embedded default scene (scenes/cornell-box.json) is compiled into svo_scene.
svo_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/scenes/cornell-box.json
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scene.cpp svo_default_scene_json)

# Dear ImGui from Debian's libimgui-dev (1.86): the core from libimgui.a, the GLFW and OpenGL 3
# backends compiled here from the sources the package ships, loading GL through glad.
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY NAMES imgui REQUIRED)
find_path(IMGUI_BACKEND_DIR imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends /usr/share/imgui/backends REQUIRED
  NO_DEFAULT_PATH)
add_library(imgui_backends STATIC ${IMGUI_BACKEND_DIR}/imgui_impl_glfw.cpp
  ${IMGUI_BACKEND_DIR}/imgui_impl_opengl3.cpp)
target_include_directories(imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDE_DIR}
  ${IMGUI_INCLUDE_DIR}/backends)
target_compile_definitions(imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(imgui_backends PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:-include glad/gl.h>)
target_link_libraries(imgui_backends PUBLIC ${IMGUI_LIBRARY} ${STB_LIBRARY} glad_gl glfw)

# The modules, lowest first (cmake/Modules.cmake; the picture is in docs/architecture.md).
# A module may include its own headers and those of the modules it depends on, directly or
# through them; the build refuses anything else.
include(cmake/Modules.cmake)
svo_module(gl OWNS "the GL context (EGL or GLFW), object handles, error checks, the shader loader, dispatch sizes and the pass profiler"
  LINKS glfw ${EGL_LIBRARY})
target_link_libraries(svo_gl PUBLIC glad_gl Threads::Threads)
target_compile_definitions(svo_gl PRIVATE SVO_SHADER_DIR="${SVO_SHADER_DIR}")
svo_module(scene OWNS "the CPU scene: OBJ/MTL, glTF 2.0 and JSON scene loaders, textures, validation and the embedded default scene"
  LINKS nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF
        meshoptimizer::meshoptimizer ${STB_LIBRARY}
  SOURCES ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scene.cpp)
target_include_directories(svo_scene SYSTEM PRIVATE ${STB_INCLUDE_DIR})
svo_module(report OWNS "output files written whole or not at all, images, memory tables, charts and soak statistics"
  LINKS nlohmann_json::nlohmann_json ${STB_LIBRARY})
target_include_directories(svo_report SYSTEM PRIVATE ${STB_INCLUDE_DIR})
svo_module(geometry OWNS "the scene's meshes, materials and textures in GL buffers (GpuGeometry)"
  DEPENDS gl scene)
svo_module(voxelize OWNS "the voxel grid, GPU voxelization into the fragment list and the CPU reference voxelizer"
  DEPENDS geometry gl scene)
svo_module(render OWNS "the G-buffer, shadow maps, direct light, compositing and the renderer's images"
  DEPENDS geometry gl report scene)
target_include_directories(svo_render SYSTEM PRIVATE ${STB_INCLUDE_DIR})
svo_module(dense OWNS "the dense mipmapped 3D-texture store, the baseline (build, dynamic update, read-back)"
  DEPENDS gl report voxelize)
svo_module(octree OWNS "the sparse voxel octree: node and brick pools, build, leaf values, borders, mipmap, neighbours, dynamic update, plan and CPU reference"
  DEPENDS geometry gl report voxelize)
svo_module(gi OWNS "light injection, the radiance of either store, the cone tracer and the global-illumination frame"
  DEPENDS dense geometry gl octree render report scene voxelize)
# OpenVDB export and compare: only this module depends on OpenVDB.
svo_module(vdb OWNS "OpenVDB export of the octree and the dense store, comparison and the bound check"
  DEPENDS dense gi octree report scene voxelize
  LINKS OpenVDB::openvdb)
# Ground truth: the reference path tracer on Embree (svo reference) and the error metrics
# against it. Only it depends on Embree, and nothing of the cone tracer can leak into it.
svo_module(reference OWNS "the reference path tracer on Embree and the error metrics against it"
  DEPENDS render report scene voxelize
  LINKS embree nlohmann_json::nlohmann_json)
svo_module(demo OWNS "the interactive demo: camera, controls, camera paths, views, panel and window loop"
  DEPENDS geometry gi gl octree render report scene voxelize
  LINKS imgui_backends glfw nlohmann_json::nlohmann_json)
# The commands of the svo program (everything in src/app/ but main.cpp), shared with the
# tools/ executables.
svo_module(app OWNS "the svo program's commands, their options and their checks"
  DEPENDS demo dense geometry gi gl octree reference render report scene vdb voxelize
  LINKS CLI11::CLI11 nlohmann_json::nlohmann_json ${STB_LIBRARY})
target_include_directories(svo_app SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(svo_app PRIVATE SVO_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")
target_link_libraries(svo_app PUBLIC CLI11::CLI11)
target_compile_definitions(svo_app PUBLIC SVO_VERSION="${PROJECT_VERSION}")
svo_write_module_table(${CMAKE_CURRENT_BINARY_DIR}/modules.txt)

add_executable(svo src/app/main.cpp)
target_link_libraries(svo PRIVATE svo_app)
svo_set_warnings(svo)

# The OpenVDB tool (tools/vdb): export, compare and bound check as a program of its own.
add_subdirectory(tools/vdb)

if(SVO_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
