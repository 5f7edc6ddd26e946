#include "app/VoxelModeFlag.h"

#include <CLI/CLI.hpp>

namespace svo::app {

const char* voxelModeName(VoxelMode mode) {
  return mode == VoxelMode::Thin ? "thin" : "conservative";
}

CLI::Option* addVoxelModeOption(CLI::App& cmd, const std::string& flags, VoxelMode& mode) {
  return cmd
      .add_option_function<std::string>(
          flags,
          [&mode](const std::string& name) {
            // The check lets either name through in any case.
            const bool thin = CLI::detail::to_lower(name) == "thin";
            mode = thin ? VoxelMode::Thin : VoxelMode::Conservative;
          },
          "Voxelization: conservative (26-separating, the renderer's) or thin (6-separating)")
      ->check(CLI::IsMember({"conservative", "thin"}, CLI::ignore_case))
      ->default_str("conservative");
}

}  // namespace svo::app
