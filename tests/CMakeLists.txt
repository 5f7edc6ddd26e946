find_package(Catch2 REQUIRED)
include(Catch)

file(GLOB SVO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(svo_tests ${SVO_TEST_SOURCES})
# The tests reach into every module: svo_app brings every module below it.
target_link_libraries(svo_tests PRIVATE svo_app svo_demo svo_vdb svo_reference Catch2::Catch2
  nlohmann_json::nlohmann_json ${STB_LIBRARY} OpenVDB::openvdb)
target_include_directories(svo_tests SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_include_directories(svo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(svo_tests PRIVATE
  SVO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SVO_TEST_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/reference-cache"
  SVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SVO_SHADER_DIR="${SVO_SHADER_DIR}"
  SVO_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes"
  SVO_BINARY="$<TARGET_FILE:svo>")
add_dependencies(svo_tests svo)
svo_set_warnings(svo_tests)

# Every test finds the shared scenes through SVO_SCENES_DIR, as a user does (the binary carries
# no path of this tree; src/app/SharedScenes.h).
set(SVO_SHARED_SCENES_ENV ${PROJECT_SOURCE_DIR}/../shared/scenes)

# One ctest entry per Catch2 test case, labelled by the tag that says what it needs:
# [cpu] needs no GL, [gl] needs an OpenGL 4.5 context (llvmpipe is enough). The [vdb] cases
# also get the label vdb (ctest -L vdb runs every OpenVDB test, the CLI ones included): the
# discovery takes one label only, so a file run after it adds the second.
catch_discover_tests(svo_tests TEST_SPEC "[cpu]~[vdb]" TEST_PREFIX "cpu: "
  PROPERTIES LABELS cpu TIMEOUT 600 ENVIRONMENT "SVO_SCENES_DIR=${SVO_SHARED_SCENES_ENV}")
catch_discover_tests(svo_tests TEST_SPEC "[cpu][vdb]" TEST_PREFIX "cpu: "
  TEST_LIST svo_cpu_vdb_tests PROPERTIES LABELS cpu TIMEOUT 600 ENVIRONMENT "SVO_SCENES_DIR=${SVO_SHARED_SCENES_ENV}")
catch_discover_tests(svo_tests TEST_SPEC "[gl]~[vdb]" TEST_PREFIX "gl: "
  PROPERTIES LABELS gl TIMEOUT 900 ENVIRONMENT "SVO_SCENES_DIR=${SVO_SHARED_SCENES_ENV}")
catch_discover_tests(svo_tests TEST_SPEC "[gl][vdb]" TEST_PREFIX "gl: "
  TEST_LIST svo_gl_vdb_tests PROPERTIES LABELS gl TIMEOUT 900 ENVIRONMENT "SVO_SCENES_DIR=${SVO_SHARED_SCENES_ENV}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/svo_vdb_labels.cmake
  "if(svo_cpu_vdb_tests)\n  set_tests_properties(\${svo_cpu_vdb_tests} PROPERTIES LABELS \"cpu;vdb\")\nendif()\n"
  "if(svo_gl_vdb_tests)\n  set_tests_properties(\${svo_gl_vdb_tests} PROPERTIES LABELS \"gl;vdb\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/svo_vdb_labels.cmake)

# The windowed (GLFW) context needs an X server: run it under Xvfb in its own process.
# Every test that starts one holds the resource lock "xvfb": two `xvfb-run -a` started at once
# can pick the same display number, and then one client talks to the other's server and fails
# with "Failed to open display :99" when that one exits (seen under ctest -j2).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME "window: GLFW context under Xvfb"
           COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:svo_tests> "[window]")
  set_tests_properties("window: GLFW context under Xvfb" PROPERTIES LABELS "gl;window" TIMEOUT 300
                                                                 RESOURCE_LOCK xvfb)
endif()

# The command-line program: a good run writes its outputs; bad flags and paths give clear
# errors and a non-zero exit, with no partial output. Labels: cpu for a test that needs no GL
# and no other test's output (scripts/sanitize.sh runs `ctest -L cpu` alone), gl otherwise,
# also for a check that only reads what a GL test wrote.
set(SVO_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli-out)
set(SVO_SHARED_SCENES ${PROJECT_SOURCE_DIR}/../shared/scenes)
set(SVO_CLI_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.sh)
function(svo_cli_test name labels want regex)
  add_test(NAME "cli: ${name}" COMMAND bash ${SVO_CLI_EXPECT} ${want} ${regex} ${ARGN})
  set_tests_properties("cli: ${name}" PROPERTIES LABELS "${labels}" TIMEOUT 300)
endfunction()
svo_cli_test("voxelize writes the picture and JSON" "gl;cli" ok "wrote +.*v[.]json" --
  $<TARGET_FILE:svo> voxelize -d 5 --reference -o ${SVO_CLI_OUT}/v.png --json ${SVO_CLI_OUT}/v.json
  --width 64 --height 64)
svo_cli_test("depth out of range is rejected" "cpu;cli" fail "depth.*3 not in range 4 to 10" --
  $<TARGET_FILE:svo> voxelize -d 3)
svo_cli_test("unknown mode is rejected" "cpu;cli" fail "fuzzy" --
  $<TARGET_FILE:svo> voxelize -m fuzzy)
svo_cli_test("a missing scene file is rejected" "cpu;cli" fail "no-such-scene[.]json" --
  $<TARGET_FILE:svo> voxelize ${SVO_CLI_OUT}/no-such-scene.json)
svo_cli_test("a malformed scene file is an error" "cpu;cli" fail "malformed[.]obj: line" --
  $<TARGET_FILE:svo> voxelize ${CMAKE_CURRENT_SOURCE_DIR}/data/scene/malformed.obj)
svo_cli_test("an unwritable output path is an error" "gl;cli" fail
  "error: /proc/svo-cannot-write/v[.]png: cannot write" --absent /proc/svo-cannot-write/v.png --
  $<TARGET_FILE:svo> voxelize -d 4 -o /proc/svo-cannot-write/v.png)
svo_cli_test("memory writes the table, JSON and chart" "gl;cli" ok "wrote .*memory[.]json and .*memory[.]png" --
  $<TARGET_FILE:svo> memory --depths 4,5 --out-dir ${SVO_CLI_OUT}/memory)
svo_cli_test("memory marks rows whose pools do not fit" "gl;cli" ok "needs a peak of .* but the budget is 16[.]000 MiB. the deepest depth that fits is 6" --
  $<TARGET_FILE:svo> memory --depths 7 --budget-mib 16 --out-dir ${SVO_CLI_OUT}/memory-small)
# A batch command keeps what it finished when one scene fails: the rest is measured and
# written, the failure is listed in the JSON, and the exit status is 4 (each regex below is a
# line only the measured scene prints; --status 4 says that the failed one was counted).
set(SVO_BAD_GLTF ${CMAKE_CURRENT_SOURCE_DIR}/data/scene/requires_draco.gltf)
svo_cli_test("memory goes on past a scene that fails to load" "gl;cli" fail
  "wrote .*memory-partial/memory[.]json" --status 4 --
  $<TARGET_FILE:svo> memory ${SVO_BAD_GLTF} --depths 4 --out-dir ${SVO_CLI_OUT}/memory-partial)
svo_cli_test("memory lists the failed scene in its JSON" "gl;cli" ok "KHR_draco" --
  grep -o "requires_draco[.]gltf: extensionsRequired: [^,]*KHR_draco_mesh_compression"
  ${SVO_CLI_OUT}/memory-partial/memory.json)
set_tests_properties("cli: memory lists the failed scene in its JSON" PROPERTIES
  DEPENDS "cli: memory goes on past a scene that fails to load")
svo_cli_test("bench-voxelize goes on past a scene that fails to load" "gl;cli" fail
  "stanford-bunny[.]obj +4 +cons" --status 4 --
  $<TARGET_FILE:svo> bench-voxelize --scene ${SVO_BAD_GLTF}
  --scene ${SVO_SHARED_SCENES}/bunny/stanford-bunny.obj --depths 4 --repeat 1 --no-cpu)
svo_cli_test("bench-octree goes on past a scene that fails to load" "gl;cli" fail
  "== stanford-bunny[.]obj at 16.3" --status 4 --
  $<TARGET_FILE:svo> bench-octree --scene ${SVO_BAD_GLTF}
  --scene ${SVO_SHARED_SCENES}/bunny/stanford-bunny.obj --depths 4 --dynamic-frames 0)
svo_cli_test("bench-octree runs" "gl;cli" ok "dense upd +dense mips +dense reb +oct/dns" --
  $<TARGET_FILE:svo> bench-octree --depths 4 --dynamic-frames 1)
svo_cli_test("bench-voxelize runs" "gl;cli" ok "gpu frag/s" --
  $<TARGET_FILE:svo> bench-voxelize --depths 4 --repeat 1)
svo_cli_test("export-vdb writes the default scene" "cpu;cli;vdb" ok "wrote .*default5[.]vdb" --
  $<TARGET_FILE:svo> export-vdb -d 5 --source reference --check-bounds -o ${SVO_CLI_OUT}/default5.vdb)
svo_cli_test("compare-vdb of a file with itself" "cpu;cli;vdb" ok "IoU" --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/default5.vdb ${SVO_CLI_OUT}/default5.vdb
  --max-iou-loss 0 --max-error 0)
svo_cli_test("compare-vdb of a missing file is an error" "cpu;cli;vdb" fail
  "no-such[.]vdb: no such VDB file" --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/default5.vdb ${SVO_CLI_OUT}/no-such.vdb)
svo_cli_test("compare-vdb of a file that is not VDB is an error" "cpu;cli;vdb" fail
  "CMakeLists[.]txt: not a VDB file" --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/default5.vdb ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
set_tests_properties("cli: compare-vdb of a file with itself"
  "cli: compare-vdb of a missing file is an error"
  "cli: compare-vdb of a file that is not VDB is an error" PROPERTIES
  DEPENDS "cli: export-vdb writes the default scene")

# The GPU octree exported with the reference in one run; compare-vdb passes on the pair within
# the largest tolerances of tests/test_vdb_gpu.cpp (as exported: normal 8/255 = 0.0314;
# premultiplied: emission 1/64) and fails (exit 3) on a different scene or depth.
svo_cli_test("export-vdb --source gpu writes the GPU octree and the reference" "gl;cli;vdb" ok
  "wrote .*ref5[.]vdb [(]reference" --
  $<TARGET_FILE:svo> export-vdb -d 5 --source gpu --check-bounds -o ${SVO_CLI_OUT}/gpu5.vdb
  --reference-out ${SVO_CLI_OUT}/ref5.vdb)
svo_cli_test("export-vdb of a rotated, scaled, moved scene, occupancy only" "gl;cli;vdb" ok
  "transform +scale [(]1, 0[.]8, 1[.]2[)], rotate 30 degrees about [(]1, 1, 0[)]" --
  $<TARGET_FILE:svo> export-vdb -d 5 --check-bounds --no-attributes --scale 1,0.8,1.2 --rotate 30,1,1,0
  --translate=-0.2,0.1,0 -o ${SVO_CLI_OUT}/rotated5.vdb)
svo_cli_test("compare-vdb: GPU export against the reference passes" "gl;cli;vdb" ok "IoU" --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/gpu5.vdb ${SVO_CLI_OUT}/ref5.vdb
  --max-iou-loss 0 --max-error 0.0314 --max-stored-error 0.0157)
svo_cli_test("compare-vdb: a different scene fails with exit 3" "gl;cli;vdb" fail
  "tolerance was exceeded" --status 3 --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/gpu5.vdb ${SVO_CLI_OUT}/rotated5.vdb
  --max-iou-loss 0 --max-error 0.0314)
svo_cli_test("compare-vdb: a different depth fails with exit 3" "gl;cli;vdb" fail
  "tolerance was exceeded" --status 3 --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/gpu5.vdb ${SVO_CLI_OUT}/default6.vdb
  --max-stored-error 0.0157)
svo_cli_test("export-vdb at depth 6" "gl;cli;vdb" ok "wrote .*default6[.]vdb [(]gpu" --
  $<TARGET_FILE:svo> export-vdb -d 6 -o ${SVO_CLI_OUT}/default6.vdb)
set_tests_properties("cli: compare-vdb: GPU export against the reference passes"
  "cli: compare-vdb: a different scene fails with exit 3" PROPERTIES
  DEPENDS "cli: export-vdb --source gpu writes the GPU octree and the reference;cli: export-vdb of a rotated, scaled, moved scene, occupancy only")
set_tests_properties("cli: compare-vdb: a different depth fails with exit 3" PROPERTIES
  DEPENDS "cli: export-vdb --source gpu writes the GPU octree and the reference;cli: export-vdb at depth 6")

# Bad values: clear errors naming the flag, exit 1, no file.
svo_cli_test("export-vdb --scale 0 is rejected" "cpu;cli;vdb" fail "--scale 0: a scale of 0"
  --absent ${SVO_CLI_OUT}/bad-scale.vdb --status 1 --
  $<TARGET_FILE:svo> export-vdb --scale 0 -o ${SVO_CLI_OUT}/bad-scale.vdb)
svo_cli_test("export-vdb --rotate with a zero axis is rejected" "cpu;cli;vdb" fail
  "--rotate 30,0,0,0: the axis is zero" --absent ${SVO_CLI_OUT}/bad-rotate.vdb --status 1 --
  $<TARGET_FILE:svo> export-vdb --rotate 30,0,0,0 -o ${SVO_CLI_OUT}/bad-rotate.vdb)
svo_cli_test("export-vdb --translate with two numbers is rejected" "cpu;cli;vdb" fail
  "--translate 1,2: 2 numbers. expected X,Y,Z" --absent ${SVO_CLI_OUT}/bad-translate.vdb --
  $<TARGET_FILE:svo> export-vdb --translate 1,2 -o ${SVO_CLI_OUT}/bad-translate.vdb)
svo_cli_test("export-vdb --source of an unknown kind is rejected" "cpu;cli;vdb" fail
  "--source.*cpu" --absent ${SVO_CLI_OUT}/bad-source.vdb --
  $<TARGET_FILE:svo> export-vdb --source cpu -o ${SVO_CLI_OUT}/bad-source.vdb)
svo_cli_test("export-vdb --reference-out needs the GPU source" "cpu;cli;vdb" fail
  "--reference-out .*only with --source gpu" --absent ${SVO_CLI_OUT}/bad-ref.vdb --
  $<TARGET_FILE:svo> export-vdb --source reference -o ${SVO_CLI_OUT}/a.vdb
  --reference-out ${SVO_CLI_OUT}/bad-ref.vdb)
svo_cli_test("compare-vdb --max-error below 0 is rejected" "cpu;cli;vdb" fail "--max-error" --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/default5.vdb ${SVO_CLI_OUT}/default5.vdb
  --max-error=-1)
set_tests_properties("cli: compare-vdb --max-error below 0 is rejected" PROPERTIES
  DEPENDS "cli: export-vdb writes the default scene")
svo_cli_test("export-vdb to an unwritable path is an error" "gl;cli;vdb" fail
  "/proc/svo-cannot-write/x[.]vdb: cannot write" --absent /proc/svo-cannot-write/x.vdb --
  $<TARGET_FILE:svo> export-vdb -d 4 -o /proc/svo-cannot-write/x.vdb)

svo_cli_test("render writes the PNG, PFM, parts and JSON" "gl;cli;render" ok
  "wrote +.*render-parts/.*ao.*[.]pfm" --
  $<TARGET_FILE:svo> render --width 64 --height 64 --shadow-res 64 -o ${SVO_CLI_OUT}/render.png
  --pfm ${SVO_CLI_OUT}/render.pfm --parts-dir ${SVO_CLI_OUT}/render-parts
  --json ${SVO_CLI_OUT}/render.json)
# The depth is planned before any GPU work: a depth over the budget is refused with the pool,
# the bytes and the deepest depth that fits, and nothing is written; -d auto picks that depth.
svo_cli_test("render refuses a depth over the budget" "gl;cli;render" fail
  "needs a peak of .* MiB .*the largest pool: .*the deepest depth that fits is 5 [(]32"
  --absent ${SVO_CLI_OUT}/render-over.png --
  $<TARGET_FILE:svo> render -d 8 --budget-mib 4 --width 32 --height 32 -o ${SVO_CLI_OUT}/render-over.png)
svo_cli_test("render -d auto picks the deepest depth that fits" "gl;cli;render" ok
  "-d auto: depth 5 [(]32.3[)]: .* fits the 4[.]000 MiB budget .*depth 6 [(]64.3[)] would need" --
  $<TARGET_FILE:svo> render -d auto --budget-mib 4 --width 32 --height 32 --shadow-res 64
  -o ${SVO_CLI_OUT}/render-auto.png)
svo_cli_test("render -d rejects what is not a depth" "cpu;cli;render" fail
  "expected auto or a depth from 4 to 10, got 'deep'" -- $<TARGET_FILE:svo> render -d deep)
svo_cli_test("render lights a scene without lights" "gl;cli;render" ok
  "has no light: added a point light above it" --
  $<TARGET_FILE:svo> render ${SVO_SHARED_SCENES}/bunny/stanford-bunny.obj -d 4 --width 32
  --height 32 --shadow-res 32 -o ${SVO_CLI_OUT}/bunny-lit.png)
svo_cli_test("render --no-default-light leaves it unlit" "gl;cli;render" ok
  "has no lights: only emission and the ambient term show" --
  $<TARGET_FILE:svo> render ${SVO_SHARED_SCENES}/bunny/stanford-bunny.obj -d 4 --width 32
  --height 32 --shadow-res 32 --no-default-light -o ${SVO_CLI_OUT}/bunny-unlit.png)
svo_cli_test("render names a required glTF extension it cannot read" "cpu;cli;render" fail
  "requires_draco[.]gltf: extensionsRequired: requires the extension KHR_draco_mesh_compression" --
  $<TARGET_FILE:svo> render ${SVO_BAD_GLTF} -o ${SVO_CLI_OUT}/draco.png)
svo_cli_test("render rejects a bad width" "cpu;cli;render" fail "--width: Value 0 not in range 16 to 8192" --
  $<TARGET_FILE:svo> render --width 0)
svo_cli_test("render rejects a missing scene file" "cpu;cli;render" fail "no-such-scene[.]json" --
  $<TARGET_FILE:svo> render ${SVO_CLI_OUT}/no-such-scene.json)
svo_cli_test("render rejects an unknown tone map" "cpu;cli;render" fail "--tonemap: .*fuzzy" --
  $<TARGET_FILE:svo> render --tonemap fuzzy)
svo_cli_test("render rejects an unwritable output path" "cpu;cli;render" fail
  "error: -o: /proc/svo-cannot-write/r[.]png: cannot write" --absent /proc/svo-cannot-write/r.png --
  $<TARGET_FILE:svo> render -o /proc/svo-cannot-write/r.png)
svo_cli_test("render writes nothing when one output path is unwritable" "cpu;cli;render" fail
  "error: --pfm: /proc/svo-cannot-write/r[.]pfm: cannot write" --absent ${SVO_CLI_OUT}/render-none.png --
  $<TARGET_FILE:svo> render --width 16 --height 16 -o ${SVO_CLI_OUT}/render-none.png
  --pfm /proc/svo-cannot-write/r.pfm)

# The cone tracer through the command line: every switch, small sizes; bad values rejected.
svo_cli_test("render with soft shadows, no skipping, the icosahedron cones" "gl;cli;render" ok
  "cones +icosahedron 6 set.*skipping off.*shadows cones" --
  $<TARGET_FILE:svo> render --width 32 --height 32 -d 4 --shadow-res 64 --cones 6 --no-skip
  --soft-shadows --indirect-scale 2 -o ${SVO_CLI_OUT}/render-gi.png)
svo_cli_test("render with every cone effect off" "gl;cli;render" ok
  "indirect off, glossy off, AO off" --
  $<TARGET_FILE:svo> render --width 32 --height 32 -d 4 --shadow-res 64 --no-indirect --no-glossy
  --no-ao -o ${SVO_CLI_OUT}/render-direct.png)
# --no-indirect means what it means in the demo: the indirect light is off, the diffuse cones
# still run for AO (samples > 0); and the blend factors have the demo's ranges.
svo_cli_test("render --no-indirect keeps AO, as the demo" "gl;cli;render" ok
  "indirect off, glossy off, AO on, shadows maps. [1-9][0-9]* samples" --
  $<TARGET_FILE:svo> render --width 32 --height 32 -d 4 --shadow-res 64 --no-indirect --no-glossy
  -o ${SVO_CLI_OUT}/render-ao-only.png)
svo_cli_test("render rejects a blend factor out of the demo's range" "cpu;cli;render" fail
  "--w-ao: Value 2 not in range 0[.0]* to 1" --
  $<TARGET_FILE:svo> render --w-ao 2 -o ${SVO_CLI_OUT}/render-bad-weight.png)
svo_cli_test("render rejects an unknown cone set" "cpu;cli;render" fail "--cones: 5 not in" --
  $<TARGET_FILE:svo> render --cones 5)
svo_cli_test("render rejects a cone aperture out of range" "cpu;cli;render" fail
  "--aperture: Value 0 not in range" -- $<TARGET_FILE:svo> render --aperture 0)
svo_cli_test("bench-cones runs" "gl;cli;render" ok "samples/s" --
  $<TARGET_FILE:svo> bench-cones --depths 4 --sizes 32 --repeat 1 --store octree)

# The dense store of the seed thesis (docs/dense.md) through every command.
svo_cli_test("render --store dense" "gl;cli;render;dense" ok
  "dense store +16.3, [0-9]+ voxels" --
  $<TARGET_FILE:svo> render --store dense -d 4 --width 32 --height 32 --shadow-res 64
  -o ${SVO_CLI_OUT}/render-dense.png --json ${SVO_CLI_OUT}/render-dense.json)
svo_cli_test("render --store dense --dense-plain" "gl;cli;render;dense" ok
  "plain trilinear lookup" --
  $<TARGET_FILE:svo> render --store dense --dense-plain -d 4 --width 32 --height 32
  --shadow-res 64 --no-skip -o ${SVO_CLI_OUT}/render-dense-plain.png)
svo_cli_test("render --bounces 2 gathers a second bounce into the radiance" "gl;cli;render" ok
  "radiance[.]bounce +[0-9.]+ ms" --
  $<TARGET_FILE:svo> render -d 4 --width 32 --height 32 --shadow-res 64 --bounces 2
  -o ${SVO_CLI_OUT}/render-bounces.png)
svo_cli_test("render refuses more than one bounce with the dense store" "gl;cli;render;dense" fail
  "--bounces 2: more than one bounce needs the octree store" --
  $<TARGET_FILE:svo> render --store dense -d 4 --bounces 2 -o ${SVO_CLI_OUT}/render-dense-b2.png)
svo_cli_test("render rejects a bounce count out of range" "cpu;cli;render" fail
  "--bounces: Value 0 not in range 1 to 8" --
  $<TARGET_FILE:svo> render --bounces 0 -o ${SVO_CLI_OUT}/render-b0.png)
svo_cli_test("render rejects an unknown store" "cpu;cli;render;dense" fail "--store: fuzzy not in" --
  $<TARGET_FILE:svo> render --store fuzzy)
svo_cli_test("bench-cones times both stores in one run, with ratios" "gl;cli;render;dense" ok
  "ratio +16.3 +32.2 .*x" --
  $<TARGET_FILE:svo> bench-cones --depths 4 --sizes 32 --repeat 1 --store octree,dense)
svo_cli_test("export-vdb --store dense writes the dense store and the octree" "gl;cli;vdb;dense" ok
  "wrote .*octree-of-dense5[.]vdb [(]gpu" --
  $<TARGET_FILE:svo> export-vdb -d 5 --store dense -o ${SVO_CLI_OUT}/dense5.vdb
  --octree-out ${SVO_CLI_OUT}/octree-of-dense5.vdb)
# Same cells at every level; the values as the leaves store them within 2/255 at level 5 and 4
# (the coarser levels differ by the filters: docs/dense.md), so the whole file fails --max-stored-error.
svo_cli_test("compare-vdb: the dense store and the octree have the same cells" "gl;cli;vdb;dense" ok
  "radiance mean/max" --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/octree-of-dense5.vdb ${SVO_CLI_OUT}/dense5.vdb
  --max-iou-loss 0)
svo_cli_test("compare-vdb: the dense store's coarse levels are filtered otherwise" "gl;cli;vdb;dense" fail
  "tolerance was exceeded" --status 3 --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/octree-of-dense5.vdb ${SVO_CLI_OUT}/dense5.vdb
  --max-stored-error 0.0079)
set_tests_properties("cli: compare-vdb: the dense store and the octree have the same cells"
  "cli: compare-vdb: the dense store's coarse levels are filtered otherwise" PROPERTIES
  DEPENDS "cli: export-vdb --store dense writes the dense store and the octree")
svo_cli_test("export-vdb --store dense needs the GPU source" "cpu;cli;vdb;dense" fail
  "--store dense: only with --source gpu" --absent ${SVO_CLI_OUT}/bad-dense.vdb --
  $<TARGET_FILE:svo> export-vdb --store dense --source reference -o ${SVO_CLI_OUT}/bad-dense.vdb)
svo_cli_test("memory reports the dense store measured and by formula" "gl;cli;dense" ok
  "dense store: the seed-layout store as built" --
  $<TARGET_FILE:svo> memory --depths 4 --out-dir ${SVO_CLI_OUT}/memory-dense)
add_test(NAME "cli: memory JSON: the dense store's measurement agrees with its formula"
  COMMAND /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); r=d['rows']; assert r and all(x['dense_store']['measured'] and x['dense_store']['agree'] and x['dense_store']['measured_bytes'] == x['dense_store']['formula_bytes'] > 0 for x in r), r; print('agree', len(r))"
  ${SVO_CLI_OUT}/memory-dense/memory.json)
set_tests_properties("cli: memory JSON: the dense store's measurement agrees with its formula"
  PROPERTIES LABELS "gl;cli;dense" TIMEOUT 60)
set_tests_properties("cli: memory JSON: the dense store's measurement agrees with its formula"
  PROPERTIES DEPENDS "cli: memory reports the dense store measured and by formula")
svo_cli_test("study rejects an unknown store" "cpu;cli;study;dense" fail "--store: sparse not in" --
  $<TARGET_FILE:svo> study --store sparse)
svo_cli_test("study refuses more than one bounce with the dense store" "gl;cli;study;dense" fail
  "--bounces 2: more than one bounce needs the octree store"
  --absent ${SVO_CLI_OUT}/study-dense-b2 --
  $<TARGET_FILE:svo> study --store dense --bounces 2 --out-dir ${SVO_CLI_OUT}/study-dense-b2
  --cache-dir ${SVO_CLI_OUT}/study-dense-b2-cache)
# Every depth of a sweep is planned before the reference is made: one over the budget stops
# the study at once, naming the store, the depth and the deepest that fits (no reference run,
# no output folder).
svo_cli_test("study refuses a depth over the budget before the reference" "gl;cli;study" fail
  "study: the octree at depth 9 .*the deepest depth that fits is 5"
  --absent ${SVO_CLI_OUT}/study-over --
  $<TARGET_FILE:svo> study --depths 5,9 --budget-mib 4 --out-dir ${SVO_CLI_OUT}/study-over
  --cache-dir ${SVO_CLI_OUT}/study-over-cache)
svo_cli_test("export-vdb of the GPU octree writes radiance grids" "gl;cli;vdb" ok
  "download nodes, bricks and radiance" --
  $<TARGET_FILE:svo> export-vdb -d 4 -o ${SVO_CLI_OUT}/radiance4.vdb)
# The interactive demo as a process under Xvfb: a scripted camera path, the dynamic object's
# movement, a real screenshot, every view without a GL error; and its input errors.
if(XVFB_RUN)
  add_test(NAME "demo: svo demo under Xvfb (scripted path, screenshot, views)"
           COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:svo_tests> "[demo-window]")
  set_tests_properties("demo: svo demo under Xvfb (scripted path, screenshot, views)" PROPERTIES
    LABELS "gl;window;demo" TIMEOUT 600 RESOURCE_LOCK xvfb)
endif()
svo_cli_test("demo rejects a missing camera path file" "cpu;cli;demo" fail
  "--camera-path: .*no-such-path[.]txt: cannot open" --
  $<TARGET_FILE:svo> demo --camera-path ${SVO_CLI_OUT}/no-such-path.txt)
svo_cli_test("demo rejects a malformed camera path file" "cpu;cli;demo" fail
  "--camera-path: .*bad-path[.]txt:3: 'zero' is not a number" --
  $<TARGET_FILE:svo> demo --camera-path ${CMAKE_CURRENT_SOURCE_DIR}/data/demo/bad-path.txt)
svo_cli_test("demo rejects an unknown view" "cpu;cli;demo" fail "--view: 'fuzzy' is not a view" --
  $<TARGET_FILE:svo> demo --view fuzzy)
svo_cli_test("demo rejects a screenshot that is not a PNG" "cpu;cli;demo" fail
  "--screenshot: .*shot[.]jpg: expected a [.]png" --
  $<TARGET_FILE:svo> demo --screenshot ${SVO_CLI_OUT}/shot.jpg)

# The reference path tracer through the command line (docs/reference.md): a small run writes
# every part, the second identical run reuses the cache; bad values and paths fail by name and
# leave nothing behind.
svo_cli_test("reference writes the parts, previews and JSON" "cpu;cli;reference" ok
  "wrote .*reference-run/[{]direct,indirect-diffuse,glossy,ao,total,emission[}][.]pfm" --
  $<TARGET_FILE:svo> reference --width 24 --height 16 --spp 16 --target-rse 0 -d 5
  --out-dir ${SVO_CLI_OUT}/reference-run --no-cache --json ${SVO_CLI_OUT}/reference-run.json)
svo_cli_test("reference wrote every file" "cpu;cli;reference" ok
  "ao-stderr[.]pfm.*ao[.]pfm.*direct[.]pfm.*indirect-diffuse[.]pfm.*mesh-id[.]pfm.*reference[.]json.*total[.]pfm" --
  bash -c "ls ${SVO_CLI_OUT}/reference-run | tr '\\n' ' '")
svo_cli_test("reference JSON holds the noise per part" "cpu;cli;reference" ok
  "\"indirect-diffuse\": [{]" -- cat ${SVO_CLI_OUT}/reference-run.json)
set_tests_properties("cli: reference wrote every file" "cli: reference JSON holds the noise per part"
  PROPERTIES DEPENDS "cli: reference writes the parts, previews and JSON")
svo_cli_test("reference stores a run in the cache" "cpu;cli;reference" ok
  "cache +stored .*reference-cache/default-16x16-" --
  bash -c "rm -rf ${SVO_CLI_OUT}/reference-cache && exec $<TARGET_FILE:svo> reference --width 16 --height 16 --spp 8 --target-rse 0 --out-dir ${SVO_CLI_OUT}/reference-cached --cache-dir ${SVO_CLI_OUT}/reference-cache")
svo_cli_test("reference reuses the cached run" "cpu;cli;reference" ok
  "cache +reused .*reference-cache/default-16x16-" --
  $<TARGET_FILE:svo> reference --width 16 --height 16 --spp 8 --target-rse 0
  --out-dir ${SVO_CLI_OUT}/reference-cached --cache-dir ${SVO_CLI_OUT}/reference-cache)
set_tests_properties("cli: reference reuses the cached run" PROPERTIES
  DEPENDS "cli: reference stores a run in the cache")
svo_cli_test("reference lights a scene without lights" "cpu;cli;reference" ok
  "has no light: added a point light above it" --
  $<TARGET_FILE:svo> reference ${SVO_SHARED_SCENES}/bunny/stanford-bunny.obj --width 16
  --height 16 --spp 2 --target-rse 0 --no-cache --out-dir ${SVO_CLI_OUT}/reference-bunny)
svo_cli_test("reference rejects bounces out of range" "cpu;cli;reference" fail
  "--bounces: Value 0 not in range 1 to 64" -- $<TARGET_FILE:svo> reference --bounces 0)
svo_cli_test("reference rejects a target noise out of range" "cpu;cli;reference" fail
  "--target-rse: Value 2 not in range 0[.0]* to 1" -- $<TARGET_FILE:svo> reference --target-rse 2)
svo_cli_test("reference rejects zero samples" "cpu;cli;reference" fail
  "--spp: Value 0 not in range 1 to" -- $<TARGET_FILE:svo> reference --spp 0)
svo_cli_test("reference rejects a missing scene file" "cpu;cli;reference" fail "no-such-scene[.]json" --
  $<TARGET_FILE:svo> reference ${SVO_CLI_OUT}/no-such-scene.json)
svo_cli_test("reference rejects an unwritable output folder" "cpu;cli;reference" fail
  "error: --out-dir: /proc/svo-cannot-write/ref: cannot write" --absent /proc/svo-cannot-write/ref --
  $<TARGET_FILE:svo> reference --width 16 --height 16 --spp 2 --out-dir /proc/svo-cannot-write/ref)
svo_cli_test("reference writes nothing when the JSON path is unwritable" "cpu;cli;reference" fail
  "error: --json: /proc/svo-cannot-write: cannot write" --absent ${SVO_CLI_OUT}/reference-none/total.pfm --
  $<TARGET_FILE:svo> reference --width 16 --height 16 --spp 2 --no-cache
  --out-dir ${SVO_CLI_OUT}/reference-none --json /proc/svo-cannot-write/r.json)
svo_cli_test("reference rejects an output folder that is a file" "cpu;cli;reference" fail
  "error: --out-dir: .*CMakeLists[.]txt is a file, expected a folder" --
  $<TARGET_FILE:svo> reference --out-dir ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)

# The speed-accuracy study: a small sweep (two depths, one setting at a time, the indirect
# light at full and half resolution) against a noisy reference at 32x32 writes its JSON, CSV,
# report and charts; a second test reads them back.
svo_cli_test("study writes its data, report and charts" "gl;cli;study" ok
  "wrote .*study-small/chart-indirect-diffuse[.]png" --
  $<TARGET_FILE:svo> study --depths 4,5 --width 32 --height 32 --reference-rse 0.05
  --out-dir ${SVO_CLI_OUT}/study-small --cache-dir ${SVO_CLI_OUT}/reference-cache)
add_test(NAME "cli: the study's files hold every configuration"
  COMMAND /usr/bin/python3 -c "import csv,json,sys; d=json.load(open(sys.argv[1])); c=d['configurations']; assert len(c) == 32, len(c); assert all('indirect-diffuse' in x['errors'] and x['frame_ms'] > 0 for x in c); assert sum(x['parameters']['store'] == 'dense' for x in c) == 16; assert sum(x['parameters']['indirect_scale'] == 2 for x in c) == 4; assert len(d['store_ratios']) == 16 and all(r['passes']['cones'] > 0 for r in d['store_ratios']); rows=list(csv.DictReader(open(sys.argv[2]))); assert len(rows) >= 32 * 4, len(rows); md=open(sys.argv[3]).read(); assert 'D5 7c' in md and 'dense 32' in md and '/2' in md; print('ok', len(c), 'configurations', len(rows), 'rows')"
  ${SVO_CLI_OUT}/study-small/study.json ${SVO_CLI_OUT}/study-small/study.csv
  ${SVO_CLI_OUT}/study-small/study.md)
set_tests_properties("cli: the study's files hold every configuration" PROPERTIES
  LABELS "gl;cli;study" DEPENDS "cli: study writes its data, report and charts" TIMEOUT 60)
svo_cli_test("study rejects an unknown grid" "cpu;cli;study" fail "--grid: diagonal" --
  $<TARGET_FILE:svo> study --grid diagonal)
svo_cli_test("study rejects an unwritable output folder" "cpu;cli;study" fail
  "--out-dir: /proc/svo-cannot-write: cannot write" --
  $<TARGET_FILE:svo> study --out-dir /proc/svo-cannot-write)


# Inputs that must give a clear error (issue 17). An output that is also an input is refused
# before any work and the input is left as it was (each test works on a copy in cli-out).
set(SVO_ROBUST_SCENE ${CMAKE_CURRENT_SOURCE_DIR}/data/scene/two_shapes.obj)
svo_cli_test("voxelize rejects an unknown mode, naming the flag and the choices" "cpu;cli;robust"
  fail "--mode: fat not in [{]conservative,thin[}]" -- $<TARGET_FILE:svo> voxelize -m fat)
svo_cli_test("voxelize takes its mode in any case" "gl;cli" ok "grid: 32\\^3 voxels .*, thin" --
  $<TARGET_FILE:svo> voxelize -d 5 -m THIN -o ${SVO_CLI_OUT}/voxelize-thin.png)
svo_cli_test("voxelize refuses -o equal to the scene" "cpu;cli;robust" fail
  "-o: .*robust-in/v[.]obj is also the scene" --status 1 --
  bash -c "mkdir -p ${SVO_CLI_OUT}/robust-in && cp ${SVO_ROBUST_SCENE} ${CMAKE_CURRENT_SOURCE_DIR}/data/scene/two_shapes.mtl ${SVO_CLI_OUT}/robust-in/ && cp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/v.obj && $<TARGET_FILE:svo> voxelize ${SVO_CLI_OUT}/robust-in/v.obj -o ${SVO_CLI_OUT}/robust-in/v.obj; s=$?; cmp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/v.obj && exit $s")
svo_cli_test("voxelize refuses --json equal to the scene" "cpu;cli;robust" fail
  "--json: .*robust-in/j[.]obj is also the scene" --status 1 --
  bash -c "mkdir -p ${SVO_CLI_OUT}/robust-in && cp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/j.obj && $<TARGET_FILE:svo> voxelize ${SVO_CLI_OUT}/robust-in/j.obj -o ${SVO_CLI_OUT}/robust-in/j.png --json ${SVO_CLI_OUT}/robust-in/j.obj; s=$?; cmp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/j.obj && exit $s")
svo_cli_test("render refuses -o equal to the scene" "cpu;cli;robust" fail
  "-o: .*robust-in/r[.]obj is also the scene" --status 1 --
  bash -c "mkdir -p ${SVO_CLI_OUT}/robust-in && cp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/r.obj && $<TARGET_FILE:svo> render ${SVO_CLI_OUT}/robust-in/r.obj -o ${SVO_CLI_OUT}/robust-in/r.obj; s=$?; cmp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/r.obj && exit $s")
svo_cli_test("render refuses --pfm equal to -o" "cpu;cli;robust" fail
  "--pfm: .*robust-same[.]png is also -o" --status 1 --
  $<TARGET_FILE:svo> render -o ${SVO_CLI_OUT}/robust-same.png --pfm ${SVO_CLI_OUT}/robust-same.png)
svo_cli_test("export-vdb refuses -o equal to the scene" "cpu;cli;vdb;robust" fail
  "-o: .*robust-in/e[.]obj is also the scene" --status 1 --
  bash -c "mkdir -p ${SVO_CLI_OUT}/robust-in && cp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/e.obj && $<TARGET_FILE:svo> export-vdb ${SVO_CLI_OUT}/robust-in/e.obj --source reference -o ${SVO_CLI_OUT}/robust-in/e.obj; s=$?; cmp ${SVO_ROBUST_SCENE} ${SVO_CLI_OUT}/robust-in/e.obj && exit $s")
svo_cli_test("export-vdb refuses --reference-out equal to -o" "cpu;cli;vdb;robust" fail
  "--reference-out: .*robust-twice[.]vdb is also -o" --status 1 --
  $<TARGET_FILE:svo> export-vdb -o ${SVO_CLI_OUT}/robust-twice.vdb --reference-out ${SVO_CLI_OUT}/robust-twice.vdb)
svo_cli_test("compare-vdb refuses --json equal to an input" "cpu;cli;vdb;robust" fail
  "--json: .*default5[.]vdb is also input a" --status 1 --
  $<TARGET_FILE:svo> compare-vdb ${SVO_CLI_OUT}/default5.vdb ${SVO_CLI_OUT}/default5.vdb
  --json ${SVO_CLI_OUT}/default5.vdb)
set_tests_properties("cli: compare-vdb refuses --json equal to an input" PROPERTIES
  DEPENDS "cli: export-vdb writes the default scene")
svo_cli_test("render refuses -o naming a folder" "cpu;cli;robust" fail
  "-o: .*tests/? is a folder, expected a file name" --status 1 --
  $<TARGET_FILE:svo> render -o ${CMAKE_CURRENT_SOURCE_DIR})
svo_cli_test("voxelize refuses -o naming a folder" "cpu;cli;robust" fail
  "-o: .*tests/? is a folder, expected a file name" --status 1 --
  $<TARGET_FILE:svo> voxelize -o ${CMAKE_CURRENT_SOURCE_DIR})
# NaN and infinity: CLI::Range and NonNegativeNumber let NaN through (every comparison is false).
foreach(bad "--exposure;nan" "--exposure;inf" "--ambient;inf" "--ambient;nan" "--w-direct;nan"
        "--w-ao;1e999" "--camera-position;0,nan,3" "--camera-target;1e999,0,0" "--fov;nan")
  list(GET bad 0 flag)
  list(GET bad 1 value)
  svo_cli_test("render refuses ${flag} ${value}" "cpu;cli;robust" fail
    "${flag}: .*(is not a finite number|Value (inf|1e999) not in range)" --status 105 --
    $<TARGET_FILE:svo> render ${flag} ${value} -o ${SVO_CLI_OUT}/robust-nan.png)
endforeach()
svo_cli_test("demo refuses --exposure nan" "cpu;cli;robust" fail
  "--exposure: 'nan' is not a finite number" -- $<TARGET_FILE:svo> demo --exposure nan)
svo_cli_test("compare-vdb refuses --max-error nan" "cpu;cli;vdb;robust" fail
  "--max-error: 'nan' is not a finite number" --
  $<TARGET_FILE:svo> compare-vdb a.vdb b.vdb --max-error nan)
svo_cli_test("compare-vdb refuses --max-error inf" "cpu;cli;vdb;robust" fail
  "--max-error: .*inf" --
  $<TARGET_FILE:svo> compare-vdb a.vdb b.vdb --max-error inf)
svo_cli_test("reference refuses --camera-position with nan" "cpu;cli;robust" fail
  "--camera-position: 'nan' is not a finite number" --
  $<TARGET_FILE:svo> reference --camera-position nan,0,0)
# A camera looking straight down: its default up (+y) is parallel to the view.
svo_cli_test("render picks another up for a camera looking straight down" "gl;cli;robust" ok
  "camera: the camera's up [(]0, 1, 0[)] is parallel to its view direction [(]0, -1, 0[)]: using up [(]0, 0, -1[)]" --
  $<TARGET_FILE:svo> render -d 4 --width 32 --height 32 --shadow-res 32 --camera-position 0,1.5,0
  --camera-target 0,0,0 -o ${SVO_CLI_OUT}/robust-down.png)
# A scene file whose name is not UTF-8: the JSON stats hold U+FFFD for the bad byte, the run
# succeeds and writes both files (it used to fail in the JSON library after the PNG).
svo_cli_test("voxelize --json with a scene name that is not UTF-8" "gl;cli;robust" ok
  "wrote .*robust-utf8[.]json" --
  bash -c "d=${SVO_CLI_OUT}/robust-utf8 && mkdir -p $d && cp ${SVO_ROBUST_SCENE} ${CMAKE_CURRENT_SOURCE_DIR}/data/scene/two_shapes.mtl $d/ && cp ${SVO_ROBUST_SCENE} $d/bad$'\\xff'name.obj && rm -f ${SVO_CLI_OUT}/robust-utf8.json && $<TARGET_FILE:svo> voxelize -d 4 --width 32 --height 32 $d/bad$'\\xff'name.obj -o ${SVO_CLI_OUT}/robust-utf8.png --json ${SVO_CLI_OUT}/robust-utf8.json && python3 -m json.tool ${SVO_CLI_OUT}/robust-utf8.json > /dev/null")
svo_cli_test("render --json with a scene name that is not UTF-8" "gl;cli;robust" ok
  "wrote .*robust-utf8-render[.]json" --
  bash -c "d=${SVO_CLI_OUT}/robust-utf8 && mkdir -p $d && cp ${SVO_ROBUST_SCENE} ${CMAKE_CURRENT_SOURCE_DIR}/data/scene/two_shapes.mtl $d/ && cp ${SVO_ROBUST_SCENE} $d/bad$'\\xfe'render.obj && $<TARGET_FILE:svo> render -d 4 --width 32 --height 32 --shadow-res 32 $d/bad$'\\xfe'render.obj -o ${SVO_CLI_OUT}/robust-utf8-render.png --json ${SVO_CLI_OUT}/robust-utf8-render.json && python3 -m json.tool ${SVO_CLI_OUT}/robust-utf8-render.json > /dev/null")
# Soak (short): 30 frames, the resident memory per frame flat (least-squares slope after the
# first tenth below 64 KiB/frame), no GL error after any frame (checked by render itself).
svo_cli_test("render soak" "gl;cli;robust" ok
  "soak: 30 frames, resident memory .* slope -?[0-9.]+ KiB/frame" --
  $<TARGET_FILE:svo> render -d 4 --width 32 --height 32 --shadow-res 32 --frames 30
  -o ${SVO_CLI_OUT}/robust-soak.png --json ${SVO_CLI_OUT}/robust-soak.json)
add_test(NAME "cli: render soak memory is flat"
  COMMAND /usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['soak']; print(s); assert s['frames'] == 30; assert s['rss_slope_kib_per_frame'] < 64, s"
  ${SVO_CLI_OUT}/robust-soak.json)
set_tests_properties("cli: render soak memory is flat" PROPERTIES
  LABELS "gl;cli;robust" DEPENDS "cli: render soak" TIMEOUT 60)
# The demo's scripted path (the orbit, the dynamic object moving) as a soak: 60 frames under
# Xvfb, GL errors checked after every frame by the demo itself, memory per frame flat.
if(XVFB_RUN)
  add_test(NAME "demo: soak on the scripted path, memory flat"
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/soak_check.py 60 64 --
    ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:svo> demo -d 4 --width 64 --height 48
    --shadow-res 64 --camera-path orbit --time-step 0.033 --frames 60 --no-ui)
  set_tests_properties("demo: soak on the scripted path, memory flat" PROPERTIES
    LABELS "gl;window;demo;robust" TIMEOUT 300 RESOURCE_LOCK xvfb)
  # The demo plans its starting depth like render: over the budget it stops before the build.
  svo_cli_test("demo refuses a depth over the budget" "gl;cli;window;demo" fail
    "demo: the octree at depth 8 .*the deepest depth that fits is 5" --
    ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:svo> demo -d 8 --budget-mib 4
    --width 64 --height 48 --frames 1 --no-ui)
  set_tests_properties("cli: demo refuses a depth over the budget" PROPERTIES RESOURCE_LOCK xvfb)
endif()

# Where the indirect light's error comes from (svo cone-check): on a closed box of uniform
# emission and no reflection, every ray and every cone sees radiance 1, so the ray-cast
# hemisphere and cone-model estimates are exactly 1 (the cone model to the float weights,
# 1e-6), so the cone model's per-point mean relative error is 0, and the tracer's is at least
# its mean's relative error (|mean - 1| <= mean |x - 1|). The cone tracer's own value there, a known shortfall, is measured by "a point inside
# a closed emissive box gathers the walls' radiance" in svo_tests.
svo_cli_test("cone-check writes its table and JSON" "gl;cli;accuracy" ok
  "all +[0-9]+ +1[.]0000 +1[.]0000 " --
  $<TARGET_FILE:svo> cone-check ${CMAKE_CURRENT_SOURCE_DIR}/data/cone-check/emissive-box.json
  --stride 16 --cone-rays 64 --hemisphere-rays 64 --step 0.25 --json ${SVO_CLI_OUT}/cone-check-box.json)
add_test(NAME "cli: cone-check: the ray-cast estimates are exact in the emissive box"
  COMMAND /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); s=list(d['surfaces'].values()) + [d['all']]; assert len(s) >= 4 and d['all']['points'] > 0; bad=[x for x in s if abs(x['hemisphere'] - 1) > 1e-9 or abs(x['cone_model'] - 1) > 1e-6 or not all(abs(c['truth_radiance'] - 1) < 1e-9 and abs(c['truth_hit_fraction'] - 1) < 1e-9 for c in x['cones'])]; assert not bad, bad; assert abs(sum(c['weight'] for c in d['all']['cones']) - 3.14159265) < 1e-4; bad=[x for x in s if x['cone_model_mean_relative_error'] > 1e-6 or x['tracer_mean_relative_error'] < abs(x['tracer'] - 1) / 1.01 - 1e-9]; assert not bad, bad; assert d['step_factor'] == 0.25, d['step_factor']; assert d['voxel_mode'] == 'conservative', d['voxel_mode']; print('exact on', d['all']['points'], 'points; tracer', d['all']['tracer'])"
  ${SVO_CLI_OUT}/cone-check-box.json)
set_tests_properties("cli: cone-check: the ray-cast estimates are exact in the emissive box"
  PROPERTIES LABELS "gl;cli;accuracy" DEPENDS "cli: cone-check writes its table and JSON" TIMEOUT 60)
svo_cli_test("cone-check rejects a stride of 0" "cpu;cli;accuracy" fail "--stride: Value 0 not in range 1 to 256" --
  $<TARGET_FILE:svo> cone-check --stride 0)
# The thin voxelization reaches the store the cones trace: on the default Cornell box at 32^3
# it keeps fewer voxels than the conservative one (slanted faces; docs/stability.md).
svo_cli_test("cone-check measures in the thin voxelization" "gl;cli;accuracy" ok
  "depth 5, octree store, thin voxelization [(][0-9]+ voxels[)], 7 cones 60 deg" --
  $<TARGET_FILE:svo> cone-check -d 5 --stride 32 --cone-rays 16 --hemisphere-rays 16
  --voxel-mode thin --json ${SVO_CLI_OUT}/cone-check-thin.json)
svo_cli_test("cone-check measures in the conservative voxelization" "gl;cli;accuracy" ok
  "depth 5, octree store, conservative voxelization" --
  $<TARGET_FILE:svo> cone-check -d 5 --stride 32 --cone-rays 16 --hemisphere-rays 16
  --json ${SVO_CLI_OUT}/cone-check-conservative.json)
add_test(NAME "cli: cone-check: the thin voxelization keeps fewer voxels of the Cornell box"
  COMMAND /usr/bin/python3 -c "import json,sys; t=json.load(open(sys.argv[1])); c=json.load(open(sys.argv[2])); assert t['voxel_mode'] == 'thin' and c['voxel_mode'] == 'conservative', (t['voxel_mode'], c['voxel_mode']); assert 0 < t['voxels'] < c['voxels'], (t['voxels'], c['voxels']); print('thin', t['voxels'], 'conservative', c['voxels'])"
  ${SVO_CLI_OUT}/cone-check-thin.json ${SVO_CLI_OUT}/cone-check-conservative.json)
set_tests_properties("cli: cone-check: the thin voxelization keeps fewer voxels of the Cornell box"
  PROPERTIES LABELS "gl;cli;accuracy" TIMEOUT 60
  DEPENDS "cli: cone-check measures in the thin voxelization;cli: cone-check measures in the conservative voxelization")
svo_cli_test("cone-check rejects an unknown voxel mode" "cpu;cli;accuracy" fail
  "--voxel-mode: fat not in" -- $<TARGET_FILE:svo> cone-check --voxel-mode fat)
svo_cli_test("stability rejects an unknown voxel mode" "cpu;cli;stability" fail
  "--voxel-mode: fat not in" -- $<TARGET_FILE:svo> stability --voxel-mode fat)
svo_cli_test("cone-check rejects a step of 0" "cpu;cli;accuracy" fail
  "--step: Value 0 not in range 0[.]1" -- $<TARGET_FILE:svo> cone-check --step 0)
svo_cli_test("cone-check rejects an unknown store" "cpu;cli;accuracy" fail "--store: sparse not in" --
  $<TARGET_FILE:svo> cone-check --store sparse)
svo_cli_test("cone-check refuses its scene as the JSON output" "cpu;cli;accuracy" fail
  "--json: .* is also the scene" --
  $<TARGET_FILE:svo> cone-check ${CMAKE_CURRENT_SOURCE_DIR}/data/cone-check/emissive-box.json
  --json ${CMAKE_CURRENT_SOURCE_DIR}/data/cone-check/emissive-box.json)

# Stability (svo stability): light leaking through walls a quarter of a voxel to four voxels
# thick. The right room's one-bounce light is 0 by construction, so the rays' leak must be
# exactly 0; in the furnace case every surface's rays see exactly 1. The cones' leak and their
# per-surface light are held to bounds set from their measurement (tests/stability_cases_check.py
# says each and why).
svo_cli_test("stability measures light leaking" "gl;cli;stability" ok "wrote .*stability[.]json" --
  $<TARGET_FILE:svo> stability --scenes-dir ${PROJECT_SOURCE_DIR}/scenes/stability --store octree
  --stride 16 --cone-rays 32 --motion-steps 4 --json ${SVO_CLI_OUT}/stability.json)
add_test(NAME "cli: stability: the rays see no leak, the cones less through thicker walls, and the cases per surface"
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability_cases_check.py
  ${SVO_CLI_OUT}/stability.json)
set_tests_properties("cli: stability: the rays see no leak, the cones less through thicker walls, and the cases per surface"
  PROPERTIES LABELS "gl;cli;stability" DEPENDS "cli: stability measures light leaking" TIMEOUT 60)
# The motion case: four positions of the cube, each measured, the panel's points fixed.
add_test(NAME "cli: stability: the motion cases measure every surface at every step"
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stability_motion_check.py
          ${SVO_CLI_OUT}/stability.json 4)
set_tests_properties("cli: stability: the motion cases measure every surface at every step"
  PROPERTIES LABELS "gl;cli;stability" DEPENDS "cli: stability measures light leaking" TIMEOUT 60)
# The small emitter (case-small-emitter.json): a two-voxel emitter whose edges lie on voxel
# faces. With 4,096 rays per point the rays' estimate is good to about 2% here (the emitter is
# 0.3% of a hemisphere). The octree's cones gather 1.02 of the rays' light on all surfaces
# (docs/stability.md); before the voxels' emission was weighted by their coverage (stop 30)
# they gathered 4.0, the voxels the emitter only touches emitting its full radiance. Bound
# 0.75-1.3: the cones' usual shortfall (0.6-0.8 in the other cases) below, and a quarter of the
# old excess above.
svo_cli_test("cone-check measures the small emitter" "gl;cli;stability" ok "all +224 " --
  $<TARGET_FILE:svo> cone-check ${PROJECT_SOURCE_DIR}/scenes/stability/case-small-emitter.json
  --stride 8 --hemisphere-rays 4096 --cone-rays 64 --json ${SVO_CLI_OUT}/small-emitter.json)
add_test(NAME "cli: stability: the small emitter's voxels emit its flux"
  COMMAND /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); a=d['all']; assert a['hemisphere'] > 0 and a['points'] == 224, a; r=a['tracer'] / a['hemisphere']; assert 0.75 <= r <= 1.3, ('small emitter: cones / rays', r); print('cones / rays %.3f' % r)"
  ${SVO_CLI_OUT}/small-emitter.json)
set_tests_properties("cli: stability: the small emitter's voxels emit its flux"
  PROPERTIES LABELS "gl;cli;stability" DEPENDS "cli: cone-check measures the small emitter" TIMEOUT 60)
svo_cli_test("stability rejects a motion case without a mover, naming it" "gl;cli;stability" fail
  "motion-no-mover[.]json: a motion case needs meshes named mover" --
  $<TARGET_FILE:svo> stability --scenes-dir ${CMAKE_CURRENT_SOURCE_DIR}/data/stability-motion-bad
  --store octree --stride 32 --cone-rays 16 --json ${SVO_CLI_OUT}/stability-bad.json)
svo_cli_test("stability rejects a light motion case with a directional light, naming it"
  "gl;cli;stability" fail
  "motion-light-directional[.]json: a light motion case needs point or spot lights only" --
  $<TARGET_FILE:svo> stability --scenes-dir ${CMAKE_CURRENT_SOURCE_DIR}/data/stability-motion-light-bad
  --store octree --stride 32 --cone-rays 16 --json ${SVO_CLI_OUT}/stability-light-bad.json)
svo_cli_test("stability rejects a camera motion case without a camera, naming it"
  "gl;cli;stability" fail
  "motion-camera-none[.]json: a camera motion case needs a camera to move"
  --absent ${SVO_CLI_OUT}/stability-camera-bad.json --
  $<TARGET_FILE:svo> stability --scenes-dir ${CMAKE_CURRENT_SOURCE_DIR}/data/stability-motion-camera-bad
  --store octree --stride 32 --cone-rays 16 --json ${SVO_CLI_OUT}/stability-camera-bad.json)
svo_cli_test("stability rejects a missing scenes folder" "cpu;cli;stability" fail
  "--scenes-dir: .*no-such-folder is not a folder" --
  $<TARGET_FILE:svo> stability --scenes-dir ${SVO_CLI_OUT}/no-such-folder)
svo_cli_test("stability rejects a folder without leak scenes" "cpu;cli;stability" fail
  "holds no leak-wall-[*][.]json" --
  $<TARGET_FILE:svo> stability --scenes-dir ${PROJECT_SOURCE_DIR}/tests/data/cone-check)

# scripts/gpu-bench.sh at its tiny sizes on this build (no configure, no rebuild): every step
# runs and writes its JSON (the script checks each file at its end).
add_test(NAME "cli: gpu-bench.sh runs every benchmark at tiny sizes on an existing build"
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gpu-bench.sh --tiny --no-build
                 --build-dir $<TARGET_FILE_DIR:svo> --out ${SVO_CLI_OUT}/gpu-bench)
set_tests_properties("cli: gpu-bench.sh runs every benchmark at tiny sizes on an existing build"
                     PROPERTIES LABELS "gl;cli;bench" TIMEOUT 900
                     RESOURCE_LOCK xvfb)  # its demo step runs under xvfb-run

# The svo program finds the shared scenes at run time: it carries no path of this tree's
# scenes, and it says where it looked when they are missing.
add_test(NAME "cli: the program carries no path of the shared scenes"
  COMMAND bash -c "! grep -aqF \"$1\" \"$2\"" _ "${SVO_SHARED_SCENES_ENV}" $<TARGET_FILE:svo>)
set_tests_properties("cli: the program carries no path of the shared scenes" PROPERTIES
  LABELS "cpu;cli" TIMEOUT 60)
svo_cli_test("memory says where it looked for the shared scenes" "gl;cli" ok
  "stanford-bunny[.]obj not found .set SVO_SCENES_DIR" --
  env SVO_SCENES_DIR=${SVO_CLI_OUT}/no-scenes $<TARGET_FILE:svo> memory --depths 4
  --out-dir ${SVO_CLI_OUT}/memory-no-scenes)

# svo-vdb, the OpenVDB tool (tools/vdb): the same commands as svo's export-vdb and compare-vdb.
svo_cli_test("svo-vdb lists its commands" "cpu;cli;vdb" ok "export-vdb.*compare-vdb" --
  bash -c "\"$1\" --help | tr '\\n' ' '" _ $<TARGET_FILE:svo-vdb>)
svo_cli_test("svo-vdb exports the reference octree with its bound check" "cpu;cli;vdb" ok
  "wrote .*svo-vdb[.]vdb" --
  $<TARGET_FILE:svo-vdb> export-vdb --source reference -d 4 --check-bounds
  -o ${SVO_CLI_OUT}/svo-vdb.vdb)
svo_cli_test("svo-vdb compares a file with itself" "cpu;cli;vdb" ok "IoU" --
  $<TARGET_FILE:svo-vdb> compare-vdb ${SVO_CLI_OUT}/svo-vdb.vdb ${SVO_CLI_OUT}/svo-vdb.vdb
  --max-iou-loss 0 --max-error 0)
set_tests_properties("cli: svo-vdb compares a file with itself" PROPERTIES
  DEPENDS "cli: svo-vdb exports the reference octree with its bound check")
svo_cli_test("svo-vdb refuses a missing file by name" "cpu;cli;vdb" fail "nope[.]vdb: no such VDB file" --
  $<TARGET_FILE:svo-vdb> compare-vdb ${SVO_CLI_OUT}/nope.vdb ${SVO_CLI_OUT}/nope.vdb)

# The build enforces the modules' layering (cmake/Modules.cmake): a file on svo_octree that
# includes a gi header does not compile, one that includes an octree and a voxelize header does.
add_library(svo_layering_denied OBJECT EXCLUDE_FROM_ALL layering/octree_includes_gi.cpp)
target_link_libraries(svo_layering_denied PRIVATE svo_octree)
add_library(svo_layering_allowed OBJECT EXCLUDE_FROM_ALL layering/octree_includes_voxelize.cpp)
target_link_libraries(svo_layering_allowed PRIVATE svo_octree)
add_test(NAME "build: a module may include the modules below it"
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target svo_layering_allowed)
add_test(NAME "build: a module cannot include a module above it"
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target svo_layering_denied)
set_tests_properties("build: a module cannot include a module above it" PROPERTIES
  PASS_REGULAR_EXPRESSION "gi/GlobalIllumination[.]h: No such file or directory")
set_tests_properties("build: a module may include the modules below it"
  "build: a module cannot include a module above it" PROPERTIES
  LABELS "cpu;build" TIMEOUT 300 RESOURCE_LOCK svo_build_dir)
# docs/architecture.md's module table says what cmake declares (modules.txt, written by
# svo_write_module_table): every module, its dependencies and what it owns.
add_test(NAME "build: the architecture doc lists the modules as the build declares them"
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_modules_doc.py ${PROJECT_BINARY_DIR}/modules.txt
          ${PROJECT_SOURCE_DIR}/docs/architecture.md)
set_tests_properties("build: the architecture doc lists the modules as the build declares them"
  PROPERTIES LABELS "cpu;build" TIMEOUT 60)

# Every test above, and the CLI ones, find the shared scenes the same way.
get_property(svo_all_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS svo_all_tests)
  get_test_property("${t}" ENVIRONMENT env)
  if(NOT env)
    set_tests_properties("${t}" PROPERTIES ENVIRONMENT "SVO_SCENES_DIR=${SVO_SHARED_SCENES_ENV}")
  endif()
endforeach()
