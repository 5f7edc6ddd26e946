// OpenVDB files through svo::readVdb, the reader compare-vdb uses: OpenVDB in a child process
// with limits. The process under test must never crash: every input is a result or a
// VdbError. SVO_FUZZ_VDB_IN_PROCESS=1 fuzzes the reader in this process instead (it finds
// OpenVDB's own faults, which the child process contains).
#include <cstdlib>

#include "FuzzFile.h"
#include "vdb/VdbExport.h"
#include "vdb/VdbRead.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool inProcess = std::getenv("SVO_FUZZ_VDB_IN_PROCESS") != nullptr;
  const auto path = svo::fuzz::writeInput("fuzz.vdb", data, size);
  try {
    if (inProcess) {
      (void)svo::detail::readVdbInProcess(path, 0);
    } else {
      (void)svo::readVdb(path);
    }
  } catch (const svo::VdbError&) {
  }
  return 0;
}
