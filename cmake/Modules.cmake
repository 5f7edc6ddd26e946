# One library target per module (src/<module>/), with the dependencies the architecture
# allows (docs/architecture.md, "Modules"), enforced by the build: a module's sources see
# only the headers of its own folder and of the modules it depends on, directly or through
# them. Each module gets an include root of its own, build/module-include/<module>/, holding
# one link, <module> -> src/<module>; `#include "gi/X.h"` therefore resolves only in a target
# that links svo_gi, and anywhere else stops the compile with "No such file or directory".
#
#   svo_module(<name> OWNS "<one line>" [DEPENDS <module>...] [LINKS <library>...]
#              [SOURCES <extra source>...])
#
# DEPENDS are other modules (public: what a module may use, its users may use too); LINKS are
# third-party libraries the module's sources use (private). The module list and each module's
# line and dependencies are kept in global properties for the layering test.

# Settings every module compiles with, so that all translation units agree.
add_library(svo_common INTERFACE)
target_include_directories(svo_common INTERFACE ${PROJECT_SOURCE_DIR}/shaders)
target_compile_definitions(svo_common INTERFACE GLM_FORCE_XYZW_ONLY)
# The CPU reference voxelizer and the GPU pass compile the same arithmetic
# (shaders/shared/*.h) and must round it identically: no fused multiply-add on the C++ side
# (GCC contracts a * b + c even in -std=c++20 once FMA is enabled, e.g. by -march=native).
target_compile_options(svo_common INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
target_link_libraries(svo_common INTERFACE glm::glm)

set(SVO_MODULE_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/module-include)

# The include root of one module: a folder with the single link <name> -> src/<name>.
function(svo_module_include_dir name out)
  set(dir ${SVO_MODULE_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${dir})
  if(NOT IS_SYMLINK ${dir}/${name})
    file(REMOVE_RECURSE ${dir}/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${name} ${dir}/${name} SYMBOLIC)
  endif()
  set(${out} ${dir} PARENT_SCOPE)
endfunction()

function(svo_module name)
  cmake_parse_arguments(M "" "OWNS" "DEPENDS;LINKS;SOURCES" ${ARGN})
  if(NOT M_OWNS)
    message(FATAL_ERROR "svo_module(${name}): say in OWNS what the module owns")
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  add_library(svo_${name} STATIC ${sources} ${M_SOURCES})
  svo_module_include_dir(${name} include_dir)
  target_include_directories(svo_${name} PUBLIC ${include_dir})
  set(module_targets)
  foreach(dep IN LISTS M_DEPENDS)
    if(NOT TARGET svo_${dep})
      message(FATAL_ERROR "svo_module(${name}): depends on ${dep}, which is not declared before it")
    endif()
    list(APPEND module_targets svo_${dep})
  endforeach()
  target_link_libraries(svo_${name} PUBLIC svo_common ${module_targets} PRIVATE ${M_LINKS})
  svo_set_warnings(svo_${name})
  set_property(GLOBAL APPEND PROPERTY SVO_MODULES ${name})
  set_property(GLOBAL PROPERTY SVO_MODULE_DEPENDS_${name} "${M_DEPENDS}")
  set_property(GLOBAL PROPERTY SVO_MODULE_OWNS_${name} "${M_OWNS}")
endfunction()

# Writes the declared modules as a table for tests/check_layering.py:
# one line per module, "<name>|<dependency,...>|<what it owns>".
function(svo_write_module_table file)
  get_property(modules GLOBAL PROPERTY SVO_MODULES)
  set(text "")
  foreach(name IN LISTS modules)
    get_property(deps GLOBAL PROPERTY SVO_MODULE_DEPENDS_${name})
    get_property(owns GLOBAL PROPERTY SVO_MODULE_OWNS_${name})
    string(REPLACE ";" "," deps "${deps}")
    string(APPEND text "${name}|${deps}|${owns}\n")
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()
