#include "proctex/base/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <string>
#include <system_error>

#include "proctex/base/error.h"

namespace proctex {
namespace fs = std::filesystem;

namespace {

// The temporary files being written, for the termination handler: fixed slots of fixed size,
// because a signal handler may only read memory and call unlink (async-signal-safe).
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
struct Slot {
  std::atomic<bool> busy{false}, live{false};
  char path[kPathBytes];
};
Slot g_slots[kSlots];

// Claims a slot for `path`; -1 when none is free or the path is too long (not cleaned then).
int track(const fs::path& path) {
  const std::string text = fs::absolute(path).string();
  if (text.size() >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].busy.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].live.store(true);
    return i;
  }
  return -1;
}

void untrack(int slot) {
  if (slot < 0) return;
  g_slots[slot].live.store(false);
  g_slots[slot].busy.store(false);
}

extern "C" void remove_temporaries_and_die(int signal) {
  for (Slot& slot : g_slots)
    if (slot.live.load()) ::unlink(slot.path);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

fs::path temporary_beside(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about "." + std::string.
  std::string name(".");
  name.append(path.stem().string());
  name.append(".tmp");
  name.append(std::to_string(::getpid()));
  name.push_back('_');
  name.append(std::to_string(counter++));
  name.append(path.extension().string());
  return path.parent_path() / name;
}

}  // namespace

void write_file_atomically(const fs::path& path,
                           const std::function<void(const fs::path&)>& write) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw UserError(path.string() + ": cannot write: directory '" + dir.string() +
                    "' does not exist");
  }
  if (fs::is_directory(path, ec)) {
    throw UserError(path.string() + ": cannot write: it is a directory");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw UserError(path.string() + ": cannot write: directory '" + dir.string() +
                    "' is not writable");
  }
  const fs::path temp = temporary_beside(path);
  const int slot = track(temp);
  try {
    write(temp);
  } catch (...) {
    fs::remove(temp, ec);
    untrack(slot);
    throw;
  }
  fs::rename(temp, path, ec);
  untrack(slot);
  if (ec) {
    fs::remove(temp, ec);
    throw UserError(path.string() + ": cannot write: " + ec.message());
  }
}

void remove_temporary_files_on_termination() {
  for (const int signal : {SIGTERM, SIGINT, SIGHUP}) std::signal(signal, remove_temporaries_and_die);
}

}  // namespace proctex
