# libFuzzer harnesses for the readers (SVO_FUZZ=ON, Clang only): docs/robustness.md.
# The readers' sources are compiled here again with -fsanitize=fuzzer-no-link,address,undefined
# (only the CPU code they need, no GL), each harness links -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SVO_FUZZ needs Clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
set(SVO_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -g -O1)
svo_embed_text(${PROJECT_SOURCE_DIR}/scenes/cornell-box.json
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp svo_default_scene_json)
file(GLOB SVO_FUZZ_SCENE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/scene/*.cpp)
add_library(svo_fuzz_readers STATIC ${SVO_FUZZ_SCENE_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp
  ${PROJECT_SOURCE_DIR}/src/voxelize/Grid.cpp
  ${PROJECT_SOURCE_DIR}/src/report/OutputFiles.cpp
  ${PROJECT_SOURCE_DIR}/src/demo/CameraPath.cpp)
target_include_directories(svo_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/shaders)
target_include_directories(svo_fuzz_readers SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(svo_fuzz_readers PUBLIC GLM_FORCE_XYZW_ONLY)
target_compile_options(svo_fuzz_readers PUBLIC ${SVO_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(svo_fuzz_readers PUBLIC -fsanitize=address,undefined)
target_link_libraries(svo_fuzz_readers PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json
  tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer ${STB_LIBRARY})

# The VDB reader needs OpenVDB (the system library, not instrumented) and the octree types.
add_library(svo_fuzz_vdb STATIC ${PROJECT_SOURCE_DIR}/src/vdb/VdbIo.cpp
  ${PROJECT_SOURCE_DIR}/src/vdb/VdbSandbox.cpp
  ${PROJECT_SOURCE_DIR}/src/octree/ReferenceOctree.cpp
  ${PROJECT_SOURCE_DIR}/src/octree/ReferenceBricks.cpp
  ${PROJECT_SOURCE_DIR}/src/voxelize/VoxelSet.cpp)
target_link_libraries(svo_fuzz_vdb PUBLIC svo_fuzz_readers PRIVATE OpenVDB::openvdb glad_gl)
# TBB's concurrent_hash_map (inside OpenVDB's value accessors) casts a sentinel pointer (0x3)
# to a node type: a report of UBSan's alignment check on every file, not a fault of the input.
# (A source property: it comes after the -fsanitize flags that svo_fuzz_readers passes on.)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/vdb/VdbIo.cpp PROPERTIES
  COMPILE_OPTIONS -fno-sanitize=alignment)

foreach(harness obj gltf scene_json camera_path vdb)
  add_executable(fuzz_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE svo_fuzz_readers)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_vdb PRIVATE svo_fuzz_vdb)
