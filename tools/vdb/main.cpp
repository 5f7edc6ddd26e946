// svo-vdb: OpenVDB export, bound check and comparison of the octree and the dense store.
#include <cstdio>
#include <exception>
#include <optional>

#include <CLI/CLI.hpp>

#include "app/InputChecks.h"
#include "app/VdbCli.h"

int main(int argc, char** argv) {
  using namespace svo;
  CLI::App cli{
      "svo-vdb: export a scene's sparse voxel octree or dense store as OpenVDB, check its "
      "leaves against the meshes' distance field, compare two .vdb files"};
  cli.require_subcommand(1);
  app::VdbCommands vdb;
  app::addVdbCommands(cli, vdb, "svo-vdb", argc, argv);
  app::requireFiniteNumbers(cli);
  CLI11_PARSE(cli, argc, argv);
  try {
    if (const std::optional<int> rc = app::runVdbCommands(vdb)) return *rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "svo-vdb: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
