// readVdb: the OpenVDB reader in a child process with memory and time limits, so that a
// corrupt file is an error naming it, never a crash, a hang or gigabytes of this process.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "vdb/VdbRead.h"

#if defined(__SANITIZE_ADDRESS__)
#define SVO_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SVO_ASAN 1
#endif
#endif
#ifdef SVO_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace svo {

namespace {

// The result travels through a pipe: 'O' and the VdbFile, or 'E' and the message.
template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void putString(std::string& out, const std::string& s) {
  put(out, std::uint64_t(s.size()));
  out += s;
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& file) : bytes_(bytes), file_(file) {}
  template <typename T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string getString() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw VdbError(file_ + ": the VDB reader's answer is cut short");
  }
  const std::string& bytes_;
  std::string file_;
  std::size_t at_ = 1;
};

std::string encode(const VdbFile& f) {
  std::string out(1, 'O');
  put(out, std::int32_t(f.depth));
  put(out, std::uint64_t(f.metadata.size()));
  for (const auto& [k, v] : f.metadata) {
    putString(out, k);
    putString(out, v);
  }
  put(out, std::uint64_t(f.levels.size()));
  for (const VdbLevel& l : f.levels) {
    put(out, std::int32_t(l.level));
    put(out, l.voxelSize);
    put(out, std::uint8_t(l.hasAttributes));
    put(out, std::uint8_t(l.hasRadiance));
    put(out, std::uint64_t(l.voxels.size()));
    for (const auto& [key, v] : l.voxels) {
      put(out, key);
      put(out, v);
    }
  }
  return out;
}

VdbFile decode(const std::string& bytes, const std::filesystem::path& path) {
  Reader in(bytes, path.string());
  VdbFile f;
  f.path = path;
  f.depth = in.get<std::int32_t>();
  for (auto n = in.get<std::uint64_t>(); n > 0; --n) {
    std::string k = in.getString();
    f.metadata[k] = in.getString();
  }
  for (auto n = in.get<std::uint64_t>(); n > 0; --n) {
    VdbLevel l;
    l.level = in.get<std::int32_t>();
    l.voxelSize = in.get<double>();
    l.hasAttributes = in.get<std::uint8_t>() != 0;
    l.hasRadiance = in.get<std::uint8_t>() != 0;
    for (auto m = in.get<std::uint64_t>(); m > 0; --m) {
      const auto key = in.get<std::uint64_t>();
      l.voxels[key] = in.get<VdbVoxel>();
    }
    f.levels.push_back(std::move(l));
  }
  return f;
}

bool writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

std::uint64_t addressSpaceNow() {
  long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return std::uint64_t(pages) * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

[[noreturn]] void child(int fd, const std::filesystem::path& path, int level,
                        std::uint64_t fileBytes) {
  // The parent's handlers are not the child's business: a test framework's fatal-signal
  // report or a fuzzer's crash report would describe the parent. The child just dies.
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM, SIGXCPU}) {
    std::signal(sig, SIG_DFL);
  }
#ifdef SVO_ASAN
  __sanitizer_set_death_callback(nullptr);
#endif
  const unsigned seconds = detail::vdbReaderSeconds(fileBytes);
  ::alarm(seconds);
  rlimit cpu{seconds, seconds};
  ::setrlimit(RLIMIT_CPU, &cpu);
  // The budget comes on top of the address space the process holds now, which under
  // AddressSanitizer includes its terabytes of reserved shadow and allocator space: the
  // limit then bounds what the reader maps beyond them, as it does without it.
  const std::uint64_t budget =
      detail::kVdbReaderBaseBytes + detail::kVdbReaderBytesPerFileByte * fileBytes;
  rlimit as{addressSpaceNow() + budget, addressSpaceNow() + budget};
  ::setrlimit(RLIMIT_AS, &as);
  std::string answer;
  try {
    answer = encode(detail::readVdbInProcess(path, level));
  } catch (const std::bad_alloc&) {
    answer = "E" + path.string() + ": corrupt VDB file (it asks for more memory than the " +
             "reader's limit of " + std::to_string(detail::kVdbReaderBaseBytes >> 20) +
             " MiB + " + std::to_string(detail::kVdbReaderBytesPerFileByte) +
             " x the file size)";
  } catch (const std::exception& e) {
    answer = std::string("E") + e.what();
  }
  ::_exit(writeAll(fd, answer) ? 0 : 3);
}

}  // namespace

VdbFile readVdb(const std::filesystem::path& path, int level) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw VdbError(path.string() + ": no such VDB file");
  }
  const std::uint64_t fileBytes = std::filesystem::file_size(path, ec);
  if (ec) throw VdbError(path.string() + ": cannot read the size: " + ec.message());
  int fds[2];
  if (::pipe(fds) != 0) {
    throw VdbError(path.string() + ": cannot start the VDB reader: " + std::strerror(errno));
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw VdbError(path.string() + ": cannot start the VDB reader: " + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], path, level, fileBytes);
  }
  ::close(fds[1]);
  std::string answer;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    answer.append(buffer, std::size_t(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const std::string why =
        sig == SIGALRM || sig == SIGXCPU
            ? "the reader ran past its limit of " +
                  std::to_string(detail::vdbReaderSeconds(fileBytes)) + " s"
            : std::string("the OpenVDB reader failed on it (") + ::strsignal(sig) + ")";
    throw VdbError(path.string() + ": corrupt VDB file: " + why);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || answer.empty()) {
    throw VdbError(path.string() + ": corrupt VDB file: the OpenVDB reader stopped (exit " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  if (answer[0] == 'E') throw VdbError(answer.substr(1));
  if (answer[0] != 'O') throw VdbError(path.string() + ": the VDB reader's answer is garbled");
  return decode(answer, path);
}

}  // namespace svo
