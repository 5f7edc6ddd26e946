// OpenVDB files through svo::readVdb, the reader compare-vdb uses: OpenVDB in a child process
// with limits. The process under test must never crash: every input is a result or a
// VdbError.
//
// SVO_FUZZ_VDB_IN_PROCESS=1 fuzzes the reader in this process instead, with the child's
// memory budget (kVdbReaderBaseBytes + kVdbReaderBytesPerFileByte x the input's size) enforced
// here by the global operator new below: an allocation past the budget throws std::bad_alloc,
// as the child's address-space limit makes it fail. So the in-process run reports only the
// faults that the budget does not turn into an error (memory errors, aborts, hangs), and runs
// at in-process speed: the child's fork makes every execution cost tens of milliseconds.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sanitizer/allocator_interface.h>

#include "FuzzFile.h"
#include "vdb/VdbExport.h"
#include "vdb/VdbRead.h"

namespace {

// Live bytes allocated through operator new, and the budget while a read runs (0: none).
std::atomic<std::int64_t> liveBytes{0};
std::atomic<std::int64_t> budgetBytes{0};

void* allocate(std::size_t n) {
  const std::int64_t budget = budgetBytes.load(std::memory_order_relaxed);
  if (budget > 0 && (n > std::size_t(budget) ||
                     liveBytes.load(std::memory_order_relaxed) + std::int64_t(n) > budget)) {
    throw std::bad_alloc();
  }
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  liveBytes.fetch_add(std::int64_t(__sanitizer_get_allocated_size(p)), std::memory_order_relaxed);
  return p;
}

void release(void* p) noexcept {
  if (p == nullptr) return;
  liveBytes.fetch_sub(std::int64_t(__sanitizer_get_allocated_size(p)), std::memory_order_relaxed);
  std::free(p);
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept {
  return ::operator new(n, t);
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool inProcess = std::getenv("SVO_FUZZ_VDB_IN_PROCESS") != nullptr;
  const auto path = svo::fuzz::writeInput("fuzz.vdb", data, size);
  try {
    if (inProcess) {
      struct Budget {
        explicit Budget(std::size_t fileBytes) {
          budgetBytes = std::int64_t(liveBytes.load() +
                                     std::int64_t(svo::detail::kVdbReaderBaseBytes +
                                                  svo::detail::kVdbReaderBytesPerFileByte *
                                                      fileBytes));
        }
        ~Budget() { budgetBytes = 0; }
      } budget(size);
      try {
        (void)svo::detail::readVdbInProcess(path, 0);
      } catch (const std::bad_alloc&) {  // past the budget: readVdb's VdbError in the child
      }
    } else {
      (void)svo::readVdb(path);
    }
  } catch (const svo::VdbError&) {
  }
  return 0;
}
