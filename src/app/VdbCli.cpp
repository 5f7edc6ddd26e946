// export-vdb and compare-vdb: their options, checks and dispatch (app/VdbCli.h).
#include "app/VdbCli.h"

#include <map>

#include "app/InputChecks.h"
#include "voxelize/Grid.h"

namespace svo::app {

void addVdbCommands(CLI::App& cli, VdbCommands& commands, const std::string& program, int argc,
                    char** argv) {
  commands.exportCmd = cli.add_subcommand(
      "export-vdb",
      "Write a scene's octree (occupancy, brick centre samples) as OpenVDB: the GPU build or the "
      "CPU reference");
  commands.exportCmd
      ->add_option("scene", commands.exportVdb.scene,
                   "Scene file; default: the embedded Cornell box")
      ->check(CLI::ExistingFile);
  commands.exportCmd
      ->add_option("-d,--depth", commands.exportVdb.depth, "Octree depth D (default: the scene's)")
      ->check(CLI::Range(kMinDepth, kMaxDepth));
  commands.exportCmd
      ->add_option("--level", commands.exportVdb.level, "Octree level 1..D, or 0 for every level")
      ->check(CLI::Range(0, kMaxDepth))
      ->capture_default_str();
  static const std::map<std::string, VdbSource> sources{{"gpu", VdbSource::Gpu},
                                                        {"reference", VdbSource::Reference}};
  commands.exportCmd
      ->add_option("--source", commands.exportVdb.source,
                   "gpu (the octree the GPU passes build, read back from the node and brick "
                   "pools) or reference (the CPU reference octree); default gpu")
      ->transform(CLI::CheckedTransformer(sources, CLI::ignore_case));
  commands.exportCmd
      ->add_option("--store", commands.exportVdb.store,
                   "octree, or dense: the dense store's grids per mip level, in the "
                   "octree's layout and transforms (docs/dense.md)")
      ->check(CLI::IsMember({"octree", "dense"}))
      ->capture_default_str();
  commands.exportCmd->add_option(
      "--octree-out", commands.exportVdb.octreeOutput,
      "With --store dense: also write the GPU octree of the same run here "
      "(for compare-vdb)");
  commands.exportCmd->add_option("-o,--output", commands.exportVdb.output, "The .vdb file")
      ->capture_default_str();
  commands.exportCmd->add_option(
      "--reference-out", commands.exportVdb.referenceOutput,
      "With --source gpu: also write the CPU reference octree to this .vdb");
  commands.exportCmd->add_flag(
      "!--no-radiance", commands.exportVdb.radiance,
      "GPU source: do not inject the scene's light nor write radiance grids");
  commands.exportCmd->add_flag("--check-bounds", commands.exportVdb.checkBounds,
                               "Check the leaves against OpenVDB's meshToUnsignedDistanceField: "
                               "exit 2 on a violation");
  commands.exportCmd->add_flag(
      "!--no-attributes", commands.exportVdb.attributes,
      "Occupancy grids only: no brick values (and no CPU reference bricks)");
  commands.exportCmd->add_option("--scale", commands.exportVdb.scale,
                                 "Scale the whole scene: S or SX,SY,SZ (about the world origin)");
  commands.exportCmd->add_option("--rotate", commands.exportVdb.rotate,
                                 "Then rotate it: DEG,AX,AY,AZ (degrees about the axis through the "
                                 "world origin)");
  commands.exportCmd->add_option("--translate", commands.exportVdb.translate,
                                 "Then translate it: X,Y,Z");
  commands.exportCmd->add_flag("--debug", commands.exportVdb.debug,
                               "Debug GL context (GPU source)");
  commands.exportVdb.provenance = program + " " + SVO_VERSION;
  for (int i = 0; i < argc; ++i) commands.exportVdb.provenance += std::string(" ") + argv[i];

  commands.compareCmd = cli.add_subcommand(
      "compare-vdb", "Compare two .vdb files level by level: counts, IoU, error per channel");
  commands.compareCmd->add_option("a", commands.compareVdb.a, "First .vdb file")->required();
  commands.compareCmd->add_option("b", commands.compareVdb.b, "Second .vdb file")->required();
  commands.compareCmd->add_option("--json", commands.compareVdb.json,
                                  "Write the comparison as JSON here");
  commands.compareCmd
      ->add_option("--max-iou-loss", commands.compareVdb.maxIouLoss,
                   "Exit 3 when 1 - IoU of a level exceeds this")
      ->check(CLI::NonNegativeNumber);
  commands.compareCmd
      ->add_option("--max-error", commands.compareVdb.maxError,
                   "Exit 3 when the largest error of a channel exceeds this")
      ->check(CLI::NonNegativeNumber);
  commands.compareCmd
      ->add_option("--max-stored-error", commands.compareVdb.maxStoredError,
                   "Exit 3 when the largest error of a channel premultiplied by "
                   "opacity (as the brick pool stores it) exceeds this")
      ->check(CLI::NonNegativeNumber);
}

std::optional<int> runVdbCommands(const VdbCommands& commands) {
  if (commands.exportCmd != nullptr && *commands.exportCmd) {
    const ExportVdbArgs& a = commands.exportVdb;
    checkOutputs({{"the scene", a.scene}},
                 {{"-o", a.output}, {"--reference-out", a.referenceOutput}});
    return runExportVdb(a);
  }
  if (commands.compareCmd != nullptr && *commands.compareCmd) {
    const CompareVdbArgs& a = commands.compareVdb;
    checkOutputs({{"input a", a.a}, {"input b", a.b}}, {{"--json", a.json}});
    return runCompareVdb(a);
  }
  return std::nullopt;
}

}  // namespace svo::app
