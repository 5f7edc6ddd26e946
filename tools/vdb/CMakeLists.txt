# svo-vdb: the OpenVDB tool of the design card's tools/ folder. Exports a scene's octree (the
# GPU build or the CPU reference) or the dense store as OpenVDB, checks the leaves against
# OpenVDB's distance field (--check-bounds) and compares two files level by level. The commands
# are the svo program's export-vdb and compare-vdb (src/app/VdbCli.h), declared once and run by
# the same code on the svo_vdb library; `svo export-vdb` and `svo compare-vdb` stay as they are.
add_executable(svo-vdb main.cpp)
target_link_libraries(svo-vdb PRIVATE svo_app)
svo_set_warnings(svo-vdb)
# Beside svo: build/svo-vdb.
set_target_properties(svo-vdb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
